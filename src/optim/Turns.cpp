#include "ompl_mcoa/optim/Turns.h"

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace ompl_mcoa::optim
{
    namespace
    {
        constexpr double kTwoPi = 6.283185307179586476925286766559;
        constexpr double kRound = 0x1.8p52;  // x + kRound - kRound rounds x (|x| < 2^51) to an integer

        /// Taylor coefficients, highest degree first: sin x = x + x^3 P(x^2) with P's terms
        /// 1/17!, -1/15!, ..., -1/3!; cos x = 1 + x^2 Q(x^2) with Q's 1/16!, -1/14!, ..., -1/2!.
        constexpr double kSinTerms[] = {
            1.0 / 355687428096000.0, -1.0 / 1307674368000.0, 1.0 / 6227020800.0, -1.0 / 39916800.0,
            1.0 / 362880.0,          -1.0 / 5040.0,          1.0 / 120.0,        -1.0 / 6.0};
        constexpr double kCosTerms[] = {
            1.0 / 20922789888000.0, -1.0 / 87178291200.0, 1.0 / 479001600.0, -1.0 / 3628800.0,
            1.0 / 40320.0,          -1.0 / 720.0,         1.0 / 24.0,        -0.5};

        /// The polynomial with \p terms (highest degree first) at \p y, by Horner's rule.
        template <std::size_t N>
        inline double horner(const double (&terms)[N], double y)
        {
            double v = terms[0];
            for (std::size_t k = 1; k < N; ++k)
                v = v * y + terms[k];
            return v;
        }

        /// sin(2 pi u + q pi / 2) for u in [0, 1) and q in {0, 1}: the quarter turn k nearest to
        /// u is taken off exactly (u and k / 4 are multiples of 2^-53 within 1/8 of each other),
        /// and (k + q) mod 4 picks the sine or the cosine polynomial of the rest and its sign.
        inline double sinOfTurnShifted(double u, std::uint64_t q)
        {
            const double shifted = 4.0 * u + kRound;
            std::uint64_t bits;
            std::memcpy(&bits, &shifted, sizeof bits);
            const double k = shifted - kRound;
            const double x = (u - 0.25 * k) * kTwoPi;
            const double x2 = x * x;
            const double s = x + x * x2 * horner(kSinTerms, x2);
            const double c = 1.0 + x2 * horner(kCosTerms, x2);
            const std::uint64_t quadrant = (bits + q) & 3u;
            const double v = (quadrant & 1u) != 0 ? c : s;
            return (quadrant & 2u) != 0 ? -v : v;
        }
    }  // namespace

    double sinOfTurn(double u)
    {
        return sinOfTurnShifted(u, 0);
    }

    double cosOfTurn(double u)
    {
        return sinOfTurnShifted(u, 1);
    }

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__) &&               \
    !defined(__SANITIZE_THREAD__)
    __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
    void
    cosMinusSinOfTurns(const double *u, std::size_t n, double *out)
    {
        for (std::size_t j = 0; j < n; ++j)
            out[j] = sinOfTurnShifted(u[2 * j], 1) - sinOfTurnShifted(u[2 * j + 1], 0);
    }
}  // namespace ompl_mcoa::optim
