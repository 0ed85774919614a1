#pragma once
/// \file Turns.h
/// \brief Sine and cosine of 2 pi u for u in [0, 1), the angle as a fraction of a turn: the
/// crayfish foraging rule's cos(2 pi rand) - sin(2 pi rand) for a whole row at once.
///
/// Why not glibc's sin and cos: they were 70 % of MCOA's core time on a fitness whose values
/// change sign (the foraging branch Q > 2 draws two of them per coordinate), and a call per
/// value cannot be vectorised. Here the argument is reduced exactly (u minus the nearest
/// quarter turn, |t| <= 1/8), then sin and cos of 2 pi t come from their Taylor polynomials to
/// degree 17 and 16 (truncation below 1e-19 on |2 pi t| <= pi / 4), in loops the compiler
/// vectorises for the widest instruction set of the CPU, picked at run time. Every clone does the
/// same IEEE operations in the same order (no contraction into FMA), so a seed gives the same
/// bits on every x86-64 CPU. Within 2 ulp of the true value (tests/optim/test_turns.cpp), where
/// glibc's are within 1: the bits of a candidate differ from a glibc build's in the last place.

#include <cstddef>

namespace ompl_mcoa::optim
{
    /// sin(2 pi u) for u in [0, 1).
    double sinOfTurn(double u);

    /// cos(2 pi u) for u in [0, 1).
    double cosOfTurn(double u);

    /// out[j] = cos(2 pi u[2 j]) - sin(2 pi u[2 j + 1]) for j < n (u holds 2 n values in
    /// [0, 1)), each term as sinOfTurn and cosOfTurn give it.
    void cosMinusSinOfTurns(const double *u, std::size_t n, double *out);
}  // namespace ompl_mcoa::optim
