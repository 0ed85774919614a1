// SIGINT as a stop request (Interrupt.h).
#include "ompl_mcoa/programs/Interrupt.h"

#include <atomic>
#include <csignal>

namespace ompl_mcoa::programs
{
    namespace
    {
        std::atomic<bool> flag{false};
        static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

        extern "C" void onSigint(int)
        {
            flag.store(true);
        }
    }  // namespace

    void installInterruptHandler()
    {
        struct sigaction sa = {};
        sa.sa_handler = onSigint;
        sigemptyset(&sa.sa_mask);
        sa.sa_flags = SA_RESETHAND;  // a second Ctrl-C takes the default action
        sigaction(SIGINT, &sa, nullptr);
    }

    bool interrupted()
    {
        return flag.load();
    }

    ompl::base::PlannerTerminationCondition interruptCondition()
    {
        return ompl::base::PlannerTerminationCondition([] { return flag.load(); });
    }
}  // namespace ompl_mcoa::programs
