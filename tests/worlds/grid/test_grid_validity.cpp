/// Validity model edge cases, an exact rational oracle on random segments, and invariants.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "ompl_mcoa/worlds/grid/GridValidity.h"

using namespace ompl_mcoa::worlds::grid;

namespace
{
    GridValidity make(const std::vector<std::string> &rows)
    {
        return GridValidity(std::make_shared<GridMap>(GridMap::fromRows(rows)));
    }

    // Rows from the top (y = 0) down. A 6x6 map with a one-cell-thick wall at row 2, cols 1..3
    // (seams at x = 2 and x = 3), a pinch between (3,4) and (4,5), and blocked cells (4,5),
    // (5,5) on the bottom border.
    const std::vector<std::string> kMap = {
        "......",  // 0
        "......",  // 1
        ".@@@..",  // 2
        "......",  // 3
        "...@..",  // 4
        "....@@",  // 5
    };
}  // namespace

TEST(GridValidity, PointsInCellsEdgesAndVertices)
{
    const auto v = make(kMap);
    EXPECT_TRUE(v.pointValid(0.5, 0.5));
    EXPECT_FALSE(v.pointValid(1.5, 2.5));   // interior of a blocked cell
    EXPECT_TRUE(v.pointValid(1.5, 2.0));    // top edge of the wall, free above
    EXPECT_FALSE(v.pointValid(2.0, 2.5));   // seam inside the wall
    EXPECT_TRUE(v.pointValid(1.0, 2.0));    // convex corner of the wall
    EXPECT_TRUE(v.pointValid(2.0, 2.0));    // vertex on the wall's straight top edge
    EXPECT_FALSE(v.pointValid(4.0, 5.0));   // pinch vertex between (3,4) and (4,5)
    EXPECT_TRUE(v.pointValid(0.5, 0.0));    // start on the top border next to a free cell
    EXPECT_TRUE(v.pointValid(0.0, 3.5));    // left border next to a free cell
    EXPECT_FALSE(v.pointValid(4.5, 6.0));   // bottom border next to a blocked cell
    EXPECT_FALSE(v.pointValid(0.0, 0.0));   // map corner: outside cells (-1,0), (0,-1) are diagonal
    EXPECT_FALSE(v.pointValid(-0.1, 0.5));  // outside
    EXPECT_FALSE(v.pointValid(0.5, 6.01));
    EXPECT_FALSE(v.pointValid(std::nan(""), 0.5));
}

TEST(GridValidity, AlongAWallsEdgeIsValid)
{
    const auto v = make(kMap);
    EXPECT_TRUE(v.segmentValid(0.5, 2.0, 5.5, 2.0));  // along the top edge of the wall
    EXPECT_TRUE(v.segmentValid(1.0, 3.0, 4.0, 3.0));  // along its bottom edge, corner to corner
    EXPECT_TRUE(v.segmentValid(1.0, 1.5, 1.0, 3.5));  // along its left end (x = 1)
    EXPECT_TRUE(v.segmentValid(4.0, 0.5, 4.0, 4.0));  // along its right end and past
}

TEST(GridValidity, AlongASeamOfAOneCellWallIsInvalid)
{
    const auto v = make(kMap);
    EXPECT_FALSE(v.segmentValid(2.0, 1.5, 2.0, 3.5));  // slips through the wall at the seam x = 2
    EXPECT_FALSE(v.segmentValid(3.0, 0.5, 3.0, 5.5));
    EXPECT_FALSE(v.segmentValid(2.0, 2.2, 2.0, 2.8));  // wholly inside the seam
}

TEST(GridValidity, MapBorder)
{
    const auto v = make(kMap);
    EXPECT_TRUE(v.segmentValid(0.5, 0.0, 5.5, 0.0));    // top border, free cells below
    EXPECT_TRUE(v.segmentValid(0.0, 0.5, 0.0, 5.5));    // left border, free cells right
    EXPECT_TRUE(v.segmentValid(6.0, 0.5, 6.0, 4.5));    // right border next to free cells
    EXPECT_FALSE(v.segmentValid(6.0, 4.5, 6.0, 5.5));   // right border next to blocked (5,5)
    EXPECT_FALSE(v.segmentValid(3.5, 6.0, 5.5, 6.0));   // bottom border along (4,5), (5,5)
    EXPECT_TRUE(v.segmentValid(0.5, 6.0, 3.5, 6.0));    // bottom border next to free cells
    EXPECT_FALSE(v.segmentValid(0.5, 0.0, 0.0, 0.0));   // ends in the map corner
    EXPECT_FALSE(v.segmentValid(0.5, 0.5, -0.5, 0.5));  // leaves the map
    EXPECT_TRUE(v.segmentValid(0.5, 0.0, 2.5, 1.5));    // starts on the border, goes inside
}

TEST(GridValidity, PinchCornerIsInvalid)
{
    const auto v = make(kMap);
    // From free cell (3,5) to free cell (4,4) exactly through the pinch vertex (4,5).
    EXPECT_FALSE(v.segmentValid(3.5, 5.5, 4.5, 4.5));
    EXPECT_FALSE(v.segmentValid(3.25, 5.75, 4.75, 4.25));
    // Ending on the pinch vertex is invalid too.
    EXPECT_FALSE(v.segmentValid(3.5, 5.5, 4.0, 5.0));
    // A tiny bit beside it goes through a blocked cell.
    EXPECT_FALSE(v.segmentValid(3.5, 5.5, 4.5, 4.5 + 1e-12));
}

TEST(GridValidity, GrazingAConvexCornerIsValid)
{
    const auto v = make(kMap);
    // Through the wall's top-left corner (1,2) diagonally, only touching it.
    EXPECT_TRUE(v.segmentValid(0.5, 2.5, 1.5, 1.5));
    EXPECT_TRUE(v.segmentValid(0.0 + 0.25, 2.75, 1.75, 1.25));
    // Through the corner (4,3) of the wall's right end: free on the lower-right side.
    EXPECT_TRUE(v.segmentValid(3.5, 3.5, 4.5, 2.5));
    // Shifted by one ulp-ish amount it cuts the blocked cell (1,2).
    EXPECT_FALSE(v.segmentValid(0.5, 2.5 + 1e-9, 1.5, 1.5 + 1e-9));
    // Ending on a convex corner.
    EXPECT_TRUE(v.segmentValid(0.5, 0.5, 1.0, 2.0));
}

TEST(GridValidity, ThroughAnInteriorIsInvalid)
{
    const auto v = make(kMap);
    EXPECT_FALSE(v.segmentValid(1.5, 1.5, 1.5, 3.5));
    EXPECT_FALSE(v.segmentValid(0.5, 1.5, 4.5, 3.5));
    EXPECT_FALSE(v.segmentValid(0.2, 2.1, 5.5, 2.1));  // horizontal, just below the top edge
    EXPECT_FALSE(v.segmentValid(1.5, 2.5, 1.5, 2.5));  // a degenerate segment in a blocked cell
    EXPECT_TRUE(v.segmentValid(0.5, 0.5, 0.5, 0.5));
}

TEST(GridValidity, WalkCostIsTheNumberOfCellsCrossed)
{
    const auto v = GridValidity(
        std::make_shared<GridMap>(GridMap::fromRows(std::vector<std::string>(100, std::string(100, '.')))));
    std::size_t steps = 0;
    ASSERT_TRUE(v.segmentValid(0.5, 0.5, 99.5, 0.5, &steps));
    EXPECT_EQ(steps, 100u);
    ASSERT_TRUE(v.segmentValid(0.5, 0.3, 99.5, 99.7, &steps));
    EXPECT_LE(steps, 199u);
    EXPECT_GE(steps, 100u);
    ASSERT_TRUE(v.segmentValid(0.5, 0.5, 99.5, 99.5, &steps));  // exact diagonal: through vertices
    EXPECT_EQ(steps, 100u);
}

TEST(GridValidity, OrientationSignIsExact)
{
    EXPECT_EQ(orientationSign(0, 0, 1, 1, 2, 2), 0);
    EXPECT_EQ(orientationSign(0.1, 0.1, 0.3, 0.3, 0.2, 0.2 + 1e-17), 0);  // 0.2+1e-17 == 0.2; exact answer below
    // Points whose naive double evaluation is wrong (classic near-collinear triple).
    const double a = 0.5, b = 0.5 + std::ldexp(1.0, -52);
    EXPECT_NE(orientationSign(a, a, 12.0, 12.0, 24.0, 24.0 + std::ldexp(1.0, -48)), 0);
    EXPECT_EQ(orientationSign(a, a, b, b, 24.0, 24.0), 0);
    EXPECT_EQ(orientationSign(0, 0, 1, 0, 0.5, 1e-300), 1);
}

namespace
{
    // Exact oracle on segments with endpoints on the 1/8 lattice: all coordinates are integers
    // in units of 1/8 and every event parameter is an integer T out of L.
    struct Oracle
    {
        const GridMap &g;
        bool point(std::int64_t xn, std::int64_t yn, std::int64_t den) const
        {
            // (xn/den, yn/den) with den > 0
            if (xn < 0 || yn < 0 || xn > g.width() * den || yn > g.height() * den)
                return false;
            const std::int64_t fx = xn / den, fy = yn / den;
            const bool ix = xn % den == 0, iy = yn % den == 0;
            if (!ix && !iy)
                return g.free(fx, fy);
            if (ix && !iy)
                return g.free(fx - 1, fy) || g.free(fx, fy);
            if (!ix && iy)
                return g.free(fx, fy - 1) || g.free(fx, fy);
            const bool a = g.blocked(fx - 1, fy - 1), b = g.blocked(fx, fy - 1), c = g.blocked(fx - 1, fy),
                       d = g.blocked(fx, fy);
            return !(a && d) && !(b && c);
        }
        bool segment(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1) const
        {
            const std::int64_t dx = x1 - x0, dy = y1 - y0;
            const std::int64_t L =
                4 * std::max<std::int64_t>(1, std::abs(dx)) * std::max<std::int64_t>(1, std::abs(dy));
            std::vector<std::int64_t> ts = {0, L};
            for (std::int64_t k = 0; k <= 8 * g.width(); k += 8)
                if (dx != 0 && (k - x0) * (k - x1) < 0)
                    ts.push_back((k - x0) * L / dx);
            for (std::int64_t m = 0; m <= 8 * g.height(); m += 8)
                if (dy != 0 && (m - y0) * (m - y1) < 0)
                    ts.push_back((m - y0) * L / dy);
            std::sort(ts.begin(), ts.end());
            ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
            auto at = [&](std::int64_t T2, std::int64_t scale) {  // point at T2/(scale*L)
                const std::int64_t den = 8 * L * scale;
                return point(x0 * L * scale + T2 * dx, y0 * L * scale + T2 * dy, den);
            };
            for (std::size_t i = 0; i < ts.size(); ++i)
            {
                if (!at(ts[i], 1))
                    return false;
                if (i + 1 < ts.size() && !at(ts[i] + ts[i + 1], 2))
                    return false;
            }
            return true;
        }
    };
}  // namespace

TEST(GridValidity, AgreesWithAnExactOracleOnLatticeSegments)
{
    std::mt19937 rng(12345);
    std::bernoulli_distribution blockedCell(0.3);
    for (int mapIndex = 0; mapIndex < 5; ++mapIndex)
    {
        std::vector<std::string> rows(7, std::string(8, '.'));
        for (auto &row : rows)
            for (auto &ch : row)
                ch = blockedCell(rng) ? '@' : '.';
        const GridMap map = GridMap::fromRows(rows);
        const GridValidity v(std::make_shared<GridMap>(map));
        const Oracle oracle{map};
        // Coordinates in 1/8 units, biased towards grid lines and half cells.
        std::uniform_int_distribution<int> coarseX(0, 2 * map.width()), coarseY(0, 2 * map.height());
        std::uniform_int_distribution<int> fineX(-2, 8 * map.width() + 2), fineY(-2, 8 * map.height() + 2);
        std::bernoulli_distribution coarse(0.6);
        int valid = 0;
        for (int i = 0; i < 6000; ++i)
        {
            std::int64_t p[4];
            for (int j = 0; j < 4; ++j)
            {
                const bool isX = j % 2 == 0;
                p[j] = coarse(rng) ? 4 * (isX ? coarseX(rng) : coarseY(rng)) : (isX ? fineX(rng) : fineY(rng));
            }
            const bool expect = oracle.segment(p[0], p[1], p[2], p[3]);
            const bool got = v.segmentValid(p[0] / 8.0, p[1] / 8.0, p[2] / 8.0, p[3] / 8.0);
            valid += expect;
            ASSERT_EQ(got, expect) << "map " << mapIndex << " segment (" << p[0] / 8.0 << "," << p[1] / 8.0 << ")-("
                                   << p[2] / 8.0 << "," << p[3] / 8.0 << ")";
        }
        EXPECT_GT(valid, 300);  // the sample exercises valid segments too
    }
}

TEST(GridValidity, SymmetricUnderReversalAndTransposition)
{
    std::mt19937 rng(7);
    std::bernoulli_distribution blockedCell(0.25);
    std::vector<std::string> rows(9, std::string(11, '.'));
    for (auto &row : rows)
        for (auto &ch : row)
            ch = blockedCell(rng) ? '@' : '.';
    std::vector<std::string> cols(11, std::string(9, '.'));
    for (int r = 0; r < 9; ++r)
        for (int c = 0; c < 11; ++c)
            cols[c][r] = rows[r][c];
    const auto v = make(rows), vt = make(cols);
    std::uniform_real_distribution<double> ux(0.0, 11.0), uy(0.0, 9.0);
    for (int i = 0; i < 20000; ++i)
    {
        const double x0 = ux(rng), y0 = uy(rng), x1 = ux(rng), y1 = uy(rng);
        const bool a = v.segmentValid(x0, y0, x1, y1);
        ASSERT_EQ(a, v.segmentValid(x1, y1, x0, y0));
        ASSERT_EQ(a, vt.segmentValid(y0, x0, y1, x1));
    }
}

TEST(GridValidity, ClearanceIsTheDistanceToTheNearestBlockedCellOrTheBorder)
{
    const GridValidity v = make({
        ".......",  // 0
        ".......",  // 1
        ".......",  // 2
        "...@...",  // 3
        ".......",  // 4
        ".......",  // 5
        ".......",  // 6
    });
    // The centre of the cell above the block: half a cell to its top edge.
    EXPECT_DOUBLE_EQ(v.clearance(3.5, 2.5), 0.5);
    // Diagonal to the block's corner (3, 3): sqrt(0.5^2 + 0.5^2).
    EXPECT_DOUBLE_EQ(v.clearance(2.5, 2.5), std::sqrt(0.5));
    // Far from the block, nearer the border: the border counts as blocked.
    EXPECT_DOUBLE_EQ(v.clearance(0.25, 6.0), 0.25);
    EXPECT_DOUBLE_EQ(v.clearance(1.5, 1.5), 1.5);
    // On the block's edge, on the border, outside: 0.
    EXPECT_DOUBLE_EQ(v.clearance(3.5, 3.0), 0.0);
    EXPECT_DOUBLE_EQ(v.clearance(0.0, 3.0), 0.0);
    EXPECT_DOUBLE_EQ(v.clearance(-1.0, 3.0), 0.0);
    // Agrees with a brute-force minimum over every blocked cell and the border.
    for (double x = 0.05; x < 7; x += 0.3)
        for (double y = 0.05; y < 7; y += 0.3)
        {
            double best = std::min({x, y, 7 - x, 7 - y});
            const double dx = std::max({3.0 - x, 0.0, x - 4.0}), dy = std::max({3.0 - y, 0.0, y - 4.0});
            best = std::min(best, std::hypot(dx, dy));
            EXPECT_NEAR(v.clearance(x, y), best, 1e-12) << x << "," << y;
        }
}
