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
// iterations), overshoot_max_ms, evaluations per run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "ompl_mcoa/planners/MCOA.h"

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

    void deadline(benchmark::State &state, const char *warmStart)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const double budget = 0.2;
        double worst = 0.0, sum = 0.0, evals = 0.0;
        std::size_t runs = 0;
        for (auto _ : state)
        {
            auto ss = world();
            auto p = std::make_shared<ompl_mcoa::MCOA>(ss->getSpaceInformation());
            p->setPopulationSize(1000);
            p->setIterations(1000);
            p->setWarmStart(warmStart);
            p->setSeed(1 + runs);
            ss->setPlanner(p);
            ss->setup();
            const auto t0 = std::chrono::steady_clock::now();
            ss->solve(budget);
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            state.SetIterationTime(elapsed);
            const double over = (elapsed - budget) * 1e3;
            worst = std::max(worst, over);
            sum += over;
            evals += static_cast<double>(p->evaluationCount());
            ++runs;
        }
        state.counters["overshoot_ms"] = sum / static_cast<double>(runs);
        state.counters["overshoot_max_ms"] = worst;
        state.counters["evaluations"] = evals / static_cast<double>(runs);
    }
}  // namespace

BENCHMARK_CAPTURE(deadline, warm_start_off, "off")->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(deadline, warm_start_auto, "auto")->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
