/// \file Optimum.cpp
/// \brief Visibility-graph any-angle optimum and 8-connected A* on grid maps.

#include "ompl_mcoa/worlds/grid/Optimum.h"

#include "ompl_mcoa/worlds/grid/PathRefiner.h"

#include "CornerGraph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>

namespace ompl_mcoa::worlds::grid
{
    double polylineLength(const std::vector<Point> &points)
    {
        double len = 0.0;
        for (std::size_t i = 1; i < points.size(); ++i)
            len += std::hypot(points[i][0] - points[i - 1][0], points[i][1] - points[i - 1][1]);
        return len;
    }

    namespace
    {
        using detail::CornerNode;

        std::vector<CornerNode> cornerNodes(const GridMap &g)
        {
            std::vector<CornerNode> out;
            CornerNode cn;
            for (long m = 0; m <= g.height(); ++m)
                for (long k = 0; k <= g.width(); ++k)
                    if (detail::convexCornerAt(g, k, m, cn))
                        out.push_back(cn);
            return out;
        }
    }  // namespace

    namespace
    {
        // A free cell whose closure holds p and whose centre p sees, or false.
        bool cellOf(const GridValidity &v, const Point &p, int &c, int &r)
        {
            const double fx = std::floor(p[0]), fy = std::floor(p[1]);
            for (int dx = 0; dx <= (p[0] == fx ? 1 : 0); ++dx)
                for (int dy = 0; dy <= (p[1] == fy ? 1 : 0); ++dy)
                {
                    const long cc = static_cast<long>(fx) - dx, rr = static_cast<long>(fy) - dy;
                    if (v.map().free(cc, rr) && v.segmentValid(p[0], p[1], cc + 0.5, rr + 0.5))
                    {
                        c = static_cast<int>(cc);
                        r = static_cast<int>(rr);
                        return true;
                    }
                }
            return false;
        }

        // A valid path start -> its cell centre -> 8-connected A* -> goal's cell centre -> goal,
        // tightened by the corner refinement: an upper bound on the optimum (infinite when none).
        // NaN when stopped.
        double upperBound(const GridValidity &v, const Point &start, const Point &goal,
                          const std::function<bool()> &stop)
        {
            int sc, sr, gc, gr;
            if (!cellOf(v, start, sc, sr) || !cellOf(v, goal, gc, gr))
                return std::numeric_limits<double>::infinity();
            GridPath oct = octileShortestPath(v.map(), sc, sr, gc, gr, stop);
            if (oct.stopped)
                return std::numeric_limits<double>::quiet_NaN();
            if (!oct.found())
                return std::numeric_limits<double>::infinity();
            std::vector<Point> pts{start};
            pts.insert(pts.end(), oct.points.begin(), oct.points.end());
            pts.push_back(goal);
            const GridPath tight = refineThroughCorners(v, pts, 2.0, 2, stop);
            return tight.found() ? tight.length : polylineLength(pts);
        }

        GridPath stoppedPath()
        {
            GridPath p;
            p.length = std::numeric_limits<double>::quiet_NaN();
            p.stopped = true;
            return p;
        }
    }  // namespace

    std::vector<Point> convexCorners(const GridMap &map)
    {
        std::vector<Point> out;
        for (const auto &c : cornerNodes(map))
            out.push_back(c.p);
        return out;
    }

    GridPath anyAngleShortestPath(const GridValidity &validity, const Point &start, const Point &goal,
                                  const std::function<bool()> &stop)
    {
        GridPath result;
        if (!validity.pointValid(start[0], start[1]) || !validity.pointValid(goal[0], goal[1]))
            return result;
        if (validity.segmentValid(start[0], start[1], goal[0], goal[1]))
        {
            result.points = {start, goal};
            result.length = polylineLength(result.points);
            return result;
        }
        std::vector<CornerNode> nodes;
        nodes.push_back(CornerNode{start, 0, 0});
        nodes.push_back(CornerNode{goal, 0, 0});
        // Only corners inside the ellipse |s v| + |v g| <= an upper bound can lie on a shortest
        // path; the bound comes from a valid 8-connected path pulled tight (exactly safe: the
        // tolerance only keeps more corners).
        const double ub = upperBound(validity, start, goal, stop);
        if (std::isnan(ub))
            return stoppedPath();
        const double limit = std::isfinite(ub) ? ub * (1.0 + 1e-9) + 1e-9 : ub;
        for (const auto &c : cornerNodes(validity.map()))
            if (!(std::hypot(c.p[0] - start[0], c.p[1] - start[1]) + std::hypot(c.p[0] - goal[0], c.p[1] - goal[1]) >
                  limit))
                nodes.push_back(c);
        return detail::shortestThroughNodes(validity, nodes, stop);
    }

    GridPath detail::shortestThroughNodes(const GridValidity &validity, const std::vector<CornerNode> &nodes,
                                          const std::function<bool()> &stop)
    {
        GridPath result;
        const std::size_t n = nodes.size();
        const Point goal = nodes[1].p;
        std::vector<double> g(n, std::numeric_limits<double>::infinity());
        std::vector<long> parent(n, -1);
        std::vector<char> closed(n, 0);
        auto h = [&](std::size_t i) { return std::hypot(nodes[i].p[0] - goal[0], nodes[i].p[1] - goal[1]); };
        using Item = std::pair<double, std::size_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
        g[0] = 0.0;
        open.push({h(0), 0});
        while (!open.empty())
        {
            const std::size_t u = open.top().second;
            open.pop();
            if (closed[u])
                continue;
            if (stop && stop())
                return stoppedPath();
            closed[u] = 1;
            if (u == 1)
                break;
            const Point &pu = nodes[u].p;
            for (std::size_t v = 0; v < n; ++v)
            {
                if (closed[v])
                    continue;
                const Point &pv = nodes[v].p;
                const double dx = pv[0] - pu[0], dy = pv[1] - pu[1];
                const double w = std::hypot(dx, dy);
                if (!(g[u] + w < g[v]))
                    continue;
                if (!detail::tangent(nodes[u], dx, dy) || !detail::tangent(nodes[v], dx, dy))
                    continue;
                if (!validity.segmentValid(pu[0], pu[1], pv[0], pv[1]))
                    continue;
                g[v] = g[u] + w;
                parent[v] = static_cast<long>(u);
                open.push({g[v] + h(v), v});
            }
        }
        if (!closed[1])
            return result;
        for (long i = 1; i >= 0; i = parent[static_cast<std::size_t>(i)])
            result.points.push_back(nodes[static_cast<std::size_t>(i)].p);
        std::reverse(result.points.begin(), result.points.end());
        result.length = polylineLength(result.points);
        return result;
    }

    GridPath octileShortestPath(const GridMap &map, int startCol, int startRow, int goalCol, int goalRow,
                                const std::function<bool()> &stop)
    {
        GridPath result;
        if (!map.inside(startCol, startRow) || !map.inside(goalCol, goalRow) || map.blocked(startCol, startRow) ||
            map.blocked(goalCol, goalRow))
            return result;
        const int W = map.width(), H = map.height();
        const std::size_t n = static_cast<std::size_t>(W) * static_cast<std::size_t>(H);
        auto id = [W](int c, int r)
        { return static_cast<std::size_t>(r) * static_cast<std::size_t>(W) + static_cast<std::size_t>(c); };
        const double inf = std::numeric_limits<double>::infinity();
        const double sqrt2 = std::sqrt(2.0);
        std::vector<double> g(n, inf);
        std::vector<long> parent(n, -1);
        std::vector<char> closed(n, 0);
        auto h = [&](int c, int r)
        {
            const double dx = std::abs(c - goalCol), dy = std::abs(r - goalRow);
            return std::max(dx, dy) + (sqrt2 - 1.0) * std::min(dx, dy);
        };
        using Item = std::pair<double, std::size_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
        const std::size_t s = id(startCol, startRow), t = id(goalCol, goalRow);
        g[s] = 0.0;
        open.push({h(startCol, startRow), s});
        std::size_t expanded = 0;
        while (!open.empty())
        {
            const std::size_t u = open.top().second;
            open.pop();
            if (closed[u])
                continue;
            if (stop && (expanded++ & 1023) == 0 && stop())
                return stoppedPath();
            closed[u] = 1;
            if (u == t)
                break;
            const int uc = static_cast<int>(u % static_cast<std::size_t>(W)),
                      ur = static_cast<int>(u / static_cast<std::size_t>(W));
            for (int dr = -1; dr <= 1; ++dr)
                for (int dc = -1; dc <= 1; ++dc)
                {
                    if (dr == 0 && dc == 0)
                        continue;
                    const int vc = uc + dc, vr = ur + dr;
                    if (map.blocked(vc, vr))
                        continue;
                    if (dr != 0 && dc != 0 && (map.blocked(uc + dc, ur) || map.blocked(uc, ur + dr)))
                        continue;  // no corner cutting
                    const std::size_t v = id(vc, vr);
                    if (closed[v])
                        continue;
                    const double w = (dr != 0 && dc != 0) ? sqrt2 : 1.0;
                    if (g[u] + w < g[v])
                    {
                        g[v] = g[u] + w;
                        parent[v] = static_cast<long>(u);
                        open.push({g[v] + h(vc, vr), v});
                    }
                }
        }
        if (!closed[t])
            return result;
        for (long i = static_cast<long>(t); i >= 0; i = parent[static_cast<std::size_t>(i)])
        {
            const auto u = static_cast<std::size_t>(i);
            result.points.push_back({static_cast<double>(u % static_cast<std::size_t>(W)) + 0.5,
                                     static_cast<double>(u / static_cast<std::size_t>(W)) + 0.5});
        }
        std::reverse(result.points.begin(), result.points.end());
        result.length = g[t];
        return result;
    }
}  // namespace ompl_mcoa::worlds::grid
