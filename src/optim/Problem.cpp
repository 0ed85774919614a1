#include "ompl_mcoa/optim/Problem.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ompl_mcoa::optim
{
    void Problem::batchFitness(const double *X, std::size_t n, double *out) const
    {
        const std::size_t d = dimension();
        for (std::size_t i = 0; i < n; ++i)
            out[i] = fitness(X + i * d);
    }

    void Problem::validate() const
    {
        const std::size_t d = dimension();
        const auto &lo = lowerBounds();
        const auto &hi = upperBounds();
        auto fail = [&](const std::string &what)
        { throw std::invalid_argument("invalid problem '" + name() + "': " + what); };
        if (d == 0)
            fail("dimension is 0");
        if (const std::size_t p = pointDimension(); p != 0 && d % p != 0)
            fail("point dimension " + std::to_string(p) + " does not divide the dimension " + std::to_string(d));
        if (lo.size() != d || hi.size() != d)
        {
            std::ostringstream s;
            s << "bounds have " << lo.size() << " lower and " << hi.size() << " upper values for dimension " << d;
            fail(s.str());
        }
        for (std::size_t j = 0; j < d; ++j)
        {
            std::ostringstream s;
            if (!std::isfinite(lo[j]) || !std::isfinite(hi[j]))
            {
                s << "bound of dimension " << j << " is not finite [" << lo[j] << ", " << hi[j] << "]";
                fail(s.str());
            }
            if (lo[j] > hi[j])
            {
                s << "lower bound " << lo[j] << " > upper bound " << hi[j] << " in dimension " << j;
                fail(s.str());
            }
            // Every algorithm samples lo + r (hi - lo): a width that overflows gives points at
            // infinity, outside the box.
            if (!std::isfinite(hi[j] - lo[j]))
            {
                s << "the box of dimension " << j << " is too wide [" << lo[j] << ", " << hi[j]
                  << "]: its width overflows (at most " << std::numeric_limits<double>::max() << ")";
                fail(s.str());
            }
        }
    }

    FunctionProblem::FunctionProblem(std::vector<double> lower, std::vector<double> upper, Function f, std::string name)
      : lower_(std::move(lower)), upper_(std::move(upper)), f_(std::move(f)), name_(std::move(name))
    {
        if (!f_)
            throw std::invalid_argument("FunctionProblem '" + name_ + "': no function given");
    }

    FunctionProblem::FunctionProblem(std::size_t dim, double lo, double hi, Function f, std::string name)
      : FunctionProblem(std::vector<double>(dim, lo), std::vector<double>(dim, hi), std::move(f), std::move(name))
    {
    }
}  // namespace ompl_mcoa::optim
