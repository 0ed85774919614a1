#include "ompl_mcoa/planners/pipeline/Routes.h"

#include <algorithm>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>

#include "ompl_mcoa/planners/CountedChecks.h"
#include "ompl_mcoa/planners/SerialPRMstar.h"
#include "ompl_mcoa/planners/ValidatedParam.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    namespace
    {
        /// Routes held at most: a full set replaces its most expensive route by a cheaper new one.
        constexpr std::size_t kMaxRoutes = 16;

        /// The point of \p path at arc-length fraction \p t into \p out.
        void pointAt(const ob::SpaceInformationPtr &si, const og::PathGeometric &path, const std::vector<double> &cum,
                     double t, ob::State *out)
        {
            const double target = t * cum.back();
            std::size_t i = 0;
            while (i + 2 < cum.size() && cum[i + 1] < target)
                ++i;
            const double len = cum[i + 1] - cum[i];
            const double f = len > 0.0 ? std::min(1.0, std::max(0.0, (target - cum[i]) / len)) : 0.0;
            si->getStateSpace()->interpolate(path.getState(static_cast<unsigned>(i)),
                                             path.getState(static_cast<unsigned>(i + 1)), f, out);
        }

        std::vector<double> cumulative(const ob::SpaceInformationPtr &si, const og::PathGeometric &path)
        {
            std::vector<double> cum(path.getStateCount(), 0.0);
            for (std::size_t i = 1; i < cum.size(); ++i)
                cum[i] = cum[i - 1] + si->distance(path.getState(static_cast<unsigned>(i - 1)),
                                                   path.getState(static_cast<unsigned>(i)));
            return cum;
        }
    }  // namespace

    bool sameRoute(const ob::SpaceInformationPtr &si, const og::PathGeometric &a, const og::PathGeometric &b,
                   std::size_t samples)
    {
        if (a.getStateCount() < 2 || b.getStateCount() < 2)
            return false;
        const auto ca = cumulative(si, a), cb = cumulative(si, b);
        ob::ScopedState<> pa(si), pb(si);
        for (std::size_t i = 1; i <= samples; ++i)
        {
            const double t = static_cast<double>(i) / static_cast<double>(samples + 1);
            pointAt(si, a, ca, t, pa.get());
            pointAt(si, b, cb, t, pb.get());
            if (!si->checkMotion(pa.get(), pb.get()))
                return false;
        }
        return true;
    }

    std::size_t RouteSet::cheapest(const ob::OptimizationObjective &opt) const
    {
        std::size_t best = 0;
        for (std::size_t i = 1; i < routes_.size(); ++i)
            if (opt.isCostBetterThan(routes_[i].cost, routes_[best].cost))
                best = i;
        return best;
    }

    std::size_t RouteSet::add(const ob::SpaceInformationPtr &si, const ob::OptimizationObjective &opt,
                              og::PathGeometric path, const ob::Cost &cost)
    {
        for (std::size_t i = 0; i < routes_.size(); ++i)
            if (sameRoute(si, routes_[i].path, path))
            {
                improve(i, opt, path, cost);
                return i;
            }
        if (routes_.size() < kMaxRoutes)
        {
            routes_.push_back({std::move(path), cost, 0});
            return routes_.size() - 1;
        }
        std::size_t worst = 0;
        for (std::size_t i = 1; i < routes_.size(); ++i)
            if (opt.isCostBetterThan(routes_[worst].cost, routes_[i].cost))
                worst = i;
        if (worst != current_ && opt.isCostBetterThan(cost, routes_[worst].cost))
            routes_[worst] = Route{std::move(path), cost, 0};
        return worst;
    }

    void RouteSet::improve(std::size_t r, const ob::OptimizationObjective &opt, const og::PathGeometric &path,
                           const ob::Cost &cost)
    {
        if (opt.isCostBetterThan(cost, routes_[r].cost))
        {
            routes_[r].path = path;
            routes_[r].cost = cost;
        }
    }

    std::size_t RouteSet::next(const ob::OptimizationObjective &opt)
    {
        std::size_t pick = cheapest(opt);
        if (turn_++ % 2 == 1)
        {
            // The routes not searched yet, cheapest first.
            std::size_t untried = routes_.size();
            for (std::size_t i = 0; i < routes_.size(); ++i)
                if (routes_[i].runs == 0 &&
                    (untried == routes_.size() || opt.isCostBetterThan(routes_[i].cost, routes_[untried].cost)))
                    untried = i;
            if (untried < routes_.size())
                pick = untried;
        }
        current_ = pick;
        ++routes_[pick].runs;
        return pick;
    }

    void RouteStage::declareParams(ob::ParamSet &params, const std::string &)
    {
        params.add(makeFieldParam("routes", settings_.routes, 1, 16));
        params.add(makeFieldParam("route_growth", settings_.growth, 1.0, 100.0));
    }

    void RouteStage::run(SearchContext &ctx, const PlannerRunner::Runs &race,
                         const std::vector<og::PathGeometric> &paths, RouteSet &routes,
                         const ob::PlannerTerminationCondition &ptc, double seconds) const
    {
        routes.clear();
        for (const auto &p : paths)
            if (p.check())
                routes.add(ctx.si, *ctx.opt, p, ctx.pathCost(p));
        const auto prm = std::dynamic_pointer_cast<SerialPRM>(race.roadmap);
        if (!prm || !race.roadmapPdef || ptc() || paths.empty())
            return;
        if (settings_.growth > 1.0)
        {
            const auto target = static_cast<std::size_t>(settings_.growth * static_cast<double>(prm->milestoneCount()));
            prm->setFirstSolution(false);
            prm->solve(ob::plannerOrTerminationCondition(
                ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(seconds)),
                ob::PlannerTerminationCondition([&prm, target] { return prm->milestoneCount() >= target; })));
        }
        const std::size_t reduceAbove = ctx.search->waypoints() + 2;
        for (const auto &q : prm->routes(settings_.routes))
        {
            if (ptc())
                break;
            og::PathGeometric p = onSpaceInformation(q, ctx.si);
            reduceSeedPath(p, race.roadmapPdef->getGoal(), ctx.opt, reduceAbove);
            ob::Cost cost = ctx.opt->infiniteCost();
            if (!ctx.refinement->improve(*ctx.search, ctx.opt, p, cost, ptc, true))
            {
                if (!p.check())
                    continue;
                cost = ctx.pathCost(p);
            }
            ctx.offer(p, cost, BestPath::Source::Planner);
            routes.add(ctx.si, *ctx.opt, std::move(p), cost);
        }
        OMPL_INFORM("%s: %zu routes from %zu first paths and a roadmap of %zu milestones", ctx.name.c_str(),
                    routes.size(), paths.size(), prm->milestoneCount());
    }
}  // namespace ompl_mcoa
