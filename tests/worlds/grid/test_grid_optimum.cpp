/// The exact any-angle optimum and the 8-connected baseline on hand-worked maps and the paper's maps.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ompl_mcoa/worlds/grid/Optimum.h"

using namespace ompl_mcoa::worlds::grid;

namespace
{
    GridValidity make(const std::vector<std::string> &rows)
    {
        return GridValidity(std::make_shared<GridMap>(GridMap::fromRows(rows)));
    }

    void expectValidPath(const GridValidity &v, const GridPath &p)
    {
        ASSERT_TRUE(p.found());
        for (std::size_t i = 1; i < p.points.size(); ++i)
            EXPECT_TRUE(v.segmentValid(p.points[i - 1][0], p.points[i - 1][1], p.points[i][0], p.points[i][1]))
                << "segment " << i;
        EXPECT_NEAR(polylineLength(p.points), p.length, 1e-12);
    }
}  // namespace

TEST(GridOptimum, StraightLineWhenVisible)
{
    const auto v = make({"...", "...", "..."});
    const auto p = anyAngleShortestPath(v, {0.5, 2.5}, {2.5, 0.5});
    EXPECT_DOUBLE_EQ(p.length, std::sqrt(8.0));
    EXPECT_EQ(p.points.size(), 2u);
}

TEST(GridOptimum, OneBlock)
{
    // Centre blocked: go round one of its corners, (1,1) or (2,2): 2 * sqrt(0.5^2 + 1.5^2).
    const auto v = make({"...", ".@.", "..."});
    const auto p = anyAngleShortestPath(v, {0.5, 2.5}, {2.5, 0.5});
    EXPECT_NEAR(p.length, std::sqrt(10.0), 1e-12);
    ASSERT_EQ(p.points.size(), 3u);
    expectValidPath(v, p);
}

TEST(GridOptimum, TwoBlocksMeetingAtAPinch)
{
    // The straight diagonal goes through the pinch vertex (2,2): invalid. Round (1,1) or (3,3):
    // 2 * sqrt(0.5^2 + 2.5^2).
    const auto v = make({"....", ".@..", "..@.", "...."});
    EXPECT_FALSE(v.segmentValid(0.5, 3.5, 3.5, 0.5));
    const auto p = anyAngleShortestPath(v, {0.5, 3.5}, {3.5, 0.5});
    EXPECT_NEAR(p.length, 2.0 * std::sqrt(6.5), 1e-12);
    expectValidPath(v, p);
}

TEST(GridOptimum, TwoBlocksInARow)
{
    // Up to the corner (1,1), along the top edges to (4,1), down: 3 + sqrt(2).
    const auto v = make({".....", ".@.@.", "....."});
    const auto p = anyAngleShortestPath(v, {0.5, 1.5}, {4.5, 1.5});
    EXPECT_NEAR(p.length, 3.0 + std::sqrt(2.0), 1e-12);
    expectValidPath(v, p);
}

TEST(GridOptimum, AWallWithAGap)
{
    // A one-cell wall at row 2 with a gap at column 2; from the bottom-left to the top-left cell:
    // (0.5,4.5) -> (2,3) -> (2,2) -> (0.5,0.5) = 1 + 3 sqrt(2). The seams at x = 1 would give 4.
    const auto v = make({".....", ".....", "@@.@@", ".....", "....."});
    const auto p = anyAngleShortestPath(v, {0.5, 4.5}, {0.5, 0.5});
    EXPECT_NEAR(p.length, 1.0 + 3.0 * std::sqrt(2.0), 1e-12);
    expectValidPath(v, p);
    // No gap: no path.
    const auto closed = make({".....", ".....", "@@@@@", ".....", "....."});
    const auto none = anyAngleShortestPath(closed, {0.5, 4.5}, {0.5, 0.5});
    EXPECT_FALSE(none.found());
    EXPECT_TRUE(std::isinf(none.length));
}

TEST(GridOptimum, InvalidEndpointsGiveNoPath)
{
    const auto v = make({"...", ".@.", "..."});
    EXPECT_FALSE(anyAngleShortestPath(v, {1.5, 1.5}, {2.5, 0.5}).found());
    EXPECT_FALSE(anyAngleShortestPath(v, {0.5, 2.5}, {3.5, 0.5}).found());
}

TEST(GridOptimum, ConvexCorners)
{
    const auto corners = convexCorners(GridMap::fromRows({"...", ".@.", "..."}));
    EXPECT_EQ(corners.size(), 4u);
    EXPECT_TRUE(convexCorners(GridMap::fromRows({"..", ".."})).empty());  // border vertices never count
}

TEST(GridOptimum, OctileAStar)
{
    const GridMap open = GridMap::fromRows({"....", "....", "...."});
    const auto p = octileShortestPath(open, 0, 2, 3, 0);
    EXPECT_NEAR(p.length, 1.0 + 2.0 * std::sqrt(2.0), 1e-12);
    EXPECT_EQ(p.points.front(), (Point{0.5, 2.5}));
    EXPECT_EQ(p.points.back(), (Point{3.5, 0.5}));
    // No corner cutting: a diagonal move past a blocked cell is not allowed.
    const GridMap corner = GridMap::fromRows({"..", "@."});
    EXPECT_NEAR(octileShortestPath(corner, 0, 0, 1, 1).length, 2.0, 1e-12);
    const GridMap pinch = GridMap::fromRows({".@", "@."});
    EXPECT_FALSE(octileShortestPath(pinch, 0, 0, 1, 1).found());
    EXPECT_FALSE(octileShortestPath(pinch, 0, 0, 1, 0).found());  // blocked goal
}

TEST(GridOptimum, ThePaperMapsKnownOptima)
{
    const std::pair<int, double> known[] = {{20, 27.5990}, {40, 55.8428}, {60, 84.1675}};
    for (const auto &[n, optimum] : known)
    {
        const std::string file =
            std::string(OMPL_MCOA_DATA_DIR) + "/maps/mcoa-" + std::to_string(n) + "x" + std::to_string(n) + ".map";
        const GridValidity v(std::make_shared<GridMap>(readMap(file)));
        const auto p = anyAngleShortestPath(v, {0.5, n - 0.5}, {n - 0.5, 0.5});
        EXPECT_NEAR(p.length, optimum, 5e-5) << file;
        expectValidPath(v, p);
        // Any-angle is never longer than the 8-connected path between the same cell centres.
        const auto oct = octileShortestPath(v.map(), 0, n - 1, n - 1, 0);
        EXPECT_LE(p.length, oct.length + 1e-9) << file;
    }
}

TEST(GridOptimum, AnyAngleNeverLongerThanOctileOnRandomMaps)
{
    std::mt19937 rng(99);
    std::bernoulli_distribution blocked(0.3);
    int compared = 0;
    for (int i = 0; i < 30; ++i)
    {
        std::vector<std::string> rows(15, std::string(15, '.'));
        for (auto &row : rows)
            for (auto &ch : row)
                ch = blocked(rng) ? '@' : '.';
        rows[14][0] = rows[0][14] = '.';
        const GridValidity v(std::make_shared<GridMap>(GridMap::fromRows(rows)));
        const auto oct = octileShortestPath(v.map(), 0, 14, 14, 0);
        const auto any = anyAngleShortestPath(v, {0.5, 14.5}, {14.5, 0.5});
        if (!oct.found())
            continue;  // octile connectivity implies any-angle connectivity, not the converse
        ++compared;
        ASSERT_TRUE(any.found());
        expectValidPath(v, any);
        EXPECT_LE(any.length, oct.length + 1e-9);
        // The octile path's own segments are valid too (it never cuts a corner).
        for (std::size_t k = 1; k < oct.points.size(); ++k)
            EXPECT_TRUE(v.segmentValid(oct.points[k - 1][0], oct.points[k - 1][1], oct.points[k][0], oct.points[k][1]));
    }
    EXPECT_GT(compared, 5);
}

TEST(GridOptimum, MatchesAPlainVisibilityGraphDijkstra)
{
    // Brute force without any pruning: every pair of start, goal and convex corners tested, then
    // Dijkstra. The library's A* skips non-tangent edges and corners outside an ellipse bounded by
    // a tightened 8-connected path; both must be exact.
    std::mt19937 rng(4242);
    std::bernoulli_distribution blocked(0.28);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int compared = 0;
    for (int i = 0; i < 25; ++i)
    {
        std::vector<std::string> rows(12, std::string(14, '.'));
        for (auto &row : rows)
            for (auto &ch : row)
                ch = blocked(rng) ? '@' : '.';
        const GridValidity v(std::make_shared<GridMap>(GridMap::fromRows(rows)));
        // Random valid endpoints anywhere (not only cell centres).
        Point s{}, g{};
        do
            s = {14 * u(rng), 12 * u(rng)};
        while (!v.pointValid(s[0], s[1]));
        do
            g = {14 * u(rng), 12 * u(rng)};
        while (!v.pointValid(g[0], g[1]));
        std::vector<Point> nodes{s, g};
        for (const auto &c : convexCorners(v.map()))
            nodes.push_back(c);
        const std::size_t n = nodes.size();
        std::vector<double> dist(n, std::numeric_limits<double>::infinity());
        std::vector<char> done(n, 0);
        dist[0] = 0;
        for (;;)
        {
            std::size_t best = n;
            for (std::size_t k = 0; k < n; ++k)
                if (!done[k] && std::isfinite(dist[k]) && (best == n || dist[k] < dist[best]))
                    best = k;
            if (best == n)
                break;
            done[best] = 1;
            for (std::size_t k = 0; k < n; ++k)
                if (!done[k] && v.segmentValid(nodes[best][0], nodes[best][1], nodes[k][0], nodes[k][1]))
                    dist[k] = std::min(
                        dist[k], dist[best] + std::hypot(nodes[k][0] - nodes[best][0], nodes[k][1] - nodes[best][1]));
        }
        const auto p = anyAngleShortestPath(v, s, g);
        if (!std::isfinite(dist[1]))
        {
            EXPECT_FALSE(p.found());
            continue;
        }
        ++compared;
        ASSERT_TRUE(p.found());
        EXPECT_NEAR(p.length, dist[1], 1e-9) << "map " << i;
        expectValidPath(v, p);
    }
    EXPECT_GT(compared, 10);
}

TEST(GridOptimum, AStopPredicateEndsTheSearchesMarkedStopped)
{
    const std::string file = std::string(OMPL_MCOA_DATA_DIR) + "/maps/mcoa-60x60.map";
    const GridValidity v(std::make_shared<GridMap>(readMap(file)));
    const Point s{0.5, 59.5}, g{59.5, 0.5};
    // Already true: nothing is searched, and "stopped" is not "no path".
    const auto none = anyAngleShortestPath(v, s, g, [] { return true; });
    EXPECT_TRUE(none.stopped);
    EXPECT_FALSE(none.found());
    EXPECT_TRUE(std::isnan(none.length));
    EXPECT_TRUE(octileShortestPath(v.map(), 0, 59, 59, 0, [] { return true; }).stopped);
    // True after some steps: stopped inside the visibility search, after the bound.
    std::size_t asked = 0;
    const auto part = anyAngleShortestPath(v, s, g, [&] { return ++asked > 20; });
    EXPECT_TRUE(part.stopped);
    // The 21st answer stops the bound's refinement (its unrefined bound is still valid), the
    // 22nd the visibility search.
    EXPECT_LE(asked, 22u);
    // Never true: the same answer as without a predicate, not stopped.
    const auto full = anyAngleShortestPath(v, s, g, [] { return false; });
    EXPECT_FALSE(full.stopped);
    EXPECT_EQ(full.length, anyAngleShortestPath(v, s, g).length);
    EXPECT_NEAR(full.length, 84.1675, 5e-5);
}
