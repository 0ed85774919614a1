#pragma once
/// \file Budget.h
/// \brief What a run may spend: iterations, function evaluations, and a stop predicate.

#include <cstddef>
#include <functional>
#include <limits>

namespace ompl_mcoa::optim
{
    /// The budget of one Algorithm::run() or Algorithm::resume() call. Whichever limit is hit
    /// first ends the call.
    struct Budget
    {
        static constexpr std::size_t unlimited = std::numeric_limits<std::size_t>::max();

        /// Iterations T. Algorithms whose schedules depend on t/T (MCOA's C = 2 - t/T, GWO's
        /// a = 2 - 2t/T, ...) use this T. Zero means: evaluate the initial population only.
        std::size_t iterations{1000};

        /// Function evaluations this call may use; never exceeded.
        std::size_t evaluations{unlimited};

        /// Checked before every function evaluation (on the algorithm's thread; with several
        /// evaluation threads, before every chunk of at most threads() evaluations). Returning
        /// true ends the call. The OMPL planner passes its PlannerTerminationCondition here.
        std::function<bool()> stop;
    };
}  // namespace ompl_mcoa::optim
