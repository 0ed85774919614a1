#pragma once
/// \file Result.h
/// \brief What a run reports: the best point ever evaluated, counts, and a convergence history.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace ompl_mcoa::optim
{
    /// Why a run or resume call returned.
    enum class StopReason
    {
        Iterations,   ///< the iteration budget was spent
        Evaluations,  ///< the evaluation budget was spent
        Predicate     ///< Budget::stop returned true
    };

    const char *toString(StopReason r);

    /// One point of the convergence history.
    struct HistoryEntry
    {
        std::size_t iteration;    ///< iterations completed (0 = after the initial population)
        std::size_t evaluations;  ///< evaluations so far (cumulative since start())
        double best;              ///< best value ever evaluated so far
    };

    struct Result
    {
        std::vector<double> bestPoint;  ///< best point ever evaluated (empty when none was)
        double bestValue{std::numeric_limits<double>::infinity()};
        std::size_t evaluations{0};  ///< cumulative since start()
        std::size_t iterations{0};   ///< cumulative since start()
        StopReason reason{StopReason::Iterations};
        std::vector<HistoryEntry> history;  ///< one entry after the initial population, then per iteration
    };
}  // namespace ompl_mcoa::optim
