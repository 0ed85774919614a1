#pragma once
/// \file DBO.h
/// \brief Dung Beetle Optimizer.
///
/// Paper: J. Xue, B. Shen, "Dung beetle optimizer: a new meta-heuristic algorithm for global
/// optimization", The Journal of Supercomputing 79, 7305-7336, 2023. Reference code:
/// coedv-hub/MCOA, Exp1_UAV path planning/DBO.m (the authors' published DBO).
///
/// The population is split into four roles by rank position i (not by fitness): ball-rolling
/// beetles, brood balls, small beetles and thieves (6 / 6 / 7 / 11 of 30 in the paper). Each
/// beetle keeps its personal best P_i; X_i is its latest position; X* the best of the latest
/// positions after the rollers moved, Xb the best so far; R = 1 - t/T.
/// - Rollers, with r2 drawn once per iteration: if r2 < 0.9 (no obstacle)
///     X_i = P_i + 0.3 |P_i - X^w| + a k Q_i, a = -1 with probability 0.1 else 1, k = 0.1,
///     X^w the worst latest position, Q_i = P_i of the previous iteration;
///   else (dance) X_i = P_i + tan(theta) |P_i - Q_i|, theta uniform in {1..180} degrees.
/// - Brood balls: X_i = X* + b1 .* (P_i - Lb*) + b2 .* (P_i - Ub*), kept inside [Lb*, Ub*], the
///   region X* (1 -+ R) intersected with the bounds; b1, b2 uniform vectors.
/// - Small beetles: X_i = P_i + C1 (P_i - Lb^b) + C2 .* (P_i - Ub^b), region Xb (1 -+ R);
///   C1 ~ N(0,1) scalar, C2 uniform vector.
/// - Thieves: X_i = Xb + S g .* (|P_i - X*| + |P_i - Xb|), S = 0.5, g ~ N(0,1) vector.
/// Every new position is clamped and evaluated (rollers as one batch, the others as a second
/// batch once X* is known); P_i takes X_i when strictly better. N evaluations per iteration.
///
/// Departures from the reference code, and why:
/// - Role ranges: the reference hard-codes brood balls = rows pNum+1..12, small beetles =
///   13..19, thieves = 20..N, right only for N = 30 (with N = 50 it gives 10 / 2 / 7 / 31).
///   Here the roles are fractions of N with cumulative rounding, producer 0.2, brood 0.2,
///   small 7/30 (the paper's 6/6/7/11), which reproduces 6/6/7/11 for N = 30 exactly
///   (10 / 10 / 12 / 18 for N = 50). Fractions are parameters; if they sum above 1 the later
///   roles are cut at N. A role may be empty for a very small N; every N >= 1 works
///   (minPopulationSize() is 1).
/// - Dance at theta = 90 or 180 degrees: the paper says the beetle does not move; the
///   reference computes tan(pi/2) ~ 1.6e16 and throws the beetle onto the bounds. Here the
///   beetle stays at P_i (it is still evaluated, so the evaluation count is the reference's).
/// - The reference draws an unused r1 per roller; not drawn here.
/// Kept from the reference and the paper's literal equations, with an option: the regions
/// Lb* = max(X*(1 - R), lb), Ub* = min(X*(1 + R), ub) (likewise around Xb). For a negative
/// coordinate Lb* > Ub*, and the reference's clamp (first up to Lb*, then down to Ub*) puts the
/// brood ball exactly at Ub* in that coordinate. This pull toward 0 is part of DBO as
/// published (on the unshifted sphere, D = 30, N = 30, T = 500, seeds 1..5: mean 4e-103; with
/// ordered regions 1e-35), so it is the default; ordered_regions = true uses the ordered
/// interval [min, max] of the two ends instead.
/// The best point ever evaluated is what the run returns (Evaluator), whatever Xb is.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class DBO : public Algorithm
    {
    public:
        DBO();

    protected:
        void reset() override;
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        /// lo = c (1 - R), hi = c (1 + R), each clamped into the bounds; with `ordered`, the two
        /// ends are swapped where c (1 + R) < c (1 - R) (a negative coordinate).
        static void shrinkRegion(const Context &ctx, const double *c, double R, bool ordered, std::vector<double> &lo,
                                 std::vector<double> &hi);
        /// The rollers (the first n1): each ball rolls (or, when the dance is drawn, turns).
        void rollBalls(Context &ctx, std::size_t n1);
        /// Beetle i >= n1: a brood ball (i < n2), a small beetle (i < n3) or a thief.
        void moveOther(Context &ctx, std::size_t i, std::size_t n2, std::size_t n3);

        double producerFraction_{0.2}, broodFraction_{0.2}, smallFraction_{7.0 / 30.0};
        double k_{0.1}, b_{0.3}, s_{0.5}, deviation_{0.1}, dance_{0.1};
        bool ordered_{false};

        Population cand_;           ///< latest positions X and their fitness
        std::vector<double> prev_;  ///< personal bests of the previous iteration (Q)
        std::vector<double> best_;  ///< Xb
        double bestF_{0.0};
        std::vector<double> star_, lo1_, hi1_, lob_, hib_;
    };
}  // namespace ompl_mcoa::optim
