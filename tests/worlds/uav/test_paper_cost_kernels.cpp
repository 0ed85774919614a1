// The vector kernels of the paper's cost against its scalar code (the golden tests check every
// kernel against the reference too): the same terms to 1e-12 on random points, on points that
// make zero-length segments (the reference's J4 fallback) and with bucketed threats; AVX2 and
// AVX-512 bit for bit; batchFitness() equal to fitness() point by point; the terrain cell found
// without a division on half-integer grid coordinates. About 1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ompl_mcoa/worlds/uav/PaperCost.h"
#include "ompl_mcoa/worlds/uav/World.h"

using namespace ompl_mcoa::worlds::uav;

namespace
{
    std::vector<PaperCostKernel> vectorKernels()
    {
        std::vector<PaperCostKernel> out;
        for (PaperCostKernel k : {PaperCostKernel::Avx2, PaperCostKernel::Avx512})
            if (PaperCost::kernelAvailable(k))
                out.push_back(k);
        return out;
    }

    /// n points in the bounds; every third one has some coordinates on a bound (r = 0 makes a
    /// zero-length segment, psi and phi at their limits push paths against the map's edges).
    std::vector<double> points(const PaperCost &c, std::size_t n, unsigned seed)
    {
        std::mt19937_64 rng(seed);
        const std::size_t d = c.dimension();
        std::vector<double> x(n * d);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < d; ++j)
            {
                const double lo = c.lowerBounds()[j], hi = c.upperBounds()[j];
                double v = std::uniform_real_distribution<double>(lo, hi)(rng);
                if (i % 3 == 2 && rng() % 3 == 0)
                    v = rng() % 2 ? lo : hi;
                x[i * d + j] = v;
            }
        return x;
    }

    World manyThreats()
    {
        World w = World::paper();
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> U(1, 1000), R(5, 40);
        w.threats.clear();
        for (int i = 0; i < 100; ++i)  // above 64: J2 reads buckets
            w.threats.push_back(Cylinder{U(rng), U(rng), R(rng)});
        return w;
    }

    void expectNear(double got, double want, const char *what, std::size_t i)
    {
        EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, std::fabs(want))) << what << " of path " << i;
    }

    void compareWithScalar(const World &w, unsigned uavs, PaperCostKernel k)
    {
        PaperCost scalar(w, uavs), vec(w, uavs);
        scalar.setKernel(PaperCostKernel::Scalar);
        vec.setKernel(k);
        const std::size_t n = 300;
        const auto X = points(scalar, n, 3 + uavs);
        std::size_t zeroSegments = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const double *x = X.data() + i * scalar.dimension();
            const auto a = scalar.evaluateAll(x), b = vec.evaluateAll(x);
            for (unsigned u = 0; u < uavs; ++u)
            {
                expectNear(b[u].J1, a[u].J1, "J1", i);
                expectNear(b[u].J2, a[u].J2, "J2", i);
                expectNear(b[u].J3, a[u].J3, "J3", i);
                expectNear(b[u].J4, a[u].J4, "J4", i);
                expectNear(b[u].cost, a[u].cost, "cost", i);
                EXPECT_EQ(b[u].collisions, a[u].collisions) << "path " << i;
                const auto pa = scalar.decode(x + u * scalar.blockSize()), pb = vec.decode(x + u * vec.blockSize());
                for (std::size_t p = 0; p + 1 < pa.size(); ++p)
                {
                    expectNear(pb[p].x, pa[p].x, "x", i);
                    expectNear(pb[p].zabs, pa[p].zabs, "z", i);
                    zeroSegments += pa[p].x == pa[p + 1].x && pa[p].y == pa[p + 1].y;
                }
            }
        }
        EXPECT_GT(zeroSegments, 10u) << "the points made too few zero-length segments to test J4's fallback";
    }
}  // namespace

TEST(PaperCostKernels, EveryVectorKernelMatchesTheScalarCode)
{
    if (vectorKernels().empty())
        GTEST_SKIP() << "no vector kernel on this CPU or build (best: " << toString(PaperCost::bestKernel()) << ")";
    for (PaperCostKernel k : vectorKernels())
    {
        SCOPED_TRACE(toString(k));
        compareWithScalar(World::paper(), 1, k);
        compareWithScalar(World::paper(), 5, k);
        compareWithScalar(manyThreats(), 2, k);
        // 3n variables not a multiple of the lanes: the transposed reads' column-by-column rest.
        for (unsigned waypoints : {1u, 5u})
        {
            World w = World::paper();
            w.waypoints = waypoints;
            compareWithScalar(w, 3, k);
        }
    }
}

TEST(PaperCostKernels, Avx2AndAvx512GiveTheSameBits)
{
    if (vectorKernels().size() < 2)
        GTEST_SKIP() << "needs both AVX2 and AVX-512";
    PaperCost a(World::paper()), b(World::paper());
    a.setKernel(PaperCostKernel::Avx2);
    b.setKernel(PaperCostKernel::Avx512);
    const std::size_t n = 101;
    const auto X = points(a, n, 11);
    std::vector<double> fa(n), fb(n);
    a.batchFitness(X.data(), n, fa.data());
    b.batchFitness(X.data(), n, fb.data());
    EXPECT_EQ(fa, fb);
}

TEST(PaperCostKernels, ANonFiniteCoordinateIsNoCrashAndEveryKernelAgreesOnTheFitness)
{
    // No optimizer of the core proposes such a point (they stay in the bounds), but a caller of
    // fitness() may. A NaN grid coordinate reads terrain cell 0 in every kernel; the vector
    // kernels' NaN test had been an ordered compare, which let a NaN index through (a crash).
    PaperCost scalar(World::paper());
    scalar.setKernel(PaperCostKernel::Scalar);
    const std::size_t n = 60, d = scalar.dimension();
    auto X = points(scalar, n, 21);
    std::mt19937_64 rng(5);
    const double kinds[] = {std::nan(""), INFINITY, -INFINITY};
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 1 + static_cast<int>(i % 3); ++k)
            X[i * d + rng() % d] = kinds[rng() % 3];
    std::vector<double> want(n);
    scalar.batchFitness(X.data(), n, want.data());
    for (PaperCostKernel kernel : vectorKernels())
    {
        PaperCost vec(World::paper());
        vec.setKernel(kernel);
        std::vector<double> got(n);
        vec.batchFitness(X.data(), n, got.data());
        for (std::size_t i = 0; i < n; ++i)
        {
            if (std::isnan(want[i]))
            {
                EXPECT_TRUE(std::isnan(got[i])) << toString(kernel) << ", point " << i << ": " << got[i];
            }
            else
            {
                EXPECT_EQ(got[i], want[i]) << toString(kernel) << ", point " << i;
            }
        }
    }
}

TEST(PaperCostKernels, BatchEqualsPointByPointBitForBit)
{
    for (PaperCostKernel k : {PaperCostKernel::Scalar, PaperCostKernel::Avx2, PaperCostKernel::Avx512})
    {
        if (!PaperCost::kernelAvailable(k))
            continue;
        SCOPED_TRACE(toString(k));
        PaperCost c(World::paper());
        c.setKernel(k);
        EXPECT_EQ(c.hasBatchFitness(), k != PaperCostKernel::Scalar);
        const std::size_t n = 157;  // three chunks of 51 points and a rest, not a multiple of a lane count
        const auto X = points(c, n, 5);
        std::vector<double> batch(n);
        c.batchFitness(X.data(), n, batch.data());
        for (std::size_t i = 0; i < n; ++i)
        {
            const double one = c.fitness(X.data() + i * c.dimension());
            EXPECT_EQ(batch[i], one) << "point " << i;
            double sum = 0;
            for (const auto &t : c.evaluateAll(X.data() + i * c.dimension()))
                sum += t.cost;
            EXPECT_EQ(sum, one) << "point " << i << ": the terms do not add up to the fitness";
        }
    }
}

TEST(PaperCostKernels, TheBestKernelIsTheDefaultAndAMissingOneIsAnError)
{
    PaperCost c(World::paper());
    EXPECT_EQ(c.kernel(), PaperCost::bestKernel());
    EXPECT_TRUE(PaperCost::kernelAvailable(PaperCostKernel::Scalar));
    for (PaperCostKernel k : {PaperCostKernel::Avx2, PaperCostKernel::Avx512})
        if (!PaperCost::kernelAvailable(k))
        {
            try
            {
                c.setKernel(k);
                ADD_FAILURE() << "setKernel(" << toString(k) << ") did not throw";
            }
            catch (const std::invalid_argument &e)
            {
                EXPECT_NE(std::string(e.what()).find(toString(k)), std::string::npos) << e.what();
            }
            EXPECT_EQ(c.kernel(), PaperCost::bestKernel());
        }
}

// The kernels find the terrain cell by a multiplication with 1 / step and take the division
// only where a lane is within 1e-9 of a half-integer grid coordinate, where the product may
// round to the other cell. Points placed on half-integer coordinates of grids whose step has no
// exact reciprocal (all r = 0: every point at the start) must read the reference's cell; the
// test also checks that the product alone would have read another cell for some of them.
TEST(PaperCostKernels, TheTerrainCellIsTheReferencesOnHalfIntegerCoordinates)
{
    if (vectorKernels().empty())
        GTEST_SKIP() << "no vector kernel on this CPU or build";
    std::size_t productWouldMiss = 0, points = 0;
    for (double step : {0.3, 0.7, 1.1, 3.3})
    {
        const std::size_t n = static_cast<std::size_t>(1000 / step) + 2;
        std::vector<double> h(n * n);
        for (std::size_t k = 0; k < h.size(); ++k)
            h[k] = static_cast<double>(k);  // a wrong cell reads another height
        World w = World::paper();
        w.terrain = std::make_shared<const Terrain>(n, n, std::move(h), 1.0, 1.0, step, step);
        for (int k = 2; k < 300; k += 7)
        {
            const double p = 1.0 + step * (k - 0.5);
            w.start = {{p, p, 50}};
            PaperCost scalar(w, 1), vec(w, 1);
            scalar.setKernel(PaperCostKernel::Scalar);
            std::vector<double> x(scalar.dimension(), 0.0);  // r = 0: the waypoints stay at the start
            const auto a = scalar.decode(x.data());
            const double u = (p - 1.0) / step + 1, v = (p - 1.0) * (1.0 / step) + 1;
            productWouldMiss += std::round(u) != std::round(v);
            ++points;
            for (PaperCostKernel kern : vectorKernels())
            {
                vec.setKernel(kern);
                const auto b = vec.decode(x.data());
                for (std::size_t q = 0; q < a.size(); ++q)
                    EXPECT_EQ(b[q].zabs - b[q].zrel, a[q].zabs - a[q].zrel)
                        << toString(kern) << ", step " << step << ", k " << k << ", point " << q;
            }
        }
    }
    EXPECT_GT(productWouldMiss, 0u) << "of " << points << " points: the test does not reach the division";
}
