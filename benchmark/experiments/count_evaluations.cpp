// Evaluations each optimizer actually spends under the paper's budget: population 50,
// 1000 iterations, D = 120 (the UAV experiment's dimension), here on a shifted sphere over
// [-100, 100]^120 (the count does not depend on the fitness for most algorithms; for those
// whose branches depend on it, seeds 1..3 are run and the range is printed).
// Prints a Markdown table for benchmark/RESULTS.md:
//
//   ./build/benchmark/mcoa_count_evaluations
//
// Every registered algorithm is listed with its default parameters; kVariants adds rows for
// the non-default budget modes (each helper edits only its own lines).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/TestFunctions.h"

using namespace ompl_mcoa::optim;

namespace
{
    constexpr std::size_t kPop = 50, kIters = 1000, kDim = 120;

    struct Variant
    {
        const char *name;
        const char *param;  ///< "key=value"
        const char *value;
    };

    const std::vector<Variant> kVariants = {
        {"LEA", "budget_mode", "iterations"},  // (bla) T as passes instead of LEA's MaxFEs
        {"HEOA", "mode", "generation"},        // (bla) one round of N evaluations per iteration
    };

    /// Evaluations of seeds 1..3 as "a" or "a .. b".
    std::string count(const std::string &name, const char *param, const char *value, const Problem &p)
    {
        std::size_t lo = static_cast<std::size_t>(-1), hi = 0;
        for (std::uint64_t seed = 1; seed <= 3; ++seed)
        {
            auto a = createAlgorithm(name);
            a->setPopulationSize(kPop);
            a->setSeed(seed);
            if (param)
                a->params().set(param, value);
            Budget b;
            b.iterations = kIters;
            const Result r = a->run(p, b);
            lo = std::min(lo, r.evaluations);
            hi = std::max(hi, r.evaluations);
        }
        auto str = [](std::size_t v)
        {
            std::string s = std::to_string(v);
            for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3)
                s.insert(static_cast<std::size_t>(i), ",");
            return s;
        };
        return lo == hi ? str(lo) : str(lo) + " .. " + str(hi);
    }
}  // namespace

int main(int argc, char **argv)
{
    // No options: --help says what the program prints; anything else is bad input (exit 2).
    if (argc > 1)
    {
        const std::string a = argv[1];
        if (argc == 2 && (a == "--help" || a == "-h"))
        {
            std::printf("mcoa_count_evaluations: prints, as a Markdown table, the evaluations each optimizer spends "
                        "under the paper's budget (N = %zu, T = %zu, D = %zu); it takes no options\n",
                        kPop, kIters, kDim);
            return 0;
        }
        std::fprintf(stderr, "mcoa_count_evaluations: takes no options ('%s' given; --help)\n", a.c_str());
        return 2;
    }
    const auto p = makeTestProblem(TestFunction::Sphere, kDim, -100.0, 100.0, testShift(kDim, 40.0));
    std::printf("| algorithm | parameters | evaluations (N = %zu, T = %zu, D = %zu) |\n", kPop, kIters, kDim);
    std::printf("|---|---|---:|\n");
    for (const auto &info : listAlgorithms())
    {
        std::printf("| %s | defaults | %s |\n", info.name.c_str(), count(info.name, nullptr, nullptr, *p).c_str());
        std::fflush(stdout);
        for (const auto &v : kVariants)
            if (info.name == v.name)
                std::printf("| %s | %s=%s | %s |\n", v.name, v.param, v.value,
                            count(v.name, v.param, v.value, *p).c_str());
    }
    return 0;
}
