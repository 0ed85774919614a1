// The batch evaluation path against the point-by-point one, for every optimizer of the
// registry: a problem that answers whole batches (Problem::hasBatchFitness) must give the same
// run, bit for bit, as the same problem answered point by point: under an iteration budget, an
// evaluation budget that ends in the middle of a population, a stop predicate that fires in the
// middle of a batch, and with two evaluation threads. About 2 s for the whole suite.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/TestFunctions.h"

using namespace ompl_mcoa::optim;

namespace
{
    /// Forwards to `inner`. With batch = true it declares a batch fitness and answers every
    /// batch back to front (a batch problem may compute its rows in any order); it counts the
    /// rows it computed, the batches, and the largest batch.
    class Forwarding : public Problem
    {
    public:
        Forwarding(const Problem &inner, bool batch) : inner_(inner), batch_(batch)
        {
        }
        std::size_t dimension() const override
        {
            return inner_.dimension();
        }
        const std::vector<double> &lowerBounds() const override
        {
            return inner_.lowerBounds();
        }
        const std::vector<double> &upperBounds() const override
        {
            return inner_.upperBounds();
        }
        double fitness(const double *x) const override
        {
            ++rows;
            return inner_.fitness(x);
        }
        bool hasBatchFitness() const override
        {
            return batch_;
        }
        void batchFitness(const double *X, std::size_t n, double *out) const override
        {
            ++batches;
            std::size_t seen = largest.load();
            while (n > seen && !largest.compare_exchange_weak(seen, n))
            {
            }
            for (std::size_t i = n; i-- > 0;)
                out[i] = fitness(X + i * dimension());
        }
        mutable std::atomic<std::size_t> rows{0}, batches{0}, largest{0};

    private:
        const Problem &inner_;
        bool batch_;
    };

    struct Outcome
    {
        Result result;
        std::size_t rows, batches, largest, checks;
    };

    /// One run of `name` (N = 20, seed 9) on inner, batched or not; stopAfter >= 0 makes the
    /// stop predicate fire at its (stopAfter + 1)-th call.
    Outcome run(const std::string &name, const Problem &inner, bool batch, std::size_t iterations,
                std::size_t evaluations, long stopAfter, unsigned threads)
    {
        Forwarding p(inner, batch);
        AlgorithmPtr a = createAlgorithm(name);
        a->setPopulationSize(20);
        a->setSeed(9);
        a->setThreads(threads);
        Budget b;
        b.iterations = iterations;
        b.evaluations = evaluations;
        std::size_t checks = 0;
        if (stopAfter >= 0)
            b.stop = [&checks, stopAfter] { return ++checks > static_cast<std::size_t>(stopAfter); };
        Outcome r{a->run(p, b), p.rows.load(), p.batches.load(), p.largest.load(), 0};
        r.checks = checks;
        return r;
    }

    void expectSameRun(const Outcome &point, const Outcome &batch, const std::string &what)
    {
        const Result &a = point.result, &b = batch.result;
        ASSERT_EQ(a.history.size(), b.history.size()) << what;
        for (std::size_t i = 0; i < a.history.size(); ++i)
        {
            EXPECT_EQ(a.history[i].evaluations, b.history[i].evaluations) << what << " entry " << i;
            EXPECT_EQ(a.history[i].best, b.history[i].best) << what << " entry " << i;
        }
        EXPECT_EQ(a.bestPoint, b.bestPoint) << what;
        EXPECT_EQ(a.bestValue, b.bestValue) << what;
        EXPECT_EQ(a.evaluations, b.evaluations) << what;
        EXPECT_EQ(a.iterations, b.iterations) << what;
        EXPECT_EQ(a.reason, b.reason) << what;
        EXPECT_EQ(point.checks, batch.checks) << what << ": the predicate was asked a different number of times";
        EXPECT_EQ(point.batches, 0u) << what << ": a point-wise problem was asked for a batch";
        if (b.evaluations > 0)
        {
            EXPECT_GE(batch.batches, 1u) << what << ": the batch fitness was never used";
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

class BatchPath : public ::testing::TestWithParam<std::string>
{
protected:
    std::unique_ptr<FunctionProblem> problem_ =
        makeTestProblem(TestFunction::Rastrigin, 6, -5.12, 5.12, testShift(6, 2));
};

TEST_P(BatchPath, SameRunUnderAnIterationBudget)
{
    const Outcome point = run(GetParam(), *problem_, false, 25, Budget::unlimited, -1, 1);
    const Outcome batch = run(GetParam(), *problem_, true, 25, Budget::unlimited, -1, 1);
    expectSameRun(point, batch, "iterations");
    EXPECT_EQ(batch.rows, batch.result.evaluations) << "a batch computed a row it did not record";
    EXPECT_GE(batch.largest, 20u) << "the initial population was not one batch";
}

TEST_P(BatchPath, SameRunWhenTheEvaluationBudgetEndsInsideAPopulation)
{
    for (std::size_t cap : {1u, 13u, 29u, 137u})  // 13 inside the initial population, 29 and 137 inside iterations
    {
        const Outcome point = run(GetParam(), *problem_, false, 100000, cap, -1, 1);
        const Outcome batch = run(GetParam(), *problem_, true, 100000, cap, -1, 1);
        expectSameRun(point, batch, "evaluations " + std::to_string(cap));
        EXPECT_EQ(batch.result.evaluations, cap);
        EXPECT_EQ(batch.rows, cap) << "the batch path computed beyond the evaluation budget";
    }
}

TEST_P(BatchPath, SameRunWhenTheStopPredicateFiresInsideABatch)
{
    // The predicate turns true at its (k+1)-th call: k = 7 inside the initial population,
    // 33 and 58 inside later batches (or between single evaluations).
    for (long k : {0L, 7L, 33L, 58L})
    {
        const Outcome point = run(GetParam(), *problem_, false, 100000, Budget::unlimited, k, 1);
        const Outcome batch = run(GetParam(), *problem_, true, 100000, Budget::unlimited, k, 1);
        expectSameRun(point, batch, "stop after " + std::to_string(k));
        EXPECT_EQ(batch.result.reason, StopReason::Predicate);
        EXPECT_EQ(batch.result.evaluations, static_cast<std::size_t>(k));
        EXPECT_EQ(batch.checks, static_cast<std::size_t>(k) + 1);
        EXPECT_GE(batch.rows, batch.result.evaluations);
    }
}

TEST_P(BatchPath, TwoThreadsGiveTheSameRun)
{
    const Outcome point = run(GetParam(), *problem_, false, 25, 333, -1, 1);
    const Outcome batch = run(GetParam(), *problem_, true, 25, 333, -1, 2);
    expectSameRun(point, batch, "two threads");
    EXPECT_EQ(batch.rows, batch.result.evaluations);
}

INSTANTIATE_TEST_SUITE_P(Registry, BatchPath, ::testing::ValuesIn(names()),
                         [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });
