#pragma once
/// \file Interrupt.h
/// \brief SIGINT (Ctrl-C) and SIGTERM (kill, Slurm's scancel and time limit) as a request to
/// stop. A program that plans installs the handler, passes interruptCondition() to the planner,
/// and on return reports what it has (the best path so far) and exits with
/// interruptExitCode(): 130 after SIGINT, 143 after SIGTERM (128 + the signal, the shell's rule).
/// A program whose unit of work cannot be stopped from outside (a run inside
/// ompl::tools::Benchmark) saves what it finished at once instead, with SaveOnInterrupt.
///
/// The handler only sets lock-free flags and writes one byte to a pipe (async-signal-safe), and
/// restores the default action, so a second signal of the same kind ends the program at once.

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include <ompl/base/PlannerTerminationCondition.h>

namespace ompl_mcoa::programs
{
    /// Installs the handler for SIGINT, and for SIGTERM too when \p sigterm (idempotent; a
    /// later call may add SIGTERM). Without it SIGTERM keeps its default action (the program
    /// ends at once).
    void installInterruptHandler(bool sigterm = false);

    /// True once SIGINT (or, when installed, SIGTERM) was received after installInterruptHandler().
    bool interrupted();

    /// The exit code of a program stopped by the first signal received: kExitInterrupted (130)
    /// for SIGINT, kExitTerminated (143) for SIGTERM; kExitInterrupted when none arrived.
    int interruptExitCode();

    /// "SIGINT" or "SIGTERM", the first signal received ("" when none).
    const char *interruptSignalName();

    /// A termination condition that becomes true on a stop request (cheap: one atomic load).
    ompl::base::PlannerTerminationCondition interruptCondition();

    /// Saves a program's finished work the moment SIGINT or SIGTERM arrives, also while a unit of
    /// work that no termination condition of the program reaches is in progress (a run of
    /// ompl::tools::Benchmark, whose planner only sees the benchmark's own condition), then ends
    /// the program with interruptExitCode(): the unit in progress is abandoned, never recorded.
    /// Slurm sends SIGTERM, then SIGKILL KillWait seconds later (30 s by default): waiting for a
    /// planner's time limit would lose everything.
    ///
    /// The constructor installs the handler for both signals and starts a thread that waits for
    /// them. save() runs on that thread, only while a unit is in progress (between beginUnit()
    /// and endUnit()): the program changes what save() reads only outside units, so save() sees
    /// a consistent record without a lock around the work. A stop request that arrives outside a
    /// unit waits for the next beginUnit(); the program should test interrupted() before it, and
    /// after finish() it handles a stop request itself.
    class SaveOnInterrupt
    {
    public:
        /// \p save writes the record of the finished work (and may print where it is).
        explicit SaveOnInterrupt(std::function<void()> save);
        /// finish(), then ends the waiting thread.
        ~SaveOnInterrupt();
        SaveOnInterrupt(const SaveOnInterrupt &) = delete;
        SaveOnInterrupt &operator=(const SaveOnInterrupt &) = delete;

        /// A unit starts: from here to endUnit() a stop request saves and ends the program.
        void beginUnit();
        /// The unit ended; returns once a save() in progress is done (it never is: the program
        /// ends), so the caller may record the unit afterwards.
        void endUnit();
        /// No more units: a stop request from now on is the caller's (interrupted()).
        void finish();

    private:
        void wait();

        std::function<void()> save_;
        std::mutex mutex_;
        std::condition_variable changed_;
        bool inUnit_{false};
        bool finished_{false};
        std::thread waiter_;
    };
}  // namespace ompl_mcoa::programs
