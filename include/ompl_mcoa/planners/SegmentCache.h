#pragma once
/// \file SegmentCache.h
/// \brief An exact, bounded memo of what a waypoint problem has learnt about single path
/// segments (the motion validator's verdict, the length, a rejected segment's invalid length,
/// the objective's motion cost), keyed by the segment's two end points.
///
/// Why: an optimizer's candidates share many segments with earlier candidates (a waypoint that
/// did not move, neighbours clamped together onto the search box's edge, the children of one
/// parent), and a motion check costs far more than a look-up. WaypointProblem asks here first.
///
/// Exact: a key is a header word and the end points' words; a waypoint's words are the bits of
/// its decision values (so -0.0 and 0.0 are two keys), the start and the goal are named by the
/// header. An entry is found only for the same key, word for word, and holds what was computed
/// from the same two states, so a hit gives what a computation would. Whether a look-up hits
/// depends on what was evicted, its value never does.
///
/// Bounded: a 4-way set-associative table of a fixed capacity; a full set replaces its oldest
/// entry. Not thread-safe: WaypointProblem keeps one per evaluating thread (no lock on the path
/// of a look-up); stats() alone may be read from another thread.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ompl_mcoa
{
    class SegmentCache
    {
    public:
        /// What is known of one segment.
        struct Facts
        {
            double length{0.0};         ///< the space's distance between the end points
            double invalidLength{0.0};  ///< a rejected segment's invalid length (0 when valid)
            double cost{0.0};           ///< the objective's motion cost (when hasCost)
            bool valid{false};          ///< the motion validator's verdict
            bool hasCost{false};
        };
        /// Look-ups that found their key, and those that did not.
        struct Stats
        {
            std::uint64_t hits{0}, misses{0};
        };

        /// End points of `pointDimension` decision values each; room for at least `capacity`
        /// segments (rounded up to a power of two, at least 64). Memory: capacity x (8 (2 + 2
        /// pointDimension) + 32) bytes.
        SegmentCache(std::size_t pointDimension, std::size_t capacity);

        /// Words in a key.
        std::size_t keyWords() const
        {
            return words_;
        }
        std::size_t capacity() const
        {
            return tags_.size();
        }
        /// The key of the segment a -> b into key[0..keyWords()): a null `a` is the start, a
        /// null `b` the goal, anything else points at pointDimension decision values.
        void makeKey(const double *a, const double *b, std::uint64_t *key) const;

        /// The hash of a key, which the calls below take with it.
        std::uint64_t hash(const std::uint64_t *key) const;
        /// The facts of a key when it is known, else null (valid until the next store()).
        const Facts *find(const std::uint64_t *key, std::uint64_t hash);
        /// Records the facts of a key (replacing what was known of it).
        void store(const std::uint64_t *key, std::uint64_t hash, const Facts &facts);
        /// Adds the motion cost to a known key (nothing when it was evicted meanwhile).
        void storeCost(const std::uint64_t *key, std::uint64_t hash, double cost);

        /// Safe to call from any thread (the counts of look-ups finished so far).
        Stats stats() const
        {
            return {hits_.load(std::memory_order_relaxed), misses_.load(std::memory_order_relaxed)};
        }

    private:
        static constexpr std::size_t kWays = 4;
        /// The slot of `key` in its set, or npos; the tags are compared first, the words of a
        /// slot whose tag matches then.
        std::size_t slotOf(const std::uint64_t *key, std::uint64_t hash) const;
        static constexpr std::size_t npos = static_cast<std::size_t>(-1);
        /// One writer (the owning thread): a plain load and store, no read-modify-write.
        static void count(std::atomic<std::uint64_t> &c)
        {
            c.store(c.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        }

        std::size_t dim_, words_, sets_;
        /// The facts and the key of a slot, side by side (one or two cache lines on a hit).
        Facts *factsAt(std::size_t slot)
        {
            return reinterpret_cast<Facts *>(entries_.data() + slot * stride_);
        }
        const std::uint64_t *keyAt(std::size_t slot) const
        {
            return entries_.data() + slot * stride_ + kFactsWords;
        }
        static constexpr std::size_t kFactsWords = sizeof(Facts) / sizeof(std::uint64_t);

        std::size_t stride_;                  ///< words per slot: the facts, then the key
        std::vector<std::uint64_t> tags_;     ///< sets_ x kWays: the key's hash with its low bit set; 0: empty
        std::vector<std::uint64_t> entries_;  ///< sets_ x kWays x stride_
        std::vector<std::uint8_t> next_;      ///< per set: the slot to replace next
        std::atomic<std::uint64_t> hits_{0}, misses_{0};
    };
}  // namespace ompl_mcoa
