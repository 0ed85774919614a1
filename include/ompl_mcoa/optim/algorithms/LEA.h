#pragma once
/// \file LEA.h
/// \brief Love Evolution Algorithm.
///
/// Paper: Y. Gao, J. Zhang, Y. Wang, J. Wang, L. Qin, "Love evolution algorithm: a
/// stimulus-value-role theory-inspired evolutionary algorithm for global optimization",
/// The Journal of Supercomputing 80, 12346-12407, 2024. Reference code: coedv-hub/MCOA,
/// Exp1_UAV path planning/LEA.m (the authors' published LEA).
///
/// One iteration is one pass of the reference's main loop: the population is split at random
/// into N/2 couples (A_i, B_i) with happiness (fitness) H; G is the best so far, h = (1 - FE /
/// MaxFEs) (h_max - h_min) + h_min, mu = mean over coordinates of the root mean square distance
/// to G, c_i = (0.5 + rand) (H_A - H_B)^2 normalised by (max + min) over the couples. Couple i:
/// - c_i < lambda_c (value phase): phi1 = G A, phi2 = G^2 + A B, phi3 = G B (per coordinate),
///   A = rand A + randn |phi2 - phi1|, B = rand B + randn |phi2 - phi3|; both are wrapped back
///   into the box by the reference's modulo rule and evaluated; then
///   p = (rand + 0.5) c_i sum|A - B| / (D mu): p < lambda_p: role phase, xi = normalised A .* B
///   + h, A_j = G_j + randn mu xi_j, B_j = G_j + randn mu xi_j; otherwise reflection.
/// - otherwise (reflection): A_j = G_j + sA mu delta, B_j = G_j + sB mu delta with
///   sA = (3 rand - 1.5) A_j / (B_j + eps), sB = (3 rand - 1.5) B_j / (A_j + eps),
///   delta = (A_z / (ub_z - lb_z) + B_k / (ub_k - lb_k)) / 2, z, k random coordinates.
/// - A and B are clamped and evaluated. There is no greedy selection: A and B replace the
///   couple; G takes every strictly better point. Points are evaluated one at a time (G may
///   change between them), 2 or 4 evaluations per couple.
///
/// Departures from the reference code, and why:
/// - The budget. LEA is written for a budget of function evaluations (MaxFEs), and the
///   reference experiment passes its iteration count (1000) as MaxFEs, so LEA gets about 1000
///   evaluations where the others get 50,000 or more. Parameter budget_mode:
///   "reference" (default, the code that made the paper's tables): T is LEA's MaxFEs, counted
///   from the start of the schedule including the initial population; h follows FE / T; once
///   T evaluations are spent, the remaining iterations evaluate nothing (they still count, so
///   the run ends with reason "iterations" after T iterations, T evaluations at most).
///   "iterations": T is the number of passes like every other optimizer of the core; h follows
///   (t - 1) / T; a pass costs between N and 2N evaluations.
/// - An odd N: the reference requires an even N (it indexes X(r(1:N/2))). Here the last
///   individual of the random permutation sits the pass out, unchanged.
/// - The couples are updated in place in the population rows instead of being re-stacked as
///   [A; B]: the next pass draws a fresh random permutation, so the order does not matter.
/// - A coordinate whose bound range ub - lb is 0 contributes 0 to delta (the reference
///   divides by 0).
/// - The modulo wrap can land a hair outside the box through rounding; it is clamped after.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class LEA : public Algorithm
    {
    public:
        enum class BudgetMode
        {
            Reference,  ///< T is the evaluation budget MaxFEs, as the reference experiment runs it
            Iterations  ///< T is the number of passes
        };

        LEA();
        /// At least one couple.
        std::size_t minPopulationSize() const override
        {
            return 2;
        }

        BudgetMode budgetMode() const
        {
            return mode_;
        }
        void setBudgetMode(BudgetMode m)
        {
            mode_ = m;
        }

    protected:
        void reset() override;
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        /// May the pass spend one more evaluation (reference mode: MaxFEs = T)?
        bool mayEvaluate(const Context &ctx) const;
        /// Evaluates a_ then b_ into rows ra, rb and updates G; false (with the rest not
        /// evaluated) when the reference-mode schedule has spent its T evaluations.
        bool evaluateCouple(Context &ctx, std::size_t ra, std::size_t rb);
        /// The reflection move of the couple (a, b) in place.
        void reflect(Context &ctx, double *a, double *b, double mu) const;
        /// The stimulus gaps c of the m couples (perm[i], perm[m + i]) (Eq. 6), into c_.
        void stimulusGaps(Context &ctx, const std::vector<std::size_t> &perm, std::size_t m);
        /// mu (Eq. 10): the mean over coordinates of the RMS distance to G.
        double meanDistanceToG(const Context &ctx) const;
        /// Couple i (rows ra, rb, in a_ and b_) with a small stimulus gap: the value phase and
        /// its evaluation, then the role phase or the reflection; false when the schedule's
        /// evaluations are spent.
        bool valueAndRolePhase(Context &ctx, std::size_t i, std::size_t ra, std::size_t rb, double mu, double h);

        double hMax_{0.7}, hMin_{0.0}, lambdaC_{0.5}, lambdaP_{0.5};
        BudgetMode mode_{BudgetMode::Reference};
        std::size_t scheduleStart_{0};  ///< evaluations before the current schedule began
        bool firstSchedule_{true};
        std::vector<double> g_;
        double gF_{0.0};
        std::vector<double> a_, b_, c_, xi_;
    };
}  // namespace ompl_mcoa::optim
