#pragma once
/// \file Algorithm.h
/// \brief A population-based optimizer with its own seeded engine (pagmo2's algorithm side).
///
/// An Algorithm is a state machine over a Problem: start() resets it, resume(budget) runs
/// iterations until the budget is spent, and may be called again to continue from the same
/// population (the OMPL planner's repeated solve()). run() is start() + resume().

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ompl_mcoa/optim/Budget.h"
#include "ompl_mcoa/optim/Evaluator.h"
#include "ompl_mcoa/optim/Params.h"
#include "ompl_mcoa/optim/Population.h"
#include "ompl_mcoa/optim/Problem.h"
#include "ompl_mcoa/optim/Result.h"
#include "ompl_mcoa/optim/Rng.h"

namespace ompl_mcoa::optim
{
    /// What an update rule sees during one iteration.
    struct Context
    {
        Evaluator &eval;
        Rng &rng;
        const std::vector<double> &lower;
        const std::vector<double> &upper;
        std::size_t dim;
        std::size_t t;  ///< current iteration, 1-based
        std::size_t T;  ///< iterations of the schedule (Budget::iterations)
    };

    class Algorithm
    {
    public:
        using IterationCallback = std::function<void(const HistoryEntry &)>;

        Algorithm(std::string name, std::string description);
        virtual ~Algorithm();
        Algorithm(const Algorithm &) = delete;
        Algorithm &operator=(const Algorithm &) = delete;

        const std::string &name() const
        {
            return name_;
        }
        const std::string &description() const
        {
            return description_;
        }

        /// Every parameter by name: population_size, seed, threads, then the algorithm's own.
        ParamSet &params()
        {
            return params_;
        }
        const ParamSet &params() const
        {
            return params_;
        }

        std::size_t populationSize() const
        {
            return populationSize_;
        }
        void setPopulationSize(std::size_t n)
        {
            populationSize_ = n;
        }
        std::uint64_t seed() const
        {
            return seed_;
        }
        void setSeed(std::uint64_t s)
        {
            seed_ = s;
        }
        /// Evaluation threads (1 = evaluate on the calling thread). The result does not depend on it.
        unsigned threads() const
        {
            return threads_;
        }
        void setThreads(unsigned n)
        {
            threads_ = n == 0 ? 1 : n;
        }

        /// Smallest population the algorithm accepts; start() throws below it.
        virtual std::size_t minPopulationSize() const
        {
            return 1;
        }

        /// Points to place in the initial population before random ones (warm start); each is
        /// clamped to the bounds. Extra points beyond the population size are ignored.
        void setInitialPoints(std::vector<std::vector<double>> points)
        {
            initialPoints_ = std::move(points);
        }

        void setImprovementCallback(Evaluator::ImprovementCallback cb)
        {
            improved_ = std::move(cb);
        }
        void setIterationCallback(IterationCallback cb)
        {
            iterationCb_ = std::move(cb);
        }

        /// start(problem) then resume(budget).
        Result run(const Problem &problem, const Budget &budget);

        /// Validates the problem and the settings (std::invalid_argument naming the defect),
        /// seeds the engine and forgets any previous state. Evaluates nothing. The problem must
        /// outlive the algorithm's use of it.
        void start(const Problem &problem);

        /// Continues the search under a fresh budget: first the initial population if it was
        /// not completed, then iterations t = 1..T. When the schedule is finished (t = T), a
        /// further call begins a new schedule of budget.iterations from the current population.
        /// Returns the cumulative result. Throws std::logic_error before start().
        Result resume(const Budget &budget);

        bool started() const
        {
            return problem_ != nullptr;
        }
        const Result &result() const
        {
            return result_;
        }
        /// The current population (for inspection and tests).
        const Population &population() const
        {
            return pop_;
        }

    protected:
        /// Resets algorithm-specific state; called by start() after the engine was seeded.
        virtual void reset()
        {
        }

        /// Builds and evaluates the initial population. The default fills pop_ with the initial
        /// points, then uniform points, and evaluates it.
        virtual void initialise(Context &ctx);

        /// One iteration of the update rules (ctx.t in 1..ctx.T).
        virtual void iterate(Context &ctx) = 0;

        /// Declares an algorithm-specific parameter (call in the constructor).
        ParamSet &declare()
        {
            return params_;
        }

        /// Fills pop_ (size populationSize()) with the initial points then uniform points,
        /// without evaluating. Used by initialise() overrides that evaluate differently.
        void fillInitial(Context &ctx);

        /// How many rows fillInitial() takes from the warm-start points (the rest are random):
        /// lets an override redistribute only the random rows (HEOA's logistic map).
        std::size_t initialPointCount() const
        {
            return std::min(initialPoints_.size(), populationSize_);
        }

        Population pop_;
        Rng rng_;

    private:
        std::string name_, description_;
        ParamSet params_;
        std::size_t populationSize_{30};
        std::uint64_t seed_{1};
        unsigned threads_{1};
        std::vector<std::vector<double>> initialPoints_;
        Evaluator::ImprovementCallback improved_;
        IterationCallback iterationCb_;

        const Problem *problem_{nullptr};
        std::unique_ptr<Evaluator> eval_;
        bool initialised_{false};
        std::size_t t_{0};
        Result result_;
    };

    using AlgorithmPtr = std::unique_ptr<Algorithm>;
}  // namespace ompl_mcoa::optim
