// Tests of the optimizer core's mechanics: problem validation, budgets, stop predicate,
// determinism, threads, best-ever bookkeeping, non-finite fitness, parameters, registry, Rng.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <set>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/TestFunctions.h"
#include "ompl_mcoa/optim/algorithms/MCOA.h"
#include "support/CountingProblem.h"

using namespace ompl_mcoa::optim;
using ompl_mcoa::test::CountingProblem;

namespace
{
    std::unique_ptr<FunctionProblem> sphere(std::size_t d = 5)
    {
        return makeTestProblem(TestFunction::Sphere, d, -10, 10, testShift(d, 4));
    }

    Result runMCOA(const Problem &p, std::size_t n, std::size_t iters, std::uint64_t seed, unsigned threads = 1,
                   std::size_t evals = Budget::unlimited)
    {
        MCOA a;
        a.setPopulationSize(n);
        a.setSeed(seed);
        a.setThreads(threads);
        Budget b;
        b.iterations = iters;
        b.evaluations = evals;
        return a.run(p, b);
    }

    std::string thrownMessage(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "<nothing thrown>";
    }
}  // namespace

TEST(Problem, ValidationNamesTheDefect)
{
    auto f = [](const double *, std::size_t) { return 0.0; };
    EXPECT_NE(thrownMessage([&] { FunctionProblem({}, {}, f).validate(); }).find("dimension is 0"), std::string::npos);
    EXPECT_NE(thrownMessage(
                  [&] {
                      FunctionProblem({0, 2}, {1, 1}, f).validate();
                  })
                  .find("lower bound 2 > upper bound 1 in dimension 1"),
              std::string::npos);
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_NE(thrownMessage(
                  [&] {
                      FunctionProblem({0, -inf}, {1, 1}, f).validate();
                  })
                  .find("not finite"),
              std::string::npos);
    EXPECT_NE(thrownMessage(
                  [&] {
                      FunctionProblem({0, 0}, {1}, f).validate();
                  })
                  .find("bounds have"),
              std::string::npos);
    EXPECT_NO_THROW(FunctionProblem({0, 3}, {1, 3}, f).validate());  // a zero-width dimension is allowed
    // Finite ends whose width overflows: every sample lo + r (hi - lo) would be infinite.
    const double big = std::numeric_limits<double>::max();
    EXPECT_EQ(thrownMessage(
                  [&] {
                      FunctionProblem({0, -big}, {1, big}, f).validate();
                  }),
              "invalid problem 'function': the box of dimension 1 is too wide [-1.79769e+308, 1.79769e+308]: its "
              "width overflows (at most 1.79769e+308)");
    EXPECT_NO_THROW(FunctionProblem({-big / 2}, {big / 2}, f).validate());
}

TEST(Algorithm, BadProblemThrowsBeforeEvaluating)
{
    std::size_t calls = 0;
    FunctionProblem bad({1.0}, {0.0}, [&](const double *, std::size_t) { return double(++calls); });
    MCOA a;
    EXPECT_THROW(a.run(bad, Budget{}), std::invalid_argument);
    EXPECT_EQ(calls, 0u);
}

TEST(Algorithm, PopulationTooSmallThrows)
{
    auto p = sphere();
    MCOA a;
    a.setPopulationSize(1);
    const std::string msg = thrownMessage([&] { a.run(*p, Budget{}); });
    EXPECT_NE(msg.find("population size 1 is too small"), std::string::npos) << msg;
    a.setPopulationSize(2);
    Budget b;
    b.iterations = 5;
    EXPECT_NO_THROW(a.run(*p, b));
}

TEST(Algorithm, ZeroIterationsEvaluatesOnlyTheInitialPopulation)
{
    auto p = sphere();
    CountingProblem rec(*p);
    const Result r = runMCOA(rec, 17, 0, 3);
    EXPECT_EQ(r.evaluations, 17u);
    EXPECT_EQ(rec.calls, 17u);
    EXPECT_EQ(r.iterations, 0u);
    ASSERT_EQ(r.history.size(), 1u);
    EXPECT_EQ(r.history[0].iteration, 0u);
    EXPECT_EQ(r.history[0].evaluations, 17u);
}

TEST(Algorithm, ZeroEvaluationBudgetChangesNothing)
{
    auto p = sphere();
    CountingProblem rec(*p);
    MCOA a;
    a.setPopulationSize(10);
    Budget b;
    b.evaluations = 0;
    const Result r = a.run(rec, b);
    EXPECT_EQ(rec.calls, 0u);
    EXPECT_EQ(r.evaluations, 0u);
    EXPECT_TRUE(r.bestPoint.empty());
    EXPECT_TRUE(std::isinf(r.bestValue));
    EXPECT_EQ(r.reason, StopReason::Evaluations);
    EXPECT_TRUE(r.history.empty());
}

TEST(Algorithm, EvaluationBudgetIsNeverExceededAndExactlyReported)
{
    auto p = sphere();
    for (std::size_t budget : {1u, 7u, 20u, 21u, 123u, 1000u, 5000u})
        for (unsigned threads : {1u, 2u})
        {
            CountingProblem rec(*p);
            const Result r = runMCOA(rec, 20, 1000, 5, threads, budget);
            EXPECT_EQ(r.evaluations, budget) << budget;  // 1000 iterations need far more than 5000
            EXPECT_EQ(rec.calls, budget) << budget;
            EXPECT_EQ(r.reason, StopReason::Evaluations);
        }
}

TEST(Algorithm, StopPredicateIsCheckedBeforeEveryEvaluation)
{
    auto p = sphere();
    for (std::size_t k : {1u, 2u, 10u, 33u, 777u})
    {
        CountingProblem rec(*p);
        MCOA a;
        a.setPopulationSize(20);
        std::size_t checks = 0;
        Budget b;
        b.iterations = 1000;
        b.stop = [&] { return ++checks >= k; };  // true at the k-th check
        const Result r = a.run(rec, b);
        EXPECT_EQ(r.reason, StopReason::Predicate);
        EXPECT_EQ(rec.calls, k - 1) << "the predicate is checked before each evaluation";
        EXPECT_EQ(r.evaluations, k - 1);
        EXPECT_EQ(checks, k);
    }
}

TEST(Algorithm, SameSeedSameResultDifferentSeedsDiffer)
{
    auto p = makeTestProblem(TestFunction::Rastrigin, 8, -5.12, 5.12, testShift(8, 2));
    const Result a = runMCOA(*p, 25, 60, 42), b = runMCOA(*p, 25, 60, 42), c = runMCOA(*p, 25, 60, 43);
    ASSERT_EQ(a.history.size(), b.history.size());
    for (std::size_t i = 0; i < a.history.size(); ++i)
    {
        EXPECT_EQ(a.history[i].best, b.history[i].best);  // bit-identical
        EXPECT_EQ(a.history[i].evaluations, b.history[i].evaluations);
    }
    EXPECT_EQ(a.bestPoint, b.bestPoint);
    EXPECT_NE(a.bestPoint, c.bestPoint);
}

TEST(Algorithm, ThreadCountDoesNotChangeTheResult)
{
    auto p = makeTestProblem(TestFunction::Rosenbrock, 6, -5, 5, testShift(6, 2));
    const Result one = runMCOA(*p, 30, 80, 9, 1);
    for (unsigned t : {2u, 3u, 8u})
    {
        const Result many = runMCOA(*p, 30, 80, 9, t);
        EXPECT_EQ(one.bestPoint, many.bestPoint) << t;
        EXPECT_EQ(one.bestValue, many.bestValue) << t;
        EXPECT_EQ(one.evaluations, many.evaluations) << t;
    }
}

TEST(Algorithm, ReturnsTheBestPointEverEvaluated)
{
    auto p = makeTestProblem(TestFunction::Ackley, 4, -3, 3, testShift(4, 1));
    for (std::uint64_t seed : {1u, 2u, 3u})
    {
        CountingProblem rec(*p);
        const Result r = runMCOA(rec, 12, 40, seed);
        EXPECT_EQ(r.bestValue, rec.minSeen);
        EXPECT_EQ(p->fitness(r.bestPoint.data()), r.bestValue);
        EXPECT_EQ(rec.outOfBounds, 0u);
        for (std::size_t i = 1; i < r.history.size(); ++i)
            EXPECT_LE(r.history[i].best, r.history[i - 1].best);
        EXPECT_EQ(r.history.back().best, r.bestValue);
    }
}

TEST(Algorithm, NonFiniteFitnessRanksWorstAndDoesNotBreakTheRun)
{
    // NaN on half of the box, +inf on a quarter, a shifted sphere elsewhere.
    FunctionProblem p(3, -1, 1,
                      [](const double *x, std::size_t d)
                      {
                          if (x[0] > 0.5)
                              return std::numeric_limits<double>::quiet_NaN();
                          if (x[1] > 0.5)
                              return std::numeric_limits<double>::infinity();
                          double s = 0;
                          for (std::size_t j = 0; j < d; ++j)
                              s += (x[j] + 0.3) * (x[j] + 0.3);
                          return s;
                      });
    for (const char *name : {"MCOA", "COA"})
    {
        auto a = createAlgorithm(name);
        a->setPopulationSize(20);
        Budget b;
        b.iterations = 100;
        const Result r = a->run(p, b);
        EXPECT_TRUE(std::isfinite(r.bestValue)) << name;
        EXPECT_LT(r.bestValue, 1e-2) << name;
        EXPECT_LE(r.bestPoint[0], 0.5);
    }
    // Everything NaN: the run completes and reports +inf, never NaN.
    FunctionProblem allNan(2, -1, 1, [](const double *, std::size_t) { return std::nan(""); });
    const Result r = runMCOA(allNan, 5, 10, 1);
    EXPECT_TRUE(std::isinf(r.bestValue));
    EXPECT_FALSE(r.bestPoint.empty());
}

TEST(Algorithm, AnInterruptedEvaluationEndsTheCallUncountedAndUnrecorded)
{
    // A fitness that throws EvaluationInterrupted at its (k+1)-th call: the call ends as if the
    // stop predicate had fired; the interrupted point is neither counted nor the best.
    class Interrupting : public FunctionProblem
    {
    public:
        Interrupting(const FunctionProblem &inner, std::size_t k)
          : FunctionProblem(inner.lowerBounds(), inner.upperBounds(),
                            [&inner](const double *x, std::size_t) { return inner.fitness(x); })
          , k_(k)
        {
        }
        double fitness(const double *x) const override
        {
            if (calls_.fetch_add(1) >= k_)
                throw EvaluationInterrupted{};
            return FunctionProblem::fitness(x);
        }

    private:
        std::size_t k_;
        mutable std::atomic<std::size_t> calls_{0};
    };
    auto p = sphere();
    for (unsigned threads : {1u, 2u})
        for (std::size_t k : {0u, 5u, 33u})
        {
            Interrupting q(*p, k);
            const Result r = runMCOA(q, 20, 1000, 5, threads);
            EXPECT_EQ(r.reason, StopReason::Predicate) << k;
            // With two threads the chunk holding the interrupted point is dropped as a whole.
            EXPECT_LE(r.evaluations, k) << threads;
            EXPECT_GE(r.evaluations + threads - 1, k) << threads;
            EXPECT_EQ(r.bestPoint.empty(), r.evaluations == 0);
            EXPECT_TRUE(std::isfinite(r.bestValue) || r.evaluations == 0);
        }
}

TEST(Algorithm, AStopBeforeTheFirstEvaluationLeavesTheEngineUntouched)
{
    // Stopped before the initial population is evaluated, the population is not drawn either:
    // the next call starts exactly as a fresh run.
    auto p = sphere();
    MCOA a;
    a.setPopulationSize(20);
    a.setSeed(9);
    a.start(*p);
    Budget stopped;
    stopped.stop = [] { return true; };
    const Result none = a.resume(stopped);
    EXPECT_EQ(none.evaluations, 0u);
    EXPECT_EQ(none.reason, StopReason::Predicate);
    Budget b;
    b.iterations = 10;
    const Result r = a.resume(b);
    const Result fresh = runMCOA(*p, 20, 10, 9);
    EXPECT_EQ(r.bestPoint, fresh.bestPoint);
    EXPECT_EQ(r.evaluations, fresh.evaluations);
}

TEST(Algorithm, ResumeContinuesTheSearch)
{
    auto p = sphere(6);
    MCOA a;
    a.setPopulationSize(20);
    a.start(*p);
    Budget b;
    b.iterations = 30;
    const Result r1 = a.resume(b);
    const Result r2 = a.resume(b);  // schedule finished: a new one from the same population
    EXPECT_EQ(r1.iterations, 30u);
    EXPECT_EQ(r2.iterations, 60u);
    EXPECT_GT(r2.evaluations, r1.evaluations);
    EXPECT_LE(r2.bestValue, r1.bestValue);
    // A call interrupted by its evaluation budget resumes where it stopped.
    MCOA c;
    c.setPopulationSize(20);
    c.start(*p);
    Budget small = b;
    small.evaluations = 100;
    const Result s1 = c.resume(small);
    EXPECT_EQ(s1.evaluations, 100u);
    const Result s2 = c.resume(small);
    EXPECT_EQ(s2.evaluations, 200u);
    EXPECT_LE(s2.bestValue, s1.bestValue);
    MCOA fresh;
    EXPECT_THROW(fresh.resume(b), std::logic_error);
}

TEST(Algorithm, BatchFitnessIsUsedAndGivesTheSameResult)
{
    class Batch : public FunctionProblem
    {
    public:
        using FunctionProblem::FunctionProblem;
        bool hasBatchFitness() const override
        {
            return true;
        }
        void batchFitness(const double *X, std::size_t n, double *out) const override
        {
            ++batches;
            FunctionProblem::batchFitness(X, n, out);
        }
        mutable std::size_t batches{0};
    };
    auto plain = sphere(4);
    Batch batch(plain->lowerBounds(), plain->upperBounds(),
                [&](const double *x, std::size_t) { return plain->fitness(x); });
    const Result a = runMCOA(*plain, 15, 20, 4), b = runMCOA(batch, 15, 20, 4);
    EXPECT_GT(batch.batches, 20u);
    EXPECT_EQ(a.bestPoint, b.bestPoint);
    EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(Params, SetGetAndErrorsNameTheParameter)
{
    MCOA a;
    a.params().set("population_size", "64");
    EXPECT_EQ(a.populationSize(), 64u);
    a.params().set("seed", "123");
    EXPECT_EQ(a.seed(), 123u);
    a.params().set("threads", "3");
    EXPECT_EQ(a.threads(), 3u);
    a.params().set("opposition", "init");
    EXPECT_EQ(a.opposition(), MCOA::Opposition::InitOnly);
    EXPECT_EQ(a.params().get("opposition"), "init");
    a.params().set("centroid", "off");
    EXPECT_FALSE(a.centroidExploration());
    EXPECT_EQ(a.params().get("centroid"), "0");
    auto msg = [&](const char *n, const char *v) { return thrownMessage([&] { a.params().set(n, v); }); };
    EXPECT_NE(msg("population_size", "ten").find("'population_size'"), std::string::npos);
    EXPECT_NE(msg("population_size", "-3").find("not a non-negative integer"), std::string::npos);
    EXPECT_NE(msg("opposition", "sometimes").find("not one of every,init,off"), std::string::npos);
    EXPECT_NE(msg("centroid", "maybe").find("not a boolean"), std::string::npos);
    EXPECT_NE(msg("no_such", "1").find("unknown parameter 'no_such'"), std::string::npos);
    EXPECT_NE(msg("threads", "0").find("outside"), std::string::npos);
}

TEST(Registry, CreatesByNameCaseInsensitivelyAndListsValidNamesOnError)
{
    EXPECT_EQ(createAlgorithm("mcoa")->name(), "MCOA");
    EXPECT_EQ(createAlgorithm("Coa")->name(), "COA");
    EXPECT_EQ(canonicalAlgorithmName("mCoA"), "MCOA");
    EXPECT_EQ(canonicalAlgorithmName("nope"), "");
    const auto list = listAlgorithms();
    ASSERT_GE(list.size(), 2u);
    EXPECT_EQ(list[0].name, "MCOA");
    std::set<std::string> names;
    for (const auto &i : list)
    {
        EXPECT_FALSE(i.description.empty()) << i.name;
        EXPECT_TRUE(names.insert(i.name).second) << "duplicate " << i.name;
        EXPECT_EQ(createAlgorithm(i.name)->name(), i.name);
        // One source for each description: the list shows what the algorithm says of itself.
        EXPECT_EQ(createAlgorithm(i.name)->description(), i.description) << i.name;
    }
    const std::string msg = thrownMessage([] { createAlgorithm("RRTstar"); });
    EXPECT_NE(msg.find("unknown optimizer 'RRTstar'"), std::string::npos);
    EXPECT_NE(msg.find("MCOA, COA"), std::string::npos);
}

TEST(Rng, IsTheStreamOfStdMt19937_64)
{
    // The block generator must reproduce std::mt19937_64 word for word (seeded runs of earlier
    // revisions stay reproducible), across several refills and after a reseed.
    for (std::uint64_t seed : {0ull, 1ull, 5489ull, 0xFFFFFFFFFFFFFFFFull})
    {
        Rng r(seed);
        std::mt19937_64 ref(seed);
        for (int i = 0; i < 2000; ++i)
            ASSERT_EQ(r.next(), ref()) << "seed " << seed << ", word " << i;
        r.seed(seed + 1);
        ref.seed(seed + 1);
        for (int i = 0; i < 700; ++i)
            ASSERT_EQ(r.next(), ref()) << "reseeded " << seed + 1 << ", word " << i;
    }
}

TEST(Rng, BulkUniformIsTheStreamOfSingleDraws)
{
    // uniform(out, n) must give the values of n calls to uniform(), in order, whatever the
    // position in the block (runs that end on, cross and span several refills), and leave the
    // stream where n calls would; extreme words test the conversion's high and low parts.
    for (std::size_t offset : {0u, 1u, 311u, 312u, 500u})
        for (std::size_t n : {0u, 1u, 7u, 312u, 313u, 1000u})
        {
            Rng bulk(11), single(11);
            for (std::size_t i = 0; i < offset; ++i)
                ASSERT_EQ(bulk.next(), single.next());
            std::vector<double> out(n + 1, -1.0);
            bulk.uniform(out.data(), n);
            for (std::size_t i = 0; i < n; ++i)
                ASSERT_EQ(out[i], single.uniform()) << "offset " << offset << ", draw " << i;
            EXPECT_EQ(out[n], -1.0) << "wrote past n";
            EXPECT_EQ(bulk.next(), single.next()) << "offset " << offset << ", n " << n;
        }
    Rng r(3);
    double out[4000];
    r.uniform(out, 4000);
    for (double u : out)
    {
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
    }
}

TEST(Rng, DistributionsAndSubsets)
{
    Rng r(7);
    double sum = 0, sq = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i)
    {
        const double u = r.uniform();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        const double z = r.normal();
        sum += z;
        sq += z * z;
    }
    EXPECT_NEAR(sum / n, 0.0, 0.01);
    EXPECT_NEAR(sq / n, 1.0, 0.02);
    std::vector<int> hits(6, 0);
    for (int i = 0; i < 60000; ++i)
    {
        const auto k = r.integer(10, 15);
        ASSERT_GE(k, 10u);
        ASSERT_LE(k, 15u);
        ++hits[k - 10];
    }
    for (int h : hits)
        EXPECT_NEAR(h, 10000, 400);
    for (int rep = 0; rep < 100; ++rep)
    {
        const auto s = r.subset(12, 5);
        ASSERT_EQ(s.size(), 5u);
        EXPECT_EQ(std::set<std::size_t>(s.begin(), s.end()).size(), 5u);
        for (auto v : s)
            EXPECT_LT(v, 12u);
    }
    EXPECT_THROW(r.subset(3, 4), std::invalid_argument);
    Rng a(99), b(99);
    for (int i = 0; i < 100; ++i)
        ASSERT_EQ(a.normal(), b.normal());
}

TEST(Population, SharedMechanics)
{
    Population pop(3, 2);
    const double rows[] = {1, 2, 3, 4, 5, 9};
    for (std::size_t i = 0; i < 3; ++i)
        pop.setRow(i, rows + 2 * i, double(3 - i));
    EXPECT_EQ(pop.bestIndex(), 2u);
    double c[2];
    centroid(pop, c);
    EXPECT_DOUBLE_EQ(c[0], 3.0);
    EXPECT_DOUBLE_EQ(c[1], 5.0);
    centroid(pop, {0, 2}, c);
    EXPECT_DOUBLE_EQ(c[1], 5.5);
    const double better[] = {0, 0};
    EXPECT_TRUE(greedyReplace(pop, 0, better, 2.5));
    EXPECT_FALSE(greedyReplace(pop, 0, rows, 2.5));  // equal is not better
    EXPECT_EQ(rankByFitness({3.0, 1.0, 2.0, 1.0}), (std::vector<std::size_t>{1, 3, 2, 0}));
    double x[2] = {-5, 5};
    clamp(x, {-1, -1}, {1, 1});
    EXPECT_EQ(x[0], -1);
    EXPECT_EQ(x[1], 1);
}
