#include "ompl_mcoa/optim/algorithms/HLOA.h"

#include <cmath>

namespace ompl_mcoa::optim
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;

        /// The paper's colour palette for crypsis (30 distinct values).
        constexpr double kPalette[30] = {0.0,          0.00015992,  0.001571596, 0.001945436, 0.002349794, 0.00353364,
                                         0.0038906191, 0.003906191, 0.199218762, 0.19999693,  0.247058824, 0.39999392,
                                         0.401556397,  0.401559436, 0.498039216, 0.498046845, 0.499992341, 0.49999997,
                                         0.601556397,  0.8,         0.900000447, 0.996093809, 0.996109009, 0.996872008,
                                         0.998039245,  0.998046875, 0.998431444, 0.999984801, 0.999992371, 1.0};

        /// (-1)^getBinary of the reference: +1 or -1 with probability 1/2.
        double randomSign(Rng &rng)
        {
            return rng.uniform() < 0.5 ? 1.0 : -1.0;
        }
    }  // namespace

    HLOA::HLOA() : Algorithm("HLOA", "Horned Lizard Optimization Algorithm (Peraza-Vazquez et al. 2024)")
    {
        declare().add("delta", "crypsis step Delta (decreases linearly to 0)", delta_, 0.0, 100.0);
        declare().add("initial_velocity", "blood-shooting initial velocity v0", v0_, 0.0, 100.0);
        declare().add("gravity", "blood-shooting gravity g", gravity_, 0.0, 100.0);
        declare().add("melanophore_threshold", "alpha-melanophore index at or below which a lizard is replaced",
                      threshold_, 0.0, 1.0);
        declare().add("crypsis_probability", "probability of the crypsis move", crypsis_, 0.0, 1.0);
    }

    void HLOA::reset()
    {
        best_.clear();
        alpha_.clear();
    }

    void HLOA::refreshMelanophore()
    {
        worst_ = worstIndex(pop_);
        const double fmax = pop_.f[worst_];
        alpha_.resize(pop_.size());
        for (std::size_t i = 0; i < pop_.size(); ++i)
            alpha_[i] = (fmax - pop_.f[i]) / (fmax - bestF_);  // NaN when all equal: never <= threshold
    }

    void HLOA::initialise(Context &ctx)
    {
        Algorithm::initialise(ctx);
        const std::size_t b = pop_.bestIndex();
        best_.assign(pop_.row(b), pop_.row(b) + ctx.dim);
        bestF_ = pop_.f[b];
        refreshMelanophore();
    }

    void HLOA::mimicry(Context &ctx, double *out) const
    {
        const auto r = ctx.rng.subset(pop_.size(), 4);
        const auto c = ctx.rng.subset(30, 2);
        const double c1 = kPalette[c[0]], c2 = kPalette[c[1]];
        const double sign = randomSign(ctx.rng);
        const double step = delta_ - delta_ * static_cast<double>(ctx.t) / static_cast<double>(ctx.T);
        const double *x1 = pop_.row(r[0]), *x2 = pop_.row(r[1]), *x3 = pop_.row(r[2]), *x4 = pop_.row(r[3]);
        for (std::size_t j = 0; j < ctx.dim; ++j)
            out[j] = best_[j] +
                     step * (c1 * (std::sin(x1[j]) - std::cos(x2[j])) - sign * c2 * std::cos(x3[j]) - std::sin(x4[j]));
    }

    void HLOA::darkenWorst(Context &ctx)
    {
        const double dark1 = 0.4046661 * ctx.rng.uniform(), dark2 = 0.4046661 * ctx.rng.uniform();
        const double light1 = 0.5440510 + (1.0 - 0.5440510) * ctx.rng.uniform();
        const double light2 = 0.5440510 + (1.0 - 0.5440510) * ctx.rng.uniform();
        const auto r = ctx.rng.subset(pop_.size(), 4);
        const bool lighten = ctx.rng.uniform() >= 0.5;
        const double sign = randomSign(ctx.rng);
        const double l1 = lighten ? light1 : dark1, l2 = lighten ? light2 : dark2;
        const double *x1 = pop_.row(r[0]), *x2 = pop_.row(r[1]), *x3 = pop_.row(r[2]), *x4 = pop_.row(r[3]);
        v_.resize(ctx.dim);
        for (std::size_t j = 0; j < ctx.dim; ++j)
            v_[j] = best_[j] + l1 * std::sin((x1[j] - x2[j]) / 2.0) - sign * l2 * std::sin((x3[j] - x4[j]) / 2.0);
        clamp(v_.data(), ctx.lower, ctx.upper);
        std::copy(v_.begin(), v_.end(), pop_.row(worst_));  // fitness stays stale, as in the reference
    }

    void HLOA::replaceAgent(Context &ctx, double *out) const
    {
        const auto r = ctx.rng.subset(pop_.size(), 2);
        const double sign = randomSign(ctx.rng);
        const double *x1 = pop_.row(r[0]), *x2 = pop_.row(r[1]);
        for (std::size_t j = 0; j < ctx.dim; ++j)
            out[j] = best_[j] + (x1[j] - sign * x2[j]) / 2.0;
    }

    void HLOA::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        const double s = static_cast<double>(ctx.t) / static_cast<double>(ctx.T);
        const double angle = kPi / 2.0, eps = 1e-6;
        std::vector<double> v(d);
        for (std::size_t r = 0; r < n; ++r)
        {
            const double *x = pop_.row(r);
            if (crypsis_ > ctx.rng.uniform())
                mimicry(ctx, v.data());
            else if (ctx.t % 2 == 1)
            {
                const double kb = v0_ * std::cos(angle * s) + eps;
                const double kx = v0_ * std::sin(angle - angle * s) - gravity_ + eps;
                for (std::size_t j = 0; j < d; ++j)
                    v[j] = kb * best_[j] + kx * x[j];
            }
            else
            {
                const double e = cauchy(ctx.rng);
                const double walk = -1.0 + 2.0 * ctx.rng.uniform();
                for (std::size_t j = 0; j < d; ++j)
                    v[j] = best_[j] + walk * (0.5 - e) * x[j];
            }
            darkenWorst(ctx);
            if (alpha_[r] <= threshold_)
                replaceAgent(ctx, v.data());
            clamp(v.data(), ctx.lower, ctx.upper);
            const double f = ctx.eval.evaluate(v.data());
            if (f <= pop_.f[r])
                pop_.setRow(r, v.data(), f);
            if (f <= bestF_)
            {
                best_ = v;
                bestF_ = f;
            }
        }
        refreshMelanophore();
    }
}  // namespace ompl_mcoa::optim
