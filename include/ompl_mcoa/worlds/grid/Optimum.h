#pragma once
/// \file Optimum.h
/// \brief The true shortest path on a grid map under the exact validity model, and the
/// classical 8-connected grid baseline.

#include <array>
#include <functional>
#include <limits>
#include <vector>

#include "ompl_mcoa/worlds/grid/GridValidity.h"

namespace ompl_mcoa::worlds::grid
{
    using Point = std::array<double, 2>;  ///< (x, y) in the map plane (y down)

    /// A polyline and its length; length is +infinity and points empty when no path exists.
    /// `stopped`: the search was stopped before it finished (its stop predicate answered true);
    /// then the length is NaN and points empty: not known, which is not "no path".
    struct GridPath
    {
        double length = std::numeric_limits<double>::infinity();
        std::vector<Point> points;
        bool stopped = false;
        bool found() const
        {
            return !points.empty();
        }
    };

    /// Length of a polyline.
    double polylineLength(const std::vector<Point> &points);

    /// The convex corners of the walls: grid vertices with exactly one blocked cell among the
    /// four around them (outside the map counts as blocked, so no border vertex is one).
    std::vector<Point> convexCorners(const GridMap &map);

    /// Exact any-angle shortest path from \p start to \p goal: A* (Euclidean heuristic) over
    /// the visibility graph of start, goal and the convex corners, edges tested with the same
    /// exact segment check as the planners see. Edges that are not tangent at a corner (the line
    /// would cut through the corner's blocked cell) are skipped: no shortest path uses them.
    /// Visibility is evaluated lazily, only from expanded nodes. \p stop (may be empty) is asked
    /// at every step of the searches (and every 1024 cells of the 8-connected bound); when it
    /// answers true the result is marked `stopped` (the cost grows about with corners squared:
    /// minutes on a 1024 x 1024 map, docs/grid.md).
    GridPath anyAngleShortestPath(const GridValidity &validity, const Point &start, const Point &goal,
                                  const std::function<bool()> &stop = {});

    /// 8-connected A* between cell centres, moves of length 1 and sqrt(2), no corner cutting
    /// (a diagonal move needs both orthogonal neighbours free), as MovingAI .scen optima are
    /// computed. Points are cell centres; infinite length when unreachable. \p stop as above.
    GridPath octileShortestPath(const GridMap &map, int startCol, int startRow, int goalCol, int goalRow,
                                const std::function<bool()> &stop = {});
}  // namespace ompl_mcoa::worlds::grid
