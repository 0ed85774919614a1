#include "ompl_mcoa/planners/pipeline/Routes.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <limits>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>

#include "ompl_mcoa/planners/CountedChecks.h"
#include "ompl_mcoa/planners/PathPolish.h"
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
        params.add(makeFieldParam("route_gain", settings_.gain, 0.0, 1.0));
        params.add(makeFieldParam("route_share", settings_.share, 0.0, 1.0));
    }

    double RouteStage::shortestTaut(SearchContext &ctx, const SerialPRM &prm) const
    {
        og::PathGeometric p = onSpaceInformation(prm.anyAngleRoute(), ctx.si);
        if (p.getStateCount() < 2)
            return std::numeric_limits<double>::infinity();
        tautenPath(ctx.si, p, kTautenRounds);
        return ctx.search->problem().scalarise(ctx.pathCost(p));
    }

    std::uint64_t RouteStage::checks(SearchContext &ctx)
    {
        return ctx.counted()->counter->load();
    }

    void RouteStage::grow(SearchContext &ctx, SerialPRM &prm, const ob::PlannerTerminationCondition &ptc) const
    {
        if (settings_.gain <= 0.0)
            return;
        const std::uint64_t c0 = checks(ctx);
        double best = shortestTaut(ctx, prm);
        const std::size_t before = prm.milestoneCount();
        unsigned stale = 0;
        for (unsigned d = 0; d < kMaxDoublings && stale < kPatience && !ptc(); ++d)
        {
            const std::size_t target = 2 * prm.milestoneCount();
            prm.growRoadmap(ob::plannerOrTerminationCondition(
                ptc, ob::PlannerTerminationCondition([&prm, target] { return prm.milestoneCount() >= target; })));
            const double c = shortestTaut(ctx, prm);
            if (c < best - settings_.gain * std::abs(best))
            {
                best = c;
                stale = 0;
            }
            else
                ++stale;
        }
        ctx.routeChecks += checks(ctx) - c0;
        OMPL_DEBUG("%s: the roadmap grew from %zu to %zu milestones", ctx.name.c_str(), before, prm.milestoneCount());
    }

    void RouteStage::harvest(SearchContext &ctx, const SerialPRM &prm, RouteSet &routes,
                             const ob::PlannerTerminationCondition &ptc, bool alternatives) const
    {
        const std::size_t reduceAbove = ctx.search->waypoints() + 2;
        std::vector<og::PathGeometric> candidates;
        if (auto taut = prm.anyAngleRoute(); taut.getStateCount() >= 2)
        {
            // Refined only when it is new: cheaper than the last one taken by route_gain (the
            // refinement, not the roadmap, is what a route costs).
            const double c = ctx.search->problem().scalarise(ctx.pathCost(onSpaceInformation(taut, ctx.si)));
            if (alternatives || c < ctx.lastRouteCost - settings_.gain * std::abs(ctx.lastRouteCost))
            {
                ctx.lastRouteCost = c;
                candidates.push_back(std::move(taut));
            }
        }
        if (alternatives)
            for (auto &q : prm.routes(settings_.routes))
                candidates.push_back(std::move(q));
        for (const auto &q : candidates)
        {
            if (ptc())
                break;
            og::PathGeometric p = onSpaceInformation(q, ctx.si);
            reduceSeedPath(p, ctx.raceRoadmapPdef->getGoal(), ctx.opt, reduceAbove);
            ob::Cost cost = ctx.opt->infiniteCost();
            if (!ctx.refinement->improve(*ctx.search, ctx.opt, p, cost, ptc, true))
            {
                if (!p.check())
                    continue;
                cost = ctx.pathCost(p);
            }
            ctx.offerRounded(p, cost, BestPath::Source::Planner, ptc);
            routes.add(ctx.si, *ctx.opt, std::move(p), cost);
        }
    }

    void RouteStage::run(SearchContext &ctx, const std::vector<og::PathGeometric> &paths, RouteSet &routes,
                         const ob::PlannerTerminationCondition &ptc) const
    {
        routes.clear();
        for (const auto &p : paths)
            if (p.check())
                routes.add(ctx.si, *ctx.opt, p, ctx.pathCost(p));
        const auto prm = std::dynamic_pointer_cast<SerialPRM>(ctx.raceRoadmap);
        if (!prm || !ctx.raceRoadmapPdef || ptc() || paths.empty())
            return;
        const auto t0 = std::chrono::steady_clock::now();
        grow(ctx, *prm, ptc);
        ctx.routeMilestones = prm->milestoneCount();
        harvest(ctx, *prm, routes, ptc, true);
        ctx.routeSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        OMPL_INFORM("%s: %zu routes from %zu first paths and a roadmap of %zu milestones (%.4f s)", ctx.name.c_str(),
                    routes.size(), paths.size(), prm->milestoneCount(), ctx.routeSeconds);
    }

    void RouteStage::extend(SearchContext &ctx, RouteSet &routes, const ob::PlannerTerminationCondition &ptc) const
    {
        const auto prm = std::dynamic_pointer_cast<SerialPRM>(ctx.raceRoadmap);
        if (settings_.share <= 0.0 || !prm || !ctx.raceRoadmapPdef || routes.empty() || ptc())
            return;
        // The share counts checks, as the optimizer's evaluations do (one motion check per
        // segment), so that a run is the same for one seed whatever the machine's speed.
        const double searched =
            static_cast<double>(ctx.search->optimizerEvaluations()) * static_cast<double>(ctx.search->waypoints() + 1);
        const double allowed = settings_.share * searched - static_cast<double>(ctx.routeChecks);
        if (allowed < 1.0)
            return;
        const auto t0 = std::chrono::steady_clock::now();
        const std::uint64_t c0 = checks(ctx), until = c0 + static_cast<std::uint64_t>(allowed);
        // One doubling at most, within the share: the route classes a denser roadmap sees.
        const std::size_t target = 2 * prm->milestoneCount();
        const auto counter = ctx.counted()->counter;
        prm->growRoadmap(ob::plannerOrTerminationCondition(
            ptc,
            ob::PlannerTerminationCondition([&prm, target, counter, until]
                                            { return prm->milestoneCount() >= target || counter->load() >= until; })));
        // The any-angle route (its lines of sight cost more than the growth) is searched again
        // once the roadmap has grown by a quarter since it was last searched.
        if (4 * prm->milestoneCount() >= 5 * ctx.routeMilestones)
        {
            ctx.routeMilestones = prm->milestoneCount();
            harvest(ctx, *prm, routes, ptc, false);
        }
        ctx.routeChecks += checks(ctx) - c0;
        ctx.routeSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        OMPL_DEBUG("%s: the roadmap has %zu milestones, %zu routes (%.3f s)", ctx.name.c_str(), prm->milestoneCount(),
                   routes.size(), ctx.routeSeconds);
    }
}  // namespace ompl_mcoa
