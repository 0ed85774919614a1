#pragma once
/// \file MCOA.h
/// \brief Multi-Strategy Enhanced Crayfish Optimization Algorithm.
///
/// Paper: Wang, Keung, Xu, Cao, Mao, "Multi-Strategy Enhanced COA for Path Planning in
/// Autonomous Navigation", arXiv 2503.02700 (2025). Reference code: coedv-hub/MCOA, MCOA.m.
///
/// COA (see COA.h) plus three strategies, each switchable for ablation:
/// - Opposition learning (`opposition`): for each individual with probability 0.5, every
///   iteration (reference code, default), Xo = K .* (a + b) - X_i with K = rand(D) and a, b the
///   individual's own largest and smallest coordinate, clamped; kept when strictly better.
///   `init` applies it once to every individual after initialisation (the paper's text);
///   `off` disables it.
/// - Stochastic centroid-guided exploration (`centroid`): the summer-resort move goes toward
///   one of six points drawn uniformly: XG, XL, Xshade, the population mean, the mean of q
///   random individuals (q uniform in {10..N}) and the mean of p random individuals (p uniform
///   in {2..5}). Off: COA's move toward Xshade.
/// - Adaptive competition (`competition`): Xnew_j = Xshade_j + CC (X_ij - X_zj) randn with
///   CC = (1 - t/T)^(2t/T) and z uniform in {1..N} per coordinate. Off: COA's rule.
/// With all three off MCOA draws the same random stream as COA and gives the same result.
///
/// Departures from the reference code, and why (beyond COA's, which apply here too):
/// - Small populations: q is drawn from {min(10, N)..N} and p from {2..5} capped at N, so
///   N >= 2 works (the reference needs N >= 10). Document: for N < 10 the fifth candidate is
///   the whole-population mean.
/// - In the reference an improvement found by the opposition step never reaches XG. That is
///   kept (option `opposition_updates_best`, default off), but the run always returns the
///   best point ever evaluated, so such an improvement is never lost.

#include "ompl_mcoa/optim/algorithms/COA.h"

namespace ompl_mcoa::optim
{
    class MCOA : public COA
    {
    public:
        enum class Opposition
        {
            EveryIteration,  ///< reference code: every iteration, probability 0.5 per individual
            InitOnly,        ///< paper text: once, after initialisation, for every individual
            Off
        };

        MCOA();

        Opposition opposition() const
        {
            return opposition_;
        }
        void setOpposition(Opposition o)
        {
            opposition_ = o;
        }
        bool centroidExploration() const
        {
            return centroid_;
        }
        void setCentroidExploration(bool on)
        {
            centroid_ = on;
        }
        bool adaptiveCompetition() const
        {
            return competition_;
        }
        void setAdaptiveCompetition(bool on)
        {
            competition_ = on;
        }
        bool oppositionUpdatesBest() const
        {
            return oppositionUpdatesBest_;
        }
        void setOppositionUpdatesBest(bool on)
        {
            oppositionUpdatesBest_ = on;
        }

    protected:
        void initialise(Context &ctx) override;
        void beforeIteration(Context &ctx) override;
        void prepareExploration(Context &ctx) override;
        void explore(Context &ctx, std::size_t i, double C, double *out) override;
        void compete(Context &ctx, std::size_t i, double *out) override;

    private:
        /// Opposition step over the individuals selected by `probability`.
        void oppose(Context &ctx, double probability);

        Opposition opposition_{Opposition::EveryIteration};
        bool centroid_{true};
        bool competition_{true};
        bool oppositionUpdatesBest_{false};
        std::vector<double> elite_;  ///< six candidate points, row by row
        std::vector<double> opp_, oppF_;
        std::vector<std::size_t> oppRows_;
    };
}  // namespace ompl_mcoa::optim
