#pragma once
/// \file Schedule.h
/// \brief The schedule length T for an equal-evaluation budget, one rule for every program.
///
/// The optimizers' schedules are set by T (MCOA's C = 2 - t/T, GWO's a = 2 - 2t/T, ...), while a
/// fair comparison gives every optimizer the same number N of fitness evaluations. T is chosen
/// so that the schedule ends when the budget does: a pilot run of the optimizer as configured
/// (seed kPilotSeed, T = paperIterations, at most kPilotEvaluations evaluations, not reported)
/// measures the initial evaluations e0 and the mean evaluations per iteration e over the
/// iterations it completed, and T = max(1, floor((N - e0) / e)).

#include <cstddef>
#include <cstdint>

#include "ompl_mcoa/optim/Algorithm.h"
#include "ompl_mcoa/optim/Problem.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"

namespace ompl_mcoa::programs
{
    constexpr std::uint64_t kPilotSeed = 0;
    constexpr std::size_t kPilotEvaluations = 200000;

    /// T for \p evaluations on \p problem: a pilot run of a copy of \p configured (its name,
    /// population and every parameter that differs from the optimizer's defaults).
    std::size_t scheduleFor(const optim::Algorithm &configured, const optim::Problem &problem,
                            std::size_t paperIterations, std::size_t evaluations);

    /// T for a MetaheuristicPlanner as configured (its optimizer, population size and waypoint
    /// count): the pilot runs on a sphere over the planner's search box (the same dimension and
    /// bounds as its waypoint problem, minimum off-centre), which costs the same evaluations per
    /// iteration for all but the most problem-dependent update rules and needs no collision
    /// checks. The planner's space must be set up (SpaceInformation::setup()).
    std::size_t scheduleFor(const MetaheuristicPlanner &planner, std::size_t paperIterations, std::size_t evaluations);
}  // namespace ompl_mcoa::programs
