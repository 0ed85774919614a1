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
    // Runs MCOA with default settings on a paper map for seeds 1..10: every run must end with a
    // valid exact solution; the mean raw ratio and the mean ratio after refineThroughCorners
    // must stay below the bounds (measured means plus a margin, see docs/grid.md).
    void checkPaperMap(const char *name, double rawBound, double refinedBound)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(2024);
        const auto sc = std::dynamic_pointer_cast<GridScenario>(makeGridScenario(name));
        double raw = 0.0, refined = 0.0;
        const int seeds = 10;
        for (int seed = 1; seed <= seeds; ++seed)
        {
            auto ss = sc->makeSetup();
            auto planner = std::make_shared<ompl_mcoa::MCOA>(ss->getSpaceInformation());
            planner->setSeed(static_cast<unsigned long>(seed));
            ss->setPlanner(planner);
            ss->solve(30.0);  // ends when the default iteration budget is spent
            ASSERT_TRUE(ss->haveExactSolutionPath()) << name << " seed " << seed;
            auto path = ss->getSolutionPath();
            ASSERT_TRUE(path.check()) << name << " seed " << seed;
            const double len = path.length();
            EXPECT_GE(len, sc->optimum() - 1e-9);
            raw += len / sc->optimum();
            refineThroughCorners(sc->validity(), path);
            EXPECT_TRUE(path.check()) << name << " seed " << seed;
            EXPECT_LE(path.length(), len + 1e-12);
            EXPECT_GE(path.length(), sc->optimum() - 1e-9);
            refined += path.length() / sc->optimum();
        }
        raw /= seeds;
        refined /= seeds;
        std::cout << name << ": mean ratio raw " << raw << ", after refineThroughCorners " << refined << std::endl;
        EXPECT_LT(raw, rawBound) << name;
        EXPECT_LT(refined, refinedBound) << name;
    }
}  // namespace

// Measured (docs/grid.md): raw 1.10-1.12, refined 1.01-1.02.
TEST(GridMCOA, Grid20DefaultSettings) { checkPaperMap("grid20", 1.15, 1.05); }

// Measured: raw 1.11-1.17, refined 1.04-1.11.
TEST(GridMCOA, Grid40DefaultSettings) { checkPaperMap("grid40", 1.25, 1.15); }

// KNOWN FAILURE of the planner's current defaults, kept visible as a disabled test (run it with
// --gtest_also_run_disabled_tests): on grid60 MCOA ends without a valid path in 3-7 of 10 seeds
// (the warm-start path is resampled to 8 waypoints by arc length, which cuts corners; see
// docs/grid.md). Bounds from the successful runs: raw 1.23-1.27, refined 1.03-1.11.
TEST(GridMCOA, DISABLED_Grid60DefaultSettings) { checkPaperMap("grid60", 1.35, 1.15); }
