/// \file bench_grid.cpp
/// \brief Grid world: cost of the exact validity check and of the exact optimum, and what the
/// planners' default settings give (ratio to the exact optimum) on the paper's maps and on
/// random maps of the same sizes that nothing was tuned on.
///
///   build/benchmark/bench_grid                                  # everything (~2 min)
///   build/benchmark/bench_grid --benchmark_filter='Validity|Optimum'
///   build/benchmark/bench_grid --benchmark_filter=MCOA
///
/// Ratio benchmarks run one seed per iteration (seed = iteration index + 1) and report the
/// means as counters: ratio (raw planner path / optimum), tauten (after the generic
/// tautenPath), corners (after refineThroughCorners, corridor 2 cells), corners3 (corridor 3),
/// success (exact solutions / runs). Random maps (never used for tuning): run i uses
/// randomBlockMap(n, n, 0.19, 5000 + 100 i) (the next seed if start and goal are not connected),
/// so 10 runs see 10 different maps; BM_Optimum uses randomBlockMap(n, n, 0.19, 1000 + n).

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "ompl_mcoa/planners/MCOA.h"
#include "ompl_mcoa/planners/OmplCompat.h"
#include "ompl_mcoa/planners/WaypointProblem.h"
#include "ompl_mcoa/worlds/grid/GridScenario.h"
#include "ompl_mcoa/worlds/grid/PathRefiner.h"

using namespace ompl_mcoa::worlds;
using namespace ompl_mcoa::worlds::grid;

namespace
{
    // A random map of size n x n whose corners are connected: randomBlockMap(n, n, 0.19, seed),
    // seed = base, base + 1, ... until the optimum exists.
    std::shared_ptr<GridScenario> randomScenario(int n, std::uint64_t base)
    {
        for (std::uint64_t seed = base;; ++seed)
        {
            auto map = std::make_shared<GridMap>(randomBlockMap(n, n, 0.19, seed));
            auto s = std::make_shared<GridScenario>(map, map->source(), Point{0.5, n - 0.5}, Point{n - 0.5, 0.5});
            if (s->optimalPath().found())
                return s;
        }
    }

    std::shared_ptr<GridScenario> scenario(const std::string &name)
    {
        static std::map<std::string, std::shared_ptr<GridScenario>> cache;
        auto &sc = cache[name];
        if (sc)
            return sc;
        if (name.rfind("random", 0) == 0)
            return sc = randomScenario(std::stoi(name.substr(6)), 1000 + std::stoull(name.substr(6)));
        return sc = std::dynamic_pointer_cast<GridScenario>(makeGridScenario(name));
    }

    const char *kMaps[] = {"grid20", "grid40", "grid60", "random20", "random40", "random60"};

    void BM_SegmentValidOpenMap(benchmark::State &state)
    {
        const int n = static_cast<int>(state.range(0));
        const GridValidity v(
            std::make_shared<GridMap>(GridMap::fromRows(std::vector<std::string>(n, std::string(n, '.')))));
        std::size_t cells = 0;
        for (auto _ : state)
        {
            std::size_t c = 0;
            benchmark::DoNotOptimize(v.segmentValid(0.3, 0.1, n - 0.2, n - 0.7, &c));
            cells += c;
        }
        state.counters["cells"] = benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kAvgIterations);
        state.counters["ns_per_cell"] =
            benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    }
    BENCHMARK(BM_SegmentValidOpenMap)->Arg(20)->Arg(60)->Arg(200)->Arg(1000);

    void BM_Optimum(benchmark::State &state)
    {
        const auto sc = scenario(kMaps[state.range(0)]);
        for (auto _ : state)
            benchmark::DoNotOptimize(anyAngleShortestPath(sc->validity(), sc->start(), sc->goal()).length);
        state.SetLabel(kMaps[state.range(0)]);
        state.counters["optimum"] = sc->optimum();
    }
    BENCHMARK(BM_Optimum)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

    // The optimum on large random maps (randomBlockMap(n, n, 0.19, 7)), corner to corner.
    void BM_OptimumLarge(benchmark::State &state)
    {
        const int n = static_cast<int>(state.range(0));
        const GridValidity v(std::make_shared<GridMap>(randomBlockMap(n, n, 0.19, 7)));
        const Point s{0.5, n - 0.5}, g{n - 0.5, 0.5};
        for (auto _ : state)
            benchmark::DoNotOptimize(anyAngleShortestPath(v, s, g).length);
        state.counters["optimum"] = anyAngleShortestPath(v, s, g).length;
        state.counters["corners"] = static_cast<double>(convexCorners(v.map()).size());
    }
    BENCHMARK(BM_OptimumLarge)->Arg(128)->Arg(256)->Arg(512)->Unit(benchmark::kMillisecond);

    template <class MakePlanner>
    void ratioRun(benchmark::State &state, double seconds, MakePlanner make)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const std::string name = kMaps[state.range(0)];
        const bool random = name.rfind("random", 0) == 0;
        double ratio = 0, tauten = 0, corners = 0, corners3 = 0, success = 0;
        int runs = 0, solved = 0;
        for (auto _ : state)
        {
            ++runs;
            // Random maps: a different unseen map in every run (and the planner's seed = run).
            const auto sc =
                random ? randomScenario(std::stoi(name.substr(6)), 5000 + 100 * static_cast<std::uint64_t>(runs)) :
                         scenario(name);
            auto ss = sc->makeSetup();
            ss->setPlanner(make(ss->getSpaceInformation(), runs));
            ss->solve(seconds);
            if (!ss->haveExactSolutionPath())
                continue;
            ++solved;
            auto path = ss->getSolutionPath();
            ratio += path.length() / sc->optimum();
            auto t = path;
            tautenPath(ss->getSpaceInformation(), t);
            tauten += t.length() / sc->optimum();
            auto wide = path;
            refineThroughCorners(sc->validity(), path);
            corners += path.length() / sc->optimum();
            refineThroughCorners(sc->validity(), wide, 3.0);
            corners3 += wide.length() / sc->optimum();
        }
        success = runs ? static_cast<double>(solved) / runs : 0.0;
        state.SetLabel(kMaps[state.range(0)]);
        const double d = solved ? solved : 1;
        state.counters["ratio"] = ratio / d;
        state.counters["tauten"] = tauten / d;
        state.counters["corners"] = corners / d;
        state.counters["corners3"] = corners3 / d;
        state.counters["success"] = success;
    }

    void BM_MCOA_Default(benchmark::State &state)
    {
        ratioRun(state, 60.0,
                 [](const ompl::base::SpaceInformationPtr &si, int seed)
                 {
                     auto p = std::make_shared<ompl_mcoa::MCOA>(si);
                     p->setSeed(static_cast<unsigned long>(seed));
                     return p;
                 });
    }
    BENCHMARK(BM_MCOA_Default)->DenseRange(0, 5)->Iterations(10)->Unit(benchmark::kMillisecond);

    // MCOA defaults, plus a valid taut seed: the RRTConnect path (0.25 s) pulled tight by the
    // generic tautenPath and given with setWarmStartPath(). Counters: seed = the seed's ratio,
    // ratio = MCOA's result, unchanged = fraction of runs where MCOA returned the seed's length.
    void BM_MCOA_TautSeed(benchmark::State &state)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const auto sc = scenario(kMaps[state.range(0)]);
        double seedRatio = 0, ratio = 0, unchanged = 0;
        int runs = 0, solved = 0;
        for (auto _ : state)
        {
            ++runs;
            auto ss = sc->makeSetup();
            ss->setup();
            const auto si = ss->getSpaceInformation();
            auto pd = std::make_shared<ompl::base::ProblemDefinition>(si);
            pd->setStartAndGoalStates(ss->getProblemDefinition()->getStartState(0),
                                      ss->getProblemDefinition()->getGoal()->as<ompl::base::GoalState>()->getState());
            auto rrt = std::make_shared<ompl::geometric::RRTConnect>(si);
            rrt->setProblemDefinition(pd);
            rrt->setup();
            rrt->solve(ompl::base::timedPlannerTerminationCondition(0.25));
            if (!pd->getSolutionPath())
                continue;
            auto seed = *pd->getSolutionPath()->as<ompl::geometric::PathGeometric>();
            tautenPath(si, seed);
            auto p = std::make_shared<ompl_mcoa::MCOA>(si);
            p->setSeed(static_cast<unsigned long>(runs));
            p->setWarmStartPath(seed);
            ss->setPlanner(p);
            ss->solve(60.0);
            if (!ss->haveExactSolutionPath())
                continue;
            ++solved;
            const double len = ss->getSolutionPath().length();
            seedRatio += seed.length() / sc->optimum();
            ratio += len / sc->optimum();
            unchanged += std::fabs(len - seed.length()) <= 1e-9 * len;
        }
        const double d = solved ? solved : 1;
        state.SetLabel(kMaps[state.range(0)]);
        state.counters["seed"] = seedRatio / d;
        state.counters["ratio"] = ratio / d;
        state.counters["unchanged"] = unchanged / d;
        state.counters["success"] = runs ? static_cast<double>(solved) / runs : 0.0;
    }
    BENCHMARK(BM_MCOA_TautSeed)->DenseRange(0, 2)->Iterations(10)->Unit(benchmark::kMillisecond);

    // MCOA defaults except the waypoint count (second argument).
    void BM_MCOA_Waypoints(benchmark::State &state)
    {
        const auto k = static_cast<unsigned>(state.range(1));
        ratioRun(state, 60.0,
                 [k](const ompl::base::SpaceInformationPtr &si, int seed)
                 {
                     auto p = std::make_shared<ompl_mcoa::MCOA>(si);
                     p->setSeed(static_cast<unsigned long>(seed));
                     p->setWaypoints(k);
                     return p;
                 });
    }
    BENCHMARK(BM_MCOA_Waypoints)->ArgsProduct({{2}, {4, 12, 16}})->Iterations(10)->Unit(benchmark::kMillisecond);

    // What MCOA's default warm start hands the optimizer: an RRTConnect path (0.25 s), reduced
    // with OMPL's reduceVertices + partial shortcut when it has more than k + 2 states, encoded to
    // k = 8 waypoints (WaypointProblem::encode). Counters: the fraction of seeds that are still
    // feasible, and of those that still had more than k + 2 states.
    void BM_WarmStartSeedFeasibility(benchmark::State &state)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const auto sc = scenario(kMaps[state.range(0)]);
        const unsigned k = 8;
        double feasible = 0, tooLong = 0;
        int runs = 0;
        for (auto _ : state)
        {
            ++runs;
            auto ss = sc->makeSetup();
            ss->setup();
            const auto si = ss->getSpaceInformation();
            const auto pd = ss->getProblemDefinition();
            auto rrt = std::make_shared<ompl::geometric::RRTConnect>(si);
            rrt->setProblemDefinition(pd);
            rrt->setup();
            rrt->solve(ompl::base::timedPlannerTerminationCondition(0.25));
            if (!pd->getSolutionPath())
                continue;
            auto path = *pd->getSolutionPath()->as<ompl::geometric::PathGeometric>();
            if (path.getStateCount() > k + 2)
            {
                ompl::geometric::PathSimplifier simplifier(si, pd->getGoal(), ss->getOptimizationObjective());
                simplifier.reduceVertices(path);
                ompl_mcoa::compat::partialShortcutPath(simplifier, path);
            }
            tooLong += path.getStateCount() > k + 2;
            ompl_mcoa::WaypointProblem wp(si, ss->getOptimizationObjective(), pd->getStartState(0),
                                          pd->getGoal()->as<ompl::base::GoalState>()->getState(), k);
            const auto x = wp.encode(path);
            feasible += wp.evaluate(x.data()).valid;
        }
        state.SetLabel(kMaps[state.range(0)]);
        state.counters["feasible"] = feasible / runs;
        state.counters["over_k_plus_2"] = tooLong / runs;
    }
    BENCHMARK(BM_WarmStartSeedFeasibility)->DenseRange(0, 2)->Iterations(20)->Unit(benchmark::kMillisecond);

    void BM_InformedRRTstar(benchmark::State &state)
    {
        const double seconds = state.range(1) / 1000.0;
        ratioRun(state, seconds,
                 [](const ompl::base::SpaceInformationPtr &si, int)
                 { return std::make_shared<ompl::geometric::InformedRRTstar>(si); });
    }
    BENCHMARK(BM_InformedRRTstar)
        ->ArgsProduct({{0, 1, 2, 3, 4, 5}, {100, 1000}})
        ->Iterations(10)
        ->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
