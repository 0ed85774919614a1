#pragma once
/// \file Problem.h
/// \brief A box-bounded minimisation problem (pagmo2's split: a problem is bounds plus a
/// fitness; algorithms live elsewhere).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace ompl_mcoa::optim
{
    /// Thrown by a fitness() that gives up before it has a value because its caller's time is up
    /// (the OMPL planner's WaypointProblem polls the planner's termination condition between
    /// path segments, so that one long evaluation does not overshoot a deadline). The Evaluator
    /// ends the call as if the stop predicate had fired (StopReason::Predicate); the interrupted
    /// evaluation, and the rest of its chunk of a batch, is neither counted nor recorded.
    struct EvaluationInterrupted
    {
    };

    /// A minimisation problem over the box [lower, upper] in R^D.
    ///
    /// fitness() must be pure and thread-safe: the core may call it from several threads at
    /// once (Algorithm::setThreads) and relies on the same point giving the same value. The
    /// core only ever evaluates points inside the bounds. A NaN or infinite value is allowed
    /// and ranks worst. fitness() may throw EvaluationInterrupted (see there), nothing else.
    class Problem
    {
    public:
        virtual ~Problem() = default;

        virtual std::size_t dimension() const = 0;
        virtual const std::vector<double> &lowerBounds() const = 0;
        virtual const std::vector<double> &upperBounds() const = 0;

        /// Fitness of one point x[0..dimension()).
        virtual double fitness(const double *x) const = 0;

        /// True when batchFitness() is worth calling instead of fitness() point by point
        /// (for example a problem that vectorises or parallelises internally). The Evaluator
        /// then hands it whole populations (as many rows as the budget allows, split over the
        /// evaluation threads); batchFitness() and fitness() must give the same value per point.
        virtual bool hasBatchFitness() const
        {
            return false;
        }

        /// Fitness of n points stored row by row in X (n * dimension() doubles) into out[0..n).
        /// The default calls fitness() on each row. Row layout is the only batch layout: a
        /// problem that computes across points transposes internally (benchmark/RESULTS.md,
        /// "Speed near the limit (issue 26)": at most a tenth of the paper cost's batch).
        virtual void batchFitness(const double *X, std::size_t n, double *out) const;

        /// The decision vector's structure, for algorithms that use it (STOMP): 0 (the default)
        /// means unstructured; p > 0 means x is a sequence of dimension() / p points of p
        /// coordinates each, point i at x[i p .. (i+1) p) (the OMPL planner's waypoints, each
        /// a state). validate() refuses a p that does not divide dimension().
        virtual std::size_t pointDimension() const
        {
            return 0;
        }

        /// A short name for messages.
        virtual std::string name() const
        {
            return "problem";
        }

        /// Throws std::invalid_argument naming the defect: dimension 0, bounds of the wrong
        /// size, a non-finite bound, lower > upper in some dimension, or a pointDimension()
        /// that does not divide the dimension.
        void validate() const;
    };

    /// A Problem built from bounds and a callable; the usual way to pose a test function.
    class FunctionProblem : public Problem
    {
    public:
        using Function = std::function<double(const double *x, std::size_t dim)>;

        FunctionProblem(std::vector<double> lower, std::vector<double> upper, Function f,
                        std::string name = "function");

        /// Same bounds [lo, hi] in each of dim dimensions.
        FunctionProblem(std::size_t dim, double lo, double hi, Function f, std::string name = "function");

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
        double fitness(const double *x) const override
        {
            return f_(x, lower_.size());
        }
        std::string name() const override
        {
            return name_;
        }

    private:
        std::vector<double> lower_, upper_;
        Function f_;
        std::string name_;
    };
}  // namespace ompl_mcoa::optim
