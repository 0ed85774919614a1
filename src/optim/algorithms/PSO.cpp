#include "ompl_mcoa/optim/algorithms/PSO.h"

#include <algorithm>

namespace ompl_mcoa::optim
{
    PSO::PSO() : Algorithm("PSO", "Particle Swarm Optimization, inertia weight 0.9 -> 0.4 (Shi & Eberhart 1998)")
    {
        declare().add("w_max", "inertia weight at the first iteration", wMax_, 0.0, 2.0);
        declare().add("w_min", "inertia weight at the last iteration", wMin_, 0.0, 2.0);
        declare().add("c1", "cognitive coefficient (pull toward the particle's best)", c1_, 0.0, 4.0);
        declare().add("c2", "social coefficient (pull toward the swarm's best)", c2_, 0.0, 4.0);
        declare().add("vmax_fraction", "velocity limit as a fraction of each coordinate's range", vmaxFraction_, 1e-6,
                      1.0);
    }

    void PSO::initialise(Context &ctx)
    {
        Algorithm::initialise(ctx);  // pop_ holds the personal bests
        v_.assign(pop_.x.size(), 0.0);
        x_ = pop_.x;
        f_ = pop_.f;
        g_ = pop_.bestIndex();
    }

    void PSO::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        const double s = ctx.T > 1 ? static_cast<double>(ctx.t - 1) / static_cast<double>(ctx.T - 1) : 0.0;
        const double w = wMax_ - (wMax_ - wMin_) * s;
        const double *G = pop_.row(g_);
        for (std::size_t i = 0; i < n; ++i)
        {
            double *x = x_.data() + i * d, *v = v_.data() + i * d;
            const double *P = pop_.row(i);
            for (std::size_t j = 0; j < d; ++j)
            {
                const double vmax = vmaxFraction_ * (ctx.upper[j] - ctx.lower[j]);
                const double r1 = ctx.rng.uniform(), r2 = ctx.rng.uniform();
                const double vj = w * v[j] + c1_ * r1 * (P[j] - x[j]) + c2_ * r2 * (G[j] - x[j]);
                v[j] = std::max(-vmax, std::min(vmax, vj));
                x[j] += v[j];
            }
            clamp(x, ctx.lower, ctx.upper);
        }
        ctx.eval.evaluate(x_.data(), n, f_.data());
        for (std::size_t i = 0; i < n; ++i)
            greedyReplace(pop_, i, x_.data() + i * d, f_[i]);
        g_ = pop_.bestIndex();
    }
}  // namespace ompl_mcoa::optim
