#include "ompl_mcoa/planners/CoPlanners.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "ompl_mcoa/planners/CountedChecks.h"
#include "ompl_mcoa/planners/OmplPlanners.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    const char *const CoPlanners::kRoadmapPlanner = "SerialPRMstar";
    const char *const CoPlanners::kTreePlanner = "InformedRRTstar";

    CoPlanners::CoPlanners(std::shared_ptr<const CountedSpace> counted, ob::SpaceInformationPtr si,
                           ob::OptimizationObjectivePtr opt, std::string planner, double weight, bool countCosts,
                           double range)
      : counted_(std::move(counted))
      , si_(std::move(si))
      , opt_(std::move(opt))
      , planner_(std::move(planner))
      , startWeight_(weight)
      , countCosts_(countCosts)
      , range_(range)
    {
    }

    void CoPlanners::prepare(const ob::PlannerPtr &roadmap, const ob::ProblemDefinitionPtr &roadmapPdef,
                             const PathCost &cost)
    {
        candidates_.clear();
        std::vector<std::string> names{planner_};
        if (planner_ == "auto")
            names = {kTreePlanner, kRoadmapPlanner};
        for (const auto &name : names)
        {
            Candidate c{name, nullptr, nullptr, opt_->infiniteCost(), startWeight_};
            if (name == kRoadmapPlanner && roadmap)
            {
                // The roadmap goes on from the warm start's samples.
                c.planner = roadmap;
                c.pdef = roadmapPdef;
                c.planner->params().setParam("first_solution", "0");
                // (the race can stop it before its first path: then it has none, or an approximate one)
                const auto raw = std::static_pointer_cast<og::PathGeometric>(roadmapPdef->getSolutionPath());
                if (raw && roadmapPdef->hasExactSolution())
                    c.cost = cost(onSpaceInformation(*raw, si_));
            }
            candidates_.push_back(std::move(c));
        }
    }

    double CoPlanners::settle(double weight, int credit, double maxWeight)
    {
        if (credit > 0)
            return std::min(maxWeight, 2.0 * weight);
        if (credit < 0)
            return std::max(kMinWeight, 0.5 * weight);
        return weight;
    }

    bool CoPlanners::earnsCredit(double best, double gain)
    {
        return gain > kCreditGain * std::abs(best);
    }

    std::string CoPlanners::used() const
    {
        std::string s;
        for (const auto &c : candidates_)
            s += (s.empty() ? "" : "+") + c.name;
        return s;
    }

    bool CoPlanners::round(const ob::PlannerTerminationCondition &ptc, std::size_t slice, double weight,
                           const Search &search, bool &injected)
    {
        injected = false;
        if (candidates_.empty())
            prepare(nullptr, nullptr, search.cost);
        ++rounds_;
        for (auto &cand : candidates_)
        {
            if (ptc())
                break;
            bool turnInjected = false;
            const double w = weight > 0.0 ? weight : cand.weight;
            const auto n = std::max<std::size_t>(1, static_cast<std::size_t>(w * static_cast<double>(slice)));
            if (!turn(ptc, cand, n, search, turnInjected))
                return false;
            injected = injected || turnInjected;
        }
        return true;
    }

    bool CoPlanners::turn(const ob::PlannerTerminationCondition &ptc, Candidate &cand, std::size_t n,
                          const Search &search, bool &injected)
    {
        injected = false;
        if (!cand.planner)
        {
            cand.planner = makeOmplPlanner(cand.name, counted_->si, range_);
            if (!cand.planner)
                return true;
            cand.pdef = std::make_shared<ob::ProblemDefinition>(counted_->si);
            cand.pdef->addStartState(search.start());
            cand.pdef->setGoalState(search.goal());
            cand.pdef->setOptimizationObjective(objective());
            cand.planner->setProblemDefinition(cand.pdef);
            cand.planner->setup();
        }
        // n iterations of the co-planner's own loop: its termination condition is called once per
        // iteration (RRT*, BIT*, PRM's growth loop), so a count, not a clock, bounds the turn.
        // The turn is bounded by calls into the world too (validity and motion checks through
        // space(), with countCosts motion costs through objective(): CountedChecks.h): n
        // evaluations' worth, an evaluation checking one motion (and computing one motion's cost)
        // per path segment. The iteration bound serves a planner whose iterations call nothing.
        const std::uint64_t perSegment = countCosts_ ? 2 : 1;
        const std::uint64_t checks = perSegment * static_cast<std::uint64_t>(n) * search.segments();
        const std::uint64_t until = counted_->counter->load() + checks;
        std::size_t calls = 0;
        const ob::PlannerTerminationCondition count([this, &calls, until, n]
                                                    { return counted_->counter->load() >= until || ++calls > n; });
        const auto t0 = std::chrono::steady_clock::now();
        const auto status = cand.planner->solve(ob::plannerOrTerminationCondition(ptc, count));
        seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        auto credit = [&cand](int c) { cand.weight = settle(cand.weight, c, kMaxWeight); };
        if (status != ob::PlannerStatus::EXACT_SOLUTION || !cand.pdef->getSolutionPath())
        {
            // No path yet: the next turn is longer (a tree that has not reached the goal needs
            // iterations, not a smaller share).
            credit(+1);
            return true;
        }
        og::PathGeometric path =
            onSpaceInformation(*std::static_pointer_cast<og::PathGeometric>(cand.pdef->getSolutionPath()), si_);
        const ob::Cost raw = search.cost(path);
        if (!opt_->isCostBetterThan(raw, cand.cost))
        {
            credit(-1);
            return true;
        }
        cand.cost = raw;
        const Outcome o = search.offer(path, raw, cand.pdef);
        credit(o.credit);
        injected = o.injected;
        return o.ok;
    }
}  // namespace ompl_mcoa
