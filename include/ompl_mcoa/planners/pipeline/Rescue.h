#pragma once
/// \file Rescue.h
/// \brief The pipeline's rescue: while no exact solution exists and time remains, feasibility
/// planners in rounds of growing length (parameter persist), so that the planner never returns
/// without a path before its deadline.

#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/pipeline/PlannerRunner.h"

namespace ompl_mcoa
{
    class RescueStage
    {
    public:
        /// Rounds of fallback planners at most (each round four times as long as the last: from
        /// 0.25 s, the tenth is about 18 hours).
        static constexpr unsigned kRounds = 10;
        /// Rounds right after a first-path race that found nothing (0.25, 1 and 4 s), before the
        /// optimizer's first schedule.
        static constexpr unsigned kFirstRounds = 3;

        /// The next round's first path: PRM, then \p explorer, then \p planner (the first-path
        /// planner), each for up to max(\p time, kFirstFallbackTime) x 4^round s; refined and
        /// reported at once (PlannerRunner). Empty when none found one.
        std::vector<ompl::geometric::PathGeometric> round(SearchContext &ctx, const PlannerRunner &runner,
                                                          const ompl::base::PlannerTerminationCondition &ptc,
                                                          const std::string &planner, double time);
        /// Rounds run in the current search.
        unsigned rounds() const
        {
            return rounds_;
        }
        /// Whether another round may run.
        bool exhausted() const
        {
            return rounds_ >= kRounds;
        }
        void clear()
        {
            rounds_ = 0;
        }

    private:
        unsigned rounds_{0};
    };
}  // namespace ompl_mcoa
