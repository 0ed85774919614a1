#pragma once
/// \file Search.h
/// \brief The pipeline's search stage: the optimizer over the waypoints, in runs restarted on
/// stagnation (optim::Restarts), each run in a box around the best path, until the termination
/// condition, the evaluation budget or the schedules end; the rescue while no valid path exists.
///
/// A run begins from seeds: the first from the first-path stage's paths, the straight line and
/// the user's path; a restart from the refined best path (written back: Lamarckian), a new route
/// of the first-path planner (restart_planner), a co-planner's pending path (the portfolio), and
/// the best fifth of the last run's population. The waypoint count grows when a seed needs more
/// (up to max_waypoints), so that a seed is represented exactly.

#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/GenericParam.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/pipeline/CoPlannerStage.h"
#include "ompl_mcoa/planners/pipeline/FirstPath.h"
#include "ompl_mcoa/planners/pipeline/PlannerRunner.h"
#include "ompl_mcoa/planners/pipeline/Rescue.h"
#include "ompl_mcoa/planners/pipeline/Routes.h"

namespace ompl_mcoa
{
    class SearchStage
    {
    public:
        struct Settings
        {
            /// The optimizer's schedule length T of one schedule (iterations).
            unsigned int iterations{1000};
            /// Evaluations of the whole search across solve() calls (max_evaluations; 0: none).
            unsigned long maxEvaluations{0};
            /// A restart also seeds a new route of the first-path planner (restart_planner; off
            /// in the pure planner, where the roadmap's routes serve better, on in the portfolio:
            /// benchmark/RESULTS.md, "Planner identity (issue 24)").
            bool restartPlanner{false};
            /// Iterations without an improvement of the best valid path that end a run
            /// (restart_stagnation; 0: never).
            unsigned int restartStagnation{3};
            /// The run's box around its seeds, widened by this fraction of the range (seed_box;
            /// 0: the whole box).
            double seedBox{0.05};
            /// With seed_box, the waypoints free in a run (seed_window; 0: all).
            unsigned int seedWindow{2};
            /// The optimizer's frame (frame): line or absolute.
            std::string frame{"line"};
            /// Schedules of `iterations` a solve() runs at most while a valid path exists and the
            /// objective is unsatisfied (schedules; 0: as many as the termination condition
            /// allows, as OMPL's anytime planners run; 1: one, the paper's budget).
            unsigned int schedules{0};
        };
        /// The stages the search calls on, and its progress counters.
        struct Stages
        {
            const FirstPathStage &firstPath;
            const PlannerRunner &runner;
            RescueStage &rescue;
            CoPlannerStage *co;            ///< the portfolio's co-planners (null: none)
            RouteSet *routes;              ///< the routes the search chooses among (null: the best path only)
            const RouteStage *routeStage;  ///< gives more routes at restarts (null: none)
            std::atomic<std::size_t> &evaluations;
        };
        /// Whether a search of this many waypoints fits the planner's memory limit (quietly).
        using Fits = std::function<bool(std::size_t)>;

        Settings &settings()
        {
            return settings_;
        }
        const Settings &settings() const
        {
            return settings_;
        }
        /// Declares the stage's parameters on a planner's ParamSet (messages name \p planner,
        /// which must outlive the parameters, as a planner's name does).
        void declareParams(ompl::base::ParamSet &params, const std::string &planner);

        /// The first run, from the first-path stage's \p paths (and the user's path): the
        /// waypoint count adapted to them, the box around them. Throws what the optimizer's
        /// start throws.
        void begin(SearchContext &ctx, const Stages &stages, const std::vector<ompl::geometric::PathGeometric> &paths,
                   const Fits &fits) const;

        /// Runs the search under \p ptc: UNKNOWN when it ended normally (the caller polishes and
        /// reports), CRASH when the optimizer failed.
        ompl::base::PlannerStatus run(SearchContext &ctx, const Stages &stages,
                                      const ompl::base::PlannerTerminationCondition &ptc, const Fits &fits) const;

        /// A new run seeded with \p paths and the best fifth of the population (the waypoint count
        /// grows when one needs more); false when the optimizer refuses to start.
        bool restartWith(SearchContext &ctx, const std::vector<ompl::geometric::PathGeometric> &paths,
                         const Fits &fits) const;

    private:
        /// One turn of the optimizer: until \p sliceEnd evaluations, the budget, a restart or ptc.
        bool resumeRun(SearchContext &ctx, const Stages &stages, const std::function<bool()> &ask,
                       std::size_t sliceEnd) const;
        /// What follows a turn that did not end the search: a co-planner round, a restart, the
        /// rescue. False when the search is over.
        bool afterTurn(SearchContext &ctx, const Stages &stages, const ompl::base::PlannerTerminationCondition &ptc,
                       const Fits &fits, bool coTurn, std::size_t sliceEnd) const;
        /// The stagnation restart on the routes: the run's best into its route, the route refined,
        /// a new route, the next run on the route RouteSet::next() chooses.
        bool restartOnRoutes(SearchContext &ctx, const Stages &stages,
                             const ompl::base::PlannerTerminationCondition &ptc, const Fits &fits) const;
        /// The seeds of a run on route \p r (carrying the population when it stays on it).
        optim::Restarts::Seeds routeSeeds(const SearchContext &ctx, const RouteSet &routes, std::size_t r,
                                          bool carry) const;
        /// Why the search ended, when it ends with a valid path: the next schedule when there
        /// is one to run (true), else false with ctx.stopReason set.
        bool nextSchedule(SearchContext &ctx, const Stages &stages, const ompl::base::PlannerTerminationCondition &ptc,
                          const Fits &fits) const;
        /// The stagnation restart: the refined best, a new route, a co-planner's pending path.
        bool restartFromPopulation(SearchContext &ctx, const Stages &stages,
                                   const ompl::base::PlannerTerminationCondition &ptc, const Fits &fits) const;
        /// A fresh run from the rescue's paths.
        bool restartFromPaths(SearchContext &ctx, const Stages &stages,
                              const std::vector<ompl::geometric::PathGeometric> &paths, const Fits &fits) const;
        /// Grows the waypoint count when one of \p paths needs more (at most max_waypoints, within
        /// the memory limit); a new problem then.
        void fitWaypoints(SearchContext &ctx, const std::vector<const ompl::geometric::PathGeometric *> &paths,
                          const Fits &fits) const;
        /// The anchor of a new run's box: the best path when the box applies (line frame, the
        /// mode runs planners, a best path exists), else none.
        std::vector<double> anchor(const SearchContext &ctx) const;
        bool startRun(SearchContext &ctx, const optim::Restarts::Seeds &seeds) const;

        Settings settings_;
    };
}  // namespace ompl_mcoa
