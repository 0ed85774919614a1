/// Path refinement: generic tautening (MotionValidator only) and the grid corner refinement.

#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl_mcoa/worlds/grid/GridScenario.h"
#include "ompl_mcoa/worlds/grid/PathRefiner.h"

using namespace ompl_mcoa::worlds::grid;
namespace og = ompl::geometric;

namespace
{
    og::PathGeometric toPath(const ompl::base::SpaceInformationPtr &si, const std::vector<Point> &pts)
    {
        og::PathGeometric p(si);
        ompl::base::ScopedState<> s(si->getStateSpace());
        for (const auto &q : pts)
        {
            s[0] = q[0];
            s[1] = q[1];
            p.append(s.get());
        }
        return p;
    }

    // A valid but wasteful path on grid20: the 8-connected path between the cell centres,
    // which is in the optimum's neighbourhood but zig-zags.
    std::vector<Point> octilePath(const GridScenario &sc)
    {
        const int n = sc.map().width();
        return octileShortestPath(sc.map(), 0, n - 1, n - 1, 0).points;
    }
}  // namespace

TEST(GridRefiner, TautenIsGenericValidAndNeverLonger)
{
    for (const char *name : {"grid20", "grid40", "grid60"})
    {
        const auto sc = std::dynamic_pointer_cast<GridScenario>(makeGridScenario(name));
        auto ss = sc->makeSetup();
        ss->setup();
        const auto si = ss->getSpaceInformation();
        auto path = toPath(si, octilePath(*sc));
        ASSERT_TRUE(path.check());
        const double before = path.length();
        EXPECT_TRUE(tautenPath(si, path));
        EXPECT_TRUE(path.check()) << name;
        EXPECT_LT(path.length(), before) << name;
        EXPECT_GE(path.length(), sc->optimum() - 1e-9) << name;
        // Within a few per mille of the route's taut length; the octile route is near-optimal here.
        EXPECT_LT(path.length() / sc->optimum(), 1.02) << name;
    }
}

TEST(GridRefiner, TautenRefusesAnInvalidPath)
{
    const auto sc = makeGridScenario("grid20");
    auto ss = sc->makeSetup();
    ss->setup();
    auto path = toPath(ss->getSpaceInformation(), {{0.5, 19.5}, {19.5, 0.5}});
    EXPECT_FALSE(tautenPath(ss->getSpaceInformation(), path));
    EXPECT_EQ(path.getStateCount(), 2u);
}

TEST(GridRefiner, CornersMakeTheOctileRouteExactlyOptimal)
{
    for (const char *name : {"grid20", "grid40", "grid60"})
    {
        const auto sc = std::dynamic_pointer_cast<GridScenario>(makeGridScenario(name));
        const auto r = refineThroughCorners(sc->validity(), octilePath(*sc));
        ASSERT_TRUE(r.found());
        for (std::size_t i = 1; i < r.points.size(); ++i)
            EXPECT_TRUE(
                sc->validity().segmentValid(r.points[i - 1][0], r.points[i - 1][1], r.points[i][0], r.points[i][1]));
        EXPECT_NEAR(r.length, sc->optimum(), 1e-9) << name;
    }
}

TEST(GridRefiner, CorridorKeepsItLocal)
{
    // A wall with two gaps; the path through the far gap is refined within its own route when the
    // corridor is narrow, and may switch to the near gap only when the corridor reaches it.
    const std::vector<std::string> rows = {
        "..........", "..........", "@.@@@@@@.@", "..........", "..........",
    };
    const GridValidity v(std::make_shared<GridMap>(GridMap::fromRows(rows)));
    const std::vector<Point> far = {{0.5, 4.5}, {8.5, 3.5}, {8.5, 1.5}, {0.5, 0.5}};
    const auto narrow = refineThroughCorners(v, far, 1.0);
    const auto wide = refineThroughCorners(v, far, 10.0);
    const auto best = anyAngleShortestPath(v, {0.5, 4.5}, {0.5, 0.5});
    ASSERT_TRUE(narrow.found());
    EXPECT_LT(narrow.length, polylineLength(far));
    EXPECT_GT(narrow.length, best.length + 1.0);  // still through the far gap
    EXPECT_NEAR(wide.length, best.length, 1e-9);  // the whole map: the exact optimum
    // An invalid input is refused.
    EXPECT_FALSE(refineThroughCorners(v, {{0.5, 4.5}, {0.5, 0.5}}).found());
}

TEST(GridRefiner, AStopPredicateKeepsTheBestFinishedPass)
{
    const auto sc = std::dynamic_pointer_cast<GridScenario>(makeGridScenario("grid60"));
    const auto input = octilePath(*sc);
    // Stopped before the first pass finished: the input itself, valid and unchanged.
    const auto stopped = refineThroughCorners(sc->validity(), input, 2.0, 4, [] { return true; });
    ASSERT_TRUE(stopped.found());
    EXPECT_EQ(stopped.points, input);
    // The OMPL overload through the scenario's refiner, with a true termination condition: the
    // path is left as it was.
    auto ss = sc->makeSetup();
    ss->setup();
    auto path = toPath(ss->getSpaceInformation(), input);
    EXPECT_FALSE(sc->pathRefiner()(path, ompl::base::plannerAlwaysTerminatingCondition()));
    EXPECT_EQ(path.getStateCount(), input.size());
    EXPECT_TRUE(sc->pathRefiner()(path, ompl::base::plannerNonTerminatingCondition()));
    EXPECT_NEAR(path.length(), sc->optimum(), 1e-9);
}
