#pragma once
/// \file BKA.h
/// \brief Black-winged Kite Algorithm.
///
/// Paper: J. Wang, W.-c. Wang, X.-x. Hu, L. Qiu, H.-f. Zang, "Black-winged kite algorithm: a
/// nature-inspired meta-heuristic for solving benchmark functions and engineering problems",
/// Artificial Intelligence Review 57, 2024. Reference code: coedv-hub/MCOA, BKA.m.
///
/// Update rules (iteration t of T; L the best kite at the start of the iteration; p = 0.9;
/// n = 0.05 exp(-2 (t/T)^2)); for each kite i in turn:
/// - attack:    r ~ U(0,1);  p < r:  Y = X_i + n (1 + sin r) X_i
///                           else:   Y_j = X_ij (n (2 rand_j - 1) + 1)
///   clamp, evaluate, X_i <- Y when strictly better;
/// - migration: m = 2 sin(r' + pi/2), r' ~ U(0,1); s a uniform random kite; C ~ Cauchy(0,1)
///   (one scalar per move, as the reference uses one):
///     f_i < f_s:  Y = X_i + C (X_i - L)
///     else:       Y = X_i + C (L - m X_i)
///   clamp, evaluate, X_i <- Y when strictly better.
/// Two evaluations per kite per iteration, sequential (the migration of kite i sees its own
/// attack result and the current values of the others), as the reference.
///
/// Departures from the reference code, and why:
/// - r: the reference draws r once per run (before the initial population), so a whole run
///   takes the same attack branch (the first with probability 0.1) and a single m. The paper
///   describes r as a random number in each update; default here: fresh draws (r for the attack,
///   r' for m). r_once_per_run = true reproduces the reference (one r for both).
/// - The reference draws the random kite s from {1..30} whatever the population size (an
///   index error below 30 kites, a biased choice above); here s is uniform over all N kites.
/// - The else-branch of the attack uses a fresh rand per coordinate, as the reference does (the
///   paper's formula writes a scalar).
/// - The reference draws D uniforms for the Cauchy step and uses only the last one; here one
///   uniform is drawn (same distribution, fewer draws).
/// - The reference's end-of-iteration "best" bookkeeping compares a vector with a scalar; the
///   best point here is the evaluator's best ever evaluated.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class BKA : public Algorithm
    {
    public:
        BKA();

    protected:
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        double p_{0.9};
        bool rOnce_{false};
        double r_{0.0};  ///< the run's r when r_once_per_run
        std::vector<double> leader_, y_;
    };
}  // namespace ompl_mcoa::optim
