/// \file PathRefiner.cpp
/// \brief Grid corner-visibility refinement (the generic tautening is the planner layer's,
/// planners/PathPolish.h).

#include "ompl_mcoa/worlds/grid/PathRefiner.h"

#include "CornerGraph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace ompl_mcoa::worlds::grid
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        double pointSegmentDistance(const Point &p, const Point &a, const Point &b)
        {
            const double dx = b[0] - a[0], dy = b[1] - a[1];
            const double L2 = dx * dx + dy * dy;
            double t = L2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / L2 : 0.0;
            t = std::clamp(t, 0.0, 1.0);
            return std::hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dy));
        }

        using detail::CornerNode;

        GridPath corridorPass(const GridValidity &v, const std::vector<Point> &path, double corridor,
                              const std::function<bool()> &stop)
        {
            const GridMap &g = v.map();
            std::vector<CornerNode> nodes;
            nodes.push_back({path.front()});
            nodes.push_back({path.back()});
            for (std::size_t i = 1; i + 1 < path.size(); ++i)
                nodes.push_back({path[i]});
            // Convex corners near the path: scan the cells of each segment's bounding box grown by
            // the corridor.
            std::vector<char> seen(static_cast<std::size_t>(g.width() + 1) * static_cast<std::size_t>(g.height() + 1),
                                   0);
            for (std::size_t i = 1; i < path.size(); ++i)
            {
                const Point &a = path[i - 1], &b = path[i];
                const long k0 = std::max(0L, static_cast<long>(std::floor(std::min(a[0], b[0]) - corridor)));
                const long k1 =
                    std::min<long>(g.width(), static_cast<long>(std::ceil(std::max(a[0], b[0]) + corridor)));
                const long m0 = std::max(0L, static_cast<long>(std::floor(std::min(a[1], b[1]) - corridor)));
                const long m1 =
                    std::min<long>(g.height(), static_cast<long>(std::ceil(std::max(a[1], b[1]) + corridor)));
                for (long m = m0; m <= m1; ++m)
                    for (long k = k0; k <= k1; ++k)
                    {
                        const std::size_t id = static_cast<std::size_t>(m) * static_cast<std::size_t>(g.width() + 1) +
                                               static_cast<std::size_t>(k);
                        if (seen[id])
                            continue;
                        CornerNode cn;
                        if (!detail::convexCornerAt(g, k, m, cn))
                        {
                            seen[id] = 1;
                            continue;
                        }
                        if (pointSegmentDistance(cn.p, a, b) > corridor)
                            continue;
                        seen[id] = 1;
                        nodes.push_back(cn);
                    }
            }
            return detail::shortestThroughNodes(v, nodes, stop);
        }
    }  // namespace

    GridPath refineThroughCorners(const GridValidity &validity, const std::vector<Point> &path, double corridor,
                                  unsigned int maxPasses, const std::function<bool()> &stop)
    {
        GridPath best;
        if (path.size() < 2)
            return best;
        for (std::size_t i = 1; i < path.size(); ++i)
            if (!validity.segmentValid(path[i - 1][0], path[i - 1][1], path[i][0], path[i][1]))
                return best;  // not a valid input: nothing to refine
        best.points = path;
        best.length = polylineLength(path);
        for (unsigned int pass = 0; pass < maxPasses; ++pass)
        {
            GridPath next = corridorPass(validity, best.points, corridor, stop);
            if (!next.found() || !(next.length < best.length - 1e-12))
                break;
            best = std::move(next);
        }
        return best;
    }

    bool refineThroughCorners(const GridValidity &validity, og::PathGeometric &path, double corridor,
                              unsigned int maxPasses, const std::function<bool()> &stop)
    {
        std::vector<Point> pts;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const double *x = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
            pts.push_back({x[0], x[1]});
        }
        const GridPath r = refineThroughCorners(validity, pts, corridor, maxPasses, stop);
        if (!r.found() || !(r.length < polylineLength(pts)))
            return false;
        og::PathGeometric out(path.getSpaceInformation());
        auto *s = path.getSpaceInformation()->allocState();
        for (const auto &p : r.points)
        {
            auto *rv = s->as<ob::RealVectorStateSpace::StateType>();
            rv->values[0] = p[0];
            rv->values[1] = p[1];
            out.append(s);
        }
        path.getSpaceInformation()->freeState(s);
        path = out;
        return true;
    }
}  // namespace ompl_mcoa::worlds::grid
