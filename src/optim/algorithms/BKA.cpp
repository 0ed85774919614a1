#include "ompl_mcoa/optim/algorithms/BKA.h"

#include <cmath>

namespace ompl_mcoa::optim
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;
    }  // namespace

    BKA::BKA() : Algorithm("BKA", "Black-winged Kite Algorithm (Wang et al. 2024)")
    {
        declare().add("p", "attack branch threshold: the first attack rule fires when p < r", p_, 0.0, 1.0);
        declare().add("r_once_per_run", "draw r once per run, as the reference code does", rOnce_);
    }

    void BKA::initialise(Context &ctx)
    {
        r_ = ctx.rng.uniform();  // drawn in both modes, before the population (as the reference)
        Algorithm::initialise(ctx);
    }

    void BKA::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        const std::size_t l = pop_.bestIndex();
        leader_.assign(pop_.row(l), pop_.row(l) + d);
        const double tau = static_cast<double>(ctx.t) / static_cast<double>(ctx.T);
        const double step = 0.05 * std::exp(-2.0 * tau * tau);
        y_.resize(d);
        for (std::size_t i = 0; i < n; ++i)
        {
            const double *x = pop_.row(i);

            // Attack.
            const double r = rOnce_ ? r_ : ctx.rng.uniform();
            if (p_ < r)
                for (std::size_t j = 0; j < d; ++j)
                    y_[j] = x[j] + step * (1.0 + std::sin(r)) * x[j];
            else
                for (std::size_t j = 0; j < d; ++j)
                    y_[j] = x[j] * (step * (2.0 * ctx.rng.uniform() - 1.0) + 1.0);
            clamp(y_.data(), ctx.lower, ctx.upper);
            greedyReplace(pop_, i, y_.data(), ctx.eval.evaluate(y_.data()));

            // Migration.
            const double m = 2.0 * std::sin((rOnce_ ? r_ : ctx.rng.uniform()) + kPi / 2.0);
            const std::size_t s = ctx.rng.index(n);
            const double c = cauchy(ctx.rng);
            if (pop_.f[i] < pop_.f[s])
                for (std::size_t j = 0; j < d; ++j)
                    y_[j] = x[j] + c * (x[j] - leader_[j]);
            else
                for (std::size_t j = 0; j < d; ++j)
                    y_[j] = x[j] + c * (leader_[j] - m * x[j]);
            clamp(y_.data(), ctx.lower, ctx.upper);
            greedyReplace(pop_, i, y_.data(), ctx.eval.evaluate(y_.data()));
        }
    }
}  // namespace ompl_mcoa::optim
