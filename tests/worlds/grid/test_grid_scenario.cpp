/// Grid scenarios: built-ins, options, errors, the OMPL setup and describe(). The .scen runner is
/// tested with the programs (tests/programs/test_scen.cpp).

#include <gtest/gtest.h>

#include <cmath>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "ompl_mcoa/worlds/grid/GridScenario.h"
#include "support/Errors.h"

using namespace ompl_mcoa::worlds;
using namespace ompl_mcoa::worlds::grid;

using ompl_mcoa::test::errorOf;

namespace
{
    const std::string kData = OMPL_MCOA_TEST_DATA_DIR;
}  // namespace

TEST(GridScenario, BuiltinsHaveThePaperStartGoalAndOptimum)
{
    const std::pair<const char *, double> known[] = {{"grid20", 27.5990}, {"grid40", 55.8428}, {"grid60", 84.1675}};
    for (const auto &[name, optimum] : known)
    {
        ASSERT_TRUE(isGridSpec(name));
        const auto sc = makeGridScenario(name);
        EXPECT_EQ(sc->name(), name);
        EXPECT_EQ(sc->kind(), "grid");
        EXPECT_NEAR(sc->optimum(), optimum, 5e-5);
        const auto &g = std::dynamic_pointer_cast<GridScenario>(sc);
        ASSERT_TRUE(g);
        const int n = g->map().width();
        EXPECT_EQ(g->start(), (Point{0.5, n - 0.5}));
        EXPECT_EQ(g->goal(), (Point{n - 0.5, 0.5}));
        const auto j = sc->describe();
        EXPECT_EQ(j["rows"].size(), static_cast<std::size_t>(n));
        EXPECT_EQ(j["optimal_path"].front()[0].get<double>(), 0.5);
        EXPECT_EQ(j["optimal_path"].back()[1].get<double>(), 0.5);
        EXPECT_NEAR(j["optimum"].get<double>(), optimum, 5e-5);
    }
    EXPECT_FALSE(isGridSpec("uav"));
    EXPECT_THROW(makeGridScenario("grid30"), std::invalid_argument);
}

TEST(GridScenario, TheOptimumIsComputedOnDemandWithinItsLimit)
{
    // Default: no limit, the exact value, no note.
    EXPECT_NEAR(makeGridScenario("grid60")->optimum(), 84.1675, 5e-5);
    EXPECT_EQ(makeGridScenario("grid60")->optimumNote(), "");
    // Limit 0: not computed, NaN (unknown, not "no path"), the reason in the note.
    auto skip = std::dynamic_pointer_cast<GridScenario>(makeGridScenario("grid60"));
    skip->setOptimumTimeLimit(0.0);
    EXPECT_TRUE(std::isnan(skip->optimum()));
    EXPECT_TRUE(skip->optimalPath().stopped);
    EXPECT_NE(skip->optimumNote().find("not computed"), std::string::npos);
    EXPECT_TRUE(skip->describe()["optimum"].is_null());
    // A limit already past when the search starts: stopped, with the limit in the note; the
    // answer is kept (a later, larger limit does not recompute it).
    auto late = makeGridScenario("grid60");
    late->setOptimumTimeLimit(1e-9);
    EXPECT_TRUE(std::isnan(late->optimum()));
    EXPECT_NE(late->optimumNote().find("within its time limit of 1e-09 s (60 x 60 map"), std::string::npos)
        << late->optimumNote();
    late->setOptimumTimeLimit(100.0);
    EXPECT_TRUE(std::isnan(late->optimum()));
    // A generous limit: the exact value.
    auto ample = makeGridScenario("grid60");
    ample->setOptimumTimeLimit(100.0);
    EXPECT_NEAR(ample->optimum(), 84.1675, 5e-5);
    EXPECT_EQ(ample->optimumNote(), "");
}

TEST(GridScenario, StartGoalOptionsAndErrors)
{
    ScenarioOptions o;
    o.start = std::vector<double>{0, 0};
    o.goal = std::vector<double>{3, 2};
    const auto sc = std::dynamic_pointer_cast<GridScenario>(makeGridScenario(kData + "/small.map", o));
    EXPECT_EQ(sc->start(), (Point{0.5, 0.5}));
    EXPECT_EQ(sc->goal(), (Point{3.5, 2.5}));
    EXPECT_NEAR(sc->optimum(), std::sqrt(2.5) + std::sqrt(6.5), 1e-12);  // round corner (1,2) or (3,1)

    o.start = std::vector<double>{1, 1};  // '@' on line 6 of small.map
    std::string msg = errorOf([&] { makeGridScenario(kData + "/small.map", o); });
    EXPECT_NE(msg.find("small.map:6:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("start"), std::string::npos) << msg;
    EXPECT_NE(msg.find("blocked"), std::string::npos) << msg;

    o.start = std::vector<double>{0, 0};
    o.goal = std::vector<double>{4, 0};
    msg = errorOf([&] { makeGridScenario(kData + "/small.map", o); });
    EXPECT_NE(msg.find("small.map:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("goal"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outside"), std::string::npos) << msg;

    o.goal = std::vector<double>{1.5, 0};
    EXPECT_FALSE(errorOf([&] { makeGridScenario(kData + "/small.map", o); }).empty());
    msg = errorOf([&] { makeGridScenario(kData + "/bad-char.map"); });
    EXPECT_NE(msg.find("bad-char.map:6:"), std::string::npos) << msg;
}

TEST(GridScenario, SetupSeesTheExactModelAndAnOMPLPlannerSolvesIt)
{
    const auto sc = makeGridScenario("grid20");
    auto ss = sc->makeSetup();
    const auto si = ss->getSpaceInformation();
    ompl::base::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
    a[0] = 0.5;
    a[1] = 19.5;
    EXPECT_TRUE(si->isValid(a.get()));
    b[0] = 19.5;
    b[1] = 0.5;
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));  // the straight line is blocked on grid20
    EXPECT_EQ(sc->toWorld(a.get()), (std::vector<double>{0.5, 19.5}));

    ss->setup();  // OMPL must keep the exact validators (not install its discrete default)
    EXPECT_NE(dynamic_cast<const GridMotionValidator *>(si->getMotionValidator().get()), nullptr);
    EXPECT_NE(dynamic_cast<const GridStateValidityChecker *>(si->getStateValidityChecker().get()), nullptr);
    ss->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(si));
    ss->getPlanner()->params().setParam("range", "2.0");
    ompl::RNG::setSeed(1);
    ASSERT_TRUE(ss->solve(5.0));
    const auto &path = ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    EXPECT_GE(path.length(), sc->optimum() - 1e-9);  // nothing beats the exact optimum
}

TEST(GridScenario, MotionValidatorReportsTheLastValidState)
{
    const auto sc = makeGridScenario("grid20");
    auto ss = sc->makeSetup();
    const auto si = ss->getSpaceInformation();
    ompl::base::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace()), last(si->getStateSpace());
    // Up column 0 of grid20 from row 19 to row 14: rows 19..16 are free, row 15 is '@', so the
    // segment is valid up to y = 16 (the bottom edge of the blocked cell) and no further.
    a[0] = 0.5;
    a[1] = 19.5;
    b[0] = 0.5;
    b[1] = 14.5;
    std::pair<ompl::base::State *, double> lv{last.get(), -1.0};
    ASSERT_FALSE(si->checkMotion(a.get(), b.get(), lv));
    EXPECT_NEAR(lv.second, 0.7, 1e-9);  // y = 19.5 - 0.7 * 5 = 16
    EXPECT_TRUE(si->isValid(last.get()));
    EXPECT_NEAR(last[1], 16.0, 1e-8);
    EXPECT_TRUE(si->checkMotion(a.get(), last.get()));
}

TEST(GridScenario, StartOnTheBorder)
{
    // The optimum from a point on the map border next to a free cell.
    const GridValidity v(std::make_shared<GridMap>(GridMap::fromRows({"...", ".@.", "..."})));
    const auto p = anyAngleShortestPath(v, {0.5, 3.0}, {2.5, 0.0});
    ASSERT_TRUE(p.found());
    EXPECT_NEAR(p.length, std::hypot(0.5, 2.0) + std::hypot(1.5, 1.0), 1e-12);  // round corner (1,1)
    EXPECT_FALSE(anyAngleShortestPath(v, {0.0, 3.0}, {2.5, 0.0}).found());      // the map corner is not free
}
