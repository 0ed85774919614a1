#include "ompl_mcoa/planners/pipeline/FirstPath.h"

#include <stdexcept>

#include "ompl_mcoa/planners/OmplPlanners.h"
#include "ompl_mcoa/planners/ValidatedParam.h"

namespace og = ompl::geometric;

namespace ompl_mcoa
{
    std::vector<og::PathGeometric> FirstPathStage::run(SearchContext &ctx, const PlannerRunner &runner,
                                                       RescueStage &rescue,
                                                       const ompl::base::PlannerTerminationCondition &ptc) const
    {
        const WaypointProblem &problem = ctx.search->problem();
        ctx.lineValid = problem.evaluate(problem.straightLine().data()).valid;
        if (!ctx.runsPlanners())
            return {};
        // A roadmap to its first path, raced against the tree planner's first run: the roadmap's
        // shortest path chooses the route among all its samples, a tree's the first it grew.
        // With persist, the rescue takes over at once after a first run that found nothing.
        PlannerRunner::Runs runs =
            runner.run(ctx, settings_.planner, settings_.runs, settings_.time, settings_.persist, ptc, true);
        auto paths = std::move(runs.paths);
        if (afterRace_)
            afterRace_(runs);
        // A narrow passage the race missed: the rescue now, rather than after a schedule of the
        // optimizer over infeasible paths.
        for (unsigned round = 0; paths.empty() && settings_.persist && round < RescueStage::kFirstRounds && !ptc();
             ++round)
            paths = rescue.round(ctx, runner, ptc, settings_.planner, settings_.time);
        return paths;
    }

    std::vector<std::vector<double>> FirstPathStage::points(const SearchContext &ctx,
                                                            const std::vector<og::PathGeometric> &paths) const
    {
        std::vector<std::vector<double>> seeds;
        if (ctx.userPath)
            seeds.push_back(ctx.search->encode(*ctx.userPath));
        if (settings_.mode == WarmStartMode::Off)
            return seeds;
        seeds.push_back(ctx.search->problem().straightLine());
        for (const auto &p : paths)
            seeds.push_back(ctx.search->encode(p));
        return seeds;
    }
}  // namespace ompl_mcoa

namespace ompl_mcoa
{
    void FirstPathStage::declareParams(ompl::base::ParamSet &params, const std::string &planner)
    {
        Settings &s = settings_;
        params.add(std::make_shared<ValidatedParam>(
            optim::Param{"warm_start", "", "off,line,auto,planner",
                         [&s, &planner](const std::string &v)
                         {
                             try
                             {
                                 s.mode = warmStartModeFromString(v);
                             }
                             catch (const std::invalid_argument &e)
                             {
                                 throw std::invalid_argument(planner + ": parameter 'warm_start': " + e.what());
                             }
                         },
                         [&s] { return std::string(toString(s.mode)); }}));
        params.add(makeFieldParam("warm_start_planner", s.planner, omplPlannerChoices(),
                                  [&planner](const std::string &v)
                                  { return omplPlannerChoice(planner, "warm_start_planner", v, {}); }));
        params.add(makeFieldParam("warm_start_time", s.time, 0.0, 3600.0));
        params.add(makeFieldParam("warm_start_runs", s.runs, 1, 1000));
        params.add(makeFieldParam("persist", s.persist));
    }
}  // namespace ompl_mcoa
