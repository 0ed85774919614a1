#include "ompl_mcoa/planners/WarmStart.h"

#include <algorithm>
#include <cctype>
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

    std::vector<og::PathGeometric> WarmStart::paths(const ob::State *start, const ob::State *goal,
                                                    std::size_t reduceAbove, const ob::PlannerTerminationCondition &ptc,
                                                    const PathImprover &improve)
    {
        std::vector<og::PathGeometric> out;
        for (unsigned run = 0; allocator_ && runTime_ > 0.0 && run < runs_ && !ptc(); ++run)
        {
            auto planner = allocator_(si_);
            if (!planner)
                break;
            // A planner that can stop at its first path (SerialPRMstar) is asked to: the warm
            // start wants a path soon, the co-planner's rounds improve it.
            if (planner->params().hasParam("first_solution"))
                planner->params().setParam("first_solution", "1");
            auto pd = std::make_shared<ob::ProblemDefinition>(si_);
            pd->addStartState(start);
            pd->setGoalState(goal);
            pd->setOptimizationObjective(opt_);
            planner->setProblemDefinition(pd);
            planner->setup();
            const auto limit = ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(runTime_));
            const auto status = planner->solve(limit);
            if (status != ob::PlannerStatus::EXACT_SOLUTION || !pd->getSolutionPath())
            {
                OMPL_INFORM("warm start: %s found no path within %g s", plannerName_.c_str(), runTime_);
                if (giveUpAfter_ > 0 && out.empty() && run + 1 >= giveUpAfter_)
                    break;
                continue;
            }
            og::PathGeometric path(*std::static_pointer_cast<og::PathGeometric>(pd->getSolutionPath()));
            lastPlanner_ = planner;
            lastProblem_ = pd;
            reduceSeedPath(path, pd->getGoal(), opt_, reduceAbove);
            // Each seed is polished (and refined) like a final solution, so that the optimizer
            // compares the routes at their best rather than at the planner's first try.
            if (improve)
                improve(path);
            OMPL_INFORM("warm start: a %zu-state path from %s", path.getStateCount(), plannerName_.c_str());
            out.push_back(std::move(path));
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
