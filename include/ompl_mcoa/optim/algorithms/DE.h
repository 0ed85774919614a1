#pragma once
/// \file DE.h
/// \brief Differential Evolution, DE/rand/1/bin.
///
/// Paper: R. Storn, K. Price, "Differential Evolution - A Simple and Efficient Heuristic for
/// Global Optimization over Continuous Spaces", Journal of Global Optimization 11, 1997. There
/// is no DE in the reference repository: this is the classical reference the issue asks for.
///
/// Update rules (one generation per iteration, built from the old population):
///   for each target x_i: r1, r2, r3 distinct and different from i (uniform);
///     v = x_r1 + F (x_r2 - x_r3)
///     jrand uniform in {0..D-1};  u_j = v_j if (rand < CR or j = jrand), else x_ij
///   the N trial vectors are clamped, evaluated as one batch, and u replaces x_i when
///   f(u) < f(x_i) (strictly smaller, as the paper states the selection).
/// Defaults F = 0.5, CR = 0.9 (the paper's recommended starting values).
///
/// Choices the paper leaves open:
/// - Bound handling: trial vectors are clamped to the box (the paper's test problems are
///   unconstrained; the core never evaluates a point outside the bounds).
/// - Needs r1, r2, r3 and i distinct: minPopulationSize() = 4.

#include <vector>

#include "ompl_mcoa/optim/Algorithm.h"

namespace ompl_mcoa::optim
{
    class DE : public Algorithm
    {
    public:
        DE();
        std::size_t minPopulationSize() const override
        {
            return 4;
        }

    protected:
        void iterate(Context &ctx) override;

    private:
        double F_{0.5}, CR_{0.9};
        std::vector<double> trial_, ftrial_;
    };
}  // namespace ompl_mcoa::optim
