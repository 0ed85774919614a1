#include "ompl_mcoa/optim/Rng.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace ompl_mcoa::optim
{
    namespace
    {
        // MT19937-64 (Matsumoto and Nishimura 2000; the constants of std::mt19937_64).
        constexpr std::size_t kN = 312, kM = 156;
        constexpr std::uint64_t kMatrix = 0xB5026F5AA96619E9ULL, kUpper = 0xFFFFFFFF80000000ULL, kLower = 0x7FFFFFFFULL;

        inline std::uint64_t twist(std::uint64_t a, std::uint64_t b, std::uint64_t c)
        {
            const std::uint64_t y = (a & kUpper) | (b & kLower);
            return c ^ (y >> 1) ^ ((0 - (y & 1)) & kMatrix);
        }

        /// One twist of the state and the tempered block, in three loops with no dependence
        /// between iterations closer than kM words (vectorisable); cloned per instruction set.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__) &&               \
    !defined(__SANITIZE_THREAD__)
        __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
        void
        twistAndTemper(std::uint64_t *mt, std::uint64_t *out)
        {
            for (std::size_t i = 0; i < kN - kM; ++i)
                mt[i] = twist(mt[i], mt[i + 1], mt[i + kM]);
            for (std::size_t i = kN - kM; i < kN - 1; ++i)
                mt[i] = twist(mt[i], mt[i + 1], mt[i + kM - kN]);
            mt[kN - 1] = twist(mt[kN - 1], mt[0], mt[kM - 1]);
            for (std::size_t i = 0; i < kN; ++i)
            {
                std::uint64_t z = mt[i];
                z ^= (z >> 29) & 0x5555555555555555ULL;
                z ^= (z << 17) & 0x71D67FFFEDA60000ULL;
                z ^= (z << 37) & 0xFFF7EEE000000000ULL;
                z ^= z >> 43;
                out[i] = z;
            }
        }

        /// out[i] = (w[i] >> 11) 2^-53, exactly as uniform() converts it, in a loop without a
        /// 64-bit integer conversion (which AVX2 and AVX-512F lack): the 53 bits as a high part
        /// below 2^21 and a low one below 2^32, each made a double by setting the exponent of
        /// 2^52 and subtracting 2^52; their sum is exact.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__) &&               \
    !defined(__SANITIZE_THREAD__)
        __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
        void
        toUnitDoubles(const std::uint64_t *w, std::size_t n, double *out)
        {
            constexpr std::uint64_t kExponent = 0x4330000000000000ULL;  // the bits of 2^52
            constexpr double kTwo52 = 0x1.0p52;
            for (std::size_t i = 0; i < n; ++i)
            {
                const std::uint64_t v = w[i] >> 11;
                const std::uint64_t hiBits = (v >> 32) | kExponent, loBits = (v & 0xFFFFFFFFULL) | kExponent;
                double hi, lo;
                std::memcpy(&hi, &hiBits, sizeof hi);
                std::memcpy(&lo, &loBits, sizeof lo);
                out[i] = ((hi - kTwo52) * 0x1.0p32 + (lo - kTwo52)) * 0x1.0p-53;
            }
        }
    }  // namespace

    void Rng::seed(std::uint64_t s)
    {
        state_[0] = s;
        for (std::size_t i = 1; i < kN; ++i)
            state_[i] = 6364136223846793005ULL * (state_[i - 1] ^ (state_[i - 1] >> 62)) + i;
        pos_ = kWords;
        hasSpare_ = false;
    }

    void Rng::uniform(double *out, std::size_t n)
    {
        while (n > 0)
        {
            if (pos_ == kWords)
                refill();
            const std::size_t m = std::min(n, kWords - pos_);
            toUnitDoubles(block_ + pos_, m, out);
            pos_ += m;
            out += m;
            n -= m;
        }
    }

    void Rng::refill()
    {
        twistAndTemper(state_, block_);
        pos_ = 0;
    }

    double Rng::normal()
    {
        if (hasSpare_)
        {
            hasSpare_ = false;
            return spare_;
        }
        double u, v, s;
        do
        {
            u = 2.0 * uniform() - 1.0;
            v = 2.0 * uniform() - 1.0;
            s = u * u + v * v;
        } while (s >= 1.0 || s == 0.0);
        const double m = std::sqrt(-2.0 * std::log(s) / s);
        spare_ = v * m;
        hasSpare_ = true;
        return u * m;
    }

    std::size_t Rng::integer(std::size_t lo, std::size_t hi)
    {
        if (hi < lo)
            throw std::invalid_argument("Rng::integer: empty range");
        const std::uint64_t span = static_cast<std::uint64_t>(hi - lo);
        if (span == std::numeric_limits<std::uint64_t>::max())
            return lo + static_cast<std::size_t>(next());
        const std::uint64_t n = span + 1;
        // Rejection sampling on the largest multiple of n: unbiased and deterministic.
        const std::uint64_t limit =
            std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
        std::uint64_t r;
        do
            r = next();
        while (r >= limit);
        return lo + static_cast<std::size_t>(r % n);
    }

    std::vector<std::size_t> Rng::subset(std::size_t n, std::size_t k)
    {
        if (k > n)
            throw std::invalid_argument("Rng::subset: k > n");
        std::vector<std::size_t> idx(n);
        std::iota(idx.begin(), idx.end(), std::size_t{0});
        for (std::size_t i = 0; i < k; ++i)
        {
            const std::size_t j = integer(i, n - 1);
            std::swap(idx[i], idx[j]);
        }
        idx.resize(k);
        return idx;
    }
}  // namespace ompl_mcoa::optim
