/// MCOA with its default settings on the paper's three maps, 10 seeds each: every run must end
/// with a valid exact solution, and the mean ratio to the exact optimum must stay below a bound
/// measured with the planner as it is (docs/grid.md gives the numbers). The grid corner
/// refinement (PathRefiner.h) applied afterwards must keep the path valid and never lengthen it.

#include <gtest/gtest.h>

#include <ompl/util/Console.h>

#include "ompl_mcoa/planners/MCOA.h"
#include "ompl_mcoa/worlds/grid/GridScenario.h"
#include "ompl_mcoa/worlds/grid/PathRefiner.h"

using namespace ompl_mcoa::worlds::grid;

namespace
{
    struct Case
    {
        const char *name;
        double rawBound;      ///< bound on the mean raw ratio (measured, with margin)
        double refinedBound;  ///< bound on the mean ratio after refineThroughCorners
    };

    class GridMCOA : public ::testing::TestWithParam<Case>
    {
    };
}  // namespace

TEST_P(GridMCOA, DefaultSettingsFindValidPathsOnThePaperMaps)
{
    const Case c = GetParam();
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(2024);
    const auto sc = std::dynamic_pointer_cast<GridScenario>(makeGridScenario(c.name));
    double raw = 0.0, refined = 0.0;
    const int seeds = 10;
    for (int seed = 1; seed <= seeds; ++seed)
    {
        auto ss = sc->makeSetup();
        auto planner = std::make_shared<ompl_mcoa::MCOA>(ss->getSpaceInformation());
        planner->setSeed(static_cast<unsigned long>(seed));
        ss->setPlanner(planner);
        ss->solve(30.0);  // ends when the default iteration budget is spent
        ASSERT_TRUE(ss->haveExactSolutionPath()) << c.name << " seed " << seed;
        auto path = ss->getSolutionPath();
        ASSERT_TRUE(path.check()) << c.name << " seed " << seed;
        const double len = path.length();
        EXPECT_GE(len, sc->optimum() - 1e-9);
        raw += len / sc->optimum();
        refineThroughCorners(sc->validity(), path);
        EXPECT_TRUE(path.check()) << c.name << " seed " << seed;
        EXPECT_LE(path.length(), len + 1e-12);
        EXPECT_GE(path.length(), sc->optimum() - 1e-9);
        refined += path.length() / sc->optimum();
    }
    raw /= seeds;
    refined /= seeds;
    std::cout << c.name << ": mean ratio raw " << raw << ", refined " << refined << std::endl;
    EXPECT_LT(raw, c.rawBound) << c.name;
    EXPECT_LT(refined, c.refinedBound) << c.name;
}

INSTANTIATE_TEST_SUITE_P(PaperMaps, GridMCOA,
                         ::testing::Values(Case{"grid20", 1.15, 1.05}, Case{"grid40", 1.30, 1.20},
                                           Case{"grid60", 1.40, 1.25}),
                         [](const auto &info) { return std::string(info.param.name); });
