#pragma once
/// \file Evaluator.h
/// \brief The single gate through which algorithms evaluate points: counts every evaluation,
/// enforces the budget, checks the stop predicate, keeps the best point ever evaluated, and
/// spreads batches over evaluation threads without changing the result.

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "ompl_mcoa/optim/Budget.h"
#include "ompl_mcoa/optim/Problem.h"
#include "ompl_mcoa/optim/Result.h"

namespace ompl_mcoa::optim
{
    struct Population;

    /// Thrown by Evaluator when the current call's budget is spent or the stop predicate fired;
    /// caught by Algorithm, so update rules need no budget checks of their own.
    struct BudgetExhausted
    {
        StopReason reason;
    };

    class Evaluator
    {
    public:
        /// Called when the best value ever evaluated improves: (point, value).
        using ImprovementCallback = std::function<void(const double *, double)>;

        Evaluator(const Problem &problem, unsigned threads);
        ~Evaluator();
        Evaluator(const Evaluator &) = delete;
        Evaluator &operator=(const Evaluator &) = delete;

        /// Starts a new call with its own budget (evaluation limit and stop predicate).
        void beginCall(const Budget &budget);

        /// Throws BudgetExhausted when this call may not evaluate any more (the budget is spent
        /// or stop() fires), so that an algorithm need not prepare points it cannot evaluate.
        /// This check of stop() stands for the one before the next evaluation (stop() is still
        /// called once per evaluation).
        void checkAllowance()
        {
            if (allowance() == 0)
                throw BudgetExhausted{pending_};
            stopChecked_ = true;
        }

        /// Evaluates one point (inside the bounds). Non-finite values become +inf.
        /// Throws BudgetExhausted, without evaluating, when the budget is spent or stop() fires,
        /// and without recording when the fitness throws EvaluationInterrupted.
        double evaluate(const double *x);

        /// Evaluates n points stored row by row; uses the problem's batch fitness and the
        /// evaluation threads. When the budget allows only k < n evaluations, or stop() fires,
        /// the rows evaluated so far are recorded (out[] filled, best updated) and
        /// BudgetExhausted is thrown. stop() is asked before every row, as evaluate(x) does, so
        /// a batch problem gives the same run as a point-wise one, with two differences in time
        /// only: a point-wise problem on threads asks it once per chunk of threads() rows, and
        /// a batch problem computes as many rows as the budget allows (over the threads) before
        /// the predicate sees them, so a time limit may be overshot by one batch. A fitness that
        /// throws EvaluationInterrupted ends the call the same way; the chunk it was part of
        /// (at most threads() rows, or the batch) is not recorded.
        void evaluate(const double *X, std::size_t n, double *out);

        /// Evaluates every row of pop into pop.f.
        void evaluate(Population &pop);

        std::size_t evaluations() const
        {
            return total_;
        }  ///< since construction
        std::size_t callEvaluations() const
        {
            return inCall_;
        }  ///< since beginCall()
        double bestValue() const
        {
            return bestValue_;
        }
        const std::vector<double> &bestPoint() const
        {
            return bestPoint_;
        }
        const Problem &problem() const
        {
            return problem_;
        }
        unsigned threads() const
        {
            return threads_;
        }

        void setImprovementCallback(ImprovementCallback cb)
        {
            improved_ = std::move(cb);
        }

    private:
        std::size_t allowance();  // how many more evaluations this call may make (0 if stopped)
        void record(const double *x, double &value);
        void evaluateBatch(const double *X, std::size_t n, double *out);  // for hasBatchFitness()

        const Problem &problem_;
        unsigned threads_;
        std::size_t total_{0}, inCall_{0}, limit_{Budget::unlimited};
        std::function<bool()> stop_;
        bool stopChecked_{false};  // checkAllowance() asked stop() for the next evaluation
        StopReason pending_{StopReason::Evaluations};
        double bestValue_;
        std::vector<double> bestPoint_;
        ImprovementCallback improved_;
        struct Pool;
        std::unique_ptr<Pool> pool_;
    };
}  // namespace ompl_mcoa::optim
