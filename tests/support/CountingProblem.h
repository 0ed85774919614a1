#pragma once
/// \file CountingProblem.h
/// \brief A problem that wraps another and records what an optimizer asked of it: the tests of
/// evaluation budgets and bounds handling use it.

#include <cstddef>
#include <limits>
#include <mutex>
#include <vector>

#include "ompl_mcoa/optim/Population.h"
#include "ompl_mcoa/optim/Problem.h"

namespace ompl_mcoa::test
{
    /// Forwards to `inner` and counts every fitness call, every point outside the bounds and
    /// the least value seen (thread-safe: evaluation threads call it at once).
    class CountingProblem : public optim::Problem
    {
    public:
        explicit CountingProblem(const optim::Problem &inner) : inner_(inner)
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
            const double v = inner_.fitness(x);
            const bool inside = optim::inBounds(x, lowerBounds(), upperBounds());
            std::lock_guard<std::mutex> lk(m_);
            ++calls;
            outOfBounds += inside ? 0 : 1;
            if (v < minSeen)
                minSeen = v;
            return v;
        }
        mutable std::size_t calls{0}, outOfBounds{0};
        mutable double minSeen{std::numeric_limits<double>::infinity()};

    private:
        const optim::Problem &inner_;
        mutable std::mutex m_;
    };
}  // namespace ompl_mcoa::test
