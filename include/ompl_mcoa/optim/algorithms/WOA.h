#pragma once
/// \file WOA.h
/// \brief Whale Optimization Algorithm.
///
/// Paper: S. Mirjalili, A. Lewis, "The Whale Optimization Algorithm", Advances in Engineering
/// Software 95, 51-67, 2016. Reference code: coedv-hub/MCOA, Exp1_UAV path planning/WOA.m
/// (Mirjalili's published code).
///
/// Update rules for whale i at iteration t (a = 2 - 2(t-1)/T, A = 2 a r1 - a, C = 2 r2,
/// p and l drawn once per whale, l uniform in [a2, 1] with a2 = -1 - (t-1)/T, X* the leader):
/// - p < 0.5, |A| >= 1 (search for prey):  X_ij = Xr_j - A |C Xr_j - X_ij|, Xr a random whale
/// - p < 0.5, |A| < 1 (encircling):         X_ij = X*_j - A |C X*_j - X_ij|
/// - p >= 0.5 (bubble-net spiral):          X_ij = |X*_j - X_ij| e^(b l) cos(2 pi l) + X*_j, b = 1
/// There is no greedy selection: the whales move, are clamped and evaluated (one batch of N per
/// iteration), and the leader X* takes any strictly better whale.
///
/// Departures from the reference code, and why:
/// - The reference evaluates at the top of its loop, so its T-th (last) move is never
///   evaluated: N T evaluations for T iterations, the initial population included. Here the
///   initial population is evaluated by initialise() and every iteration's move is evaluated,
///   so T iterations cost N (T + 1). The schedule of a, a2 is the reference's (a = 2 at the
///   first move, 2/T at the last).
/// Kept from the reference although the paper reads otherwise: the random whale Xr is drawn
/// anew for every coordinate (the paper draws one per whale), l lies in [a2, 1] rather than
/// [-1, 1], and whales move in place, so a whale drawn as Xr may already have moved in this
/// iteration.
/// Any N >= 1 works (a lone whale is its own random whale), so minPopulationSize() is 1.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class WOA : public Algorithm
    {
    public:
        WOA();

    protected:
        void reset() override;
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        void updateLeader(std::size_t i);

        double b_{1.0};
        double spiral_{0.5};
        std::vector<double> leader_;
        double leaderF_{0.0};
    };
}  // namespace ompl_mcoa::optim
