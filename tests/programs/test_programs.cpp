/// The programs library: strict option conversions, planner specs and checked parameters, the
/// planner builder, the evaluation-budget schedule, the one pathCost() and the path meter.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <functional>
#include <string>

#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/optim/Problem.h"
#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/Output.h"
#include "ompl_mcoa/programs/PathMetrics.h"
#include "ompl_mcoa/programs/PlannerBuilder.h"
#include "ompl_mcoa/programs/PlannerSpec.h"
#include "ompl_mcoa/programs/Schedule.h"
#include "ompl_mcoa/worlds/Scenario.h"
#include "ompl_mcoa/worlds/uav/UavProblem.h"

using namespace ompl_mcoa::programs;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /// The message of the BadInput \p f throws ("" when it throws none).
    std::string refusal(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const BadInput &e)
        {
            return e.what();
        }
        return "";
    }

    bool contains(const std::string &s, const std::string &part)
    {
        return s.find(part) != std::string::npos;
    }

    /// The range MetaheuristicPlanner declares for \p param, as messages print it.
    std::string R(const std::string &param)
    {
        return describeRange(metaheuristicParamRange(param));
    }
}  // namespace

TEST(ProgramsCli, IntegersAreDigitsInTheRange)
{
    EXPECT_EQ(parseInteger("--runs", "30", 1, 100), 30u);
    EXPECT_EQ(parseInteger("--runs", "1", 1, 100), 1u);
    EXPECT_EQ(parseInteger("--runs", "100", 1, 100), 100u);
    EXPECT_EQ(refusal([] { parseInteger("--runs", "-2", 1, 100); }), "--runs: -2 is outside [1, 100]");
    EXPECT_EQ(refusal([] { parseInteger("--runs", "0", 1, 100); }), "--runs: 0 is outside [1, 100]");
    EXPECT_EQ(refusal([] { parseInteger("--runs", "101", 1, 100); }), "--runs: 101 is outside [1, 100]");
    EXPECT_EQ(refusal([] { parseInteger("--runs", "99999999999999999999999", 1, 100); }),
              "--runs: 99999999999999999999999 is outside [1, 100]");
    for (const char *bad : {"", "-", "abc", "1.5", "1e3", " 3", "3 ", "+3", "nan", "inf", "--3"})
        EXPECT_TRUE(contains(refusal([&] { parseInteger("--runs", bad, 1, 100); }), "is not an integer in [1, 100]"))
            << bad;
}

TEST(ProgramsCli, RealsAreFiniteAndInTheRange)
{
    EXPECT_DOUBLE_EQ(parseReal("--time", "0.5", 0, 86400, true), 0.5);
    EXPECT_DOUBLE_EQ(parseReal("--time", "1e2", 0, 86400, true), 100.0);
    EXPECT_EQ(refusal([] { parseReal("--time", "0", 0, 86400, true); }), "--time: 0 is outside (0, 86400]");
    EXPECT_EQ(refusal([] { parseReal("--time", "-3", 0, 86400, true); }), "--time: -3 is outside (0, 86400]");
    EXPECT_EQ(refusal([] { parseReal("--time", "1e300", 0, 86400, true); }), "--time: 1e300 is outside (0, 86400]");
    EXPECT_EQ(refusal([] { parseReal("--time", "inf", 0, 86400, true); }), "--time: inf is outside (0, 86400]");
    EXPECT_EQ(refusal([] { parseReal("--time", "nan", 0, 86400, true); }),
              "--time: 'nan' is not a number in (0, 86400]");
    EXPECT_EQ(refusal([] { parseReal("--time", "5s", 0, 86400, true); }), "--time: '5s' is not a number in (0, 86400]");
    EXPECT_DOUBLE_EQ(parseReal("--x", "0", 0, 1, false), 0.0);
}

TEST(ProgramsCli, SeedsAreOneTo2To32Minus1)
{
    EXPECT_EQ(parseSeed("--seed", "1"), 1u);
    EXPECT_EQ(parseSeed("--seed", "4294967295"), 4294967295u);
    EXPECT_EQ(refusal([] { parseSeed("--seed", "-1"); }), "--seed: -1 is outside [1, 4294967295]");
    EXPECT_EQ(refusal([] { parseSeed("--seed", "0"); }), "--seed: 0 is outside [1, 4294967295]");
    EXPECT_EQ(refusal([] { parseSeed("--seed", "4294967296"); }), "--seed: 4294967296 is outside [1, 4294967295]");
}

TEST(ProgramsCli, RangeSuggestionsAndTheMemoryLimit)
{
    EXPECT_EQ(describeRange("2:1:1000"), "[2, 1000]");
    EXPECT_EQ(describeRange("0.:0.05:10."), "[0, 10]");
    EXPECT_EQ(describeRange("off,line,auto"), "one of off, line, auto");
    EXPECT_EQ(describeRange(""), "");
    EXPECT_NO_THROW(checkPopulationMemory(1000000, 120));
    std::string msg = refusal([] { checkPopulationMemory(2000000, 100); });
    EXPECT_EQ(msg,
              "population 2000000 x 100 dimensions needs 1.49 GiB of decision vectors, more than the limit of 1 GiB");
    // A planner's search: the planner's limit (1 MiB = 131072 reals).
    EXPECT_NO_THROW(checkSearchMemory(1024, 64, 2));
    msg = refusal([] { checkSearchMemory(1024, 64, 3); });
    EXPECT_EQ(msg, "population 1024 x 64 waypoints x 3 reals per state x 8 bytes = 1572864 bytes (1.5 MiB) exceeds "
                   "the planner's limit of 1048576 bytes (1 MiB)");
}

TEST(ProgramsSpec, OneSyntaxForPlannersAndOptimizers)
{
    const PlannerSpec s = parsePlannerSpec("mcoa/opposition=off/waypoints=12");
    EXPECT_EQ(s.name, "MCOA");
    EXPECT_TRUE(s.metaheuristic);
    ASSERT_EQ(s.params.size(), 2u);
    EXPECT_EQ(s.params[1], (std::pair<std::string, std::string>{"waypoints", "12"}));
    EXPECT_EQ(s.label(), "MCOA(opposition=off,waypoints=12)");
    ASSERT_TRUE(s.find("waypoints"));
    EXPECT_EQ(*s.find("waypoints"), "12");
    EXPECT_FALSE(s.find("iterations"));
    EXPECT_FALSE(parsePlannerSpec("rrtstar").metaheuristic);
    EXPECT_EQ(parsePlannerSpec("RRTstar/range=5").label(), "RRTstar(range=5)");

    EXPECT_TRUE(
        contains(refusal([] { parsePlannerSpec("NoSuch"); }), "unknown planner 'NoSuch'; valid planners: MCOA"));
    EXPECT_TRUE(contains(refusal([] { parsePlannerSpec("MCOA/opposition"); }), "'opposition' is not param=value"));
    EXPECT_EQ(parsePlannerSpecs("MCOA,,RRTstar", "--planners").size(), 2u);
    EXPECT_TRUE(contains(refusal([] { parsePlannerSpecs(",", "--planners"); }), "--planners names no planner"));

    EXPECT_EQ(parseOptimizerSpec("gwo").name, "GWO");
    EXPECT_TRUE(contains(refusal([] { parseOptimizerSpec("RRTstar"); }), "unknown optimizer 'RRTstar'"));
}

TEST(ProgramsSpec, EmptyPartsAndRepeatedParametersAreRefused)
{
    // Each refusal names the problem; none of these specs is accepted (they were, silently,
    // before: empty parts were skipped and the last of two values won).
    const std::pair<const char *, const char *> cases[] = {
        {"MCOA//", "planner spec 'MCOA//': parameter 1 is empty (a '/' at the end or two in a row)"},
        {"MCOA/", "planner spec 'MCOA/': parameter 1 is empty"},
        {"MCOA/waypoints=4//", "planner spec 'MCOA/waypoints=4//': parameter 2 is empty"},
        {"/MCOA", "planner spec '/MCOA': the planner name before the first '/' is empty"},
        {"MCOA/=3", "planner spec 'MCOA/=3': '=3' has an empty parameter name (expected param=value)"},
        {"MCOA/iterations=", "planner spec 'MCOA/iterations=': parameter 'iterations' has an empty value"},
        {"MCOA/iterations=1/iterations=2",
         "planner spec 'MCOA/iterations=1/iterations=2': parameter 'iterations' is given twice"},
        {"RRTstar/range=1/goal_bias=0.1/range=1", "parameter 'range' is given twice"},
        {"/", "empty planner spec"},
    };
    for (const auto &c : cases)
    {
        const std::string spec = c.first;  // a copy: lambdas may not capture structured bindings in C++17
        EXPECT_TRUE(contains(refusal([&] { parsePlannerSpec(spec); }), c.second))
            << spec << ": " << refusal([&] { parsePlannerSpec(spec); });
    }
    // The optimizers' specs share the syntax.
    EXPECT_TRUE(
        contains(refusal([] { parseOptimizerSpec("MCOA//"); }), "optimizer spec 'MCOA//': parameter 1 is empty"));
    EXPECT_TRUE(contains(refusal([] { parseOptimizerSpec("GWO/seed=1/seed=1"); }), "parameter 'seed' is given twice"));
    // Names are case-sensitive (as the planners' ParamSets are): a case variant is another name,
    // which the planner refuses as unknown when the spec is applied.
    EXPECT_EQ(parsePlannerSpec("MCOA/iterations=1/Iterations=2").params.size(), 2u);
    // What stays accepted: a value with '=' in it, and splitPlannerSpec keeps the name as written.
    EXPECT_EQ(*parsePlannerSpec("MCOA/warm_start_planner=a=b").find("warm_start_planner"), "a=b");
    EXPECT_EQ(splitPlannerSpec("lazyprm/range=2").name, "lazyprm");
}

class ProgramsPlanner : public ::testing::Test
{
protected:
    void SetUp() override
    {
        scenario = ompl_mcoa::worlds::makeScenario("grid20");
        ss = scenario->makeSetup();
        ss->getSpaceInformation()->setup();  // the schedule's pilot reads the space's bounds
    }
    ompl_mcoa::worlds::ScenarioPtr scenario;
    og::SimpleSetupPtr ss;
};

TEST_F(ProgramsPlanner, ParametersAreCheckedAgainstTheDeclaredRange)
{
    EXPECT_EQ(R("population_size").rfind("[2, ", 0), 0u);  // a real range was read
    EXPECT_EQ(R("warm_start"), "one of off, line, auto, planner");
    ompl_mcoa::MetaheuristicPlanner p(ss->getSpaceInformation(), "MCOA");
    applyParam(p, "population_size", "20");
    EXPECT_EQ(p.getPopulationSize(), 20u);
    applyParam(p, "warm_start", "off");
    EXPECT_EQ(p.getWarmStart(), "off");
    applyParam(p, "polish", "true");
    EXPECT_TRUE(p.refinementSettings().polish);

    EXPECT_EQ(refusal([&] { applyParam(p, "population_size", "-5"); }),
              "MCOA: parameter 'population_size': -5 is outside " + R("population_size"));
    EXPECT_EQ(refusal([&] { applyParam(p, "population_size", "99999999"); }),
              "MCOA: parameter 'population_size': 99999999 is outside " + R("population_size"));
    EXPECT_EQ(refusal([&] { applyParam(p, "waypoints", "100000"); }),
              "MCOA: parameter 'waypoints': 100000 is outside " + R("waypoints"));
    EXPECT_EQ(refusal([&] { applyParam(p, "warm_start_time", "nan"); }),
              "MCOA: parameter 'warm_start_time': 'nan' is not a number in " + R("warm_start_time"));
    EXPECT_EQ(refusal([&] { applyParam(p, "warm_start", "sometimes"); }),
              "MCOA: parameter 'warm_start': 'sometimes' is not one of off, line, auto, planner");
    EXPECT_EQ(refusal([&] { applyParam(p, "population_size", "30", "--population"); }), "");
    EXPECT_TRUE(contains(refusal([&] { applyParam(p, "population_size", "1", "--population"); }),
                         "--population: 1 is outside " + R("population_size")));
    const std::string unknown = refusal([&] { applyParam(p, "no_such", "1"); });
    EXPECT_TRUE(contains(unknown, "MCOA has no parameter 'no_such' (it has: ")) << unknown;
    EXPECT_TRUE(contains(unknown, "population_size")) << unknown;
    EXPECT_EQ(p.getPopulationSize(), 30u);  // refused values changed nothing

    EXPECT_EQ(parsePlannerCount("--population", "50", "population_size"), 50u);
    EXPECT_EQ(refusal([] { parsePlannerCount("--waypoints", "-2", "waypoints"); }),
              "--waypoints: -2 is outside " + R("waypoints") + " (the planner parameter 'waypoints')");

    auto gwo = ompl_mcoa::optim::createAlgorithm("GWO");
    applyParams(*gwo, parseOptimizerSpec("GWO/population_size=30"));
    EXPECT_EQ(gwo->populationSize(), 30u);
    EXPECT_TRUE(contains(refusal([&] { applyParam(*gwo, "population_size", "0"); }), "0 is outside [1, "));
    EXPECT_TRUE(contains(refusal([&] { applyParam(*gwo, "nope", "0"); }), "GWO has no parameter 'nope'"));
}

TEST_F(ProgramsPlanner, BuilderAppliesSettingsThenTheSpecThenTheBudget)
{
    PlannerSettings s;
    s.population = 40;
    s.iterations = 300;
    s.waypoints = 6;
    s.seed = 9;
    s.warmStart = "line";
    auto p = buildPlanner(parsePlannerSpec("GWO/waypoints=10"), *scenario, ss->getSpaceInformation(), s);
    auto *mh = dynamic_cast<ompl_mcoa::MetaheuristicPlanner *>(p.get());
    ASSERT_TRUE(mh);
    EXPECT_EQ(mh->getPopulationSize(), 40u);
    EXPECT_EQ(mh->getIterations(), 300u);
    EXPECT_EQ(mh->getWaypoints(), 10u);  // the spec overrides the option
    EXPECT_EQ(mh->getSeed(), 9u);
    EXPECT_EQ(mh->getWarmStart(), "line");
    EXPECT_EQ(mh->getMaxEvaluations(), 0u);

    // Equal-evaluation budget: GWO spends N per iteration after N initial evaluations, so
    // 40 + 40 T = 4040 gives T = 100 exactly; a spec's iterations wins over the schedule.
    s.evaluationBudget = 4040;
    p = buildPlanner(parsePlannerSpec("GWO"), *scenario, ss->getSpaceInformation(), s);
    mh = dynamic_cast<ompl_mcoa::MetaheuristicPlanner *>(p.get());
    EXPECT_EQ(mh->getMaxEvaluations(), 4040u);
    EXPECT_EQ(mh->getIterations(), 100u);
    p = buildPlanner(parsePlannerSpec("GWO/iterations=7"), *scenario, ss->getSpaceInformation(), s);
    EXPECT_EQ(dynamic_cast<ompl_mcoa::MetaheuristicPlanner *>(p.get())->getIterations(), 7u);

    // OMPL planners take their spec's parameters and nothing else.
    p = buildPlanner(parsePlannerSpec("RRTstar/range=3"), *scenario, ss->getSpaceInformation(), s);
    std::string range;
    ASSERT_TRUE(p->params().getParam("range", range));
    EXPECT_EQ(std::stod(range), 3.0);
    EXPECT_TRUE(contains(refusal(
                             [&] {
                                 buildPlanner(parsePlannerSpec("MCOA/population_size=-5"), *scenario,
                                              ss->getSpaceInformation(), s);
                             }),
                         R("population_size")));
}

TEST_F(ProgramsPlanner, TheWorldRefinerIsInstalledWhenAsked)
{
    // One iteration after the warm start (benchmark/RESULTS.md, "one-iteration"): the grid's
    // corner refiner takes the path to the exact optimum; without it the path stays longer.
    auto run = [&](bool refiner)
    {
        PlannerSettings s;
        s.iterations = 1;
        s.schedules = 1;
        s.seed = 3;
        s.worldRefiner = refiner;
        auto setup = scenario->makeSetup();
        setup->setPlanner(buildPlanner(parsePlannerSpec("MCOA"), *scenario, setup->getSpaceInformation(), s));
        setup->solve(30.0);
        return setup->haveExactSolutionPath() ? scenario->pathLength(setup->getSolutionPath()) : INFINITY;
    };
    // The warm start's RRTConnect draws from ompl::RNG: unseeded, about one process in 600
    // (RNG seed 597 for one) starts in another route class, where the refiner cannot reach the
    // optimum. The claim is about a fixed run, so the run is fixed.
    ompl::RNG::setSeed(5);
    const double with = run(true), without = run(false);
    EXPECT_NEAR(with, scenario->optimum(), 1e-6 * scenario->optimum());
    EXPECT_GT(without, with + 1e-6);
}

TEST(ProgramsSchedule, ExactForAFixedRateAndTheSameForPlannerAndAlgorithm)
{
    const ompl_mcoa::optim::FunctionProblem sphere(std::vector<double>(4, -1.0), std::vector<double>(4, 1.0),
                                                   [](const double *x, std::size_t d)
                                                   {
                                                       double s = 0;
                                                       for (std::size_t j = 0; j < d; ++j)
                                                           s += x[j] * x[j];
                                                       return s;
                                                   });
    auto gwo = ompl_mcoa::optim::createAlgorithm("GWO");
    gwo->setPopulationSize(50);
    EXPECT_EQ(scheduleFor(*gwo, sphere, 1000, 5050), 100u);  // 50 + 50 T
    EXPECT_EQ(scheduleFor(*gwo, sphere, 1000, 40), 1u);      // less than the initial population
    // MCOA's rate depends on its rules; the budget is never overrun by the schedule's estimate.
    auto mcoa = ompl_mcoa::optim::createAlgorithm("MCOA");
    const std::size_t T = scheduleFor(*mcoa, sphere, 1000, 20000);
    EXPECT_GT(T, 20000u / (3 * 50));
    EXPECT_LT(T, 20000u / 50);
}

TEST(ProgramsPathCost, TheWholePathCostIncludesTheUavSmoothnessTerm)
{
    const auto scenario = ompl_mcoa::worlds::makeScenario("uav");
    auto ss = scenario->makeSetup();
    ss->setup();
    const auto si = ss->getSpaceInformation();
    og::PathGeometric path(si);
    ob::ScopedState<> s(si->getStateSpace());
    for (const auto &p : std::vector<std::vector<double>>{{100, 100, 200}, {400, 200, 220}, {500, 700, 230}})
    {
        s[0] = p[0], s[1] = p[1], s[2] = p[2];
        path.append(s.get());
    }
    const auto obj = std::dynamic_pointer_cast<ompl_mcoa::worlds::uav::UavObjective>(ss->getOptimizationObjective());
    ASSERT_TRUE(obj);
    std::vector<ompl_mcoa::worlds::uav::Point3> pts;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const auto w = scenario->toWorld(path.getState(static_cast<unsigned>(i)));
        pts.push_back({w[0], w[1], w[2]});
    }
    const double whole = pathCost(ss->getOptimizationObjective(), path);
    EXPECT_NEAR(whole, obj->terms(pts).cost, 1e-9 * whole);
    EXPECT_GT(std::abs(whole - path.cost(ss->getOptimizationObjective()).value()), 1e-6);  // the J4 term
    EXPECT_DOUBLE_EQ(pathCost(nullptr, path), path.length());
}

TEST(ProgramsPathMeter, GridPathQuality)
{
    const auto scenario = ompl_mcoa::worlds::makeScenario("grid20");
    auto ss = scenario->makeSetup();
    ss->setup();
    const auto si = ss->getSpaceInformation();
    const PathMeter meter(scenario, ss);
    // An L along the map's free left column and top row? Use the exact optimal path: valid,
    // ratio 1, clearance >= 0, turning > 0.
    const auto optimal = scenario->describe()["optimal_path"].get<std::vector<std::vector<double>>>();
    og::PathGeometric path(si);
    ob::ScopedState<> s(si->getStateSpace());
    for (const auto &p : optimal)
    {
        s[0] = p[0], s[1] = p[1];
        path.append(s.get());
    }
    const PathQuality q = meter.measure(path);
    EXPECT_TRUE(q.correct);
    EXPECT_NEAR(q.ratio, 1.0, 1e-9);
    EXPECT_NEAR(q.cost, q.length, 1e-9);  // the grid objective is path length
    EXPECT_EQ(q.states, optimal.size());
    EXPECT_GE(q.clearance, 0.0);
    EXPECT_LT(q.clearance, 0.5);  // the optimum grazes wall corners
    EXPECT_GT(q.turning, 0.0);
    // The straight line from start to goal crosses walls: not correct, and its clearance is 0.
    og::PathGeometric line(si);
    line.append(path.getState(0));
    line.append(path.getState(static_cast<unsigned>(path.getStateCount() - 1)));
    const PathQuality l = meter.measure(line);
    EXPECT_FALSE(l.correct);
    EXPECT_DOUBLE_EQ(l.turning, 0.0);
    EXPECT_DOUBLE_EQ(l.clearance, 0.0);
}

TEST(ProgramsPathMeter, TurningDegrees)
{
    EXPECT_DOUBLE_EQ(turningDegrees({{0, 0}, {1, 0}, {1, 1}}), 90.0);
    EXPECT_DOUBLE_EQ(turningDegrees({{0, 0}, {1, 0}, {1, 0}, {2, 0}}), 0.0);  // zero-length segment skipped
    EXPECT_NEAR(turningDegrees({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), 180.0, 1e-12);
}

TEST(ProgramsOutput, AFileThatCannotBeOpenedOrWrittenIsAnErrorNamingIt)
{
    const std::string missing = "/nonexistent-folder-of-ompl-mcoa/table.csv";
    try
    {
        openOutput(missing);
        FAIL() << "opened " << missing;
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_EQ(std::string(e.what()), "cannot write '" + missing + "'");
    }
    EXPECT_THROW(TableOutput{missing}, std::runtime_error);
    // A stream whose write failed (here: nothing behind it) is reported after the last write.
    std::ostream broken(nullptr);
    broken << "row\n";
    EXPECT_THROW(checkWritten(broken, "table.csv"), std::runtime_error);
}

TEST(ProgramsOutput, ATableGoesToItsFileAndIsChecked)
{
    const std::string path = ::testing::TempDir() + "ompl-mcoa-table.csv";
    {
        TableOutput table(path);
        table.stream() << "a,b\n1,2\n";
        EXPECT_NO_THROW(table.finish());
    }
    std::ifstream in(path);
    std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(all, "a,b\n1,2\n");
    std::remove(path.c_str());
}
