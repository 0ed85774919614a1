#include "ompl_mcoa/optim/algorithms/GOOSE.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_mcoa::optim
{
    namespace
    {
        constexpr double kGravity = 9.81;
        constexpr double kSoundSpeed = 343.2;
    }  // namespace

    GOOSE::GOOSE() : Algorithm("GOOSE", "GOOSE algorithm (Hamad & Rashid 2024)")
    {
        declare().add("reference_branches",
                      "reproduce the reference code's branch tests (exploitation almost never moves a goose)",
                      referenceBranches_);
    }

    void GOOSE::reset()
    {
        mt_ = std::numeric_limits<double>::infinity();
        stoneWeights_.clear();
    }

    void GOOSE::iterate(Context &ctx)
    {
        const std::size_t n = pop_.size(), d = ctx.dim;
        const double alpha = 2.0 - static_cast<double>(ctx.t - 1) / (static_cast<double>(ctx.T) / 2.0);
        const std::vector<double> &best = ctx.eval.bestPoint();
        xnew_ = pop_.x;
        fnew_.resize(n);
        toao_.resize(d);
        toas_.resize(d);
        for (std::size_t i = 0; i < n; ++i)
        {
            const double pro = referenceBranches_ ? ctx.rng.uniform() : 1.0;
            const double rnd = ctx.rng.uniform();
            const double coe = std::min(ctx.rng.uniform(), 0.17);
            const int sw = static_cast<int>(ctx.rng.integer(5, 25));
            // The reference's S_W column: grows during the first iteration, then rows are overwritten.
            if (i < stoneWeights_.size())
                stoneWeights_[i] = sw;
            else
                stoneWeights_.push_back(sw);
            for (auto &v : toao_)
                v = ctx.rng.uniform();
            double tt = 0.0;
            for (auto &v : toas_)
                tt += (v = ctx.rng.uniform());
            tt /= static_cast<double>(d);
            const double ta2 = (tt / 2.0) * (tt / 2.0);
            double *out = xnew_.data() + i * d;

            if (rnd >= 0.5)
            {
                bool heavy = sw >= 12;
                bool move = true;
                if (referenceBranches_)
                {
                    // MATLAB's `if S_W >= 12` over the stored column: true only if every entry is.
                    heavy = std::all_of(stoneWeights_.begin(), stoneWeights_.end(), [](int w) { return w >= 12; });
                    move = pro > 0.2 && heavy;
                }
                if (move)
                    for (std::size_t j = 0; j < d; ++j)
                    {
                        const double dg = 0.5 * kSoundSpeed * toas_[j];
                        out[j] = heavy ? toao_[j] * std::sqrt(static_cast<double>(sw)) / kGravity + dg * ta2 :
                                         toao_[j] * (sw / kGravity) * dg * ta2 * coe;
                    }
            }
            else
            {
                mt_ = std::min(mt_, tt);
                for (std::size_t j = 0; j < d; ++j)
                    out[j] = ctx.rng.normal() * (mt_ * alpha) + best[j];
            }
            clamp(out, ctx.lower, ctx.upper);
        }
        ctx.eval.evaluate(xnew_.data(), n, fnew_.data());
        pop_.x = xnew_;
        pop_.f = fnew_;
    }
}  // namespace ompl_mcoa::optim
