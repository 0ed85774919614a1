#include "ompl_mcoa/planners/SegmentCache.h"

#include <algorithm>
#include <cstring>
#include <new>

namespace ompl_mcoa
{
    namespace
    {
        constexpr std::uint64_t kOccupied = 1, kFromStart = 2, kToGoal = 4;
    }  // namespace

    SegmentCache::SegmentCache(std::size_t pointDimension, std::size_t capacity)
      : dim_(pointDimension), words_(1 + 2 * pointDimension), sets_(16), stride_(kFactsWords + words_)
    {
        static_assert(sizeof(Facts) % sizeof(std::uint64_t) == 0 && alignof(Facts) <= alignof(std::uint64_t),
                      "Facts are stored in 64-bit words");
        while (sets_ * kWays < capacity)
            sets_ *= 2;
        tags_.assign(sets_ * kWays, 0);
        entries_.assign(sets_ * kWays * stride_, 0);
        next_.assign(sets_, 0);
        for (std::size_t slot = 0; slot < tags_.size(); ++slot)
            new (factsAt(slot)) Facts();
    }

    void SegmentCache::makeKey(const double *a, const double *b, std::uint64_t *key) const
    {
        key[0] = kOccupied | (a ? 0 : kFromStart) | (b ? 0 : kToGoal);
        std::uint64_t *k = key + 1;
        if (a)
            std::memcpy(k, a, dim_ * sizeof(double));
        else
            std::fill(k, k + dim_, 0);
        k += dim_;
        if (b)
            std::memcpy(k, b, dim_ * sizeof(double));
        else
            std::fill(k, k + dim_, 0);
    }

    std::uint64_t SegmentCache::hash(const std::uint64_t *key) const
    {
        // Multiply-rotate per word, splitmix64's finaliser at the end: every bit of the key moves
        // the low bits the set index uses.
        std::uint64_t h = 0x9e3779b97f4a7c15ULL;
        for (std::size_t w = 0; w < words_; ++w)
        {
            h = (h ^ key[w]) * 0xbf58476d1ce4e5b9ULL;
            h = (h << 23) | (h >> 41);
        }
        h ^= h >> 30;
        h *= 0xbf58476d1ce4e5b9ULL;
        h ^= h >> 27;
        h *= 0x94d049bb133111ebULL;
        return h ^ (h >> 31);
    }

    std::size_t SegmentCache::slotOf(const std::uint64_t *key, std::uint64_t hash) const
    {
        const std::size_t first = static_cast<std::size_t>(hash & (sets_ - 1)) * kWays;
        const std::uint64_t tag = hash | 1;
        for (std::size_t slot = first; slot < first + kWays; ++slot)
        {
            if (tags_[slot] != tag)
                continue;
            const std::uint64_t *k = keyAt(slot);
            std::size_t w = 0;
            while (w < words_ && k[w] == key[w])
                ++w;
            if (w == words_)
                return slot;
        }
        return npos;
    }

    const SegmentCache::Facts *SegmentCache::find(const std::uint64_t *key, std::uint64_t hash)
    {
        const std::size_t slot = slotOf(key, hash);
        if (slot == npos)
        {
            count(misses_);
            return nullptr;
        }
        count(hits_);
        return factsAt(slot);
    }

    void SegmentCache::store(const std::uint64_t *key, std::uint64_t hash, const Facts &facts)
    {
        std::size_t slot = slotOf(key, hash);
        if (slot == npos)
        {
            const std::size_t s = static_cast<std::size_t>(hash & (sets_ - 1));
            slot = s * kWays + next_[s];
            next_[s] = static_cast<std::uint8_t>((next_[s] + 1) % kWays);
            tags_[slot] = hash | 1;
            std::copy(key, key + words_, entries_.begin() + static_cast<std::ptrdiff_t>(slot * stride_ + kFactsWords));
        }
        *factsAt(slot) = facts;
    }

    void SegmentCache::storeCost(const std::uint64_t *key, std::uint64_t hash, double cost)
    {
        const std::size_t slot = slotOf(key, hash);
        if (slot == npos)
            return;
        factsAt(slot)->cost = cost;
        factsAt(slot)->hasCost = true;
    }
}  // namespace ompl_mcoa
