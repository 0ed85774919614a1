#include "ompl_mcoa/optim/algorithms/GWO.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_mcoa::optim
{
    GWO::GWO() : Algorithm("GWO", "Grey Wolf Optimizer, standard (Mirjalili et al. 2014)")
    {
    }

    void GWO::reset()
    {
        leaders_.clear();
        std::fill(std::begin(leaderF_), std::end(leaderF_), std::numeric_limits<double>::infinity());
    }

    void GWO::offer(const double *x, double f)
    {
        const std::size_t d = pop_.dim;
        for (std::size_t k = 0; k < 3; ++k)
        {
            if (!(f < leaderF_[k]))
                continue;
            // Shift the worse leaders down one place, then insert at k.
            for (std::size_t m = 2; m > k; --m)
            {
                leaderF_[m] = leaderF_[m - 1];
                std::copy_n(leaders_.data() + (m - 1) * d, d, leaders_.data() + m * d);
            }
            leaderF_[k] = f;
            std::copy_n(x, d, leaders_.data() + k * d);
            return;
        }
    }

    void GWO::initialise(Context &ctx)
    {
        Algorithm::initialise(ctx);
        // Seed the archive with the three best initial wolves (they exist: N >= 3), so that
        // ties and +inf values still give three real points.
        const auto order = rankByFitness(pop_.f);
        leaders_.resize(3 * ctx.dim);
        for (std::size_t k = 0; k < 3; ++k)
        {
            pop_.copyRow(order[k], leaders_.data() + k * ctx.dim);
            leaderF_[k] = pop_.f[order[k]];
        }
    }

    void GWO::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        const double a = 2.0 - 2.0 * static_cast<double>(ctx.t - 1) / static_cast<double>(ctx.T);
        xnew_.resize(n * d);
        fnew_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const double *x = pop_.row(i);
            double *out = xnew_.data() + i * d;
            for (std::size_t j = 0; j < d; ++j)
            {
                double sum = 0.0;
                for (std::size_t k = 0; k < 3; ++k)
                {
                    const double A = 2.0 * a * ctx.rng.uniform() - a;
                    const double C = 2.0 * ctx.rng.uniform();
                    const double L = leaders_[k * d + j];
                    sum += L - A * std::fabs(C * L - x[j]);
                }
                out[j] = sum / 3.0;
            }
            clamp(out, ctx.lower, ctx.upper);
        }
        ctx.eval.evaluate(xnew_.data(), n, fnew_.data());
        for (std::size_t i = 0; i < n; ++i)
        {
            pop_.setRow(i, xnew_.data() + i * d, fnew_[i]);
            offer(pop_.row(i), fnew_[i]);
        }
    }
}  // namespace ompl_mcoa::optim
