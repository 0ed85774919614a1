#pragma once
/// \file Interrupt.h
/// \brief SIGINT (Ctrl-C) as a request to stop: a program that plans installs the handler,
/// passes interruptCondition() to the planner, and on return reports what it has (the best
/// path so far, or the benchmark runs finished) and exits with kExitInterrupted (130).
///
/// The handler only sets a lock-free flag (async-signal-safe) and restores the default action,
/// so a second Ctrl-C ends the program at once.

#include <ompl/base/PlannerTerminationCondition.h>

namespace ompl_mcoa::programs
{
    /// Installs the SIGINT handler (idempotent).
    void installInterruptHandler();

    /// True once SIGINT was received after installInterruptHandler().
    bool interrupted();

    /// A termination condition that becomes true on SIGINT (cheap: one atomic load).
    ompl::base::PlannerTerminationCondition interruptCondition();
}  // namespace ompl_mcoa::programs
