#include "ompl_mcoa/planners/WarmStart.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <stdexcept>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>

#include "ompl_mcoa/planners/OmplCompat.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    const char *toString(WarmStartMode mode)
    {
        switch (mode)
        {
            case WarmStartMode::Off:
                return "off";
            case WarmStartMode::Line:
                return "line";
            case WarmStartMode::Auto:
                return "auto";
            case WarmStartMode::Planner:
                return "planner";
        }
        return "auto";
    }

    WarmStartMode warmStartModeFromString(const std::string &name)
    {
        std::string m = name;
        std::transform(m.begin(), m.end(), m.begin(), [](unsigned char c) { return std::tolower(c); });
        for (auto mode : {WarmStartMode::Off, WarmStartMode::Line, WarmStartMode::Auto, WarmStartMode::Planner})
            if (m == toString(mode))
                return mode;
        throw std::invalid_argument("'" + name + "' is not one of off, line, auto, planner");
    }

    bool runsPlanner(WarmStartMode mode, bool lineValid)
    {
        return mode == WarmStartMode::Planner || (mode == WarmStartMode::Auto && !lineValid);
    }

    WarmStart::WarmStart(ob::SpaceInformationPtr si, ob::OptimizationObjectivePtr objective,
                         ob::PlannerAllocator allocator, std::string plannerName)
      : si_(std::move(si))
      , opt_(std::move(objective))
      , allocator_(std::move(allocator))
      , plannerName_(std::move(plannerName))
    {
    }

    WarmStart::Entrant WarmStart::makeEntrant(const ob::PlannerAllocator &allocator, const std::string &name,
                                              const ob::State *start, const ob::State *goal) const
    {
        Entrant e;
        e.name = name;
        e.planner = allocator(si_);
        if (!e.planner)
            return e;
        // A planner that can stop at its first path (SerialPRMstar) is asked to: the warm
        // start wants a path soon, the co-planner's rounds improve it.
        if (e.planner->params().hasParam("first_solution"))
            e.planner->params().setParam("first_solution", "1");
        e.pdef = std::make_shared<ob::ProblemDefinition>(si_);
        e.pdef->addStartState(start);
        e.pdef->setGoalState(goal);
        e.pdef->setOptimizationObjective(opt_);
        e.planner->setProblemDefinition(e.pdef);
        try
        {
            e.planner->setup();
        }
        catch (const std::exception &ex)
        {
            // E.g. a projection planner on a space without a default projection: it sits out.
            OMPL_WARN("warm start: %s cannot run here: %s", name.c_str(), ex.what());
            e.planner.reset();
        }
        return e;
    }

    bool WarmStart::anyFound(const std::vector<Entrant *> &entrants)
    {
        return std::any_of(entrants.begin(), entrants.end(), [](const Entrant *e) { return e->found; });
    }

    bool WarmStart::othersSpent(const std::vector<Entrant *> &entrants, const Entrant *self) const
    {
        return std::all_of(entrants.begin(), entrants.end(),
                           [this, self](const Entrant *e) {
                               return e == self || e->untilFirstPath || e->done ||
                                      e->seconds >= kExplorerWait * runTime_;
                           });
    }

    void WarmStart::race(const std::vector<Entrant *> &entrants, std::size_t reduceAbove,
                         const ob::PlannerTerminationCondition &ptc, const PathImprover &improve,
                         std::vector<og::PathGeometric> &out)
    {
        for (std::uint64_t turn = kFirstTurn; !ptc(); turn = std::min<std::uint64_t>(2 * turn, UINT64_MAX / 2))
        {
            std::vector<Entrant *> left;
            for (auto *e : entrants)
            {
                if (e->untilFirstPath && anyFound(entrants))
                    e->done = true;
                if (!e->done)
                    left.push_back(e);
            }
            if (left.empty())
                return;
            for (auto *e : left)
            {
                if (ptc())
                    return;
                if (e->untilFirstPath && anyFound(entrants))
                {
                    e->done = true;
                    continue;
                }
                // The explorer waits until the others have spent kExplorerWait of the run time
                // without a path.
                if (e->untilFirstPath && !othersSpent(entrants, e))
                    continue;
                takeTurn(*e, entrants, left.size(), turn, reduceAbove, ptc, improve, out);
            }
        }
    }

    void WarmStart::takeTurn(Entrant &e, const std::vector<Entrant *> &entrants, std::size_t racing, std::uint64_t turn,
                             std::size_t reduceAbove, const ob::PlannerTerminationCondition &ptc,
                             const PathImprover &improve, std::vector<og::PathGeometric> &out)
    {
        if (!e.planner && e.create)
        {
            Entrant made = e.create();
            e.planner = std::move(made.planner);
            e.pdef = std::move(made.pdef);
            e.create = nullptr;
            if (!e.planner)
            {
                e.done = true;
                return;
            }
        }
        // The rival's patience applies while no entrant has a path (setRivalPatience).
        const double budget = e.patient && !anyFound(entrants) ? std::max(runTime_, rivalPatience_) : runTime_;
        if (e.seconds >= budget)
        {
            e.done = true;
            return;
        }
        auto limit = ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(budget - e.seconds));
        if (racing > 1 && counter_)
        {
            const std::uint64_t until = counter_->load() + turn;
            limit = ob::plannerOrTerminationCondition(
                limit, ob::PlannerTerminationCondition([this, until] { return counter_->load() >= until; }));
        }
        const auto t0 = std::chrono::steady_clock::now();
        const auto status = e.planner->solve(limit);
        e.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (status == ob::PlannerStatus::EXACT_SOLUTION && e.pdef->hasExactSolution())
        {
            e.done = e.found = true;
            og::PathGeometric path(*std::static_pointer_cast<og::PathGeometric>(e.pdef->getSolutionPath()));
            if (onFound_)
                onFound_(path);
            reduceSeedPath(path, e.pdef->getGoal(), opt_, reduceAbove);
            // Each seed is polished (and refined) like a final solution, so that the optimizer
            // compares the routes at their best rather than at the planner's first try.
            if (improve)
                improve(path);
            OMPL_INFORM("warm start: a %zu-state path from %s after %.3f s of its own", path.getStateCount(),
                        e.name.c_str(), e.seconds);
            out.push_back(std::move(path));
        }
        // A turn that ended without a path goes on next round, unless the run time is spent, a
        // turn was unbounded, or the planner failed rather than ran out of turn.
        else if (racing == 1 || e.seconds >= budget ||
                 (status != ob::PlannerStatus::TIMEOUT && status != ob::PlannerStatus::APPROXIMATE_SOLUTION))
        {
            e.done = true;
            if (!ptc())
                OMPL_INFORM("warm start: %s found no path within %g s", e.name.c_str(), budget);
        }
    }

    std::vector<og::PathGeometric> WarmStart::paths(const ob::State *start, const ob::State *goal,
                                                    std::size_t reduceAbove, const ob::PlannerTerminationCondition &ptc,
                                                    const PathImprover &improve)
    {
        std::vector<og::PathGeometric> out;
        rivalPlanner_.reset();
        rivalProblem_.reset();
        for (unsigned run = 0; allocator_ && runTime_ > 0.0 && run < runs_ && !ptc(); ++run)
        {
            Entrant main = makeEntrant(allocator_, plannerName_, start, goal);
            if (!main.planner)
                break;
            std::vector<Entrant *> entrants{&main};
            Entrant rival;
            if (run == 0 && rivalAllocator_)
            {
                rival = makeEntrant(rivalAllocator_, rivalName_, start, goal);
                rival.patient = true;
                rivalPlanner_ = rival.planner;
                rivalProblem_ = rival.pdef;
                if (rival.planner)
                    entrants.push_back(&rival);
            }
            Entrant explorer;
            if (run == 0 && explorerAllocator_)
            {
                explorer.name = explorerName_;
                explorer.untilFirstPath = true;
                explorer.create = [this, start, goal]
                { return makeEntrant(explorerAllocator_, explorerName_, start, goal); };
                entrants.push_back(&explorer);
            }
            race(entrants, reduceAbove, ptc, improve, out);
            if (main.found)
            {
                lastPlanner_ = main.planner;
                lastProblem_ = main.pdef;
            }
            else if (giveUpAfter_ > 0 && out.empty() && run + 1 >= giveUpAfter_)
                break;
        }
        return out;
    }

    void reduceSeedPath(og::PathGeometric &path, const ob::GoalPtr &goal, const ob::OptimizationObjectivePtr &opt,
                        std::size_t reduceAbove)
    {
        if (path.getStateCount() <= reduceAbove)
            return;
        // Fewer corners first, so that the seed needs as few waypoints as possible.
        og::PathSimplifier simplifier(path.getSpaceInformation(), goal, opt);
        simplifier.reduceVertices(path);
        compat::partialShortcutPath(simplifier, path);
    }

    std::size_t adaptiveWaypointCount(std::size_t waypoints, std::size_t maxWaypoints,
                                      const std::vector<const og::PathGeometric *> &seeds)
    {
        std::size_t needed = 0;
        for (const auto *p : seeds)
            if (p && p->getStateCount() >= 2)
                needed = std::max<std::size_t>(needed, p->getStateCount() - 2);
        return std::max(waypoints, std::min(needed, maxWaypoints));
    }
}  // namespace ompl_mcoa
