#pragma once
/// \file CornerFillet.h
/// \brief Rounding a path's corners with circular arcs of a minimum turning radius: what a
/// waypoint path needs to meet a curvature limit (objectives::TermKind::Curvature), which no
/// polyline with corners sharper than about 14 degrees meets (docs/objectives.md, the window).
///
/// Each corner p between the legs a-p and p-b becomes the arc of radius r tangent to both legs, at
/// distance r tan(theta / 2) from p on each (theta: the turn), sampled so that consecutive points
/// are at most a chord apart: the windowed curvature of the rounded path is then 1 / r on the arc
/// and less where it meets the legs. A leg shared by two corners is shared in proportion to what
/// each asks; a corner that gets less turns on a smaller arc (still a smaller violation than the
/// corner's). The arc lies inside the corner, so it may leave the free space. Before the arcs are
/// drawn, such corners are remedied where the motion validator allows: two corners on a leg too
/// short for both arcs merge where their outer legs meet (when they turn opposite ways, a kink, one
/// of them is dropped instead); a corner whose arc cuts into an obstacle moves out along its
/// bisector (a detour between points on its legs, or with its whole legs); a corner in a gap
/// between two obstacles' corners is split in two, so that the path crosses the gap straight. The
/// corners are remedied from the path's start and, where arcs stay blocked, from its end (two
/// corners that both need room compete for their leg); the order that blocks fewer arcs is kept. A
/// corner none of this helps is kept sharp, and so is one that turns too little to break the limit
/// (an arc there would only move a taut path off the lines its motions were checked on).
/// Real-vector spaces only (a straight motion there is the segment itself); the arc of a corner
/// lies in the plane of its legs, so any dimension works. For a horizontal limit (a 3-D path's
/// curvature in the x-y plane) the geometry is that of the first two coordinates: the arc is
/// drawn in the x-y plane, and the other coordinates (the altitude) follow the legs, changing
/// linearly along the arc from one tangent point to the other. The arc is shorter than the
/// corner it replaces, so there the path climbs a little more steeply (by 2 tan(theta / 2) /
/// theta, 1.27 at a right angle).

#include <cstddef>
#include <vector>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_mcoa
{
    /// The arcs a fillet draws.
    struct FilletSpec
    {
        double radius{0};      ///< the arcs' radius (0: nothing to round)
        double chord{0};       ///< the longest distance between consecutive points of an arc
        std::size_t plane{0};  ///< the arcs' plane: the first `plane` coordinates (0: all)

        bool active() const
        {
            return radius > 0 && chord > 0;
        }
    };

    /// The objective's fillet: the minimum radius of its curvature term times kFilletMargin (so
    /// that a sampled arc meets the limit with its tolerance), the term's window as the chord, the
    /// x-y plane (plane 2) for a horizontal term; inactive without such a term or when the
    /// objective is not an objectives::PathObjective.
    FilletSpec filletSpec(const ompl::base::OptimizationObjective &objective);
    /// How much larger than the objective's minimum radius the arcs are.
    constexpr double kFilletMargin = 1.05;

    /// The points from the tangent point on a-p to the one on p-b, on the arc of radius at most
    /// spec.radius tangent to both legs (less when \p allowance, the tangent length the legs can
    /// give, is shorter than what the radius asks). Empty when the legs are collinear or a leg
    /// has no length. Points are vectors of the space's coordinates.
    std::vector<std::vector<double>> cornerArc(const std::vector<double> &a, const std::vector<double> &p,
                                               const std::vector<double> &b, double allowance, const FilletSpec &spec);

    /// How far inside the corner the middle of cornerArc()'s arc lies (0 without an arc).
    double arcDepth(const std::vector<double> &a, const std::vector<double> &p, const std::vector<double> &b,
                    double allowance, const FilletSpec &spec);

    /// Every corner of \p path rounded (see the file comment) whose arc the motion validator
    /// accepts; the others kept. Stops rounding once \p ptc is true. Returns the number of
    /// corners rounded (0: the path is unchanged). Does nothing outside real-vector spaces. The
    /// arcs and the motions that replace dropped points are checked; the straight pieces between
    /// arcs lie on the legs and are not checked again, so a caller checks the result
    /// (PathGeometric::check) as it would any path it did not make valid itself.
    std::size_t filletCorners(ompl::geometric::PathGeometric &path, const FilletSpec &spec,
                              const ompl::base::PlannerTerminationCondition &ptc);
}  // namespace ompl_mcoa
