#pragma once
/// \file CoPlannerStage.h
/// \brief The portfolio's stage: OMPL's optimising planners beside the optimizer, in rounds
/// bounded by counts (CoPlanners.h runs them; this stage decides the shares and what becomes of
/// their paths). Only PortfolioPlanner installs it; MetaheuristicPlanner's own search has none.
///
/// A round: the optimizer n evaluations (its share, optimizer credit), then each co-planner its
/// share of n in checks; n starts at `slice` and grows by half each round; the first round, the
/// co-planners', comes before the optimizer's at the largest share. A better path a co-planner
/// finds is reduced, refined, becomes the best, and enters the population at the next stagnation
/// restart (at once when the optimizer has no valid candidate).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/GenericParam.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/CoPlanners.h"
#include "ompl_mcoa/planners/pipeline/PlannerRunner.h"

namespace ompl_mcoa
{
    class CoPlannerStage
    {
    public:
        struct Settings
        {
            /// auto (InformedRRTstar and SerialPRMstar), off, or one OMPL planner (co_planner).
            std::string planner{"auto"};
            /// Each co-planner's share after the first round (co_planner_share).
            double share{1.0};
            /// The rounds' size in optimizer evaluations (co_planner_slice).
            unsigned int slice{500};
            /// Motion costs count in a turn's bound too (co_planner_costs).
            bool costs{false};
            /// The optimizer earns its share like the co-planners (optimizer_credit).
            bool optimizerCredit{true};
        };
        /// Restarts the optimizer from paths (the search stage's restartWith); false on failure.
        using Restart = std::function<bool(const std::vector<ompl::geometric::PathGeometric> &)>;

        Settings &settings()
        {
            return settings_;
        }
        const Settings &settings() const
        {
            return settings_;
        }
        /// Forgets the search's co-planners.
        void clear();
        /// Declares the stage's parameters on a planner's ParamSet (messages name \p planner,
        /// which must outlive the parameters, as a planner's name does).
        void declareParams(ompl::base::ParamSet &params, const std::string &planner);

        /// Whether the co-planners run in the current search (the mode runs planners).
        bool active(const SearchContext &ctx) const
        {
            return settings_.planner != "off" && ctx.runsPlanners();
        }
        /// The co-planners of a new search, going on with the race's roadmap.
        void prepare(SearchContext &ctx, const PlannerRunner::Runs &race, double range);
        unsigned int rounds() const
        {
            return co_ ? co_->rounds() : 0;
        }
        double seconds() const
        {
            return co_ ? co_->seconds() : 0.0;
        }
        std::string used() const
        {
            return co_ ? co_->used() : "";
        }
        /// The optimizer's evaluations this round (its weight x the round's slice).
        std::size_t optimizerShare() const;
        /// One round of the co-planners (the first at the largest share); false when the
        /// optimizer could not be restarted.
        bool round(SearchContext &ctx, const ompl::base::PlannerTerminationCondition &ptc, const Restart &restart,
                   double range, bool &injected);
        /// The optimizer's credit after its turn: \p gain of the best path, \p best before it.
        void settleOptimizer(double best, double gain);
        /// A co-planner's path kept for the next restart (null: none), taken.
        std::shared_ptr<ompl::geometric::PathGeometric> takePending()
        {
            return std::move(pending_);
        }

    private:
        std::size_t slice() const;
        CoPlanners &planners(SearchContext &ctx, double range);
        CoPlanners::Outcome offer(SearchContext &ctx, const ompl::base::PlannerTerminationCondition &ptc,
                                  const Restart &restart, ompl::geometric::PathGeometric &path,
                                  const ompl::base::Cost &raw, const ompl::base::ProblemDefinitionPtr &pdef);

        Settings settings_;
        std::unique_ptr<CoPlanners> co_;
        std::shared_ptr<ompl::geometric::PathGeometric> pending_;
        double optimizerWeight_{1.0};
    };
}  // namespace ompl_mcoa
