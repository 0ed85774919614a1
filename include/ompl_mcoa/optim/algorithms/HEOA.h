#pragma once
/// \file HEOA.h
/// \brief Human Evolutionary Optimization Algorithm.
///
/// Paper: J. Lian, G. Hui, "Human evolutionary optimization algorithm", Expert Systems with
/// Applications 241, 122638, 2024. Reference code: coedv-hub/MCOA, Exp1_UAV path
/// planning/HEOA.m and initializationLogistic.m (the authors' published HEOA).
///
/// Initialisation (chaotic universe): every random coordinate is lb + (ub - lb) 4u(1 - u), u
/// uniform (one logistic-map step). The population is kept sorted by fitness, best first;
/// G is the best so far; s = t/T; jf = |ub_1 - lb_1| / 1000 (the jump factor).
/// - Exploration (t <= T/4): X_j = G (1 - s) + (mean_k X_jk - G) floor(rand / jf) jf
///   + 0.2 (1 - s) (X_j - G) .* Levy(D) (Mantegna, beta = 1.5).
/// - Development (t > T/4), with w = 0.2 cos(pi/2 (1 - s)) and R drawn once per iteration:
///   leaders (first 40%): R < A = 0.6: X_j = w X_j exp(-t n / (rand T)); else w X_j + n,
///   n ~ N(0,1) scalar; explorers (next 40%): X_j = n exp((X_worst - X_j) / j^2) (j 1-based);
///   followers (next 10%): X_j = X_j + w rand(D) .* (X_best - X_j); losers (the rest):
///   X_j = G + (G - X_j) n.
/// New positions are clamped and all N evaluated as one batch; there is no greedy selection
/// (the new population replaces the old) and the population is re-sorted.
///
/// Evaluations per iteration (parameter mode):
/// - "reference" (default): the reference runs the update, the evaluation of all N and the
///   sort inside its loop over the individuals, i.e. N rounds and N^2 evaluations per
///   iteration (2.5 million for N = 50, T = 1000). In an exploration round only the round's
///   individual j moves (the others are re-evaluated unchanged); a development round moves
///   everyone. Kept as the default because it is what produced the paper's tables.
/// - "generation": one round per iteration in which every individual moves once (the
///   paper's description): N evaluations per iteration.
///
/// Departures from the reference code, and why:
/// - The reference re-sorts with a loop X(j,:) = X(index(j),:) in place, which overwrites rows
///   before they are read: positions get duplicated or lost and no longer match the sorted
///   fitness. Here the population is sorted correctly (positions move with their fitness),
///   and each round starts from the sorted population (the reference's X_new keeps the
///   previous round's, unsorted, order for the rows that do not move). Measured on the
///   shifted sphere D = 10, N = 30, T = 200 (30 seeds, log10 gain): 2.2-3.6 sorted correctly,
///   1.2-2.9 with the reference's in-place sort emulated.
/// - jf = 0 (a zero range in the first dimension) would divide by zero; then floor(rand / jf)
///   jf is taken as rand. Kept from the reference: jf depends only on the first dimension's
///   range, and floor(rand / jf) jf is 0 for every draw when that range is 1000 or more.
/// - Warm-start points (setInitialPoints) are used as given; only the random rows go through
///   the logistic map.
/// Any N >= 1 works (the role counts are rounded and cut at N; a single individual is a
/// loser), so minPopulationSize() is 1.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class HEOA : public Algorithm
    {
    public:
        enum class Mode
        {
            Reference,  ///< N rounds (N^2 evaluations) per iteration
            Generation  ///< one round (N evaluations) per iteration
        };

        HEOA();

        Mode mode() const
        {
            return mode_;
        }
        void setMode(Mode m)
        {
            mode_ = m;
        }

    protected:
        void reset() override;
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        /// The exploration-stage move of sorted row j into out.
        void explore(Context &ctx, std::size_t j, double *out);
        /// The development-stage move of sorted row j into out.
        void develop(Context &ctx, std::size_t j, double R, double *out);
        /// Clamps, evaluates and replaces the population by next_, updates G and sorts.
        void advance(Context &ctx);

        double warning_{0.6}, leaders_{0.4}, explorers_{0.4}, followers_{0.1}, jumpDivisor_{1000.0};
        Mode mode_{Mode::Reference};
        std::vector<double> g_, levy_;
        double gF_{0.0};
        Population next_;
    };
}  // namespace ompl_mcoa::optim
