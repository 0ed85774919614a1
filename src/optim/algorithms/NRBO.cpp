#include "ompl_mcoa/optim/algorithms/NRBO.h"

#include <cmath>

namespace ompl_mcoa::optim
{
    NRBO::NRBO() : Algorithm("NRBO", "Newton-Raphson-Based Optimizer (Sowmya et al. 2024)")
    {
        declare().add("deciding_factor", "probability DF of the trap avoidance operator", df_, 0.0, 1.0);
        declare().add("track_worst",
                      "use the worst current individual as Xw (the reference keeps the worst initial one)",
                      trackWorst_);
    }

    void NRBO::reset()
    {
        best_.clear();
        worst_.clear();
    }

    void NRBO::initialise(Context &ctx)
    {
        Algorithm::initialise(ctx);
        const auto order = rankByFitness(pop_.f);
        best_.assign(pop_.row(order.front()), pop_.row(order.front()) + ctx.dim);
        bestF_ = pop_.f[order.front()];
        worst_.assign(pop_.row(order.back()), pop_.row(order.back()) + ctx.dim);
        worstF_ = pop_.f[order.back()];
    }

    void NRBO::searchRule(Context &ctx, const double *x)
    {
        const std::size_t d = ctx.dim;
        delx_.resize(d);
        nrsr_.resize(d);
        xa_.resize(d);
        for (std::size_t j = 0; j < d; ++j)
            delx_[j] = ctx.rng.uniform() * std::fabs(best_[j] - x[j]);
        const double n1 = ctx.rng.normal();
        double m = 0.0;
        for (std::size_t j = 0; j < d; ++j)
        {
            nrsr_[j] = n1 * (best_[j] - worst_[j]) * delx_[j] / (2.0 * (best_[j] + worst_[j] - 2.0 * x[j]));
            xa_[j] = x[j] - nrsr_[j] + rho_[j];
            m += xa_[j] + x[j];
        }
        m /= static_cast<double>(d);
        const double r1 = ctx.rng.uniform(), r2 = ctx.rng.uniform();
        const double n2 = ctx.rng.normal();
        for (std::size_t j = 0; j < d; ++j)
        {
            const double yp = r1 * (m + r1 * delx_[j]);
            const double yq = r2 * (m - r2 * delx_[j]);
            nrsr_[j] = n2 * (yp - yq) * delx_[j] / (2.0 * (yp + yq - 2.0 * x[j]));
        }
    }

    void NRBO::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        const double delta = std::pow(1.0 - 2.0 * static_cast<double>(ctx.t) / static_cast<double>(ctx.T), 5.0);
        if (trackWorst_)
        {
            const std::size_t w = worstIndex(pop_);
            worst_.assign(pop_.row(w), pop_.row(w) + d);
            worstF_ = pop_.f[w];
        }
        rho_.resize(d);
        x1_.resize(d);
        x2_.resize(d);
        xnew_.resize(d);
        mean_.resize(d);
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto pair = ctx.rng.subset(n, 2);
            const double *x = pop_.row(i), *xa1 = pop_.row(pair[0]), *xa2 = pop_.row(pair[1]);
            const double ra = ctx.rng.uniform(), rb = ctx.rng.uniform();
            for (std::size_t j = 0; j < d; ++j)
                rho_[j] = ra * (best_[j] - x[j]) + rb * (xa1[j] - xa2[j]);
            searchRule(ctx, x);
            for (std::size_t j = 0; j < d; ++j)
            {
                x1_[j] = x[j] - nrsr_[j] + rho_[j];
                x2_[j] = best_[j] - nrsr_[j] + rho_[j];
            }
            for (std::size_t j = 0; j < d; ++j)
            {
                const double x3 = x[j] - delta * (x2_[j] - x1_[j]);
                const double a = ctx.rng.uniform(), b = ctx.rng.uniform();
                xnew_[j] = a * (a * x1_[j] + (1.0 - b) * x2_[j]) + (1.0 - b) * x3;
            }
            if (ctx.rng.uniform() < df_)
            {
                const double theta1 = -1.0 + 2.0 * ctx.rng.uniform();
                const double theta2 = -0.5 + ctx.rng.uniform();
                const bool beta = ctx.rng.uniform() < 0.5;
                const double ru1 = ctx.rng.uniform(), ru2 = ctx.rng.uniform();  // drawn whatever beta is
                const double u1 = beta ? 3.0 * ru1 : 1.0, u2 = beta ? ru2 : 1.0;
                centroid(pop_, mean_.data());
                const bool fromUpdate = u1 < 0.5;
                for (std::size_t j = 0; j < d; ++j)
                    xnew_[j] = (fromUpdate ? xnew_[j] : best_[j]) + theta1 * (u1 * best_[j] - u2 * x[j]) +
                               theta2 * delta * (u1 * mean_[j] - u2 * x[j]);
            }
            clamp(xnew_.data(), ctx.lower, ctx.upper);
            const double f = ctx.eval.evaluate(xnew_.data());
            if (greedyReplace(pop_, i, xnew_.data(), f) && f < bestF_)
            {
                bestF_ = f;
                best_ = xnew_;
            }
            if (pop_.f[i] > worstF_)
            {
                worstF_ = pop_.f[i];
                worst_.assign(pop_.row(i), pop_.row(i) + d);
            }
        }
    }
}  // namespace ompl_mcoa::optim
