// STOMP (optim/algorithms/STOMP.h) against the paper's Table I: the smoothing matrix M and the
// noise covariance R^-1 for small n by hand, the rollout probabilities for given costs, one
// whole iteration recomputed from the evaluated points, then a known-answer convergence on a
// smooth trajectory problem and bad settings. Well under 1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/SubBox.h"
#include "ompl_mcoa/optim/TestFunctions.h"
#include "ompl_mcoa/optim/algorithms/STOMP.h"

using namespace ompl_mcoa::optim;

namespace
{
    Budget budget(std::size_t iterations, std::size_t evaluations = Budget::unlimited)
    {
        Budget b;
        b.iterations = iterations;
        b.evaluations = evaluations;
        return b;
    }

    /// A problem whose points have `p` coordinates, recording every evaluated point.
    class Recorded : public Problem
    {
    public:
        Recorded(std::size_t dim, std::size_t p, double lo, double hi, FunctionProblem::Function f)
          : lower_(dim, lo), upper_(dim, hi), p_(p), f_(std::move(f))
        {
        }
        std::size_t dimension() const override
        {
            return lower_.size();
        }
        const std::vector<double> &lowerBounds() const override
        {
            return lower_;
        }
        const std::vector<double> &upperBounds() const override
        {
            return upper_;
        }
        std::size_t pointDimension() const override
        {
            return p_;
        }
        double fitness(const double *x) const override
        {
            points.emplace_back(x, x + dimension());
            return f_(x, dimension());
        }
        mutable std::vector<std::vector<double>> points;

    private:
        std::vector<double> lower_, upper_;
        std::size_t p_;
        FunctionProblem::Function f_;
    };

    double sphere(const double *x, std::size_t d)
    {
        double s = 0.0;
        for (std::size_t j = 0; j < d; ++j)
            s += (x[j] - 0.3 * static_cast<double>(j)) * (x[j] - 0.3 * static_cast<double>(j));
        return s;
    }
}  // namespace

TEST(StompMatrices, SmoothingMatrixIsRInverseWithColumnsScaledToAMaximumOfOneOverN)
{
    // n = 1: R = [6], M = [1].
    EXPECT_DOUBLE_EQ(StompSmoothing(1).smoothingMatrix()[0], 1.0);
    // n = 2: R = [[6, -4], [-4, 6]], R^-1 = [[6, 4], [4, 6]] / 20; columns scaled to max 1/2.
    const std::vector<double> m2 = StompSmoothing(2).smoothingMatrix();
    const std::vector<double> e2 = {1.0 / 2, 1.0 / 3, 1.0 / 3, 1.0 / 2};
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_NEAR(m2[i], e2[i], 1e-15) << i;
    // n = 3: R = [[6, -4, 1], [-4, 6, -4], [1, -4, 6]], det 50,
    // R^-1 = [[20, 20, 10], [20, 35, 20], [10, 20, 20]] / 50; column maxima 20, 35, 20 -> 1/3.
    const StompSmoothing s3(3);
    const std::vector<double> m3 = s3.smoothingMatrix();
    const std::vector<double> e3 = {1.0 / 3, 4.0 / 21, 1.0 / 6,  //
                                    1.0 / 3, 1.0 / 3,  1.0 / 3,  //
                                    1.0 / 6, 4.0 / 21, 1.0 / 3};
    for (std::size_t i = 0; i < 9; ++i)
        EXPECT_NEAR(m3[i], e3[i], 1e-15) << i;
    EXPECT_NEAR(s3.maxVariance(), 35.0 / 50.0, 1e-15);
    // R^-1 itself: solve() applied to the unit vectors.
    std::vector<double> c{0.0, 1.0, 0.0};
    s3.solve(c.data());
    EXPECT_NEAR(c[0], 0.4, 1e-15);
    EXPECT_NEAR(c[1], 0.7, 1e-15);
    EXPECT_NEAR(c[2], 0.4, 1e-15);
}

TEST(StompMatrices, NoiseHasCovarianceRInverseNormalisedToAUnitLargestVariance)
{
    const StompSmoothing s3(3);
    Rng rng(4);
    const std::size_t samples = 200000;
    double cov[3][3] = {};
    std::vector<double> e(3);
    for (std::size_t k = 0; k < samples; ++k)
    {
        s3.sample(rng, e.data());
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                cov[i][j] += e[i] * e[j] / samples;
    }
    const double expected[3][3] = {{20, 20, 10}, {20, 35, 20}, {10, 20, 20}};  // R^-1 * 50, / 35 after scaling
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            EXPECT_NEAR(cov[i][j], expected[i][j] / 35.0, 0.01) << i << "," << j;  // 4 sigma of the estimate
}

TEST(StompWeights, ProbabilitiesFollowTheExponentiatedNormalisedCost)
{
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<double> p = STOMP::weights({1.0, 2.0, 3.0}, 10.0);
    const double z = 1.0 + std::exp(-5.0) + std::exp(-10.0);
    EXPECT_NEAR(p[0], 1.0 / z, 1e-15);
    EXPECT_NEAR(p[1], std::exp(-5.0) / z, 1e-15);
    EXPECT_NEAR(p[2], std::exp(-10.0) / z, 1e-15);
    // Invariant to shifting and scaling the costs (the (S - min)/(max - min) normalisation).
    const std::vector<double> q = STOMP::weights({-7.0, 13.0, 33.0}, 10.0);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(q[k], p[k], 1e-15);
    for (double w : STOMP::weights({4.0, 4.0, 4.0, 4.0}, 10.0))
        EXPECT_DOUBLE_EQ(w, 0.25);
    for (double w : STOMP::weights({1.0, 5.0}, 0.0))  // h = 0: no preference
        EXPECT_DOUBLE_EQ(w, 0.5);
    const std::vector<double> r = STOMP::weights({inf, 2.0, 4.0}, 1.0);
    EXPECT_EQ(r[0], 0.0);
    EXPECT_NEAR(r[1], 1.0 / (1.0 + std::exp(-1.0)), 1e-15);
    for (double w : STOMP::weights({inf, inf}, 10.0))
        EXPECT_DOUBLE_EQ(w, 0.5);
}

TEST(StompUpdate, OneIterationIsThetaPlusMTimesTheProbabilityWeightedNoise)
{
    // Recomputed from the evaluated points with the hand-computed M: one trajectory of 3
    // timesteps (point dimension 1), 2 timesteps of 2-D points, and an unstructured problem
    // (3 coordinates of one timestep each: M = [1]).
    struct Case
    {
        std::size_t dim, p;
        std::vector<double> M;  // n x n
    };
    const std::vector<Case> cases = {
        {3, 1, {1.0 / 3, 4.0 / 21, 1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 3, 1.0 / 6, 4.0 / 21, 1.0 / 3}},
        {4, 2, {1.0 / 2, 1.0 / 3, 1.0 / 3, 1.0 / 2}},
        {3, 0, {1.0}},
    };
    for (const Case &c : cases)
    {
        Recorded prob(c.dim, c.p, -1000.0, 1000.0, sphere);  // wide: no rollout is clamped
        const std::size_t K = 4, p = c.p == 0 ? c.dim : c.p, n = c.dim / p;
        auto a = createAlgorithm("STOMP");
        a->setPopulationSize(K);
        a->params().set("h", "3");
        const Result r = a->run(prob, budget(1));
        ASSERT_EQ(prob.points.size(), K + K + 1);
        ASSERT_EQ(r.evaluations, 2 * K + 1);
        std::size_t best = 0;
        for (std::size_t k = 1; k < K; ++k)
            if (sphere(prob.points[k].data(), c.dim) < sphere(prob.points[best].data(), c.dim))
                best = k;
        const std::vector<double> theta0 = prob.points[best];
        std::vector<double> S;
        for (std::size_t k = 0; k < K; ++k)
            S.push_back(sphere(prob.points[K + k].data(), c.dim));
        const std::vector<double> P = STOMP::weights(S, 3.0);
        std::vector<double> dtilde(c.dim, 0.0);
        for (std::size_t k = 0; k < K; ++k)
            for (std::size_t j = 0; j < c.dim; ++j)
                dtilde[j] += P[k] * (prob.points[K + k][j] - theta0[j]);
        const std::vector<double> &theta1 = prob.points.back();
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t q = 0; q < p; ++q)
            {
                double d = 0.0;
                for (std::size_t l = 0; l < n; ++l)
                    d += c.M[i * n + l] * dtilde[l * p + q];
                EXPECT_NEAR(theta1[i * p + q], theta0[i * p + q] + d, 1e-9) << "dim " << c.dim << " entry " << i;
            }
        const auto &stomp = dynamic_cast<const STOMP &>(*a);
        EXPECT_EQ(stomp.trajectory(), theta1);
        EXPECT_DOUBLE_EQ(stomp.noiseScale(), 0.1 * 0.99);
    }
}

TEST(StompConvergence, ReachesTheKnownMinimumOfASmoothTrajectoryProblem)
{
    // 12 waypoints in the plane, the cost their squared distance to a smooth curve: minimum 0
    // at the curve. From the straight line at 0 (the warm start, cost 60.2), 1000 iterations of
    // 20 rollouts. Seeds 1..30 (Release): worst cost 0.061, worst coordinate error 0.144.
    const std::size_t n = 12, p = 2;
    auto curve = [](std::size_t j)
    {
        const double s = static_cast<double>(j / 2 + 1) / 13.0;
        return j % 2 == 0 ? 3.0 * std::sin(3.14159265358979 * s) : 2.0 * s * (1.0 - s);
    };
    Recorded prob(n * p, p, -5.0, 5.0,
                  [&](const double *x, std::size_t d)
                  {
                      double s = 0.0;
                      for (std::size_t j = 0; j < d; ++j)
                          s += (x[j] - curve(j)) * (x[j] - curve(j));
                      return s;
                  });
    for (std::uint64_t seed : {1u, 2u, 3u})
    {
        auto a = createAlgorithm("STOMP");
        a->setPopulationSize(20);
        a->setSeed(seed);
        a->setInitialPoints({std::vector<double>(n * p, 0.0)});
        const Result r = a->run(prob, budget(1000));
        EXPECT_EQ(r.evaluations, 20u + 1000u * 21u);
        EXPECT_LT(r.bestValue, 0.2) << "seed " << seed << ": from " << r.history.front().best;
        for (std::size_t j = 0; j < n * p; ++j)
            EXPECT_NEAR(r.bestPoint[j], curve(j), 0.3) << "seed " << seed << " coordinate " << j;
    }
    // The unstructured 10-D shifted sphere (independent coordinates), from random points:
    // seeds 1..30 gain 3.5 to 4.3 decades in 200 iterations.
    auto sp = makeTestProblem(TestFunction::Sphere, 10, -100, 100, testShift(10, 40));
    auto a = createAlgorithm("STOMP");
    const Result r = a->run(*sp, budget(200));
    EXPECT_LT(r.bestValue, 1e-3 * r.history.front().best);
    const std::vector<double> optimum = testShift(10, 40);
    for (std::size_t j = 0; j < 10; ++j)
        EXPECT_NEAR(r.bestPoint[j], optimum[j], 1.0) << j;
}

TEST(StompSettings, BadValuesAndStructuresAreRefusedWithTheAcceptedRange)
{
    auto a = createAlgorithm("STOMP");
    auto message = [&](const std::string &k, const std::string &v)
    {
        try
        {
            a->params().set(k, v);
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(a->params().get("h"), "10");
    EXPECT_NE(message("h", "-1").find("accepted range [0, 1000]"), std::string::npos);
    EXPECT_NE(message("noise_stddev", "0").find("accepted range [1e-06, 1]"), std::string::npos);
    EXPECT_NE(message("noise_decay", "1.5").find("accepted range [0.5, 1]"), std::string::npos);
    EXPECT_NE(message("noise_min", "nan").find("parameter 'noise_min'"), std::string::npos);
    a->setPopulationSize(1);
    auto sp = makeTestProblem(TestFunction::Sphere, 4, -1, 1);
    EXPECT_THROW(a->run(*sp, budget(1)), std::invalid_argument);
    // A point dimension that does not divide the dimension: validate() names it.
    Recorded odd(5, 2, -1.0, 1.0, sphere);
    a->setPopulationSize(4);
    try
    {
        a->run(odd, budget(1));
        FAIL() << "a point dimension of 2 for dimension 5 was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("point dimension 2 does not divide the dimension 5"), std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(odd.points.empty());
    // The structure survives a moved frame (the meta-algorithm Restarts searches a SubBox).
    EXPECT_EQ(SubBox(odd).pointDimension(), 2u);
}
