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

#include <cstddef>
#include <functional>

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>

namespace ompl_mcoa
{
    class SegmentSampler
    {
    public:
        virtual ~SegmentSampler() = default;

        /// How many of the states s_j, j = 0 .. n - 1, that space.interpolate(a, b, (j + 0.5) / n,
        /// s_j) makes are invalid (isValid() false): exactly what that loop counts. \p probe is a
        /// state of the space to interpolate into (its value on return is unspecified). \p poll
        /// is called now and then between samples (every few dozen; it may throw, which ends
        /// the count).
        virtual std::size_t invalidSamples(const ompl::base::StateSpace &space, const ompl::base::State *a,
                                           const ompl::base::State *b, std::size_t n, ompl::base::State *probe,
                                           const std::function<void()> &poll) const = 0;
    };
}  // namespace ompl_mcoa
