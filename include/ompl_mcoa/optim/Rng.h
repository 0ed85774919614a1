#pragma once
/// \file Rng.h
/// \brief The optimizer core's random engine: a seeded 64-bit Mersenne twister with its own
/// distribution code, so that a seed gives the same stream on every standard library
/// (std::uniform_real_distribution and std::normal_distribution are implementation-defined).
///
/// The twister is MT19937-64, the stream of std::mt19937_64 to the bit, generated 312 words at a
/// time and tempered as a block (loops the compiler vectorises; the widest instruction set of
/// the CPU is picked at run time), so a draw is a load from the block.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ompl_mcoa::optim
{
    /// Seeded random source used by every algorithm. All random numbers of a run are drawn
    /// from one Rng on the algorithm's thread, which is what makes runs bit-identical per seed
    /// whatever the evaluation thread count.
    class Rng
    {
    public:
        explicit Rng(std::uint64_t seed = 1)
        {
            this->seed(seed);
        }

        /// Restarts the stream: std::mt19937_64(s)'s outputs from here on.
        void seed(std::uint64_t s);

        /// U[0, 1): 53 random bits.
        double uniform()
        {
            return static_cast<double>(next() >> 11) * 0x1.0p-53;
        }

        /// n draws of uniform() into out, in order: the stream of n calls, read from the block in
        /// runs (a vectorisable loop instead of a bounds test per draw).
        void uniform(double *out, std::size_t n);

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

        /// Raw 64-bit output (std::mt19937_64's next one), e.g. to seed another engine.
        std::uint64_t next()
        {
            if (pos_ == kWords)
                refill();
            return block_[pos_++];
        }

    private:
        static constexpr std::size_t kWords = 312;
        void refill();  // twists state_ and tempers it into block_

        std::uint64_t state_[kWords];
        std::uint64_t block_[kWords];
        std::size_t pos_{kWords};
        double spare_{0.0};
        bool hasSpare_{false};
    };
}  // namespace ompl_mcoa::optim
