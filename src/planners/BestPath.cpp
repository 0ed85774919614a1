#include "ompl_mcoa/planners/BestPath.h"

#include <cmath>
#include <limits>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    const char *BestPath::sourceName(Source s)
    {
        switch (s)
        {
            case Source::Planner:
                return "planner";
            case Source::Optimizer:
                return "optimizer";
            case Source::CoPlanner:
                return "co_planner";
            case Source::Refinement:
                return "refinement";
        }
        return "?";
    }

    void BestPath::clear()
    {
        std::lock_guard<std::mutex> lk(mutex_);
        path_.reset();
        gains_.fill(0.0);
        first_ = Source::Planner;
        satisfied_.store(false);
    }

    void BestPath::bind(const ob::Planner *planner, ob::ProblemDefinitionPtr pdef, ob::OptimizationObjectivePtr opt)
    {
        std::lock_guard<std::mutex> lk(mutex_);
        planner_ = planner;
        pdef_ = std::move(pdef);
        opt_ = std::move(opt);
    }

    bool BestPath::offer(std::shared_ptr<og::PathGeometric> path, const ob::Cost &cost, Source source)
    {
        {
            std::lock_guard<std::mutex> lk(mutex_);
            // Never report a worse cost: a polished or refined best can be better than anything
            // the population holds.
            if (path_ && opt_->isCostBetterThan(cost_, cost))
                return false;
            if (!path_)
                first_ = source;
            else if (scalarise_ && opt_->isCostBetterThan(cost, cost_))
                gains_[static_cast<std::size_t>(source)] += scalarise_(cost_) - scalarise_(cost);
            path_ = path;
            cost_ = cost;
        }
        report(*path, cost);
        return true;
    }

    void BestPath::report(const og::PathGeometric &path, const ob::Cost &cost)
    {
        costValue_.store(cost.value());
        if (pdef_)
            if (const auto &cb = pdef_->getIntermediateSolutionCallback())
            {
                std::vector<const ob::State *> states;
                for (std::size_t i = 0; i < path.getStateCount(); ++i)
                    states.push_back(path.getState(static_cast<unsigned int>(i)));
                cb(planner_, states, cost);
            }
        if (opt_->isSatisfied(cost))
            satisfied_.store(true);
    }

    std::shared_ptr<og::PathGeometric> BestPath::path(ob::Cost *cost) const
    {
        std::lock_guard<std::mutex> lk(mutex_);
        if (cost)
            *cost = cost_;
        return path_;
    }

    bool BestPath::has() const
    {
        std::lock_guard<std::mutex> lk(mutex_);
        return path_ != nullptr;
    }

    double BestPath::scalarised() const
    {
        std::lock_guard<std::mutex> lk(mutex_);
        if (!path_)
            return std::numeric_limits<double>::quiet_NaN();
        return scalarise_ ? scalarise_(cost_) : 0.0;
    }

    bool BestPath::improves(const ob::Cost &cost) const
    {
        std::lock_guard<std::mutex> lk(mutex_);
        return !path_ || opt_->isCostBetterThan(cost, cost_);
    }

    double BestPath::gain(Source s) const
    {
        std::lock_guard<std::mutex> lk(mutex_);
        return gains_[static_cast<std::size_t>(s)];
    }

    BestPath::Source BestPath::first() const
    {
        std::lock_guard<std::mutex> lk(mutex_);
        return first_;
    }
}  // namespace ompl_mcoa
