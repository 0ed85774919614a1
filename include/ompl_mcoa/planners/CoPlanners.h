#pragma once
/// \file CoPlanners.h
/// \brief The co-planners of a metaheuristic planner's search: anytime OMPL planners that run
/// beside the optimizer in rounds bounded by counts, each with its own share (credit).
///
/// Why a class of its own: the optimizer refines routes but does not find a better route class
/// on its own, so OMPL planners search beside it on the same objective (docs/planner.md,
/// "Co-planner"). What they need is here: their planners and problems, kept across rounds; the
/// counted space information and objective that bound a turn reproducibly (CountedChecks.h);
/// the shares that credit changes. What becomes of a path they find (reduction, refinement, the
/// best path, the population) is the planner's, handed over through an Offer.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Cost.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/CountedChecks.h"

namespace ompl_mcoa
{
    class CoPlanners
    {
    public:
        /// A co-planner's smallest and largest share of a round (its iterations per optimizer
        /// evaluation); the first round gives each the largest.
        static constexpr double kMinWeight = 1.0 / 16.0;
        static constexpr double kMaxWeight = 4.0;
        /// The relative gain over the best path that earns credit (a co-planner's, and the
        /// optimizer's with optimizer_credit): near the optimum a tree keeps finding improvements
        /// in the last digits while each of its iterations costs more (RRT*'s neighbourhoods grow
        /// with the tree), and the optimizer's gains beside the co-planners are mostly rounding.
        static constexpr double kCreditGain = 1e-3;
        /// The credit rule, for the co-planners' shares and the optimizer's (optimizer_credit):
        /// `credit` +1 doubles `weight` (up to `maxWeight`), -1 halves it (down to kMinWeight),
        /// 0 leaves it.
        static double settle(double weight, int credit, double maxWeight);
        /// Whether `gain` (a decrease of the scalarised cost) over the best path's scalarised
        /// cost `best` earns credit: more than kCreditGain of it.
        static bool earnsCredit(double best, double gain);
        /// The roadmap of the warm start (SerialPRMstar), one of the two co-planners of `auto`.
        static const char *const kRoadmapPlanner;
        /// The other co-planner of `auto`, a tree (InformedRRTstar).
        static const char *const kTreePlanner;

        /// What the planner made of a co-planner's path. `credit`: +1 doubles the co-planner's
        /// share (up to kMaxWeight), -1 halves it (down to kMinWeight), 0 leaves it (a deadline
        /// cut the round). `ok` is false when the optimizer could not be restarted; `injected`
        /// says that the path entered the population at once.
        struct Outcome
        {
            int credit{-1};
            bool ok{true};
            bool injected{false};
        };
        /// The cost the search minimises, of a path on the planner's space information.
        using PathCost = std::function<ompl::base::Cost(const ompl::geometric::PathGeometric &)>;
        /// Called with a co-planner's path (on the planner's space information) that is better
        /// under PathCost than the last one this co-planner gave, its cost, and the co-planner's
        /// problem (its goal).
        using Offer = std::function<Outcome(ompl::geometric::PathGeometric &path, const ompl::base::Cost &cost,
                                            const ompl::base::ProblemDefinitionPtr &pdef)>;
        /// The search the co-planners serve, asked at each turn (an offer can restart the
        /// optimizer on a new problem with more waypoints): its start and goal (for planners not
        /// yet created), the motions one evaluation checks, its cost, and the offer.
        struct Search
        {
            std::function<const ompl::base::State *()> start;
            std::function<const ompl::base::State *()> goal;
            std::function<std::size_t()> segments;
            PathCost cost;
            Offer offer;
        };

        /// `counted`: the counted copies of si and opt they plan on (shared with the first-path
        /// race, whose roadmap the roadmap co-planner goes on with); `planner`: "auto"
        /// (kTreePlanner and kRoadmapPlanner) or one planner of the factory; `weight`: each one's
        /// share after the first round (co_planner_share); `countCosts`: motion costs count in a
        /// turn's bound as well as checks (co_planner_costs); `range`: the planners' "range"
        /// (makeOmplPlanner; 0: their defaults).
        CoPlanners(std::shared_ptr<const CountedSpace> counted, ompl::base::SpaceInformationPtr si,
                   ompl::base::OptimizationObjectivePtr opt, std::string planner, double weight, bool countCosts,
                   double range = 0.0);

        /// The objective they plan with: with countCosts the search's objective with its motion
        /// costs counted, else the search's objective.
        const ompl::base::OptimizationObjectivePtr &objective() const
        {
            return countCosts_ ? counted_->objective : opt_;
        }

        /// The co-planners of a new search; `roadmap` and its problem (may be null), a planner run
        /// on space() (the warm start's), goes on as the roadmap co-planner, its path costed with
        /// `cost`.
        void prepare(const ompl::base::PlannerPtr &roadmap, const ompl::base::ProblemDefinitionPtr &roadmapPdef,
                     const PathCost &cost);

        /// One round: each co-planner runs its share (or `weight` when it is positive: the first
        /// round) x `slice` evaluations' worth of checks (search.segments() motions per
        /// evaluation), or as many iterations of its own loop, whichever comes first, under ptc,
        /// in order. Returns false when an offer failed.
        bool round(const ompl::base::PlannerTerminationCondition &ptc, std::size_t slice, double weight,
                   const Search &search, bool &injected);

        /// Rounds run so far.
        unsigned int rounds() const
        {
            return rounds_;
        }
        /// Seconds spent in the co-planners' solve() (for the log only).
        double seconds() const
        {
            return seconds_;
        }
        /// The co-planners' names, "A+B".
        std::string used() const;

    private:
        struct Candidate
        {
            std::string name;
            ompl::base::PlannerPtr planner;
            ompl::base::ProblemDefinitionPtr pdef;
            ompl::base::Cost cost;  ///< of the last path of it that was offered
            double weight;          ///< its iterations per optimizer evaluation in a round (credit)
        };

        bool turn(const ompl::base::PlannerTerminationCondition &ptc, Candidate &cand, std::size_t n,
                  const Search &search, bool &injected);

        std::shared_ptr<const CountedSpace> counted_;
        ompl::base::SpaceInformationPtr si_;
        ompl::base::OptimizationObjectivePtr opt_;
        std::string planner_;
        double startWeight_;
        bool countCosts_;
        double range_;
        std::vector<Candidate> candidates_;
        unsigned int rounds_{0};
        double seconds_{0.0};
    };
}  // namespace ompl_mcoa
