#pragma once
/// \file GOOSE.h
/// \brief GOOSE algorithm (goose-flock behaviour while resting and foraging).
///
/// Paper: R. K. Hamad, T. A. Rashid, "GOOSE algorithm: a powerful optimization tool for
/// real-world engineering challenges and beyond", Evolving Systems 15, 2024.
/// Reference code: coedv-hub/MCOA, GOOSE.m.
///
/// Update rules (iteration t of T), per goose i, with fresh draws
///   rnd ~ U(0,1), coe = min(U(0,1), 0.17), S_W uniform integer in {5..25} (stone weight),
///   T_o_A_O, T_o_A_S ~ U(0,1)^D (times of arrival of the object and of the sound),
///   T_T = mean(T_o_A_S), T_A = T_T / 2, D_G = 0.5 * 343.2 * T_o_A_S (Eqs. 3.1-3.5, 3.7-3.8):
/// - rnd >= 0.5 (exploitation, the guard goose holding a stone):
///     S_W >= 12:  X_i = T_o_A_O sqrt(S_W)/9.81 + D_G T_A^2               (Eqs. 3.6, 3.9)
///     S_W <  12:  X_i = (T_o_A_O S_W/9.81) .* D_G T_A^2 coe              (Eqs. 3.10, 3.11)
/// - rnd <  0.5 (exploration, awakening without the stone):
///     M_T = min(M_T, T_T) over the run, alpha = 2 - (t-1)/(T/2),
///     X_i = randn(D) M_T alpha + X_best                                  (Eqs. 3.12, 3.13)
/// No greedy selection: every new position is clamped and evaluated (one batch per iteration).
/// X_best is the best point evaluated so far (the evaluator's).
/// Note the rules are not scale-free: Eqs. 3.9 / 3.11 give absolute positions in about
/// [0, 11] and Eq. 3.13 steps of about M_T alpha <= 2, whatever the bounds. That is the paper.
///
/// Departures from the reference code, and why:
/// - Branch selection. The reference tests `if S_W >= 12` on the whole stored column S_W(1:i)
///   (rows of earlier iterations included), which MATLAB reads as "all elements": after the
///   first few geese of the first iteration it is practically never true, so Eq. 3.9 almost
///   never fires; and its Eq. 3.11 sits behind `elseif pro <= 0.2` inside `if pro > 0.2`, so it
///   never fires. In effect an exploiting goose stays where it is (and is evaluated again).
///   Default here: the paper's per-goose rule above (no `pro`). Parameter
///   reference_branches = true reproduces the reference: pro ~ U(0,1) is drawn first; Eq. 3.9
///   fires when pro > 0.2 and every stored S_W is >= 12; otherwise the goose does not move.
/// - The reference evaluates at the top of each iteration, so the last iteration's moves are
///   never evaluated; here the initial population is evaluated once, then every iteration's
///   moves (N + N T evaluations instead of N T).
/// - Random draws that the chosen branch does not use are still drawn (fixed draw order).

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class GOOSE : public Algorithm
    {
    public:
        GOOSE();

    protected:
        void reset() override;
        void iterate(Context &ctx) override;

    private:
        bool referenceBranches_{false};
        double mt_{0.0};                 ///< M_T, the smallest T_T seen in exploration
        std::vector<int> stoneWeights_;  ///< reference mode: the stored S_W column
        std::vector<double> xnew_, fnew_, toao_, toas_;
    };
}  // namespace ompl_mcoa::optim
