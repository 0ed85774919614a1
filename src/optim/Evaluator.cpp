#include "ompl_mcoa/optim/Evaluator.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <thread>

#include "ompl_mcoa/optim/Population.h"

namespace ompl_mcoa::optim
{
    /// A fixed set of worker threads that evaluate slices of a batch. The calling thread takes
    /// a slice too. Values land in the caller's array by index, so threads never change results.
    struct Evaluator::Pool
    {
        explicit Pool(unsigned workers)
        {
            for (unsigned w = 0; w < workers; ++w)
                threads.emplace_back([this, w] { loop(w + 1); });
        }
        ~Pool()
        {
            {
                std::lock_guard<std::mutex> lk(m);
                quit = true;
                ++generation;
            }
            cv.notify_all();
            for (auto &t : threads)
                t.join();
        }

        /// Evaluates rows [0, n) of X with `parts` = workers + 1 contiguous slices; false when a
        /// slice's fitness was interrupted (EvaluationInterrupted).
        bool run(const Problem &p, const double *X, std::size_t n, double *out)
        {
            {
                std::lock_guard<std::mutex> lk(m);
                problem = &p;
                batch = X;
                count = n;
                result = out;
                pending = threads.size();
                interrupted = false;
                ++generation;
            }
            cv.notify_all();
            slice(0);
            std::unique_lock<std::mutex> lk(m);
            done.wait(lk, [this] { return pending == 0; });
            return !interrupted;
        }

        void slice(std::size_t part)
        {
            const std::size_t parts = threads.size() + 1;
            const std::size_t b = count * part / parts, e = count * (part + 1) / parts;
            if (e <= b)
                return;
            try
            {
                problem->batchFitness(batch + b * problem->dimension(), e - b, result + b);
            }
            catch (const EvaluationInterrupted &)
            {
                std::lock_guard<std::mutex> lk(m);
                interrupted = true;
            }
        }

        void loop(std::size_t part)
        {
            std::size_t seen = 0;
            for (;;)
            {
                {
                    std::unique_lock<std::mutex> lk(m);
                    cv.wait(lk, [&] { return generation != seen; });
                    seen = generation;
                    if (quit)
                        return;
                }
                slice(part);
                {
                    std::lock_guard<std::mutex> lk(m);
                    if (--pending == 0)
                        done.notify_one();
                }
            }
        }

        std::vector<std::thread> threads;
        std::mutex m;
        std::condition_variable cv, done;
        std::size_t generation{0}, pending{0};
        bool quit{false};
        bool interrupted{false};
        const Problem *problem{nullptr};
        const double *batch{nullptr};
        std::size_t count{0};
        double *result{nullptr};
    };

    Evaluator::Evaluator(const Problem &problem, unsigned threads)
      : problem_(problem), threads_(std::max(1u, threads)), bestValue_(std::numeric_limits<double>::infinity())
    {
        if (threads_ > 1)
            pool_ = std::make_unique<Pool>(threads_ - 1);
    }

    Evaluator::~Evaluator() = default;

    void Evaluator::beginCall(const Budget &budget)
    {
        inCall_ = 0;
        stopChecked_ = false;
        limit_ = budget.evaluations;
        stop_ = budget.stop;
    }

    std::size_t Evaluator::allowance()
    {
        if (inCall_ >= limit_)
        {
            pending_ = StopReason::Evaluations;
            return 0;
        }
        const bool checked = stopChecked_;
        stopChecked_ = false;
        if (!checked && stop_ && stop_())
        {
            pending_ = StopReason::Predicate;
            return 0;
        }
        return limit_ - inCall_;
    }

    void Evaluator::record(const double *x, double &value)
    {
        if (!std::isfinite(value))
            value = std::numeric_limits<double>::infinity();
        ++total_;
        ++inCall_;
        if (value < bestValue_ || bestPoint_.empty())
        {
            const bool better = value < bestValue_;
            bestValue_ = value;
            bestPoint_.assign(x, x + problem_.dimension());
            if (better && improved_)
                improved_(bestPoint_.data(), bestValue_);
        }
    }

    double Evaluator::evaluate(const double *x)
    {
        if (allowance() == 0)
            throw BudgetExhausted{pending_};
        double v;
        try
        {
            v = problem_.fitness(x);
        }
        catch (const EvaluationInterrupted &)
        {
            pending_ = StopReason::Predicate;
            throw BudgetExhausted{pending_};
        }
        record(x, v);
        return v;
    }

    void Evaluator::evaluate(const double *X, std::size_t n, double *out)
    {
        const std::size_t d = problem_.dimension();
        if (problem_.hasBatchFitness())
            return evaluateBatch(X, n, out);
        if (!pool_)
        {
            for (std::size_t i = 0; i < n; ++i)
                out[i] = evaluate(X + i * d);
            return;
        }
        // A point-wise problem on threads: chunks of one evaluation per thread, the stop
        // predicate checked between chunks, so a deadline is overshot by at most one
        // evaluation time.
        std::size_t i = 0;
        while (i < n)
        {
            const std::size_t allowed = allowance();
            if (allowed == 0)
                throw BudgetExhausted{pending_};
            const std::size_t k = std::min<std::size_t>({threads_, n - i, allowed});
            if (!pool_->run(problem_, X + i * d, k, out + i))
            {
                pending_ = StopReason::Predicate;
                throw BudgetExhausted{pending_};
            }
            for (std::size_t r = 0; r < k; ++r)
                record(X + (i + r) * d, out[i + r]);
            i += k;
        }
    }

    void Evaluator::evaluateBatch(const double *X, std::size_t n, double *out)
    {
        // As many rows as the budget allows in one batchFitness() call (split over the threads),
        // then recorded in row order with the stop predicate asked before each row but the
        // first (allowance() asked it): the same calls of the predicate, the same evaluations
        // counted and the same best point as the point-by-point path. Rows after the one where
        // the predicate fires were computed but are dropped.
        const std::size_t d = problem_.dimension();
        std::size_t i = 0;
        while (i < n)
        {
            const std::size_t allowed = allowance();
            if (allowed == 0)
                throw BudgetExhausted{pending_};
            const std::size_t k = std::min(n - i, allowed);
            bool complete = true;
            if (pool_)
                complete = pool_->run(problem_, X + i * d, k, out + i);
            else
                try
                {
                    problem_.batchFitness(X + i * d, k, out + i);
                }
                catch (const EvaluationInterrupted &)
                {
                    complete = false;
                }
            if (!complete)
            {
                pending_ = StopReason::Predicate;
                throw BudgetExhausted{pending_};
            }
            for (std::size_t r = 0; r < k; ++r)
            {
                if (r > 0 && stop_ && stop_())
                {
                    pending_ = StopReason::Predicate;
                    throw BudgetExhausted{pending_};
                }
                record(X + (i + r) * d, out[i + r]);
            }
            i += k;
        }
    }

    void Evaluator::evaluate(Population &pop)
    {
        evaluate(pop.x.data(), pop.size(), pop.f.data());
    }
}  // namespace ompl_mcoa::optim
