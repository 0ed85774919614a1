#include "ompl_mcoa/optim/algorithms/CPO.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numeric>

namespace ompl_mcoa::optim
{
    CPO::CPO() : Algorithm("CPO", "Crested Porcupine Optimizer (Abdel-Basset et al. 2024)")
    {
        declare().add("min_population_ratio", "N_min / N, the smallest population of a reduction cycle", minRatio_, 0.0,
                      1.0);
        declare().add("cycles", "number of population-reduction cycles over the schedule", cycles_, 1, 1000000);
        declare().add("alpha", "convergence rate of the fourth defence", alpha_, 0.0, 1.0);
        declare().add("tf", "trade-off between the third and fourth defences (probability of the third)", tf_, 0.0,
                      1.0);
        declare().add("reference_delta", "reproduce the reference code's delta = 0 (operator-precedence slip)",
                      referenceDelta_);
        declare().add("reference_shrink",
                      "reproduce the reference code's population-reduction formula (30 -> 28 instead of 30 -> 24)",
                      referenceShrink_);
    }

    std::size_t CPO::activeSize(std::size_t n, std::size_t t, std::size_t T) const
    {
        const double N = static_cast<double>(n);
        const double nmin = std::max(1.0, std::round(minRatio_ * N));
        const double cycle = static_cast<double>(T) / static_cast<double>(cycles_);
        double ratio;
        if (referenceShrink_)
        {
            if (t == 0)
                return n;
            ratio =
                std::fmod(static_cast<double>(t - 1), cycle) / static_cast<double>(T) / static_cast<double>(cycles_);
        }
        else
            ratio = std::fmod(static_cast<double>(t), cycle) / cycle;
        const double size = std::floor(nmin + (N - nmin) * (1.0 - ratio));
        return std::min(n, std::max<std::size_t>(1, static_cast<std::size_t>(size)));
    }

    void CPO::initialise(Context &ctx)
    {
        Algorithm::initialise(ctx);
        const std::size_t b = pop_.bestIndex();
        g_.assign(pop_.row(b), pop_.row(b) + ctx.dim);
        fg_ = pop_.f[b];
    }

    void CPO::move(Context &ctx, std::size_t i, std::size_t active, double t, double r2, double *out)
    {
        const std::size_t d = ctx.dim;
        const double *x = pop_.row(i);
        auto other = [&] { return pop_.row(ctx.rng.index(active)); };

        // U1 = rand(1, D) > rand: D draws, then the threshold.
        u1_.resize(d);
        for (auto &v : u1_)
            v = ctx.rng.uniform();
        const double threshold = ctx.rng.uniform();
        for (auto &v : u1_)
            v = v > threshold ? 1.0 : 0.0;

        const double e1 = ctx.rng.uniform(), e2 = ctx.rng.uniform();
        if (e1 < e2)
        {
            const double s1 = ctx.rng.uniform(), s2 = ctx.rng.uniform();
            const double *xr = other();
            if (s1 < s2)
            {
                // First defence.
                const double k = ctx.rng.normal(), c = ctx.rng.uniform();
                for (std::size_t j = 0; j < d; ++j)
                    out[j] = x[j] + k * std::fabs(2.0 * c * g_[j] - (x[j] + xr[j]) / 2.0);
            }
            else
            {
                // Second defence.
                const double *a = other(), *b = other();
                const double c = ctx.rng.uniform();
                for (std::size_t j = 0; j < d; ++j)
                {
                    const double y = (x[j] + xr[j]) / 2.0;
                    out[j] = u1_[j] * x[j] + (1.0 - u1_[j]) * (y + c * (a[j] - b[j]));
                }
            }
            return;
        }

        const double T = static_cast<double>(ctx.T);
        const double gamma = 2.0 * ctx.rng.uniform() * std::pow(1.0 - t / T, t / T);
        delta_.resize(d);
        for (auto &v : delta_)
        {
            const double u = ctx.rng.uniform();  // drawn in both modes (the reference draws it too)
            v = referenceDelta_ ? 0.0 : (u < 0.5 ? 1.0 : -1.0);
        }
        const double sRand = ctx.rng.uniform();
        const double sumF = std::accumulate(pop_.f.begin(), pop_.f.end(), 0.0);
        const double odour = std::exp(pop_.f[i] / (sumF + DBL_EPSILON));
        if (ctx.rng.uniform() < tf_)
        {
            // Third defence.
            const double *a = other(), *b = other(), *c = other();
            for (std::size_t j = 0; j < d; ++j)
            {
                const double s = sRand * delta_[j] * gamma * odour;
                out[j] = (1.0 - u1_[j]) * x[j] + u1_[j] * (a[j] + odour * (b[j] - c[j]) - s);
            }
        }
        else
        {
            // Fourth defence.
            const double *xr = other();
            const double k = alpha_ * (1.0 - r2) + r2;
            for (std::size_t j = 0; j < d; ++j)
            {
                const double F = ctx.rng.uniform() * (odour * (xr[j] - x[j]));
                const double s = sRand * delta_[j] * gamma * F;
                out[j] = g_[j] + k * (delta_[j] * g_[j] - x[j]) - s;
            }
        }
    }

    void CPO::iterate(Context &ctx)
    {
        const std::size_t t = ctx.t - 1;  // the reference's 0-based t
        const std::size_t active = activeSize(pop_.size(), t, ctx.T);
        const double r2 = ctx.rng.uniform();
        xnew_.resize(ctx.dim);
        for (std::size_t i = 0; i < active; ++i)
        {
            move(ctx, i, active, static_cast<double>(t), r2, xnew_.data());
            resampleOutOfBounds(xnew_.data(), ctx.lower, ctx.upper, ctx.rng);
            const double f = ctx.eval.evaluate(xnew_.data());
            if (!(pop_.f[i] < f))  // kept when not worse (the reference reverts only when worse)
            {
                pop_.setRow(i, xnew_.data(), f);
                if (f <= fg_)
                {
                    fg_ = f;
                    g_ = xnew_;
                }
            }
        }
    }
}  // namespace ompl_mcoa::optim
