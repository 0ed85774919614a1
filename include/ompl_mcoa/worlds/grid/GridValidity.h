#pragma once
/// \file GridValidity.h
/// \brief The exact validity model of a grid map and its OMPL StateValidityChecker and
/// MotionValidator.
///
/// Free space is the closure of the free cells less the grid vertices at which two diagonally
/// opposite cells are blocked (outside the map counts as blocked). A point or a segment is valid
/// when it lies wholly in free space. In terms of cells, a segment is invalid when it
///  - meets the open interior of a blocked cell (or leaves the map),
///  - runs along an edge shared by two blocked cells (a seam inside a wall; a map border next to
///    a blocked cell is such an edge), or
///  - touches a vertex shared by two diagonally opposite blocked cells (a pinch corner; a vertex
///    with three blocked cells, the tip of a concave corner, is such a vertex too).
/// Running along the outer edge of a wall, along the map border next to a free cell, or grazing
/// a convex corner (one blocked cell of four) is valid. These are the any-angle rules of the
/// Grid-Based Path Planning Competition, stricter only at the diagonal corner.
///
/// The check is exact for every pair of finite double endpoints: the segment is the real segment
/// between the two doubles, the walk visits the cells it crosses (time proportional to their
/// number) and every decision "does the segment cross the vertical line before the horizontal
/// one, or exactly through their vertex" is an exactly evaluated orientation sign (a floating
/// point filter with an exact expansion-arithmetic fallback), so coincidences with grid lines and
/// vertices are decided correctly, not up to a tolerance.

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>

#include "ompl_mcoa/planners/SegmentSampler.h"
#include "ompl_mcoa/worlds/grid/GridMap.h"

namespace ompl_mcoa::worlds::grid
{
    /// Exact sign of the orientation determinant (bx-ax)(cy-ay) - (by-ay)(cx-ax): +1 when c is
    /// to the left of the directed line a->b (counter-clockwise in a y-up frame), -1 right, 0 on
    /// it. Exact for all finite inputs whose products neither overflow nor underflow.
    int orientationSign(double ax, double ay, double bx, double by, double cx, double cy);

    /// Pure geometry of the validity model, no OMPL types. Cheap to copy (shares the map).
    class GridValidity
    {
    public:
        explicit GridValidity(GridMapPtr map);

        const GridMap &map() const
        {
            return *map_;
        }
        const GridMapPtr &mapPtr() const
        {
            return map_;
        }

        /// Is the point (x, y) in free space? (NaN, infinities and points outside [0,W]x[0,H]
        /// are invalid.)
        bool pointValid(double x, double y) const;

        /// Is the closed segment (x0,y0)-(x1,y1) wholly in free space? Walks the cells it
        /// crosses; if \p cellsVisited is given it receives the number of walk steps.
        bool segmentValid(double x0, double y0, double x1, double y1, std::size_t *cellsVisited = nullptr) const;

        /// Is the grid vertex (k, m) in free space (no two diagonally opposite blocked cells)?
        bool vertexValid(long k, long m) const;

        /// Euclidean distance from (x, y) to the nearest blocked cell (cells outside the map
        /// count as blocked, so it is at most the distance to the map's border); 0 on or outside
        /// the border. Searches square rings of cells outward from the point's cell and stops
        /// when no farther ring can be nearer: time proportional to the clearance squared. With
        /// \p cap: min(clearance, cap), the search stopping at cap (time proportional to cap
        /// squared; the path objectives' clearance band asks no more than its band).
        double clearance(double x, double y, double cap = std::numeric_limits<double>::infinity()) const;

        /// SegmentSampler::invalidSamples for pointValid(): the space's samples, one pointValid()
        /// each (the checker's isValid() without its virtual calls).
        std::size_t invalidSamples(const ompl::base::StateSpace &space, const ompl::base::State *a,
                                   const ompl::base::State *b, std::size_t n, ompl::base::State *probe,
                                   const std::function<void()> &poll) const;

    private:
        bool axisSegmentValid(double fixed, double a0, double a1, bool vertical, std::size_t *steps) const;

        GridMapPtr map_;
    };

    /// OMPL state validity checker for a RealVectorStateSpace(2) whose state is (x, y) in the
    /// map plane (y down, see GridMap.h).
    class GridStateValidityChecker : public ompl::base::StateValidityChecker, public ompl_mcoa::SegmentSampler
    {
    public:
        GridStateValidityChecker(const ompl::base::SpaceInformationPtr &si, GridValidity validity);
        bool isValid(const ompl::base::State *state) const override;
        /// GridValidity::invalidSamples: the count the samples' isValid() would give, faster.
        std::size_t invalidSamples(const ompl::base::StateSpace &space, const ompl::base::State *a,
                                   const ompl::base::State *b, std::size_t n, ompl::base::State *probe,
                                   const std::function<void()> &poll) const override;
        /// GridValidity::clearance() of the state: the distance to the nearest blocked cell.
        double clearance(const ompl::base::State *state) const override;

    private:
        GridValidity validity_;
    };

    /// OMPL motion validator: the straight segment between two states, checked exactly.
    class GridMotionValidator : public ompl::base::MotionValidator
    {
    public:
        GridMotionValidator(const ompl::base::SpaceInformationPtr &si, GridValidity validity);
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        /// On failure, \p lastValid receives a valid state on the segment and its fraction; the
        /// first invalid point is located by bisection to about 1e-9 of the segment.
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        GridValidity validity_;
    };
}  // namespace ompl_mcoa::worlds::grid
