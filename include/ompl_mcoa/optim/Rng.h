#pragma once
/// \file Rng.h
/// \brief The optimizer core's random engine: a seeded 64-bit Mersenne twister with its own
/// distribution code, so that a seed gives the same stream on every standard library
/// (std::uniform_real_distribution and std::normal_distribution are implementation-defined).

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace ompl_mcoa::optim
{
    /// Seeded random source used by every algorithm. All random numbers of a run are drawn
    /// from one Rng on the algorithm's thread, which is what makes runs bit-identical per seed
    /// whatever the evaluation thread count.
    class Rng
    {
    public:
        explicit Rng(std::uint64_t seed = 1) : engine_(seed)
        {
        }

        void seed(std::uint64_t s)
        {
            engine_.seed(s);
            hasSpare_ = false;
        }

        /// U[0, 1): 53 random bits.
        double uniform()
        {
            return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
        }

        /// U[a, b).
        double uniform(double a, double b)
        {
            return a + (b - a) * uniform();
        }

        /// N(0, 1) by the Marsaglia polar method (pairs; the spare is kept).
        double normal();

        /// N(mean, sd).
        double normal(double mean, double sd)
        {
            return mean + sd * normal();
        }

        /// Uniform integer in [lo, hi] (inclusive), unbiased (rejection).
        std::size_t integer(std::size_t lo, std::size_t hi);

        /// Uniform index in [0, n).
        std::size_t index(std::size_t n)
        {
            return integer(0, n - 1);
        }

        /// k distinct indices from [0, n), in random order (partial Fisher-Yates), as MATLAB's
        /// randperm(n, k). Requires k <= n.
        std::vector<std::size_t> subset(std::size_t n, std::size_t k);

        /// Raw 64-bit output, e.g. to seed another engine.
        std::uint64_t next()
        {
            return engine_();
        }

    private:
        std::mt19937_64 engine_;
        double spare_{0.0};
        bool hasSpare_{false};
    };
}  // namespace ompl_mcoa::optim
