#pragma once
/// \file PSO.h
/// \brief Particle Swarm Optimization with a linearly decreasing inertia weight.
///
/// Papers: Y. Shi, R. Eberhart, "A modified particle swarm optimizer", IEEE ICEC 1998 (the
/// inertia weight), and "Parameter selection in particle swarm optimization", EP 1998 (w
/// decreasing linearly from 0.9 to 0.4). Global-best topology, synchronous update. There is no
/// PSO in the reference repository: this is the classical reference the issue asks for.
///
/// Update rules (iteration t of T; P_i the particle's best, G the swarm's best):
///   w = w_max - (w_max - w_min) (t-1)/(T-1)           (0.9 at t = 1, 0.4 at t = T)
///   v_ij <- w v_ij + c1 r1 (P_ij - x_ij) + c2 r2 (G_j - x_ij),  r1, r2 ~ U(0,1) per coordinate
///   v_ij clamped to [-vmax_j, vmax_j], vmax_j = vmax_fraction (ub_j - lb_j)
///   x_i <- clamp(x_i + v_i); evaluate the swarm as one batch; P_i <- x_i when strictly better;
///   G <- best P after the batch.
///
/// Choices (PSO has no single reference code; these are the commonly published defaults):
/// - c1 = c2 = 2 (Shi & Eberhart 1998), w 0.9 -> 0.4.
/// - vmax_fraction = 0.2 of each coordinate's range (Shi & Eberhart used Vmax as a tuning knob
///   and report that with w 0.9 -> 0.4 the result is insensitive to it; 0.2 is the common
///   choice in later implementations). 1 means "clamp to the full range".
/// - Initial velocities are zero (with w 0.9 the swarm gains speed in the first iterations).
/// - Positions leaving the box are clamped to it (the evaluator never sees a point outside);
///   the velocity is kept.
/// - With T = 1 the weight is w_max.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class PSO : public Algorithm
    {
    public:
        PSO();

    protected:
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        double wMax_{0.9}, wMin_{0.4}, c1_{2.0}, c2_{2.0}, vmaxFraction_{0.2};
        // pop_ holds the personal bests P_i and their values.
        std::vector<double> v_;      ///< velocities, row by row
        std::vector<double> x_, f_;  ///< current positions and their values
        std::size_t g_{0};           ///< index of the swarm's best in best_
    };
}  // namespace ompl_mcoa::optim
