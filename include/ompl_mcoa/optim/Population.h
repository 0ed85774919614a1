#pragma once
/// \file Population.h
/// \brief Shared mechanics of population-based algorithms, written once: storage, clamping,
/// greedy selection, ranking, centroids, random subsets, Levy flights, uniform initialisation.
/// Algorithm files hold only their update rules and call these.

#include <cstddef>
#include <limits>
#include <vector>

#include "ompl_mcoa/optim/Rng.h"

namespace ompl_mcoa::optim
{
    /// N individuals of dimension D stored row by row, with their fitness values.
    struct Population
    {
        std::size_t dim{0};
        std::vector<double> x;  ///< size() * dim values, row i at x[i * dim]
        std::vector<double> f;  ///< fitness of each row (+inf when not evaluated)

        Population() = default;
        Population(std::size_t n, std::size_t d) : dim(d), x(n * d, 0.0), f(n, std::numeric_limits<double>::infinity())
        {
        }

        std::size_t size() const
        {
            return f.size();
        }
        void resize(std::size_t n)
        {
            x.resize(n * dim, 0.0);
            f.resize(n, std::numeric_limits<double>::infinity());
        }
        double *row(std::size_t i)
        {
            return x.data() + i * dim;
        }
        const double *row(std::size_t i) const
        {
            return x.data() + i * dim;
        }

        /// Index of the smallest fitness (first one on ties; 0 when every value is +inf).
        std::size_t bestIndex() const;

        /// Copies row i into out (dim values).
        void copyRow(std::size_t i, double *out) const;
        void setRow(std::size_t i, const double *src, double fitness);
    };

    /// Clamps x[0..d) into [lo, hi] coordinate-wise (MATLAB's max(min(x, ub), lb)).
    void clamp(double *x, const std::vector<double> &lo, const std::vector<double> &hi);

    /// True when every coordinate lies in [lo, hi].
    bool inBounds(const double *x, const std::vector<double> &lo, const std::vector<double> &hi);

    /// Greedy selection: replaces row i by (xnew, fnew) when fnew < f[i] (strict). Returns
    /// whether it did.
    bool greedyReplace(Population &pop, std::size_t i, const double *xnew, double fnew);

    /// Indices of the population sorted by fitness, best first; ties keep index order.
    std::vector<std::size_t> rankByFitness(const std::vector<double> &f);

    /// out = mean of all rows.
    void centroid(const Population &pop, double *out);

    /// out = mean of the given rows.
    void centroid(const Population &pop, const std::vector<std::size_t> &rows, double *out);

    /// Fills every row uniformly in [lo, hi] (row by row, coordinate by coordinate: the draw
    /// order is part of the seeded behaviour).
    void uniformFill(Population &pop, Rng &rng, const std::vector<double> &lo, const std::vector<double> &hi);

    /// One uniform point in [lo, hi].
    void uniformPoint(Rng &rng, const std::vector<double> &lo, const std::vector<double> &hi, double *out);

    /// Levy-flight steps by Mantegna's algorithm with exponent beta (typically 1.5):
    /// out[j] = u / |v|^(1/beta), u ~ N(0, sigma_u^2), v ~ N(0, 1).
    void levyFlight(Rng &rng, double beta, double *out, std::size_t d);

    /// a + s * (b - a), coordinate-wise.
    inline double lerp(double a, double b, double s)
    {
        return a + s * (b - a);
    }

    /// Replaces every coordinate of x[0..d) outside [lo, hi] (or NaN) by a uniform draw in
    /// [lo_j, hi_j] (CPO's bound handling); coordinates inside are left alone. One draw per
    /// replaced coordinate, in coordinate order.
    void resampleOutOfBounds(double *x, const std::vector<double> &lo, const std::vector<double> &hi, Rng &rng);

    /// A standard Cauchy draw, tan(pi (u - 1/2)) with u ~ U[0, 1) (one uniform).
    double cauchy(Rng &rng);

    /// Index of the largest fitness (first one on ties), the "worst" individual.
    std::size_t worstIndex(const Population &pop);

    /// Reorders the rows of pop by fitness, best first (stable: ties keep their order), as
    /// MATLAB's [f, idx] = sort(f); X = X(idx, :).
    void sortByFitness(Population &pop);
}  // namespace ompl_mcoa::optim
