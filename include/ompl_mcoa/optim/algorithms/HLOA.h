#pragma once
/// \file HLOA.h
/// \brief Horned Lizard Optimization Algorithm.
///
/// Paper: H. Peraza-Vazquez, A. Pena-Delgado, M. Merino-Trevino, A. B. Morales-Cepeda,
/// N. Sinha, "A novel metaheuristic inspired by horned lizard defense tactics", Artificial
/// Intelligence Review 57, 59, 2024. Reference code: coedv-hub/MCOA, Exp1_UAV path
/// planning/HLOA.m and its helpers (mimicry.m, shootBloodstream.m, randomWalk.m,
/// Skin_darkening_or_lightening.m, remplaceSearchAgent.m, alpha_melanophore.m: the authors'
/// published HLOA).
///
/// For every lizard r in turn (Xb the best so far, t of T, sigma = +-1 with probability 1/2,
/// r1..r4 distinct random lizards):
/// - with probability 1/2, crypsis: v = Xb + (Delta - Delta t/T) (c1 (sin X_r1 - cos X_r2)
///   - sigma c2 cos X_r3 - sin X_r4), c1 != c2 drawn from the paper's 30-colour palette, Delta = 2;
/// - otherwise, on odd t, shooting blood: v = (v0 cos(alpha t/T) + eps) Xb
///   + (v0 sin(alpha - alpha t/T) - g + eps) X_r, v0 = 1, alpha = pi/2, g = 0.009807, eps = 1e-6;
///   on even t, moving away: v = Xb + w (0.5 - e) X_r, w ~ U(-1, 1), e standard Cauchy;
/// - skin darkening or lightening: the worst lizard's position becomes
///   Xb + l1 sin((X_r1 - X_r2)/2) - sigma l2 sin((X_r3 - X_r4)/2), (l1, l2) both from the
///   lightening range [0.544051, 1] or both from the darkening range [0, 0.4046661];
/// - if the lizard's alpha-melanophore index (f_max - f_r)/(f_max - f_min) is <= 0.3 (one of
///   the worst), v = Xb + (X_r1 - sigma X_r2)/2 instead;
/// - v is clamped and evaluated (one at a time: each lizard sees the moves before it) and
///   replaces X_r when f(v) <= f_r; Xb takes v when f(v) <= f(Xb).
/// The worst lizard and the melanophore indices are refreshed after every iteration.
///
/// Departures from the reference code, and why:
/// - Random index sets: the reference draws r1..r4 as round(1 + (N-1) rand) with rejection
///   until distinct, which gives the first and last lizard half the probability of the
///   others; here they are uniform distinct indices (Rng::subset), as the paper states.
///   The reference loops forever below 4 lizards; minPopulationSize() is 4.
/// - The darkened worst lizard: the reference writes it unclamped and does not evaluate it
///   (its stale fitness stays); here it is clamped into the bounds, so that the population
///   never leaves the box, and likewise not evaluated. As in the reference it is done once per
///   lizard, i.e. N times per iteration, and later lizards see the darkened position.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class HLOA : public Algorithm
    {
    public:
        HLOA();
        /// Four distinct lizards r1..r4 are drawn for crypsis and skin darkening.
        std::size_t minPopulationSize() const override
        {
            return 4;
        }

    protected:
        void reset() override;
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        void refreshMelanophore();
        void mimicry(Context &ctx, double *out) const;
        void darkenWorst(Context &ctx);
        void replaceAgent(Context &ctx, double *out) const;

        double delta_{2.0}, v0_{1.0}, gravity_{0.009807}, threshold_{0.3}, crypsis_{0.5};
        std::vector<double> best_, alpha_, v_;
        double bestF_{0.0};
        std::size_t worst_{0};
    };
}  // namespace ompl_mcoa::optim
