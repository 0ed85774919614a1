// Overhead of the optimizer core per function evaluation on a trivial fitness (so that the
// time measured is the algorithm's own bookkeeping and update rules), D = 24 and 120, N = 50,
// beside pagmo2's PSO on the same fitness and the same evaluation count. Two trivial fitnesses,
// because MCOA and COA take other branches (the reference's) on negative values: "signed" is
// x_0 over [-100, 100] (negative half the time), "positive" is x_0 + 200 (always positive).
//
//   ./build/benchmark/bench_core --benchmark_counters_tabular=true
//
// Arguments: D, then 1 = positive, 0 = signed. Counter s/eval = CPU time of the runs / their
// evaluations (e.g. 185n = 185 ns).
#include <benchmark/benchmark.h>

#include "ompl_mcoa/optim/Registry.h"

#ifdef OMPL_MCOA_HAVE_PAGMO
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#endif

using namespace ompl_mcoa::optim;

namespace
{
    constexpr std::size_t kPop = 50;
    constexpr std::size_t kIters = 200;

    double trivialSigned(const double *x, std::size_t)
    {
        return x[0];
    }

    double trivialPositive(const double *x, std::size_t)
    {
        return x[0] + 200.0;
    }

    void coreOverhead(benchmark::State &state, const std::string &name)
    {
        const auto d = static_cast<std::size_t>(state.range(0));
        const bool positive = state.range(1) != 0;
        FunctionProblem p(d, -100.0, 100.0, positive ? trivialPositive : trivialSigned,
                          positive ? "trivial-positive" : "trivial-signed");
        std::size_t evals = 0;
        for (auto _ : state)
        {
            auto a = createAlgorithm(name);
            a->setPopulationSize(kPop);
            a->setSeed(1);
            Budget b;
            b.iterations = kIters;
            const Result r = a->run(p, b);
            evals += r.evaluations;
            benchmark::DoNotOptimize(r.bestValue);
        }
        state.SetItemsProcessed(static_cast<int64_t>(evals));
        state.counters["s/eval"] =
            benchmark::Counter(static_cast<double>(evals), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    }
}  // namespace

static void BM_Core_MCOA(benchmark::State &s)
{
    coreOverhead(s, "MCOA");
}
static void BM_Core_COA(benchmark::State &s)
{
    coreOverhead(s, "COA");
}
static void dimsAndSigns(benchmark::internal::Benchmark *b)
{
    b->ArgNames({"D", "positive"});
    for (int positive : {1, 0})
        for (int d : {24, 120})
            b->Args({d, positive});
}
BENCHMARK(BM_Core_MCOA)->Apply(dimsAndSigns)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Core_COA)->Apply(dimsAndSigns)->Unit(benchmark::kMillisecond);

// Every registered optimizer, for the record (the lead's table in RESULTS.md).
static void BM_Core_All(benchmark::State &s)
{
    const auto list = listAlgorithms();
    coreOverhead(s, list.at(static_cast<std::size_t>(s.range(2))).name);
    s.SetLabel(list.at(static_cast<std::size_t>(s.range(2))).name);
}
static void allArgs(benchmark::internal::Benchmark *b)
{
    b->ArgNames({"D", "positive", "algorithm"});
    for (std::size_t i = 0; i < listAlgorithms().size(); ++i)
        for (int positive : {1, 0})
            for (int d : {24, 120})
                b->Args({d, positive, static_cast<int64_t>(i)});
}
BENCHMARK(BM_Core_All)->Apply(allArgs)->Unit(benchmark::kMillisecond);

#ifdef OMPL_MCOA_HAVE_PAGMO
namespace
{
    struct TrivialUDP
    {
        unsigned dim{24};
        double offset{0};
        pagmo::vector_double fitness(const pagmo::vector_double &x) const
        {
            return {x[0] + offset};
        }
        std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const
        {
            return {pagmo::vector_double(dim, -100.0), pagmo::vector_double(dim, 100.0)};
        }
    };
}  // namespace

static void BM_Pagmo_PSO(benchmark::State &state)
{
    const auto d = static_cast<unsigned>(state.range(0));
    std::size_t evals = 0;
    for (auto _ : state)
    {
        pagmo::problem prob{TrivialUDP{d, state.range(1) != 0 ? 200.0 : 0.0}};
        pagmo::population pop{prob, kPop, 1u};
        pagmo::algorithm algo{pagmo::pso(static_cast<unsigned>(kIters))};
        algo.set_seed(1u);
        pop = algo.evolve(pop);
        evals += pop.get_problem().get_fevals();
        benchmark::DoNotOptimize(pop.champion_f());
    }
    state.SetItemsProcessed(static_cast<int64_t>(evals));
    state.counters["s/eval"] =
        benchmark::Counter(static_cast<double>(evals), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Pagmo_PSO)->Apply(dimsAndSigns)->Unit(benchmark::kMillisecond);
#endif

BENCHMARK_MAIN();
