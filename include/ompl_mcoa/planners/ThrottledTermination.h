#pragma once
/// \file ThrottledTermination.h
/// \brief A termination condition asked from several threads, and often, at a bounded cost.
///
/// Why: the optimizer asks the planner's termination condition before every evaluation, and an
/// evaluation in progress polls between path segments (WaypointProblem::setInterrupt) from every
/// evaluation thread. OMPL's condition caches its answer in a plain bool, so it is asked under a
/// mutex; and a condition that is costly or counts its calls must not be asked once per segment,
/// so the poll passes the question on only once kInterval has passed since it was last asked.
/// A long evaluation is then cut within about that interval.

#include <atomic>
#include <chrono>
#include <mutex>

#include <ompl/base/PlannerTerminationCondition.h>

namespace ompl_mcoa
{
    class ThrottledTermination
    {
    public:
        /// How often a poll passes the question on at most.
        static constexpr std::chrono::microseconds kInterval{1000};

        /// \p ptc must outlive this object.
        explicit ThrottledTermination(const ompl::base::PlannerTerminationCondition &ptc);

        /// Asks the condition now (under the mutex).
        bool ask() const;
        /// Asks the condition when kInterval has passed since it was last asked; false otherwise.
        bool poll() const;

    private:
        using Clock = std::chrono::steady_clock;
        const ompl::base::PlannerTerminationCondition &ptc_;
        mutable std::mutex mutex_;
        mutable std::atomic<Clock::rep> lastAsked_;
    };
}  // namespace ompl_mcoa
