/// MCOA on a 30-dimensional shifted sphere and shifted Rastrigin: prints the convergence (best
/// value every 100 iterations) and the evaluations used. The optimizer core only; no OMPL.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/optim/TestFunctions.h"

using namespace ompl_mcoa::optim;

int main(int argc, char **argv)
{
    const std::string name = argc > 1 ? argv[1] : "MCOA";
    const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
    const std::size_t dim = 30;
    struct Case
    {
        TestFunction fn;
        double lo, hi;
    } cases[] = {{TestFunction::Sphere, -100, 100}, {TestFunction::Rastrigin, -5.12, 5.12}};
    try
    {
        for (const auto &c : cases)
        {
            auto problem = makeTestProblem(c.fn, dim, c.lo, c.hi, testShift(dim, 0.4 * c.hi));
            auto algo = createAlgorithm(name);
            algo->setPopulationSize(50);
            algo->setSeed(seed);
            Budget budget;
            budget.iterations = 1000;
            const Result r = algo->run(*problem, budget);
            std::printf("%s on %s (N = 50, T = 1000, seed %llu)\n", algo->name().c_str(), problem->name().c_str(),
                        static_cast<unsigned long long>(seed));
            std::printf("  %9s %12s %14s\n", "iteration", "evaluations", "best");
            for (const auto &h : r.history)
                if (h.iteration % 100 == 0)
                    std::printf("  %9zu %12zu %14.6e\n", h.iteration, h.evaluations, h.best);
            std::printf("  best %.6e after %zu evaluations, %zu iterations (stopped by %s)\n\n", r.bestValue,
                        r.evaluations, r.iterations, toString(r.reason));
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    }
    return 0;
}
