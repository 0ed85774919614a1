/// \file bench_waypoint.cpp
/// \brief The planner's evaluation rate: the waypoint problem's fitness inside an optimizer run,
/// and the whole MCOA planner under an evaluation budget, in the UAV world and on grid maps.
///
///   build/benchmark/bench_waypoint                                   # everything (~1 min)
///   build/benchmark/bench_waypoint --benchmark_filter=Fitness
///
/// BM_Fitness/<world>: MCOA (the core's, N 50) on the WaypointProblem (8 waypoints) through
/// optim::Restarts with the planner's settings (restart_stagnation 3, seed_box 0.05,
/// seed_window 2: two waypoints free at a time), from the straight line, 20,000 evaluations,
/// seed 1: the kind of candidates the planner's search evaluates, without its other stages.
/// BM_Planner/<world>: the MCOA planner with warm start "line" (the optimizer alone: no OMPL
/// planner's time in the figure, and the same result every time), max_evaluations 20,000, seed 1.
/// Rates are per CPU second (Google Benchmark's rate counters), a planner's set-up included, the
/// world's not.
/// Worlds: uav (the paper's, one UAV through OMPL), grid40, grid60, random60 (randomBlockMap 60 x
/// 60, density 0.19, seed 1060: never used for tuning). Counters: evals_per_s (evaluations per
/// second of the whole run), best (BM_Fitness: the best fitness) and cost (BM_Planner: the
/// path's cost): the same values before and after a change that keeps the results; hit_rate
/// (BM_Fitness): the fraction of segment look-ups the segment cache answered.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Console.h>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/Restarts.h"
#include "ompl_mcoa/planners/MCOA.h"
#include "ompl_mcoa/planners/WaypointProblem.h"
#include "ompl_mcoa/worlds/Scenario.h"
#include "ompl_mcoa/worlds/grid/GridScenario.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_mcoa::worlds;

namespace
{
    /// The segment cache's look-ups of a problem (hits, all), when it has a cache: the same source
    /// builds against a revision without one, for "before" figures.
    template <typename P>
    auto cacheLookups(const P &p, int) -> decltype(p.segmentCacheStats(), std::pair<double, double>())
    {
        const auto s = p.segmentCacheStats();
        return {static_cast<double>(s.hits), static_cast<double>(s.hits + s.misses)};
    }
    template <typename P>
    std::pair<double, double> cacheLookups(const P &, long)
    {
        return {0.0, 0.0};
    }

    const char *kWorlds[] = {"uav", "grid40", "grid60", "random60"};
    constexpr std::size_t kEvaluations = 20000;

    ScenarioPtr world(int i)
    {
        const std::string name = kWorlds[i];
        if (name == "random60")
        {
            auto map = std::make_shared<grid::GridMap>(grid::randomBlockMap(60, 60, 0.19, 1060));
            return std::make_shared<grid::GridScenario>(map, map->source(), grid::Point{0.5, 59.5},
                                                        grid::Point{59.5, 0.5});
        }
        return makeScenario(name);
    }

    /// A set-up SimpleSetup of the world.
    og::SimpleSetupPtr setup(const Scenario &sc)
    {
        auto ss = sc.makeSetup();
        ss->setup();
        return ss;
    }

    void BM_Fitness(benchmark::State &state)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const auto ss = setup(*world(static_cast<int>(state.range(0))));
        const auto pd = ss->getProblemDefinition();
        double best = 0, hits = 0, lookups = 0;
        for (auto _ : state)
        {
            // A fresh problem per run: what a planner's solve() starts from.
            ompl_mcoa::WaypointProblem problem(ss->getSpaceInformation(), ss->getOptimizationObjective(),
                                               pd->getStartState(0), pd->getGoal()->as<ob::GoalState>()->getState(), 8);
            auto mcoa = ompl_mcoa::optim::createAlgorithm("MCOA");
            mcoa->setPopulationSize(50);
            mcoa->setSeed(1);
            ompl_mcoa::optim::Restarts::Settings rs;  // the planner's: restart_stagnation, seed_box, seed_window
            rs.stagnation = 3;
            rs.margin = 0.05;
            rs.window = 2;
            rs.block = problem.encoder().dimension();
            rs.counts = ompl_mcoa::WaypointProblem::feasibleLimit();
            ompl_mcoa::optim::Restarts restarts(*mcoa, rs);
            ompl_mcoa::optim::Budget budget;
            budget.evaluations = kEvaluations;
            const auto result = restarts.run(problem, budget, {problem.straightLine()});
            best = result.bestValue;
            const auto [h, n] = cacheLookups(problem, 0);
            hits += h;
            lookups += n;
        }
        state.SetLabel(kWorlds[state.range(0)]);
        state.counters["evals_per_s"] =
            benchmark::Counter(static_cast<double>(kEvaluations * state.iterations()), benchmark::Counter::kIsRate);
        state.counters["best"] = best;
        state.counters["hit_rate"] = lookups > 0 ? hits / lookups : 0.0;
    }
    BENCHMARK(BM_Fitness)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->MinTime(2.0);

    void BM_Planner(benchmark::State &state)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        double cost = 0;
        std::size_t evaluations = 0;
        const auto sc = world(static_cast<int>(state.range(0)));
        for (auto _ : state)
        {
            state.PauseTiming();
            const auto ss = setup(*sc);
            auto planner = std::make_shared<ompl_mcoa::MCOA>(ss->getSpaceInformation());
            planner->setSeed(1);
            planner->setWarmStart("line");
            planner->setMaxEvaluations(kEvaluations);
            ss->setPlanner(planner);
            ss->setup();
            state.ResumeTiming();
            ss->solve(60.0);
            evaluations += planner->evaluationCount();
            cost =
                ss->haveExactSolutionPath() ? ss->getSolutionPath().cost(ss->getOptimizationObjective()).value() : -1.0;
        }
        state.SetLabel(kWorlds[state.range(0)]);
        state.counters["evals_per_s"] =
            benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate);
        state.counters["cost"] = cost;
    }
    BENCHMARK(BM_Planner)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->MinTime(2.0);
}  // namespace

BENCHMARK_MAIN();
