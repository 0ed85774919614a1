#pragma once
/// \file PyProblem.h
/// \brief A Python callable as a problem of the optimizer core: bounds plus an objective on one
/// point (f(x) -> float, x of shape (d,)) or on a whole population at once (f(X) -> (n,) array,
/// X of shape (n, d), one point per row, batch = true).
///
/// The objective sees a read-only NumPy view of the optimizer's memory (no copy), valid during
/// the call only: it must copy what it keeps (x.copy()); a kept view is reported by a
/// RuntimeWarning once per run. The GIL is taken for each call, on whatever thread the core
/// evaluates (with threads > 1, several at once: the objective must then be thread-safe). An
/// exception of the objective stops the run (the core's EvaluationInterrupted) and is raised
/// again after it; a KeyboardInterrupt marks the run interrupted.

#include <atomic>
#include <string>
#include <vector>

#include "Common.h"
#include "ompl_mcoa/optim/Problem.h"

namespace ompl_mcoa::python
{
    class PyProblem : public optim::Problem
    {
    public:
        PyProblem(py::object function, std::vector<double> lower, std::vector<double> upper, bool batch,
                  std::string name);
        ~PyProblem() override;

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
        double fitness(const double *x) const override;
        bool hasBatchFitness() const override
        {
            return batch_;
        }
        void batchFitness(const double *X, std::size_t n, double *out) const override;
        std::string name() const override
        {
            return name_;
        }

        const py::object &function() const
        {
            return function_;
        }
        /// The errors of the current run.
        ErrorSlot &errors() const
        {
            return errors_;
        }
        /// A run starts (GIL held): one at a time per problem (ValueError otherwise).
        void beginRun() const;
        void endRun() const;

    private:
        /// Calls the function on a view (returned in \p view); throws EvaluationInterrupted on a
        /// Python error.
        py::object call(const double *X, py::ssize_t rows, py::object &view) const;
        /// A RuntimeWarning (once per run) when the objective kept its argument.
        void checkKept(const py::object &view) const;
        /// A batch objective's n values into out (TypeError or ValueError for another answer).
        void readValues(const py::object &r, std::size_t n, double *out) const;
        /// The value of the point objective at x (GIL held).
        double pointValue(const double *x) const;

        py::object function_;
        std::vector<double> lower_, upper_;
        bool batch_;
        std::string name_;
        mutable ErrorSlot errors_;
        mutable std::atomic<bool> running_{false};
        mutable std::atomic<bool> warned_{false};
    };

    /// Scopes a run on \p problem when it is a PyProblem (else does nothing): beginRun/endRun.
    class PyProblemRun
    {
    public:
        explicit PyProblemRun(const optim::Problem &problem);
        ~PyProblemRun();
        PyProblemRun(const PyProblemRun &) = delete;
        PyProblemRun &operator=(const PyProblemRun &) = delete;
        /// The problem's errors, or null when it is not a PyProblem.
        ErrorSlot *errors() const
        {
            return py_ ? &py_->errors() : nullptr;
        }

    private:
        const PyProblem *py_;
    };
}  // namespace ompl_mcoa::python
