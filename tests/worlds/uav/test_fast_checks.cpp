// The UAV world's fast checks against plain references written here: Terrain::above and
// boundsOver against height(), the motion validator's terrain samples and the sample count of
// the invalid length (UavModel::invalidSamples, a SegmentSampler) against one test per
// sample, and the threats' prefiltered tests against hypot over every cylinder. Random
// queries, many of them on the boundary (a point an ulp above or below the terrain, a block's
// border, a threat's wall), where a fast path that is not exact would differ.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>

#include "ompl_mcoa/planners/WaypointProblem.h"
#include "ompl_mcoa/worlds/Scenario.h"
#include "ompl_mcoa/worlds/uav/UavProblem.h"
#include "support/RandomTerrain.h"
#include "support/SamplerFitness.h"

using namespace ompl_mcoa::worlds::uav;
namespace ob = ompl::base;

namespace
{
    /// A rough terrain with negative heights, grid spacing 0.7, 203 x 157 points.
    TerrainPtr roughTerrain()
    {
        return std::make_shared<const Terrain>(
            ompl_mcoa::test::randomTerrain(203, 157, -40, 160, -3.0, 5.0, 0.7, 0.7, 11));
    }

    /// z a few ulps around the terrain's height + clearance at (x, y), or anywhere in [lo, hi].
    double nearOrAnywhere(std::mt19937_64 &rng, const Terrain &T, double x, double y, double c, double lo, double hi)
    {
        const int k = std::uniform_int_distribution<int>(-3, 6)(rng);
        if (k > 3)
            return std::uniform_real_distribution<double>(lo, hi)(rng);
        double z = T.height(x, y) + c;
        for (int i = 0; i < std::abs(k); ++i)
            z = std::nextafter(z, k > 0 ? 1e300 : -1e300);
        return z;
    }

    /// A coordinate: often on a grid point or a block border, sometimes outside the grid.
    double coordinate(std::mt19937_64 &rng, double o, double d, std::size_t n)
    {
        const double u = std::uniform_real_distribution<double>(-0.1, 1.1)(rng) * static_cast<double>(n - 1);
        switch (std::uniform_int_distribution<int>(0, 3)(rng))
        {
            case 0:
                return o + d * std::round(u);
            case 1:
                return o + d * Terrain::blockSize * std::round(u / Terrain::blockSize);
            default:
                return o + d * u;
        }
    }

    /// pointValid() without any of the fast paths: bounds, height(), hypot to every cylinder.
    bool plainPointValid(const UavModel &m, const Point3 &p)
    {
        if (!m.inBounds(p) || !(p[2] >= m.world.terrain->height(p[0], p[1]) + m.world.terrainClearance))
            return false;
        for (const Cylinder &c : m.threats->cylinders())
        {
            const double r = m.threats->inflation();
            if (p[2] >= c.zmin - r && p[2] <= c.zmax + r && std::hypot(p[0] - c.x, p[1] - c.y) < c.radius + r)
                return false;
        }
        return true;
    }

    /// The motion validator's terrain pieces (UavModel::firstTerrainFailure), one
    /// Terrain::segmentAbove each.
    std::size_t plainFirstFailure(const UavModel &m, const Point3 &a, const Point3 &b)
    {
        const std::size_t n = std::max<std::size_t>(
            1, static_cast<std::size_t>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / m.terrainResolution)));
        auto point = [&](std::size_t k)
        {
            const double t = static_cast<double>(k) / static_cast<double>(n);
            return Point3{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
        };
        for (std::size_t k = 0; k < n; ++k)
            if (!m.world.terrain->segmentAbove(point(k), point(k + 1), m.world.terrainClearance))
                return k;
        return n;
    }

    /// A segment of the world whose ends are near the terrain (it dips in and out of it).
    std::pair<Point3, Point3> segmentNearGround(std::mt19937_64 &rng, const World &w, double reach)
    {
        std::uniform_real_distribution<double> X(w.xmin, w.xmax), Y(w.ymin, w.ymax), D(-reach, reach), Z(-40, 60);
        Point3 a{X(rng), Y(rng), 0}, b{a[0] + D(rng), a[1] + D(rng), 0};
        a[2] = w.terrain->height(a[0], a[1]) + Z(rng);
        b[2] = w.terrain->height(b[0], b[1]) + Z(rng);
        return {a, b};
    }
}  // namespace

TEST(UavFastChecks, AboveEqualsTheHeightTest)
{
    std::mt19937_64 rng(1);
    for (const TerrainPtr &T : {Terrain::paperPeaks(), roughTerrain(), Terrain::flat(3.0, 0, 10, 0, 10)})
    {
        std::size_t mismatches = 0, boundary = 0;
        for (int k = 0; k < 200000; ++k)
        {
            const double x = coordinate(rng, T->x0(), T->dx(), T->cols());
            const double y = coordinate(rng, T->y0(), T->dy(), T->rows());
            const double c = k % 2 ? 0.0 : 1.5;
            const double z = nearOrAnywhere(rng, *T, x, y, c, T->minHeight() - 10, T->maxHeight() + 10);
            const bool plain = z >= T->height(x, y) + c;
            mismatches += T->above(x, y, z, c) != plain;
            boundary += z == T->height(x, y) + c;
        }
        EXPECT_EQ(mismatches, 0u);
        EXPECT_GT(boundary, 1000u);  // the queries do test the boundary
    }
}

TEST(UavFastChecks, BoundsOverContainEveryHeightOfTheBox)
{
    std::mt19937_64 rng(2);
    for (const TerrainPtr &T : {Terrain::paperPeaks(), roughTerrain()})
    {
        std::uniform_real_distribution<double> S(0, 300 * T->dx()), V(0, 1);
        for (int k = 0; k < 5000; ++k)
        {
            const double x0 = coordinate(rng, T->x0(), T->dx(), T->cols()),
                         y0 = coordinate(rng, T->y0(), T->dy(), T->rows());
            const double x1 = x0 + S(rng) * (k % 3 == 0 ? 0.01 : 1.0), y1 = y0 + S(rng) * (k % 3 == 0 ? 0.01 : 1.0);
            double lo, hi;
            T->boundsOver(x0, x1, y0, y1, lo, hi);
            for (int i = 0; i < 20; ++i)
            {
                const double h = T->height(x0 + V(rng) * (x1 - x0), y0 + V(rng) * (y1 - y0));
                ASSERT_LE(lo, h) << x0 << " " << x1 << " " << y0 << " " << y1;
                ASSERT_GE(hi, h) << x0 << " " << x1 << " " << y0 << " " << y1;
            }
            const double corner = T->height(x1, y1);
            ASSERT_LE(lo, corner);
            ASSERT_GE(hi, corner);
        }
    }
}

TEST(UavFastChecks, ThreatTestsEqualHypotOverEveryCylinder)
{
    World w = World::paper();
    w.threats.push_back({500, 500, 30, 100, 180});  // a finite one too
    const UavModel m(w);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> A(0, 2 * M_PI), Z(m.zlo, m.zhi), U(-1, 1);
    std::size_t mismatches = 0;
    for (int k = 0; k < 200000; ++k)
    {
        // A point at the wall of a cylinder, up to a relative 1e-11 inside or outside.
        const Cylinder &c = m.threats->cylinders()[static_cast<std::size_t>(k) % m.threats->size()];
        const double R = c.radius + m.threats->inflation(), r = R * (1 + 1e-11 * U(rng)), a = A(rng);
        const double top = std::isfinite(c.zmax) ? c.zmax + m.threats->inflation() : Z(rng);
        const Point3 p{c.x + r * std::cos(a), c.y + r * std::sin(a), k % 5 ? Z(rng) : top};
        bool plain = true;
        for (const Cylinder &d : m.threats->cylinders())
        {
            const double i = m.threats->inflation();
            if (p[2] >= d.zmin - i && p[2] <= d.zmax + i && std::hypot(p[0] - d.x, p[1] - d.y) < d.radius + i)
                plain = false;
        }
        mismatches += m.threats->pointClear(p) != plain;
    }
    EXPECT_EQ(mismatches, 0u);
}

TEST(UavFastChecks, TerrainPiecesOfAMotionEqualOneTestEach)
{
    for (const bool rough : {false, true})
    {
        World w = World::paper();
        if (rough)
        {
            w.terrain = roughTerrain();
            w.xmin = -3, w.xmax = -3 + 156 * 0.7, w.ymin = 5, w.ymax = 5 + 202 * 0.7;
            w.threats.clear();
            w.start = {w.xmin + 1, w.ymin + 1, w.start[2]};
            w.goal = {w.xmax - 1, w.ymax - 1, w.goal[2]};
        }
        const UavModel m(w);
        std::mt19937_64 rng(4);
        std::size_t failing = 0;
        for (int k = 0; k < 20000; ++k)
        {
            auto [a, b] = segmentNearGround(rng, m.world, k % 4 ? 30 : 400);
            std::size_t n;
            const std::size_t fast = m.firstTerrainFailure(a, b, n);
            ASSERT_EQ(fast, plainFirstFailure(m, a, b)) << k;
            failing += fast < n;
        }
        EXPECT_GT(failing, 2000u);
        EXPECT_LT(failing, 19900u);  // and some pass (few on the rough terrain)
    }
}

TEST(UavFastChecks, InvalidSamplesEqualOneIsValidEach)
{
    const UavModel model(World::paper());
    auto mp = std::make_shared<const UavModel>(World::paper());
    auto space = makeUavStateSpace(*mp);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto checker = std::make_shared<UavValidityChecker>(si, mp);
    si->setStateValidityChecker(checker);
    si->setup();
    ob::ScopedState<> a(space), b(space), probe(space), probe2(space);
    std::mt19937_64 rng(5);
    std::size_t some = 0, polls = 0;
    for (int k = 0; k < 20000; ++k)
    {
        auto [p, q] = segmentNearGround(rng, mp->world, k % 4 ? 60 : 700);
        if (k % 7 == 0)  // through a threat
            q = {mp->threats->cylinders()[0].x, mp->threats->cylinders()[0].y, q[2]};
        for (int i = 0; i < 3; ++i)
            a[i] = p[i], b[i] = q[i];
        const std::size_t n = 1 + static_cast<std::size_t>(k % 97);
        std::size_t plain = 0;
        for (std::size_t j = 0; j < n; ++j)
        {
            space->interpolate(a.get(), b.get(), (static_cast<double>(j) + 0.5) / static_cast<double>(n), probe.get());
            plain += !plainPointValid(*mp, toPoint(probe.get()));
        }
        ASSERT_EQ(checker->invalidSamples(*space, a.get(), b.get(), n, probe2.get(), [&] { ++polls; }), plain) << k;
        some += plain > 0 && plain < n;
    }
    EXPECT_GT(some, 2000u);  // partly invalid segments: the runs' boundaries are tested
    EXPECT_GT(polls, 0u);
}

TEST(UavFastChecks, WaypointFitnessIsTheSameWithAndWithoutTheSampler)
{
    const auto sc = ompl_mcoa::worlds::makeScenario("uav");
    auto ss = sc->makeSetup();
    ss->setup();
    std::mt19937_64 rng(6);
    const std::size_t infeasible = ompl_mcoa::test::expectSameFitnessWithAndWithoutSampler(*ss, 8, rng);
    EXPECT_GT(infeasible, 100u);
}
