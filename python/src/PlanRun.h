#pragma once
/// \file PlanRun.h
/// \brief One planning run from Python, the way mcoa_plan makes it: OMPL's generator seeded, the
/// scenario's setup, the planner built from its spec and settings (programs::buildPlanner), solved
/// under a time limit (and the planner's own budget) or Ctrl-C, then measured as the programs
/// measure a path (programs::PathMeter, pathCost, recordPlannerRun).

#include <cstdint>

#include "Common.h"
#include "ompl_mcoa/programs/PlannerBuilder.h"
#include "ompl_mcoa/programs/PlannerSpec.h"
#include "ompl_mcoa/worlds/Scenario.h"

namespace ompl_mcoa::python
{
    struct PlanRequest
    {
        programs::PlannerSpec spec;
        programs::PlannerSettings settings;
        std::uint64_t seed{1};
        double seconds{1};         ///< the time limit
        double optimumSeconds{1};  ///< how long the world's exact optimum may take (after the run)
    };

    /// Plans (GIL released; the caller holds it) and returns the run as a dict: planner, scenario,
    /// seed, solved, exact, interrupted, path (states x world coordinates), cost, length, time,
    /// evaluations, iterations, stop_reason, quality, terms (UAV worlds: J1..J4), properties,
    /// optimum, ratio, convergence.
    py::dict planRun(const worlds::ScenarioPtr &scenario, const PlanRequest &request);

    /// Scores a path given as rows of world coordinates (the planners' paths, PlanResult.path) as
    /// the programs score a run's path (programs::PathMeter under the scenario's own objective):
    /// the quality dict of planRun (cost, within_limits, terms, correct, ...) and, in UAV worlds,
    /// J1..J4. ValueError for a path of fewer than 2 states or of the wrong width.
    py::dict scorePath(const worlds::ScenarioPtr &scenario, py::handle points);
}  // namespace ompl_mcoa::python
