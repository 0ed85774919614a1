// MCOA and COA: known answers on shifted functions, the ablation switches, the evaluation
// accounting of the reference, and the fitness-sign handling of the foraging rule.
#include <gtest/gtest.h>

#include <cmath>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/TestFunctions.h"
#include "ompl_mcoa/optim/algorithms/COA.h"
#include "ompl_mcoa/optim/algorithms/MCOA.h"

using namespace ompl_mcoa::optim;

namespace
{
    Result run(Algorithm &a, const Problem &p, std::size_t n, std::size_t iters, std::uint64_t seed)
    {
        a.setPopulationSize(n);
        a.setSeed(seed);
        Budget b;
        b.iterations = iters;
        return a.run(p, b);
    }

    struct KnownAnswer
    {
        const char *algorithm;
        TestFunction fn;
        const char *label;
        double lo, hi;
        std::size_t dim;
        double threshold;  ///< every seed 1..5 must end below this
    };

    // Thresholds measured over seeds 1..20 (N = 30, T = 500 at D = 10; N = 50, T = 1000 at
    // D = 30; shift testShift(D, 0.4 hi)), set to about three to ten times the worst seed.
    // Measured worst (mean) of 20 seeds, MCOA / COA:
    //   sphere D10 0.79 (0.040) / 1.4e-3 (4.0e-4); D30 3.7 (0.77) / 4.0 (1.2)
    //   rosenbrock D10 399 (75) / 290 (61); D30 455 (242) / 778 (259)
    //   rastrigin D10 9.95 (7.6) / 8.96 (6.8); D30 58.9 (44.8) / 57.1 (49.0)
    // On these shifted functions MCOA is not better than COA; see benchmark/RESULTS.md.
    const KnownAnswer kAnswers[] = {
        {"MCOA", TestFunction::Sphere, "sphere", -100, 100, 10, 5.0},
        {"COA", TestFunction::Sphere, "sphere", -100, 100, 10, 0.02},
        {"MCOA", TestFunction::Sphere, "sphere", -100, 100, 30, 20.0},
        {"COA", TestFunction::Sphere, "sphere", -100, 100, 30, 20.0},
        {"MCOA", TestFunction::Rosenbrock, "rosenbrock", -30, 30, 10, 2000.0},
        {"COA", TestFunction::Rosenbrock, "rosenbrock", -30, 30, 10, 1500.0},
        {"MCOA", TestFunction::Rosenbrock, "rosenbrock", -30, 30, 30, 2500.0},
        {"COA", TestFunction::Rosenbrock, "rosenbrock", -30, 30, 30, 3000.0},
        {"MCOA", TestFunction::Rastrigin, "rastrigin", -5.12, 5.12, 10, 25.0},
        {"COA", TestFunction::Rastrigin, "rastrigin", -5.12, 5.12, 10, 25.0},
        {"MCOA", TestFunction::Rastrigin, "rastrigin", -5.12, 5.12, 30, 120.0},
        {"COA", TestFunction::Rastrigin, "rastrigin", -5.12, 5.12, 30, 120.0},
    };

    void PrintTo(const KnownAnswer &k, std::ostream *os)
    {
        *os << k.algorithm << " " << k.label << " D=" << k.dim << " threshold " << k.threshold;
    }

    class KnownAnswers : public ::testing::TestWithParam<KnownAnswer>
    {
    };
}  // namespace

TEST_P(KnownAnswers, ReachesMeasuredThresholdOnShiftedFunction)
{
    const KnownAnswer &k = GetParam();
    auto p = makeTestProblem(k.fn, k.dim, k.lo, k.hi, testShift(k.dim, 0.4 * k.hi));
    const std::size_t n = k.dim == 10 ? 30 : 50, T = k.dim == 10 ? 500 : 1000;
    for (std::uint64_t seed = 1; seed <= 5; ++seed)
    {
        auto a = createAlgorithm(k.algorithm);
        const Result r = run(*a, *p, n, T, seed);
        EXPECT_LT(r.bestValue, k.threshold) << k.algorithm << " " << k.label << " D=" << k.dim << " seed " << seed;
        // And it really optimised: well below the initial population's best (Rastrigin at D = 30
        // only gains about a factor 8-10 in this budget; the others gain orders of magnitude).
        EXPECT_LT(r.bestValue, r.history.front().best / 5.0);
    }
}

INSTANTIATE_TEST_SUITE_P(Crayfish, KnownAnswers, ::testing::ValuesIn(kAnswers),
                         [](const ::testing::TestParamInfo<KnownAnswer> &i) {
                             return std::string(i.param.algorithm) + "_" + i.param.label + "_D" +
                                    std::to_string(i.param.dim);
                         });

TEST(MCOA, AllStrategiesOffIsCOABitForBit)
{
    auto p = makeTestProblem(TestFunction::Rastrigin, 7, -5.12, 5.12, testShift(7, 2));
    for (std::uint64_t seed : {1u, 2u, 77u})
    {
        MCOA m;
        m.setOpposition(MCOA::Opposition::Off);
        m.setCentroidExploration(false);
        m.setAdaptiveCompetition(false);
        COA c;
        const Result rm = run(m, *p, 20, 150, seed), rc = run(c, *p, 20, 150, seed);
        ASSERT_EQ(rm.history.size(), rc.history.size());
        for (std::size_t i = 0; i < rm.history.size(); ++i)
        {
            ASSERT_EQ(rm.history[i].best, rc.history[i].best) << "iteration " << i;
            ASSERT_EQ(rm.history[i].evaluations, rc.history[i].evaluations);
        }
        EXPECT_EQ(rm.bestPoint, rc.bestPoint);
        EXPECT_EQ(m.population().x, c.population().x);
    }
}

TEST(MCOA, EachAblationSwitchChangesTheTrajectory)
{
    auto p = makeTestProblem(TestFunction::Sphere, 6, -50, 50, testShift(6, 20));
    MCOA full;
    const Result base = run(full, *p, 20, 60, 5);
    auto differs = [&](MCOA &variant)
    {
        const Result r = run(variant, *p, 20, 60, 5);
        return r.bestPoint != base.bestPoint || r.evaluations != base.evaluations;
    };
    MCOA a, b, c, d, e;
    a.setOpposition(MCOA::Opposition::Off);
    b.setOpposition(MCOA::Opposition::InitOnly);
    c.setCentroidExploration(false);
    d.setAdaptiveCompetition(false);
    e.setOppositionUpdatesBest(true);
    EXPECT_TRUE(differs(a));
    EXPECT_TRUE(differs(b));
    EXPECT_TRUE(differs(c));
    EXPECT_TRUE(differs(d));
    EXPECT_TRUE(differs(e));
}

TEST(MCOA, EvaluationsPerIterationFollowTheReference)
{
    // About N/2 (opposition) + N (candidates) + N on the 2/3 of iterations that forage
    // (Xfood): 108.3 for N = 50. COA: N + (2/3) N = 83.3.
    FunctionProblem p(10, -1, 1,
                      [](const double *x, std::size_t d)
                      {
                          double s = 0;
                          for (std::size_t j = 0; j < d; ++j)
                              s += (x[j] - 0.2) * (x[j] - 0.2);
                          return s;
                      });
    MCOA m;
    COA c;
    const Result rm = run(m, p, 50, 2000, 3), rc = run(c, p, 50, 2000, 3);
    const double perM = double(rm.evaluations - 50) / 2000.0, perC = double(rc.evaluations - 50) / 2000.0;
    EXPECT_NEAR(perM, 108.3, 2.5);
    EXPECT_NEAR(perC, 83.3, 2.0);
    // Every COA iteration costs exactly N or 2N.
    for (std::size_t i = 1; i < rc.history.size(); ++i)
    {
        const auto step = rc.history[i].evaluations - rc.history[i - 1].evaluations;
        EXPECT_TRUE(step == 50 || step == 100) << step;
    }
    // Opposition at initialisation only: N extra evaluations once, none per iteration.
    MCOA init;
    init.setOpposition(MCOA::Opposition::InitOnly);
    const Result ri = run(init, p, 50, 0, 3);
    EXPECT_EQ(ri.evaluations, 100u);
}

TEST(MCOA, BoundsAreRespectedWithOptimumOutsideTheBox)
{
    // The unconstrained optimum lies outside the box: every evaluated point must stay inside and
    // the best must sit on the boundary.
    std::size_t outside = 0;
    FunctionProblem p(5, 1, 2,
                      [&](const double *x, std::size_t d)
                      {
                          double s = 0;
                          for (std::size_t j = 0; j < d; ++j)
                          {
                              if (x[j] < 1 || x[j] > 2)
                                  ++outside;
                              s += (x[j] + 3) * (x[j] + 3);
                          }
                          return s;
                      });
    for (const char *name : {"MCOA", "COA"})
    {
        auto a = createAlgorithm(name);
        const Result r = run(*a, p, 20, 200, 1);
        EXPECT_EQ(outside, 0u) << name;
        for (double v : r.bestPoint)
            EXPECT_NEAR(v, 1.0, 1e-6) << name;
    }
}

TEST(MCOA, FitnessOfAnySignKeepsTheForagingRuleDefined)
{
    // Negative values everywhere, and a plateau of exact zeros around the optimum: the foraging
    // ratio f_i / f(Xfood) would divide by zero or flip sign.
    auto sphere = makeTestProblem(TestFunction::Sphere, 5, -10, 10, testShift(5, 4));
    FunctionProblem negative(5, -10, 10, [&](const double *x, std::size_t) { return sphere->fitness(x) - 1000.0; });
    FunctionProblem plateau(5, -10, 10,
                            [&](const double *x, std::size_t) { return std::max(0.0, sphere->fitness(x) - 1.0); });
    for (const char *name : {"MCOA", "COA"})
    {
        auto a = createAlgorithm(name);
        const Result rn = run(*a, negative, 20, 300, 2);
        EXPECT_LT(rn.bestValue, -1000.0 + 0.5) << name;
        const Result rp = run(*a, plateau, 20, 300, 2);
        EXPECT_EQ(rp.bestValue, 0.0) << name;
        EXPECT_TRUE(std::isfinite(rp.history.back().best));
    }
}

TEST(MCOA, SmallPopulationsWork)
{
    auto p = makeTestProblem(TestFunction::Sphere, 4, -10, 10, testShift(4, 4));
    for (std::size_t n = 2; n <= 11; ++n)
    {
        MCOA m;
        const Result r = run(m, *p, n, 100, 1);
        EXPECT_LT(r.bestValue, r.history.front().best) << n;
        EXPECT_EQ(m.population().size(), n);
    }
}

TEST(COA, IntakeFunctionHasTheReferenceValue)
{
    // p(25) = 0.2 / (3 sqrt(2 pi)) = 0.026596152026762178
    EXPECT_NEAR(crayfishIntake(25.0), 0.026596152026762178, 1e-15);
    EXPECT_NEAR(crayfishIntake(28.0), 0.026596152026762178 * std::exp(-0.5), 1e-15);
}

TEST(COA, FoodRatioIsTheReferenceQuotientWhereDefinedAndSignSafeElsewhere)
{
    const auto ref = FoodRatio::Reference, chg = FoodRatio::SignChange, safe = FoodRatio::SignSafe;
    // Positive food: every mode is the plain quotient, whatever f_i's sign.
    for (const auto m : {ref, chg, safe})
    {
        EXPECT_DOUBLE_EQ(crayfishFoodRatio(5.0, 2.0, m), 2.5);
        EXPECT_DOUBLE_EQ(crayfishFoodRatio(-1.0, 2.0, m), -0.5);  // sign change: 1 + (-3)/2 = -0.5 too
    }
    // Both negative (Schwefel 2.26): the quotient is below 1 for a worse crayfish, the sign-safe
    // ratio above 1.
    EXPECT_DOUBLE_EQ(crayfishFoodRatio(-8000.0, -8400.0, ref), 8000.0 / 8400.0);
    EXPECT_DOUBLE_EQ(crayfishFoodRatio(-8000.0, -8400.0, chg), 8000.0 / 8400.0);
    EXPECT_DOUBLE_EQ(crayfishFoodRatio(-8000.0, -8400.0, safe), 1.0 + 400.0 / 8400.0);
    EXPECT_DOUBLE_EQ(crayfishFoodRatio(0.0, -4.0, ref), 0.0);
    EXPECT_DOUBLE_EQ(crayfishFoodRatio(0.0, -4.0, chg), 0.0);
    EXPECT_DOUBLE_EQ(crayfishFoodRatio(0.0, -4.0, safe), 2.0);
    // Sign change with negative food: the reference code's negative quotient; sign-safe 2.5 in
    // the other two modes.
    EXPECT_DOUBLE_EQ(crayfishFoodRatio(2.0, -4.0, ref), -0.5);
    EXPECT_DOUBLE_EQ(crayfishFoodRatio(2.0, -4.0, chg), 2.5);
    EXPECT_DOUBLE_EQ(crayfishFoodRatio(2.0, -4.0, safe), 2.5);
    // Zero food: sign-safe (finite, huge) in every mode.
    EXPECT_TRUE(std::isfinite(crayfishFoodRatio(3.0, 0.0, ref)));
    EXPECT_GT(crayfishFoodRatio(3.0, 0.0, ref), 1e300);
    EXPECT_EQ(crayfishFoodRatio(3.0, 0.0, ref), crayfishFoodRatio(3.0, 0.0, safe));
    EXPECT_EQ(crayfishFoodRatio(3.0, 0.0, ref), crayfishFoodRatio(3.0, 0.0, chg));
    EXPECT_EQ(crayfishFoodRatio(0.0, 0.0, ref), 1.0);
}

TEST(MCOA, FoodRatioOptionChangesOnlyRunsWithNegativeFood)
{
    // A positive fitness (shifted sphere): the two modes give the bit-identical run. Schwefel
    // 2.26's negative values: they differ. Both for MCOA and COA, set by name.
    auto sphere = makeTestProblem(TestFunction::Sphere, 6, -10, 10, testShift(6, 4));
    auto schwefel = makeTestProblem(TestFunction::Schwefel226, 6, -500, 500);
    for (const char *name : {"MCOA", "COA"})
    {
        auto a = createAlgorithm(name), b = createAlgorithm(name), c = createAlgorithm(name);
        EXPECT_EQ(a->params().get("food_ratio"), "reference") << name;
        b->params().set("food_ratio", "sign_safe");
        c->params().set("food_ratio", "sign_change");
        const double fa = run(*a, *sphere, 20, 120, 4).history.back().best;
        EXPECT_EQ(fa, run(*b, *sphere, 20, 120, 4).history.back().best) << name;
        EXPECT_EQ(fa, run(*c, *sphere, 20, 120, 4).history.back().best) << name;
        const Result ra = run(*a, *schwefel, 20, 120, 4), rb = run(*b, *schwefel, 20, 120, 4);
        EXPECT_NE(ra.bestPoint, rb.bestPoint) << name;
        EXPECT_LT(ra.bestValue, 0.0);
        EXPECT_THROW(b->params().set("food_ratio", "ratio"), std::invalid_argument);
    }
}
