// The UAV world as an OMPL problem: validity near threats and terrain, the motion validator,
// hand-computed J1..J4 of the objective, world files and their errors, the scenario, and
// MCOA on the paper's cost.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/worlds/Scenario.h"
#include "ompl_mcoa/worlds/uav/PaperCost.h"
#include "ompl_mcoa/worlds/uav/UavProblem.h"
#include "ompl_mcoa/worlds/uav/UavScenario.h"
#include "ompl_mcoa/worlds/uav/WorldFile.h"

using namespace ompl_mcoa::worlds;
using namespace ompl_mcoa::worlds::uav;
namespace ob = ompl::base;

namespace
{
    World flatWorld()
    {
        World w = World::paper();
        w.xmin = 0;
        w.xmax = 100;
        w.ymin = 0;
        w.ymax = 100;
        w.terrain = Terrain::flat(0.0, 0, 100, 0, 100);
        w.terrainSource = TerrainSource{"flat", "", 1, 0};
        w.threats.clear();
        w.start = {0, 0, 120};
        w.goal = {60, 80, 150};
        return w;
    }

    ob::ScopedState<> state(const ob::StateSpacePtr &space, double x, double y, double z)
    {
        ob::ScopedState<> s(space);
        s[0] = x;
        s[1] = y;
        s[2] = z;
        return s;
    }

    std::string paperFile()
    {
        return std::string(OMPL_MCOA_DATA_DIR) + "/worlds/paper-uav.yaml";
    }
}  // namespace

// Flat ground (H = 0), threat (42, 60, R 2), drone 1, danger margin 10, band [100, 200]:
//   P0 (0,0,120) -> P1 (30,40,120) -> P2 (30,80,150) -> P3 (60,80,150)
// J1 = 50 + sqrt(40^2 + 30^2) + 30 = 130.
// J2: P1P2 (x = 30) passes the axis at 12, in the band [3, 13] -> 13 - 12 = 1; P0P1's foot
//     lies beyond P1 (|P1 - C| = 23.3) and P2P3 is 20 away -> 0.  J2 = 1.
// J3 (each motion: mean of its end states): (30 + 30)/2 + (30 + 0)/2 + (0 + 0)/2 = 45
//     (P0 and P1 fly at 120, 30 below the band's middle 150; P2, P3 at 150).
// J4: at P1 turn acos(0.8) = 36.87 and climb change 0 -> 36.87, both <= 45 -> 0; at P2 turn 90
//     -> +90, climb change 36.87 -> 0.  J4 = 90.
// cost = 5*130 + 1 + 10*45 + 90 = 1191; the additive part (J1..J3) is 1101.
TEST(UavObjective, HandComputedTerms)
{
    World w = flatWorld();
    w.threats = {{42, 60, 2}};
    auto model = std::make_shared<const UavModel>(w);
    auto space = makeUavStateSpace(*model);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<UavValidityChecker>(si, model));
    si->setup();
    UavObjective obj(si, model, Weights{});
    const std::vector<Point3> p{{0, 0, 120}, {30, 40, 120}, {30, 80, 150}, {60, 80, 150}};
    const UavCostTerms t = obj.terms(p);
    EXPECT_NEAR(t.J1, 130, 1e-9);
    EXPECT_NEAR(t.J2, 1, 1e-9);
    EXPECT_NEAR(t.J3, 45, 1e-9);
    EXPECT_NEAR(t.J4, 90, 1e-9);
    EXPECT_NEAR(t.cost, 1191, 1e-9);

    std::vector<ob::ScopedState<>> st;
    for (const auto &q : p)
        st.push_back(state(space, q[0], q[1], q[2]));
    double additive = 0;
    for (std::size_t i = 0; i + 1 < st.size(); ++i)
        additive += obj.motionCost(st[i].get(), st[i + 1].get()).value();
    EXPECT_NEAR(additive, 1101, 1e-9);
    // Symmetric, as RRT* and PRM* assume.
    for (std::size_t i = 0; i + 1 < st.size(); ++i)
        EXPECT_NEAR(obj.motionCost(st[i].get(), st[i + 1].get()).value(),
                    obj.motionCost(st[i + 1].get(), st[i].get()).value(), 1e-9);
    std::vector<const ob::State *> raw;
    for (auto &s : st)
        raw.push_back(s.get());
    EXPECT_NEAR(obj.pathCost(raw).value(), 1191, 1e-9);
    EXPECT_NEAR(obj.stateCost(st[0].get()).value(), 10 * 30, 1e-9);
    // Single-term objectives.
    EXPECT_NEAR(makeLengthObjective(si, model)->pathCost(raw).value(), 130, 1e-9);
    EXPECT_NEAR(makeThreatObjective(si, model)->pathCost(raw).value(), 1, 1e-9);
    EXPECT_NEAR(makeAltitudeObjective(si, model)->pathCost(raw).value(), 45, 1e-9);
    EXPECT_NEAR(makeSmoothnessObjective(si, model)->pathCost(raw).value(), 90, 1e-9);
    // A motion through the collision zone costs jInf; the heuristic is 5 x distance.
    EXPECT_GE(obj.threat({42, 0, 120}, {42, 100, 120}), 1e7);
    EXPECT_NEAR(obj.motionCostHeuristic(st[0].get(), st[1].get()).value(), 250, 1e-9);
}

TEST(UavValidity, CylinderWallAndTerrain)
{
    auto scen = std::make_shared<UavScenario>(World::paper(), "uav");
    auto ss = scen->makeSetup();
    ss->setup();
    const auto si = ss->getSpaceInformation();
    const auto space = si->getStateSpace();
    const auto &T = *scen->world().terrain;
    // Threat 1 (400, 500, R 30), inflated by the drone radius 1 to 31.
    const double z = T.height(431, 500) + 150;
    EXPECT_TRUE(si->isValid(state(space, 431.001, 500, z).get()));
    EXPECT_FALSE(si->isValid(state(space, 430.999, 500, z).get()));
    EXPECT_NEAR(si->getStateValidityChecker()->clearance(state(space, 441, 500, z).get()), 10, 1e-9);
    // Terrain clearance 1 at a point between grid points (bilinear height).
    const double h = T.height(200.3, 800.7);
    EXPECT_TRUE(si->isValid(state(space, 200.3, 800.7, h + 1 + 1e-6).get()));
    EXPECT_FALSE(si->isValid(state(space, 200.3, 800.7, h + 1 - 1e-6).get()));
    EXPECT_FALSE(si->isValid(state(space, 1000.5, 500, 300).get()));  // outside the map
    // Motions: through threat 1 / beside it / over the highest peak at low altitude.
    const double za = T.height(350, 500) + 150, zb = T.height(450, 500) + 150;
    EXPECT_FALSE(si->checkMotion(state(space, 350, 500, za).get(), state(space, 450, 500, zb).get()));
    EXPECT_TRUE(si->checkMotion(state(space, 350, 531.5, za).get(), state(space, 450, 531.5, zb).get()));
    EXPECT_FALSE(si->checkMotion(state(space, 350, 530.9, za).get(), state(space, 450, 530.9, zb).get()));
    const double zl = std::max(T.height(399, 764), T.height(599, 764)) + 5;
    ASSERT_LT(zl, 200);  // both ends are valid, the peak (243) is in the middle
    auto s1 = state(space, 399, 764, zl), s2 = state(space, 599, 764, zl);
    EXPECT_TRUE(si->isValid(s1.get()));
    EXPECT_TRUE(si->isValid(s2.get()));
    EXPECT_FALSE(si->checkMotion(s1.get(), s2.get()));
    std::pair<ob::State *, double> last{si->allocState(), 0};
    EXPECT_FALSE(si->getMotionValidator()->checkMotion(s1.get(), s2.get(), last));
    EXPECT_GT(last.second, 0.0);
    EXPECT_LT(last.second, 0.5);
    EXPECT_TRUE(si->isValid(last.first));
    EXPECT_TRUE(si->checkMotion(s1.get(), last.first));
    si->freeState(last.first);
}

TEST(UavWorldFile, PaperFileIsTheBuiltInWorld)
{
    const World f = loadWorldFile(paperFile());
    const World p = World::paper();
    EXPECT_EQ(f.terrain.get(), p.terrain.get());  // the shared peaks table
    ASSERT_EQ(f.threats.size(), p.threats.size());
    for (std::size_t i = 0; i < p.threats.size(); ++i)
    {
        EXPECT_EQ(f.threats[i].x, p.threats[i].x);
        EXPECT_EQ(f.threats[i].y, p.threats[i].y);
        EXPECT_EQ(f.threats[i].radius, p.threats[i].radius);
        EXPECT_TRUE(std::isinf(f.threats[i].zmax));
    }
    EXPECT_EQ(f.start, p.start);
    EXPECT_EQ(f.goal, p.goal);
    EXPECT_EQ(f.xmin, p.xmin);
    EXPECT_EQ(f.ymax, p.ymax);
    EXPECT_EQ(f.altitudeMin, p.altitudeMin);
    EXPECT_EQ(f.altitudeMax, p.altitudeMax);
    EXPECT_EQ(f.droneRadius, p.droneRadius);
    EXPECT_EQ(f.dangerMargin, p.dangerMargin);
    EXPECT_EQ(f.weights.altitude, p.weights.altitude);
    EXPECT_EQ(f.jInf, p.jInf);
    EXPECT_EQ(f.waypoints, p.waypoints);
    EXPECT_EQ(f.uavs, p.uavs);
    // And the paper's cost agrees on a point.
    PaperCost a(f), b(p);
    std::vector<double> x(a.dimension());
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = 0.5 * (a.lowerBounds()[i] + a.upperBounds()[i]);
    EXPECT_EQ(a.fitness(x.data()), b.fitness(x.data()));
}

namespace
{
    const char *validWorld = R"(bounds: {x: [0, 100], y: [0, 100]}
terrain: {type: flat, height: 5}
threats:
  - {x: 50, y: 50, radius: 10}
  - {x: 20, y: 70, radius: 5, z: [0, 60]}
start: [5, 5, 20]
goal: [95, 95, 20]
altitude: {min: 10, max: 30}
drone_radius: 1
)";

    /// The error of parsing `text`, or "" if it parsed.
    WorldFileError errorOf(const std::string &text)
    {
        try
        {
            parseWorld(text, "w.yaml");
        }
        catch (const WorldFileError &e)
        {
            return e;
        }
        return WorldFileError("", -1, "", "no error");
    }
    std::string replace(std::string s, const std::string &a, const std::string &b)
    {
        const auto p = s.find(a);
        EXPECT_NE(p, std::string::npos) << a;
        return s.replace(p, a.size(), b);
    }
}  // namespace

TEST(UavWorldFile, ParsesAndReportsFieldAndLine)
{
    const World w = parseWorld(validWorld, "w.yaml");
    EXPECT_EQ(w.threats.size(), 2u);
    EXPECT_EQ(w.threats[1].zmax, 60);
    EXPECT_EQ(w.terrain->height(30, 30), 5);
    EXPECT_EQ(w.dangerMargin, 10);  // default: 10 x drone radius

    auto e = errorOf(replace(validWorld, "start: [5, 5, 20]\n", ""));
    EXPECT_EQ(e.field(), "start");
    EXPECT_EQ(e.line(), 1);  // reported at the mapping it is missing from
    EXPECT_NE(std::string(e.what()).find("missing field 'start'"), std::string::npos) << e.what();

    e = errorOf(replace(validWorld, "radius: 5,", "radius: -5,"));
    EXPECT_EQ(e.field(), "threats[1].radius");
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(std::string(e.what()).find("w.yaml:5: threats[1].radius"), std::string::npos) << e.what();

    e = errorOf(replace(validWorld, "start: [5, 5, 20]", "start: [52, 50, 20]"));
    EXPECT_EQ(e.field(), "start");
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("inside threat 0"), std::string::npos) << e.what();

    e = errorOf(replace(validWorld, "goal: [95, 95, 20]", "goal: [95, 95, -3]"));
    EXPECT_EQ(e.field(), "goal");
    EXPECT_EQ(e.line(), 7);
    EXPECT_NE(std::string(e.what()).find("under the terrain"), std::string::npos) << e.what();

    e = errorOf(replace(validWorld, "start: [5, 5, 20]", "start: [5, 5, 31]"));  // 5 + 31 > 5 + 30
    EXPECT_EQ(e.field(), "start");
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("above the world's ceiling (absolute altitude 36 > 35"), std::string::npos)
        << e.what();

    e = errorOf(replace(validWorld, "drone_radius: 1", "drone_radius: abc"));
    EXPECT_EQ(e.field(), "drone_radius");
    EXPECT_EQ(e.line(), 9);

    e = errorOf(replace(validWorld, "type: flat", "type: lunar"));
    EXPECT_EQ(e.field(), "terrain.type");
    EXPECT_EQ(e.line(), 2);

    e = errorOf(replace(validWorld, "altitude: {min: 10, max: 30}", "altitude: {min: 10, max: 30"));
    EXPECT_EQ(e.field(), "(syntax)");
    EXPECT_GT(e.line(), 0);

    e = errorOf(replace(validWorld, "[0, 100], y", "[100, 0], y"));
    EXPECT_EQ(e.field(), "bounds.x");
    EXPECT_EQ(e.line(), 1);

    EXPECT_THROW(loadWorldFile("/nonexistent/world.yaml"), WorldFileError);
}

TEST(UavWorldFile, HeightMapImage)
{
    // A 3 x 2 PGM: top row 0 0 0, bottom row 0 255 0: the bright pixel is at the map's
    // bottom (smallest y) centre.
    const std::string dir = ::testing::TempDir();
    {
        std::ofstream f(dir + "/hm.pgm", std::ios::binary);
        f << "P5\n# test\n3 2\n255\n";
        const unsigned char px[6] = {0, 0, 0, 0, 255, 0};
        f.write(reinterpret_cast<const char *>(px), 6);
    }
    const auto T = Terrain::fromImage(dir + "/hm.pgm", 100, 0, 10, 0, 20);
    EXPECT_EQ(T->cols(), 3u);
    EXPECT_EQ(T->rows(), 2u);
    EXPECT_DOUBLE_EQ(T->height(5, 0), 100);
    EXPECT_DOUBLE_EQ(T->height(5, 20), 0);
    EXPECT_DOUBLE_EQ(T->height(5, 10), 50);
    EXPECT_THROW(Terrain::fromImage(dir + "/none.png", 1, 0, 1, 0, 1), std::runtime_error);
    const std::string text = replace(validWorld, "{type: flat, height: 5}", "{type: image, file: hm.pgm, scale: 10}");
    const World w = parseWorld(text, dir + "/w.yaml", dir);
    EXPECT_DOUBLE_EQ(w.terrain->height(50, 0), 10);
}

TEST(UavScenario, BuildsSolvesAndDescribes)
{
    auto scen = makeScenario("uav");
    EXPECT_EQ(scen->kind(), "uav");
    EXPECT_EQ(scen->name(), "uav");
    auto ss = scen->makeSetup();
    ss->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(ss->getSpaceInformation()));
    ss->setup();
    ASSERT_TRUE(ss->solve(2.0));
    auto &path = ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    const auto first = scen->toWorld(path.getState(0));
    EXPECT_NEAR(first[0], 50, 1e-12);
    EXPECT_NEAR(first[2], 50 + Terrain::paperPeaks()->height(50, 150), 1e-9);
    const auto d = scen->describe();
    EXPECT_EQ(d["threats"].size(), 10u);
    EXPECT_EQ(d["kind"], "uav");
    EXPECT_EQ(d["terrain"]["height"].size(), 200u);

    // The file and options.
    ScenarioOptions o;
    o.start = std::vector<double>{60, 160};
    auto f = makeScenario(paperFile(), o);
    EXPECT_EQ(f->kind(), "uav");
    EXPECT_EQ(std::dynamic_pointer_cast<UavScenario>(f)->world().start[0], 60);
    o.start = std::vector<double>{400, 500, 150};  // inside threat 1
    EXPECT_THROW(makeScenario("uav", o), std::invalid_argument);
    EXPECT_THROW(makeScenario("moon"), std::invalid_argument);
    EXPECT_THROW(makeScenario("/nonexistent.yaml"), std::runtime_error);
}

// MCOA with the paper's settings (N 50, T 1000) on the paper's 5-UAV cost: every UAV's path is
// collision-free (J2 < J_inf) for 10 seeds out of 10, and its total is in the paper's range.
// The paths are also valid for the OMPL problem's stricter model (every segment clear of the
// inflated threats and above the bilinear terrain + clearance, which the paper never checks).
TEST(UavPaperRun, McoaFindsValidPathsTenSeedsOutOfTen)
{
    const World w = World::paper();
    PaperCost cost(w);
    const UavModel model(w);
    int valid = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed)
    {
        auto mcoa = ompl_mcoa::optim::createAlgorithm("MCOA");
        mcoa->setPopulationSize(50);
        mcoa->setSeed(seed);
        ompl_mcoa::optim::Budget budget;
        budget.iterations = 1000;
        const auto r = mcoa->run(cost, budget);
        const auto per = cost.evaluateAll(r.bestPoint.data());
        bool ok = true;
        for (const auto &t : per)
            ok = ok && t.collisions == 0 && t.J2 < w.jInf;
        for (unsigned u = 0; u < cost.uavs(); ++u)
        {
            const auto p = cost.decode(r.bestPoint.data() + u * cost.blockSize());
            for (std::size_t k = 0; k + 1 < p.size(); ++k)
                ok = ok && model.segmentValid({p[k].x, p[k].y, p[k].zabs}, {p[k + 1].x, p[k + 1].y, p[k + 1].zabs});
        }
        valid += ok;
        EXPECT_TRUE(ok) << "seed " << seed << " total " << r.bestValue;
        EXPECT_LT(r.bestValue, 50000) << "seed " << seed;  // paper: about 31.4k; a collision adds 1e7
    }
    EXPECT_EQ(valid, 10);
}

// The OMPL side: the planner layer's MCOA planner on the UAV scenario finds an exact, valid
// path (a smoke test with a shortened schedule, T = 200, to keep the test fast).
TEST(UavPaperRun, McoaPlannerOnTheScenario)
{
    auto scen = makeScenario("uav");
    for (unsigned long seed = 1; seed <= 3; ++seed)
    {
        auto ss = scen->makeSetup();
        auto planner = std::make_shared<ompl_mcoa::MetaheuristicPlanner>(ss->getSpaceInformation(), "MCOA");
        planner->setSeed(seed);
        planner->setIterations(200);
        planner->set("schedules", "1");
        ss->setPlanner(planner);
        ss->setup();
        const auto status = ss->solve(30.0);
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "seed " << seed;
        EXPECT_TRUE(ss->getSolutionPath().check()) << "seed " << seed;
        EXPECT_LE(ss->getSolutionPath().getStateCount(), 10u);  // at most start, 8 waypoints, goal
    }
}

TEST(UavWorldFile, ShippedHeightMapExample)
{
    const std::string file = std::string(OMPL_MCOA_DATA_DIR) + "/worlds/ridges-uav.yaml";
    const World w = loadWorldFile(file);
    EXPECT_EQ(w.terrainSource.kind, "image");
    EXPECT_EQ(w.terrain->cols(), 128u);
    EXPECT_NEAR(w.terrain->maxHeight(), 400, 1e-9);  // brightest pixel = scale
    EXPECT_EQ(w.threats.size(), 4u);
    EXPECT_EQ(w.threats[2].zmax, 350);
    auto scen = makeScenario(file);
    auto ss = scen->makeSetup();
    ss->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(ss->getSpaceInformation()));
    ss->setup();
    ASSERT_TRUE(ss->solve(2.0));
    EXPECT_TRUE(ss->getSolutionPath().check());
}
