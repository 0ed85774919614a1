#include "ompl_mcoa/planners/ThrottledTermination.h"

namespace ompl_mcoa
{
    ThrottledTermination::ThrottledTermination(const ompl::base::PlannerTerminationCondition &ptc)
      : ptc_(ptc), lastAsked_(Clock::now().time_since_epoch().count())
    {
    }

    bool ThrottledTermination::ask() const
    {
        std::lock_guard<std::mutex> lk(mutex_);
        lastAsked_.store(Clock::now().time_since_epoch().count(), std::memory_order_relaxed);
        return ptc_();
    }

    bool ThrottledTermination::poll() const
    {
        const auto now = Clock::now().time_since_epoch();
        if (now - Clock::duration(lastAsked_.load(std::memory_order_relaxed)) < kInterval)
            return false;
        return ask();
    }
}  // namespace ompl_mcoa
