// How far past its deadline does MetaheuristicPlanner::solve() return?
//
// solve(0.2 s) with population 1000 (the initial population alone is 1000 evaluations, so a
// planner that checked the deadline only between iterations would overshoot by a whole
// population's worth of evaluations). The planner passes the termination condition to the
// optimizer core as Budget::stop, which is checked before every evaluation.
//
// Worlds: R^2 [0, 100]^2 with 300 random discs (seeded), OMPL's DiscreteMotionValidator at the
// default 1 % resolution, 8 waypoints; start (2, 2), goal (98, 98).
// Cases: warm start off (the optimizer alone) and the default warm start (auto: the line is
// blocked, so RRTConnect runs first within its share, then the optimizer).
// Counters: overshoot_ms = wall time of SimpleSetup::solve(0.2) minus 200 ms (mean over the
// iterations), overshoot_max_ms, evaluations per run; cpu_after_deadline_ms (mean, max): the
// process CPU time spent after the deadline (what the planner itself adds; on a loaded machine
// the wall-clock overshoot adds the scheduler's delays).
//
// The largest accepted sizes (issue 12: solve() returns within 20 ms of its deadline in every
// case): population x waypoints at the search memory limit (kMaxSearchMemoryBytes), both ways
// round - the most waypoints (1000, so 65 individuals) and the most individuals at 8 waypoints
// (8192) - at a 50 ms limit, warm start off and auto, polish on (the default); and the most
// waypoints on the paper's grid20 map with the grid's corner refiner (as mcoa_plan runs it).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "ompl_mcoa/planners/MCOA.h"
#include "ompl_mcoa/worlds/grid/GridScenario.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Disc
    {
        double x, y, r;
    };

    std::vector<Disc> clutter()
    {
        std::mt19937 gen(11);
        std::uniform_real_distribution<double> pos(5.0, 95.0), rad(1.0, 3.0);
        std::vector<Disc> d;
        while (d.size() < 300)
        {
            Disc c{pos(gen), pos(gen), rad(gen)};
            if (std::hypot(c.x - 2, c.y - 2) > c.r + 1 && std::hypot(c.x - 98, c.y - 98) > c.r + 1)
                d.push_back(c);
        }
        return d;
    }

    og::SimpleSetupPtr world()
    {
        static const std::vector<Disc> discs = clutter();
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 100.0);
        auto ss = std::make_shared<og::SimpleSetup>(space);
        ss->setStateValidityChecker(
            [](const ob::State *s)
            {
                const double *p = s->as<ob::RealVectorStateSpace::StateType>()->values;
                for (const auto &d : discs)
                    if (std::hypot(p[0] - d.x, p[1] - d.y) < d.r)
                        return false;
                return true;
            });
        ob::ScopedState<> a(space), b(space);
        a[0] = 2;
        a[1] = 2;
        b[0] = 98;
        b[1] = 98;
        ss->setStartAndGoalStates(a, b);
        return ss;
    }

    /// CPU time of this process (all its threads), seconds.
    double processCpu()
    {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
    }

    void deadline(benchmark::State &state, const char *warmStart, unsigned population = 1000, unsigned waypoints = 8,
                  double budget = 0.2, const char *grid = nullptr)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        double worst = 0.0, sum = 0.0, evals = 0.0, cpuWorst = 0.0, cpuSum = 0.0;
        std::size_t runs = 0;
        for (auto _ : state)
        {
            const auto scenario = grid ? ompl_mcoa::worlds::grid::makeGridScenario(grid) : nullptr;
            auto ss = scenario ? scenario->makeSetup() : world();
            auto p = std::make_shared<ompl_mcoa::MCOA>(ss->getSpaceInformation());
            if (scenario)
                p->setPathRefiner(scenario->pathRefiner());  // as mcoa_plan installs it
            p->setPopulationSize(population);
            p->setWaypoints(waypoints);
            p->setIterations(1000);
            p->setWarmStart(warmStart);
            p->setSeed(1 + runs);
            ss->setPlanner(p);
            ss->setup();
            const auto t0 = std::chrono::steady_clock::now();
            const auto end = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(budget));
            // A watcher notes the process CPU clock at the deadline: the CPU spent after it is
            // the planner's own overshoot (the watcher costs nothing while it sleeps); the rest
            // of the wall-clock overshoot is the machine's scheduling.
            std::atomic<double> cpuAtDeadline{-1.0};
            std::thread watcher(
                [&]
                {
                    std::this_thread::sleep_until(end);
                    cpuAtDeadline.store(processCpu());
                });
            ss->solve(ompl::base::timedPlannerTerminationCondition(budget));
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const double cpuNow = processCpu();
            watcher.join();  // a solve() that returns early waits here for the watcher
            const double cpuAfter = std::max(0.0, (cpuNow - cpuAtDeadline.load()) * 1e3);
            state.SetIterationTime(elapsed);
            const double over = (elapsed - budget) * 1e3;
            worst = std::max(worst, over);
            sum += over;
            cpuWorst = std::max(cpuWorst, cpuAfter);
            cpuSum += cpuAfter;
            evals += static_cast<double>(p->evaluationCount());
            ++runs;
        }
        state.counters["overshoot_ms"] = sum / static_cast<double>(runs);
        state.counters["overshoot_max_ms"] = worst;
        state.counters["cpu_after_deadline_ms"] = cpuSum / static_cast<double>(runs);
        state.counters["cpu_after_deadline_max_ms"] = cpuWorst;
        state.counters["evaluations"] = evals / static_cast<double>(runs);
    }
}  // namespace

BENCHMARK_CAPTURE(deadline, warm_start_off, "off")->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(deadline, warm_start_auto, "auto")->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

// The largest accepted searches: population x waypoints x 2 reals x 8 bytes at the limit.
constexpr unsigned kMostWaypoints = 1000;
constexpr auto kFewestIndividuals = static_cast<unsigned>(ompl_mcoa::kMaxSearchMemoryBytes / (8 * 2 * kMostWaypoints));
constexpr auto kMostIndividuals = static_cast<unsigned>(ompl_mcoa::kMaxSearchMemoryBytes / (8 * 2 * 8));
BENCHMARK_CAPTURE(deadline, largest_waypoints_off, "off", kFewestIndividuals, kMostWaypoints, 0.05)
    ->UseManualTime()
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(deadline, largest_waypoints_auto, "auto", kFewestIndividuals, kMostWaypoints, 0.05)
    ->UseManualTime()
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);
// The grid world with its corner refiner, as mcoa_plan runs it (the refiner once ran 27 ms past
// the deadline on a 1000-waypoint warm-start path).
BENCHMARK_CAPTURE(deadline, largest_waypoints_grid20_auto, "auto", kFewestIndividuals, kMostWaypoints, 0.05, "grid20")
    ->UseManualTime()
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(deadline, largest_population_off, "off", kMostIndividuals, 8, 0.05)
    ->UseManualTime()
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(deadline, largest_population_auto, "auto", kMostIndividuals, 8, 0.05)
    ->UseManualTime()
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
