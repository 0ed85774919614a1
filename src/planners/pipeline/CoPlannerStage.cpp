#include "ompl_mcoa/planners/pipeline/CoPlannerStage.h"

#include <algorithm>
#include <cmath>

#include "ompl_mcoa/planners/OmplPlanners.h"
#include "ompl_mcoa/planners/ValidatedParam.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    void CoPlannerStage::clear()
    {
        co_.reset();
        pending_.reset();
        optimizerWeight_ = 1.0;
    }

    CoPlanners &CoPlannerStage::planners(SearchContext &ctx, double range)
    {
        if (!co_)
            co_ = std::make_unique<CoPlanners>(ctx.counted(), ctx.si, ctx.opt, settings_.planner, settings_.share,
                                               settings_.costs, range);
        return *co_;
    }

    void CoPlannerStage::prepare(SearchContext &ctx, const PlannerRunner::Runs &race, double range)
    {
        planners(ctx, range)
            .prepare(race.roadmap, race.roadmapPdef, [&ctx](const og::PathGeometric &p) { return ctx.pathCost(p); });
    }

    std::size_t CoPlannerStage::slice() const
    {
        return static_cast<std::size_t>(static_cast<double>(settings_.slice) * std::pow(1.5, std::min(rounds(), 60u)));
    }

    std::size_t CoPlannerStage::optimizerShare() const
    {
        return std::max<std::size_t>(1, static_cast<std::size_t>(optimizerWeight_ * static_cast<double>(slice())));
    }

    void CoPlannerStage::settleOptimizer(double best, double gain)
    {
        // By the co-planners' rule: the optimizer's weight doubles (up to 1, the whole slice)
        // when what it found shortened the best path by CoPlanners::kCreditGain, and halves
        // otherwise.
        if (settings_.optimizerCredit && !std::isnan(best))
            optimizerWeight_ = CoPlanners::settle(optimizerWeight_, CoPlanners::earnsCredit(best, gain) ? 1 : -1, 1.0);
    }

    bool CoPlannerStage::round(SearchContext &ctx, const ob::PlannerTerminationCondition &ptc, const Restart &restart,
                               double range, bool &injected)
    {
        // The first round comes before the optimizer's, at the largest share: at short time
        // limits the co-planners' paths decide (docs/planner.md, "The portfolio").
        const double weight = rounds() == 0 ? CoPlanners::kMaxWeight : 0.0;
        const std::size_t n = slice();
        // The search's problem is read at each turn: an offer can replace it (more waypoints).
        CoPlanners::Search search;
        search.start = [&ctx] { return ctx.search->problem().start(); };
        search.goal = [&ctx] { return ctx.search->problem().goal(); };
        search.segments = [&ctx] { return ctx.search->waypoints() + 1; };
        search.cost = [&ctx](const og::PathGeometric &p) { return ctx.pathCost(p); };
        search.offer = [this, &ctx, &ptc, &restart](og::PathGeometric &path, const ob::Cost &raw,
                                                    const ob::ProblemDefinitionPtr &pdef)
        { return offer(ctx, ptc, restart, path, raw, pdef); };
        return planners(ctx, range).round(ptc, n, weight, search, injected);
    }

    CoPlanners::Outcome CoPlannerStage::offer(SearchContext &ctx, const ob::PlannerTerminationCondition &ptc,
                                              const Restart &restart, og::PathGeometric &path, const ob::Cost &raw,
                                              const ob::ProblemDefinitionPtr &pdef)
    {
        CoPlanners::Outcome out;
        if (ptc())
        {
            // The deadline cut the round: the path as it is (the final polish refines the best
            // within its grace period).
            ctx.offer(path, raw, BestPath::Source::CoPlanner);
            out.credit = 0;
            return out;
        }
        const og::PathGeometric rawPath(path);
        reduceSeedPath(path, pdef->getGoal(), ctx.opt, ctx.search->waypoints() + 2);
        ob::Cost cost = ctx.opt->infiniteCost();
        ctx.refinement->improve(*ctx.search, ctx.opt, path, cost, ptc);
        cost = path.check() ? ctx.pathCost(path) : ctx.opt->infiniteCost();
        // The reduction serves the objective's additive cost (PathSimplifier); under a whole-path
        // cost (PathCostObjective: turns, J4) it can make the path worse: then the raw path.
        if (ctx.opt->isCostBetterThan(raw, cost) && rawPath.check())
        {
            path = rawPath;
            cost = raw;
        }
        if (!ctx.opt->isFinite(cost))
            return out;
        const bool better = ctx.best->improves(cost);
        // Credit only for a gain that matters (CoPlanners::kCreditGain of the best).
        const double b = ctx.best->has() ? ctx.best->scalarised() : 0.0;
        const double s = ctx.search->problem().scalarise(cost);
        const bool gain = better && (!ctx.best->has() || CoPlanners::earnsCredit(b, b - s));
        if (!better)
        {
            // Not better than the optimizer's best: kept for the next stagnation restart rather
            // than interrupting a search that leads.
            pending_ = std::make_shared<og::PathGeometric>(path);
            return out;
        }
        out.credit = gain ? 1 : -1;
        ctx.offer(path, cost, BestPath::Source::CoPlanner);
        // The path is the answer at once; it enters the population at the optimizer's next
        // stagnation restart, so that the optimizer's run (and the schedule its rules follow) is
        // not cut short each time a co-planner improves. Only an optimizer without a valid
        // candidate is restarted from it at once.
        if (WaypointProblem::isFeasibleFitness(ctx.search->algorithm().result().bestValue))
        {
            pending_ = std::make_shared<og::PathGeometric>(path);
            return out;
        }
        pending_.reset();
        out.injected = true;
        out.ok = restart({path});
        return out;
    }
}  // namespace ompl_mcoa

namespace ompl_mcoa
{
    void CoPlannerStage::declareParams(ob::ParamSet &params, const std::string &planner)
    {
        Settings &s = settings_;
        params.add(makeFieldParam("co_planner", s.planner, omplPlannerChoices({"auto", "off"}),
                                  [&planner](const std::string &v) {
                                      return omplPlannerChoice(planner, "co_planner", v, {"auto", "off"});
                                  }));
        params.add(makeFieldParam("co_planner_share", s.share, CoPlanners::kMinWeight, CoPlanners::kMaxWeight));
        params.add(makeFieldParam("co_planner_slice", s.slice, 1, 100000000));
        params.add(makeFieldParam("co_planner_costs", s.costs));
        params.add(makeFieldParam("optimizer_credit", s.optimizerCredit));
    }
}  // namespace ompl_mcoa
