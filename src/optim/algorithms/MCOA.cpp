#include "ompl_mcoa/optim/algorithms/MCOA.h"

#include <algorithm>
#include <cmath>

namespace ompl_mcoa::optim
{
    MCOA::MCOA() : COA("MCOA", "Multi-strategy enhanced Crayfish Optimization (Wang et al. 2025)")
    {
        declare().addChoice(
            "opposition", "opposition learning step", {"every", "init", "off"},
            [this](std::size_t i) { opposition_ = static_cast<Opposition>(i); },
            [this] { return static_cast<std::size_t>(opposition_); });
        declare().add("centroid", "stochastic centroid-guided exploration (off: COA's move toward Xshade)", centroid_);
        declare().add("competition", "adaptive competition (off: COA's competition rule)", competition_);
        declare().add("opposition_updates_best", "let opposition improvements update XG (the reference code does not)",
                      oppositionUpdatesBest_);
    }

    void MCOA::initialise(Context &ctx)
    {
        COA::initialise(ctx);
        if (opposition_ == Opposition::InitOnly)
        {
            oppose(ctx, 1.0);
            // At initialisation the opposite points are part of the initial population, so XG
            // and XL take them into account.
            const std::size_t b = pop_.bestIndex();
            xg_.assign(pop_.row(b), pop_.row(b) + ctx.dim);
            fg_ = pop_.f[b];
            xl_ = xg_;
        }
    }

    void MCOA::oppose(Context &ctx, double probability)
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        oppRows_.clear();
        opp_.resize(n * d);
        // Draw every random number first, in the reference's order (selection, then K), then
        // evaluate the selected points as one batch.
        for (std::size_t i = 0; i < n; ++i)
        {
            if (probability < 1.0 && !(ctx.rng.uniform() < probability))
                continue;
            const double *x = pop_.row(i);
            const double a = *std::max_element(x, x + d);
            const double b = *std::min_element(x, x + d);
            double *o = opp_.data() + oppRows_.size() * d;
            ctx.rng.uniform(o, d);
            for (std::size_t j = 0; j < d; ++j)
                o[j] = o[j] * (a + b) - x[j];
            clamp(o, ctx.lower, ctx.upper);
            oppRows_.push_back(i);
        }
        oppF_.resize(oppRows_.size());
        ctx.eval.evaluate(opp_.data(), oppRows_.size(), oppF_.data());
        for (std::size_t k = 0; k < oppRows_.size(); ++k)
            if (greedyReplace(pop_, oppRows_[k], opp_.data() + k * d, oppF_[k]) && oppositionUpdatesBest_)
                updateBest(oppRows_[k]);
    }

    void MCOA::beforeIteration(Context &ctx)
    {
        if (opposition_ == Opposition::EveryIteration)
            oppose(ctx, 0.5);
    }

    void MCOA::prepareExploration(Context &ctx)
    {
        if (!centroid_)
            return;
        const std::size_t n = pop_.size(), d = ctx.dim;
        elite_.resize(6 * d);
        std::copy(xg_.begin(), xg_.end(), elite_.begin());
        std::copy(xl_.begin(), xl_.end(), elite_.begin() + d);
        std::copy(shade_.begin(), shade_.end(), elite_.begin() + 2 * d);
        centroid(pop_, elite_.data() + 3 * d);
        const std::size_t q = ctx.rng.integer(std::min<std::size_t>(10, n), n);
        centroid(pop_, ctx.rng.subset(n, q), elite_.data() + 4 * d);
        const std::size_t p = std::min(ctx.rng.integer(2, 5), n);
        centroid(pop_, ctx.rng.subset(n, p), elite_.data() + 5 * d);
    }

    void MCOA::explore(Context &ctx, std::size_t i, double C, double *out)
    {
        if (!centroid_)
            return COA::explore(ctx, i, C, out);
        const double *e = elite_.data() + ctx.rng.index(6) * ctx.dim;
        const double *x = pop_.row(i);
        ctx.rng.uniform(out, ctx.dim);
        for (std::size_t j = 0; j < ctx.dim; ++j)
            out[j] = x[j] + C * out[j] * (e[j] - x[j]);
    }

    void MCOA::compete(Context &ctx, std::size_t i, double *out)
    {
        if (!competition_)
            return COA::compete(ctx, i, out);
        const double t = static_cast<double>(ctx.t), T = static_cast<double>(ctx.T);
        const double cc = std::pow(1.0 - t / T, 2.0 * t / T);
        const std::size_t n = pop_.size();
        const double *x = pop_.row(i);
        for (std::size_t j = 0; j < ctx.dim; ++j)
        {
            const std::size_t z = ctx.rng.index(n);
            out[j] = shade_[j] + cc * (x[j] - pop_.row(z)[j]) * ctx.rng.normal();
        }
    }
}  // namespace ompl_mcoa::optim
