#pragma once
/// \file PaperCostKernelImpl.h
/// \brief The body of the vector kernels of PaperCostKernel.h, a template over the xsimd
/// architecture; included only by the per-instruction-set sources, each compiled with its own
/// flags (every instantiation's name carries its architecture, so none is shared).

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include <xsimd/xsimd.hpp>

#include "PaperCostKernel.h"
#include "PaperCostKernelMath.h"

namespace ompl_mcoa::worlds::uav::kernel::detail
{
    constexpr std::size_t kMaxPoints = 66;  // PaperCost::maxWaypoints + 2
    constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

    template <class A>
    struct Lanes
    {
        static constexpr std::size_t W = Vec<A>::size;
        alignas(64) double px[kMaxPoints * W], py[kMaxPoints * W], pz[kMaxPoints * W], pa[kMaxPoints * W];
    };

    /// The flat terrain index of W points, stored in idx[0..W).
    template <class A>
    inline void terrainIndex(const Axis &rows, const Axis &cols, Vec<A> x, Vec<A> y, std::int64_t *idx)
    {
        using V = Vec<A>;
        using I = xsimd::batch<std::int64_t, A>;
        const V magic(0x1p52);
        // Both below 2^31, the flat index below 2^52: exact in a double, read as an integer.
        const V flat = axisIndex<A>(y, rows) * V(cols.cells) + axisIndex<A>(x, cols) + magic;
        (xsimd::bitwise_cast<I>(flat) - xsimd::bitwise_cast<I>(magic)).store_aligned(idx);
    }

    /// Decodes W paths (lane l reads paths + off[l]) into L: start, n spherical steps, goal, and
    /// the absolute altitude over the nearest terrain grid point. The variables are read as
    /// columns (loadColumns), the heights by scalar loads from the indices.
    template <class A>
    OMPL_MCOA_KERNEL_STAGE void decode(const Setup &s, const double *paths, const std::int64_t *off, Lanes<A> &L)
    {
        using V = Vec<A>;
        constexpr std::size_t W = V::size;
        const std::size_t n = s.n, N = n + 2;
        alignas(64) double T[3 * (kMaxPoints - 2) * W];
        loadColumns<A>(paths, off, 3 * n, T);
        const Axis rows{s.ty0, s.tdy, 1.0 / s.tdy, static_cast<double>(s.rows)};
        const Axis cols{s.tx0, s.tdx, 1.0 / s.tdx, static_cast<double>(s.cols)};
        V x(s.sx), y(s.sy), z(s.sz);
        x.store_aligned(L.px), y.store_aligned(L.py), z.store_aligned(L.pz);
        alignas(64) std::int64_t idx[kMaxPoints * W];
        terrainIndex<A>(rows, cols, x, y, idx);
        const V xmin(s.xmin), xmax(s.xmax), ymin(s.ymin), ymax(s.ymax), zmin(s.altMin), zmax(s.altMax);
        // The sines and cosines first, in a loop of their own: independent of one another, they
        // overlap there; inside the chain of positions they did not (about 5 % of the batch).
        alignas(64) double SC[4 * (kMaxPoints - 2) * W];
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto p = xsimd::sincos(V::load_aligned(T + (n + i) * W));      // psi: (sin, cos)
            const auto f = xsimd::sincos(V::load_aligned(T + (2 * n + i) * W));  // phi
            p.first.store_aligned(SC + 4 * i * W), p.second.store_aligned(SC + (4 * i + 1) * W);
            f.first.store_aligned(SC + (4 * i + 2) * W), f.second.store_aligned(SC + (4 * i + 3) * W);
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            const V r = V::load_aligned(T + i * W), sinPsi = V::load_aligned(SC + 4 * i * W);
            const V cosPsi = V::load_aligned(SC + (4 * i + 1) * W), sinPhi = V::load_aligned(SC + (4 * i + 2) * W);
            const V cosPhi = V::load_aligned(SC + (4 * i + 3) * W);
            x = clampRef(x + r * cosPsi * sinPhi, xmin, xmax);
            y = clampRef(y + r * cosPsi * cosPhi, ymin, ymax);
            z = clampRef(z + r * sinPsi, zmin, zmax);
            x.store_aligned(L.px + (i + 1) * W), y.store_aligned(L.py + (i + 1) * W),
                z.store_aligned(L.pz + (i + 1) * W);
            terrainIndex<A>(rows, cols, x, y, idx + (i + 1) * W);
        }
        x = V(s.gx), y = V(s.gy), z = V(s.gz);
        x.store_aligned(L.px + (N - 1) * W), y.store_aligned(L.py + (N - 1) * W), z.store_aligned(L.pz + (N - 1) * W);
        terrainIndex<A>(rows, cols, x, y, idx + (N - 1) * W);
        // Scalar loads: here 5 % faster in all than hardware gathers of the scattered heights.
        for (std::size_t k = 0; k < N * W; ++k)
            L.pa[k] = s.height[idx[k]];
        for (std::size_t k = 0; k < N; ++k)
            (V::load_aligned(L.pz + k * W) + V::load_aligned(L.pa + k * W)).store_aligned(L.pa + k * W);
    }

    /// J2 by every (threat, segment) pair, threats outer and segments inner as the reference
    /// sums them. Two exact rejects first (every lane out: next pair): the segment's box grown by
    /// the band (the scalar code's), then the distance to the segment's line (with a 1e-12
    /// margin, so no pair within the band is lost). Then geometry::pointSegmentDistance lane by
    /// lane with the same operations (hypot by hypotRef), each case computed only when a lane
    /// needs it, and the band term.
    template <class A>
    void threatTerm(const Setup &s, const Lanes<A> &L, double *J2out, unsigned *collOut)
    {
        using V = Vec<A>;
        constexpr std::size_t W = V::size;
        const std::size_t S = s.n + 1;  // segments
        struct Segment
        {
            V ax, ay, bx, by, abx, aby, dab, dab2, lox, hix, loy, hiy;
        };
        Segment seg[kMaxPoints];
        const V zero(0.0), one(1.0), jInf(s.jInf), margin(1.0 + 1e-12);
        for (std::size_t j = 0; j < S; ++j)
        {
            Segment &g = seg[j];
            g.ax = V::load_aligned(L.px + j * W), g.bx = V::load_aligned(L.px + (j + 1) * W);
            g.ay = V::load_aligned(L.py + j * W), g.by = V::load_aligned(L.py + (j + 1) * W);
            g.abx = g.bx - g.ax, g.aby = g.by - g.ay;
            const V len2 = g.abx * g.abx + g.aby * g.aby;
            g.dab = xsimd::sqrt(len2), g.dab2 = len2 * margin;
            g.lox = xsimd::min(g.ax, g.bx), g.hix = xsimd::max(g.ax, g.bx);
            g.loy = xsimd::min(g.ay, g.by), g.hiy = xsimd::max(g.ay, g.by);
        }
        V J2 = zero, coll = zero;
        for (std::size_t t = 0; t < s.threats; ++t)
        {
            const V cx(s.cx[t]), cy(s.cy[t]), band(s.band[t]), collide(s.collide[t]), band2(s.band[t] * s.band[t]);
            for (std::size_t j = 0; j < S; ++j)
            {
                const Segment &g = seg[j];
                auto out = (cx < g.lox - band) | (cx > g.hix + band) | (cy < g.loy - band) | (cy > g.hiy + band);
                if (xsimd::all(out))
                    continue;
                const V cross = g.abx * (cy - g.ay) - g.aby * (cx - g.ax);
                out = out | ((cross * cross > band2 * g.dab2) & (g.dab != zero));
                if (xsimd::all(out))
                    continue;
                const V dotB = (g.ax - g.bx) * (cx - g.bx) + (g.ay - g.by) * (cy - g.by);
                const V dotA = g.abx * (cx - g.ax) + g.aby * (cy - g.ay);
                const auto perpendicular = (dotB * dotA >= zero) & (g.dab != zero);
                const auto inside = !out;
                V dist = xsimd::abs(cross) / g.dab;
                if (xsimd::any(inside & !perpendicular))
                {
                    const V toA = hypotRef<A>(g.ax - cx, g.ay - cy);
                    const V ends = xsimd::min(toA, hypotRef<A>(g.bx - cx, g.by - cy));
                    dist = xsimd::select(perpendicular, dist, xsimd::select(g.dab == zero, toA, ends));
                }
                const auto counts = inside & (dist <= band);
                const auto hit = counts & (dist < collide);
                J2 = J2 + xsimd::select(counts, xsimd::select(hit, jInf, band - dist), zero);
                coll = coll + xsimd::select(hit, one, zero);
            }
        }
        alignas(64) double c[W];
        J2.store_aligned(J2out), coll.store_aligned(c);
        for (std::size_t l = 0; l < W; ++l)
            collOut[l] = static_cast<unsigned>(c[l]);
    }

    /// The tangent below which a turn or a climb-angle change is surely under limitDeg: tan of
    /// min(limitDeg, 89) less 1e-9 of it and 1e-9 degrees, far more than the rounding of the
    /// angles (a few ulps of 180 degrees) and of the tangent test's products (a few ulps of
    /// 1 radian). Off (-1: no angle passes) for limits of 1e-6 degrees or less.
    inline double gentleTangent(double limitDeg)
    {
        if (!(limitDeg > 1e-6))
            return -1.0;
        const double a = limitDeg < 89.0 ? limitDeg : 89.0;
        return std::tan((a * (1 - 1e-9) - 1e-9) / kDegPerRad);
    }

    /// The atan2 of the kernels' J4.
    template <class A>
    inline Vec<A> angle(Vec<A> y, Vec<A> x)
    {
        return atan2Ref<A>(y, x);
    }

    /// J4 as geometry::smoothness: per interior node the turn and the climb-angle change, a
    /// zero x-y segment replaced by the nearest non-zero one before (incoming) or after
    /// (outgoing; the last segment when none). Two shortcuts leave every term unchanged: a node
    /// where every lane's turn is surely below turnMax (gentleTangent; |s1 x s2| <= t s1 . s2)
    /// has no turn atan2, and one where every lane's climb-angle change is surely below climbMax
    /// has no climb atan2s: the change is the angle between (h1, dz1) and (h2, dz2), whose
    /// tangent is (h1 dz2 - dz1 h2) / (h1 h2 + dz1 dz2).
    template <class A>
    Vec<A> smoothness(const Setup &s, const Lanes<A> &L, double turnTangent, double climbTangent)
    {
        using V = Vec<A>;
        constexpr std::size_t W = V::size;
        const std::size_t N = s.n + 2, S = N - 1;
        const V zero(0.0), deg(kDegPerRad);
        // Segment k = point k to k + 1 (x-y components, length); s2 the outgoing one at node i:
        // the first non-zero of segments i + 1 .. S - 1, else segment S - 1.
        V sx[kMaxPoints], sy[kMaxPoints], sh[kMaxPoints], s2x[kMaxPoints], s2y[kMaxPoints], s2h[kMaxPoints];
        Mask<A> nz[kMaxPoints];
        for (std::size_t k = 0; k < S; ++k)
        {
            sx[k] = V::load_aligned(L.px + (k + 1) * W) - V::load_aligned(L.px + k * W);
            sy[k] = V::load_aligned(L.py + (k + 1) * W) - V::load_aligned(L.py + k * W);
            sh[k] = xsimd::sqrt(sx[k] * sx[k] + sy[k] * sy[k]);
            nz[k] = (sx[k] != zero) | (sy[k] != zero);
        }
        s2x[S - 2] = sx[S - 1], s2y[S - 2] = sy[S - 1], s2h[S - 2] = sh[S - 1];
        for (std::size_t i = S - 2; i-- > 0;)
        {
            s2x[i] = xsimd::select(nz[i + 1], sx[i + 1], s2x[i + 1]);
            s2y[i] = xsimd::select(nz[i + 1], sy[i + 1], s2y[i + 1]);
            s2h[i] = xsimd::select(nz[i + 1], sh[i + 1], s2h[i + 1]);
        }
        const V turnMax(s.turnMax), climbMax(s.climbMax);
        const V turnTan(turnTangent), climbTan(climbTangent);
        V J4 = zero, s1x = sx[0], s1y = sy[0], s1h = sh[0], prevClimb2 = zero;
        bool havePrev = false;  // prevClimb2 is node i - 1's climb2
        for (std::size_t i = 0; i + 2 < N; ++i)
        {
            // Incoming at node i: the last non-zero of segments 0 .. i, else segment 0.
            if (i > 0)
                s1x = xsimd::select(nz[i], sx[i], s1x), s1y = xsimd::select(nz[i], sy[i], s1y),
                s1h = xsimd::select(nz[i], sh[i], s1h);
            const V zb = V::load_aligned(L.pa + (i + 1) * W);
            const V dz1 = zb - V::load_aligned(L.pa + i * W), dz2 = V::load_aligned(L.pa + (i + 2) * W) - zb;
            const V cr = xsimd::abs(s1x * s2y[i] - s1y * s2x[i]), dt = s1x * s2x[i] + s1y * s2y[i];
            const auto gentleTurn = (dt > zero) & (cr <= turnTan * dt);
            if (!xsimd::all(gentleTurn))
            {
                const V turn = xsimd::abs(deg * angle<A>(cr, dt));
                J4 = J4 + xsimd::select((turn > turnMax) & !gentleTurn, turn, zero);
            }
            const V h2 = s2h[i], C = s1h * dz2 - dz1 * h2, D = s1h * h2 + dz1 * dz2;
            if (xsimd::all((D > zero) & (xsimd::abs(C) <= climbTan * D)))
            {
                havePrev = false;
                continue;
            }
            // Node i - 1's climb2 had node i's climb1 inputs where segment i is non-zero.
            const V climb1 = havePrev && xsimd::all(nz[i]) ? prevClimb2 : deg * angle<A>(dz1, s1h);
            const V climb2 = deg * angle<A>(dz2, h2);
            prevClimb2 = climb2, havePrev = true;
            const V dc = xsimd::abs(climb2 - climb1);
            J4 = J4 + xsimd::select(dc > climbMax, dc, zero);
        }
        return J4;
    }

    /// The kernel: W paths at a time, the last group padded with copies of the last path.
    template <class A>
    void evaluatePaths(const Setup &s, const double *paths, std::size_t count, Terms *out, double *points)
    {
        using V = Vec<A>;
        constexpr std::size_t W = V::size;
        const std::size_t n = s.n, N = n + 2, stride = 3 * n;
        Lanes<A> L;
        const V zero(0.0), jInf(s.jInf), mid((s.altMax + s.altMin) / 2);
        const double turnTan = gentleTangent(s.turnMax), climbTan = gentleTangent(s.climbMax);
        for (std::size_t base = 0; base < count; base += W)
        {
            alignas(64) std::int64_t off[W];
            for (std::size_t l = 0; l < W; ++l)
                off[l] = static_cast<std::int64_t>((base + l < count ? base + l : count - 1) * stride);
            decode<A>(s, paths, off, L);
            V J1 = zero, J3 = zero;
            for (std::size_t k = 0; k + 1 < N; ++k)
            {
                const V dx = V::load_aligned(L.px + (k + 1) * W) - V::load_aligned(L.px + k * W);
                const V dy = V::load_aligned(L.py + (k + 1) * W) - V::load_aligned(L.py + k * W);
                const V dz = V::load_aligned(L.pa + (k + 1) * W) - V::load_aligned(L.pa + k * W);
                J1 = J1 + xsimd::sqrt(dx * dx + dy * dy + dz * dz);
            }
            for (std::size_t i = 1; i + 1 < N; ++i)
            {
                const V z = V::load_aligned(L.pz + i * W);
                J3 = J3 + xsimd::select(z < zero, jInf, xsimd::abs(z - mid));
            }
            alignas(64) double j1[W], j3[W], j4[W], J2[W];
            unsigned coll[W];
            J1.store_aligned(j1), J3.store_aligned(j3), smoothness<A>(s, L, turnTan, climbTan).store_aligned(j4);
            const std::size_t lanes = count - base < W ? count - base : W;
            if (s.bucketedJ2)
            {
                double px[kMaxPoints], py[kMaxPoints];
                for (std::size_t l = 0; l < lanes; ++l)
                {
                    J2[l] = 0, coll[l] = 0;
                    for (std::size_t k = 0; k < N; ++k)
                        px[k] = L.px[k * W + l], py[k] = L.py[k * W + l];
                    s.bucketedJ2(s.cost, px, py, N, J2[l], coll[l]);
                }
            }
            else
                threatTerm<A>(s, L, J2, coll);
            for (std::size_t l = 0; l < lanes; ++l)
            {
                Terms &t = out[base + l];
                t.J1 = j1[l], t.J2 = J2[l], t.J3 = j3[l], t.J4 = j4[l], t.collisions = coll[l];
                t.cost = s.wLength * t.J1 + s.wThreat * t.J2 + s.wAltitude * t.J3 + s.wSmoothness * t.J4;
                if (!points)
                    continue;
                double *p = points + (base + l) * 4 * N;
                for (std::size_t k = 0; k < N; ++k)
                    p[k] = L.px[k * W + l], p[N + k] = L.py[k * W + l], p[2 * N + k] = L.pz[k * W + l],
                    p[3 * N + k] = L.pa[k * W + l];
            }
        }
    }
}  // namespace ompl_mcoa::worlds::uav::kernel::detail
