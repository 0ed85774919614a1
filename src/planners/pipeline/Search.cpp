#include "ompl_mcoa/planners/pipeline/Search.h"

#include <limits>
#include <string>
#include <stdexcept>

#include <ompl/util/Console.h>

#include "ompl_mcoa/optim/Strings.h"
#include "ompl_mcoa/planners/ThrottledTermination.h"
#include "ompl_mcoa/planners/ValidatedParam.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa
{
    namespace
    {
        std::vector<const og::PathGeometric *> pointersTo(const std::vector<og::PathGeometric> &paths)
        {
            std::vector<const og::PathGeometric *> out;
            for (const auto &p : paths)
                out.push_back(&p);
            return out;
        }

        std::vector<std::vector<double>> encoded(const SearchContext &ctx, const std::vector<og::PathGeometric> &paths)
        {
            std::vector<std::vector<double>> out;
            for (const auto &p : paths)
                out.push_back(ctx.search->encode(p));
            return out;
        }

        /// Clears the problem's interrupt (it refers to the solve() call's condition) on return.
        struct InterruptGuard
        {
            WaypointSearch &search;
            ~InterruptGuard()
            {
                if (search.hasProblem())
                    search.problem().setInterrupt({});
            }
        };
    }  // namespace

    std::vector<double> SearchStage::anchor(const SearchContext &ctx) const
    {
        if (ctx.search->frameKind() != Frame::Line || !ctx.runsPlanners())
            return {};
        const auto best = ctx.best->path();
        return best ? ctx.search->encode(*best) : std::vector<double>();
    }

    void SearchStage::fitWaypoints(SearchContext &ctx, const std::vector<const og::PathGeometric *> &paths,
                                   const Fits &fits) const
    {
        const std::size_t now = ctx.search->waypoints();
        std::size_t k = adaptiveWaypointCount(now, ctx.refinement->settings().maxWaypoints, paths);
        while (k > now && !fits(k))
            --k;  // the seeds are then resampled (corners may be cut) rather than refused
        if (k <= now)
            return;
        const WaypointProblem &p = ctx.search->problem();
        ctx.search->setProblem(std::make_unique<WaypointProblem>(ctx.si, ctx.opt, ctx.encoder, p.start(), p.goal(), k));
        OMPL_INFORM("%s: %zu waypoints, so that the seed paths are represented exactly", ctx.name.c_str(), k);
    }

    bool SearchStage::startRun(SearchContext &ctx, const optim::Restarts::Seeds &seeds) const
    {
        try
        {
            ctx.search->restarts().startRun(seeds);
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("%s: %s", ctx.name.c_str(), e.what());
            return false;
        }
        return true;
    }

    void SearchStage::begin(SearchContext &ctx, const Stages &stages, const std::vector<og::PathGeometric> &paths,
                            const Fits &fits) const
    {
        // The seeds are encoded once the waypoint count is settled: the adaptive count
        // represents every seed exactly instead of cutting its corners.
        std::vector<const og::PathGeometric *> seedPaths = pointersTo(paths);
        if (stages.routes)
            for (std::size_t r = 0; r < stages.routes->size(); ++r)
                seedPaths.push_back(&(*stages.routes)[r].path);
        if (ctx.userPath)
            seedPaths.push_back(ctx.userPath.get());
        fitWaypoints(ctx, seedPaths, fits);
        optim::Restarts::Seeds seeds;
        if (stages.routes && !stages.routes->empty())
        {
            // The first run searches the cheapest route alone; the others wait for their turn.
            const std::size_t r = stages.routes->next(*ctx.opt);
            seeds = routeSeeds(ctx, *stages.routes, r, false);
            seeds.points = stages.firstPath.points(ctx, {(*stages.routes)[r].path});
        }
        else
        {
            seeds.anchor = anchor(ctx);
            for (const auto *p : seedPaths)
                seeds.boxed.push_back(ctx.search->encode(*p));
            seeds.points = stages.firstPath.points(ctx, paths);
        }
        ctx.search->restarts().startRun(seeds);
    }

    optim::Restarts::Seeds SearchStage::routeSeeds(const SearchContext &ctx, const RouteSet &routes, std::size_t r,
                                                   bool carry) const
    {
        optim::Restarts::Seeds seeds;
        const std::vector<double> x = ctx.search->encode(routes[r].path);
        if (ctx.search->frameKind() == Frame::Line && ctx.runsPlanners())
            seeds.anchor = x;
        seeds.boxed = {x};
        seeds.points = {x};
        seeds.carry = carry;
        return seeds;
    }

    bool SearchStage::restartOnRoutes(SearchContext &ctx, const Stages &stages,
                                      const ob::PlannerTerminationCondition &ptc, const Fits &fits) const
    {
        RouteSet &routes = *stages.routes;
        const std::size_t r = routes.current();
        // What the run found is its route's; refined, it is written back (Lamarckian).
        const optim::Result &res = ctx.search->algorithm().result();
        if (!res.bestPoint.empty() && WaypointProblem::isFeasibleFitness(res.bestValue))
        {
            const og::PathGeometric found = ctx.search->decode(res.bestPoint.data());
            routes.improve(r, *ctx.opt, found, ctx.pathCost(found));
        }
        og::PathGeometric refined = routes[r].path;
        ob::Cost cost = routes[r].cost;
        if (ctx.refinement->settings().localRefinement &&
            ctx.refinement->refine(*ctx.search, ctx.opt, refined, cost, ptc))
        {
            ctx.offerRounded(refined, cost, BestPath::Source::Refinement, ptc);
            routes.improve(r, *ctx.opt, refined, cost);
        }
        // New routes: the roadmap's (within its share of the time), the first-path planner's;
        // each its own niche, searched at its turn.
        if (stages.routeStage)
            stages.routeStage->extend(ctx, routes, ptc);
        if (settings_.restartPlanner && ctx.runsPlanners() && !ptc())
        {
            const auto &fp = stages.firstPath.settings();
            for (auto &p : stages.runner.run(ctx, fp.planner, 1, fp.time, false, ptc).paths)
                if (p.check())
                    routes.add(ctx.si, *ctx.opt, p, ctx.pathCost(p));
        }
        const std::size_t next = routes.next(*ctx.opt);
        fitWaypoints(ctx, {&routes[next].path}, fits);
        OMPL_DEBUG("%s: restart %u on route %zu of %zu (cost %g)", ctx.name.c_str(),
                   ctx.search->restarts().restarts() + 1, next, routes.size(), routes[next].cost.value());
        return startRun(ctx, routeSeeds(ctx, routes, next, next == r));
    }

    bool SearchStage::restartWith(SearchContext &ctx, const std::vector<og::PathGeometric> &paths,
                                  const Fits &fits) const
    {
        fitWaypoints(ctx, pointersTo(paths), fits);
        optim::Restarts::Seeds seeds;
        seeds.anchor = anchor(ctx);
        seeds.boxed = encoded(ctx, paths);
        seeds.points = seeds.boxed;
        seeds.carry = true;
        return startRun(ctx, seeds);
    }

    bool SearchStage::restartFromPaths(SearchContext &ctx, const Stages &stages,
                                       const std::vector<og::PathGeometric> &paths, const Fits &fits) const
    {
        fitWaypoints(ctx, pointersTo(paths), fits);
        if (stages.routes)
        {
            for (const auto &p : paths)
                if (p.check())
                    stages.routes->add(ctx.si, *ctx.opt, p, ctx.pathCost(p));
            if (!stages.routes->empty())
            {
                const std::size_t r = stages.routes->next(*ctx.opt);
                auto seeds = routeSeeds(ctx, *stages.routes, r, false);
                seeds.points = stages.firstPath.points(ctx, {(*stages.routes)[r].path});
                return startRun(ctx, seeds);
            }
        }
        optim::Restarts::Seeds seeds;
        seeds.anchor = anchor(ctx);
        seeds.boxed = encoded(ctx, paths);
        seeds.points = stages.firstPath.points(ctx, paths);
        return startRun(ctx, seeds);
    }

    bool SearchStage::restartFromPopulation(SearchContext &ctx, const Stages &stages,
                                            const ob::PlannerTerminationCondition &ptc, const Fits &fits) const
    {
        std::vector<og::PathGeometric> paths;
        // The best valid path, refined and encoded on the problem's waypoints (Lamarckian).
        ob::Cost cost;
        if (const auto best = ctx.best->path(&cost))
        {
            og::PathGeometric refined(*best);
            if (ctx.refinement->settings().localRefinement &&
                ctx.refinement->refine(*ctx.search, ctx.opt, refined, cost, ptc))
                ctx.offerRounded(refined, cost, BestPath::Source::Refinement, ptc);
            paths.push_back(std::move(refined));
        }
        // A new route from the first-path planner (when the mode uses one), so that a restart
        // can also change the route class, not only tighten the current one.
        if (settings_.restartPlanner && ctx.runsPlanners() && !ptc())
        {
            const auto &fp = stages.firstPath.settings();
            for (auto &p : stages.runner.run(ctx, fp.planner, 1, fp.time, false, ptc).paths)
                if (p.getStateCount() <= ctx.search->waypoints() + 2)
                    paths.push_back(std::move(p));
        }
        if (stages.co)
            if (const auto pending = stages.co->takePending())
                paths.push_back(*pending);
        OMPL_INFORM("%s: no improvement in %zu iterations; restart %u from the refined best and the best fifth",
                    ctx.name.c_str(), ctx.search->restarts().settings().stagnation,
                    ctx.search->restarts().restarts() + 1);
        return restartWith(ctx, paths, fits);
    }

    bool SearchStage::resumeRun(SearchContext &ctx, const Stages &stages, const std::function<bool()> &ask,
                                std::size_t sliceEnd) const
    {
        const std::size_t most = ctx.search->budget();
        const std::size_t calls = ctx.search->evaluations();
        const std::size_t evaluations = most > 0 ? (most > calls ? most - calls : 0) : optim::Budget::unlimited;
        const auto stop = [&ctx, &stages, &ask, sliceEnd]
        {
            stages.evaluations.store(ctx.search->evaluations());
            return ctx.search->optimizerEvaluations() >= sliceEnd || ask();  // ask(): ptc includes 'satisfied'
        };
        auto &restarts = ctx.search->restarts();
        OMPL_INFORM("%s: %s search (%zu individuals, %zu waypoints, %zu iterations left of the schedule)",
                    ctx.name.c_str(), ctx.search->algorithm().result().evaluations == 0 ? "starting" : "resuming",
                    ctx.search->algorithm().populationSize(), ctx.search->waypoints(), restarts.iterationsLeft());
        try
        {
            restarts.resume(evaluations, stop);
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("%s: the optimizer failed: %s", ctx.name.c_str(), e.what());
            return false;
        }
        stages.evaluations.store(ctx.search->evaluations());
        return true;
    }

    bool SearchStage::nextSchedule(SearchContext &ctx, const Stages &stages, const ob::PlannerTerminationCondition &ptc,
                                   const Fits &fits) const
    {
        auto &restarts = ctx.search->restarts();
        if (settings_.schedules > 0 && ctx.schedules >= settings_.schedules)
        {
            ctx.stopReason = "schedules done (" + std::to_string(ctx.schedules) + ")";
            return false;
        }
        // The objective is unsatisfied and time remains: the next schedule, from a restart.
        ++ctx.schedules;
        restarts.beginSchedule(settings_.iterations);
        if (stages.routes && !stages.routes->empty())
            return restartOnRoutes(ctx, stages, ptc, fits);
        return restartFromPopulation(ctx, stages, ptc, fits);
    }

    bool SearchStage::afterTurn(SearchContext &ctx, const Stages &stages, const ob::PlannerTerminationCondition &ptc,
                                const Fits &fits, bool coTurn, std::size_t sliceEnd) const
    {
        auto &restarts = ctx.search->restarts();
        if (coTurn && ctx.search->optimizerEvaluations() >= sliceEnd && restarts.iterationsLeft() > 0)
        {
            bool injected = false;
            const auto restart = [this, &ctx, &fits](const std::vector<og::PathGeometric> &paths)
            { return restartWith(ctx, paths, fits); };
            if (!stages.co->round(ctx, ptc, restart, stages.runner.settings().range, injected))
                return false;
            if (injected || !restarts.restartDue())
                return true;
        }
        if (restarts.restartDue() && restarts.iterationsLeft() > 0)
        {
            if (stages.routes && !stages.routes->empty())
                return restartOnRoutes(ctx, stages, ptc, fits);
            return restartFromPopulation(ctx, stages, ptc, fits);
        }
        if (ctx.best->has())
            return nextSchedule(ctx, stages, ptc, fits);
        const auto &fp = stages.firstPath.settings();
        if (!fp.persist || fp.mode == WarmStartMode::Off || stages.rescue.exhausted())
        {
            ctx.stopReason = !fp.persist || fp.mode == WarmStartMode::Off ? "no valid path (persist off)" :
                                                                            "no valid path (rescue rounds done)";
            return false;
        }
        // No exact solution and time left: never give up before the deadline.
        const auto paths = stages.rescue.round(ctx, stages.runner, ptc, fp.planner, fp.time);
        if (!paths.empty() && !restartFromPaths(ctx, stages, paths, fits))
            return false;
        restarts.beginSchedule(settings_.iterations, true);
        return true;
    }

    ob::PlannerStatus SearchStage::run(SearchContext &ctx, const Stages &stages,
                                       const ob::PlannerTerminationCondition &ptc, const Fits &fits) const
    {
        ctx.search->restarts().beginSchedule(settings_.iterations);
        ctx.schedules = 1;
        ctx.stopReason = "a restart failed";
        const ThrottledTermination term(ptc);
        const auto interrupt = [&term] { return term.poll(); };
        const auto ask = [&term] { return term.ask(); };
        const InterruptGuard guard{*ctx.search};
        const auto restart = [this, &ctx, &fits](const std::vector<og::PathGeometric> &paths)
        { return restartWith(ctx, paths, fits); };
        for (;;)
        {
            ctx.search->problem().setInterrupt(interrupt);
            const bool co = stages.co && stages.co->active(ctx);
            if (co && stages.co->rounds() == 0)
            {
                // The co-planners' first round comes before the optimizer's: a better path found
                // then becomes the population's seed in place of the first paths.
                bool injected = false;
                if (ptc())
                    break;
                if (!stages.co->round(ctx, ptc, restart, stages.runner.settings().range, injected))
                    return ob::PlannerStatus::UNKNOWN;
                if (ptc())
                    break;
                continue;
            }
            const std::size_t sliceEnd = co ? ctx.search->optimizerEvaluations() + stages.co->optimizerShare() :
                                              std::numeric_limits<std::size_t>::max();
            const double gainBefore = ctx.best->gain(BestPath::Source::Optimizer);
            const double bestBefore = ctx.best->scalarised();
            if (!resumeRun(ctx, stages, ask, sliceEnd))
            {
                ctx.stopReason = "the optimizer failed";
                return ob::PlannerStatus::CRASH;
            }
            if (ptc())
                break;
            if (ctx.search->budget() > 0 && ctx.search->evaluations() >= ctx.search->budget())
            {
                ctx.stopReason = "evaluation budget spent";
                return ob::PlannerStatus::UNKNOWN;
            }
            if (co)
                stages.co->settleOptimizer(bestBefore, ctx.best->gain(BestPath::Source::Optimizer) - gainBefore);
            if (!afterTurn(ctx, stages, ptc, fits, co, sliceEnd))
                return ob::PlannerStatus::UNKNOWN;
        }
        ctx.stopReason = ctx.best->satisfied() ? "objective satisfied" : "termination condition";
        return ob::PlannerStatus::UNKNOWN;
    }
}  // namespace ompl_mcoa

namespace ompl_mcoa
{
    namespace
    {
        /// seed_window at most (the waypoint count's own bound, max_waypoints, is 1000 too).
        constexpr unsigned kMaxSeedWindow = 1000;
    }  // namespace

    void SearchStage::declareParams(ob::ParamSet &params, const std::string &planner)
    {
        Settings &s = settings_;
        params.add(makeFieldParam("iterations", s.iterations, 1, 100000000));
        params.add(makeFieldParam("max_evaluations", s.maxEvaluations, 0, 1000000000000ULL));
        params.add(makeFieldParam("restart_planner", s.restartPlanner));
        params.add(makeFieldParam("restart_stagnation", s.restartStagnation, 0, 1000000));
        params.add(makeFieldParam("schedules", s.schedules, 0, 1000000000));
        params.add(makeFieldParam("seed_box", s.seedBox, 0.0, 1.0));
        params.add(makeFieldParam("seed_window", s.seedWindow, 0, kMaxSeedWindow));
        params.add(makeFieldParam("frame", s.frame, {"line", "absolute"},
                                  [&planner](const std::string &v)
                                  {
                                      const std::string f = optim::toLower(v);
                                      if (f != "line" && f != "absolute")
                                          throw std::invalid_argument(planner + ": parameter 'frame': '" + v +
                                                                      "' is not one of line, absolute");
                                      return f;
                                  }));
    }
}  // namespace ompl_mcoa
