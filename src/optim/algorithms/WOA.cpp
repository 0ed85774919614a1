#include "ompl_mcoa/optim/algorithms/WOA.h"

#include <cmath>
#include <limits>

namespace ompl_mcoa::optim
{
    WOA::WOA() : Algorithm("WOA", "Whale Optimization Algorithm (Mirjalili & Lewis 2016)")
    {
        declare().add("b", "shape constant b of the logarithmic spiral", b_, 0.0, 10.0);
        declare().add("spiral_probability", "probability of the bubble-net spiral move (p >= 0.5)", spiral_, 0.0, 1.0);
    }

    void WOA::reset()
    {
        leader_.clear();
    }

    void WOA::initialise(Context &ctx)
    {
        Algorithm::initialise(ctx);
        const std::size_t b = pop_.bestIndex();
        leader_.assign(pop_.row(b), pop_.row(b) + ctx.dim);
        leaderF_ = pop_.f[b];
    }

    void WOA::updateLeader(std::size_t i)
    {
        if (pop_.f[i] < leaderF_)
        {
            leaderF_ = pop_.f[i];
            leader_.assign(pop_.row(i), pop_.row(i) + pop_.dim);
        }
    }

    void WOA::iterate(Context &ctx)
    {
        constexpr double kPi = 3.14159265358979323846;
        const std::size_t n = pop_.size(), d = ctx.dim;
        const double s = static_cast<double>(ctx.t - 1) / static_cast<double>(ctx.T);
        const double a = 2.0 - 2.0 * s;
        const double a2 = -1.0 - s;
        for (std::size_t i = 0; i < n; ++i)
        {
            const double A = 2.0 * a * ctx.rng.uniform() - a;
            const double C = 2.0 * ctx.rng.uniform();
            const double l = (a2 - 1.0) * ctx.rng.uniform() + 1.0;
            const double p = ctx.rng.uniform();
            double *x = pop_.row(i);
            for (std::size_t j = 0; j < d; ++j)
            {
                if (p < 1.0 - spiral_)
                {
                    const double target = std::fabs(A) >= 1.0 ? pop_.row(ctx.rng.index(n))[j] : leader_[j];
                    x[j] = target - A * std::fabs(C * target - x[j]);
                }
                else
                    x[j] = std::fabs(leader_[j] - x[j]) * std::exp(b_ * l) * std::cos(2.0 * kPi * l) + leader_[j];
            }
            clamp(x, ctx.lower, ctx.upper);
            pop_.f[i] = std::numeric_limits<double>::infinity();  // not evaluated yet
        }
        ctx.eval.evaluate(pop_);
        for (std::size_t i = 0; i < n; ++i)
            updateLeader(i);
    }
}  // namespace ompl_mcoa::optim
