#pragma once
/// \file CornerGraph.h
/// \brief Internal to the grid world: convex wall corners and the A* over their exact
/// visibility, shared by the exact optimum (Optimum.cpp: every corner) and the corner
/// refinement (PathRefiner.cpp: the corners near a path).

#include <functional>
#include <vector>

#include "ompl_mcoa/worlds/grid/GridMap.h"
#include "ompl_mcoa/worlds/grid/GridValidity.h"
#include "ompl_mcoa/worlds/grid/Optimum.h"

namespace ompl_mcoa::worlds::grid::detail
{
    /// A node of the visibility graph: a path point (qx = qy = 0) or a convex corner with the
    /// direction of its one blocked cell from the vertex.
    struct CornerNode
    {
        Point p;
        int qx{0}, qy{0};
    };

    /// The vertex (k, m) is a convex corner when exactly one of its four cells is blocked
    /// (outside the map counts as blocked); then `out` is that corner.
    inline bool convexCornerAt(const GridMap &g, long k, long m, CornerNode &out)
    {
        const bool a = g.blocked(k - 1, m - 1), b = g.blocked(k, m - 1);
        const bool c = g.blocked(k - 1, m), d = g.blocked(k, m);
        if (int(a) + int(b) + int(c) + int(d) != 1)
            return false;
        out.p = {static_cast<double>(k), static_cast<double>(m)};
        out.qx = (a || c) ? -1 : 1;
        out.qy = (a || b) ? -1 : 1;
        return true;
    }

    /// A shortest path bends at a corner only along a line tangent to the corner's blocked cell:
    /// false when direction (dx, dy) points strictly into that cell's quadrant or its opposite.
    inline bool tangent(const CornerNode &n, double dx, double dy)
    {
        if (n.qx == 0)
            return true;
        const int sx = dx > 0 ? 1 : (dx < 0 ? -1 : 0), sy = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
        if (sx == 0 || sy == 0)
            return true;
        return !((sx == n.qx && sy == n.qy) || (sx == -n.qx && sy == -n.qy));
    }

    /// A* from nodes[0] to nodes[1] over the nodes' exact mutual visibility (tangent edges
    /// only). An empty path when nodes[1] cannot be reached. \p stop (may be empty) is asked
    /// before every expansion; when it answers true the search ends with an empty path marked
    /// `stopped`.
    GridPath shortestThroughNodes(const GridValidity &validity, const std::vector<CornerNode> &nodes,
                                  const std::function<bool()> &stop = {});
}  // namespace ompl_mcoa::worlds::grid::detail
