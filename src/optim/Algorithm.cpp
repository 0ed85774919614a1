#include "ompl_mcoa/optim/Algorithm.h"

#include <algorithm>
#include <stdexcept>

namespace ompl_mcoa::optim
{
    const char *toString(StopReason r)
    {
        switch (r)
        {
            case StopReason::Iterations:
                return "iterations";
            case StopReason::Evaluations:
                return "evaluations";
            case StopReason::Predicate:
                return "stop predicate";
        }
        return "?";
    }

    Algorithm::Algorithm(std::string name, std::string description)
      : name_(std::move(name)), description_(std::move(description))
    {
        params_.add("population_size", "number of individuals N", populationSize_, 1, 1000000);
        params_.add("seed", "seed of the algorithm's random engine", seed_);
        params_.add(unsignedParam(
            "threads", "evaluation threads (the result does not depend on it)", 1, 256,
            [this](std::uint64_t n) { setThreads(static_cast<unsigned>(n)); }, [this] { return threads_; }));
    }

    Algorithm::~Algorithm() = default;

    Result Algorithm::run(const Problem &problem, const Budget &budget)
    {
        start(problem);
        return resume(budget);
    }

    void Algorithm::start(const Problem &problem)
    {
        problem.validate();
        if (populationSize_ < minPopulationSize())
            throw std::invalid_argument(name_ + ": population size " + std::to_string(populationSize_) +
                                        " is too small (at least " + std::to_string(minPopulationSize()) + ")");
        for (const auto &p : initialPoints_)
            if (p.size() != problem.dimension())
                throw std::invalid_argument(name_ + ": an initial point has " + std::to_string(p.size()) +
                                            " values for dimension " + std::to_string(problem.dimension()));
        problem_ = &problem;
        eval_ = std::make_unique<Evaluator>(problem, threads_);
        eval_->setImprovementCallback(improved_);
        rng_.seed(seed_);
        pop_ = Population(0, problem.dimension());
        initialised_ = false;
        t_ = 0;
        result_ = Result{};
        reset();
    }

    void Algorithm::fillInitial(Context &ctx)
    {
        pop_ = Population(populationSize_, ctx.dim);
        std::size_t i = 0;
        for (; i < initialPoints_.size() && i < pop_.size(); ++i)
        {
            std::copy(initialPoints_[i].begin(), initialPoints_[i].end(), pop_.row(i));
            clamp(pop_.row(i), ctx.lower, ctx.upper);
        }
        for (; i < pop_.size(); ++i)
            uniformPoint(ctx.rng, ctx.lower, ctx.upper, pop_.row(i));
    }

    void Algorithm::initialise(Context &ctx)
    {
        fillInitial(ctx);
        ctx.eval.evaluate(pop_);
    }

    Result Algorithm::resume(const Budget &budget)
    {
        if (!problem_)
            throw std::logic_error(name_ + ": resume() before start()");
        eval_->beginCall(budget);
        Context ctx{*eval_,           rng_, problem_->lowerBounds(), problem_->upperBounds(), problem_->dimension(), 0,
                    budget.iterations};
        auto push = [&]
        {
            HistoryEntry h{result_.iterations, eval_->evaluations(), eval_->bestValue()};
            result_.history.push_back(h);
            if (iterationCb_)
                iterationCb_(h);
        };
        result_.reason = StopReason::Iterations;
        try
        {
            if (!initialised_)
            {
                // Nothing to evaluate (the stop predicate already true, no evaluation left):
                // the population is not even drawn, which at the largest sizes costs
                // milliseconds; the engine is untouched, so a later call starts as this one would.
                eval_->checkAllowance();
                initialise(ctx);
                initialised_ = true;
                push();
            }
            if (t_ >= budget.iterations)
                t_ = 0;  // the previous schedule is finished: begin a new one from this population
            while (t_ < budget.iterations)
            {
                ctx.t = t_ + 1;
                iterate(ctx);
                ++t_;
                ++result_.iterations;
                push();
            }
        }
        catch (const BudgetExhausted &e)
        {
            result_.reason = e.reason;
        }
        result_.evaluations = eval_->evaluations();
        result_.bestValue = eval_->bestValue();
        result_.bestPoint = eval_->bestPoint();
        return result_;
    }
}  // namespace ompl_mcoa::optim
