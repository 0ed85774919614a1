#include "ompl_mcoa/optim/SubBox.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_mcoa::optim
{
    SubBox::SubBox(const Problem &base)
      : base_(base)
      , origin_(base.dimension(), 0.0)
      , boxLower_(base.lowerBounds())
      , boxUpper_(base.upperBounds())
      , lower_(base.lowerBounds())
      , upper_(base.upperBounds())
    {
    }

    void SubBox::set(const std::vector<double> &origin, const std::vector<double> &lower,
                     const std::vector<double> &upper)
    {
        const std::size_t n = base_.dimension();
        if (origin.size() != n || lower.size() != n || upper.size() != n)
            throw std::invalid_argument("SubBox::set: " + std::to_string(n) + " values expected");
        const auto &bl = base_.lowerBounds();
        const auto &bu = base_.upperBounds();
        std::vector<double> lo(n), hi(n);
        for (std::size_t j = 0; j < n; ++j)
        {
            lo[j] = std::max(lower[j], bl[j]);
            hi[j] = std::min(upper[j], bu[j]);
            if (!(lo[j] <= hi[j]) || !std::isfinite(origin[j]))
                throw std::invalid_argument("SubBox::set: empty box or non-finite origin in value " +
                                            std::to_string(j));
        }
        origin_ = origin;
        for (std::size_t j = 0; j < n; ++j)
        {
            lower_[j] = lo[j] - origin_[j];
            upper_[j] = hi[j] - origin_[j];
        }
        boxLower_ = std::move(lo);
        boxUpper_ = std::move(hi);
    }

    void SubBox::setOrigin(const std::vector<double> &origin)
    {
        set(origin, base_.lowerBounds(), base_.upperBounds());
    }

    std::vector<double> SubBox::toBase(const double *y) const
    {
        std::vector<double> x(y, y + origin_.size());
        for (std::size_t j = 0; j < x.size(); ++j)
            x[j] += origin_[j];
        return x;
    }

    std::vector<double> SubBox::fromBase(const std::vector<double> &x) const
    {
        std::vector<double> y(x);
        for (std::size_t j = 0; j < y.size() && j < origin_.size(); ++j)
            y[j] -= origin_[j];
        return y;
    }

    double SubBox::fitness(const double *y) const
    {
        const std::vector<double> x = toBase(y);
        return base_.fitness(x.data());
    }

    void SubBox::batchFitness(const double *Y, std::size_t n, double *out) const
    {
        const std::size_t d = origin_.size();
        std::vector<double> X(Y, Y + n * d);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < d; ++j)
                X[i * d + j] += origin_[j];
        base_.batchFitness(X.data(), n, out);
    }
}  // namespace ompl_mcoa::optim
