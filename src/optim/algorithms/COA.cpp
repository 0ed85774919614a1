#include "ompl_mcoa/optim/algorithms/COA.h"

#include "ompl_mcoa/optim/Turns.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace ompl_mcoa::optim
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;

        double signSafeRatio(double fi, double ffood)
        {
            return 1.0 + (fi - ffood) / std::max(std::fabs(ffood), DBL_MIN);
        }
    }  // namespace

    double crayfishFoodRatio(double fi, double ffood, FoodRatio mode)
    {
        if (mode == FoodRatio::SignSafe)
            return ffood > 0.0 ? fi / ffood : signSafeRatio(fi, ffood);
        const bool signChange = (fi > 0.0 && ffood < 0.0) || (fi < 0.0 && ffood > 0.0);
        if (mode == FoodRatio::SignChange && signChange)
            return signSafeRatio(fi, ffood);
        return ffood != 0.0 ? fi / ffood : signSafeRatio(fi, ffood);
    }

    double crayfishIntake(double temp)
    {
        const double mu = 25.0, sigma = 3.0, c1 = 0.2;
        return c1 * (1.0 / (std::sqrt(2.0 * kPi) * sigma)) *
               std::exp(-(temp - mu) * (temp - mu) / (2.0 * sigma * sigma));
    }

    COA::COA() : COA("COA", "Crayfish Optimization Algorithm (Jia et al. 2023)")
    {
    }

    COA::COA(std::string name, std::string description) : Algorithm(std::move(name), std::move(description))
    {
        declare().addChoice(
            "food_ratio",
            "foraging ratio f_i / f(Xfood): reference (the reference code: sign-safe only at f(Xfood) = 0), "
            "sign_change (sign-safe also at a sign change) or sign_safe (sign-safe whenever f(Xfood) <= 0)",
            {"reference", "sign_change", "sign_safe"},
            [this](std::size_t i) { foodRatio_ = static_cast<FoodRatio>(i); },
            [this] { return static_cast<std::size_t>(foodRatio_); });
    }

    void COA::reset()
    {
        xg_.clear();
        xl_.clear();
    }

    void COA::initialise(Context &ctx)
    {
        Algorithm::initialise(ctx);
        const std::size_t b = pop_.bestIndex();
        xg_.assign(pop_.row(b), pop_.row(b) + ctx.dim);
        fg_ = pop_.f[b];
        xl_ = xg_;
    }

    void COA::updateBest(std::size_t i)
    {
        if (pop_.f[i] < fg_)
        {
            fg_ = pop_.f[i];
            std::copy_n(pop_.row(i), pop_.dim, xg_.begin());
        }
    }

    void COA::explore(Context &ctx, std::size_t i, double C, double *out)
    {
        const double *x = pop_.row(i);
        ctx.rng.uniform(out, ctx.dim);
        for (std::size_t j = 0; j < ctx.dim; ++j)
            out[j] = x[j] + C * out[j] * (shade_[j] - x[j]);
    }

    void COA::compete(Context &ctx, std::size_t i, double *out)
    {
        const std::size_t n = pop_.size();
        const double *x = pop_.row(i);
        for (std::size_t j = 0; j < ctx.dim; ++j)
        {
            // MATLAB: z = round(rand*(N-1)) + 1 (rounds half away from zero).
            const auto z = static_cast<std::size_t>(std::round(ctx.rng.uniform() * static_cast<double>(n - 1)));
            out[j] = x[j] - pop_.row(z)[j] + shade_[j];
        }
    }

    void COA::forage(Context &ctx, std::size_t i, double p, double *out)
    {
        const std::size_t d = ctx.dim;
        const double *x = pop_.row(i);
        const double r = ctx.rng.uniform();
        foodEval_ = food_;
        clamp(foodEval_.data(), ctx.lower, ctx.upper);
        const double ffood = ctx.eval.evaluate(foodEval_.data());
        const double Q = 3.0 * r * crayfishFoodRatio(pop_.f[i], ffood, foodRatio_);
        if (Q > 2.0)
        {
            const double shrink = std::exp(-1.0 / Q);
            for (auto &v : food_)
                v *= shrink;
            turnDraws_.resize(2 * d);
            ctx.rng.uniform(turnDraws_.data(), 2 * d);
            turns_.resize(d);
            cosMinusSinOfTurns(turnDraws_.data(), d, turns_.data());
            for (std::size_t j = 0; j < d; ++j)
                out[j] = x[j] + turns_[j] * food_[j] * p;
        }
        else
        {
            ctx.rng.uniform(out, d);
            for (std::size_t j = 0; j < d; ++j)
                out[j] = (x[j] - food_[j]) * p + p * out[j] * x[j];
        }
    }

    void COA::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        beforeIteration(ctx);

        const double t = static_cast<double>(ctx.t), T = static_cast<double>(ctx.T);
        const double C = 2.0 - t / T;
        const double temp = ctx.rng.uniform() * 15.0 + 20.0;
        shade_.resize(d);
        for (std::size_t j = 0; j < d; ++j)
            shade_[j] = (xg_[j] + xl_[j]) / 2.0;
        food_ = xg_;
        prepareExploration(ctx);

        xnew_.resize(n * d);
        fnew_.resize(n);
        const double p = crayfishIntake(temp);
        for (std::size_t i = 0; i < n; ++i)
        {
            double *out = xnew_.data() + i * d;
            if (temp > 30.0)
            {
                if (ctx.rng.uniform() < 0.5)
                    explore(ctx, i, C, out);
                else
                    compete(ctx, i, out);
            }
            else
                forage(ctx, i, p, out);
        }
        for (std::size_t i = 0; i < n; ++i)
            clamp(xnew_.data() + i * d, ctx.lower, ctx.upper);

        ctx.eval.evaluate(xnew_.data(), n, fnew_.data());

        // XL: best candidate of this iteration, accepted or not (first on ties, as the reference).
        std::size_t l = 0;
        for (std::size_t i = 1; i < n; ++i)
            if (fnew_[i] < fnew_[l])
                l = i;
        xl_.assign(xnew_.data() + l * d, xnew_.data() + (l + 1) * d);

        for (std::size_t i = 0; i < n; ++i)
            if (greedyReplace(pop_, i, xnew_.data() + i * d, fnew_[i]))
                updateBest(i);
    }
}  // namespace ompl_mcoa::optim
