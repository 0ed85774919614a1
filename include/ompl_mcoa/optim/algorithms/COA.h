#pragma once
/// \file COA.h
/// \brief Crayfish Optimization Algorithm.
///
/// Paper: H. Jia, H. Rao, C. Wen, S. Mirjalili, "Crayfish optimization algorithm",
/// Artificial Intelligence Review 56, 2023. Reference code: coedv-hub/MCOA, COA.m.
///
/// Update rules (iteration t of T; C = 2 - t/T; temp = 20 + 15 rand, one draw per iteration;
/// Xshade = (XG + XL)/2 with XG the best so far and XL the best of the last candidates):
/// - temp > 30, rand < 0.5 (summer resort):  Xnew = X_i + C rand(D) .* (Xshade - X_i)
/// - temp > 30, otherwise (competition):      Xnew_j = X_ij - X_zj + Xshade_j, z = round(rand (N-1))
/// - temp <= 30 (foraging), Xfood = XG at the start of the iteration,
///   Q = 3 rand f_i / f(Xfood) (f(Xfood) evaluated once per individual, as the reference does):
///     Q > 2: Xfood <- exp(-1/Q) Xfood (accumulates over i),
///            Xnew_j = X_ij + (cos(2 pi rand) - sin(2 pi rand)) Xfood_j p(temp)
///     else:  Xnew = (X_i - Xfood) p(temp) + p(temp) rand(D) .* X_i
///   with p(temp) = 0.2 exp(-(temp-25)^2 / 18) / (3 sqrt(2 pi)).
/// Candidates are clamped to the bounds, evaluated, and replace X_i when strictly better.
///
/// Departures from the reference code, and why:
/// - The reference evaluates Xnew_1 twice per iteration (once to seed XL); the value is the
///   same, so it is evaluated once here. Evaluations per iteration: N, plus N on foraging
///   iterations (Xfood).
/// - Xfood can leave the bounds (it is a scaled copy of XG); the core never evaluates a point
///   outside the bounds (a planner could not decode it), so f(Xfood) is taken at Xfood clamped
///   to the bounds. The unclamped Xfood still drives the moves, as in the reference.
/// - The ratio f_i / f(Xfood) (option `food_ratio`). `reference` (default): the reference
///   code's quotient f_i / f(Xfood) whenever f(Xfood) != 0, a negative quotient at a sign change
///   included; only where it would divide by zero, the sign-safe ratio
///   1 + (f_i - f(Xfood)) / |f(Xfood)| (which equals f_i / f(Xfood) for a positive denominator).
///   `sign_change`: the sign-safe ratio also where f_i and f(Xfood) have opposite signs (issue
///   13's wording). `sign_safe`: the sign-safe ratio whenever f(Xfood) <= 0 (the port's rule
///   before issue 13). All three equal f_i / f(Xfood) for f(Xfood) > 0, so they differ only for
///   a negative food value, e.g. Schwefel 2.26 in its usual negative form. With f_i <= 0,
///   `reference` and `sign_change` give the quotient (below 1 for a crayfish worse than the
///   food), `sign_safe` a ratio above 1. With f_i > 0 (a sign change), `sign_change` and
///   `sign_safe` give 2 + f_i / |f(Xfood)| > 2, so Q > 2 with probability above 2/3 and Xfood
///   shrinks toward the origin each time, while `reference` gives a negative Q (the other branch,
///   Xfood unchanged). Measured on Schwefel 2.26 against the reference in Octave: only
///   `reference` is statistically equal to it (benchmark/RESULTS.md).
///   A NaN ratio (inf / inf) falls into the Q <= 2 branch in all three.
/// - cos(2 pi rand) and sin(2 pi rand) of the foraging move come from Turns.h (the quarter
///   turn taken off exactly, then polynomials, within 2 ulp of the exact value) instead of
///   MATLAB's cos and sin of the rounded product 2 pi rand: a row at once, vectorised, where
///   the C library's calls were 70 % of the core's time on a fitness that changes sign. The
///   draws and their order are the reference's; a candidate's bits can differ in the last place.
/// - With every value +inf at initialisation, XG is the first individual (the reference
///   would use the zero vector, which may lie outside the bounds).
/// The best point ever evaluated is what the run returns (Evaluator), whatever XG is.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    /// How the foraging rule's ratio f_i / f(Xfood) is computed (see the departures above).
    enum class FoodRatio
    {
        Reference,   ///< the reference code: f_i / f(Xfood) whenever f(Xfood) != 0, sign changes included
        SignChange,  ///< f_i / f(Xfood), but sign-safe at f(Xfood) = 0 or a sign change (issue 13's wording)
        SignSafe     ///< sign-safe whenever f(Xfood) <= 0 (the port's rule before issue 13)
    };

    /// The foraging ratio for a crayfish of fitness fi and food of fitness ffood.
    double crayfishFoodRatio(double fi, double ffood, FoodRatio mode);

    class COA : public Algorithm
    {
    public:
        COA();

        FoodRatio foodRatio() const
        {
            return foodRatio_;
        }
        void setFoodRatio(FoodRatio m)
        {
            foodRatio_ = m;
        }
        std::size_t minPopulationSize() const override
        {
            return 2;
        }

    protected:
        COA(std::string name, std::string description);

        void reset() override;
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

        // Strategy hooks; MCOA overrides them. Each must draw random numbers in the order the
        // reference code does, so that MCOA with every strategy off follows COA's stream.
        /// Before the iteration's schedule is drawn (MCOA: opposition step).
        virtual void beforeIteration(Context & /*ctx*/)
        {
        }
        /// After Xshade and Xfood are set (MCOA: the six candidate points).
        virtual void prepareExploration(Context & /*ctx*/)
        {
        }
        /// Summer-resort move of individual i into out.
        virtual void explore(Context &ctx, std::size_t i, double C, double *out);
        /// Competition move of individual i into out.
        virtual void compete(Context &ctx, std::size_t i, double *out);

        /// Updates XG from row i after a greedy replacement (reference rule: strict improvement).
        void updateBest(std::size_t i);

        std::vector<double> xg_, xl_, shade_, food_;
        double fg_{0.0};

    private:
        FoodRatio foodRatio_{FoodRatio::Reference};
        void forage(Context &ctx, std::size_t i, double p, double *out);
        std::vector<double> xnew_, fnew_, foodEval_;
        std::vector<double> turnDraws_, turns_;  // foraging: the 2 D draws and cos - sin of them
    };

    /// The temperature-dependent intake p(temp) of the reference (Eq. 4).
    double crayfishIntake(double temp);
}  // namespace ompl_mcoa::optim
