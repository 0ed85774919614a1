#include "ompl_mcoa/planners/pipeline/Refinement.h"

#include <algorithm>
#include <utility>

#include <ompl/geometric/PathSimplifier.h>

#include "ompl_mcoa/planners/ClimbLimit.h"
#include "ompl_mcoa/planners/CornerFillet.h"
#include "ompl_mcoa/planners/PathPolish.h"
#include "ompl_mcoa/planners/ValidatedParam.h"
#include "ompl_mcoa/planners/objectives/PathObjective.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    bool Refinement::improve(const WaypointSearch &search, const ob::OptimizationObjectivePtr &opt,
                             og::PathGeometric &path, ob::Cost &cost, const ob::PlannerTerminationCondition &ptc,
                             bool seed) const
    {
        const auto better = [&](const og::PathGeometric &p, ob::Cost &c)
        {
            if (!search.takePath() || !p.check())
                return false;
            c = search.problem().pathCost(p);
            return opt->isCostBetterThan(c, cost);
        };
        bool changed = false;
        ob::Cost c;
        if (settings_.polish)
        {
            // Deterministic greedy shortcut (PathPolish.h): OMPL's PathSimplifier draws from a
            // fresh RNG, which would make the result depend on what ran before.
            og::PathGeometric candidate = greedyShortcut(path, ptc);
            if (better(candidate, c))
            {
                path = candidate;
                cost = c;
                changed = true;
            }
        }
        if (settings_.localRefinement && refine(search, opt, path, cost, ptc, seed))
            changed = true;
        if (refiner_ && !ptc())
        {
            og::PathGeometric refined(path);
            if (refiner_(refined, ptc) && better(refined, c))
            {
                path = refined;
                cost = c;
                changed = true;
            }
        }
        return changed;
    }

    bool Refinement::refine(const WaypointSearch &search, const ob::OptimizationObjectivePtr &opt,
                            og::PathGeometric &path, ob::Cost &cost, const ob::PlannerTerminationCondition &ptc,
                            bool seed) const
    {
        const std::size_t fits = search.waypoints() + 2;
        const std::size_t most = seed ? std::max<std::size_t>(fits, settings_.maxWaypoints + 2) : fits;
        bool changed = false;
        ob::Cost bar = judged(search, opt, path, cost, ptc);
        for (int round = 0; round < 2 && !ptc(); ++round)
        {
            og::PathGeometric candidate(path);
            subdivide(candidate);
            slideVertices(candidate, kSlideSweeps, ptc);
            candidate = greedyShortcut(candidate, ptc);
            if (ptc())
                break;  // interrupted: the rest (encoding, checking) is not worth the overshoot
            if (settings_.tauten)
                tautenIfBetter(search, opt, candidate, most, ptc);
            // Represented on the search's waypoints (longest segments split: same geometry), so
            // that a refined path can be written back exactly and a reported path keeps the
            // waypoint count a user asked for. A seed with more states keeps them: the search's
            // count adapts to it when it is seeded.
            if (candidate.getStateCount() > most)
                break;
            if (candidate.getStateCount() <= fits)
                candidate = search.represent(candidate);
            if (!search.takePath() || !candidate.check())
                break;
            const ob::Cost c = search.problem().pathCost(candidate);
            const ob::Cost j = judged(search, opt, candidate, c, ptc);
            if (!opt->isCostBetterThan(j, bar))
                break;
            path = candidate;
            cost = c;
            bar = j;
            changed = true;
        }
        return changed;
    }
}  // namespace ompl_mcoa

namespace ompl_mcoa
{
    void Refinement::tautenIfBetter(const WaypointSearch &search, const ob::OptimizationObjectivePtr &opt,
                                    og::PathGeometric &candidate, std::size_t most,
                                    const ob::PlannerTerminationCondition &ptc) const
    {
        og::PathGeometric taut(candidate);
        if (!tautenPath(candidate.getSpaceInformation(), taut, kTautenRounds) || taut.getStateCount() > most ||
            !search.takePath() || !candidate.check())
            return;
        // Shorter, but the objective decides (a cost that is not the length may prefer the bend).
        const auto cost = [&](const og::PathGeometric &p)
        { return judged(search, opt, p, search.problem().pathCost(p), ptc); };
        if (opt->isCostBetterThan(cost(taut), cost(candidate)))
            candidate = taut;
    }

    ob::Cost Refinement::judged(const WaypointSearch &search, const ob::OptimizationObjectivePtr &opt,
                                og::PathGeometric path, ob::Cost cost, const ob::PlannerTerminationCondition &ptc) const
    {
        if (!opt->isFinite(cost))
        {
            // Not costed yet (a planner's path, which any valid refinement may replace): costed
            // here only to learn whether it breaks a hard limit it could be rounded to; if not,
            // it stays uncosted.
            if (!(rounds(*opt) || lifts(*opt)) || !objectives::PathObjective::hasHardLimit(*opt) ||
                !search.takePath() || !path.check())
                return cost;
            const ob::Cost own = search.problem().pathCost(path);
            if (objectives::PathObjective::withinLimits(own))
                return cost;
            cost = own;
        }
        roundToLimits(search, opt, path, cost, ptc);
        return cost;
    }

    bool Refinement::simplify(const WaypointSearch &search, const ob::OptimizationObjectivePtr &opt,
                              og::PathGeometric &path, ob::Cost &cost, const ob::PlannerTerminationCondition &ptc) const
    {
        if (!settings_.simplify || ptc() || path.getStateCount() < 3 || !search.takePath())
            return false;
        // OMPL's B-spline smoothing (deterministic, unlike PathSimplifier's random shortcuts and
        // vertex reduction, whose generator cannot be seeded), then the greedy shortcut
        // (PathPolish.h) to drop the states smoothing left on straight stretches.
        og::PathGeometric candidate(path);
        og::PathSimplifier simplifier(path.getSpaceInformation(), ob::GoalPtr(), opt);
        simplifier.smoothBSpline(candidate, kSmoothSteps, candidate.length() / 100.0);
        // A shortcut that turns sharper than a turning radius allows is judged as the path it
        // becomes once rounded.
        return adoptIfBetter(search, opt, greedyShortcut(candidate, ptc), path, cost, &ptc);
    }

    bool Refinement::fillet(const WaypointSearch &search, const ob::OptimizationObjectivePtr &opt,
                            og::PathGeometric &path, ob::Cost &cost, const ob::PlannerTerminationCondition &ptc) const
    {
        const FilletSpec spec = filletSpec(*opt);
        if (!settings_.fillet || !spec.active() || ptc() || path.getStateCount() < 3)
            return false;
        og::PathGeometric candidate(path);
        if (filletCorners(candidate, spec, ptc) == 0 || !search.takePath())
            return false;
        return adoptIfBetter(search, opt, std::move(candidate), path, cost, nullptr);
    }

    bool Refinement::roundToLimits(const WaypointSearch &search, const ob::OptimizationObjectivePtr &opt,
                                   og::PathGeometric &path, ob::Cost &cost,
                                   const ob::PlannerTerminationCondition &ptc) const
    {
        if (objectives::PathObjective::withinLimits(cost))
            return false;
        const bool rounded = fillet(search, opt, path, cost, ptc);
        return lift(search, opt, path, cost) || rounded;
    }

    bool Refinement::lift(const WaypointSearch &search, const ob::OptimizationObjectivePtr &opt,
                          og::PathGeometric &path, ob::Cost &cost) const
    {
        const double limit = liftLimit(*opt);
        if (!(limit > 0.0) || objectives::PathObjective::withinLimits(cost))
            return false;
        og::PathGeometric candidate(path);
        if (!liftToClimbLimit(candidate, limit) || !search.takePath())
            return false;
        return adoptIfBetter(search, opt, std::move(candidate), path, cost, nullptr);
    }

    bool Refinement::adoptIfBetter(const WaypointSearch &search, const ob::OptimizationObjectivePtr &opt,
                                   og::PathGeometric candidate, og::PathGeometric &path, ob::Cost &cost,
                                   const ob::PlannerTerminationCondition *roundWithin) const
    {
        if (!candidate.check())
            return false;
        ob::Cost c = search.problem().pathCost(candidate);
        if (roundWithin)
            roundToLimits(search, opt, candidate, c, *roundWithin);
        if (!opt->isCostBetterThan(c, cost))
            return false;
        path = std::move(candidate);
        cost = c;
        return true;
    }

    bool Refinement::finish(WaypointSearch &search, const ob::OptimizationObjectivePtr &opt, og::PathGeometric &path,
                            ob::Cost &cost, const ob::PlannerTerminationCondition &ptc) const
    {
        const std::size_t budget = search.budget();
        std::size_t held = budget > 0 ? reserve(*opt) : 0;
        const auto hold = [&]
        {
            if (budget > 0)
                search.setBudget(budget - std::min(held, budget));
        };
        const auto release = [&]
        {
            held -= held > 0 ? 1 : 0;
            hold();
        };
        const auto round = [&]
        {
            if (rounds(*opt))
                release();
            const bool rounded = fillet(search, opt, path, cost, ptc);
            if (lifts(*opt))
                release();
            return lift(search, opt, path, cost) || rounded;
        };
        // Rounded first (cheap, and what a curvature limit needs most), then after the
        // improvement and after the smoothing (either may change a corner).
        bool changed = round();
        hold();
        changed = improve(search, opt, path, cost, ptc) || changed;
        changed = round() || changed;
        hold();
        changed = simplify(search, opt, path, cost, ptc) || changed;
        changed = round() || changed;
        search.setBudget(budget);
        return changed;
    }

    std::size_t Refinement::reserve(const ob::OptimizationObjective &opt) const
    {
        return (rounds(opt) ? kFilletReserve : 0) + (lifts(opt) ? kFilletReserve : 0);
    }

    double Refinement::liftLimit(const ob::OptimizationObjective &opt) const
    {
        return settings_.lift ? hardClimbLimit(opt) : 0.0;
    }

    bool Refinement::lifts(const ob::OptimizationObjective &opt) const
    {
        return liftLimit(opt) > 0.0;
    }

    bool Refinement::rounds(const ob::OptimizationObjective &opt) const
    {
        return settings_.fillet && filletSpec(opt).active();
    }

    void Refinement::declareParams(ob::ParamSet &params, const std::string &)
    {
        Settings &s = settings_;
        params.add(makeFieldParam("polish", s.polish));
        params.add(makeFieldParam("local_refinement", s.localRefinement));
        params.add(makeFieldParam("max_waypoints", s.maxWaypoints, 0, 1000));
        params.add(makeFieldParam("simplify", s.simplify));
        params.add(makeFieldParam("tauten", s.tauten));
        params.add(makeFieldParam("fillet", s.fillet));
        params.add(makeFieldParam("lift", s.lift));
    }
}  // namespace ompl_mcoa
