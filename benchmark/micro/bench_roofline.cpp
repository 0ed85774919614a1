// This machine's roofline for one thread: the peak double-precision rate (independent fused
// multiply-adds, 8 lanes with AVX-512 where the CPU has it, else 4 with AVX2+FMA, else SSE2
// multiply and add) and the memory bandwidth (a STREAM-like triad a = b + s c over 3 x 64 MiB,
// far beyond the caches, and over 3 x 16 KiB, inside L1). benchmark/RESULTS.md, "Roofline",
// relates the worlds' evaluations to these figures. BM_LanesOfAPopulation: what reading a
// population lane by lane from rows costs against a structure of arrays (issue 26's layout
// decision).
//
//   ./build/benchmark/bench_roofline --benchmark_counters_tabular=true
//
// Counters: flop/s (FLOP = one double-precision add or multiply; an FMA is two) and bytes/s
// (24 bytes per triad element: two loads and a store; write-allocate traffic not counted).
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

namespace
{
    constexpr int kChains = 12;        // independent accumulators: enough to cover the FMA latency
    constexpr long kRounds = 1 << 16;  // per benchmark iteration

#if defined(__x86_64__) && defined(__GNUC__)
    typedef double v8 __attribute__((vector_size(64)));
    typedef double v4 __attribute__((vector_size(32)));

    __attribute__((target("avx512f"), noinline)) double fmaAvx512(double seed)
    {
        v8 acc[kChains], m, a;
        for (int k = 0; k < 8; ++k)
            m[k] = 0.999999, a[k] = 1e-9;
        for (int c = 0; c < kChains; ++c)
            for (int k = 0; k < 8; ++k)
                acc[c][k] = seed + c + k;
        for (long r = 0; r < kRounds; ++r)
            for (int c = 0; c < kChains; ++c)
                acc[c] = __builtin_ia32_vfmaddpd512_mask(acc[c], m, a, -1, 4);
        double s = 0;
        for (int c = 0; c < kChains; ++c)
            for (int k = 0; k < 8; ++k)
                s += acc[c][k];
        return s;
    }

    __attribute__((target("avx2,fma"), noinline)) double fmaAvx2(double seed)
    {
        v4 acc[kChains], m, a;
        for (int k = 0; k < 4; ++k)
            m[k] = 0.999999, a[k] = 1e-9;
        for (int c = 0; c < kChains; ++c)
            for (int k = 0; k < 4; ++k)
                acc[c][k] = seed + c + k;
        for (long r = 0; r < kRounds; ++r)
            for (int c = 0; c < kChains; ++c)
                acc[c] = __builtin_ia32_vfmaddpd256(acc[c], m, a);
        double s = 0;
        for (int c = 0; c < kChains; ++c)
            for (int k = 0; k < 4; ++k)
                s += acc[c][k];
        return s;
    }
#endif

    void peak(benchmark::State &state, int lanes)
    {
#if defined(__x86_64__) && defined(__GNUC__)
        if ((lanes == 8 && !__builtin_cpu_supports("avx512f")) ||
            (lanes == 4 && !(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))))
        {
            state.SkipWithError("this CPU lacks the instruction set");
            return;
        }
        double seed = 1;
        for (auto _ : state)
        {
            seed = lanes == 8 ? fmaAvx512(seed) : fmaAvx2(seed);
            benchmark::DoNotOptimize(seed);
        }
        const double flops = 2.0 * lanes * kChains * kRounds * static_cast<double>(state.iterations());
        state.counters["flop/s"] = benchmark::Counter(flops, benchmark::Counter::kIsRate);
#else
        (void)lanes;
        state.SkipWithError("x86-64 with GCC or Clang only");
#endif
    }

    void triad(benchmark::State &state)
    {
        const auto n = static_cast<std::size_t>(state.range(0));
        std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
        const double s = 0.5;
        for (auto _ : state)
        {
            for (std::size_t i = 0; i < n; ++i)
                a[i] = b[i] + s * c[i];
            benchmark::DoNotOptimize(a.data());
            benchmark::ClobberMemory();
        }
        state.counters["bytes/s"] = benchmark::Counter(
            24.0 * static_cast<double>(n) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    }
}  // namespace

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

namespace
{
    /// Reads a population of 50 5-UAV points (256 paths of 24 doubles, the paper cost's batch)
    /// lane by lane, 8 paths at a time: from rows with hardware gathers (what PaperCost's
    /// kernel does) or from a structure of arrays with plain loads. Returns a checksum.
    __attribute__((target("avx512f"), noinline)) double readLanes(const double *data, bool rows)
    {
        constexpr int P = 256, B = 24;
        __m512d acc = _mm512_setzero_pd();
        for (int g = 0; g < P / 8; ++g)
        {
            alignas(64) long long off[8];
            for (int l = 0; l < 8; ++l)
                off[l] = (g * 8 + l) * B;
            const __m512i o = _mm512_load_si512(off);
            for (int j = 0; j < B; ++j)
                acc = _mm512_add_pd(acc,
                                    rows ? _mm512_i64gather_pd(o, data + j, 8) : _mm512_loadu_pd(data + j * P + g * 8));
        }
        return _mm512_reduce_add_pd(acc);
    }
}  // namespace

/// Per 5-UAV point (a 256-path batch is 51.2 points): arg 1 = rows and gathers, 0 = arrays.
static void BM_LanesOfAPopulation(benchmark::State &state)
{
    if (!__builtin_cpu_supports("avx512f"))
    {
        state.SkipWithError("this CPU lacks AVX-512");
        return;
    }
    std::vector<double> data(256 * 24);
    for (std::size_t i = 0; i < data.size(); ++i)
        data[i] = 1e-3 * static_cast<double>(i);
    for (auto _ : state)
        benchmark::DoNotOptimize(readLanes(data.data(), state.range(0) != 0));
    state.counters["s/eval"] = benchmark::Counter(51.2 * static_cast<double>(state.iterations()),
                                                  benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LanesOfAPopulation)->ArgName("rows")->Arg(1)->Arg(0);
#endif

static void BM_PeakFma_Avx512(benchmark::State &s)
{
    peak(s, 8);
}
static void BM_PeakFma_Avx2(benchmark::State &s)
{
    peak(s, 4);
}
BENCHMARK(BM_PeakFma_Avx512);
BENCHMARK(BM_PeakFma_Avx2);
BENCHMARK(triad)->Name("BM_Triad")->Arg(8 << 20)->Arg(2 << 10);  // 3 x 64 MiB (memory), 3 x 16 KiB (L1)

BENCHMARK_MAIN();
