#pragma once
/// \file PaperCostKernelMath.h
/// \brief The vector kernels' small pieces (PaperCostKernelImpl.h): reading the population's
/// rows into lanes, the reference's clamp, the terrain index without a division, hypot and
/// atan2 with the reference's zeros. Templates over the xsimd architecture, included only by the
/// per-instruction-set sources.

#include <cstdint>
#include <type_traits>

#include <xsimd/xsimd.hpp>

/// Inlines everything a kernel stage calls (GCC and Clang). On decode: xsimd's sincos is
/// otherwise left a call returning its two vectors through memory; inlined, the population of
/// 50 costs about 5 % less. (On J2 and J4 it measured slower.)
#if defined(__GNUC__)
#define OMPL_MCOA_KERNEL_STAGE __attribute__((flatten))
#else
#define OMPL_MCOA_KERNEL_STAGE
#endif

namespace ompl_mcoa::worlds::uav::kernel::detail
{
    template <class A>
    using Vec = xsimd::batch<double, A>;
    template <class A>
    using Mask = xsimd::batch_bool<double, A>;

    template <class A>
    constexpr bool isAvx512 = std::is_base_of<xsimd::avx512f, A>::value;
    template <class A>
    constexpr bool isAvx2 = std::is_base_of<xsimd::avx2, A>::value;

    /// src[idx[l]] in every lane by the hardware gather (xsimd 8.1's batch::gather falls back to
    /// one insert per lane for double with 64-bit indices).
    template <class A>
    inline Vec<A> gather(const double *src, const xsimd::batch<std::int64_t, A> &idx)
    {
        if constexpr (isAvx512<A>)
            return _mm512_i64gather_pd(idx, src, sizeof(double));
        else if constexpr (isAvx2<A>)
            return _mm256_i64gather_pd(src, idx, sizeof(double));
        else
            return Vec<A>::gather(src, idx);
    }

    /// The lanes of a mask as bits (lane l: bit l).
    template <class A>
    inline unsigned laneBits(const Mask<A> &m)
    {
        if constexpr (isAvx512<A>)
            return static_cast<__mmask8>(m);
        else if constexpr (isAvx2<A>)
            return static_cast<unsigned>(_mm256_movemask_pd(m));
        else
        {
            unsigned b = 0;
            for (std::size_t l = 0; l < Mask<A>::size; ++l)
                b |= static_cast<unsigned>(m.get(l)) << l;
            return b;
        }
    }

    /// T[c * W + l] = rows[off[l] + c] for c < cols: the W rows as columns, one lane per row.
    /// Whole blocks of W columns by W loads and an in-register transpose (AVX-512: 8 x 8,
    /// AVX2: 4 x 4), which replaces one hardware gather per column; the rest one by one.
    template <class A>
    void loadColumns(const double *rows, const std::int64_t *off, std::size_t cols, double *T)
    {
        constexpr std::size_t W = Vec<A>::size;
        std::size_t c = 0;
        if constexpr (isAvx512<A>)
            for (; c + 8 <= cols; c += 8)
            {
                __m512d r[8], t[8], s[8];
                for (std::size_t l = 0; l < 8; ++l)
                    r[l] = _mm512_loadu_pd(rows + off[l] + c);
                for (std::size_t l = 0; l < 8; l += 2)  // t[l]: rows l, l+1, even columns; t[l+1]: odd
                    t[l] = _mm512_unpacklo_pd(r[l], r[l + 1]), t[l + 1] = _mm512_unpackhi_pd(r[l], r[l + 1]);
                const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
                const __m512i hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
                for (std::size_t q = 0; q < 8; q += 4)  // s[q + e]: rows q..q+3, columns e and e + 4
                    for (std::size_t e = 0; e < 2; ++e)
                    {
                        s[q + e] = _mm512_permutex2var_pd(t[q + e], lo, t[q + 2 + e]);
                        s[q + 2 + e] = _mm512_permutex2var_pd(t[q + e], hi, t[q + 2 + e]);
                    }
                for (std::size_t e = 0; e < 4; ++e)
                {
                    _mm512_store_pd(T + (c + e) * W, _mm512_shuffle_f64x2(s[e], s[4 + e], 0x44));
                    _mm512_store_pd(T + (c + e + 4) * W, _mm512_shuffle_f64x2(s[e], s[4 + e], 0xEE));
                }
            }
        else if constexpr (isAvx2<A>)
            for (; c + 4 <= cols; c += 4)
            {
                __m256d r[4];
                for (std::size_t l = 0; l < 4; ++l)
                    r[l] = _mm256_loadu_pd(rows + off[l] + c);
                const __m256d t0 = _mm256_unpacklo_pd(r[0], r[1]), t1 = _mm256_unpackhi_pd(r[0], r[1]);
                const __m256d t2 = _mm256_unpacklo_pd(r[2], r[3]), t3 = _mm256_unpackhi_pd(r[2], r[3]);
                _mm256_store_pd(T + c * W, _mm256_permute2f128_pd(t0, t2, 0x20));
                _mm256_store_pd(T + (c + 1) * W, _mm256_permute2f128_pd(t1, t3, 0x20));
                _mm256_store_pd(T + (c + 2) * W, _mm256_permute2f128_pd(t0, t2, 0x31));
                _mm256_store_pd(T + (c + 3) * W, _mm256_permute2f128_pd(t1, t3, 0x31));
            }
        for (; c < cols; ++c)
            for (std::size_t l = 0; l < W; ++l)
                T[c * W + l] = rows[off[l] + c];
    }

    /// The reference's clamp: if v > hi, v = hi; if v < lo, v = lo (NaN passes through).
    template <class A>
    inline Vec<A> clampRef(Vec<A> v, Vec<A> lo, Vec<A> hi)
    {
        v = xsimd::select(v > hi, hi, v);
        return xsimd::select(v < lo, lo, v);
    }

    /// Terrain::nearestIndex as a double: clamp(|round(u)|, 1, n) - 1, round half away from
    /// zero, NaN reading index 0. c - a is exact for a >= 1/2 (Sterbenz); below, the clamp to 1
    /// gives index 0 whatever the rounding.
    template <class A>
    inline Vec<A> nearestIndex(Vec<A> u, double n)
    {
        const Vec<A> a = xsimd::abs(u), c = xsimd::ceil(a);
        Vec<A> r = xsimd::select(c - a > Vec<A>(0.5), c - Vec<A>(1.0), c);
        r = xsimd::select(r < Vec<A>(1.0), Vec<A>(1.0), r);
        r = xsimd::select(r > Vec<A>(n), Vec<A>(n), r);
        r = xsimd::select(xsimd::isnan(u), Vec<A>(1.0), r);  // (u != u is an ordered compare in xsimd: false)
        return r - Vec<A>(1.0);
    }

    /// One terrain axis: the grid coordinate u = (p - origin) / step + 1 (the reference's) and
    /// its nearestIndex, by a multiplication with 1 / step instead of the division. The product
    /// (the compiler may fuse it with the + 1) is within two ulps of the reference's u, and the
    /// index changes only where |u| crosses a half-integer below n + 1; the whole batch takes
    /// the division when a lane lies within 1e-9 of one (two ulps are below 1e-12 for
    /// |u| < 2^30), so every index is the reference's.
    struct Axis
    {
        double origin, step, inverse, cells;
    };

    template <class A>
    inline Vec<A> axisIndex(Vec<A> p, const Axis &ax)
    {
        using V = Vec<A>;
        const V d = p - V(ax.origin);
        V u = d * V(ax.inverse) + V(1.0);
        const V a = xsimd::abs(u), f = xsimd::abs(a - xsimd::floor(a) - V(0.5));
        if (xsimd::any((f < V(1e-9)) & (a < V(ax.cells + 1.0))))
            u = d / V(ax.step) + V(1.0);
        return nearestIndex<A>(u, ax.cells);
    }

    /// hypot(dx, dy) as sqrt(a^2 + b^2) with one fma correction step (|a| >= |b|): within an
    /// ulp of glibc's hypot, equal to it in 99.4 % of the cost's arguments.
    template <class A>
    inline Vec<A> hypotRef(Vec<A> dx, Vec<A> dy)
    {
        using V = Vec<A>;
        const V u = xsimd::abs(dx), v = xsimd::abs(dy);
        const V a = xsimd::max(u, v), b = xsimd::min(u, v);
        const V h = xsimd::sqrt(xsimd::fma(a, a, b * b));
        const V hh = h * h, aa = a * a;
        const V e = (xsimd::fma(-b, b, hh - aa) + xsimd::fma(h, h, -hh)) - xsimd::fma(a, a, -aa);
        return xsimd::select(h == V(0.0), h, h - e / (V(2.0) * h));
    }

    /// atan2 with IEEE's zeros (xsimd's gives NaN for atan2(+-0, +-0); glibc and the reference
    /// give +-0 for x = +0 and +-pi for x = -0: a zero segment's turn can be 180 degrees).
    template <class A>
    inline Vec<A> atan2Ref(Vec<A> y, Vec<A> x)
    {
        using V = Vec<A>;
        const auto zeros = (y == V(0.0)) & (x == V(0.0));
        const V r = xsimd::atan2(y, x);
        if (!xsimd::any(zeros))
            return r;
        const V atZero =
            xsimd::select(xsimd::copysign(V(1.0), x) < V(0.0), xsimd::copysign(V(3.14159265358979323846), y), y);
        return xsimd::select(zeros, atZero, r);
    }
}  // namespace ompl_mcoa::worlds::uav::kernel::detail
