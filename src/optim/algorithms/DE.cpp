#include "ompl_mcoa/optim/algorithms/DE.h"

namespace ompl_mcoa::optim
{
    DE::DE() : Algorithm("DE", "Differential Evolution DE/rand/1/bin (Storn & Price 1997)")
    {
        declare().add("F", "differential weight (mutation scale)", F_, 0.0, 2.0);
        declare().add("CR", "crossover probability", CR_, 0.0, 1.0);
    }

    void DE::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        trial_.resize(n * d);
        ftrial_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            // Three distinct indices from the N-1 others: draw from [0, N-1) and skip i.
            auto r = ctx.rng.subset(n - 1, 3);
            for (auto &k : r)
                if (k >= i)
                    ++k;
            const double *a = pop_.row(r[0]), *b = pop_.row(r[1]), *c = pop_.row(r[2]);
            const double *x = pop_.row(i);
            double *u = trial_.data() + i * d;
            const std::size_t jrand = ctx.rng.index(d);
            for (std::size_t j = 0; j < d; ++j)
                u[j] = (ctx.rng.uniform() < CR_ || j == jrand) ? a[j] + F_ * (b[j] - c[j]) : x[j];
            clamp(u, ctx.lower, ctx.upper);
        }
        ctx.eval.evaluate(trial_.data(), n, ftrial_.data());
        for (std::size_t i = 0; i < n; ++i)
            greedyReplace(pop_, i, trial_.data() + i * d, ftrial_[i]);
    }
}  // namespace ompl_mcoa::optim
