#pragma once
/// \file Optimum.h
/// \brief The true shortest path on a grid map under the exact validity model, and the
/// classical 8-connected grid baseline.

#include <array>
#include <limits>
#include <vector>

#include "ompl_mcoa/worlds/grid/GridValidity.h"

namespace ompl_mcoa::worlds::grid
{
    using Point = std::array<double, 2>;  ///< (x, y) in the map plane (y down)

    /// A polyline and its length; length is +infinity and points empty when no path exists.
    struct GridPath
    {
        double length = std::numeric_limits<double>::infinity();
        std::vector<Point> points;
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
    /// Visibility is evaluated lazily, only from expanded nodes.
    GridPath anyAngleShortestPath(const GridValidity &validity, const Point &start, const Point &goal);

    /// 8-connected A* between cell centres, moves of length 1 and sqrt(2), no corner cutting
    /// (a diagonal move needs both orthogonal neighbours free), as MovingAI .scen optima are
    /// computed. Points are cell centres; infinite length when unreachable.
    GridPath octileShortestPath(const GridMap &map, int startCol, int startRow, int goalCol, int goalRow);
}  // namespace ompl_mcoa::worlds::grid
