#pragma once
/// \file SegmentSampler.h
/// \brief What a world's state validity checker may offer the waypoint problem: the count of
/// invalid states among a segment's evenly spaced samples, faster than one isValid() each.
///
/// Why: the fitness of an infeasible candidate is its invalid length, which samples every
/// rejected segment at the space's longest-valid-segment length (WaypointProblem::
/// invalidFraction). In the UAV world those samples took two fifths of the planner's time. A
/// world that knows its geometry can decide whole runs of samples at once (above or below
/// every terrain height near them) and test one by one only the others. The answer must be the
/// generic loop's, exactly: WaypointProblem uses it in place of that loop when the state
/// validity checker implements this interface, and tests compare the two.

#include <algorithm>
#include <cstddef>
#include <functional>

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>

namespace ompl_mcoa
{
    /// Samples of a rejected segment between two polls of the evaluation's interrupt, in the
    /// generic loop and in every sampler (a poll reads the clock, 25 ns on a VM: about what a
    /// sample's test costs).
    constexpr std::size_t kSamplesPerPoll = 64;

    class SegmentSampler
    {
    public:
        virtual ~SegmentSampler() = default;

        /// How many of the states s_j, j = 0 .. n - 1, that space.interpolate(a, b, (j + 0.5) / n,
        /// s_j) makes are invalid (isValid() false): exactly what that loop counts. \p probe is a
        /// state of the space to interpolate into (its value on return is unspecified). \p poll
        /// is called between samples, every kSamplesPerPoll tests (it may throw, which ends the
        /// count).
        virtual std::size_t invalidSamples(const ompl::base::StateSpace &space, const ompl::base::State *a,
                                           const ompl::base::State *b, std::size_t n, ompl::base::State *probe,
                                           const std::function<void()> &poll) const = 0;
    };

    /// What bounds say of every sample of a run (sampleRuns()): all pass, all fail, or not known.
    enum class SampleRun
    {
        Pass,
        Fail,
        Unknown
    };

    /// A sampler's scan of samples 0 .. n - 1 in runs, left to right: `judge(k0, k1)` gives the
    /// verdict on the run [k0, k1) from bounds (cheap; a world's, on the box of the run's first
    /// and last samples); a run it cannot decide is halved down to `leaf` samples, and `exact(k)`
    /// then tests each of its samples. The first run has `first` samples; a decided run doubles
    /// the next one, up to `most`. `fail(k0, k1)` is told of every run of failing samples and
    /// returns true to stop the scan.
    template <class Judge, class Exact, class Fail>
    void sampleRuns(std::size_t n, std::size_t first, std::size_t leaf, std::size_t most, const Judge &judge,
                    const Exact &exact, const Fail &fail)
    {
        std::size_t k = 0, run = first;
        while (k < n)
        {
            const std::size_t end = std::min(n, k + run);
            const SampleRun v = end - k > leaf ? judge(k, end) : SampleRun::Unknown;
            if (v == SampleRun::Unknown && end - k > leaf)
            {
                run = std::max(leaf, (end - k) / 2);
                continue;
            }
            if (v == SampleRun::Fail && fail(k, end))
                return;
            if (v == SampleRun::Unknown)
                for (; k < end; ++k)
                    if (!exact(k) && fail(k, k + 1))
                        return;
            k = end;
            run = std::min(most, 2 * run);
        }
    }
}  // namespace ompl_mcoa
