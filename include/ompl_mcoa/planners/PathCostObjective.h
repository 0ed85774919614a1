#pragma once
/// \file PathCostObjective.h
/// \brief An optional interface for OMPL optimization objectives whose cost needs more than two
/// consecutive states (turning angles, climb angles, curvature).
///
/// OMPL's OptimizationObjective is additive over motions: motionCost(s1, s2). A cost such as
/// "sum of turning angles" needs three states at a time and cannot be written that way. An
/// objective that derives from both ompl::base::OptimizationObjective and PathCostObjective tells
/// the waypoint planners of this library to call pathCost() on the whole path instead of
/// summing motion costs:
///
/// \code
/// class TurnObjective : public ompl::base::OptimizationObjective, public ompl_mcoa::PathCostObjective
/// {
///     ... stateCost / motionCost for OMPL's own planners (an additive approximation) ...
///     ompl::base::Cost pathCost(const std::vector<const ompl::base::State *> &states) const override;
/// };
/// \endcode
///
/// The planners find the interface with dynamic_cast on the problem's objective, so a
/// MultiOptimizationObjective wrapping such an objective does not expose it: implement it on
/// the combined objective itself when combining. The returned cost is compared through the
/// objective (isCostBetterThan), exactly like an additive cost.

#include <vector>

#include <ompl/base/Cost.h>
#include <ompl/base/State.h>

namespace ompl_mcoa
{
    class PathCostObjective
    {
    public:
        virtual ~PathCostObjective() = default;

        /// Cost of the whole path states[0] -> states[1] -> ... -> states.back() (start and goal
        /// included), in the objective's own cost order. Must be const and thread-safe: it is
        /// called from evaluation threads.
        virtual ompl::base::Cost pathCost(const std::vector<const ompl::base::State *> &states) const = 0;
    };
}  // namespace ompl_mcoa
