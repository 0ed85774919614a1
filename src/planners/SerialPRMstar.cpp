#include "ompl_mcoa/planners/SerialPRMstar.h"

#include <algorithm>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/Console.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    SerialPRMstar::SerialPRMstar(const ob::SpaceInformationPtr &si) : og::PRM(si, true)
    {
        setName("SerialPRMstar");
        params().remove("max_nearest_neighbors");  // PRM*'s rule sets k
        declareParam<bool>("first_solution", this, &SerialPRMstar::setFirstSolution, &SerialPRMstar::getFirstSolution,
                           "0,1");
    }

    ob::PlannerStatus SerialPRMstar::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        auto *goal = dynamic_cast<ob::GoalSampleableRegion *>(pdef_->getGoal().get());
        if (!goal)
        {
            OMPL_ERROR("%s: Unknown type of goal (a GoalSampleableRegion is needed)", getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        for (const ob::State *s = pis_.nextStart(); s; s = pis_.nextStart())
            startM_.push_back(addMilestone(si_->cloneState(s)));
        if (startM_.empty())
        {
            OMPL_ERROR("%s: There are no valid initial states!", getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        if (!goal->couldSample())
        {
            OMPL_ERROR("%s: Insufficient states in sampleable goal region", getName().c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        if (goalM_.empty() || goal->maxSampleCount() > goalM_.size())
        {
            const ob::State *g = goalM_.empty() ? pis_.nextGoal(ptc) : pis_.nextGoal();
            if (g)
                goalM_.push_back(addMilestone(si_->cloneState(g)));
            if (goalM_.empty())
            {
                OMPL_ERROR("%s: Unable to find any valid goal states", getName().c_str());
                return ob::PlannerStatus::INVALID_GOAL;
            }
        }

        bestCost_ = opt_->infiniteCost();
        ob::PathPtr best;
        // The best path of the roadmap as it is now; true when it satisfies the objective.
        const auto search = [this, &best]
        {
            ob::PathPtr path;
            const bool satisfied = maybeConstructSolution(startM_, goalM_, path);
            if (path && (!best || opt_->isCostBetterThan(path->cost(opt_), best->cost(opt_))))
                best = path;
            return satisfied;
        };
        const std::size_t before = boost::num_vertices(g_);
        bool satisfied = search();
        while (!satisfied && !(firstSolution_ && best) && !ptc())
        {
            const std::size_t target = boost::num_vertices(g_) + std::max(kSearchEvery, boost::num_vertices(g_) / 4);
            growRoadmap(ob::plannerOrTerminationCondition(
                ptc, ob::PlannerTerminationCondition([this, target] { return boost::num_vertices(g_) >= target; })));
            satisfied = search();
        }
        OMPL_DEBUG("%s: %zu milestones added, %zu in the roadmap", getName().c_str(), boost::num_vertices(g_) - before,
                   boost::num_vertices(g_));

        if (best)
        {
            ob::PlannerSolution solution(best);
            solution.setPlannerName(getName());
            solution.setOptimized(opt_, best->cost(opt_), satisfied);
            pdef_->addSolutionPath(solution);
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
        ob::PathPtr approximate;
        const ob::Cost gap = constructApproximateSolution(startM_, goalM_, approximate);
        if (!approximate || !opt_->isFinite(gap))
            return ob::PlannerStatus::TIMEOUT;
        pdef_->addSolutionPath(approximate, true, gap.value(), getName());
        return ob::PlannerStatus::APPROXIMATE_SOLUTION;
    }
}  // namespace ompl_mcoa
