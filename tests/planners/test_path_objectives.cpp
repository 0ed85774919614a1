// Whole-path objectives (planners/objectives/): geometry with known answers, the terms' values
// and hard limits, the additive part OMPL's planners see, calibration, the spec syntax and its
// refusals, and the fitness a waypoint search gets. About 0.1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "TestWorlds.h"
#include "ompl_mcoa/planners/WaypointProblem.h"
#include "ompl_mcoa/planners/objectives/PathGeometry.h"
#include "ompl_mcoa/planners/objectives/PathObjective.h"
#include "ompl_mcoa/planners/objectives/PathTerms.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_mcoa::objectives;
using testworlds::pathOf;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    ob::SpaceInformationPtr plane(double size = 20.0, int dim = 2)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
        space->setBounds(-size, size);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    std::vector<const ob::State *> statesOf(const og::PathGeometric &p)
    {
        std::vector<const ob::State *> s;
        for (std::size_t i = 0; i < p.getStateCount(); ++i)
            s.push_back(p.getState(static_cast<unsigned>(i)));
        return s;
    }

    Polyline line2(const std::vector<std::vector<double>> &pts)
    {
        std::vector<double> flat;
        for (const auto &p : pts)
            flat.insert(flat.end(), p.begin(), p.end());
        return Polyline(pts.front().size(), flat);
    }

    std::shared_ptr<PathObjective> objective(const ob::SpaceInformationPtr &si, const std::string &spec)
    {
        return std::make_shared<PathObjective>(si, nullptr, parsePathTerms(spec));
    }

    // An L: 10 along x, then 10 along y (a 90 degree corner at (10, 0)).
    const std::vector<std::vector<double>> kL = {{0, 0}, {10, 0}, {10, 10}};
}  // namespace

TEST(PathGeometry, PositionsOfEverySupportedSpace)
{
    EXPECT_EQ(PositionReader(std::make_shared<ob::RealVectorStateSpace>(2)).dimension(), 2u);
    EXPECT_EQ(PositionReader(std::make_shared<ob::SE2StateSpace>()).dimension(), 2u);
    EXPECT_EQ(PositionReader(std::make_shared<ob::DubinsStateSpace>(1.0)).dimension(), 2u);
    EXPECT_EQ(PositionReader(std::make_shared<ob::SE3StateSpace>()).dimension(), 3u);
    EXPECT_THROW(PositionReader(std::make_shared<ob::SO2StateSpace>()), std::invalid_argument);
    EXPECT_THROW(PositionReader(std::make_shared<ob::RealVectorStateSpace>(1)), std::invalid_argument);

    auto se2 = std::make_shared<ob::SE2StateSpace>();
    ob::ScopedState<ob::SE2StateSpace> s(se2);
    s->setXY(3.5, -2.0);
    s->setYaw(1.0);
    const double *p = PositionReader(se2).position(s.get());
    EXPECT_DOUBLE_EQ(p[0], 3.5);
    EXPECT_DOUBLE_EQ(p[1], -2.0);
}

TEST(PathGeometry, PolylineDropsDuplicatesAndInterpolatesByArcLength)
{
    const Polyline l = line2({{0, 0}, {0, 0}, {3, 4}, {3, 4}, {3, 10}});
    ASSERT_EQ(l.size(), 3u);
    EXPECT_DOUBLE_EQ(l.length(), 11.0);
    double q[2];
    std::size_t hint = 0;
    l.pointAt(2.5, q, hint);
    EXPECT_NEAR(q[0], 1.5, 1e-12);
    EXPECT_NEAR(q[1], 2.0, 1e-12);
    l.pointAt(8.0, q, hint);
    EXPECT_NEAR(q[0], 3.0, 1e-12);
    EXPECT_NEAR(q[1], 7.0, 1e-12);
    l.pointAt(-1.0, q, hint);
    EXPECT_EQ(q[1], 0.0);
}

TEST(PathGeometry, CornerTurnAndWindowedCurvature)
{
    const auto m = measureVertices(line2(kL), 1.0, false);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_NEAR(m[0].turn, kPi / 2, 1e-12);
    // Circle through (9,0), (10,0), (10,1): 2 sin(90 deg) / sqrt(2).
    EXPECT_NEAR(m[0].curvature, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(m[0].share, 10.0, 1e-12);
}

TEST(PathGeometry, ASplitCornerStillTurnsOverALeg)
{
    // 90 degrees as two 45 degree vertices 1.4e-3 apart: each turns 45 degrees between its
    // segments, about 90 over a leg of 1.
    const auto pts = std::vector<std::vector<double>>{{0, 0}, {10, 0}, {10.001, 0.001}, {10.001, 10}};
    for (const auto &m : measureVertices(line2(pts), 0.0, false))
        EXPECT_NEAR(m.turn, kPi / 4, 1e-9);
    for (const auto &m : measureVertices(line2(pts), 1.0, false))
        EXPECT_GT(m.turn, 0.99 * kPi / 2);
}

TEST(PathGeometry, CurvatureOfADenseCircleIsOneOverItsRadius)
{
    std::vector<std::vector<double>> pts;
    for (int i = 0; i <= 180; ++i)
        pts.push_back({5 * std::cos(i * kPi / 180), 5 * std::sin(i * kPi / 180)});
    for (const double w : {0.0, 0.5, 1.25, 3.0})
        for (const auto &m : measureVertices(line2(pts), w, false))
            EXPECT_NEAR(m.curvature, 0.2, 0.2 * 2e-3) << "window " << w;
}

TEST(PathGeometry, AngleOverLengthAndClimb)
{
    EXPECT_NEAR(angleOverLength(line2(kL)), (kPi / 2) / 20.0, 1e-12);
    EXPECT_EQ(angleOverLength(line2({{0, 0}, {5, 0}})), 0.0);
    const Polyline up = line2({{0, 0, 0}, {10, 0, 10}, {20, 0, 10}});
    EXPECT_NEAR(maxClimbAngle(up), kPi / 4, 1e-12);
    EXPECT_NEAR(climbExcess(up, kPi / 6), 10.0 - 10.0 * std::tan(kPi / 6), 1e-12);
    EXPECT_EQ(climbExcess(up, kPi / 4 + 1e-9), 0.0);
    EXPECT_THROW(climbExcess(line2(kL), 0.1), std::invalid_argument);
}

TEST(PathObjective, SoftTurnAddsItsWeightTimesTheExcess)
{
    auto si = plane();
    const auto obj = objective(si, "turn/limit=45/weight=2");
    const auto e = obj->evaluate(pathOf(si, kL));
    EXPECT_NEAR(e.base, 20.0, 1e-12);
    EXPECT_NEAR(e.values[0], kPi / 4, 1e-12);
    EXPECT_TRUE(e.withinLimits);
    EXPECT_NEAR(obj->pathCost(statesOf(pathOf(si, kL))).value(), 20.0 + kPi / 2, 1e-12);
    // OMPL's planners see the additive part: the length.
    const auto p = pathOf(si, kL);
    EXPECT_NEAR(p.cost(obj).value(), 20.0, 1e-12);
}

TEST(PathObjective, AHardLimitRanksViolatorsAboveTheBandAndByHowFarTheyAre)
{
    auto si = plane();
    const auto obj = objective(si, "turn/limit=45/leg=1/hard");
    const auto right = obj->pathCost(statesOf(pathOf(si, kL))).value();                           // 90 degrees
    const auto sharp = obj->pathCost(statesOf(pathOf(si, {{0, 0}, {10, 0}, {5, 5}}))).value();    // 135
    const auto gentle = obj->pathCost(statesOf(pathOf(si, {{0, 0}, {10, 0}, {20, 5}}))).value();  // 26.6
    EXPECT_GE(right, PathObjective::kHardLimitCost);
    EXPECT_LT(right, 2 * PathObjective::kHardLimitCost);
    EXPECT_GT(sharp, right);
    EXPECT_NEAR(gentle, 10.0 + std::hypot(10.0, 5.0), 1e-9);
    EXPECT_FALSE(PathObjective::withinLimits(ob::Cost(right)));
    EXPECT_TRUE(PathObjective::withinLimits(ob::Cost(gentle)));
    // The split corner does not pass a limit of 60 degrees over a leg, as it does without one.
    const auto split = pathOf(si, {{0, 0}, {10, 0}, {10.001, 0.001}, {10.001, 10}});
    EXPECT_FALSE(objective(si, "turn/limit=60/leg=1/hard")->evaluate(split).withinLimits);
    EXPECT_TRUE(objective(si, "turn/limit=60/hard")->evaluate(split).withinLimits);
}

TEST(PathObjective, CurvatureBoundAndAolLimit)
{
    auto si = plane();
    // Window radius/4 = 1: the corner's curvature sqrt(2) > 1/2.
    auto e = objective(si, "curvature/radius=4/hard/weight=1")->evaluate(pathOf(si, kL));
    EXPECT_FALSE(e.withinLimits);
    EXPECT_NEAR(e.values[0], (std::sqrt(2.0) - 0.25) * 10.0, 1e-9);
    e = objective(si, "curvature/radius=0.5/hard")->evaluate(pathOf(si, kL));  // window 0.125: 2/(0.125 sqrt 2)
    EXPECT_FALSE(e.withinLimits);
    e = objective(si, "curvature/radius=0.5/window=10/hard")->evaluate(pathOf(si, kL));  // 2/(10 sqrt 2) < 2
    EXPECT_TRUE(e.withinLimits);
    EXPECT_TRUE(objective(si, "aol/limit=0.08/hard")->evaluate(pathOf(si, kL)).withinLimits);   // 0.0785
    EXPECT_FALSE(objective(si, "aol/limit=0.07/hard")->evaluate(pathOf(si, kL)).withinLimits);  // 0.0785
}

TEST(PathObjective, ClearanceBandIsAdditiveAndMatchesItsIntegral)
{
    // Clearance = y (a wall along y = 0); band 2 on the segment (0,1)-(10,1): deficit 1 over 10.
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-20, 20);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    ClearanceFunction c = [](const ob::State *s, double)
    { return s->as<ob::RealVectorStateSpace::StateType>()->values[1]; };
    PathObjective obj(si, nullptr, parsePathTerms("clearance/band=2/weight=3"), c);
    const auto flat = pathOf(si, {{0, 1}, {10, 1}});
    EXPECT_NEAR(obj.evaluate(flat).values[0], 10.0, 1e-9);
    EXPECT_NEAR(obj.motionCost(flat.getState(0), flat.getState(1)).value(), 10.0 + 30.0, 1e-9);
    // A slope from y = 0 to y = 4 over x in [0, 8]: deficit 2 - x/2 for x < 4, integral over
    // the length sqrt(80) = 4 * sqrt(80) / 8 / ... = (2 * 4 / 2) * sqrt(80) / 8.
    const auto slope = pathOf(si, {{0, 0}, {4, 2}, {8, 4}});
    const double expected = 4.0 * std::sqrt(80.0) / 8.0;
    EXPECT_NEAR(obj.evaluate(slope).values[0], expected, 1e-3);
    double sum = 0;
    for (unsigned i = 0; i + 1 < slope.getStateCount(); ++i)
        sum += obj.motionCost(slope.getState(i), slope.getState(i + 1)).value();
    EXPECT_NEAR(obj.pathCost(statesOf(slope)).value(), sum, 1e-9);  // additive: the same sum
    PathObjective hard(si, nullptr, parsePathTerms("clearance/band=0.5/hard"), c);
    EXPECT_TRUE(hard.evaluate(flat).withinLimits);
    EXPECT_FALSE(hard.evaluate(slope).withinLimits);
}

TEST(PathObjective, ClimbAndHorizontalTurnIn3D)
{
    auto si = plane(50, 3);
    const auto obj = objective(si, "climb/limit=30/weight=1+turn/limit=45/horizontal/weight=1");
    // Straight in x-y, climbing 45 degrees then level: no horizontal turn, climb excess.
    const auto e = obj->evaluate(pathOf(si, {{0, 0, 0}, {10, 0, 10}, {20, 0, 10}}));
    EXPECT_NEAR(e.values[0], 10.0 - 10.0 * std::tan(kPi / 6), 1e-12);
    EXPECT_NEAR(e.values[1], 0.0, 1e-12);
    EXPECT_THROW(objective(plane(), "climb/limit=30/weight=1"), std::invalid_argument);
    EXPECT_THROW(objective(plane(), "turn/horizontal/weight=1"), std::invalid_argument);
}

TEST(PathObjective, CalibrationGivesTheShareOnTheReference)
{
    auto si = plane();
    auto base = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    const auto ref = pathOf(si, kL);
    const auto terms = calibrateTerms(si, base, parsePathTerms("turn/limit=45/share=0.25"), statesOf(ref));
    PathObjective obj(si, base, terms);
    const auto e = obj.evaluate(ref);
    EXPECT_NEAR(obj.softCost(e), 0.25 * 20.0, 1e-9);
    EXPECT_THROW(calibrateTerms(si, base, parsePathTerms("turn/share=0.25"), {}), std::invalid_argument);
    EXPECT_THROW(PathObjective(si, base, parsePathTerms("turn/share=0.25")), std::invalid_argument);
    // A straight reference: one unit of the value stands in.
    const auto straight = pathOf(si, {{0, 0}, {10, 0}});
    EXPECT_NEAR(calibrateTerms(si, base, parsePathTerms("turn/share=0.5"), statesOf(straight))[0].weight, 5.0, 1e-12);
}

TEST(PathObjective, APathBreakingAHardLimitNeverSatisfiesTheObjective)
{
    auto si = plane();
    const auto obj = objective(si, "turn/limit=45/leg=1/hard");
    obj->setCostThreshold(obj->infiniteCost());  // "any path will do"
    const auto corner = pathOf(si, kL), straight = pathOf(si, {{0, 0}, {10, 10}});
    EXPECT_FALSE(obj->isSatisfied(obj->pathCost(statesOf(corner))));
    EXPECT_TRUE(obj->isSatisfied(obj->pathCost(statesOf(straight))));
    obj->setCostThreshold(ob::Cost(10.0));  // the base's threshold still holds: sqrt(200) > 10
    EXPECT_FALSE(obj->isSatisfied(obj->pathCost(statesOf(straight))));
    // How far a path is from the limits: the evaluation's violation, 0 within them or without any.
    const double v = PathObjective::limitViolation(*obj, corner);
    EXPECT_GT(v, 0.0);
    EXPECT_DOUBLE_EQ(v, obj->evaluate(corner).violation);
    EXPECT_EQ(PathObjective::limitViolation(*obj, straight), 0.0);
    EXPECT_EQ(PathObjective::limitViolation(*objective(si, "turn/limit=45/leg=1/weight=1"), corner), 0.0);
    EXPECT_EQ(PathObjective::limitViolation(ob::PathLengthOptimizationObjective(si), corner), 0.0);
}

TEST(PathObjective, WaypointProblemMinimisesTheWholeObjective)
{
    auto si = plane();
    const auto obj = objective(si, "turn/limit=45/leg=1/hard");
    ob::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace());
    s[0] = 0;
    s[1] = 0;
    g[0] = 10;
    g[1] = 10;
    ompl_mcoa::WaypointProblem problem(si, obj, s.get(), g.get(), 1);
    const double corner[2] = {10, 0}, middle[2] = {5, 5};
    const double f = problem.fitness(corner);
    EXPECT_GE(f, PathObjective::kHardLimitCost);
    EXPECT_TRUE(ompl_mcoa::WaypointProblem::isFeasibleFitness(f));
    EXPECT_NEAR(problem.fitness(middle), std::hypot(10.0, 10.0), 1e-9);
}

TEST(PathTerms, SpecsRoundTrip)
{
    const auto t = parsePathTerms("turn/limit=30/leg=2/weight=1.5+curvature/radius=3/hard+clearance/band=1/share=0.3");
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].kind, TermKind::Turn);
    EXPECT_DOUBLE_EQ(t[0].limit, 30.0);
    EXPECT_DOUBLE_EQ(t[0].window, 2.0);
    EXPECT_TRUE(t[1].hard);
    EXPECT_FALSE(t[1].soft());
    EXPECT_DOUBLE_EQ(t[1].effectiveWindow(), 0.75);
    EXPECT_DOUBLE_EQ(t[2].share, 0.3);
    EXPECT_EQ(describeTerms(t), "turn/limit=30/leg=2/weight=1.5+curvature/radius=3/hard+clearance/band=1/share=0.3");
    EXPECT_DOUBLE_EQ(parsePathTerms("turn/weight=1")[0].limit, 45.0);
    EXPECT_TRUE(parsePathTerms("").empty());
}

TEST(PathTerms, BadSpecsAreRefusedWithTheReason)
{
    const auto refused = [](const std::string &spec, const std::string &part)
    {
        try
        {
            parsePathTerms(spec);
            ADD_FAILURE() << spec << " was accepted";
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    refused("wiggle/weight=1", "unknown path term 'wiggle'");
    refused("turn/speed=3/weight=1", "has no parameter 'speed'");
    refused("turn/limit=200/weight=1", "limit=200 is outside [0, 180)");
    refused("turn/limit=abc/weight=1", "is not a number");
    refused("turn/weight=-1", "outside [0, 1e+06]");
    refused("turn/limit=30", "neither soft nor hard");
    refused("curvature/weight=1", "needs radius");
    refused("climb/weight=1", "needs limit");
    refused("clearance/hard", "needs band");
    refused("aol/hard", "with hard needs limit");
    refused("aol/limit=1/weight=1", "limit is the hard limit");
    refused("turn/weight=1/share=0.2", "weight or share, not both");
    refused("turn/weight=1+turn/hard", "given twice");
    refused("turn/weight=1++aol/weight=1", "an empty term");
    refused("turn/weight=1/weight=2", "weight is given twice");
    refused("turn/weight=", "weight has no value");
    refused("turn/hard=maybe", "is not a switch");
    refused("turn/share=11", "outside (0, 10]");
}

// ---------------------------------------------------------------- the curved-space peers

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/planners/OmplCompat.h"
#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/planners/objectives/CurvedSpacePlanner.h"

namespace
{
    og::SimpleSetupPtr freeSetup(int dim, double size, const std::string &spec)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
        space->setBounds(0, size);
        auto ss = std::make_shared<og::SimpleSetup>(space);
        ss->setStateValidityChecker([](const ob::State *) { return true; });
        ob::ScopedState<> s(space), g(space);
        for (int k = 0; k < dim; ++k)
        {
            s[k] = 0.1 * size + k;
            g[k] = 0.9 * size - 2 * k;
        }
        ss->setStartAndGoalStates(s, g);
        ss->getSpaceInformation()->setup();
        if (!spec.empty())
            ss->setOptimizationObjective(
                std::make_shared<PathObjective>(ss->getSpaceInformation(), nullptr, parsePathTerms(spec)));
        return ss;
    }
}  // namespace

TEST(CurvedSpacePlanner, DubinsRRTstarMeetsTheObjectivesTurningRadius)
{
    if (!ompl_mcoa::compat::kHasSafeDubinsStateSpace)
        GTEST_SKIP() << "DubinsRRTstar needs OMPL 1.7 (this is " << ompl_mcoa::compat::omplVersion() << ")";
    ompl::RNG::setSeed(5);
    auto ss = freeSetup(2, 20, "curvature/radius=2/hard");
    auto planner = ompl_mcoa::makePlanner("dubinsrrtstar", ss->getSpaceInformation());
    ss->setPlanner(planner);
    // Until the first exact path (within a minute: a free 20 x 20 square takes milliseconds), so
    // that a loaded machine does not fail the test.
    const auto pdef = ss->getProblemDefinition();
    ASSERT_EQ(ss->solve(ob::plannerOrTerminationCondition(ob::exactSolnPlannerTerminationCondition(pdef),
                                                          ob::timedPlannerTerminationCondition(60.0))),
              ob::PlannerStatus::EXACT_SOLUTION);
    const auto *curved = dynamic_cast<CurvedSpacePlanner *>(planner.get());
    ASSERT_NE(curved, nullptr);
    EXPECT_DOUBLE_EQ(curved->usedTurningRadius(), 2.0 * 1.02);
    const og::PathGeometric &path = ss->getSolutionPath();
    EXPECT_GT(path.getStateCount(), 50u);  // sampled every radius / 50
    const auto *obj = dynamic_cast<const PathObjective *>(ss->getOptimizationObjective().get());
    EXPECT_TRUE(obj->evaluate(path).withinLimits);
    const double *first = path.getState(0)->as<ob::RealVectorStateSpace::StateType>()->values;
    EXPECT_DOUBLE_EQ(first[0], 2.0);
    EXPECT_DOUBLE_EQ(first[1], 3.0);
    // A hard limit the space does not meet by construction (a clearance band, where this world's
    // checker gives clearance 0 everywhere): the path is no solution, so it is approximate.
    auto banded = freeSetup(2, 20, "curvature/radius=2/hard+clearance/band=1/hard");
    banded->setPlanner(ompl_mcoa::makePlanner("dubinsrrtstar", banded->getSpaceInformation()));
    const auto bandedPdef = banded->getProblemDefinition();
    EXPECT_EQ(banded->solve(ob::plannerOrTerminationCondition(
                  ob::PlannerTerminationCondition([&] { return bandedPdef->hasSolution(); }),
                  ob::timedPlannerTerminationCondition(60.0))),
              ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_TRUE(bandedPdef->hasApproximateSolution());
    EXPECT_GT(bandedPdef->getSolutionDifference(), 0.0);
}

TEST(CurvedSpacePlanner, RefusesAProblemWithoutARadiusOrOfTheWrongDimension)
{
    if (!ompl_mcoa::compat::kHasSafeDubinsStateSpace)
    {
        // Not offered, and refused by name with the reason, where OMPL's Dubins space can abort.
        EXPECT_THROW(ompl_mcoa::makePlanner("DubinsRRTstar", freeSetup(2, 20, "")->getSpaceInformation()),
                     std::invalid_argument);
        try
        {
            CurvedSpacePlanner(freeSetup(2, 20, "")->getSpaceInformation(), CurvedSpacePlanner::Space::Dubins,
                               "RRTstar");
            ADD_FAILURE() << "DubinsRRTstar was built on OMPL " << ompl_mcoa::compat::omplVersion();
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_NE(std::string(e.what()).find("DubinsRRTstar needs OMPL 1.7 or newer"), std::string::npos)
                << e.what();
        }
        return;
    }
    auto ss = freeSetup(2, 20, "");
    ss->setPlanner(ompl_mcoa::makePlanner("DubinsRRTstar", ss->getSpaceInformation()));
    EXPECT_EQ(ss->solve(0.1), ob::PlannerStatus::ABORT);
    auto planner = std::dynamic_pointer_cast<CurvedSpacePlanner>(ss->getPlanner());
    EXPECT_EQ(planner->refusal(), "DubinsRRTstar: no turning radius: set turning_radius, or give the problem a "
                                  "PathObjective with a curvature term or a turn term with a leg");
    auto ss3 = freeSetup(3, 20, "curvature/radius=2/hard");
    ss3->setPlanner(ompl_mcoa::makePlanner("DubinsRRTstar", ss3->getSpaceInformation()));
    EXPECT_EQ(ss3->solve(0.1), ob::PlannerStatus::ABORT);
    EXPECT_EQ(std::dynamic_pointer_cast<CurvedSpacePlanner>(ss3->getPlanner())->refusal(),
              "DubinsRRTstar: plans for 2-D positions; this problem's have 3");
    // A turn over a leg stands for a radius: leg / limit.
    auto turn = freeSetup(2, 20, "turn/limit=45/leg=1/hard");
    turn->setPlanner(ompl_mcoa::makePlanner("DubinsRRTstar", turn->getSpaceInformation()));
    turn->setup();
    EXPECT_NEAR(std::dynamic_pointer_cast<CurvedSpacePlanner>(turn->getPlanner())->usedTurningRadius(),
                1.0 / (kPi / 4) * 1.02, 1e-12);
}

TEST(CurvedSpacePlanner, TheFactoryOffersDubinsFromOmpl17AndOwenFromOmpl16On)
{
    bool dubins = false, owen = false;
    for (const auto &p : ompl_mcoa::listPlanners())
    {
        dubins = dubins || p.name == "DubinsRRTstar";
        owen = owen || p.name == "OwenRRTstar" || p.name == "OwenBITstar";
    }
    EXPECT_EQ(dubins, ompl_mcoa::compat::kHasSafeDubinsStateSpace);
    EXPECT_EQ(owen, ompl_mcoa::compat::kHasOwenStateSpace);
    if (ompl_mcoa::compat::kHasSafeDubinsStateSpace)
    {
        EXPECT_EQ(ompl_mcoa::canonicalPlannerName("DUBINSRRTSTAR"), "DubinsRRTstar");
    }
}

TEST(CurvedSpacePlanner, OwenRRTstarMeetsTheRadiusAndTheClimbLimit)
{
    if (!ompl_mcoa::compat::kHasOwenStateSpace)
        GTEST_SKIP() << "OwenStateSpace needs OMPL 1.6 (this is " << ompl_mcoa::compat::omplVersion() << ")";
    ompl::RNG::setSeed(5);
    auto ss = freeSetup(3, 60, "curvature/radius=5/horizontal/hard+climb/limit=20/hard");
    ss->setPlanner(ompl_mcoa::makePlanner("OwenRRTstar", ss->getSpaceInformation()));
    const auto pdef = ss->getProblemDefinition();
    ASSERT_EQ(ss->solve(ob::plannerOrTerminationCondition(ob::exactSolnPlannerTerminationCondition(pdef),
                                                          ob::timedPlannerTerminationCondition(60.0))),
              ob::PlannerStatus::EXACT_SOLUTION);
    const auto *obj = dynamic_cast<const PathObjective *>(ss->getOptimizationObjective().get());
    const auto e = obj->evaluate(ss->getSolutionPath());
    EXPECT_TRUE(e.withinLimits) << e.values[0] << " " << e.values[1];
}

TEST(MetaheuristicPlanner, APathBreakingAHardLimitIsAnApproximateSolution)
{
    // Every path of this free square is within 0.5 of an obstacle by the given clearance, so a
    // band of 1 cannot be met: the planner's best path (valid, reaching the goal) is reported as
    // approximate, its difference how far it is from the limit. With a clearance of 10 the same
    // problem is solved exactly.
    for (const double clearance : {0.5, 10.0})
    {
        auto ss = freeSetup(2, 20, "");
        const auto si = ss->getSpaceInformation();
        ss->setOptimizationObjective(
            std::make_shared<PathObjective>(si, nullptr, parsePathTerms("clearance/band=1/hard"),
                                            [clearance](const ob::State *, double) { return clearance; }));
        auto planner = ompl_mcoa::makePlanner("MCOA", si);
        planner->params().setParam("max_evaluations", "300");
        ss->setPlanner(planner);
        const ob::PlannerStatus status = ss->solve(60.0);
        const auto pdef = ss->getProblemDefinition();
        ASSERT_TRUE(pdef->hasSolution()) << "clearance " << clearance;
        EXPECT_TRUE(ss->getSolutionPath().check());
        EXPECT_TRUE(pdef->getGoal()->isSatisfied(ss->getSolutionPath().getStates().back()));
        if (clearance < 1.0)
        {
            EXPECT_EQ(status, ob::PlannerStatus::APPROXIMATE_SOLUTION);
            EXPECT_TRUE(pdef->hasApproximateSolution());
            EXPECT_DOUBLE_EQ(pdef->getSolutionDifference(),
                             PathObjective::limitViolation(*ss->getOptimizationObjective(), ss->getSolutionPath()));
            EXPECT_GT(pdef->getSolutionDifference(), 0.0);
        }
        else
        {
            EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
            EXPECT_FALSE(pdef->hasApproximateSolution());
        }
    }
}
