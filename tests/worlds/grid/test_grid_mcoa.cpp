/// MCOA with its default settings on the paper's three maps and on unseen random maps: every
/// run must end with a valid exact solution, and the mean ratio to the exact optimum must meet
/// the target (<= 1.01 on the paper's maps, <= 1.05 on unseen ones) with the grid's path refiner
/// installed as mcoa_plan installs it, and stay below a measured bound without it.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Console.h>

#include "ompl_mcoa/planners/MCOA.h"
#include "ompl_mcoa/planners/SegmentSampler.h"
#include "ompl_mcoa/planners/WaypointProblem.h"
#include "ompl_mcoa/worlds/grid/GridScenario.h"
#include "ompl_mcoa/worlds/grid/PathRefiner.h"
#include "support/SamplerFitness.h"

using namespace ompl_mcoa::worlds::grid;

namespace
{
    /// Mean ratio to the exact optimum of MCOA with default settings on a map, seeds 1..seeds;
    /// with the world's path refiner installed (as mcoa_plan does) or without it. Every run must
    /// end with a valid exact solution no shorter than the optimum.
    double meanRatio(const GridScenario &sc, const std::string &name, int seeds, bool withRefiner)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(2024);
        double sum = 0.0;
        for (int seed = 1; seed <= seeds; ++seed)
        {
            auto ss = sc.makeSetup();
            auto planner = std::make_shared<ompl_mcoa::MCOA>(ss->getSpaceInformation());
            planner->setSeed(static_cast<unsigned long>(seed));
            planner->set("schedules", "1");  // one schedule of the default iterations: no clock
            if (withRefiner)
                planner->setPathRefiner(sc.pathRefiner());
            ss->setPlanner(planner);
            ss->solve(30.0);  // ends when the schedule is spent
            EXPECT_TRUE(ss->haveExactSolutionPath()) << name << " seed " << seed;
            if (!ss->haveExactSolutionPath())
                return 1e9;
            const auto &path = ss->getSolutionPath();
            EXPECT_TRUE(path.check()) << name << " seed " << seed;
            EXPECT_GE(path.length(), sc.optimum() - 1e-9) << name << " seed " << seed;
            sum += path.length() / sc.optimum();
        }
        const double mean = sum / seeds;
        std::cout << name << (withRefiner ? " with" : " without") << " the world refiner: mean ratio " << mean
                  << std::endl;
        return mean;
    }

    void checkPaperMap(const char *name, double rawBound)
    {
        const auto sc = std::dynamic_pointer_cast<GridScenario>(makeGridScenario(name));
        // The issue's target for the default mcoa_plan run (which installs the refiner): <= 1.01.
        EXPECT_LE(meanRatio(*sc, name, 10, true), 1.01) << name;
        EXPECT_LT(meanRatio(*sc, name, 5, false), rawBound) << name;
    }
}  // namespace

// Measured with mcoa_plan, seeds 1..10 (docs/grid.md): with the refiner 1.0000 on all three
// maps; without it (--no-world-refiner) mean 1.043 / 1.076 / 1.172, worst single run 1.068 /
// 1.172 / 1.222. The route without the refiner depends on the RRTConnect warm starts, whose
// random streams shift with anything that draws from ompl::RNG first (a 5-seed mean of 1.053
// and of 1.093 were both seen on grid20), so the raw bounds sit above the worst single run.
TEST(GridMCOA, Grid20DefaultSettings)
{
    checkPaperMap("grid20", 1.10);
}
TEST(GridMCOA, Grid40DefaultSettings)
{
    checkPaperMap("grid40", 1.20);
}
TEST(GridMCOA, Grid60DefaultSettings)
{
    checkPaperMap("grid60", 1.27);
}

// Maps the defaults were never tuned on: random block maps of the paper's sizes (about 20 %
// blocked), seeds that connect the corners. Target: mean ratio <= 1.05 with the refiner (the
// issue's target for unseen maps); no single map above 1.10.
TEST(GridMCOA, UnseenRandomMaps)
{
    std::vector<double> means;
    for (int size : {20, 40, 60})
    {
        int checked = 0;
        for (std::uint64_t seed = 1; seed <= 12 && checked < 3; ++seed)
        {
            auto map = std::make_shared<GridMap>(randomBlockMap(size, size, 0.2, 7000 + seed));
            std::shared_ptr<GridScenario> sc;
            try
            {
                sc = std::make_shared<GridScenario>(map, "random", Point{0.5, size - 0.5}, Point{size - 0.5, 0.5});
            }
            catch (const std::exception &)
            {
                continue;  // start or goal not free on this draw
            }
            if (!std::isfinite(sc->optimum()))
                continue;  // corners not connected
            ++checked;
            const double m = meanRatio(*sc, "random " + std::to_string(size) + " #" + std::to_string(seed), 2, true);
            EXPECT_LE(m, 1.10);
            means.push_back(m);
        }
        EXPECT_EQ(checked, 3) << "size " << size;
    }
    double sum = 0;
    for (double m : means)
        sum += m;
    EXPECT_LE(sum / static_cast<double>(means.size()), 1.05);
}

// The grid's SegmentSampler counts a rejected segment's invalid samples as one isValid() each
// does: on random segments (ends often on grid lines and vertices) and in the waypoint
// problem's fitness, bit for bit with and without it.
TEST(GridSampler, CountsAsIsValidDoesAndKeepsTheFitness)
{
    auto map = std::make_shared<GridMap>(randomBlockMap(40, 30, 0.25, 77));
    const GridScenario sc(map, "sampler", Point{0.5, 29.5}, Point{39.5, 0.5});
    auto ss = sc.makeSetup();
    ss->setup();
    const auto si = ss->getSpaceInformation();
    const auto *sampler = dynamic_cast<const ompl_mcoa::SegmentSampler *>(si->getStateValidityChecker().get());
    ASSERT_NE(sampler, nullptr);
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> X(-1, 41), Y(-1, 31);
    ompl::base::ScopedState<> a(si), b(si), probe(si), probe2(si);
    std::size_t polls = 0;
    for (int k = 0; k < 20000; ++k)
    {
        const bool lines = k % 3 == 0;  // ends on grid points
        a[0] = lines ? std::round(X(rng)) : X(rng), a[1] = lines ? std::round(Y(rng)) : Y(rng);
        b[0] = k % 5 == 0 ? a[0] : X(rng), b[1] = Y(rng);
        const std::size_t n = 1 + static_cast<std::size_t>(k % 150);
        std::size_t plain = 0;
        for (std::size_t j = 0; j < n; ++j)
        {
            si->getStateSpace()->interpolate(a.get(), b.get(), (static_cast<double>(j) + 0.5) / static_cast<double>(n),
                                             probe.get());
            plain += !si->isValid(probe.get());
        }
        ASSERT_EQ(sampler->invalidSamples(*si->getStateSpace(), a.get(), b.get(), n, probe2.get(), [&] { ++polls; }),
                  plain);
    }
    EXPECT_GT(polls, 0u);
    ompl_mcoa::test::expectSameFitnessWithAndWithoutSampler(*ss, 6, rng);
}
