#pragma once
/// \file WarmStart.h
/// \brief The seeds of a metaheuristic planner's initial population: paths from OMPL planners
/// and the decision of how many waypoints represent them.
///
/// WarmStart runs an OMPL planner (given by OMPL's PlannerAllocator) a few times between a start
/// and a goal and returns the paths it found, reduced with OMPL's PathSimplifier and improved by
/// a caller's function. It changes nothing else: the planner that owns it encodes the paths
/// into its own problem (MetaheuristicPlanner::startSearch).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_mcoa
{
    /// Which seeds enter the initial population (parameter `warm_start`).
    enum class WarmStartMode
    {
        Off,      ///< a random population (plus a user path, if one is given)
        Line,     ///< the straight line
        Auto,     ///< the line; and the warm-start planner's paths when the line is invalid (default)
        Planner,  ///< the line and always the warm-start planner's paths
    };

    /// "off", "line", "auto", "planner".
    const char *toString(WarmStartMode mode);
    /// The mode of a name (case-insensitive); throws std::invalid_argument naming the valid ones.
    WarmStartMode warmStartModeFromString(const std::string &name);
    /// Whether a mode runs the warm-start planner, given whether the straight line is valid.
    bool runsPlanner(WarmStartMode mode, bool lineValid);

    /// Paths from an OMPL planner between two states.
    class WarmStart
    {
    public:
        /// Improves a found path in place (the owner's polish and world refiner).
        using PathImprover = std::function<void(ompl::geometric::PathGeometric &)>;

        /// `plannerName` is only for log lines.
        WarmStart(ompl::base::SpaceInformationPtr si, ompl::base::OptimizationObjectivePtr objective,
                  ompl::base::PlannerAllocator allocator, std::string plannerName);

        /// Runs of the planner (each seeding one path) and the time each may take.
        void setRuns(unsigned int runs)
        {
            runs_ = runs;
        }
        void setRunTime(double seconds)
        {
            runTime_ = seconds;
        }
        /// Stop when the first `failures` runs all found nothing (0: never stop early), so that
        /// a caller can switch to another planner instead of repeating one that fails.
        void setGiveUpAfter(unsigned int failures)
        {
            giveUpAfter_ = failures;
        }

        /// Runs the planner up to `runs` times (each within the run time and `ptc`; stops early when
        /// ptc is true). Every exact solution is kept: when it has more than `reduceAbove` states it
        /// is first reduced (PathSimplifier: reduceVertices, partial shortcut), then `improve` runs on
        /// it. Paths in the order found.
        std::vector<ompl::geometric::PathGeometric> paths(const ompl::base::State *start, const ompl::base::State *goal,
                                                          std::size_t reduceAbove,
                                                          const ompl::base::PlannerTerminationCondition &ptc,
                                                          const PathImprover &improve);

        /// The planner of the last run that found a path, with its problem definition (null
        /// before one did): a caller may go on planning with it (the co-planner continues the
        /// warm start's roadmap instead of growing a new one).
        const ompl::base::PlannerPtr &lastPlanner() const
        {
            return lastPlanner_;
        }
        const ompl::base::ProblemDefinitionPtr &lastProblem() const
        {
            return lastProblem_;
        }

    private:
        ompl::base::SpaceInformationPtr si_;
        ompl::base::OptimizationObjectivePtr opt_;
        ompl::base::PlannerAllocator allocator_;
        std::string plannerName_;
        unsigned int runs_{8};
        double runTime_{0.25};
        unsigned int giveUpAfter_{0};
        ompl::base::PlannerPtr lastPlanner_;
        ompl::base::ProblemDefinitionPtr lastProblem_;
    };

    /// A planner's path made fit to seed a search: when it has more than `reduceAbove` states,
    /// OMPL's PathSimplifier reduces it (reduceVertices, then a partial shortcut), so that it needs
    /// as few waypoints as possible. The warm start and the co-planner use it.
    void reduceSeedPath(ompl::geometric::PathGeometric &path, const ompl::base::GoalPtr &goal,
                        const ompl::base::OptimizationObjectivePtr &opt, std::size_t reduceAbove);

    /// The adaptive waypoint count: `waypoints`, or more when a seed has more interior states (at
    /// most `maxWaypoints`), so that every seed is represented exactly instead of having its
    /// corners cut by resampling. Paths with fewer than 2 states are ignored.
    std::size_t adaptiveWaypointCount(std::size_t waypoints, std::size_t maxWaypoints,
                                      const std::vector<const ompl::geometric::PathGeometric *> &seeds);
}  // namespace ompl_mcoa
