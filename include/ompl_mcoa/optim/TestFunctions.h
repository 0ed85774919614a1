#pragma once
/// \file TestFunctions.h
/// \brief Classical benchmark functions, with optional shift so the optimum is not at the
/// origin (COA's foraging rule pulls toward the origin; a test only there would hide it).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ompl_mcoa/optim/Problem.h"

namespace ompl_mcoa::optim
{
    enum class TestFunction
    {
        Sphere,      ///< sum z^2, optimum 0 at z = 0
        Rosenbrock,  ///< sum 100(z_{j+1} - z_j^2)^2 + (z_j - 1)^2 with z = x - shift + 1; optimum 0 at x = shift
        Rastrigin,   ///< 10 D + sum z^2 - 10 cos(2 pi z), optimum 0 at z = 0
        Ackley,      ///< optimum 0 at z = 0
        Griewank,    ///< 1 + sum z^2 / 4000 - prod cos(z_j / sqrt(j)), optimum 0 at z = 0
        Schwefel226  ///< -sum z_j sin(sqrt |z_j|) (the usual negative form, on [-500, 500]^D):
                     ///< optimum -418.9829 D at z_j = 420.9687, negative wherever it is good
    };

    /// The function on [lo, hi]^dim with z = x - shift (shift of size dim, or empty for none).
    std::unique_ptr<FunctionProblem> makeTestProblem(TestFunction fn, std::size_t dim, double lo, double hi,
                                                     std::vector<double> shift = {});

    /// A deterministic shift vector in [-a, a]^dim (from a fixed seed), for reproducible tests.
    std::vector<double> testShift(std::size_t dim, double a, std::uint64_t seed = 12345);

    /// The raw function value at z (no shift).
    double evaluateTestFunction(TestFunction fn, const double *z, std::size_t dim);
}  // namespace ompl_mcoa::optim
