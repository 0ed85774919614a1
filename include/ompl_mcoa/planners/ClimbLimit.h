#pragma once
/// \file ClimbLimit.h
/// \brief Meeting a hard climb limit (objectives::TermKind::Climb) by changing a path's
/// altitudes alone: what the corner rounding (CornerFillet.h) is for a turning radius.
///
/// With the horizontal positions kept, a path meets a climb angle limit when every segment
/// climbs or descends at most tan(limit) times its horizontal length. liftToClimbLimit() gives
/// the path the least altitude profile above its own that does (each state at the highest of
/// every state's altitude less tan(limit) times their horizontal distance along the path): a
/// valley is filled and a climb starts earlier, so the path stays as high above the ground as
/// it was. Start and goal keep their altitudes; a state above what they can reach within the
/// limit comes down to that reach. Raised segments lie above the ones they replace, so they
/// clear what lay below those; the result is checked as any changed path is (Refinement), since
/// a lowered state or an obstacle above the path may make it invalid.

#include <ompl/base/OptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_mcoa
{
    /// The limit of the objective's hard climb term in radians (PathTerm::limitValue()); 0 when
    /// it has none (or is not an objectives::PathObjective).
    double hardClimbLimit(const ompl::base::OptimizationObjective &objective);

    /// Sets the altitudes (the third coordinate) of \p path's interior states to the profile of
    /// the file comment for a limit of \p limit radians, in (0, pi / 2), the slope tan(limit) as
    /// in the climb term (objectives::climbExcess). Returns whether the path
    /// changed; false, with the path unchanged, when it already meets the limit, outside
    /// real-vector spaces of at least 3 dimensions, or when the goal is beyond the start's reach
    /// (then no altitudes meet the limit on these horizontal positions).
    bool liftToClimbLimit(ompl::geometric::PathGeometric &path, double limit);
}  // namespace ompl_mcoa
