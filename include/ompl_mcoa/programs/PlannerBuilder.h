#pragma once
/// \file PlannerBuilder.h
/// \brief A configured planner for a scenario, built the same way by every program.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <ompl/base/Planner.h>

#include "ompl_mcoa/programs/PlannerSpec.h"
#include "ompl_mcoa/worlds/Scenario.h"

namespace ompl_mcoa::programs
{
    /// What a program's options set on a metaheuristic planner; unset fields keep the planner's
    /// defaults. OMPL planners take none of them (only their spec's parameters).
    struct PlannerSettings
    {
        std::optional<unsigned> population;  ///< population_size
        std::optional<unsigned> iterations;  ///< iterations (the paper budget's T)
        std::optional<unsigned> waypoints;   ///< waypoints
        std::optional<std::uint64_t> seed;   ///< the optimizer's seed
        std::string warmStart;               ///< warm_start; empty: the planner's default
        /// Install the scenario's path refiner (Scenario::pathRefiner(), e.g. the grids' corner
        /// refinement), as mcoa_plan does by default (docs/grid.md).
        bool worldRefiner{false};
        /// > 0: the equal-evaluation budget: max_evaluations = N, and unless the spec sets
        /// `iterations` the schedule T = scheduleFor(planner, paperIterations, N).
        std::size_t evaluationBudget{0};
        std::size_t paperIterations{1000};
    };

    /// Builds spec.name for \p si: the settings first, then the spec's parameters (so a spec
    /// overrides an option), then the evaluation budget's schedule, then the memory check of
    /// the search (checkSearchMemory with the largest waypoint count the planner may use).
    /// The planner's name is left as the planner sets it. Throws BadInput.
    ompl::base::PlannerPtr buildPlanner(const PlannerSpec &spec, const worlds::Scenario &scenario,
                                        const ompl::base::SpaceInformationPtr &si, const PlannerSettings &settings);
}  // namespace ompl_mcoa::programs
