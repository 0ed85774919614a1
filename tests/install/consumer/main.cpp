// A user's program built against the installed package: runs MCOA on a shifted sphere and
// fails (exit 1) unless it gets close to the optimum.
#include <cstdio>
#include <ompl_mcoa/optim/Registry.h>
#include <ompl_mcoa/optim/TestFunctions.h>

int main()
{
    using namespace ompl_mcoa::optim;
    auto p = makeTestProblem(TestFunction::Sphere, 5, -10, 10, testShift(5, 4));
    auto a = createAlgorithm("MCOA");
    a->setPopulationSize(20);
    Budget b;
    b.iterations = 200;
    const Result r = a->run(*p, b);
    std::printf("consumer: MCOA best %.3e after %zu evaluations\n", r.bestValue, r.evaluations);
    return r.bestValue < 1e-2 ? 0 : 1;
}
