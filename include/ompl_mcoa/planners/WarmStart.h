#pragma once
/// \file WarmStart.h
/// \brief The seeds of a metaheuristic planner's initial population: paths from OMPL planners
/// and the decision of how many waypoints represent them.
///
/// WarmStart runs an OMPL planner (given by OMPL's PlannerAllocator) a few times between a start
/// and a goal, its first run raced against a rival planner if one is set, and returns the paths
/// found, reduced with OMPL's PathSimplifier and improved by a caller's function, each handed to
/// the caller as soon as it is found. It changes nothing else: the planner that owns it encodes
/// the paths into its own problem (MetaheuristicPlanner::startSearch).

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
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
        /// Improves a found path in place (the owner's polish and world refiner), and may report
        /// it (the owner's best path exists from then on).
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
        /// Races `rival` against the planner in the first run (the roadmap seed,
        /// warm_start_roadmap). Why: which planner finds a first path soon depends on the map
        /// (measured on a random 80 x 67 grid, seeds of one map: RRTConnect 10 ms and the roadmap
        /// 38 ms, or RRTConnect 58 ms and the roadmap 4 ms), and one after the other the first
        /// path waits for the sum. The two take turns, each turn bounded by a number of calls into
        /// the world that doubles every round (counted into `counter`: the space information
        /// given to the constructor must count into it, CountedChecks.h), so that the first path
        /// comes after about twice the calls the faster one needs alone (calls, not time: a
        /// tree's calls grow costlier with the tree) and the outcome depends on the seed, not on
        /// the machine's speed. Once one has its path, the other runs unbounded to its own
        /// (within the run time): both paths seed the search (ending the race at the first
        /// path's round, the roadmap left to the co-planner, was not better: docs/planner.md,
        /// "Warm start"). Each has the run time.
        void setRival(ompl::base::PlannerAllocator rival, std::string rivalName,
                      std::shared_ptr<std::atomic<std::uint64_t>> counter)
        {
            rivalAllocator_ = std::move(rival);
            rivalName_ = std::move(rivalName);
            counter_ = std::move(counter);
        }

        /// While no entrant has a path, the rival may run for up to `seconds` of its own (when
        /// more than the run time; 0, the default: the run time). Why: with persist the owner
        /// falls back on other planners after a race without a path, and the roadmap is the
        /// first of them: growing the race's roadmap on costs less than a fallback planner that
        /// starts from nothing (on OMPL's HypercubeBenchmark corridor SerialPRMstar needs about
        /// 0.14 s, PRM 0.12 s, where the race gives each 0.05 s).
        void setRivalPatience(double seconds)
        {
            rivalPatience_ = seconds;
        }

        /// Races `explorer` too in the first run, from when the others have spent a quarter of
        /// the run time without a path (kExplorerWait) until an entrant has one: a feasibility
        /// planner for narrow passages (warm_start_explorer, default BKPIECE1). Why: on OMPL's
        /// HypercubeBenchmark corridor RRTConnect and the roadmap find nothing within the run
        /// time, where BKPIECE1 often needs a few milliseconds; where they find a path soon,
        /// racing it from the start only delayed their paths (a third of the turns; on fresh
        /// maps at 0.1 s the worst run got worse), so there it never runs and the race is the
        /// one without it. Its path is kept like the others'. Its turns count into `counter`
        /// like the rival's.
        void setExplorer(ompl::base::PlannerAllocator explorer, std::string explorerName,
                         std::shared_ptr<std::atomic<std::uint64_t>> counter)
        {
            explorerAllocator_ = std::move(explorer);
            explorerName_ = std::move(explorerName);
            counter_ = std::move(counter);
        }

        /// Called with each exact path as its planner returned it, before the reduction and the
        /// improver: the owner can report a solution at once (on the hypercube's corridor the
        /// reduction and refinement of a first path took several times the planner's own time).
        void setOnFound(std::function<void(const ompl::geometric::PathGeometric &)> onFound)
        {
            onFound_ = std::move(onFound);
        }

        /// Runs the planner up to `runs` times (each within the run time and `ptc`; stops early when
        /// ptc is true), the first run raced against the rival. Every exact solution is kept: when
        /// it has more than `reduceAbove` states it is first reduced (PathSimplifier:
        /// reduceVertices, partial shortcut), then `improve` runs on it, before the search goes on
        /// (the caller can report it at once). Paths in the order found.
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
        /// After paths(): the rival's planner and problem, whether it found a path or not (null
        /// without a rival): the roadmap co-planner goes on growing it.
        const ompl::base::PlannerPtr &rivalPlanner() const
        {
            return rivalPlanner_;
        }
        const ompl::base::ProblemDefinitionPtr &rivalProblem() const
        {
            return rivalProblem_;
        }

    private:
        /// A planner of a run: its problem, the time it has spent, whether it is done.
        struct Entrant
        {
            std::string name;
            ompl::base::PlannerPtr planner;
            ompl::base::ProblemDefinitionPtr pdef;
            double seconds{0.0};
            bool done{false};
            bool found{false};
            /// Leaves the race once any entrant has a path (the explorer).
            bool untilFirstPath{false};
            /// Has the rival's patience (setRivalPatience).
            bool patient{false};
            /// Created at its first turn (the explorer), so that a race it never joins draws
            /// the same random numbers as a race without it: `create` makes the planner.
            std::function<Entrant()> create;
        };
        /// The first turn of a race, in calls into the world (doubling each round).
        static constexpr std::uint64_t kFirstTurn = 128;
        /// The part of the run time every other entrant spends without a path before the
        /// explorer joins: on the route study's fresh maps the median first path takes about
        /// 2 ms of a 50 ms run time, and on OMPL's hypercube corridor the others never find one.
        static constexpr double kExplorerWait = 0.25;

        Entrant makeEntrant(const ompl::base::PlannerAllocator &allocator, const std::string &name,
                            const ompl::base::State *start, const ompl::base::State *goal) const;
        /// Rounds of turns of the entrants (one alone runs unbounded) until each is done; every
        /// path found is reduced, improved and appended to `out` at once.
        void race(const std::vector<Entrant *> &entrants, std::size_t reduceAbove,
                  const ompl::base::PlannerTerminationCondition &ptc, const PathImprover &improve,
                  std::vector<ompl::geometric::PathGeometric> &out);
        /// One turn of \p e (bounded by \p turn calls when \p racing entrants are left).
        void takeTurn(Entrant &e, const std::vector<Entrant *> &entrants, std::size_t racing, std::uint64_t turn,
                      std::size_t reduceAbove, const ompl::base::PlannerTerminationCondition &ptc,
                      const PathImprover &improve, std::vector<ompl::geometric::PathGeometric> &out);
        static bool anyFound(const std::vector<Entrant *> &entrants);
        /// Whether every entrant but \p self has spent kExplorerWait of the run time (or is done).
        bool othersSpent(const std::vector<Entrant *> &entrants, const Entrant *self) const;

        ompl::base::SpaceInformationPtr si_;
        ompl::base::OptimizationObjectivePtr opt_;
        ompl::base::PlannerAllocator allocator_;
        std::string plannerName_;
        unsigned int runs_{8};
        double runTime_{0.25};
        unsigned int giveUpAfter_{0};
        ompl::base::PlannerPtr lastPlanner_;
        ompl::base::ProblemDefinitionPtr lastProblem_;
        ompl::base::PlannerAllocator rivalAllocator_;
        std::string rivalName_;
        std::shared_ptr<std::atomic<std::uint64_t>> counter_;
        ompl::base::PlannerAllocator explorerAllocator_;
        std::string explorerName_;
        std::function<void(const ompl::geometric::PathGeometric &)> onFound_;
        double rivalPatience_{0.0};
        ompl::base::PlannerPtr rivalPlanner_;
        ompl::base::ProblemDefinitionPtr rivalProblem_;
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
