#pragma once
/// \file PathGeometry.h
/// \brief The geometry the whole-path objectives measure: the positions of a path's states (read
/// through the state space, for any real-vector, SE2, SE3 or Dubins-like space) as a polyline with
/// its arc length, and the per-vertex quantities of docs/objectives.md (turning angle over a leg,
/// windowed curvature, climb, angle over length).
///
/// Windowed quantities. A path's states may be far apart (8 waypoints) or dense (a B-spline
/// smoothed or a Dubins path interpolated every few centimetres). A turn measured between the
/// two segments at a vertex depends on that resolution: a 90 degree corner split into two
/// vertices a millimetre apart turns 45 degrees at each. So a turn and a curvature are measured
/// over a window w of arc length: at vertex i, the incoming direction is p_i - a and the
/// outgoing one b - p_i, with a (b) the first vertex at least w before (after) p_i along the
/// path when it is at most 2w away, else the point exactly w away on the polyline (clamped to
/// the path's ends). For a polyline whose legs are all longer than 2w this is exactly the angle
/// between its segments; a dense path no longer hides a corner behind many small turns; and the
/// windowed Menger curvature (the circle through a, p_i, b) of a path sampled on a circle of
/// radius R is 1/R whatever w (a, p_i and b are then points of the circle). w = 0 gives the
/// plain per-vertex quantities (the neighbouring distinct vertices).

#include <cstddef>
#include <vector>

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>

namespace ompl_mcoa::objectives
{
    /// Reads the position of a state: all coordinates of a RealVectorStateSpace, or of the first
    /// component of a compound space when that component is a RealVectorStateSpace (SE2, SE3,
    /// Dubins, Reeds-Shepp, OMPL 2's Owen and Vana spaces, user compounds built that way).
    class PositionReader
    {
    public:
        /// Throws std::invalid_argument naming the space when it has no such position part, or
        /// when the position has fewer than 2 coordinates (a turn needs a plane).
        explicit PositionReader(const ompl::base::StateSpacePtr &space);

        std::size_t dimension() const
        {
            return dimension_;
        }
        /// The position's coordinates (a pointer into the state).
        const double *position(const ompl::base::State *state) const;
        double *position(ompl::base::State *state) const
        {
            return const_cast<double *>(position(static_cast<const ompl::base::State *>(state)));
        }
        /// The RealVectorStateSpace that holds the position (its bounds are the position's).
        const ompl::base::StateSpace *positionSpace() const
        {
            return positionSpace_;
        }

    private:
        std::vector<unsigned int> components_;  ///< compound component indices down to the vector
        std::size_t dimension_{0};
        ompl::base::StateSpacePtr space_;  ///< kept alive: positionSpace_ points into it
        const ompl::base::StateSpace *positionSpace_{nullptr};
    };

    /// A path's positions with consecutive duplicates dropped (a zero-length segment has no
    /// direction) and the cumulative arc length.
    class Polyline
    {
    public:
        Polyline(const PositionReader &reader, const std::vector<const ompl::base::State *> &states);
        /// From points given directly (dim coordinates each, row by row); for tests and tools.
        Polyline(std::size_t dim, const std::vector<double> &points);

        std::size_t size() const
        {
            return arc_.size();
        }
        std::size_t dimension() const
        {
            return dim_;
        }
        const double *point(std::size_t i) const
        {
            return points_.data() + i * dim_;
        }
        /// Arc length from the start to vertex i.
        double arc(std::size_t i) const
        {
            return arc_[i];
        }
        double length() const
        {
            return arc_.empty() ? 0.0 : arc_.back();
        }
        /// The point at arc length s (clamped to [0, length()]) into out[0..dimension()); `hint`
        /// is a segment index to start the search from (updated), so that monotone queries are
        /// O(1) each.
        void pointAt(double s, double *out, std::size_t &hint) const;

    private:
        void add(const double *p);
        std::size_t dim_;
        std::vector<double> points_;
        std::vector<double> arc_;
    };

    /// One interior vertex of a polyline, measured over a window.
    struct VertexMeasure
    {
        double turn{0};       ///< angle between the incoming and outgoing directions, radians [0, pi]
        double curvature{0};  ///< Menger curvature of the three window points (1 / circle radius)
        double share{0};      ///< the vertex's arc length: half of its two segments
    };

    /// Measures every interior vertex (1 .. size() - 2) over window w >= 0 (0: the neighbouring
    /// vertices). `horizontal`: in the plane of the first two coordinates (a 3-D path's turn as
    /// a heading change; a vertical direction then turns by 0).
    std::vector<VertexMeasure> measureVertices(const Polyline &line, double window, bool horizontal);

    /// The largest windowed curvature of a vertex (0 without interior vertices). Bench-MR's
    /// maximum curvature is the circle through path points at least 0.3 apart: window 0.3.
    double maxCurvature(const Polyline &line, double window);

    /// Bench-MR's angle over length (AOL): the sum of the angles between consecutive segments
    /// divided by the length (radians per unit length); 0 for a path of length 0. Bench-MR
    /// measures the yaw in the plane; here the angle is in the position's own dimension.
    double angleOverLength(const Polyline &line);

    /// Sum over segments of max(0, |dz| - tan(limit) * h): the altitude that the segments climb
    /// or descend beyond the climb angle `limit` (radians), with z the third coordinate and h
    /// the horizontal length. Needs dimension() >= 3.
    double climbExcess(const Polyline &line, double limit);

    /// The largest |climb angle| of a segment (radians); 0 for a path without segments.
    double maxClimbAngle(const Polyline &line);
}  // namespace ompl_mcoa::objectives
