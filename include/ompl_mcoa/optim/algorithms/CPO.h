#pragma once
/// \file CPO.h
/// \brief Crested Porcupine Optimizer.
///
/// Paper: M. Abdel-Basset, R. Mohamed, M. Abouhawwash, "Crested Porcupine Optimizer: A new
/// nature-inspired metaheuristic", Knowledge-Based Systems 284, 2024.
/// Reference code: coedv-hub/MCOA, CPO.m.
///
/// Update rules (iteration t = 0..T-1, 0-based as in the reference; G the best so far;
/// r, r1, r2, r3 uniform indices into the active population, may equal i; r2' = U(0,1) drawn
/// once per iteration; U1 = (U(0,1)^D > U(0,1)) a random binary vector; fresh draws otherwise):
/// - U(0,1) < U(0,1): exploration
///     U(0,1) < U(0,1): first defence   y = (X_i + X_r)/2;  X_i = X_i + randn |2 rand G - y|
///     otherwise:       second defence  y = (X_i + X_r1)/2;
///                                      X_i = U1 X_i + (1-U1)(y + rand (X_r2 - X_r3))
/// - otherwise: exploitation, gamma = 2 rand (1 - t/T)^(t/T), delta in {-1,+1}^D,
///   S = exp(f_i / (sum_k f_k + eps)) (all N fitness values, as the reference),
///     rand < Tf:  third defence   X_i = (1-U1) X_i + U1 (X_r1 + S (X_r2 - X_r3) - rand delta gamma S)
///     otherwise:  fourth defence  F = rand(D) S (X_r - X_i);
///                                 X_i = G + (alpha (1-r2') + r2')(delta G - X_i) - rand delta gamma F
/// Coordinates outside the bounds are redrawn uniformly (resampleOutOfBounds). Each porcupine is
/// evaluated right after its move (sequential: later porcupines see the updated population and
/// G) and kept when not worse (f_new <= f_i); G is updated on f_new <= f_G.
/// Cyclic population reduction (Eq. in Sec. 3.5), cycle length T / cycles:
///   N_t = floor(N_min + (N - N_min)(1 - (t mod (T/cycles)) / (T/cycles))), N_min = round(0.8 N).
/// Only the first N_t porcupines move in iteration t; the others are kept, frozen, and return
/// when N_t grows again (the reference does the same), so population() always has N rows and
/// an iteration costs N_t evaluations, between N_min and N.
///
/// Departures from the reference code, and why:
/// - delta: the reference writes `U2 = rand(1,dim) < 0.5*2-1`, which MATLAB reads as
///   rand < 0, so U2 = delta = 0: the third and fourth defences lose their delta terms and the
///   fourth becomes G - k X_i. The paper's delta is a random sign; that is the default here.
///   reference_delta = true reproduces delta = 0.
/// - Population reduction: the reference computes rem(t, T/cycles)/T/cycles, i.e. divides by
///   T * cycles instead of T / cycles, so with cycles = 2 the population only shrinks from N to
///   about N - 0.25 (N - N_min) (30 -> 28); it also applies the size computed from t to
///   iteration t + 1. Default here: the paper's formula. reference_shrink = true reproduces both.
/// - The reference loop runs t = 0..T (T + 1 iterations); here t = 0..T-1 (T iterations).
/// - Initialisation as the core's (evaluated as one batch); the reference evaluates the same
///   points one by one.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class CPO : public Algorithm
    {
    public:
        CPO();

        /// Porcupines that move in iteration t (0-based) of a T-iteration schedule, for a
        /// population of n (exposed for tests).
        std::size_t activeSize(std::size_t n, std::size_t t, std::size_t T) const;

    protected:
        void initialise(Context &ctx) override;
        void iterate(Context &ctx) override;

    private:
        void move(Context &ctx, std::size_t i, std::size_t active, double t, double r2, double *out);

        double minRatio_{0.8}, alpha_{0.2}, tf_{0.8};
        std::size_t cycles_{2};
        bool referenceDelta_{false}, referenceShrink_{false};
        std::vector<double> g_, xnew_, u1_, delta_;
        double fg_{0.0};
    };
}  // namespace ompl_mcoa::optim
