#pragma once
/// \file PaperCost.h
/// \brief The paper's UAV cost (Exp1 of arXiv 2503.02700, as its MATLAB code computes it) as
/// a problem for the optimizer core, so every optimizer of the registry can reproduce the
/// paper's table on the same objective.
///
/// Per UAV, 3n variables (n = waypoints, 8 in the paper): r_1..r_n, psi_1..psi_n, phi_1..phi_n.
/// Decoding (spherical steps from SPSO, Phung & Ha 2021): from P_0 = start,
///   x_i = clamp(x_{i-1} + r cos(psi) sin(phi), xmin, xmax)
///   y_i = clamp(y_{i-1} + r cos(psi) cos(phi), ymin, ymax)
///   z_i = clamp(z_{i-1} + r sin(psi), altitudeMin, altitudeMax)   (z above the terrain)
/// path = start, P_1..P_n, goal; z_abs = z + H.nearest(x, y) (the reference's round/clamp).
/// J1 = 3-D length; J2 = per (threat, segment): 0 beyond R + drone + danger, jInf inside
/// R + drone, the band depth in between (x-y distance only: the paper's cylinders are
/// infinite and this cost ignores a threat's z range); J3 = sum |z_i - (zmin+zmax)/2| over the
/// waypoints; J4 = turn and climb-angle changes above 45 degrees (the reference's zero-segment
/// fallback included). cost = w1 J1 + w2 J2 + w3 J3 + w4 J4; the UAVs' costs are summed.
///
/// The bounds are the reference's: r in [0, 2|goal - start|/n] (3-D, relative z), psi in
/// [-pi/4, pi/4], phi in [phi0 - pi/4, phi0 + pi/4], phi0 = atan2(dy, dx) (an angle from +x
/// although phi is a heading from +y: the reference's quirk, kept).
///
/// Departures from the reference: a NaN coordinate reads terrain index 1 instead of a random
/// one (only reachable with NaN input). Everything else is bit-for-bit the same formula; the
/// golden tests check 61 vectors from the reference under Octave to 1e-9.
///
/// fitness() allocates nothing and is thread-safe: the terrain table is shared and immutable.
/// With more than 64 threats, J2 visits only the threats bucketed near each segment (same
/// terms, summed in another order).
///
/// Vectorised: on a CPU with AVX2 and FMA (or AVX-512) the cost of many UAV paths is computed
/// at once, one path per SIMD lane (xsimd; a 5-UAV point is 5 lanes, a population of 50 is 250),
/// and batchFitness() takes whole populations. Every term is the scalar formula in the scalar
/// order; only sin, cos and atan2 come from xsimd instead of glibc (at most 1, 1 and 3 ulp apart
/// on these arguments) and hypot is an fma-corrected square root (within 1 ulp), which moves the
/// last bits. The AVX2 and AVX-512 kernels give the same bits; a CPU without AVX2 runs the scalar
/// code (glibc's functions). setKernel() chooses explicitly.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "ompl_mcoa/optim/Problem.h"
#include "ompl_mcoa/worlds/uav/World.h"

namespace ompl_mcoa::worlds::uav
{
    namespace kernel
    {
        struct Terms;  // src/worlds/uav/PaperCostKernel.h
    }

    /// J1..J4 and the weighted cost of one UAV (or their sums over UAVs).
    struct PaperCostTerms
    {
        double J1{0}, J2{0}, J3{0}, J4{0}, cost{0};
        unsigned collisions{0};  ///< (threat, segment) pairs inside R + drone (each adds jInf)
    };

    /// One decoded path point: x, y, altitude above the terrain and absolute altitude.
    struct PaperPathPoint
    {
        double x, y, zrel, zabs;
    };

    /// The implementation that evaluates PaperCost (see the file comment).
    enum class PaperCostKernel
    {
        Scalar,  ///< one path at a time, glibc's sin, cos and atan2
        Avx2,    ///< 4 paths at a time (AVX2 and FMA)
        Avx512   ///< 8 paths at a time (AVX-512 F, CD, DQ, BW)
    };

    /// "scalar", "avx2" or "avx512".
    const char *toString(PaperCostKernel k);

    class PaperCost : public optim::Problem
    {
    public:
        static constexpr unsigned maxWaypoints = 64;

        /// uavs = 0 takes world.uavs (5 for the paper: dimension 120); 1 gives dimension 24.
        explicit PaperCost(const World &world, unsigned uavs = 0);

        std::size_t dimension() const override
        {
            return lower_.size();
        }
        const std::vector<double> &lowerBounds() const override
        {
            return lower_;
        }
        const std::vector<double> &upperBounds() const override
        {
            return upper_;
        }
        double fitness(const double *x) const override;
        /// True with a vector kernel: then whole populations are one call.
        bool hasBatchFitness() const override
        {
            return kernel_ != PaperCostKernel::Scalar;
        }
        void batchFitness(const double *X, std::size_t n, double *out) const override;
        std::string name() const override;

        /// The widest kernel this CPU and build offer, and whether a given one is offered.
        static PaperCostKernel bestKernel();
        static bool kernelAvailable(PaperCostKernel k);
        /// Selects the kernel (default bestKernel()); throws std::invalid_argument naming the
        /// kernel when this CPU or build lacks it.
        void setKernel(PaperCostKernel k);
        PaperCostKernel kernel() const
        {
            return kernel_;
        }

        unsigned uavs() const
        {
            return uavs_;
        }
        unsigned waypoints() const
        {
            return n_;
        }
        std::size_t blockSize() const
        {
            return 3 * static_cast<std::size_t>(n_);
        }
        const World &world() const
        {
            return world_;
        }

        /// Terms of one UAV from its block of 3n variables.
        PaperCostTerms evaluateUav(const double *block) const;
        /// Terms of every UAV of x.
        std::vector<PaperCostTerms> evaluateAll(const double *x) const;
        /// Sums of the terms over the UAVs of x (cost = fitness(x)).
        PaperCostTerms evaluate(const double *x) const;

        /// The n + 2 decoded points of one UAV (start, waypoints, goal).
        std::vector<PaperPathPoint> decode(const double *block) const;

    private:
        /// Decodes into px..pa (n + 2 entries each); returns the number of points.
        std::size_t decodeInto(const double *block, double *px, double *py, double *pz, double *pa) const;
        /// The scalar kernel: the terms of one UAV (and its decoded points, when pts is given:
        /// x, y, relative z, absolute z in blocks of n + 2).
        kernel::Terms scalarUav(const double *block, double *pts) const;
        /// Terms of `count` consecutive UAV blocks by the selected kernel into out[0..count).
        void evaluatePaths(const double *paths, std::size_t count, kernel::Terms *out, double *pts) const;
        /// J2 of one decoded path over every pair or the buckets (the scalar code).
        void threatTerm(const double *px, const double *py, std::size_t N, double &J2, unsigned &collisions) const;

        World world_;
        const Terrain *terrain_;
        unsigned uavs_, n_;
        struct Threat
        {
            double x, y, collide, band;  // R + drone, R + drone + danger
        };
        std::vector<Threat> threats_;
        std::vector<double> cx_, cy_, collide_, band_;  // the same threats, one array per field
        std::vector<double> lower_, upper_;
        PaperCostKernel kernel_{PaperCostKernel::Scalar};

        // Above bucketThreshold threats, J2 looks only at threats in the buckets near each
        // segment (a uniform grid of threat centres); at or below it, every pair in the
        // reference's order.
        static constexpr std::size_t bucketThreshold = 64;
        void buildBuckets();
        std::size_t bucketCols_{0}, bucketRows_{0};
        double bucketSize_{1}, bucketX0_{0}, bucketY0_{0}, maxBand_{0};
        std::vector<std::size_t> bucketStart_, bucketThreat_;
    };
}  // namespace ompl_mcoa::worlds::uav
