#include "ompl_mcoa/planners/pipeline/PlannerRunner.h"

#include <chrono>

#include "ompl_mcoa/planners/OmplPlanners.h"
#include "ompl_mcoa/planners/ValidatedParam.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    PlannerRunner::Runs PlannerRunner::run(SearchContext &ctx, const std::string &name, unsigned int runs,
                                           double runTime, bool giveUpAtOnce,
                                           const ob::PlannerTerminationCondition &ptc, bool race) const
    {
        const Settings &s = settings_;
        const bool roadmapRival = race && s.roadmap && name != s.roadmapPlanner;
        const bool explorer =
            race && s.explorer != "off" && s.explorer != name && !(roadmapRival && s.explorer == s.roadmapPlanner);
        // The roadmap runs on the counted space information, since a co-planner may go on with
        // it; a race bounds its turns by that count too.
        const bool counted = roadmapRival || explorer || name == s.roadmapPlanner;
        const double range = s.range;
        const auto allocator = [range](const std::string &planner)
        { return [planner, range](const ob::SpaceInformationPtr &si) { return makeOmplPlanner(planner, si, range); }; };
        const ob::SpaceInformationPtr si = counted ? ctx.counted()->si : ctx.si;
        const ob::OptimizationObjectivePtr opt = counted && s.countCosts ? ctx.counted()->objective : ctx.opt;
        WarmStart ws(si, opt, allocator(name), ctx.name + ": " + name);
        ws.setRuns(runs);
        ws.setRunTime(runTime);
        if (giveUpAtOnce)
            ws.setGiveUpAfter(1);
        if (roadmapRival)
            ws.setRival(allocator(s.roadmapPlanner), ctx.name + ": " + s.roadmapPlanner, ctx.counted()->counter);
        // With persist the race's roadmap is the first fallback (WarmStart::setRivalPatience).
        if (roadmapRival && giveUpAtOnce)
            ws.setRivalPatience(kFirstFallbackTime);
        if (explorer)
            ws.setExplorer(allocator(s.explorer), ctx.name + ": " + s.explorer, ctx.counted()->counter);
        // Each path is reported as found, then again once reduced and improved (when better).
        ws.setOnFound(
            [&ctx, &ptc](const og::PathGeometric &q)
            {
                if (q.check())
                    ctx.offerRounded(onSpaceInformation(q, ctx.si), ctx.pathCost(q), BestPath::Source::Planner, ptc);
            });
        const auto improve = [&ctx, &ptc](og::PathGeometric &q)
        {
            ob::Cost c = ctx.opt->infiniteCost();
            // A path the refinement changed is checked and costed already (c).
            const bool changed = ctx.refinement->improve(*ctx.search, ctx.opt, q, c, ptc, true);
            // Reported at once: an exact solution exists from here on, whatever the deadline
            // leaves of the rest.
            if (changed || q.check())
                ctx.offerRounded(onSpaceInformation(q, ctx.si), changed ? c : ctx.pathCost(q),
                                 BestPath::Source::Planner, ptc);
        };
        const WaypointProblem &problem = ctx.search->problem();
        Runs out;
        const auto t0 = std::chrono::steady_clock::now();
        for (const auto &p : ws.paths(problem.start(), problem.goal(), problem.waypoints() + 2, ptc, improve))
            out.paths.push_back(onSpaceInformation(p, ctx.si));
        ctx.plannerSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (roadmapRival)
            out.roadmap = ws.rivalPlanner(), out.roadmapPdef = ws.rivalProblem();
        else if (name == s.roadmapPlanner)
            out.roadmap = ws.lastPlanner(), out.roadmapPdef = ws.lastProblem();
        return out;
    }
}  // namespace ompl_mcoa

namespace ompl_mcoa
{
    namespace
    {
        /// range at most (any finite motion length is accepted; this bounds the string parameter).
        constexpr double kMaxRange = 1e12;
    }  // namespace

    void PlannerRunner::declareParams(ob::ParamSet &params, const std::string &planner)
    {
        Settings &s = settings_;
        params.add(makeFieldParam("warm_start_roadmap", s.roadmap));
        params.add(makeFieldParam("warm_start_explorer", s.explorer, omplPlannerChoices({"off"}),
                                  [&planner](const std::string &v)
                                  { return omplPlannerChoice(planner, "warm_start_explorer", v, {"off"}); }));
        params.add(makeFieldParam("range", s.range, 0.0, kMaxRange));
    }
}  // namespace ompl_mcoa
