// A user's program built against the installed package, as the README shows it: the drop-in
// MCOA planner on an OMPL SimpleSetup (R^2 with one disc), and the optimizer core on its own.
// Exits 1 unless the planner finds an exact, valid path and the optimizer gets near the optimum.
#include <cmath>
#include <cstdio>
#include <memory>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl_mcoa/optim/Registry.h>
#include <ompl_mcoa/optim/TestFunctions.h>
#include <ompl_mcoa/planners/MCOA.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main()
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 10.0);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker(
        [](const ob::State *s)
        {
            const auto *v = s->as<ob::RealVectorStateSpace::StateType>();
            return std::hypot(v->values[0] - 5.0, v->values[1] - 5.0) > 2.0;
        });
    ob::ScopedState<> start(space), goal(space);
    start[0] = start[1] = 1.0;
    goal[0] = goal[1] = 9.0;
    ss.setStartAndGoalStates(start, goal);
    ss.setPlanner(std::make_shared<ompl_mcoa::MCOA>(ss.getSpaceInformation()));
    const ob::PlannerStatus status = ss.solve(1.0);
    const bool planned = status == ob::PlannerStatus::EXACT_SOLUTION && ss.getSolutionPath().check();
    std::printf("consumer: MCOA planner %s, path length %.3f\n", status.asString().c_str(),
                planned ? ss.getSolutionPath().length() : -1.0);

    using namespace ompl_mcoa::optim;
    auto p = makeTestProblem(TestFunction::Sphere, 5, -10, 10, testShift(5, 4));
    auto a = createAlgorithm("MCOA");
    a->setPopulationSize(20);
    Budget b;
    b.iterations = 200;
    const Result r = a->run(*p, b);
    std::printf("consumer: MCOA optimizer best %.3e after %zu evaluations\n", r.bestValue, r.evaluations);
    return planned && r.bestValue < 1e-2 ? 0 : 1;
}
