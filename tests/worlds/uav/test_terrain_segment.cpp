// Terrain::segmentAbove, the exact terrain test of a straight segment, and the UAV motion
// validator built on it: a hand-computed saddle that samples half a cell apart miss, random
// segments on a rough grid (inside and beyond its edge) against a dense search for the lowest
// point, and the validator's verdict and last valid state on a checkerboard terrain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "ompl_mcoa/worlds/uav/Terrain.h"
#include "ompl_mcoa/worlds/uav/UavProblem.h"
#include "support/RandomTerrain.h"

using namespace ompl_mcoa::worlds::uav;

namespace
{
    using P3 = std::array<double, 3>;

    P3 along(const P3 &p, const P3 &q, double t)
    {
        return {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])};
    }

    /// z - height - clearance at p + t (q - p).
    double gap(const Terrain &T, const P3 &p, const P3 &q, double c, double t)
    {
        const P3 x = along(p, q, t);
        return x[2] - T.height(x[0], x[1]) - c;
    }

    /// The least gap along p-q by a dense search: 4000 samples, then every sample that is a
    /// local minimum below 0.01 refined twice by 400 samples around it.
    double lowestGap(const Terrain &T, const P3 &p, const P3 &q, double c)
    {
        constexpr int N = 4000, R = 400;
        std::vector<double> g(N + 1);
        for (int i = 0; i <= N; ++i)
            g[i] = gap(T, p, q, c, static_cast<double>(i) / N);
        double best = *std::min_element(g.begin(), g.end());
        for (int i = 0; i <= N; ++i)
        {
            if (g[i] > 0.01 || (i > 0 && g[i - 1] < g[i]) || (i < N && g[i + 1] < g[i]))
                continue;
            double centre = static_cast<double>(i) / N, half = 1.0 / N;
            for (int pass = 0; pass < 2; ++pass)
            {
                double arg = centre, low = std::numeric_limits<double>::infinity();
                for (int k = 0; k <= R; ++k)
                {
                    const double t = std::clamp(centre - half + 2 * half * k / R, 0.0, 1.0), v = gap(T, p, q, c, t);
                    if (v < low)
                        low = v, arg = t;
                }
                best = std::min(best, low), centre = arg, half *= 4.0 / R;
            }
        }
        return best;
    }

    /// A rough grid: 41 x 57 points, spacing 0.7 in x and 1.3 in y, heights in [-30, 90].
    Terrain roughGrid()
    {
        return ompl_mcoa::test::randomTerrain(41, 57, -30, 90, -5.0, 2.0, 0.7, 1.3, 21);
    }
}  // namespace

TEST(TerrainSegment, FindsTheSaddleTopBetweenSamples)
{
    // One cell, h = 0 at (0, 0) and (1, 1), 1 at (1, 0) and (0, 1): along the diagonal the
    // height is 2 t - 2 t^2, 0.5 at the middle and 4/9 at a third.
    const Terrain T(2, 2, {0.0, 1.0, 1.0, 0.0}, 0.0, 0.0, 1.0, 1.0);
    for (const double t : {0.0, 1.0 / 3, 2.0 / 3, 1.0})  // samples a third of the way apart pass
        EXPECT_TRUE(T.above(t, t, 0.47, 0.0)) << t;
    EXPECT_FALSE(T.segmentAbove({0, 0, 0.47}, {1, 1, 0.47}, 0.0));
    EXPECT_TRUE(T.segmentAbove({0, 0, 0.5}, {1, 1, 0.5}, 0.0));  // touching the top is allowed
    EXPECT_FALSE(T.segmentAbove({0, 0, 0.5}, {1, 1, 0.5}, 1e-9));
    EXPECT_FALSE(T.segmentAbove({0, 0, 0.5 - 1e-12}, {1, 1, 0.5 - 1e-12}, 0.0));
    // Across the other diagonal the surface rises from 1 to 1 through a low 0.5: only the ends.
    EXPECT_TRUE(T.segmentAbove({1, 0, 1.0}, {0, 1, 1.0}, 0.0));
    EXPECT_FALSE(T.segmentAbove({1, 0, 0.99}, {0, 1, 0.99}, 0.0));
    // A climbing segment: z = 0.3 + 0.4 t against 2 t - 2 t^2 dips at t = 0.4 (0.46 < 0.48).
    EXPECT_FALSE(T.segmentAbove({0, 0, 0.3}, {1, 1, 0.7}, 0.0));
}

TEST(TerrainSegment, RefusesNonFiniteCoordinatesAndTestsTheEnds)
{
    const Terrain T(2, 2, {0.0, 0.0, 0.0, 0.0}, 0.0, 0.0, 1.0, 1.0);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(T.segmentAbove({nan, 0, 1}, {1, 1, 1}, 0.0));
    EXPECT_FALSE(T.segmentAbove({0, 0, 1}, {1, inf, 1}, 0.0));
    EXPECT_FALSE(T.segmentAbove({0, 0, -0.1}, {1, 1, 1}, 0.0));
    EXPECT_FALSE(T.segmentAbove({0, 0, 1}, {1, 1, -0.1}, 0.0));
    EXPECT_TRUE(T.segmentAbove({0.5, 0.5, 0}, {0.5, 0.5, 3}, 0.0));     // vertical
    EXPECT_TRUE(T.segmentAbove({-40, -9, 0}, {70, 12, 0}, 0.0));        // far beyond the grid
    EXPECT_FALSE(T.segmentAbove({-40, -9, 0}, {70, 12, -1e-12}, 0.0));  // the end dips
    // One row: the height is piecewise linear along x, so the grid-line crossings decide.
    const Terrain row(1, 3, {0.0, 2.0, 0.0}, 0.0, 0.0, 1.0, 1.0);
    EXPECT_FALSE(row.segmentAbove({0, 0, 1.9}, {2, 0, 1.9}, 0.0));
    EXPECT_TRUE(row.segmentAbove({0, 0, 2.0}, {2, 0, 2.0}, 0.0));
    EXPECT_TRUE(row.segmentAbove({0, 5, 2.0}, {2, -5, 2.0}, 0.0));  // beyond the row: clamped
}

TEST(TerrainSegment, AgreesWithADenseSearchForTheLowestPoint)
{
    const Terrain T = roughGrid();
    std::mt19937_64 rng(22);
    const double xlo = T.x0() - 2, xhi = T.x0() + T.dx() * (T.cols() - 1) + 2;
    const double ylo = T.y0() - 2, yhi = T.y0() + T.dy() * (T.rows() - 1) + 2;
    std::uniform_real_distribution<double> X(xlo, xhi), Y(ylo, yhi), D(-4, 4), Z(-5, 40);
    std::size_t below = 0, missedBySamples = 0;
    for (int k = 0; k < 3000; ++k)
    {
        const double c = k % 2 ? 0.0 : 2.5;
        P3 p{X(rng), Y(rng), 0}, q{p[0] + D(rng), p[1] + D(rng), 0};
        p[2] = T.height(p[0], p[1]) + c + Z(rng);
        q[2] = T.height(q[0], q[1]) + c + Z(rng);
        const bool exact = T.segmentAbove(p, q, c);
        const double lowest = lowestGap(T, p, q, c);
        if (lowest < 0)
        {
            ASSERT_FALSE(exact) << k << ": a point " << lowest << " below the clearance was missed";
        }
        if (!exact)
        {
            ASSERT_LT(lowest, 1e-9) << k << ": refused, yet no point is below the clearance";
        }
        below += !exact;
        // Samples half a cell apart, as the validator took them before this test existed.
        const double len = std::hypot(q[0] - p[0], q[1] - p[1]);
        const int n = static_cast<int>(std::ceil(len / (0.5 * T.dx()))) + 1;
        bool sampled = true;
        for (int i = 0; i < n && sampled; ++i)
            sampled = gap(T, p, q, c, n == 1 ? 1.0 : static_cast<double>(i) / (n - 1)) >= 0;
        missedBySamples += sampled && !exact;
    }
    EXPECT_GT(below, 500u);
    EXPECT_LT(below, 2900u);
    EXPECT_GT(missedBySamples, 10u);  // the case this test is for does occur
}

TEST(UavValidity, AMotionOverACheckerboardDipsBetweenSamples)
{
    // A 4 x 4 checkerboard of heights 0 and 1 (spacing 1): each cell a saddle whose top, 0.5,
    // is at its centre. The diagonal from (0, 0) to (3, 3) passes every centre.
    std::vector<double> h(16);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            h[4 * i + j] = (i + j) % 2;
    World w = World::paper();
    w.terrain = std::make_shared<const Terrain>(4, 4, std::move(h), 0.0, 0.0, 1.0, 1.0);
    w.xmin = 0, w.xmax = 3, w.ymin = 0, w.ymax = 3;
    w.threats.clear();
    w.start = {0.5, 0.5, 5};
    w.goal = {2.5, 2.5, 5};
    const UavModel m(w);
    const double c = w.terrainClearance;
    EXPECT_FALSE(m.segmentValid({0, 0, c + 0.47}, {3, 3, c + 0.47}));
    EXPECT_TRUE(m.segmentValid({0, 0, c + 0.5}, {3, 3, c + 0.5}));
    // The first dip is at t = 1/6 (the first cell's centre): the last valid fraction is before it
    // and its point is valid.
    const double t = m.lastValidFraction({0, 0, c + 0.47}, {3, 3, c + 0.47});
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, 1.0 / 6);
    EXPECT_TRUE(m.pointValid({3 * t, 3 * t, c + 0.47}));
}
