// mcoa_plan as a user runs it: --json prints one object that parses and agrees with the
// world (cost and length recomputed from the waypoints, every motion valid); bad input exits
// with code 2 and prints nothing on stdout.
#include <gtest/gtest.h>

#include "common/RunCommand.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>
#include <ompl/base/ScopedState.h>

#include "ompl_mcoa/worlds/uav/UavScenario.h"

using namespace ompl_mcoa::worlds::uav;
namespace ob = ompl::base;

namespace
{
    using PlanRun = ompl_mcoa::testing::CommandRun;

    PlanRun run(const std::string &args)
    {
        return ompl_mcoa::testing::runCommand(std::string(MCOA_PLAN_EXE) + " " + args);
    }
}  // namespace

TEST(McoaPlan, JsonParsesAndMatchesTheWorld)
{
    const PlanRun r = run("--json --planner MCOA --iterations 40 --population 20 --seed 5");
    ASSERT_EQ(r.rc, 0) << r.err;
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out;  // exactly one object, nothing else
    for (const char *k : {"planner", "scenario", "seed", "solved", "exact", "cost", "length", "time_s", "evaluations",
                          "iterations", "waypoints"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["planner"], "MCOA");
    EXPECT_EQ(j["scenario"], "uav");
    EXPECT_EQ(j["seed"], 5);
    EXPECT_TRUE(j["solved"].get<bool>());
    EXPECT_TRUE(j["exact"].get<bool>());
    EXPECT_EQ(j["iterations"], 40);
    EXPECT_GT(j["evaluations"].get<std::size_t>(), 40u * 20u);
    EXPECT_FALSE(j.contains("optimum"));  // the UAV world does not know its optimum

    // Recompute from the waypoints: start and goal, length, cost, validity.
    UavScenario scen(World::paper(), "uav");
    auto ss = scen.makeSetup();
    ss->setup();
    const auto si = ss->getSpaceInformation();
    const auto wp = j["waypoints"].get<std::vector<std::vector<double>>>();
    // start + 8 waypoints + goal, or fewer when a co-planner's path is the answer
    ASSERT_GE(wp.size(), 2u);
    ASSERT_LE(wp.size(), 10u);
    const Point3 a = scen.startPoint(), b = scen.goalPoint();
    for (int i = 0; i < 3; ++i)
    {
        EXPECT_NEAR(wp.front()[i], a[i], 1e-9);
        EXPECT_NEAR(wp.back()[i], b[i], 1e-9);
    }
    std::vector<ob::ScopedState<>> states;
    std::vector<Point3> pts;
    double length = 0;
    for (const auto &p : wp)
    {
        ob::ScopedState<> s(si->getStateSpace());
        s[0] = p[0], s[1] = p[1], s[2] = p[2];
        if (!states.empty())
        {
            EXPECT_TRUE(si->checkMotion(states.back().get(), s.get()));
            length += si->distance(states.back().get(), s.get());
        }
        states.push_back(s);
        pts.push_back({p[0], p[1], p[2]});
    }
    const auto obj = std::dynamic_pointer_cast<UavObjective>(ss->getOptimizationObjective());
    ASSERT_TRUE(obj);
    EXPECT_NEAR(j["cost"].get<double>(), obj->terms(pts).cost, 1e-6 * obj->terms(pts).cost);
    EXPECT_NEAR(j["length"].get<double>(), length, 1e-6 * length);

    // Same seed, same result.
    const PlanRun again = run("--json --planner MCOA --iterations 40 --population 20 --seed 5");
    ASSERT_EQ(again.rc, 0);
    const auto j2 = nlohmann::json::parse(again.out);
    EXPECT_EQ(j2["waypoints"], j["waypoints"]);
    EXPECT_EQ(j2["cost"], j["cost"]);
}

TEST(McoaPlan, OmplPlannerAndWorldFile)
{
    const PlanRun r = run(std::string("--json --planner RRTConnect --time 1 --scenario ") + OMPL_MCOA_DATA_DIR +
                          "/worlds/paper-uav.yaml");
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["planner"], "RRTConnect");
    EXPECT_TRUE(j["solved"].get<bool>());
    EXPECT_GE(j["waypoints"].size(), 2u);
}

TEST(McoaPlan, BadInputExitsTwoWithoutJson)
{
    PlanRun r = run("--json --planner NoSuchPlanner");
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("RRTstar"), std::string::npos) << "lists the valid planners: " << r.err;

    r = run("--json --seed minus-one");
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty());

    r = run("--json --time -3");
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty());

    r = run("--json --start 400,500,150");  // inside threat 1
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("start"), std::string::npos) << r.err;

    const std::string bad = ::testing::TempDir() + "/bad-world.yaml";
    {
        std::ofstream f(bad);
        f << "bounds: {x: [0, 100], y: [0, 100]}\nterrain: {type: flat}\nthreats:\n  - {x: 50, y: 50, radius: -2}\n"
             "start: [5, 5, 20]\ngoal: [95, 95, 20]\naltitude: {min: 10, max: 30}\ndrone_radius: 1\n";
    }
    r = run("--json --scenario " + bad);
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("bad-world.yaml:4: threats[0].radius"), std::string::npos) << r.err;

    r = run("--json --scenario nowhere.yaml");
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty());

    r = run("--list-planners");
    EXPECT_EQ(r.rc, 0);
    EXPECT_NE(r.out.find("MCOA"), std::string::npos);
    EXPECT_NE(r.out.find("BITstar"), std::string::npos);
}
