// PlannerFactory: every name, case-insensitivity, the error listing valid names, the
// Benchmark-safe BIT*/ABIT*; OmplPlanners: the safe projection and the range.
#include <sstream>
#include <type_traits>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "TestWorlds.h"
#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/MCOA.h"  // the alias MCOA = MCOAPlanner, kept for source compatibility
#include "ompl_mcoa/planners/OmplCompat.h"
#include "ompl_mcoa/planners/PlannerFactory.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_mcoa;

TEST(PlannerFactory, ListsEveryOptimizerAndTheOmplPlanners)
{
    const auto list = listPlanners();
    const auto algos = optim::listAlgorithms();
    ASSERT_GE(list.size(), algos.size() + 7);
    for (std::size_t i = 0; i < algos.size(); ++i)
    {
        EXPECT_EQ(list[i].name, algos[i].name);
        EXPECT_TRUE(list[i].metaheuristic);
    }
    for (const char *n : {"RRTstar", "PRMstar", "InformedRRTstar", "BITstar", "AITstar", "LBTRRT", "RRTConnect"})
    {
        const auto it = std::find_if(list.begin(), list.end(), [&](const PlannerInfo &p) { return p.name == n; });
        ASSERT_NE(it, list.end()) << n;
        EXPECT_FALSE(it->metaheuristic);
        EXPECT_FALSE(it->description.empty());
    }
}

TEST(PlannerFactory, CreatesEveryNameCaseInsensitively)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto ss = testworlds::free({1, 1}, {9, 9});
    for (const auto &info : listPlanners())
    {
        std::string lower = info.name;
        std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
        auto p = makePlanner(lower, ss->getSpaceInformation());
        ASSERT_TRUE(p) << info.name;
        EXPECT_EQ(p->getName(), info.name);
        EXPECT_EQ(canonicalPlannerName(lower), info.name);
        EXPECT_EQ(dynamic_cast<MetaheuristicPlanner *>(p.get()) != nullptr, info.metaheuristic) << info.name;
    }
    EXPECT_NE(std::dynamic_pointer_cast<MCOAPlanner>(makePlanner("mcoa", ss->getSpaceInformation())), nullptr);
    static_assert(std::is_same_v<MCOA, MCOAPlanner>, "MCOA.h keeps the former name");
    EXPECT_EQ(makeOmplPlanner("MCOA", ss->getSpaceInformation()), nullptr);
}

TEST(PlannerFactory, UnknownNameListsTheValidOnes)
{
    auto ss = testworlds::free({1, 1}, {9, 9});
    try
    {
        makePlanner("RRTsharp-ish", ss->getSpaceInformation());
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("RRTsharp-ish"), std::string::npos);
        EXPECT_NE(m.find("MCOA"), std::string::npos);
        EXPECT_NE(m.find("RRTConnect"), std::string::npos);
        EXPECT_NE(m.find("BITstar"), std::string::npos);
    }
    EXPECT_EQ(canonicalPlannerName("nope"), "");
}

TEST(PlannerFactory, BITstarVariantsDropTheTwoUnsafeProgressProperties)
{
    auto ss = testworlds::free({1, 1}, {9, 9});
    for (const char *name : {"BITstar", "ABITstar"})
    {
        auto p = makePlanner(name, ss->getSpaceInformation());
        const auto &props = p->getPlannerProgressProperties();
        EXPECT_EQ(props.count("current free states INTEGER"), 0u) << name;
        EXPECT_EQ(props.count("current graph vertices INTEGER"), 0u) << name;
        EXPECT_EQ(props.count("best cost DOUBLE"), 1u) << name;
    }
    // the original registers both before OMPL 1.6 (this is what the subclass exists for)
    ompl::geometric::BITstar original(ss->getSpaceInformation());
    EXPECT_EQ(original.getPlannerProgressProperties().count("current free states INTEGER"),
              ompl_mcoa::compat::kBitstarHasUnsafeProgressProperties ? 1u : 0u);
}

TEST(PlannerFactory, BenchmarkRunsBITstarAndMCOAFromTheFactory)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto ss = testworlds::discWorld();
    ompl::tools::Benchmark bench(*ss, "factory-test");
    bench.addPlanner(makePlanner("BITstar", ss->getSpaceInformation()));
    auto m = makePlanner("MCOA", ss->getSpaceInformation());
    m->params().setParam("population_size", "40");
    bench.addPlanner(m);
    ompl::tools::Benchmark::Request req(0.2, 1000.0, 1, 0.01, false, false, false);
    bench.benchmark(req);
    const auto &exp = bench.getRecordedExperimentData();
    ASSERT_EQ(exp.planners.size(), 2u);
    for (const auto &p : exp.planners)
    {
        ASSERT_EQ(p.runs.size(), 1u);
        EXPECT_EQ(p.runs[0].at("solved BOOLEAN"), "1") << p.name;
    }
}

TEST(OmplPlanners, ProjectionPlannersSolveInOneAndTwoDimensions)
{
    // OMPL's identity projection (the default of a 1-D or 2-D RealVectorStateSpace) aborts at
    // its first projection; the factory's KPIECE1 and BKPIECE1 use an orthogonal one instead.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // The segment [0, 10], free; and the plane around a disc.
    const auto line = []
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(1);
        space->setBounds(0.0, 10.0);
        auto ss = std::make_shared<og::SimpleSetup>(space);
        ss->setStateValidityChecker([](const ob::State *) { return true; });
        ob::ScopedState<> s(space), g(space);
        s[0] = 1.0;
        g[0] = 9.0;
        ss->setStartAndGoalStates(s, g);
        return ss;
    };
    for (int dim : {1, 2})
        for (const char *name : {"KPIECE1", "BKPIECE1"})
        {
            auto ss = dim == 1 ? line() : testworlds::discWorld();
            ss->setPlanner(makeOmplPlanner(name, ss->getSpaceInformation()));
            EXPECT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << name << " " << dim;
            EXPECT_TRUE(ss->getSolutionPath().check()) << name;
        }
}

TEST(OmplPlanners, TheSafeProjectionReplacesOnlyTheIdentityProjection)
{
    const auto two = testworlds::free({1, 1}, {9, 9})->getSpaceInformation();
    const auto proj = safeDefaultProjection(two);
    ASSERT_NE(proj, nullptr);
    EXPECT_NE(std::dynamic_pointer_cast<ob::RealVectorOrthogonalProjectionEvaluator>(proj), nullptr);
    EXPECT_EQ(proj->getDimension(), 2u);
    // Three dimensions: OMPL's default is a random linear projection, which works.
    EXPECT_EQ(safeDefaultProjection(testworlds::free({1, 1, 1}, {9, 9, 9})->getSpaceInformation()), nullptr);
    // SE(2): its own default projection (the position), which works too.
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds b(2);
    b.setLow(0.0);
    b.setHigh(10.0);
    se2->setBounds(b);
    EXPECT_EQ(safeDefaultProjection(std::make_shared<ob::SpaceInformation>(se2)), nullptr);
    EXPECT_EQ(safeDefaultProjection(nullptr), nullptr);
}

TEST(OmplPlanners, RangeIsSetOnThePlannersThatHaveIt)
{
    const auto si = testworlds::free({1, 1}, {9, 9})->getSpaceInformation();
    const auto rrt = makeOmplPlanner("RRTConnect", si, 0.25);
    EXPECT_EQ(std::stod(rrt->params().getParam("range")->getValue()), 0.25);
    EXPECT_EQ(std::stod(makeOmplPlanner("BKPIECE1", si, 0.5)->params().getParam("range")->getValue()), 0.5);
    // 0 leaves the planner's own default; a planner without the parameter is created as usual.
    EXPECT_EQ(makeOmplPlanner("RRTConnect", si, 0.0)->params().getParam("range")->getValue(),
              makeOmplPlanner("RRTConnect", si)->params().getParam("range")->getValue());
    const auto prm = makeOmplPlanner("PRM", si, 0.25);
    ASSERT_NE(prm, nullptr);
    EXPECT_FALSE(prm->params().hasParam("range"));
}
