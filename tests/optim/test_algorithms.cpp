// One value-parameterised suite over every optimizer of the registry (listAlgorithms()), so a
// newly registered algorithm is covered without touching this file except for its row in
// kImprovement: determinism per seed, bounds, evaluation budget, stop predicate, zero
// iterations, zero evaluations, population-size edge cases, evaluation threads, and a measured
// improvement on a shifted sphere. Then a few algorithm-specific checks of documented
// evaluation counts (LEA's and HEOA's budget modes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/TestFunctions.h"
#include "ompl_mcoa/optim/algorithms/CPO.h"
#include "support/CountingProblem.h"

using namespace ompl_mcoa::optim;
using ompl_mcoa::test::CountingProblem;

namespace
{
    /// A box with a different range in every dimension (one of them degenerate-narrow) and a
    /// sphere whose minimum lies outside it in half the dimensions: update rules push against
    /// the bounds, and rules that scale by the bounds see unequal ranges.
    std::unique_ptr<FunctionProblem> boundsProblem()
    {
        std::vector<double> lo{-3.0, -1.0, 0.0, 2.0, -10.0, -0.001}, hi{3.0, 5.0, 1.0, 2.5, -4.0, 0.001};
        const std::vector<double> target{4.0, 0.0, -2.0, 2.2, 0.0, 1.0};
        return std::make_unique<FunctionProblem>(
            lo, hi,
            [target](const double *x, std::size_t d)
            {
                double s = 0.0;
                for (std::size_t j = 0; j < d; ++j)
                    s += (x[j] - target[j]) * (x[j] - target[j]);
                return s;
            },
            "bounds-stress");
    }

    std::unique_ptr<FunctionProblem> rastrigin()
    {
        return makeTestProblem(TestFunction::Rastrigin, 6, -5.12, 5.12, testShift(6, 2));
    }

    AlgorithmPtr make(const std::string &name, std::size_t n, std::uint64_t seed, unsigned threads = 1)
    {
        AlgorithmPtr a = createAlgorithm(name);
        a->setPopulationSize(n);
        a->setSeed(seed);
        a->setThreads(threads);
        return a;
    }

    Budget budget(std::size_t iterations, std::size_t evaluations = Budget::unlimited)
    {
        Budget b;
        b.iterations = iterations;
        b.evaluations = evaluations;
        return b;
    }

    void expectIdentical(const Result &a, const Result &b, const std::string &what)
    {
        ASSERT_EQ(a.history.size(), b.history.size()) << what;
        for (std::size_t i = 0; i < a.history.size(); ++i)
        {
            EXPECT_EQ(a.history[i].iteration, b.history[i].iteration) << what << " entry " << i;
            EXPECT_EQ(a.history[i].evaluations, b.history[i].evaluations) << what << " entry " << i;
            EXPECT_EQ(a.history[i].best, b.history[i].best) << what << " entry " << i;  // bit-identical
        }
        EXPECT_EQ(a.bestPoint, b.bestPoint) << what;
        EXPECT_EQ(a.bestValue, b.bestValue) << what;
        EXPECT_EQ(a.evaluations, b.evaluations) << what;
    }

    /// Evaluations of the initial population, when they are not populationSize() (none so far:
    /// every algorithm of the registry evaluates exactly N points at initialisation).
    std::size_t initialEvaluations(const std::string & /*name*/, std::size_t n)
    {
        return n;
    }

    /// Improvement on the shifted sphere D = 10 (bounds [-100, 100], shift testShift(10, 40)),
    /// N = 30, T = 200: the median over seeds 1, 2, 3 of log10(initial best / final best) must
    /// reach min_log10. Measured over seeds 1..30 (Release build; see the table's comment for the
    /// two worst seeds); each threshold is about 0.6 x the second-worst seed, rounded down to 0.1.
    struct Improvement
    {
        const char *name;
        double minLog10;
        const char *params;  ///< "key=value" settings for this test ("" = defaults)
    };
    const std::vector<Improvement> kImprovement = {
        // worst, second-worst of seeds 1..30 (log10 improvement):
        {"MCOA", 1.9, ""},  // 2.95, 3.23
        {"COA", 1.9, ""},   // 2.50, 3.17
        {"DBO", 5.8, ""},   // 8.85, 9.76 (ordered_regions=true: 0.59, seed 7 stalls; 7.82)
        {"WOA", 1.0, ""},   // 1.82, 1.82
        {"NRBO", 0.9, ""},  // 1.50, 1.62
        // LEA by default treats T as its evaluation budget (200 evaluations here: 0.03, 0.13);
        // the improvement is measured with T as passes.
        {"LEA", 8.7, "budget_mode=iterations"},  // 12.60, 14.54
        {"HLOA", 2.5, ""},                       // 3.76, 4.18
        {"HEOA", 1.3, ""},                       // 2.19, 2.30 (N^2 = 900 evaluations per iteration)
        // Rows below measured by helper bla on the other helper's ports (same procedure) and
        // re-measured by their owner (blb) with the same worst / second-worst values.
        {"GOOSE", 4.4, ""},  // 7.29, 7.41
        {"CPO", 3.3, ""},    // 5.38, 5.52
        {"GWO", 1.3, ""},    // 2.28, 2.29
        {"BKA", 1.1, ""},    // 1.43, 1.95
        {"PSO", 4.1, ""},    // 6.80, 6.84
        {"DE", 5.0, ""},     // 5.19, 8.40
        // pagmo's algorithms through the adapter, and STOMP on an unstructured problem
        // (independent coordinates): measured by helper peers, same procedure.
        {"CMAES", 6.4, ""},  // 10.63, 10.69
        {"xNES", 1.8, ""},   // 2.81, 3.11
        {"SaDE", 4.7, ""},   // 7.84, 7.89
        {"STOMP", 2.1, ""},  // 3.51, 3.55
        // The null optimizer improves 6,000 uniform draws only by luck; 0.6 x 0.157 rounded
        // down to 0.05 (0.1 would be above 0.6 x the second-worst seed).
        {"Random", 0.05, ""},  // 0.149, 0.157
    };

    const Improvement *improvementRow(const std::string &name)
    {
        for (const auto &row : kImprovement)
            if (name == row.name)
                return &row;
        return nullptr;
    }

    void applyParams(Algorithm &a, const std::string &settings)
    {
        std::size_t start = 0;
        while (start < settings.size())
        {
            const std::size_t end = std::min(settings.find(' ', start), settings.size());
            const std::string kv = settings.substr(start, end - start);
            const std::size_t eq = kv.find('=');
            a.params().set(kv.substr(0, eq), kv.substr(eq + 1));
            start = end + 1;
        }
    }

    std::vector<std::string> names()
    {
        std::vector<std::string> out;
        for (const auto &info : listAlgorithms())
            out.push_back(info.name);
        return out;
    }
}  // namespace

class EveryAlgorithm : public ::testing::TestWithParam<std::string>
{
};

TEST_P(EveryAlgorithm, SameSeedSameRunDifferentSeedsDiffer)
{
    auto p = rastrigin();
    const Result a = make(GetParam(), 20, 5)->run(*p, budget(30));
    const Result b = make(GetParam(), 20, 5)->run(*p, budget(30));
    const Result c = make(GetParam(), 20, 6)->run(*p, budget(30));
    expectIdentical(a, b, "same seed");
    EXPECT_NE(a.bestPoint, c.bestPoint) << "seeds 5 and 6 gave the same best point";
}

TEST_P(EveryAlgorithm, EvaluatesOnlyInsideTheBoundsAndKeepsThePopulationThere)
{
    auto p = boundsProblem();
    CountingProblem rec(*p);
    auto a = make(GetParam(), 20, 3);
    const Result r = a->run(rec, budget(60));
    EXPECT_GT(rec.calls, 0u);
    EXPECT_EQ(rec.outOfBounds, 0u) << rec.outOfBounds << " of " << rec.calls << " points were outside the bounds";
    EXPECT_EQ(r.evaluations, rec.calls);
    for (std::size_t i = 0; i < a->population().size(); ++i)
        EXPECT_TRUE(inBounds(a->population().row(i), p->lowerBounds(), p->upperBounds())) << "row " << i;
    EXPECT_TRUE(inBounds(r.bestPoint.data(), p->lowerBounds(), p->upperBounds()));
}

TEST_P(EveryAlgorithm, EvaluationBudgetIsNeverExceededAndExactlyReported)
{
    auto p = rastrigin();
    for (std::size_t cap : {1u, 7u, 29u, 137u, 1000u})
    {
        CountingProblem rec(*p);
        // 100000 iterations need far more than 1000 evaluations with every algorithm (LEA's
        // default reads T as its own evaluation budget, also above 1000).
        const Result r = make(GetParam(), 20, 11)->run(rec, budget(100000, cap));
        EXPECT_EQ(r.evaluations, cap);
        EXPECT_EQ(rec.calls, cap);
        EXPECT_EQ(r.reason, StopReason::Evaluations) << cap;
        for (const auto &h : r.history)
            EXPECT_LE(h.evaluations, cap);
    }
    // A budget larger than the run needs: the run ends on iterations and reports what it used.
    CountingProblem rec(*p);
    const Result r = make(GetParam(), 20, 11)->run(rec, budget(5, 10000000));
    EXPECT_EQ(r.reason, StopReason::Iterations);
    EXPECT_EQ(r.evaluations, rec.calls);
    EXPECT_EQ(r.iterations, 5u);
}

TEST_P(EveryAlgorithm, StopPredicateEndsTheRunAfterExactlyKEvaluations)
{
    // With one thread and a point-wise problem the predicate is checked once before every
    // evaluation: if it turns true at its (k+1)-th call, exactly k points are evaluated.
    auto p = rastrigin();
    for (std::size_t k : {0u, 3u, 20u, 57u})
    {
        CountingProblem rec(*p);
        std::size_t checks = 0;
        Budget b = budget(100000);
        b.stop = [&] { return ++checks > k; };
        const Result r = make(GetParam(), 20, 2)->run(rec, b);
        EXPECT_EQ(r.reason, StopReason::Predicate) << k;
        EXPECT_EQ(r.evaluations, k);
        EXPECT_EQ(rec.calls, k);
        EXPECT_EQ(checks, k + 1);
    }
}

TEST_P(EveryAlgorithm, ZeroIterationsEvaluateOnlyTheInitialPopulation)
{
    auto p = rastrigin();
    CountingProblem rec(*p);
    const Result r = make(GetParam(), 20, 4)->run(rec, budget(0));
    EXPECT_EQ(r.evaluations, initialEvaluations(GetParam(), 20));
    EXPECT_EQ(rec.calls, r.evaluations);
    EXPECT_EQ(r.iterations, 0u);
    ASSERT_EQ(r.history.size(), 1u);
    EXPECT_EQ(r.history[0].iteration, 0u);
    EXPECT_EQ(r.reason, StopReason::Iterations);
    EXPECT_EQ(r.bestPoint.size(), p->dimension());
}

TEST_P(EveryAlgorithm, ZeroEvaluationBudgetChangesNothing)
{
    auto p = rastrigin();
    CountingProblem rec(*p);
    const Result r = make(GetParam(), 20, 4)->run(rec, budget(100, 0));
    EXPECT_EQ(r.evaluations, 0u);
    EXPECT_EQ(rec.calls, 0u);
    EXPECT_TRUE(r.bestPoint.empty());
    EXPECT_EQ(r.bestValue, std::numeric_limits<double>::infinity());
    EXPECT_EQ(r.reason, StopReason::Evaluations);
    EXPECT_EQ(r.iterations, 0u);
}

TEST_P(EveryAlgorithm, PopulationBelowTheMinimumThrowsAndTheMinimumWorks)
{
    auto p = boundsProblem();
    const std::size_t m = createAlgorithm(GetParam())->minPopulationSize();
    ASSERT_GE(m, 1u);
    {
        CountingProblem rec(*p);
        auto a = make(GetParam(), m - 1, 1);
        EXPECT_THROW(a->run(rec, budget(10)), std::invalid_argument) << "population " << m - 1;
        EXPECT_EQ(rec.calls, 0u);
    }
    for (std::size_t n : {m, m + 1})  // m + 1: an odd size for algorithms that pair individuals
    {
        CountingProblem rec(*p);
        auto a = make(GetParam(), n, 1);
        Result r;
        EXPECT_NO_THROW(r = a->run(rec, budget(40))) << "population " << n;
        EXPECT_GT(r.evaluations, 0u);
        EXPECT_EQ(r.evaluations, rec.calls);
        EXPECT_EQ(rec.outOfBounds, 0u);
        EXPECT_EQ(r.iterations, 40u) << "population " << n;
        EXPECT_TRUE(std::isfinite(r.bestValue));
        EXPECT_EQ(a->population().size(), n);
    }
}

TEST_P(EveryAlgorithm, TwoEvaluationThreadsGiveTheBitIdenticalRun)
{
    auto p = rastrigin();
    const Result one = make(GetParam(), 20, 8, 1)->run(*p, budget(40));
    const Result two = make(GetParam(), 20, 8, 2)->run(*p, budget(40));
    expectIdentical(one, two, "threads 1 vs 2");
}

TEST_P(EveryAlgorithm, ImprovesTheShiftedSphereByItsMeasuredFactor)
{
    const Improvement *row = improvementRow(GetParam());
    if (!row)
    {
        ADD_FAILURE() << "no threshold for " << GetParam() << ": measure it and add a row to kImprovement";
        return;
    }
    auto p = makeTestProblem(TestFunction::Sphere, 10, -100, 100, testShift(10, 40));
    std::vector<double> gains;
    for (std::uint64_t seed : {1u, 2u, 3u})
    {
        auto a = make(GetParam(), 30, seed);
        applyParams(*a, row->params);
        const Result r = a->run(*p, budget(200));
        ASSERT_FALSE(r.history.empty());
        const double gain = r.bestValue > 0.0 ? std::log10(r.history.front().best / r.bestValue) :
                                                std::numeric_limits<double>::infinity();
        gains.push_back(gain);
    }
    std::sort(gains.begin(), gains.end());
    EXPECT_GE(gains[1], row->minLog10) << "median log10 improvement over seeds 1..3; seeds gave " << gains[0] << ", "
                                       << gains[1] << ", " << gains[2];
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryAlgorithm, ::testing::ValuesIn(names()),
                         [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });

TEST(ImprovementTable, EveryRowNamesOneRegisteredAlgorithmOnce)
{
    for (std::size_t i = 0; i < kImprovement.size(); ++i)
    {
        EXPECT_NE(canonicalAlgorithmName(kImprovement[i].name), "") << kImprovement[i].name << " is not registered";
        for (std::size_t k = 0; k < i; ++k)
            EXPECT_NE(std::string(kImprovement[i].name), kImprovement[k].name)
                << "two rows for " << kImprovement[i].name;
    }
}

// --- documented evaluation counts of particular algorithms ---------------------------------

TEST(LEA, ReferenceBudgetModeSpendsExactlyTEvaluations)
{
    auto p = rastrigin();
    for (std::size_t T : {15u, 100u, 333u})  // 15 < N: only the initial population
    {
        CountingProblem rec(*p);
        const Result r = make("LEA", 20, 1)->run(rec, budget(T));
        EXPECT_EQ(r.evaluations, std::max<std::size_t>(T, 20)) << T;
        EXPECT_EQ(rec.calls, r.evaluations);
        EXPECT_EQ(r.iterations, T);
        EXPECT_EQ(r.reason, StopReason::Iterations);
    }
    // T as passes: each pass evaluates between N and 2N points.
    auto a = make("LEA", 20, 1);
    a->params().set("budget_mode", "iterations");
    const Result r = a->run(*p, budget(50));
    EXPECT_GE(r.evaluations, 20u + 50u * 20u);
    EXPECT_LE(r.evaluations, 20u + 50u * 40u);
}

TEST(LEA, ResumeStartsANewEvaluationSchedule)
{
    auto p = rastrigin();
    auto a = make("LEA", 20, 1);
    a->start(*p);
    EXPECT_EQ(a->resume(budget(100)).evaluations, 100u);
    EXPECT_EQ(a->resume(budget(100)).evaluations, 200u);
}

TEST(HEOA, ReferenceModeEvaluatesNSquaredPerIterationGenerationModeN)
{
    auto p = rastrigin();
    const std::size_t n = 12, T = 8;  // 2 exploration iterations (t <= T/4), 6 development ones
    const Result ref = make("HEOA", n, 1)->run(*p, budget(T));
    EXPECT_EQ(ref.evaluations, n + T * n * n);
    auto g = make("HEOA", n, 1);
    g->params().set("mode", "generation");
    const Result gen = g->run(*p, budget(T));
    EXPECT_EQ(gen.evaluations, n + T * n);
}

TEST(Baselines, IterationCostsOfTheSimpleOnesAreNPerIteration)
{
    // DBO, WOA, NRBO, HLOA: one evaluation per individual per iteration after the initial N
    // (WOA and NRBO: the reference's extra or missing evaluations are documented departures).
    auto p = rastrigin();
    for (const char *name : {"DBO", "WOA", "NRBO", "HLOA"})
    {
        const Result r = make(name, 20, 1)->run(*p, budget(15));
        EXPECT_EQ(r.evaluations, 20u + 15u * 20u) << name;
    }
}

TEST(Baselines, IterationCostsOfGooseGwoPsoDeAreNAndBkaTwoN)
{
    auto p = rastrigin();
    for (const char *name : {"GOOSE", "GWO", "PSO", "DE"})
        EXPECT_EQ(make(name, 20, 1)->run(*p, budget(15)).evaluations, 20u + 15u * 20u) << name;
    // BKA evaluates the attack and the migration of every kite.
    EXPECT_EQ(make("BKA", 20, 1)->run(*p, budget(15)).evaluations, 20u + 15u * 2u * 20u);
}

// CPO's cyclic population reduction: an iteration moves (and evaluates) only N_t porcupines,
// so the generic suite's "N per iteration" does not hold; population() keeps all N rows.
TEST(CPO, PopulationReductionSetsTheEvaluationsPerIteration)
{
    CPO paper;
    // N = 30, T = 200, two cycles of 100 iterations: 30 at the start of a cycle, down to 24.
    EXPECT_EQ(paper.activeSize(30, 0, 200), 30u);
    EXPECT_EQ(paper.activeSize(30, 50, 200), 27u);
    EXPECT_EQ(paper.activeSize(30, 99, 200), 24u);
    EXPECT_EQ(paper.activeSize(30, 100, 200), 30u);
    CPO ref;
    ref.params().set("reference_shrink", "true");  // divides by T * cycles, one iteration late
    EXPECT_EQ(ref.activeSize(30, 0, 200), 30u);
    EXPECT_EQ(ref.activeSize(30, 1, 200), 30u);
    EXPECT_EQ(ref.activeSize(30, 100, 200), 28u);
    EXPECT_EQ(ref.activeSize(30, 101, 200), 30u);

    auto prob = rastrigin();
    for (const char *shrink : {"false", "true"})
    {
        auto a = make("CPO", 20, 1);
        a->params().set("reference_shrink", shrink);
        const Result r = a->run(*prob, budget(12));
        std::size_t expected = 20;
        for (std::size_t t = 0; t < 12; ++t)
            expected += static_cast<const CPO &>(*a).activeSize(20, t, 12);
        EXPECT_EQ(r.evaluations, expected) << "reference_shrink " << shrink;
        EXPECT_LT(r.evaluations, 20u + 12u * 20u) << "reference_shrink " << shrink;
        EXPECT_EQ(a->population().size(), 20u);
    }
}

// The reference-code options of GOOSE, CPO and BKA keep the core's contract (bounds, exact
// counts, determinism) like the defaults the suite covers.
TEST(Baselines, ReferenceOptionsKeepTheContract)
{
    const std::vector<std::pair<const char *, const char *>> options = {{"GOOSE", "reference_branches"},
                                                                        {"CPO", "reference_delta"},
                                                                        {"CPO", "reference_shrink"},
                                                                        {"BKA", "r_once_per_run"}};
    auto p = boundsProblem();
    for (const auto &[name, option] : options)
    {
        CountingProblem rec(*p);
        auto a = make(name, 20, 3);
        a->params().set(option, "true");
        const Result r = a->run(rec, budget(60));
        EXPECT_EQ(rec.outOfBounds, 0u) << name << " " << option;
        EXPECT_EQ(r.evaluations, rec.calls) << name << " " << option;
        auto b = make(name, 20, 3);
        b->params().set(option, "true");
        expectIdentical(r, b->run(*p, budget(60)), std::string(name) + " " + option);
    }
}

// GOOSE's reference branch test almost never moves an exploiting goose (about half the flock
// stays put each iteration); the paper's rule moves every goose.
TEST(GOOSE, ReferenceBranchesLeaveExploitingGeeseInPlace)
{
    auto p = makeTestProblem(TestFunction::Sphere, 10, -100, 100, testShift(10, 40));
    for (const bool reference : {false, true})
    {
        auto a = make("GOOSE", 30, 9);
        a->params().set("reference_branches", reference ? "true" : "false");
        a->start(*p);
        a->resume(budget(1));
        std::size_t unchanged = 0;
        for (int k = 0; k < 5; ++k)
        {
            const std::vector<double> before = a->population().x;
            a->resume(budget(1));
            for (std::size_t i = 0; i < 30; ++i)
                unchanged += std::equal(before.begin() + i * 10, before.begin() + (i + 1) * 10,
                                        a->population().x.begin() + i * 10);
        }
        if (reference)
        {
            EXPECT_GT(unchanged, 40u);  // about 75 of 150
            EXPECT_LT(unchanged, 110u);
        }
        else
            EXPECT_EQ(unchanged, 0u);
    }
}

TEST(Baselines, PublishedDefaultsAreDeclaredAndSettableByName)
{
    struct Default
    {
        const char *algorithm, *param;
        double value;
    };
    const Default defaults[] = {
        {"DBO", "producer_fraction", 0.2},
        {"DBO", "k", 0.1},
        {"DBO", "b", 0.3},
        {"DBO", "s", 0.5},
        {"WOA", "b", 1.0},
        {"NRBO", "deciding_factor", 0.6},
        {"LEA", "h_max", 0.7},
        {"LEA", "h_min", 0.0},
        {"LEA", "lambda_c", 0.5},
        {"LEA", "lambda_p", 0.5},
        {"HLOA", "delta", 2.0},
        {"HLOA", "gravity", 0.009807},
        {"HLOA", "melanophore_threshold", 0.3},
        {"HEOA", "warning", 0.6},
        {"HEOA", "leader_fraction", 0.4},
        {"HEOA", "explorer_fraction", 0.4},
        {"HEOA", "follower_fraction", 0.1},
        {"CPO", "min_population_ratio", 0.8},
        {"CPO", "alpha", 0.2},
        {"CPO", "tf", 0.8},
        {"BKA", "p", 0.9},
        {"PSO", "w_max", 0.9},
        {"PSO", "w_min", 0.4},
        {"PSO", "c1", 2.0},
        {"PSO", "c2", 2.0},
        {"PSO", "vmax_fraction", 0.2},
        {"DE", "F", 0.5},
        {"DE", "CR", 0.9},
    };
    for (const auto &d : defaults)
    {
        auto a = createAlgorithm(d.algorithm);
        ASSERT_TRUE(a->params().has(d.param)) << d.algorithm << " " << d.param;
        EXPECT_EQ(parseDouble(d.param, a->params().get(d.param)), d.value) << d.algorithm << " " << d.param;
        a->params().set(d.param, "0.25");
        EXPECT_EQ(parseDouble(d.param, a->params().get(d.param)), 0.25) << d.algorithm << " " << d.param;
        EXPECT_THROW(a->params().set(d.param, "-1"), std::invalid_argument) << d.algorithm << " " << d.param;
    }
    auto lea = createAlgorithm("LEA"), heoa = createAlgorithm("HEOA"), nrbo = createAlgorithm("NRBO");
    EXPECT_EQ(lea->params().get("budget_mode"), "reference");
    EXPECT_EQ(heoa->params().get("mode"), "reference");
    EXPECT_EQ(nrbo->params().get("track_worst"), "0");
    EXPECT_EQ(createAlgorithm("DBO")->params().get("ordered_regions"), "0");
    EXPECT_THROW(lea->params().set("budget_mode", "evaluations"), std::invalid_argument);
    EXPECT_THROW(heoa->params().set("mode", "n2"), std::invalid_argument);
    // GOOSE, CPO, BKA: the paper's rules by default, the reference code's behind a switch.
    const std::pair<const char *, const char *> switches[] = {{"GOOSE", "reference_branches"},
                                                              {"CPO", "reference_delta"},
                                                              {"CPO", "reference_shrink"},
                                                              {"BKA", "r_once_per_run"}};
    for (const auto &[algorithm, param] : switches)
        EXPECT_EQ(createAlgorithm(algorithm)->params().get(param), "0") << algorithm << " " << param;
    auto cpo = createAlgorithm("CPO");
    EXPECT_EQ(cpo->params().get("cycles"), "2");
    EXPECT_THROW(cpo->params().set("cycles", "0"), std::invalid_argument);
}
