/// The MovingAI .scen harness of mcoa_plan --scen: reading, map resolution, the runner and its
/// report (the files are the grid tests' data).

#include <gtest/gtest.h>

#include <functional>

#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/programs/Scen.h"
#include "ompl_mcoa/worlds/grid/Optimum.h"
#include "support/Errors.h"

using namespace ompl_mcoa::programs;
using namespace ompl_mcoa::worlds::grid;

using ompl_mcoa::test::errorOf;

namespace
{
    const std::string kData = OMPL_MCOA_GRID_TEST_DATA_DIR;
}  // namespace

TEST(GridScen, ReadsQueriesAndResolvesMaps)
{
    const ScenFile scen = readScen(kData + "/small.scen");
    ASSERT_EQ(scen.queries.size(), 2u);
    const auto &q = scen.queries[0];
    EXPECT_EQ(q.map, "small.map");
    EXPECT_EQ(q.startCol, 0);
    EXPECT_EQ(q.startRow, 2);
    EXPECT_EQ(q.goalCol, 3);
    EXPECT_EQ(q.line, 2);
    EXPECT_NEAR(q.octileOptimum, 5.0, 1e-12);
    // The second query's directory does not exist: falls back to the file name next to the .scen.
    EXPECT_EQ(resolveScenMap(scen, scen.queries[1]), kData + "/small.map");
    auto map = std::make_shared<GridMap>(readMap(resolveScenMap(scen, q)));
    const auto sc = makeScenQueryScenario(map, scen, q);
    EXPECT_EQ(sc->start(), (Point{0.5, 2.5}));
    // The stored length is octile; the any-angle optimum is no longer.
    const auto oct = octileShortestPath(*map, q.startCol, q.startRow, q.goalCol, q.goalRow);
    EXPECT_NEAR(oct.length, q.octileOptimum, 1e-6);
    EXPECT_LE(sc->optimum(), oct.length + 1e-12);

    std::string msg = errorOf([&] { readScen(kData + "/bad.scen"); });
    EXPECT_NE(msg.find("bad.scen:2:"), std::string::npos) << msg;
    const ScenFile blocked = readScen(kData + "/blocked.scen");
    msg = errorOf([&] { makeScenQueryScenario(map, blocked, blocked.queries[0]); });
    EXPECT_NE(msg.find("blocked.scen:2:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("blocked"), std::string::npos) << msg;
}

TEST(GridScen, RunsAPlannerOverTheQueriesAndReportsBothRatios)
{
    const ScenFile scen = readScen(kData + "/small.scen");
    ompl::RNG::setSeed(3);
    int calls = 0;
    const auto results = runScen(
        scen,
        [](const ompl_mcoa::worlds::Scenario &, const ompl::base::SpaceInformationPtr &si)
        { return std::make_shared<ompl::geometric::RRTConnect>(si); },
        2.0, 0, "", [&](const ScenResult &) { ++calls; });
    ASSERT_EQ(results.size(), 2u);
    EXPECT_EQ(calls, 2);
    for (const auto &r : results)
    {
        EXPECT_TRUE(r.exact);
        EXPECT_GE(r.length, r.optimum - 1e-9);
    }
    const auto j = scenReport(scen, results);
    EXPECT_EQ(j["count"].get<int>(), 2);
    EXPECT_EQ(j["solved"].get<int>(), 2);
    EXPECT_NE(j["note"].get<std::string>().find("octile"), std::string::npos);
    EXPECT_NEAR(j["queries"][0]["ratio_octile"].get<double>(), results[0].length / 5.0, 1e-12);
    // A query whose start is its goal (stored optimum 0) has no ratio and leaves both means alone.
    auto withZero = results;
    withZero.push_back(results[0]);
    withZero.back().query.octileOptimum = 0.0;
    withZero.back().optimum = 0.0;
    withZero.back().length = 0.0;
    const auto z = scenReport(scen, withZero);
    EXPECT_EQ(z["solved"].get<int>(), 3);
    EXPECT_TRUE(z["queries"][2]["ratio_octile"].is_null());
    EXPECT_TRUE(z["queries"][2]["ratio"].is_null());
    EXPECT_DOUBLE_EQ(z["mean_ratio_octile"].get<double>(), j["mean_ratio_octile"].get<double>());
    EXPECT_DOUBLE_EQ(z["mean_ratio"].get<double>(), j["mean_ratio"].get<double>());
    EXPECT_EQ(runScen(
                  scen,
                  [](const ompl_mcoa::worlds::Scenario &, const ompl::base::SpaceInformationPtr &si)
                  { return std::make_shared<ompl::geometric::RRTConnect>(si); },
                  1.0, 1)
                  .size(),
              1u);
}
