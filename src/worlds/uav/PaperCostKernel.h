#pragma once
/// \file PaperCostKernel.h
/// \brief Internal to PaperCost: the paper's cost of many UAV paths at once, one path per SIMD
/// lane (xsimd), built once per instruction set (PaperCostAvx2.cpp, PaperCostAvx512.cpp) and
/// chosen at run time. Only plain data crosses this boundary, so that nothing compiled for a
/// wider instruction set is linked into code that runs without it.
///
/// Lane by lane the kernel performs the scalar code's operations in the scalar code's order
/// (decode, terrain lookup, J1, J2 threat outer and segment inner, J3, J4 with the reference's
/// zero-segment fallback), so every term equals the scalar one except for the last bits of
/// sin, cos, atan2 and hypot: xsimd's sin, cos and atan2 (at most 1, 1 and 3 ulp from glibc's
/// on the cost's arguments) and an fma-corrected hypot (within 1 ulp of glibc's). Where the
/// kernel departs from the scalar code's operations, the terms stay the same: the terrain
/// index by a multiplication with 1 / step, the division wherever the product could round to
/// another cell (axisIndex); J4's atan2s skipped where a tangent test proves the angle below
/// its limit in every lane (smoothness); a climb angle computed again instead of reused (same
/// inputs, same value); the line reject of J2 (threatTerm).

#include <cstddef>

namespace ompl_mcoa::worlds::uav::kernel
{
    /// J1..J4, the weighted cost and the collisions of one path.
    struct Terms
    {
        double J1, J2, J3, J4, cost;
        unsigned collisions;
    };

    /// Everything one path's cost reads, copied from the world (the arrays are PaperCost's).
    struct Setup
    {
        unsigned n;  ///< waypoints; a path has 3n variables and n + 2 points
        double sx, sy, sz, gx, gy, gz;
        double xmin, xmax, ymin, ymax, altMin, altMax, jInf, turnMax, climbMax;
        double wLength, wThreat, wAltitude, wSmoothness;
        const double *height;  ///< terrain heights, row by row
        std::size_t rows, cols;
        double tx0, ty0, tdx, tdy;
        std::size_t threats;  ///< threat count; cx, cy, collide, band hold one value each
        const double *cx, *cy, *collide, *band;
        /// Non-null when the threats are bucketed: J2 of one decoded path (baseline code).
        void (*bucketedJ2)(const void *cost, const double *px, const double *py, std::size_t N, double &J2,
                           unsigned &collisions);
        const void *cost;
    };

    /// Evaluates `count` paths stored one after another (3n doubles each) into out[0..count).
    /// points, when not null, receives each path's decoded points: 4 (n + 2) doubles per path,
    /// x, y, relative z and absolute z in blocks of n + 2.
    using Function = void (*)(const Setup &, const double *paths, std::size_t count, Terms *out, double *points);

    /// The kernel for AVX2 with FMA (4 lanes) and for AVX-512 (8 lanes); nullptr when not built.
    Function avx2Kernel();
    Function avx512Kernel();
}  // namespace ompl_mcoa::worlds::uav::kernel
