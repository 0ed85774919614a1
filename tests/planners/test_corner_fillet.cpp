// Corner fillets (CornerFillet.h): the arc's geometry with known answers, the curvature limit met
// after rounding on random polylines, the remedies where an arc cannot be drawn as it is (a leg
// too short, a corner touching an obstacle, a gap between two obstacles' corners), what it leaves
// alone, and the planner's parameter. About 1 s.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "TestWorlds.h"
#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/CornerFillet.h"
#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/planners/pipeline/Refinement.h"
#include "ompl_mcoa/planners/objectives/PathObjective.h"
#include "ompl_mcoa/planners/objectives/PathTerms.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_mcoa::FilletSpec;
using ompl_mcoa::objectives::PathObjective;
using Points = std::vector<std::vector<double>>;
using testworlds::pathOf;

namespace
{
    const testworlds::LogLevel quiet(ompl::msg::LOG_ERROR);
    const ob::PlannerTerminationCondition never([] { return false; });

    /// A plane of side 2 x size (centred) with boxes, checked exactly.
    ob::SpaceInformationPtr plane(const testworlds::Obstacles &o, double size = 20.0)
    {
        auto ss = testworlds::plane(o, {0.0, 0.0}, {1.0, 1.0});
        auto si = ss->getSpaceInformation();
        si->getStateSpace()->as<ob::RealVectorStateSpace>()->setBounds(-size, size);
        si->setup();
        return si;
    }

    std::shared_ptr<PathObjective> objective(const ob::SpaceInformationPtr &si, const std::string &spec)
    {
        return std::make_shared<PathObjective>(si, nullptr, ompl_mcoa::objectives::parsePathTerms(spec));
    }

    std::vector<double> at(const og::PathGeometric &p, std::size_t i)
    {
        std::vector<double> q;
        p.getSpaceInformation()->getStateSpace()->copyToReals(q, p.getState(i));
        return q;
    }

    double dist(const std::vector<double> &a, const std::vector<double> &b)
    {
        double s = 0.0;
        for (std::size_t k = 0; k < a.size(); ++k)
            s += (a[k] - b[k]) * (a[k] - b[k]);
        return std::sqrt(s);
    }

    /// The blocked cells ('@') of a map crop as unit boxes added to \p o, row y's cell x at
    /// (x0 + x, y0 + y).
    template <std::size_t N>
    void addCells(testworlds::Obstacles &o, const char *const (&rows)[N], double x0, double y0)
    {
        for (std::size_t y = 0; y < N; ++y)
            for (std::size_t x = 0; rows[y][x] != '\0'; ++x)
                if (rows[y][x] == '@')
                    o.boxes.push_back({x0 + x, y0 + y, x0 + x + 1.0, y0 + y + 1.0});
    }

    /// Rounds \p pts under \p spec and expects the result valid, within the limit, with its ends
    /// unchanged; returns it.
    og::PathGeometric roundedWithinLimits(const ob::SpaceInformationPtr &si, const Points &pts, const std::string &spec)
    {
        const auto obj = objective(si, spec);
        og::PathGeometric path = pathOf(si, pts);
        EXPECT_TRUE(path.check());
        EXPECT_FALSE(obj->evaluate(path).withinLimits);
        EXPECT_GT(ompl_mcoa::filletCorners(path, ompl_mcoa::filletSpec(*obj), never), 0u);
        EXPECT_TRUE(path.check());
        EXPECT_TRUE(obj->evaluate(path).withinLimits);
        EXPECT_EQ(at(path, 0), pts.front());
        EXPECT_EQ(at(path, path.getStateCount() - 1), pts.back());
        return path;
    }
}  // namespace

TEST(CornerFillet, TheSpecComesFromTheObjectivesCurvatureTerms)
{
    auto si = plane({});
    const auto spec = [&](const std::string &s) { return ompl_mcoa::filletSpec(*objective(si, s)); };
    EXPECT_DOUBLE_EQ(spec("curvature/radius=2/hard").radius, 2.0 * ompl_mcoa::kFilletMargin);
    EXPECT_DOUBLE_EQ(spec("curvature/radius=2/hard").chord, 0.5);  // the window, radius / 4
    EXPECT_DOUBLE_EQ(spec("curvature/radius=2/window=0.2/weight=1").chord, 0.2);
    EXPECT_DOUBLE_EQ(spec("turn/limit=30/weight=1+curvature/radius=3/hard").radius, 3.0 * ompl_mcoa::kFilletMargin);
    // A horizontal curvature: arcs in the x-y plane (the first two coordinates).
    const auto space3 = testworlds::plane({}, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0})->getSpaceInformation();
    const auto horizontal = ompl_mcoa::filletSpec(*objective(space3, "curvature/radius=2/horizontal/hard"));
    EXPECT_TRUE(horizontal.active());
    EXPECT_EQ(horizontal.plane, 2u);
    EXPECT_EQ(ompl_mcoa::filletSpec(*objective(space3, "curvature/radius=2/hard")).plane, 0u);
    // Nothing to round: a turn limit, an objective that is not a PathObjective.
    EXPECT_FALSE(spec("turn/limit=45/leg=1/hard").active());
    EXPECT_FALSE(ompl_mcoa::filletSpec(ob::PathLengthOptimizationObjective(si)).active());
}

TEST(CornerFillet, TheArcIsTangentToBothLegsAtTheRadius)
{
    const FilletSpec spec{2.0, 0.1};
    const auto arc = ompl_mcoa::cornerArc({0, 0}, {10, 0}, {10, 10}, 100.0, spec);
    ASSERT_EQ(arc.size(), 33u);  // a quarter circle of radius 2, pieces of at most 0.1
    EXPECT_NEAR(dist(arc.front(), {8, 0}), 0.0, 1e-12);
    EXPECT_NEAR(dist(arc.back(), {10, 2}), 0.0, 1e-12);
    for (std::size_t i = 0; i < arc.size(); ++i)
    {
        EXPECT_NEAR(dist(arc[i], {8, 2}), 2.0, 1e-12);
        if (i > 0)
        {
            EXPECT_LE(dist(arc[i - 1], arc[i]), 0.1);
        }
    }
    EXPECT_NEAR(ompl_mcoa::arcDepth({0, 0}, {10, 0}, {10, 10}, 100.0, spec), 2.0 * (std::sqrt(2.0) - 1.0), 1e-12);
    // Less room on the legs: a smaller arc, tangent where the room ends.
    const auto tight = ompl_mcoa::cornerArc({0, 0}, {10, 0}, {10, 10}, 1.0, spec);
    EXPECT_NEAR(dist(tight.front(), {9, 0}), 0.0, 1e-12);
    EXPECT_NEAR(dist(tight[tight.size() / 2], {9, 1}), 1.0, 1e-12);
    // In 3-D, in the plane of the legs.
    const auto up = ompl_mcoa::cornerArc({0, 0, 5}, {10, 0, 5}, {10, 0, 15}, 100.0, spec);
    for (const auto &q : up)
    {
        EXPECT_NEAR(q[1], 0.0, 1e-12);
        EXPECT_NEAR(dist(q, {8, 0, 7}), 2.0, 1e-12);
    }
    // No arc: straight on, back on itself, a leg of no length, no room.
    EXPECT_TRUE(ompl_mcoa::cornerArc({0, 0}, {1, 0}, {2, 0}, 100.0, spec).empty());
    EXPECT_TRUE(ompl_mcoa::cornerArc({0, 0}, {1, 0}, {0, 0}, 100.0, spec).empty());
    EXPECT_TRUE(ompl_mcoa::cornerArc({1, 0}, {1, 0}, {2, 5}, 100.0, spec).empty());
    EXPECT_TRUE(ompl_mcoa::cornerArc({0, 0}, {10, 0}, {10, 10}, 0.0, spec).empty());
}

TEST(CornerFillet, AHorizontalArcLiesInTheXyPlaneWithTheAltitudeAlongTheLegs)
{
    // A right-angle corner that climbs 0.1 per unit on its first leg and 0.2 on its second.
    const FilletSpec spec{2.0, 0.1, 2};
    const auto arc = ompl_mcoa::cornerArc({0, 0, 0}, {10, 0, 1}, {10, 10, 3}, 100.0, spec);
    ASSERT_EQ(arc.size(), 33u);                               // the x-y plane's quarter circle of radius 2, as in 2-D
    EXPECT_NEAR(dist(arc.front(), {8, 0, 0.8}), 0.0, 1e-12);  // on the first leg, 2 before the corner
    EXPECT_NEAR(dist(arc.back(), {10, 2, 1.4}), 0.0, 1e-12);  // on the second, 2 after it
    for (std::size_t i = 0; i < arc.size(); ++i)
    {
        EXPECT_NEAR(dist({arc[i][0], arc[i][1]}, {8, 2}), 2.0, 1e-12);
        EXPECT_NEAR(arc[i][2], 0.8 + 0.6 * static_cast<double>(i) / 32.0, 1e-12);  // linear along the arc
    }
    // The corner's depth is the x-y plane's, whatever the climb.
    EXPECT_NEAR(ompl_mcoa::arcDepth({0, 0, 0}, {10, 0, 1}, {10, 10, 3}, 100.0, spec), 2.0 * (std::sqrt(2.0) - 1.0),
                1e-12);
    // A corner only in altitude turns nothing in the x-y plane: no arc.
    EXPECT_TRUE(ompl_mcoa::cornerArc({0, 0, 5}, {10, 0, 5}, {20, 0, 15}, 100.0, spec).empty());
}

TEST(CornerFillet, ClimbingPolylinesMeetAHorizontalCurvatureLimitOnceRounded)
{
    // Random 3-D polylines (legs of 10 to 30 in x-y, turns below 150 degrees, climbs within 0.5
    // per unit): after rounding the x-y plane's curvature is within the limit, the ends are
    // kept, and the path still climbs all the way (the altitude follows the legs).
    auto ss = testworlds::plane({}, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
    auto si = ss->getSpaceInformation();
    si->getStateSpace()->as<ob::RealVectorStateSpace>()->setBounds(-300.0, 300.0);
    si->setup();
    std::mt19937 rng(26);
    std::uniform_real_distribution<double> leg(10.0, 30.0), turn(-150.0, 150.0), climb(0.0, 0.5);
    for (int trial = 0; trial < 50; ++trial)
    {
        Points pts{{0.0, 0.0, 0.0}};
        double heading = 0.0;
        for (int k = 0; k < 6; ++k)
        {
            const double l = leg(rng);
            pts.push_back({pts.back()[0] + l * std::cos(heading), pts.back()[1] + l * std::sin(heading),
                           pts.back()[2] + l * climb(rng)});
            heading += turn(rng) * M_PI / 180.0;
        }
        const auto rounded = roundedWithinLimits(si, pts, "curvature/radius=1/horizontal/hard");
        for (std::size_t i = 1; i < rounded.getStateCount(); ++i)
        {
            EXPECT_GE(at(rounded, i)[2], at(rounded, i - 1)[2]);  // every leg climbs, so does the path
        }
    }
}

TEST(CornerFillet, RandomPolylinesMeetTheCurvatureLimitOnceRounded)
{
    // Legs of at least 10 and turns below 150 degrees: every corner's arc of radius 1.05 fits
    // (a tangent length of at most 1.05 tan(75 degrees) = 3.9 on each side).
    auto si = plane({}, 200.0);
    std::mt19937 rng(25);
    std::uniform_real_distribution<double> leg(10.0, 30.0), turn(-150.0, 150.0);
    for (int trial = 0; trial < 50; ++trial)
    {
        Points pts{{0.0, 0.0}};
        double heading = 0.0;
        for (int k = 0; k < 6; ++k)
        {
            const double l = leg(rng);
            pts.push_back({pts.back()[0] + l * std::cos(heading), pts.back()[1] + l * std::sin(heading)});
            heading += turn(rng) * M_PI / 180.0;
        }
        const auto before = pathOf(si, pts);
        const auto after = roundedWithinLimits(si, pts, "curvature/radius=1/hard");
        EXPECT_LT(after.length(), before.length());  // an arc is shorter than the corner it cuts
    }
}

TEST(CornerFillet, CornersOnAShortLegMergeWhereTheirOuterLegsMeet)
{
    // Two 45 degree corners 0.3 apart: together they ask 2 x 2.1 tan(22.5) = 1.74 of the leg.
    const double c = 0.3 / std::sqrt(2.0);
    const Points pts{{0, 0}, {10, 0}, {10 + c, c}, {10 + c, 10}};
    auto si = plane({});
    const auto rounded = roundedWithinLimits(si, pts, "curvature/radius=2/hard");
    EXPECT_NEAR(at(rounded, 1)[0], 10 + c - 2.1, 1e-9);  // the merged corner's tangent point
    // With the meeting point inside an obstacle they stay apart on smaller arcs: the violation
    // shrinks, and the path stays valid.
    auto blocked = plane({{}, {{10.1, -1.0, 11.0, 0.05}}});
    const auto obj = objective(blocked, "curvature/radius=2/hard/weight=1");
    og::PathGeometric path = pathOf(blocked, pts);
    ASSERT_TRUE(path.check());
    const double violation = obj->evaluate(path).values[0];
    EXPECT_GT(ompl_mcoa::filletCorners(path, ompl_mcoa::filletSpec(*obj), never), 0u);
    EXPECT_TRUE(path.check());
    EXPECT_LT(obj->evaluate(path).values[0], violation);
}

TEST(CornerFillet, ACornerTouchingAnObstaclesCornerMovesOut)
{
    // The taut path around the box's corner (10, 0): its arc would cut into the box.
    const testworlds::Obstacles box{{}, {{0.0, 0.0, 10.0, 10.0}}};
    auto si = plane(box);
    const Points pts{{-10, -2}, {10, 0}, {12, 10}};
    const auto arc = ompl_mcoa::cornerArc(pts[0], pts[1], pts[2], 100.0,
                                          ompl_mcoa::filletSpec(*objective(si, "curvature/radius=1/hard")));
    EXPECT_FALSE(box.segmentFree(arc[arc.size() / 2][0], arc[arc.size() / 2][1], arc.back()[0], arc.back()[1]) &&
                 box.segmentFree(arc.front()[0], arc.front()[1], arc[arc.size() / 2][0], arc[arc.size() / 2][1]));
    roundedWithinLimits(si, pts, "curvature/radius=1/hard");
}

TEST(CornerFillet, AGapBetweenTwoObstaclesCornersIsCrossedStraight)
{
    // Two boxes touching at (0, 0); the path turns 57 degrees there. No arc fits at the gap and
    // moving the corner out runs into the lower box: the path crosses the gap straight and turns
    // before and after it.
    const testworlds::Obstacles pinch{{}, {{-10.0, 0.0, 0.0, 10.0}, {0.0, -10.0, 10.0, 0.0}}};
    auto si = plane(pinch);
    const auto rounded = roundedWithinLimits(si, {{-10, -3}, {0, 0}, {3, 10}}, "curvature/radius=1/hard");
    bool throughGap = false;
    for (std::size_t i = 0; i < rounded.getStateCount(); ++i)
        throughGap = throughGap || dist(at(rounded, i), {0, 0}) < 1e-12;
    EXPECT_TRUE(throughGap);
}

TEST(CornerFillet, LeavesAloneWhatItCannotOrNeedNotRound)
{
    auto si = plane({});
    const auto spec = ompl_mcoa::filletSpec(*objective(si, "curvature/radius=1/hard"));
    const Points pts{{0, 0}, {10, 0}, {10, 10}};
    og::PathGeometric path = pathOf(si, pts);
    EXPECT_EQ(ompl_mcoa::filletCorners(path, FilletSpec{}, never), 0u);  // no radius
    const ob::PlannerTerminationCondition now([] { return true; });
    EXPECT_EQ(ompl_mcoa::filletCorners(path, spec, now), 0u);  // out of time
    og::PathGeometric line = pathOf(si, {{0, 0}, {10, 0}});
    EXPECT_EQ(ompl_mcoa::filletCorners(line, spec, never), 0u);  // no corner
    EXPECT_EQ(path.getStateCount(), 3u);
    EXPECT_EQ(at(path, 1), pts[1]);
    // SE(2): a straight motion there is not a segment of positions and headings.
    const auto sse = testworlds::freeSe2(20);
    og::PathGeometric turned = pathOf(sse, {{0, 0, 0}, {10, 0, 0}, {10, 10, 1.5}});
    EXPECT_EQ(ompl_mcoa::filletCorners(turned, spec, never), 0u);
}

namespace
{
    using Params = std::vector<std::pair<const char *, const char *>>;

    /// MCOA (seed 3) over a tall box between start and goal with a curvature limit, \p params
    /// as its planner parameters, set up to solve.
    std::pair<og::SimpleSetupPtr, ob::PlannerPtr> boxProblem(const Params &params)
    {
        const testworlds::Obstacles box{{}, {{3.0, 2.0, 7.0, 8.0}}};
        testworlds::reseed(3);
        auto ss = testworlds::plane(box, {1.0, 5.0}, {9.0, 5.0});
        ss->setOptimizationObjective(objective(ss->getSpaceInformation(), "curvature/radius=1/hard"));
        auto planner = ompl_mcoa::makePlanner("MCOA", ss->getSpaceInformation());
        EXPECT_TRUE(planner->params().setParam("seed", "3"));
        for (const auto &[k, v] : params)
            EXPECT_TRUE(planner->params().setParam(k, v)) << k;
        ss->setPlanner(planner);
        return {ss, planner};
    }

    /// boxProblem() from the straight line (deterministic for the seed), \p budget as more
    /// parameters. Returns whether its path meets the limit, and its evaluations.
    std::pair<bool, std::size_t> overTheBox(const Params &budget)
    {
        Params params{{"warm_start", "line"}};
        params.insert(params.end(), budget.begin(), budget.end());
        const auto [ss, planner] = boxProblem(params);
        EXPECT_TRUE(ss->solve(60.0));
        EXPECT_TRUE(ss->getSolutionPath().check());
        const auto *obj = dynamic_cast<const PathObjective *>(ss->getOptimizationObjective().get());
        return {obj->evaluate(ss->getSolutionPath()).withinLimits,
                std::stoul(planner->getPlannerProgressProperties().at("evaluations INTEGER")())};
    }
}  // namespace

TEST(CornerFillet, TheWaypointPlannerMeetsATurningRadiusThroughTheRounding)
{
    // 8 waypoints over the box: such a polyline turns about 220 degrees in corners of at most 14
    // degrees each (the window of radius / 4), so it cannot meet the limit, nor does its B-spline
    // smoothing here; the rounded path does. One schedule.
    EXPECT_TRUE(overTheBox({{"fillet", "1"}, {"iterations", "40"}, {"schedules", "1"}}).first);
    EXPECT_FALSE(overTheBox({{"fillet", "0"}, {"iterations", "40"}, {"schedules", "1"}}).first);
}

TEST(CornerFillet, AnEvaluationBudgetKeepsTheRoundingsEvaluations)
{
    // The search stops short of the budget by the rounding's reserve; the budget holds.
    const auto [within, evaluations] = overTheBox({{"max_evaluations", "3000"}});
    EXPECT_TRUE(within);
    EXPECT_LE(evaluations, 3000u);
}

TEST(CornerFillet, AFoundPathIsRoundedBeforeItIsReported)
{
    // MCOA with its first-path planners (the straight line crosses the box): their path goes
    // round the box with sharp corners. It is rounded before it becomes the best path, so the
    // first solution the planner reports already meets the limit; with fillet=0 it does not
    // (so the world needs the rounding).
    const auto firstReported = [](const char *fillet)
    {
        const auto [ss, planner] = boxProblem({{"fillet", fillet}, {"max_evaluations", "2000"}});
        std::vector<double> costs;
        ss->getProblemDefinition()->setIntermediateSolutionCallback(
            [&costs](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost &c)
            { costs.push_back(c.value()); });
        EXPECT_TRUE(ss->solve(60.0));
        EXPECT_FALSE(costs.empty());
        return costs.empty() ? PathObjective::kHardLimitCost : costs.front();
    };
    EXPECT_TRUE(PathObjective::withinLimits(ob::Cost(firstReported("1"))));
    EXPECT_FALSE(PathObjective::withinLimits(ob::Cost(firstReported("0"))));
}

TEST(CornerFillet, TheRefinementJudgesABendThatBreaksARadiusRounded)
{
    // A bend over a disc whose 56-degree corners break a hard radius; a clearance band charges
    // what comes near the disc. The local refinement's slides and taut cuts hug the disc in many
    // small corners, which meet the radius at a high clearance cost; the bend breaks the radius
    // only until it is rounded. Judged as found paths are offered (rounded), the refinement
    // keeps the bend: the refined path, rounded, is no costlier than the bend rounded, also when
    // the bend comes uncosted. Judged by their own costs, the path within the limit won at 104
    // against 11.
    const testworlds::Obstacles disc{{{5.0, 5.0, 2.0}}, {}};
    auto ss = testworlds::plane(disc, {1.0, 5.0}, {9.0, 5.0});
    auto si = ss->getSpaceInformation();
    si->setup();
    const auto opt = objective(si, "curvature/radius=1/hard+clearance/band=1/weight=20");
    auto pso = ompl_mcoa::optim::createAlgorithm("PSO");
    ompl_mcoa::WaypointSearch search(*pso, {}, ompl_mcoa::Frame::Line);
    const og::PathGeometric bend = pathOf(si, {{1, 5}, {3, 8}, {7, 8}, {9, 5}});
    search.setProblem(std::make_unique<ompl_mcoa::WaypointProblem>(si, opt, bend.getState(0), bend.getState(3), 2));
    // refined: through the local refinement first, with the bend's cost or, uncosted, as a
    // planner's path comes (an infinite cost: any valid refinement may replace it).
    enum How
    {
        AsIs,
        Refined,
        Uncosted
    };
    const auto rounded = [&](const ompl_mcoa::Refinement &r, og::PathGeometric p, How how)
    {
        ob::Cost c = search.problem().pathCost(p);
        EXPECT_FALSE(PathObjective::withinLimits(c));
        if (how == Uncosted)
            c = opt->infiniteCost();
        if (how != AsIs)
            r.refine(search, opt, p, c, never, true);
        r.roundToLimits(search, opt, p, c, never);
        EXPECT_TRUE(p.check());
        return c.value();
    };
    ompl_mcoa::Refinement refinement, slack;
    slack.settings().tauten = false;
    const double asIs = rounded(refinement, bend, AsIs);
    EXPECT_TRUE(PathObjective::withinLimits(ob::Cost(asIs)));
    EXPECT_LE(rounded(refinement, bend, Refined), asIs);
    EXPECT_LE(rounded(refinement, bend, Uncosted), asIs);
    EXPECT_LE(rounded(refinement, bend, Refined), rounded(slack, bend, Refined));
}

TEST(CornerFillet, AKinkOnAShortLegBecomesOneCorner)
{
    // Two corners 0.03 apart that turn opposite ways (a kink a search's small moves leave): no
    // meeting point of the outer legs exists, so one of them is dropped and one arc turns.
    const auto freeRounded =
        roundedWithinLimits(plane({}), {{-10, 2}, {0, 0}, {0.03, -0.0024}, {5, -5}}, "curvature/radius=1/hard");
    EXPECT_GT(freeRounded.getStateCount(), 4u);
    // The same at the entrance of a one-cell passage between two blocks' corners (a crop of
    // fresh map 10 of issue 25's study, map seed 33001, cells shifted by (-30, -2); the goal's
    // row ends at the map's edge): MCOA's path there met the radius only once the kink went.
    const char *rows[] = {"@....@@@@.....", ".....@@@@.@@..", "@@@.......@@@@", "..........@@@@",
                          "@@@..@@...@@@@", "@@@..@@...@@@@", "@@@..@@...@@@@", "@@@..@@......."};
    testworlds::Obstacles cells{{}, {{8.0, -20.0, 20.0, 20.0}, {-20.0, -20.0, 20.0, -2.0}}};
    addCells(cells, rows, -6.0, -2.0);
    roundedWithinLimits(plane(cells), {{-3, 6}, {-1, 2}, {3, 0}, {3.0305, -0.0024}, {3.9968, -1.0011}, {7.5, -1.5}},
                        "curvature/radius=1/hard");
}

TEST(CornerFillet, ANearlyStraightCornerOfATautPathStaysSharp)
{
    // A path taut through two blocks' corners, (25, 41) and (29, 39), to the last bits, as an
    // optimizer leaves it (fresh map 1 of map seed 36001, the cells of rows 34..46 and columns
    // 17..38). Its corner at (29.00015, 38.99992) turns by 0.002 degrees, which meets any limit;
    // an arc there moved the path off the line through the corners and made it invalid, so the
    // whole rounding was refused and the path kept its sharp corners elsewhere too.
    const char *rows[] = {"...................@.@", "@@@@...............@..", "@@@@...............@..",
                          "@.......@@@@..........", "@.......@@@@..@@@.....", "@.............@@@.....",
                          "......................", "........@.@...........", "..........@...........",
                          "..........@...........", "..........@...........", "......................"};
    testworlds::Obstacles cells;
    addCells(cells, rows, 17.0, 34.0);
    auto si = plane(cells, 60.0);
    roundedWithinLimits(si,
                        {{13.000000001446262, 46.999999999518934},
                         {19.00000000073665, 43.9999999997527},
                         {25.00000000002704, 40.99999999998648},
                         {25.00000000013006, 40.99999999993498},
                         {29.000150408096687, 38.99992479595166},
                         {30.999999998477506, 38.000000000253415},
                         {37.00000000015255, 36.99999999997497}},
                        "curvature/radius=1/hard");
}

TEST(CornerFillet, TwoCornersThatBothNeedRoomShareTheirLeg)
{
    // Corners at (21, 79) and (23, 78), each at a block's corner, 2.2 apart (a crop of fresh map
    // 3 of map seed 37001: rows 70..86, columns 14..31). Served first, the corner at (21, 79)
    // takes the shared leg up to 0.24 before the second one, which leaves that one no room for
    // its own detour; served from the other end, both fit.
    const char *rows[] = {"....@@............", "....@@............", "..................", "..................",
                          ".....@@@@....@....", ".....@@@@....@....", ".....@@@@....@....", ".....@@@@....@....",
                          "@...........@@....", "@......@@.........", "@@@....@@@........", "@@@......@........",
                          "@@@......@........", "@@@....@@@@.......", ".......@@@@.......", ".......@@@@.......",
                          ".......@@@@......."};
    testworlds::Obstacles cells;
    addCells(cells, rows, 14.0, 70.0);
    roundedWithinLimits(plane(cells, 100.0), {{17, 84}, {21, 79}, {23, 78}, {27, 74}, {30.5, 71}},
                        "curvature/radius=1/hard");
}

namespace
{
    /// Every motion valid but those that pass over the gap [0, 1e-10] in x without stopping at
    /// both its ends: a world whose motions are decided by their last bits (a line through an
    /// obstacle's corner).
    class KnifeEdge : public ob::MotionValidator
    {
    public:
        using ob::MotionValidator::MotionValidator;
        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            const double x1 = s1->as<ob::RealVectorStateSpace::StateType>()->values[0];
            const double x2 = s2->as<ob::RealVectorStateSpace::StateType>()->values[0];
            const double lo = std::min(x1, x2), hi = std::max(x1, x2);
            return !((lo < 0.0 && hi >= kGap) || (lo <= 0.0 && hi > kGap));
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2, std::pair<ob::State *, double> &) const override
        {
            return checkMotion(s1, s2);
        }
        static constexpr double kGap = 1e-10;
    };
}  // namespace

TEST(CornerFillet, AWaypointRepeatIsKeptWhereDroppingItBreaksAMotion)
{
    // Waypoints 1e-10 apart (where a search's waypoints met) on a straight run, then a corner to
    // round; in this world a motion past either of them is invalid, so the rounding must keep
    // both rather than report a motion it did not check.
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-20.0, 20.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setMotionValidator(std::make_shared<KnifeEdge>(si));
    si->setup();
    const Points pts{{-10, 0}, {0, 0}, {KnifeEdge::kGap, 0}, {5, 0}, {10, 0}, {10, 10}};
    const auto rounded = roundedWithinLimits(si, pts, "curvature/radius=1/hard");
    int kept = 0;
    for (std::size_t i = 0; i < rounded.getStateCount(); ++i)
        kept += at(rounded, i) == pts[1] || at(rounded, i) == pts[2] ? 1 : 0;
    EXPECT_EQ(kept, 2);
}
