#pragma once
/// \file PlannerRunner.h
/// \brief Runs an OMPL planner between the search's endpoints for the pipeline: the first-path
/// race, the rescue's fallback planners and a restart's new route all come from here.
///
/// A run is a WarmStart (WarmStart.h): the planner's runs, the first one raced against the
/// roadmap and the explorer when asked, each path reported as the best at once as the planner
/// returned it, then reduced, refined (Refinement) and reported again when better.

#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/GenericParam.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/pipeline/SearchContext.h"

namespace ompl_mcoa
{
    class PlannerRunner
    {
    public:
        /// Seconds the fallback planners' first round takes at least (each round four times the
        /// last), and the race roadmap's patience while no entrant has a path: OMPL's PRM needs
        /// about 0.15 s for the HypercubeBenchmark corridor in 6-D, so a short warm_start_time
        /// must not cut the first try short too.
        static constexpr double kFirstFallbackTime = 0.25;

        struct Settings
        {
            /// Race a roadmap against the first run (warm_start_roadmap).
            bool roadmap{true};
            /// The roadmap of the race (a planner of OmplPlanners.h): a feasibility roadmap,
            /// SerialPRM (the portfolio: SerialPRMstar, which its roadmap co-planner goes on with).
            std::string roadmapPlanner{"SerialPRM"};
            /// The explorer that joins a race without a path (warm_start_explorer; "off": none).
            std::string explorer{"BKPIECE1"};
            /// OMPL's "range" of every planner run (0: each planner's default).
            double range{0.0};
            /// The counted runs plan on the counted objective too (co_planner_costs).
            bool countCosts{false};
        };

        /// The paths of a run, and the roadmap that ran (the rival, or the planner itself when it
        /// is the roadmap planner) with its problem, so that a roadmap co-planner can go on with it.
        struct Runs
        {
            std::vector<ompl::geometric::PathGeometric> paths;
            ompl::base::PlannerPtr roadmap;
            ompl::base::ProblemDefinitionPtr roadmapPdef;
        };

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

        /// `runs` runs of planner \p name of at most \p runTime each, stopping after a first run
        /// that found nothing when \p giveUpAtOnce; with \p race the first run races the roadmap
        /// and the explorer. Paths on ctx.si, in the order found.
        Runs run(SearchContext &ctx, const std::string &name, unsigned int runs, double runTime, bool giveUpAtOnce,
                 const ompl::base::PlannerTerminationCondition &ptc, bool race = false) const;

    private:
        Settings settings_;
    };
}  // namespace ompl_mcoa
