// UAV world benchmarks (Google Benchmark): the paper's cost (1 and 5 UAVs, one point at a time
// and a population of 50 in one batch, scalar and vector kernels), a full paper run
// (MCOA, N 50, T 1000, 5 UAVs), and how the threat count scales the paper's cost and the OMPL
// motion check (FCL tree and linear scan). Results and commands: benchmark/RESULTS.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/worlds/uav/PaperCost.h"
#include "ompl_mcoa/worlds/uav/Threats.h"
#include "ompl_mcoa/worlds/uav/UavProblem.h"

using namespace ompl_mcoa::worlds::uav;

namespace
{
    /// Uniform points inside the problem's bounds, row by row.
    std::vector<double> randomPoints(const ompl_mcoa::optim::Problem &p, std::size_t n, unsigned seed)
    {
        std::mt19937_64 rng(seed);
        std::vector<double> x(n * p.dimension());
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t d = 0; d < p.dimension(); ++d)
                x[i * p.dimension() + d] =
                    std::uniform_real_distribution<double>(p.lowerBounds()[d], p.upperBounds()[d])(rng);
        return x;
    }

    void paperCost(benchmark::State &state, unsigned uavs)
    {
        const PaperCost cost(World::paper(), uavs);
        const std::size_t n = 256;
        const auto X = randomPoints(cost, n, 1);
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(cost.fitness(X.data() + (i % n) * cost.dimension()));
            ++i;
        }
        state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
    }

    /// A world with `count` random threats away from start and goal. Radii scale as
    /// 1/sqrt(count) (mean sqrt(1e5 / (pi count)), +-50%), so the threats cover about a tenth
    /// of the 1000 x 1000 map at every count and the clear fraction stays comparable.
    World manyThreats(std::size_t count)
    {
        World w = World::paper();
        w.threats.clear();
        std::mt19937_64 rng(count);
        const double mean = std::sqrt(1e5 / (3.14159265358979 * static_cast<double>(count)));
        std::uniform_real_distribution<double> U(1, 1000), R(0.5 * mean, 1.5 * mean);
        while (w.threats.size() < count)
        {
            Cylinder c{U(rng), U(rng), R(rng)};
            if (std::hypot(c.x - 50, c.y - 150) < 30 || std::hypot(c.x - 900, c.y - 720) < 30)
                continue;
            w.threats.push_back(c);
        }
        return w;
    }
}  // namespace

/// A population of 50 points in one batchFitness() call (what the optimizers do); the time is
/// per point. With kernel = 0 the scalar code (point by point), 1 the best vector kernel.
static void BM_PaperCost_5UAV_Population50(benchmark::State &state)
{
    PaperCost cost(World::paper());
    if (state.range(0) == 0)
        cost.setKernel(PaperCostKernel::Scalar);
    state.SetLabel(toString(cost.kernel()));
    const std::size_t n = 50, batches = 16;
    const auto X = randomPoints(cost, n * batches, 1);
    std::vector<double> f(n);
    std::size_t b = 0;
    for (auto _ : state)
    {
        cost.batchFitness(X.data() + (b++ % batches) * n * cost.dimension(), n, f.data());
        benchmark::DoNotOptimize(f.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
    state.counters["s/eval"] = benchmark::Counter(static_cast<double>(state.iterations() * n),
                                                  benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PaperCost_5UAV_Population50)->ArgName("vector")->Arg(0)->Arg(1);

static void BM_PaperCost_1UAV(benchmark::State &state)
{
    paperCost(state, 1);
}
BENCHMARK(BM_PaperCost_1UAV);

static void BM_PaperCost_5UAV(benchmark::State &state)
{
    paperCost(state, 5);
}
BENCHMARK(BM_PaperCost_5UAV);

// The paper's setting: MCOA, population 50, 1000 iterations, 5 UAVs (dimension 120).
static void BM_PaperRun_MCOA_N50_T1000_5UAV(benchmark::State &state)
{
    const PaperCost cost(World::paper());
    std::uint64_t seed = 1;
    double best = 0, evals = 0;
    for (auto _ : state)
    {
        auto mcoa = ompl_mcoa::optim::createAlgorithm("MCOA");
        mcoa->setPopulationSize(50);
        mcoa->setSeed(seed++);
        ompl_mcoa::optim::Budget b;
        b.iterations = 1000;
        const auto r = mcoa->run(cost, b);
        best = r.bestValue;
        evals = static_cast<double>(r.evaluations);
    }
    state.counters["evaluations"] = evals;
    state.counters["best_cost"] = best;
}
BENCHMARK(BM_PaperRun_MCOA_N50_T1000_5UAV)->Unit(benchmark::kMillisecond)->Iterations(3);

// The paper's cost (one UAV) with 10 .. 10,000 threats: J2 is a scan over every threat, each
// pair first rejected by a box test.
static void BM_PaperCost_1UAV_Threats(benchmark::State &state)
{
    const PaperCost cost(manyThreats(static_cast<std::size_t>(state.range(0))), 1);
    const std::size_t n = 256;
    const auto X = randomPoints(cost, n, 2);
    std::size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(cost.fitness(X.data() + (i % n) * cost.dimension()));
        ++i;
    }
}
BENCHMARK(BM_PaperCost_1UAV_Threats)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000);

// 1024 random 130-unit segments (a typical waypoint step) over the paper's map, 100..400 high.
static std::vector<std::pair<Point3, Point3>> waypointSteps(unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> U(100, 900), A(0, 6.283185307179586), Z(100, 400);
    std::vector<std::pair<Point3, Point3>> segs;
    for (int k = 0; k < 1024; ++k)
    {
        const double x = U(rng), y = U(rng), a = A(rng);
        segs.push_back({{x, y, Z(rng)}, {x + 130 * std::cos(a), y + 130 * std::sin(a), Z(rng)}});
    }
    return segs;
}

// The OMPL side: one exact threat check of a 130-unit segment (a typical waypoint step) with
// the FCL DynamicAABBTree broadphase (arg 1 = 1) or the linear scan (arg 1 = 0).
static void BM_SegmentThreatCheck(benchmark::State &state)
{
    const World w = manyThreats(static_cast<std::size_t>(state.range(0)));
    ThreatField f(w.threats, w.droneRadius, 0, 450);
    f.setLinearScanLimit(state.range(1) ? 0 : w.threats.size());
    const auto segs = waypointSteps(9);
    std::size_t i = 0, clear = 0;
    for (auto _ : state)
    {
        const auto &s = segs[i++ % segs.size()];
        clear += f.segmentClear(s.first, s.second);
    }
    benchmark::DoNotOptimize(clear);
    state.counters["clear_fraction"] = static_cast<double>(clear) / static_cast<double>(i);
}
BENCHMARK(BM_SegmentThreatCheck)
    ->ArgNames({"threats", "fcl"})
    ->Args({10, 0})
    ->Args({10, 1})
    ->Args({100, 0})
    ->Args({100, 1})
    ->Args({1000, 0})
    ->Args({1000, 1})
    ->Args({10000, 0})
    ->Args({10000, 1});

// The whole OMPL motion check in the paper's world (terrain at 0.5-unit resolution with the
// block-maximum skip, then the threats).
static void BM_MotionValidity_PaperWorld(benchmark::State &state)
{
    const UavModel m(World::paper());
    const auto segs = waypointSteps(4);
    std::size_t i = 0, ok = 0;
    for (auto _ : state)
    {
        const auto &s = segs[i++ % segs.size()];
        ok += m.segmentValid(s.first, s.second);
    }
    benchmark::DoNotOptimize(ok);
    state.counters["valid_fraction"] = static_cast<double>(ok) / static_cast<double>(i);
}
BENCHMARK(BM_MotionValidity_PaperWorld);

BENCHMARK_MAIN();
