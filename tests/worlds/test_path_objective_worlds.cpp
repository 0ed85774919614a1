// Whole-path objectives in the worlds (docs/objectives.md): a grid's share calibrated on its
// exact shortest path, the capped clearance, the UAV world files with the fixed-wing limits, and
// every refusal with its message. About 1 s (the paper's terrain is built once).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl_mcoa/planners/objectives/PathObjective.h"
#include "ompl_mcoa/worlds/Scenario.h"
#include "ompl_mcoa/worlds/grid/GridScenario.h"
#include "ompl_mcoa/worlds/uav/UavProblem.h"
#include "ompl_mcoa/worlds/uav/WorldFile.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace obj = ompl_mcoa::objectives;
using namespace ompl_mcoa::worlds;

namespace
{
    ScenarioPtr withObjective(const std::string &scenario, const std::string &spec)
    {
        ScenarioOptions o;
        o.objective = spec;
        return makeScenario(scenario, o);
    }

    std::string refusal(const std::string &scenario, const std::string &spec)
    {
        try
        {
            withObjective(scenario, spec)->makeSetup();
        }
        catch (const std::exception &e)
        {
            return e.what();
        }
        return "accepted";
    }

    const obj::PathObjective &pathObjective(const og::SimpleSetupPtr &ss)
    {
        const auto *po = dynamic_cast<const obj::PathObjective *>(ss->getOptimizationObjective().get());
        if (!po)
            throw std::runtime_error("not a PathObjective");
        return *po;
    }

    const std::string kWorlds = std::string(OMPL_MCOA_DATA_DIR) + "/worlds/";
}  // namespace

TEST(PathObjectiveWorlds, AGridShareIsThatFractionOfTheShortestPathsLength)
{
    const auto scenario = withObjective("grid20", "clearance/band=1/share=0.3");
    const auto *grid = dynamic_cast<const grid::GridScenario *>(scenario.get());
    ASSERT_NE(grid, nullptr);
    const auto ss = scenario->makeSetup();
    const auto &po = pathObjective(ss);
    og::PathGeometric ref(ss->getSpaceInformation());
    ob::State *s = ss->getSpaceInformation()->allocState();
    for (const auto &p : grid->optimalPath().points)
    {
        s->as<ob::RealVectorStateSpace::StateType>()->values[0] = p[0];
        s->as<ob::RealVectorStateSpace::StateType>()->values[1] = p[1];
        ref.append(s);
    }
    ss->getSpaceInformation()->freeState(s);
    const auto e = po.evaluate(ref);
    ASSERT_GT(e.values[0], 0.0);  // the shortest path grazes the walls
    EXPECT_NEAR(e.base, scenario->optimum(), 1e-9);
    EXPECT_NEAR(po.softCost(e), 0.3 * scenario->optimum(), 1e-9);
    // The additive part OMPL's planners see is the same integral, motion by motion.
    EXPECT_NEAR(ref.cost(ss->getOptimizationObjective()).value(), e.cost, 1e-9);
}

TEST(PathObjectiveWorlds, CappedGridClearanceAgreesBelowTheCap)
{
    const auto scenario = makeScenario("grid40");
    const auto &validity = dynamic_cast<const grid::GridScenario &>(*scenario).validity();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 40.0);
    for (int i = 0; i < 500; ++i)
    {
        const double x = u(rng), y = u(rng), full = validity.clearance(x, y);
        EXPECT_DOUBLE_EQ(validity.clearance(x, y, 1.0), std::min(full, 1.0));
    }
}

TEST(PathObjectiveWorlds, GridRefusesThreeDimensionalTerms)
{
    EXPECT_EQ(refusal("grid20", "climb/limit=10/weight=1"),
              "--objective: path term 'climb' needs a 3-D position; the grid worlds are 2-D");
    EXPECT_EQ(refusal("grid20", "turn/horizontal/weight=1"),
              "--objective: path term 'turn' with horizontal needs a 3-D position; the grid worlds are 2-D");
    EXPECT_EQ(refusal("grid20", "wiggle/weight=1"),
              "--objective: unknown path term 'wiggle' (known: turn, climb, curvature, aol, clearance)");
}

TEST(PathObjectiveWorlds, UavWorldFilesCarryTheFixedWingLimits)
{
    const auto soft = makeScenario(kWorlds + "uav-limits.yaml")->makeSetup();
    const auto &po = pathObjective(soft);
    ASSERT_EQ(po.terms().size(), 2u);
    EXPECT_EQ(po.terms()[0].kind, obj::TermKind::Curvature);
    EXPECT_DOUBLE_EQ(po.terms()[0].limit, 100.0);
    EXPECT_TRUE(po.terms()[0].horizontal);
    EXPECT_DOUBLE_EQ(po.terms()[0].weight, 850.0);
    EXPECT_EQ(po.terms()[1].kind, obj::TermKind::Climb);
    EXPECT_DOUBLE_EQ(po.terms()[1].weight, 18.5);
    EXPECT_NE(dynamic_cast<const uav::UavObjective *>(po.base().get()), nullptr);
    const auto hard = makeScenario(kWorlds + "uav-limits-hard.yaml")->makeSetup();
    for (const auto &t : pathObjective(hard).terms())
        EXPECT_TRUE(t.hard && !t.soft());
    // The base cost is the UAV objective's whole-path cost (J4 off in these files).
    og::PathGeometric line(soft->getSpaceInformation(), soft->getProblemDefinition()->getStartState(0),
                           soft->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState());
    const auto e = po.evaluate(line);
    const auto *base = dynamic_cast<const ompl_mcoa::PathCostObjective *>(po.base().get());
    EXPECT_DOUBLE_EQ(e.base, base->pathCost({line.getState(0), line.getState(1)}).value());
}

TEST(PathObjectiveWorlds, UavRefusesSharesAndBadTermsWithTheirSource)
{
    EXPECT_EQ(refusal("uav", "climb/limit=15/share=0.2"),
              "--objective: path term 'climb': share needs a reference path to calibrate on, and the UAV world "
              "has none: give weight=W");
    try
    {
        uav::parseWorld("bounds: {x: [0, 10], y: [0, 10]}\nterrain: {type: flat, height: 0}\nthreats: []\n"
                        "start: [1, 1, 5]\ngoal: [9, 9, 5]\naltitude: {min: 1, max: 9}\ndrone_radius: 0.1\n"
                        "path_objective: \"turn/leg=-1/weight=1\"\n",
                        "w.yaml");
        ADD_FAILURE() << "accepted";
    }
    catch (const uav::WorldFileError &e)
    {
        EXPECT_EQ(e.line(), 8);
        EXPECT_EQ(e.field(), "path_objective");
        EXPECT_NE(std::string(e.what()).find("leg=-1 is outside [0, 1e+07]"), std::string::npos) << e.what();
    }
}
