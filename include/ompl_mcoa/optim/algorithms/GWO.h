#pragma once
/// \file GWO.h
/// \brief Grey Wolf Optimizer, the standard algorithm.
///
/// Paper: S. Mirjalili, S. M. Mirjalili, A. Lewis, "Grey Wolf Optimizer", Advances in
/// Engineering Software 69, 2014. Reference code: coedv-hub/MCOA, GWO.m (Mirjalili's own code).
///
/// This is the standard GWO of the 2014 paper. The paper under study (MCOA, arXiv 2503.02700)
/// reports a "GWO" row in its UAV experiment that was produced by an adaptive variant (AGWO.m
/// in the same folder: a = cos(pi/2 (t/T)^4) instead of the linear schedule, and every point
/// evaluated twice); that variant is not what this class implements.
///
/// Update rules (iteration t of T): a = 2 - 2 (t-1)/T (linear from 2 towards 0). With the
/// three leaders alpha, beta, delta, for each wolf i and coordinate j and each leader L:
///   A = 2 a r1 - a, C = 2 r2 (fresh r1, r2 per leader and coordinate),
///   X_L = L_j - A |C L_j - X_ij|;   X_ij <- (X_alpha + X_beta + X_delta) / 3.
/// The new positions are clamped, evaluated as one batch and replace the old ones (no greedy
/// selection, as in the paper).
///
/// Departures from the reference code, and why:
/// - Leaders: the paper defines alpha, beta, delta as the three best solutions found so far.
///   The reference code updates beta only from points worse than the current alpha and never
///   demotes an old alpha to beta (nor beta to delta), and starts beta and delta at the zero
///   vector with score +inf: a population evaluated in decreasing order of fitness leaves beta
///   at the zero vector, which may lie outside the bounds. Here the leaders are an archive of
///   the three best points evaluated so far (a new best pushes alpha down to beta and beta to
///   delta), filled from the ranked initial population; hence at least 3 wolves
///   (minPopulationSize() = 3).
/// - The reference evaluates the positions at the top of each iteration, so the moves of the
///   last iteration are never evaluated; here the initial population is evaluated once and
///   every iteration's moves are evaluated (N + N T evaluations instead of N T).
/// No parameters beyond population_size / seed / threads (GWO has none).

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class GWO : public Algorithm
    {
    public:
        GWO();
        std::size_t minPopulationSize() const override
        {
            return 3;
        }

    protected:
        void reset() override;
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        /// Offers (x, f) to the three-leader archive.
        void offer(const double *x, double f);

        std::vector<double> leaders_;  ///< 3 * dim: alpha, beta, delta
        double leaderF_[3]{};
        std::vector<double> xnew_, fnew_;
    };
}  // namespace ompl_mcoa::optim
