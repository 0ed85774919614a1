// mcoa_plan on grid worlds as a user runs it: --json has optimum and ratio, the waypoints are
// the whole path in map coordinates and every segment is valid; malformed maps and bad
// start/goal exit with code 2 naming the file and line; --scen reports per query; --plot works.
#include <gtest/gtest.h>

#include "common/RunCommand.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "ompl_mcoa/worlds/grid/GridScenario.h"

using namespace ompl_mcoa::worlds::grid;

namespace
{
    const std::string kData = OMPL_MCOA_GRID_TEST_DATA_DIR;

    using PlanRun = ompl_mcoa::testing::CommandRun;

    PlanRun run(const std::string &args)
    {
        return ompl_mcoa::testing::runCommand(std::string(MCOA_PLAN_EXE) + " " + args);
    }
}  // namespace

TEST(GridMcoaPlan, JsonHasOptimumRatioAndTheWholeValidPath)
{
    const PlanRun r = run("--scenario grid20 --json --planner RRTConnect --time 0.5 --seed 3");
    ASSERT_EQ(r.rc, 0) << r.err;
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out;
    const auto sc = std::dynamic_pointer_cast<GridScenario>(makeGridScenario("grid20"));
    EXPECT_NEAR(j["optimum"].get<double>(), sc->optimum(), 1e-9);
    const auto &w = j["waypoints"];
    ASSERT_GE(w.size(), 2u);
    EXPECT_EQ(w.front(), (nlohmann::json{0.5, 19.5}));  // start: centre of the bottom-left cell
    EXPECT_EQ(w.back(), (nlohmann::json{19.5, 0.5}));   // goal: centre of the top-right cell
    double len = 0.0;
    for (std::size_t i = 1; i < w.size(); ++i)
    {
        const double x0 = w[i - 1][0], y0 = w[i - 1][1], x1 = w[i][0], y1 = w[i][1];
        EXPECT_TRUE(sc->validity().segmentValid(x0, y0, x1, y1)) << "segment " << i;
        len += std::hypot(x1 - x0, y1 - y0);
    }
    EXPECT_NEAR(j["length"].get<double>(), len, 1e-9);
    EXPECT_NEAR(j["ratio"].get<double>(), len / sc->optimum(), 1e-9);
    EXPECT_GE(j["ratio"].get<double>(), 1.0 - 1e-12);
}

TEST(GridMcoaPlan, TheOptimumHasItsOwnLimitOutsideTime)
{
    // --optimum-time 0: planning as usual, the optimum not computed, said so (null, a note on
    // stderr and in the JSON), exit 0.
    const PlanRun skip = run("--scenario grid20 --json --planner RRTConnect --time 0.2 --optimum-time 0");
    ASSERT_EQ(skip.rc, 0) << skip.err;
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(skip.out)) << skip.out;
    EXPECT_TRUE(j["solved"].get<bool>());
    EXPECT_TRUE(j["optimum"].is_null());
    EXPECT_TRUE(j["ratio"].is_null());
    EXPECT_NE(j["optimum_note"].get<std::string>().find("not computed"), std::string::npos);
    EXPECT_NE(skip.err.find("(--optimum-time)"), std::string::npos) << skip.err;
    // A limit already past when the search starts (a nanosecond): stopped, not "no path".
    const PlanRun late = run("--scenario grid60 --json --planner RRTConnect --time 0.2 --optimum-time 1e-9");
    ASSERT_EQ(late.rc, 0) << late.err;
    ASSERT_NO_THROW(j = nlohmann::json::parse(late.out)) << late.out;
    EXPECT_TRUE(j["optimum"].is_null());
    EXPECT_NE(j["optimum_note"].get<std::string>().find("not computed within its time limit of 1e-09 s (60 x 60 map"),
              std::string::npos)
        << j["optimum_note"];
    // The default limit (1 s) covers the paper's maps: no note.
    const PlanRun dflt = run("--scenario grid60 --json --planner RRTConnect --time 0.2");
    ASSERT_EQ(dflt.rc, 0) << dflt.err;
    ASSERT_NO_THROW(j = nlohmann::json::parse(dflt.out)) << dflt.out;
    EXPECT_NEAR(j["optimum"].get<double>(), 84.1675, 5e-5);
    EXPECT_FALSE(j.contains("optimum_note"));
}

TEST(GridMcoaPlan, StartGoalCellsOnAMapFile)
{
    const PlanRun r =
        run("--scenario " + kData + "/small.map --start 0,0 --goal 3,2 --json --planner RRTConnect --time 0.5");
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["waypoints"].front(), (nlohmann::json{0.5, 0.5}));
    EXPECT_EQ(j["waypoints"].back(), (nlohmann::json{3.5, 2.5}));
    EXPECT_NEAR(j["optimum"].get<double>(), std::sqrt(2.5) + std::sqrt(6.5), 1e-9);
}

TEST(GridMcoaPlan, AStartThatIsTheGoalHasNoRatio)
{
    // The optimum is 0: the text says there is no ratio (it printed "-nan"), the JSON has null.
    const std::string args =
        "--scenario " + kData + "/small.map --start 0,0 --goal 0,0 --planner RRTConnect --time 0.2";
    const PlanRun text = run(args);
    ASSERT_EQ(text.rc, 0) << text.err;
    EXPECT_NE(text.out.find("optimum 0, ratio - (the optimum is 0: the start is the goal)"), std::string::npos)
        << text.out;
    const PlanRun r = run(args + " --json");
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["optimum"].get<double>(), 0.0);
    EXPECT_TRUE(j["ratio"].is_null());
}

TEST(GridMcoaPlan, AGoalBehindAWallIsAnApproximateSolutionAndExitsOne)
{
    // walled.map: a full column of blocked cells between start and goal. The planner reports the
    // best candidate's valid part (an approximate solution), which is no solution: exit 1, as
    // for a .scen query. The optimum is infinite: no ratio (it printed "ratio 0"), the reason.
    const std::string args = "--scenario " + kData + "/walled.map --start 0,1 --goal 4,1 --planner MCOA --time 0.2";
    const PlanRun r = run(args + " --json");
    EXPECT_EQ(r.rc, 1) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["solved"].get<bool>());
    EXPECT_FALSE(j["exact"].get<bool>());
    EXPECT_TRUE(j["optimum"].is_null());
    EXPECT_TRUE(j["ratio"].is_null());
    EXPECT_EQ(j["optimum_note"], "no path exists: the goal cannot be reached from the start");
    ASSERT_GE(j["waypoints"].size(), 1u);
    EXPECT_EQ(j["waypoints"].front(), (nlohmann::json{0.5, 1.5}));
    EXPECT_LE(j["waypoints"].back()[0].get<double>(), 2.0);  // not past the wall
    const PlanRun text = run(args);
    EXPECT_EQ(text.rc, 1) << text.err;
    EXPECT_NE(text.out.find("approximate solution"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("ratio - (no path exists: the goal cannot be reached from the start)"), std::string::npos)
        << text.out;
}

TEST(GridMcoaPlan, BadInputExitsTwoNamingFileAndLine)
{
    PlanRun r = run("--scenario " + kData + "/wide-row.map --json");
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("wide-row.map:6:"), std::string::npos) << r.err;
    r = run("--scenario grid20 --start 6,0 --json");  // '@' at column 7 of row 0 (line 5)
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("mcoa-20x20.map:5:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("blocked"), std::string::npos) << r.err;
    r = run("--scenario grid20 --goal 20,0 --json");
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("outside"), std::string::npos) << r.err;
    r = run("--scen " + kData + "/bad.scen");
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("bad.scen:2:"), std::string::npos) << r.err;
}

TEST(GridMcoaPlan, ScenModeReportsRatioToTheOctileOptimum)
{
    const PlanRun r = run("--scen " + kData + "/small.scen --planner RRTConnect --time 0.3 --json");
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["queries"].size(), 2u);
    EXPECT_EQ(j["solved"].get<int>(), 2);
    EXPECT_NE(j["note"].get<std::string>().find("8-connected"), std::string::npos);
    for (const auto &q : j["queries"])
        EXPECT_NEAR(q["ratio_octile"].get<double>(), q["length"].get<double>() / 5.0, 1e-12);
    const PlanRun text = run("--scen " + kData + "/small.scen --planner RRTConnect --time 0.3");
    EXPECT_NE(text.out.find("octile optimum 5 (8-connected, no corner cutting)"), std::string::npos) << text.out;
}

TEST(GridMcoaPlan, PlotWritesAPicture)
{
    const std::string png = ::testing::TempDir() + "/grid_plot_test.png";
    std::remove(png.c_str());
    const PlanRun r = run("--scenario grid20 --planner RRTConnect --time 0.3 --plot " + png);
    ASSERT_EQ(r.rc, 0) << r.err;
    std::ifstream f(png, std::ios::binary);
    ASSERT_TRUE(f.good());
    char magic[4] = {};
    f.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(GridMcoaPlan, ScenModeBuildsThePlannersAsASingleRunDoes)
{
    // The spec's parameters reach every query's planner (a bad one is refused before any runs)...
    PlanRun r = run("--scen " + kData + "/small.scen --planner MCOA/warm_start=sometimes --json");
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("parameter 'warm_start': 'sometimes' is not one of"), std::string::npos) << r.err;
    // ... and the world's refiner too: with it MCOA reaches each query's exact optimum.
    r = run("--scen " + kData + "/small.scen --planner MCOA --iterations 5 --population 10 --json");
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const auto &q : j["queries"])
        EXPECT_NEAR(q["ratio"].get<double>(), 1.0, 1e-9) << q.dump();
}
