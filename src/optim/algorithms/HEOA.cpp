#include "ompl_mcoa/optim/algorithms/HEOA.h"

#include <algorithm>
#include <cmath>

namespace ompl_mcoa::optim
{
    HEOA::HEOA()
      : Algorithm(
            "HEOA",
            "Human Evolutionary Optimization Algorithm (Lian & Hui 2024); N^2 evaluations per iteration by default")
    {
        declare().add("warning", "warning value A of the leaders' rule", warning_, 0.0, 1.0);
        declare().add("leader_fraction", "share of leaders", leaders_, 0.0, 1.0);
        declare().add("explorer_fraction", "share of explorers", explorers_, 0.0, 1.0);
        declare().add("follower_fraction", "share of followers (the rest are losers)", followers_, 0.0, 1.0);
        declare().add("jump_divisor", "jump factor jf = |ub_1 - lb_1| / jump_divisor", jumpDivisor_, 1e-12, 1e12);
        declare().addChoice(
            "mode", "evaluations per iteration: reference = N rounds (N^2), generation = one round (N)",
            {"reference", "generation"}, [this](std::size_t i) { mode_ = static_cast<Mode>(i); },
            [this] { return static_cast<std::size_t>(mode_); });
    }

    void HEOA::reset()
    {
        g_.clear();
    }

    void HEOA::initialise(Context &ctx)
    {
        fillInitial(ctx);
        // Logistic map on the random rows: u uniform -> 4u(1 - u).
        for (std::size_t i = initialPointCount(); i < pop_.size(); ++i)
        {
            double *x = pop_.row(i);
            for (std::size_t j = 0; j < ctx.dim; ++j)
            {
                const double range = ctx.upper[j] - ctx.lower[j];
                const double u = range > 0.0 ? (x[j] - ctx.lower[j]) / range : 0.0;
                x[j] = ctx.lower[j] + range * 4.0 * u * (1.0 - u);
            }
            clamp(x, ctx.lower, ctx.upper);
        }
        ctx.eval.evaluate(pop_);
        sortByFitness(pop_);
        g_.assign(pop_.row(0), pop_.row(0) + ctx.dim);
        gF_ = pop_.f[0];
    }

    void HEOA::explore(Context &ctx, std::size_t j, double *out)
    {
        const std::size_t d = ctx.dim;
        const double s = static_cast<double>(ctx.t) / static_cast<double>(ctx.T);
        const double *x = pop_.row(j);
        double mean = 0.0;
        for (std::size_t k = 0; k < d; ++k)
            mean += x[k];
        mean /= static_cast<double>(d);
        const double jf = std::fabs(ctx.upper[0] - ctx.lower[0]) / jumpDivisor_;
        const double u = ctx.rng.uniform();
        const double jump = jf > 0.0 ? std::floor(u / jf) * jf : u;
        levy_.resize(d);
        levyFlight(ctx.rng, 1.5, levy_.data(), d);
        for (std::size_t k = 0; k < d; ++k)
            out[k] = g_[k] * (1.0 - s) + (mean - g_[k]) * jump + 0.2 * (1.0 - s) * (x[k] - g_[k]) * levy_[k];
    }

    void HEOA::develop(Context &ctx, std::size_t j, double R, double *out)
    {
        constexpr double kPi = 3.14159265358979323846;
        const std::size_t n = pop_.size(), d = ctx.dim;
        const double t = static_cast<double>(ctx.t), T = static_cast<double>(ctx.T);
        const double w = 0.2 * std::cos(kPi / 2.0 * (1.0 - t / T));
        auto count = [&](double fraction)
        { return static_cast<std::size_t>(std::round(fraction * static_cast<double>(n))); };
        const std::size_t b1 = std::min(n, count(leaders_));
        const std::size_t b2 = std::min(n, b1 + count(explorers_));
        const std::size_t b3 = std::min(n, b2 + count(followers_));
        const double *x = pop_.row(j);
        if (j < b1)
        {
            if (R < warning_)
            {
                const double z = ctx.rng.normal();
                const double factor = w * std::exp(-t * z / (ctx.rng.uniform() * T));
                for (std::size_t k = 0; k < d; ++k)
                    out[k] = factor * x[k];
            }
            else
            {
                const double z = ctx.rng.normal();
                for (std::size_t k = 0; k < d; ++k)
                    out[k] = w * x[k] + z;
            }
        }
        else if (j < b2)
        {
            const double z = ctx.rng.normal();
            const double jj = static_cast<double>(j + 1);
            const double *worst = pop_.row(n - 1);
            for (std::size_t k = 0; k < d; ++k)
                out[k] = z * std::exp((worst[k] - x[k]) / (jj * jj));
        }
        else if (j < b3)
        {
            const double *best = pop_.row(0);
            for (std::size_t k = 0; k < d; ++k)
                out[k] = x[k] + w * ctx.rng.uniform() * (best[k] - x[k]);
        }
        else
        {
            const double z = ctx.rng.normal();
            for (std::size_t k = 0; k < d; ++k)
                out[k] = g_[k] + (g_[k] - x[k]) * z;
        }
    }

    void HEOA::advance(Context &ctx)
    {
        for (std::size_t i = 0; i < next_.size(); ++i)
            clamp(next_.row(i), ctx.lower, ctx.upper);
        ctx.eval.evaluate(next_);
        for (std::size_t i = 0; i < next_.size(); ++i)
            if (next_.f[i] < gF_)
            {
                gF_ = next_.f[i];
                g_.assign(next_.row(i), next_.row(i) + ctx.dim);
            }
        pop_ = next_;
        sortByFitness(pop_);
    }

    void HEOA::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size();
        const bool exploring = 4 * ctx.t <= ctx.T;  // t <= T/4
        const double R = ctx.rng.uniform();
        const std::size_t rounds = mode_ == Mode::Reference ? n : 1;
        for (std::size_t round = 0; round < rounds; ++round)
        {
            next_ = pop_;
            if (exploring && mode_ == Mode::Reference)
                explore(ctx, round, next_.row(round));
            else
                for (std::size_t j = 0; j < n; ++j)
                {
                    if (exploring)
                        explore(ctx, j, next_.row(j));
                    else
                        develop(ctx, j, R, next_.row(j));
                }
            advance(ctx);
        }
    }
}  // namespace ompl_mcoa::optim
