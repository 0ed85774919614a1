#pragma once
/// \file NRBO.h
/// \brief Newton-Raphson-Based Optimizer.
///
/// Paper: R. Sowmya, M. Premkumar, P. Jangir, "Newton-Raphson-based optimizer: A new
/// population-based metaheuristic algorithm for continuous optimization problems",
/// Engineering Applications of Artificial Intelligence 128, 107532, 2024. Reference code:
/// coedv-hub/MCOA, Exp1_UAV path planning/NRBO.m (the authors' published NRBO).
///
/// Update rules for individual i at iteration t (delta = (1 - 2t/T)^5, Xb the best so far,
/// Xw the worst, a1 != a2 random individuals):
/// - rho = r (Xb - X_i) + r (X_a1 - X_a2)
/// - Newton-Raphson search rule (NRSR): dX = rand(D) .* |Xb - X_i|,
///   NRSR = randn (Xb - Xw) .* dX ./ (2 (Xb + Xw - 2 X_i)); Xa = X_i - NRSR + rho;
///   m = mean over coordinates of (Xa + X_i); yp = r1 (m + r1 dX), yq = r2 (m - r2 dX);
///   NRSR = randn (yp - yq) .* dX ./ (2 (yp + yq - 2 X_i))
/// - X1 = X_i - NRSR + rho, X2 = Xb - NRSR + rho, X3_j = X_ij - delta (X2_j - X1_j),
///   Xu_j = a (a X1_j + (1 - b) X2_j) + (1 - b) X3_j with a, b uniform per coordinate
/// - trap avoidance (TAO) with probability DF = 0.6: theta1 ~ U(-1, 1), theta2 ~ U(-0.5, 0.5),
///   beta = rand < 0.5, u1 = 3 rand if beta else 1, u2 = rand if beta else 1,
///   Xnew = (u1 < 0.5 ? Xu : Xb) + theta1 (u1 Xb - u2 X_i) + theta2 delta (u1 mean(X) - u2 X_i)
/// - clamp, evaluate (one point at a time: each individual sees the moves before it), keep
///   when strictly better, update Xb.
///
/// Departures from the reference code, and why:
/// - The reference evaluates the initial population twice (2N evaluations, the same values);
///   here it is evaluated once.
/// - A zero denominator in NRSR gives an infinite or NaN coordinate; the core's clamp sends an
///   infinite coordinate to the nearer bound (as MATLAB's min(max()) does) and a NaN one to
///   the upper bound (MATLAB: the lower bound).
/// Kept from the reference although the paper reads otherwise: m is the scalar mean over the
/// coordinates of Xa + X_i; the last combination uses two fresh uniforms per coordinate; and Xw
/// is the worst initial individual for the whole run (the reference replaces Xw only by an
/// individual worse than it, which greedy selection never produces). The option track_worst
/// makes Xw the worst current individual, recomputed at the start of every iteration.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class NRBO : public Algorithm
    {
    public:
        NRBO();
        /// Two distinct individuals a1 != a2 are drawn for every move.
        std::size_t minPopulationSize() const override
        {
            return 2;
        }

    protected:
        void reset() override;
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        /// The NRSR vector for individual x (rho given) into nrsr_.
        void searchRule(Context &ctx, const double *x);

        double df_{0.6};
        bool trackWorst_{false};
        std::vector<double> best_, worst_;
        double bestF_{0.0}, worstF_{0.0};
        std::vector<double> rho_, delx_, nrsr_, xa_, x1_, x2_, xnew_, mean_;
    };
}  // namespace ompl_mcoa::optim
