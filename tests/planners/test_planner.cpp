// MetaheuristicPlanner / MCOA: quality on known answers, the OMPL planner contract, statuses,
// determinism, termination, Benchmark integration.
#include <atomic>
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DiscreteStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "TestWorlds.h"
#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/MCOAPlanner.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_mcoa::MetaheuristicPlanner;

namespace
{
    const testworlds::LogLevel quiet(ompl::msg::LOG_WARN);

    std::shared_ptr<MetaheuristicPlanner> planner(const og::SimpleSetupPtr &ss, const std::string &name = "MCOA",
                                                  unsigned pop = 30, unsigned iters = 200, unsigned wps = 8)
    {
        auto p = std::make_shared<MetaheuristicPlanner>(ss->getSpaceInformation(), name);
        p->setPopulationSize(pop);
        p->setIterations(iters);
        p->set("schedules", "1");  // the iterations are the budget: no clock
        p->setWaypoints(wps);
        p->setSeed(7);
        p->setWarmStart("off");           // tests measure the optimizer, not RRTConnect
        p->set("local_refinement", "0");  // nor the planner's refinement and restarts (own tests)
        p->set("restart_stagnation", "0");
        p->set("simplify", "0");
        p->set("persist", "0");
        ss->setPlanner(p);
        return p;
    }

    /// Runs to the end of the iteration budget (no clock involved).
    ob::PlannerStatus solveAll(const og::SimpleSetupPtr &ss)
    {
        return ss->solve(ob::PlannerTerminationCondition([] { return false; }));
    }

    double solutionCost(const og::SimpleSetupPtr &ss)
    {
        return ss->getSolutionPath().cost(ss->getProblemDefinition()->getOptimizationObjective()).value();
    }
}  // namespace

TEST(Planner, NameIsTheOptimizersAndUnknownNamesListValidOnes)
{
    auto ss = testworlds::free({1, 1}, {9, 9});
    EXPECT_EQ(MetaheuristicPlanner(ss->getSpaceInformation(), "coa").getName(), "COA");
    EXPECT_EQ(ompl_mcoa::MCOAPlanner(ss->getSpaceInformation()).getName(), "MCOA");
    try
    {
        MetaheuristicPlanner p(ss->getSpaceInformation(), "NoSuchThing");
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("MCOA"), std::string::npos);
    }
}

TEST(Planner, FreeR2ConvergesToTheStraightLine)
{
    auto ss = testworlds::free({1, 2}, {9, 8});
    planner(ss, "MCOA", 30, 300);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(solutionCost(ss), 10.0, 1e-3 * 10.0);
    EXPECT_TRUE(ss->getSolutionPath().check());
    // In the line frame the straight line is the origin, which MCOA is drawn to; a
    // translation-invariant optimizer in absolute coordinates shows real convergence.
    auto ss2 = testworlds::free({1, 2}, {9, 8});
    auto p = planner(ss2, "PSO", 30, 300);
    p->set("frame", "absolute");
    ASSERT_EQ(solveAll(ss2), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(solutionCost(ss2), 10.0, 1e-3 * 10.0);
}

TEST(Planner, FreeSE3GivesValidStates)
{
    auto space = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds b(3);
    b.setLow(0.0);
    b.setHigh(10.0);
    space->setBounds(b);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([&](const ob::State *s) { return space->satisfiesBounds(s); });
    ob::ScopedState<ob::SE3StateSpace> s(space), g(space);
    s->setXYZ(1, 1, 1);
    s->rotation().setIdentity();
    g->setXYZ(9, 8, 7);
    g->rotation().setAxisAngle(0, 0, 1, 2.0);
    ss->setStartAndGoalStates(s, g);
    auto p = planner(ss, "MCOA", 20, 100, 4);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(p->waypointProblem()->dimension(), 24u);  // 4 x (3 + 3)
    const auto &path = ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const auto &r = path.getState(i)->as<ob::SE3StateSpace::StateType>()->rotation();
        EXPECT_NEAR(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w, 1.0, 1e-9);
    }
    EXPECT_LT(solutionCost(ss), 1.01 * space->distance(s.get(), g.get()));
}

TEST(Planner, FreeR3ConvergesToTheStraightLine)
{
    auto ss = testworlds::free({1, 1, 1}, {9, 7, 5});
    planner(ss, "MCOA", 30, 300);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    const double d = std::sqrt(64.0 + 36.0 + 16.0);
    EXPECT_NEAR(solutionCost(ss), d, 1e-3 * d);
}

TEST(Planner, OneDiscNearTheTangentArcTangentOptimum)
{
    auto ss = testworlds::discWorld();
    // Tolerance measured: MCOA, population 50, 1000 iterations, 8 waypoints, warm start off,
    // seeds 1..10 gave 9.048 .. 9.215 (mean 9.132), i.e. at most 2.1 % above the
    // tangent-arc-tangent length 9.0226; 9 straight segments cannot do better than about 9.03.
    planner(ss, "MCOA", 50, 1000);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    const auto &path = ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    EXPECT_TRUE(testworlds::pathValidFine(path, testworlds::oneDisc()));
    const double optimum = testworlds::tangentArcTangent(4.0, 2.0);  // 9.0226
    const double cost = solutionCost(ss);
    EXPECT_GE(cost, optimum - 1e-9);  // straight segments cannot beat the arc
    EXPECT_LE(cost, optimum * 1.03) << "cost " << cost << " optimum " << optimum;
}

TEST(Planner, SE2ProblemGivesValidStates)
{
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds b(2);
    b.setLow(0.0);
    b.setHigh(10.0);
    space->setBounds(b);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    auto si = ss->getSpaceInformation();
    ss->setStateValidityChecker(std::make_shared<testworlds::Checker>(si, testworlds::oneDisc()));
    si->setStateValidityCheckingResolution(0.002);
    ob::ScopedState<ob::SE2StateSpace> s(space), g(space);
    s->setXY(1, 5);
    s->setYaw(0.3);
    g->setXY(9, 5);
    g->setYaw(-2.5);
    ss->setStartAndGoalStates(s, g);
    planner(ss, "MCOA", 30, 150, 6);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    const auto &path = ss->getSolutionPath();
    EXPECT_EQ(path.getStateCount(), 8u);
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        EXPECT_TRUE(si->isValid(path.getState(i)) && si->satisfiesBounds(path.getState(i)));
    EXPECT_TRUE(path.check());
    EXPECT_TRUE(testworlds::pathValidFine(path, testworlds::oneDisc()));
}

TEST(Planner, InvalidStartStatus)
{
    auto ss = testworlds::plane(testworlds::oneDisc(), {5, 5}, {9, 5});
    planner(ss);
    EXPECT_EQ(solveAll(ss), ob::PlannerStatus::INVALID_START);
}

TEST(Planner, InvalidGoalStatus)
{
    auto ss = testworlds::plane(testworlds::oneDisc(), {1, 5}, {5, 5.5});
    planner(ss);
    EXPECT_EQ(solveAll(ss), ob::PlannerStatus::INVALID_GOAL);
}

namespace
{
    class NotSampleable : public ob::Goal
    {
    public:
        using ob::Goal::Goal;
        bool isSatisfied(const ob::State *) const override
        {
            return false;
        }
    };
}  // namespace

TEST(Planner, UnrecognizedGoalTypeStatus)
{
    auto ss = testworlds::free({1, 1}, {9, 9});
    ss->setGoal(std::make_shared<NotSampleable>(ss->getSpaceInformation()));
    planner(ss);
    EXPECT_EQ(solveAll(ss), ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
}

TEST(Planner, UnsupportedSpaceIsRefusedWithAFailureStatus)
{
    auto space = std::make_shared<ob::DiscreteStateSpace>(0, 9);
    space->setName("Rooms");
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State *) { return true; });
    ob::ScopedState<> s(space), g(space);
    s->as<ob::DiscreteStateSpace::StateType>()->value = 1;
    g->as<ob::DiscreteStateSpace::StateType>()->value = 8;
    ss->setStartAndGoalStates(s, g);
    auto p = planner(ss);
    const auto status = solveAll(ss);
    EXPECT_EQ(status, ob::PlannerStatus::ABORT);
    EXPECT_FALSE(ss->haveSolutionPath());
    EXPECT_NE(p->unsupportedReason().find("Rooms"), std::string::npos) << p->unsupportedReason();
}

TEST(Planner, SameOmplSeedSameBitsIncludingTheRRTConnectWarmStart)
{
    auto run = [](std::uint_fast32_t seed)
    {
        ompl::RNG::setSeed(seed);
        auto ss = testworlds::discWorld();
        auto p = planner(ss, "MCOA", 20, 40, 6);
        p->setSeed(0);            // from ompl::RNG
        p->setWarmStart("auto");  // line invalid -> RRTConnect seeds the population
        EXPECT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
        std::vector<double> out;
        const auto &path = ss->getSolutionPath();
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            for (int k = 0; k < 2; ++k)
                out.push_back(path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values[k]);
        out.push_back(static_cast<double>(p->usedSeed()));
        return out;
    };
    const auto a = run(4242), b = run(4242), c = run(4243);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_EQ(a[i], b[i]) << i;  // bit for bit
    EXPECT_NE(a.back(), c.back());   // the optimizer's seed does come from ompl::RNG
    EXPECT_NE(a, c);
}

TEST(Planner, StopsBetweenEvaluationsNotAtTheEndOfAnIteration)
{
    auto ss = testworlds::discWorld();
    auto p = planner(ss, "MCOA", 1000, 100);
    std::atomic<int> calls{0};
    const int limit = 150;
    const auto status = ss->solve(ob::PlannerTerminationCondition([&] { return ++calls > limit; }));
    // The initial population alone is 1000 evaluations: stopping inside it proves the ptc is
    // checked between evaluations.
    EXPECT_LE(p->evaluationCount(), static_cast<std::size_t>(limit));
    EXPECT_GE(p->evaluationCount(), static_cast<std::size_t>(limit) - 5);
    EXPECT_EQ(p->optimizer().result().iterations, 0u);
    EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION);
}

TEST(Planner, AlwaysTrueTerminationReturnsAtOnceAndClearIsRepeatable)
{
    auto ss = testworlds::discWorld();
    auto p = planner(ss);
    EXPECT_EQ(ss->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
    EXPECT_EQ(p->evaluationCount(), 0u);
    p->clear();
    p->clear();
    ss->clear();
    EXPECT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    // once a solution exists, an always-true ptc still reports it
    EXPECT_EQ(ss->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST(Planner, ResumeWithoutClearNeverReportsAHigherCost)
{
    auto ss = testworlds::discWorld();
    auto p = planner(ss, "MCOA", 20, 100, 6);
    std::vector<double> costs;
    std::size_t lastEvals = 0;
    for (int round = 0; round < 5; ++round)
    {
        int calls = 0;
        const auto status = ss->solve(ob::PlannerTerminationCondition([&] { return ++calls > 300; }));
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
            continue;
        costs.push_back(solutionCost(ss));
        EXPECT_GT(p->optimizer().result().evaluations, lastEvals);  // the same search continues
        lastEvals = p->optimizer().result().evaluations;
    }
    ASSERT_GE(costs.size(), 3u);
    for (std::size_t i = 1; i < costs.size(); ++i)
        EXPECT_LE(costs[i], costs[i - 1]);
    EXPECT_LT(costs.back(), costs.front());
}

TEST(Planner, IntermediateSolutionsOnEveryImprovement)
{
    auto ss = testworlds::discWorld();
    planner(ss, "MCOA", 20, 50, 6);
    std::vector<double> costs;
    ss->getProblemDefinition()->setIntermediateSolutionCallback(
        [&](const ob::Planner *, const std::vector<const ob::State *> &states, const ob::Cost c)
        {
            EXPECT_EQ(states.size(), 8u);
            costs.push_back(c.value());
        });
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_GE(costs.size(), 2u);
    for (std::size_t i = 1; i < costs.size(); ++i)
        EXPECT_LT(costs[i], costs[i - 1]);
    EXPECT_DOUBLE_EQ(costs.back(), solutionCost(ss));
}

TEST(Planner, InfiniteThresholdStopsAtTheFirstFeasiblePath)
{
    auto ss = testworlds::discWorld();
    auto p = planner(ss, "MCOA", 30, 1000);
    auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(ss->getSpaceInformation());
    opt->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
    ss->setOptimizationObjective(opt);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss->getSolutionPath().check());
    EXPECT_LT(p->evaluationCount(), 30u * 1000u / 10u);  // stopped far before the budget
    EXPECT_TRUE(ss->getProblemDefinition()->hasOptimizedSolution());
}

TEST(Planner, OptimizedOnlyWhenTheThresholdIsMet)
{
    {
        auto ss = testworlds::free({1, 2}, {9, 8});
        planner(ss, "MCOA", 20, 100);
        auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(ss->getSpaceInformation());
        opt->setCostThreshold(ob::Cost(12.0));
        ss->setOptimizationObjective(opt);
        ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(ss->getProblemDefinition()->hasOptimizedSolution());
        EXPECT_LT(solutionCost(ss), 12.0);
    }
    {
        auto ss = testworlds::free({1, 2}, {9, 8});
        planner(ss, "MCOA", 20, 20);
        auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(ss->getSpaceInformation());
        opt->setCostThreshold(ob::Cost(9.0));  // below the distance: unreachable
        ss->setOptimizationObjective(opt);
        ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_FALSE(ss->getProblemDefinition()->hasOptimizedSolution());
    }
}

TEST(Planner, MaximizeMinClearanceIsOptimisedInItsOwnDirection)
{
    // Disc r = 1 at (5, 5); start (1, 3.5), goal (9, 3.5): the straight line keeps 0.5
    // clearance; the best possible minimum over the states is the start's own, 3.272.
    auto ss = testworlds::plane(testworlds::Obstacles{{testworlds::Disc{5, 5, 1}}, {}}, {1, 3.5}, {9, 3.5});
    planner(ss, "MCOA", 30, 150, 4);
    auto opt = std::make_shared<ob::MaximizeMinClearanceObjective>(ss->getSpaceInformation());
    ss->setOptimizationObjective(opt);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    const double best = std::hypot(4.0, 1.5) - 1.0;
    const double c = ss->getSolutionPath().cost(opt).value();
    EXPECT_GT(c, 0.5 + 1.0);
    EXPECT_NEAR(c, best, 0.02 * best);
}

TEST(Planner, WallWithoutGapGivesAValidApproximateSolution)
{
    auto ss = testworlds::wallWorld();
    auto p = planner(ss, "MCOA", 20, 60, 6);
    const auto status = solveAll(ss);
    ASSERT_EQ(status, ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_TRUE(ss->getProblemDefinition()->hasApproximateSolution());
    const auto &path = ss->getSolutionPath();
    ASSERT_GE(path.getStateCount(), 2u);
    EXPECT_TRUE(path.check());
    EXPECT_TRUE(testworlds::pathValidFine(path, testworlds::Obstacles{{}, {testworlds::Box{4.5, -1, 5.5, 11}}}));
    const double *last = path.getState(path.getStateCount() - 1)->as<ob::RealVectorStateSpace::StateType>()->values;
    EXPECT_LE(last[0], 4.5);
    EXPECT_GT(last[0], 4.0);  // it came close to the wall
    const double difference = ss->getProblemDefinition()->getSolutionDifference();
    EXPECT_NEAR(difference, std::hypot(9.0 - last[0], 5.0 - last[1]), 1e-9);
    ob::PlannerData data(ss->getSpaceInformation());
    p->getPlannerData(data);
    EXPECT_EQ(data.numVertices(), path.getStateCount());
}

TEST(Planner, SeveralStartsAndGoals)
{
    auto ss = testworlds::discWorld();
    auto si = ss->getSpaceInformation();
    ob::ScopedState<> bad(si->getStateSpace()), s2(si->getStateSpace()), g1(si->getStateSpace()),
        g2(si->getStateSpace());
    bad[0] = 5;
    bad[1] = 5;
    s2[0] = 1;
    s2[1] = 1;
    g1[0] = 9;
    g1[1] = 9;
    g2[0] = 2;
    g2[1] = 1;  // nearest to s2, free straight line
    auto pdef = ss->getProblemDefinition();
    pdef->clearStartStates();
    pdef->addStartState(bad);
    pdef->addStartState(s2);
    auto goals = std::make_shared<ob::GoalStates>(si);
    goals->addState(g1);
    goals->addState(g2);
    ss->setGoal(goals);
    planner(ss, "MCOA", 20, 100, 4);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(solutionCost(ss), 1.0, 1e-3);
}

TEST(Planner, ParametersThroughDeclareParam)
{
    auto ss = testworlds::free({1, 1}, {9, 9});
    auto p = std::make_shared<ompl_mcoa::MCOAPlanner>(ss->getSpaceInformation());
    EXPECT_EQ(p->getWaypoints(), 8u);
    EXPECT_TRUE(p->params().setParam("population_size", "80"));
    EXPECT_EQ(p->getPopulationSize(), 80u);
    for (const char *name : {"iterations", "waypoints", "seed", "threads", "warm_start", "warm_start_planner",
                             "warm_start_time", "opposition", "centroid", "competition"})
        EXPECT_TRUE(p->params().hasParam(name)) << name;
    EXPECT_TRUE(p->params().setParam("opposition", "init"));
    EXPECT_EQ(p->optimizer().params().get("opposition"), "init");
    // OMPL's SpecificParam reports a refused value as false and keeps the old one
    EXPECT_FALSE(p->params().setParam("opposition", "sometimes"));
    EXPECT_EQ(p->optimizer().params().get("opposition"), "init");
    EXPECT_FALSE(p->params().setParam("warm_start", "maybe"));
    EXPECT_EQ(p->getWarmStart(), "auto");
    EXPECT_TRUE(p->params().setParam("frame", "absolute"));
    EXPECT_EQ(p->searchSettings().frame, "absolute");
    EXPECT_THROW(p->set("frame", "polar"), std::invalid_argument);
    EXPECT_THROW(p->set("warm_start_planner", "GWO"), std::invalid_argument);
    std::string v;
    p->params().getParam("centroid", v);
    EXPECT_EQ(v, "1");
}

TEST(Planner, ThreadsGiveTheSameResult)
{
    auto run = [](unsigned threads)
    {
        auto ss = testworlds::discWorld();
        auto p = planner(ss, "MCOA", 20, 30, 6);
        p->setThreads(threads);
        EXPECT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
        return solutionCost(ss);
    };
    EXPECT_EQ(run(1), run(2));
}

TEST(Planner, UserWarmStartPathIsSeeded)
{
    auto ss = testworlds::discWorld();
    auto si = ss->getSpaceInformation();
    auto p = planner(ss, "MCOA", 10, 1, 8);
    og::PathGeometric path(si);
    ob::ScopedState<> a(si->getStateSpace()), m(si->getStateSpace()), b(si->getStateSpace());
    a[0] = 1, a[1] = 5, m[0] = 5, m[1] = 7.8, b[0] = 9, b[1] = 5;
    path.append(a.get());
    path.append(m.get());
    path.append(b.get());
    p->setWarmStartPath(path);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LE(solutionCost(ss), path.length() + 1e-9);
}

TEST(Planner, RunsInsideOmplBenchmarkWithItsProgressProperties)
{
    auto ss = testworlds::discWorld();
    auto p = std::make_shared<ompl_mcoa::MCOAPlanner>(ss->getSpaceInformation());
    p->setPopulationSize(200);
    p->setIterations(100000);
    ompl::tools::Benchmark bench(*ss, "planner-test");
    bench.addPlanner(p);
    ompl::tools::Benchmark::Request req(0.3, 1000.0, 2, 0.02, false, false, false);
    bench.benchmark(req);
    std::stringstream log;
    bench.saveResultsToStream(log);
    const std::string s = log.str();
    EXPECT_NE(s.find("best cost REAL"), std::string::npos);
    EXPECT_NE(s.find("iterations INTEGER"), std::string::npos);
    EXPECT_NE(s.find("evaluations INTEGER"), std::string::npos);
    const auto &exp = bench.getRecordedExperimentData();
    ASSERT_EQ(exp.planners.size(), 1u);
    EXPECT_EQ(exp.planners[0].runs.size(), 2u);
    ASSERT_FALSE(exp.planners[0].runsProgressData.empty());
    EXPECT_GE(exp.planners[0].runsProgressData[0].size(), 3u);  // sampled while solve() ran
    EXPECT_EQ(exp.planners[0].runs[0].at("solved BOOLEAN"), "1");
}

// Issue 6: every optimizer of the registry, as a planner, solves the one-disc problem.
class EveryOptimizer : public ::testing::TestWithParam<std::string>
{
};

TEST_P(EveryOptimizer, SolvesTheOneDiscProblemWithAValidPath)
{
    auto ss = testworlds::discWorld();
    auto p = planner(ss, GetParam(), 20, 60, 4);
    EXPECT_EQ(p->getName(), GetParam());
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION) << GetParam();
    EXPECT_TRUE(ss->getSolutionPath().check());
    EXPECT_TRUE(testworlds::pathValidFine(ss->getSolutionPath(), testworlds::oneDisc()));
    EXPECT_LT(solutionCost(ss), 2.0 * testworlds::tangentArcTangent(4.0, 2.0)) << GetParam();
}

namespace
{
    std::vector<std::string> optimizerNames()
    {
        std::vector<std::string> out;
        for (const auto &a : ompl_mcoa::optim::listAlgorithms())
            out.push_back(a.name);
        return out;
    }
}  // namespace

INSTANTIATE_TEST_SUITE_P(Registry, EveryOptimizer, ::testing::ValuesIn(optimizerNames()),
                         [](const ::testing::TestParamInfo<std::string> &i) { return i.param; });

TEST(Planner, ChangingTheObjectiveStartsANewSearch)
{
    auto ss = testworlds::discWorld();
    auto p = planner(ss, "MCOA", 20, 30, 4);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    auto clearance = std::make_shared<ob::MaximizeMinClearanceObjective>(ss->getSpaceInformation());
    ss->setOptimizationObjective(clearance);
    ss->getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_NE(p->waypointProblem(), nullptr);
    EXPECT_EQ(p->waypointProblem()->objective(), clearance);
    EXPECT_FALSE(p->waypointProblem()->ascending());
}

TEST(Planner, MaxEvaluationsHoldsAcrossResumedSolves)
{
    auto ss = testworlds::discWorld();
    auto p = planner(ss, "MCOA", 20, 1000, 4);
    EXPECT_TRUE(p->params().setParam("max_evaluations", "500"));
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(p->evaluationCount(), 500u);
    EXPECT_EQ(p->optimizer().result().reason, ompl_mcoa::optim::StopReason::Evaluations);
    p->setMaxEvaluations(700);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(p->evaluationCount(), 700u);
    ASSERT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);  // spent: reports again at once
    EXPECT_EQ(p->evaluationCount(), 700u);
}
