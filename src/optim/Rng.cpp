#include "ompl_mcoa/optim/Rng.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace ompl_mcoa::optim
{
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
            return lo + static_cast<std::size_t>(engine_());
        const std::uint64_t n = span + 1;
        // Rejection sampling on the largest multiple of n: unbiased and deterministic.
        const std::uint64_t limit =
            std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
        std::uint64_t r;
        do
            r = engine_();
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
