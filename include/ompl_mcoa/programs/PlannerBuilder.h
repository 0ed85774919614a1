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
        /// schedules: 1 under an iteration budget (the run ends after `iterations`); unset: the
        /// planner's default (as many as the time allows).
        std::optional<unsigned> schedules;
        std::optional<unsigned> waypoints;            ///< waypoints
        std::optional<std::uint64_t> seed;            ///< the optimizer's seed
        std::string warmStart;                        ///< warm_start; empty: the planner's default
        std::string warmStartOption{"--warm-start"};  ///< how the caller names warmStart in messages
        /// Install the scenario's path refiner (Scenario::pathRefiner(), e.g. the grids' corner
        /// refinement), as mcoa_plan does by default (docs/grid.md).
        bool worldRefiner{false};
        /// > 0: the equal-evaluation budget: max_evaluations = N, and unless the spec sets
        /// `iterations` the schedule T = scheduleFor(planner, paperIterations, N).
        std::size_t evaluationBudget{0};
        std::size_t paperIterations{1000};
    };

    /// Throws BadInput when \p spec is one of OMPL's planners and \p option (a setting only the
    /// metaheuristics have: an iteration or evaluation budget, a warm start) was given:
    /// "OPTION applies to the metaheuristics only; NAME is an OMPL planner (its budget is BUDGET)".
    void refuseForOmplPlanner(const PlannerSpec &spec, const std::string &option, const std::string &budget);

    /// Builds spec.name for \p si: the settings first, then the spec's parameters (so a spec
    /// overrides an option), then the evaluation budget's schedule, then the memory check of
    /// the search (checkSearchMemory). The planner's name is left as the planner sets it.
    /// Throws BadInput.
    ompl::base::PlannerPtr buildPlanner(const PlannerSpec &spec, const worlds::Scenario &scenario,
                                        const ompl::base::SpaceInformationPtr &si, const PlannerSettings &settings);
    /// Refuses, before anything is allocated, a search the planner would refuse when it starts:
    /// population x waypoints x state dimension reals of 8 bytes above kMaxSearchMemoryBytes
    /// (MetaheuristicPlanner.h, the one limit). The message names the figure: "population 10000 x
    /// 8 waypoints x 2 reals per state x 8 bytes = 1280000 bytes (1.2 MiB) exceeds the planner's
    /// limit of 1048576 bytes (1 MiB)". (A warm-start path may still make the planner use more
    /// waypoints, up to max_waypoints; the planner checks that count itself.)
    void checkSearchMemory(std::uint64_t population, std::uint64_t waypoints, std::uint64_t dimension);
}  // namespace ompl_mcoa::programs
