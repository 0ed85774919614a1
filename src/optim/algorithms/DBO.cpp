#include "ompl_mcoa/optim/algorithms/DBO.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ompl_mcoa::optim
{
    DBO::DBO() : Algorithm("DBO", "Dung Beetle Optimizer (Xue & Shen 2023)")
    {
        declare().add("producer_fraction", "share of ball-rolling beetles (P_percent)", producerFraction_, 0.0, 1.0);
        declare().add("brood_fraction", "share of brood balls", broodFraction_, 0.0, 1.0);
        declare().add("small_fraction", "share of small beetles (the rest are thieves)", smallFraction_, 0.0, 1.0);
        declare().add("k", "deflection coefficient k of the rolling rule", k_, 0.0, 1.0);
        declare().add("b", "light-intensity coefficient b of the rolling rule", b_, 0.0, 1.0);
        declare().add("s", "thief step constant S", s_, 0.0, 10.0);
        declare().add("deviation_probability", "probability of alpha = -1 (natural deviation) when rolling", deviation_,
                      0.0, 1.0);
        declare().add("ordered_regions",
                      "order the ends of the regions X*(1-R), X*(1+R) (the paper's and reference's literal "
                      "formulas invert them for a negative coordinate)",
                      ordered_);
        declare().add("dance_probability", "probability per iteration that rollers dance (obstacle)", dance_, 0.0, 1.0);
    }

    void DBO::reset()
    {
        prev_.clear();
        best_.clear();
    }

    void DBO::initialise(Context &ctx)
    {
        Algorithm::initialise(ctx);
        cand_ = pop_;
        prev_ = pop_.x;
        const std::size_t b = pop_.bestIndex();
        best_.assign(pop_.row(b), pop_.row(b) + ctx.dim);
        bestF_ = pop_.f[b];
    }

    void DBO::shrinkRegion(const Context &ctx, const double *c, double R, bool ordered, std::vector<double> &lo,
                           std::vector<double> &hi)
    {
        lo.resize(ctx.dim);
        hi.resize(ctx.dim);
        for (std::size_t j = 0; j < ctx.dim; ++j)
        {
            double a = c[j] * (1.0 - R), b = c[j] * (1.0 + R);
            if (ordered && b < a)
                std::swap(a, b);
            lo[j] = std::max(ctx.lower[j], std::min(ctx.upper[j], a));
            hi[j] = std::max(ctx.lower[j], std::min(ctx.upper[j], b));
        }
    }

    void DBO::rollBalls(Context &ctx, std::size_t n1)
    {
        constexpr double kPi = 3.14159265358979323846;
        const std::size_t d = ctx.dim;
        const double *worse = cand_.row(worstIndex(cand_));
        std::vector<double> worst(worse, worse + d);
        const bool dance = ctx.rng.uniform() >= 1.0 - dance_;
        for (std::size_t i = 0; i < n1; ++i)
        {
            const double *p = pop_.row(i), *q = prev_.data() + i * d;
            double *x = cand_.row(i);
            if (!dance)
            {
                const double a = ctx.rng.uniform() > deviation_ ? 1.0 : -1.0;
                for (std::size_t j = 0; j < d; ++j)
                    x[j] = p[j] + b_ * std::fabs(p[j] - worst[j]) + a * k_ * q[j];
            }
            else
            {
                const std::size_t deg = ctx.rng.integer(1, 180);
                const double slope = (deg == 90 || deg == 180) ? 0.0 : std::tan(static_cast<double>(deg) * kPi / 180.0);
                for (std::size_t j = 0; j < d; ++j)
                    x[j] = p[j] + slope * std::fabs(p[j] - q[j]);
            }
            clamp(x, ctx.lower, ctx.upper);
        }
    }

    void DBO::moveOther(Context &ctx, std::size_t i, std::size_t n2, std::size_t n3)
    {
        const std::size_t d = ctx.dim;
        const double *p = pop_.row(i);
        double *x = cand_.row(i);
        if (i < n2)  // brood balls
        {
            for (std::size_t j = 0; j < d; ++j)
            {
                const double b1 = ctx.rng.uniform();
                x[j] = star_[j] + b1 * (p[j] - lo1_[j]);
            }
            for (std::size_t j = 0; j < d; ++j)
                x[j] += ctx.rng.uniform() * (p[j] - hi1_[j]);
            // Into [Lb*, Ub*] as the reference's Bounds(): first up to Lb*, then down to Ub*
            // (when Lb* > Ub*, i.e. a negative coordinate of X*, this yields Ub*).
            for (std::size_t j = 0; j < d; ++j)
                x[j] = std::min(hi1_[j], std::max(lo1_[j], x[j]));
        }
        else if (i < n3)  // small beetles
        {
            const double c1 = ctx.rng.normal();
            for (std::size_t j = 0; j < d; ++j)
                x[j] = p[j] + c1 * (p[j] - lob_[j]) + ctx.rng.uniform() * (p[j] - hib_[j]);
            clamp(x, ctx.lower, ctx.upper);
        }
        else  // thieves
        {
            for (std::size_t j = 0; j < d; ++j)
                x[j] = best_[j] + s_ * ctx.rng.normal() * (std::fabs(p[j] - star_[j]) + std::fabs(p[j] - best_[j]));
            clamp(x, ctx.lower, ctx.upper);
        }
    }

    void DBO::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        const double N = static_cast<double>(n);
        auto cut = [&](double fraction) { return std::min(n, static_cast<std::size_t>(std::round(fraction * N))); };
        const std::size_t n1 = cut(producerFraction_);
        const std::size_t n2 = std::max(n1, cut(producerFraction_ + broodFraction_));
        const std::size_t n3 = std::max(n2, cut(producerFraction_ + broodFraction_ + smallFraction_));

        rollBalls(ctx, n1);
        ctx.eval.evaluate(cand_.row(0), n1, cand_.f.data());

        // X*: best latest position now; the regions around X* and Xb.
        const std::size_t s = cand_.bestIndex();
        star_.assign(cand_.row(s), cand_.row(s) + d);
        const double R = 1.0 - static_cast<double>(ctx.t) / static_cast<double>(ctx.T);
        shrinkRegion(ctx, star_.data(), R, ordered_, lo1_, hi1_);
        shrinkRegion(ctx, best_.data(), R, ordered_, lob_, hib_);

        for (std::size_t i = n1; i < n; ++i)
            moveOther(ctx, i, n2, n3);
        ctx.eval.evaluate(cand_.row(n1), n - n1, cand_.f.data() + n1);

        prev_ = pop_.x;
        for (std::size_t i = 0; i < n; ++i)
            if (greedyReplace(pop_, i, cand_.row(i), cand_.f[i]) && pop_.f[i] < bestF_)
            {
                bestF_ = pop_.f[i];
                best_.assign(pop_.row(i), pop_.row(i) + d);
            }
    }
}  // namespace ompl_mcoa::optim
