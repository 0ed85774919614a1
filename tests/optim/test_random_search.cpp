// The null optimizer (RandomSearch, registered as "Random"): its proposals are uniform in the
// box and independent of the population, warm-start points are kept but never guide it, and
// it costs N evaluations per iteration. The registry-wide contract (seeds, threads, budgets,
// bounds) is in test_algorithms.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/TestFunctions.h"

using namespace ompl_mcoa::optim;

namespace
{
    /// Records every evaluated point (single-threaded use).
    class Recording : public Problem
    {
    public:
        Recording(std::vector<double> lo, std::vector<double> hi) : lo_(std::move(lo)), hi_(std::move(hi))
        {
        }
        std::size_t dimension() const override
        {
            return lo_.size();
        }
        const std::vector<double> &lowerBounds() const override
        {
            return lo_;
        }
        const std::vector<double> &upperBounds() const override
        {
            return hi_;
        }
        double fitness(const double *x) const override
        {
            points.emplace_back(x, x + lo_.size());
            double s = 0.0;
            for (std::size_t j = 0; j < lo_.size(); ++j)
                s += (x[j] - 0.3 * hi_[j]) * (x[j] - 0.3 * hi_[j]);
            return s;
        }
        mutable std::vector<std::vector<double>> points;

    private:
        std::vector<double> lo_, hi_;
    };

    Result runRandom(const Problem &p, std::size_t n, std::size_t iterations, std::uint64_t seed,
                     std::vector<std::vector<double>> warm = {})
    {
        auto a = createAlgorithm("random");
        a->setPopulationSize(n);
        a->setSeed(seed);
        a->setInitialPoints(std::move(warm));
        Budget b;
        b.iterations = iterations;
        return a->run(p, b);
    }
}  // namespace

TEST(RandomSearch, IsRegisteredAsTheNullOptimizerWithoutParametersOfItsOwn)
{
    auto a = createAlgorithm("RANDOM");
    EXPECT_EQ(a->name(), "Random");
    EXPECT_EQ(canonicalAlgorithmName("random"), "Random");
    EXPECT_EQ(a->params().all().size(), 3u);  // population_size, seed, threads
}

TEST(RandomSearch, ProposalsAreUniformInEveryCoordinateOfAnUnequalBox)
{
    // Unequal ranges per coordinate; 40 x 250 = 10,000 proposals after the initial population.
    Recording p({-3.0, 10.0, 0.0}, {5.0, 10.5, 1e-3});
    runRandom(p, 40, 250, 7);
    ASSERT_EQ(p.points.size(), 40u * 251u);
    for (std::size_t j = 0; j < 3; ++j)
    {
        const double lo = p.lowerBounds()[j], hi = p.upperBounds()[j], w = hi - lo;
        double mean = 0.0, var = 0.0;
        std::vector<std::size_t> bins(10, 0);
        for (const auto &x : p.points)
        {
            ASSERT_GE(x[j], lo);
            ASSERT_LE(x[j], hi);
            mean += x[j];
            ++bins[std::min<std::size_t>(9, static_cast<std::size_t>((x[j] - lo) / w * 10.0))];
        }
        const double n = static_cast<double>(p.points.size());
        mean /= n;
        for (const auto &x : p.points)
            var += (x[j] - mean) * (x[j] - mean);
        var /= n;
        // Mean within 5 standard errors of (lo + hi)/2, variance within 5 % of w^2 / 12, and
        // every tenth of the range holding 10 % +- 1.2 % of the points (about 4 sigma).
        EXPECT_NEAR(mean, (lo + hi) / 2.0, 5.0 * w / std::sqrt(12.0 * n)) << "coordinate " << j;
        EXPECT_NEAR(var, w * w / 12.0, 0.05 * w * w / 12.0) << "coordinate " << j;
        for (std::size_t b = 0; b < 10; ++b)
            EXPECT_NEAR(static_cast<double>(bins[b]) / n, 0.1, 0.012) << "coordinate " << j << " bin " << b;
    }
}

TEST(RandomSearch, WarmStartPointsAreKeptButDoNotChangeTheProposals)
{
    Recording cold({-1, -1, -1, -1}, {1, 1, 1, 1});
    Recording warm({-1, -1, -1, -1}, {1, 1, 1, 1});
    const std::vector<double> optimum{0.3, 0.3, 0.3, 0.3};  // the fitness's minimum, value 0
    const Result rc = runRandom(cold, 10, 30, 3);
    const Result rw = runRandom(warm, 10, 30, 3, {optimum});
    ASSERT_EQ(cold.points.size(), warm.points.size());
    // The warm start takes row 0 and no random draws, so the warm run evaluates the cold run's
    // points delayed by one: the same uniform stream, whatever the population holds.
    EXPECT_EQ(warm.points[0], optimum);
    for (std::size_t k = 1; k < warm.points.size(); ++k)
        ASSERT_EQ(warm.points[k], cold.points[k - 1]) << k;
    EXPECT_EQ(rw.bestValue, 0.0);
    EXPECT_EQ(rw.bestPoint, optimum);
    EXPECT_GT(rc.bestValue, 0.0);
}

TEST(RandomSearch, CostsNEvaluationsPerIterationAndReturnsTheBestEvaluatedPoint)
{
    Recording p({-2, -2}, {2, 2});
    const Result r = runRandom(p, 12, 20, 5);
    EXPECT_EQ(r.evaluations, 12u * 21u);
    ASSERT_EQ(r.history.size(), 21u);
    for (std::size_t t = 0; t < r.history.size(); ++t)
        EXPECT_EQ(r.history[t].evaluations, 12u * (t + 1));
    double best = INFINITY;
    const auto evaluated = p.points;  // fitness() records into p.points, so iterate a copy
    for (const auto &x : evaluated)
        best = std::min(best, p.fitness(x.data()));
    EXPECT_EQ(r.bestValue, best);
}

TEST(RandomSearch, IsFarBehindMCOAOnAShiftedSphereAtTheSameIterations)
{
    // The point of a null optimizer: MCOA's update rules must beat it clearly (D = 10,
    // N = 30, T = 200; measured: Random ends near 1e3-1e4, MCOA below 10 on seeds 1..3).
    auto p = makeTestProblem(TestFunction::Sphere, 10, -100, 100, testShift(10, 40));
    for (std::uint64_t seed : {1u, 2u, 3u})
    {
        const Result r = runRandom(*p, 30, 200, seed);
        auto m = createAlgorithm("MCOA");
        m->setPopulationSize(30);
        m->setSeed(seed);
        Budget b;
        b.iterations = 200;
        const Result rm = m->run(*p, b);
        EXPECT_GT(r.bestValue, 100.0 * rm.bestValue) << "seed " << seed;
    }
}
