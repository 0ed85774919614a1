#pragma once
/// \file Endpoints.h
/// \brief The ends of a metaheuristic planner's search, and what it reports without a valid path.
///
/// Several starts or goals: every valid start and up to kGoalSamples goal samples are collected
/// on the first solve(); the (start, goal) pair whose straight line ranks best (feasible first,
/// then by cost, else by invalid fraction) is optimised.

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/StateEncoder.h"
#include "ompl_mcoa/planners/WaypointProblem.h"

namespace ompl_mcoa
{
    struct Endpoints
    {
        /// Goal samples collected on a fresh search, and the attempts to draw them.
        static constexpr unsigned kGoalSamples = 10;
        static constexpr unsigned kGoalSampleAttempts = 100;

        std::vector<const ompl::base::State *> starts;
        std::vector<ompl::base::ScopedState<>> goals;

        /// Every valid start and the goal samples available now (a goal that cannot sample yet
        /// but could later is waited for under \p ptc). The status to return when there is none
        /// of either (logged under \p name), else UNKNOWN.
        ompl::base::PlannerStatus collect(ompl::base::PlannerInputStates &pis,
                                          const ompl::base::SpaceInformationPtr &si,
                                          const ompl::base::GoalSampleableRegion &goal,
                                          const ompl::base::PlannerTerminationCondition &ptc, const std::string &name);

        /// The problem of the pair whose straight line ranks best. Throws what WaypointProblem
        /// throws.
        std::unique_ptr<WaypointProblem> choose(const ompl::base::SpaceInformationPtr &si,
                                                const ompl::base::OptimizationObjectivePtr &opt,
                                                const std::shared_ptr<const StateEncoder> &encoder,
                                                std::size_t waypoints, const std::string &name) const;
    };

    /// The longest valid prefix of \p candidate, cut where it comes nearest the goal (every cut
    /// point re-checked with checkMotion); its distance to the goal in \p distance.
    ompl::geometric::PathGeometric approximatePath(const ompl::base::SpaceInformationPtr &si,
                                                   const ompl::geometric::PathGeometric &candidate,
                                                   const ompl::base::GoalSampleableRegion &goal, double &distance);
}  // namespace ompl_mcoa
