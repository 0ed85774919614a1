// PlannerFactory: every name, case-insensitivity, the error listing valid names, and the
// Benchmark-safe BIT*/ABIT*.
#include <sstream>
#include <type_traits>

#include <gtest/gtest.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "TestWorlds.h"
#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/MCOA.h"  // the alias MCOA = MCOAPlanner, kept for source compatibility
#include "ompl_mcoa/planners/OmplCompat.h"
#include "ompl_mcoa/planners/PlannerFactory.h"

namespace ob = ompl::base;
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
