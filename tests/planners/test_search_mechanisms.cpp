// The planner's own search mechanisms around the optimizer (docs/planner.md, "Search
// mechanisms"): local refinement, stagnation restarts and persistence. Each is switchable.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>

#include "TestWorlds.h"
#include "ompl_mcoa/planners/MCOAPlanner.h"
#include "ompl_mcoa/planners/PathPolish.h"
#include "ompl_mcoa/planners/PortfolioPlanner.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    const testworlds::LogLevel quiet(ompl::msg::LOG_ERROR);

    std::shared_ptr<ompl_mcoa::MetaheuristicPlanner> planner(const og::SimpleSetupPtr &ss, unsigned iterations)
    {
        auto p = std::make_shared<ompl_mcoa::MCOAPlanner>(ss->getSpaceInformation());
        p->setPopulationSize(20);
        p->setIterations(iterations);
        p->set("schedules", "1");  // the iterations are the budget: no clock
        p->setWaypoints(6);
        p->setSeed(11);
        ss->setPlanner(p);
        return p;
    }

    /// The portfolio (co-planners beside the optimizer) with the same settings.
    std::shared_ptr<ompl_mcoa::PortfolioPlanner> portfolio(const og::SimpleSetupPtr &ss, unsigned iterations,
                                                           const std::string &optimizer = "MCOA")
    {
        auto p = std::make_shared<ompl_mcoa::PortfolioPlanner>(ss->getSpaceInformation(), optimizer);
        p->setPopulationSize(20);
        p->setIterations(iterations);
        p->set("schedules", "1");
        p->setWaypoints(6);
        p->setSeed(11);
        ss->setPlanner(p);
        return p;
    }
}  // namespace

TEST(SearchMechanisms, APathThatSatisfiesTheObjectiveEndsTheRunWhereItIsFound)
{
    // Any exact path satisfies the objective (as in OMPL's HypercubeBenchmark): the warm start's
    // race ends at its first path, reported as found and once more after its (unbounded, cheap)
    // vertex reduction; the other entrant does not run on to its own, and neither the
    // co-planners nor the optimizer run. Only the initial population is evaluated after it (at
    // most 20 individuals x (6 waypoints + 7 segments) checks here; the exact motion validator
    // checks one state per segment).
    for (const bool threshold : {true, false})
    {
        testworlds::reseed(3);
        auto ss = testworlds::discWorld();
        const auto si = ss->getSpaceInformation();
        auto checks = std::make_shared<std::atomic<std::size_t>>(0);
        struct Counting : testworlds::Checker
        {
            Counting(const ob::SpaceInformationPtr &si, std::shared_ptr<std::atomic<std::size_t>> n)
              : testworlds::Checker(si, testworlds::oneDisc()), n_(std::move(n))
            {
            }
            bool isValid(const ob::State *s) const override
            {
                ++*n_;
                return testworlds::Checker::isValid(s);
            }
            std::shared_ptr<std::atomic<std::size_t>> n_;
        };
        ss->setStateValidityChecker(std::make_shared<Counting>(si, checks));
        auto p = planner(ss, 50);
        auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(si);
        if (threshold)
            opt->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
        ss->setOptimizationObjective(opt);
        unsigned reported = 0;
        std::size_t atFirst = 0;
        ss->getProblemDefinition()->setIntermediateSolutionCallback(
            [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost &)
            {
                if (reported++ == 0)
                    atFirst = checks->load();
            });
        ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(ss->getSolutionPath().check());
        std::printf("threshold %s: %u reports, %zu validity checks after the first\n", threshold ? "infinity" : "0",
                    reported, checks->load() - atFirst);
        if (threshold)
        {
            EXPECT_LE(reported, 2u);
            EXPECT_LE(checks->load() - atFirst, 20u * (6u + 7u));
            EXPECT_EQ(p->coPlannerRounds(), 0u);
            EXPECT_EQ(p->iterationCount(), 0u);
        }
        else  // the same run without the threshold goes on: the assertions above could fail
        {
            EXPECT_GT(reported, 2u);
            EXPECT_GT(checks->load() - atFirst, 20u * (6u + 7u));
            EXPECT_GT(p->iterationCount(), 0u);
        }
    }
}

TEST(SearchMechanisms, SlideVerticesNeverLengthensAndKeepsTheStateCount)
{
    auto ss = testworlds::discWorld();
    const auto si = ss->getSpaceInformation();
    og::PathGeometric path(si);
    ob::ScopedState<> s(si->getStateSpace());
    for (const auto &q : std::vector<std::pair<double, double>>{{1, 5}, {1, 9}, {5, 9.5}, {9, 9}, {9, 5}})
    {
        s[0] = q.first;
        s[1] = q.second;
        path.append(s.get());
    }
    const double before = path.length();
    EXPECT_TRUE(ompl_mcoa::slideVertices(path, 50, ob::PlannerTerminationCondition([] { return false; })));
    EXPECT_EQ(path.getStateCount(), 5u);
    EXPECT_TRUE(path.check());
    EXPECT_LT(path.length(), before);
    EXPECT_GE(path.length(), testworlds::tangentArcTangent(4.0, 2.0) - 1e-9);
}

TEST(SearchMechanisms, AWarmStartPathIsRefinedEvenWhenItNeedsMoreCornersThanTheWaypoints)
{
    // Two staggered walls: the taut route has 4 corners (6 states), more than waypoints = 2
    // allows (4 states). The warm-start path is refined before it seeds the search, whose
    // waypoint count then adapts to it; refinement used to be dropped when the refined path did
    // not fit the default count, so the seed stayed as long as the planner's path after its
    // vertex reduction. The optimizer, the co-planners and restarts are off, and the gain
    // credited to the planner runs is the raw path's length less the refined seed's. Measured:
    // the seeds came out 1.03-1.11 times the optimum, 1.14-1.26 before the change.
    const testworlds::Obstacles walls{{}, {{3.0, -1.0, 3.5, 7.0}, {6.5, 3.0, 7.0, 11.0}}};
    const double optimum = 2.0 * std::hypot(2.0, 6.0) + 0.5 + 5.0 + 0.5;  // (1,1) (3,7) (3.5,7) (6.5,3) (7,3) (9,9)
    double ratios = 0.0;
    for (unsigned seed : {1u, 2u, 3u})
    {
        testworlds::reseed(seed);
        auto ss = testworlds::plane(walls, {1.0, 1.0}, {9.0, 9.0});
        auto p = planner(ss, 1);
        p->setWaypoints(2);
        p->set("restart_stagnation", "0");
        p->setSeed(seed);
        double first = 0.0;
        ss->getProblemDefinition()->setIntermediateSolutionCallback(
            [&first](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost &c)
            {
                if (first == 0.0)
                    first = c.value();
            });
        ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(testworlds::pathValidFine(ss->getSolutionPath(), walls));
        const double seeded = first - p->improvementBy(ompl_mcoa::MetaheuristicPlanner::Source::Planner);
        std::printf("seed %u: the refined seed is %.4f times the optimum\n", seed, seeded / optimum);
        EXPECT_GE(seeded, optimum - 1e-6) << "seed " << seed;
        EXPECT_LT(seeded, first) << "seed " << seed;
        ratios += seeded / optimum;
    }
    EXPECT_LT(ratios / 3.0, 1.12);
}

TEST(SearchMechanisms, LocalRefinementReachesTheDiscOptimumInFewIterations)
{
    const double opt = testworlds::tangentArcTangent(4.0, 2.0);
    auto ss = testworlds::discWorld();
    auto p = planner(ss, 30);
    p->setWarmStart("off");
    ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })), ob::PlannerStatus::EXACT_SOLUTION);
    const auto &path = ss->getSolutionPath();
    EXPECT_TRUE(testworlds::pathValidFine(path, testworlds::oneDisc()));
    EXPECT_LT(path.length(), opt * 1.01);
}

TEST(SearchMechanisms, RestartsAreDeterministicPerSeed)
{
    std::vector<double> costs;
    for (int run = 0; run < 2; ++run)
    {
        auto ss = testworlds::discWorld();
        auto p = planner(ss, 200);
        p->setWarmStart("off");
        p->set("restart_stagnation", "5");  // many restarts
        ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })), ob::PlannerStatus::EXACT_SOLUTION);
        costs.push_back(ss->getSolutionPath().length());
    }
    EXPECT_EQ(costs[0], costs[1]);
}

TEST(SearchMechanisms, PersistNeverReturnsWithoutAnExactSolutionWhileTimeRemains)
{
    // A wall with no gap: no planner can solve it. With persist (default) solve() keeps trying
    // the fallback planners until the termination condition is true; behavioural, so only the
    // lower bound on the time is asserted.
    auto ss = testworlds::wallWorld();
    auto p = planner(ss, 5);
    p->set("warm_start_time", "0.05");
    p->set("warm_start_runs", "1");
    const double limit = 0.6;
    const auto t0 = std::chrono::steady_clock::now();
    const auto status = ss->solve(limit);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Usually APPROXIMATE_SOLUTION (the best evaluated path); TIMEOUT when a loaded machine
    // spends the whole limit before the first evaluation ends (seen once in 12 runs beside a
    // build). Either is OMPL's answer for "no exact solution in time"; the claim is the time.
    EXPECT_TRUE(status == ob::PlannerStatus::APPROXIMATE_SOLUTION || status == ob::PlannerStatus::TIMEOUT)
        << status.asString();
    EXPECT_GE(s, limit);
}

TEST(SearchMechanisms, PersistFindsANarrowPassageTheWarmStartMissed)
{
    // A wall with a gap of 0.1 at (5, 5): one RRTConnect run of 1 ms usually misses it; the
    // fallback planner (PRM) finds it well within the limit.
    auto ss = testworlds::plane(
        testworlds::Obstacles{{}, {testworlds::Box{4.5, -1.0, 5.5, 4.95}, testworlds::Box{4.5, 5.05, 5.5, 11.0}}},
        {1.0, 5.0}, {9.0, 2.0});
    auto p = planner(ss, 5);
    p->set("warm_start_time", "0.001");
    p->set("warm_start_runs", "1");
    p->set("schedules", "1");
    EXPECT_EQ(ss->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss->getSolutionPath().check());
}

TEST(SearchMechanisms, CoPlannerRunsWhenTheLineIsBlockedAndIsDeterministicPerSeed)
{
    // The disc blocks the straight line, so the warm start runs its planner and the co-planner
    // (InformedRRTstar by default) alternates with the optimizer; its rounds are bounded by
    // counts, not by a clock, so two runs of one seed are equal bit for bit; so with the motion
    // costs counted too (co_planner_costs).
    for (const bool countCosts : {false, true})
    {
        std::vector<double> costs;
        for (int run = 0; run < 2; ++run)
        {
            testworlds::reseed(5);
            auto ss = testworlds::discWorld();
            auto p = portfolio(ss, 300);
            p->set("co_planner_slice", "50");
            ASSERT_TRUE(p->params().setParam("co_planner_costs", countCosts ? "1" : "0"));
            ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })),
                      ob::PlannerStatus::EXACT_SOLUTION);
            EXPECT_GT(p->coPlannerRounds(), 2u);
            EXPECT_TRUE(testworlds::pathValidFine(ss->getSolutionPath(), testworlds::oneDisc()));
            costs.push_back(ss->getSolutionPath().length());
        }
        EXPECT_EQ(costs[0], costs[1]) << "co_planner_costs " << countCosts;
        EXPECT_LT(costs[0], testworlds::tangentArcTangent(4.0, 2.0) * 1.02) << "co_planner_costs " << countCosts;
    }
}

TEST(SearchMechanisms, CoPlannerStaysOffWhenSwitchedOffOrWithoutWarmStart)
{
    for (const std::string &setting : {std::string("co_planner=off"), std::string("warm_start=off")})
    {
        auto ss = testworlds::discWorld();
        auto p = portfolio(ss, 60);
        const auto eq = setting.find('=');
        ASSERT_TRUE(p->params().setParam(setting.substr(0, eq), setting.substr(eq + 1)));
        ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(p->coPlannerRounds(), 0u) << setting;
    }
}

TEST(SearchMechanisms, CoPlannerParametersRefuseBadValues)
{
    auto ss = testworlds::discWorld();
    auto p = portfolio(ss, 10);
    EXPECT_FALSE(p->params().setParam("co_planner", "NoSuchPlanner"));
    EXPECT_FALSE(p->params().setParam("co_planner_slice", "0"));
    EXPECT_FALSE(p->params().setParam("co_planner_share", "5"));
    EXPECT_FALSE(p->params().setParam("co_planner_share", "0"));
    EXPECT_FALSE(p->params().setParam("co_planner_costs", "2"));
    EXPECT_FALSE(p->coPlannerSettings().costs);
    EXPECT_TRUE(p->params().setParam("co_planner_share", "0.5"));
    EXPECT_EQ(p->coPlannerSettings().share, 0.5);
    EXPECT_EQ(p->coPlannerSettings().planner, "auto");
    EXPECT_TRUE(p->params().setParam("co_planner", "bitstar"));
    EXPECT_EQ(p->coPlannerSettings().planner, "BITstar");
    EXPECT_THROW(p->set("co_planner", "nope"), std::invalid_argument);
    EXPECT_TRUE(p->params().setParam("co_planner", "AUTO"));
    EXPECT_EQ(p->coPlannerSettings().planner, "auto");
}

TEST(SearchMechanisms, ExplorerAndRangeParametersRefuseBadValues)
{
    auto ss = testworlds::discWorld();
    auto p = planner(ss, 10);
    EXPECT_EQ(p->plannerRunSettings().explorer, "BKPIECE1");
    EXPECT_EQ(p->plannerRunSettings().range, 0.0);
    EXPECT_FALSE(p->params().setParam("warm_start_explorer", "NoSuchPlanner"));
    EXPECT_FALSE(p->params().setParam("range", "-1"));
    EXPECT_FALSE(p->params().setParam("range", "1e13"));
    EXPECT_FALSE(p->params().setParam("range", "nan"));
    EXPECT_EQ(p->plannerRunSettings().range, 0.0);
    EXPECT_EQ(p->plannerRunSettings().explorer, "BKPIECE1");
    EXPECT_THROW(p->set("warm_start_explorer", "nope"), std::invalid_argument);
    EXPECT_THROW(p->set("range", "-0.5"), std::invalid_argument);
    EXPECT_TRUE(p->params().setParam("warm_start_explorer", "kpiece1"));
    EXPECT_EQ(p->plannerRunSettings().explorer, "KPIECE1");
    EXPECT_TRUE(p->params().setParam("warm_start_explorer", "OFF"));
    EXPECT_EQ(p->plannerRunSettings().explorer, "off");
    EXPECT_TRUE(p->params().setParam("range", "0.5"));
    EXPECT_EQ(p->plannerRunSettings().range, 0.5);
}

TEST(SearchMechanisms, TheExplorerAndTheRangeKeepTheSearchDeterministicPerSeed)
{
    // The blocked line: the race of RRTConnect and the roadmap (the explorer waits, and joins
    // only if both find nothing soon), each with the range; counted turns and iterations only:
    // two runs of one seed are equal.
    std::vector<double> costs;
    for (int i = 0; i < 2; ++i)
    {
        testworlds::reseed(5);
        auto ss = testworlds::discWorld();
        auto p = planner(ss, 40);
        p->set("range", "0.5");
        ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(testworlds::pathValidFine(ss->getSolutionPath(), testworlds::oneDisc()));
        costs.push_back(ss->getSolutionPath().length());
    }
    EXPECT_EQ(costs[0], costs[1]);
}

TEST(SearchMechanisms, RestartsWithTheWarmStartPlannerAreDeterministicPerSeed)
{
    // restart_planner: each stagnation restart runs the warm-start planner once more (off by
    // default in the pure planner, on in the portfolio).
    {
        auto ss = testworlds::discWorld();
        EXPECT_FALSE(planner(ss, 10)->searchSettings().restartPlanner);
        EXPECT_TRUE(portfolio(ss, 10)->searchSettings().restartPlanner);
    }
    std::vector<double> costs;
    for (int run = 0; run < 2; ++run)
    {
        testworlds::reseed(9);
        auto ss = testworlds::discWorld();
        auto p = planner(ss, 200);
        p->set("restart_stagnation", "5");
        p->set("restart_planner", "1");
        ASSERT_TRUE(p->searchSettings().restartPlanner);
        ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })), ob::PlannerStatus::EXACT_SOLUTION);
        costs.push_back(ss->getSolutionPath().length());
    }
    EXPECT_EQ(costs[0], costs[1]);
}

TEST(SearchMechanisms, TheGainsOfTheSourcesAddUpToTheFirstPathMinusTheLast)
{
    // Who shortened the path: every improvement of the best path after the first one is credited
    // to one source, so their sum is the first reported cost minus the last; the first path of a
    // blocked line comes from the warm start's planner; clear() forgets them.
    using Src = ompl_mcoa::MetaheuristicPlanner::Source;
    testworlds::reseed(5);
    auto ss = testworlds::discWorld();
    auto p = portfolio(ss, 300);
    p->set("co_planner_slice", "50");
    std::vector<double> reported;
    ss->getProblemDefinition()->setIntermediateSolutionCallback(
        [&reported](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost &c)
        { reported.push_back(c.value()); });
    ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_GE(reported.size(), 2u);
    double sum = 0.0;
    for (std::size_t i = 0; i < ompl_mcoa::MetaheuristicPlanner::kSources; ++i)
    {
        const double g = p->improvementBy(static_cast<Src>(i));
        EXPECT_GE(g, 0.0) << ompl_mcoa::MetaheuristicPlanner::sourceName(static_cast<Src>(i));
        sum += g;
    }
    EXPECT_NEAR(sum, reported.front() - reported.back(), 1e-9 * reported.front());
    EXPECT_GT(sum, 0.0);
    EXPECT_EQ(p->firstSource(), Src::Planner);
    EXPECT_NEAR(reported.back(), ss->getSolutionPath().length(), 1e-9);
    p->clear();
    for (std::size_t i = 0; i < ompl_mcoa::MetaheuristicPlanner::kSources; ++i)
        EXPECT_EQ(p->improvementBy(static_cast<Src>(i)), 0.0);
    EXPECT_STREQ(ompl_mcoa::MetaheuristicPlanner::sourceName(Src::CoPlanner), "co_planner");
}

TEST(SearchMechanisms, WithoutAWarmStartEveryGainIsTheOptimizers)
{
    using Src = ompl_mcoa::MetaheuristicPlanner::Source;
    auto ss = testworlds::discWorld();
    auto p = planner(ss, 60);
    p->setWarmStart("off");
    ASSERT_TRUE(p->params().setParam("local_refinement", "0"));
    ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(p->firstSource(), Src::Optimizer);
    EXPECT_GT(p->improvementBy(Src::Optimizer), 0.0);
    EXPECT_EQ(p->improvementBy(Src::Planner), 0.0);
    EXPECT_EQ(p->improvementBy(Src::CoPlanner), 0.0);
}

TEST(SearchMechanisms, AnOptimizerThatShortensNothingGivesItsSliceToTheCoPlanners)
{
    // optimizer_credit: the null optimizer finds nothing shorter than the refined warm-start path,
    // so its slices halve and, for the same optimizer iterations, the co-planners get more rounds
    // than with the whole slice every round. Counts bound everything: equal per seed.
    std::vector<unsigned> rounds;
    for (const char *credit : {"1", "0", "1"})
    {
        testworlds::reseed(5);
        auto ss = testworlds::discWorld();
        auto p = std::make_shared<ompl_mcoa::PortfolioPlanner>(ss->getSpaceInformation(), "Random");
        p->setPopulationSize(20);
        p->setIterations(200);
        p->set("schedules", "1");
        p->setWaypoints(6);
        p->setSeed(11);
        p->set("co_planner_slice", "50");
        ss->setPlanner(p);
        ASSERT_TRUE(p->params().setParam("optimizer_credit", credit));
        ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(p->improvementBy(ompl_mcoa::MetaheuristicPlanner::Source::Optimizer), 0.0);
        rounds.push_back(p->coPlannerRounds());
    }
    EXPECT_EQ(rounds[0], rounds[2]);
    EXPECT_GT(rounds[0], rounds[1]);
    auto ss = testworlds::discWorld();
    auto p = portfolio(ss, 10);
    EXPECT_TRUE(p->coPlannerSettings().optimizerCredit);
    EXPECT_FALSE(p->params().setParam("optimizer_credit", "2"));
}

TEST(SearchMechanisms, TheSeedBoxKeepsTheSearchNearTheBestPathAndIsDeterministicPerSeed)
{
    // seed_box with a window: after the warm start, the optimizer searches a box around the
    // refined best path, two waypoints at a time. What it finds there counts as its own gain;
    // two runs with one seed are equal; seed_box 0 is the search of the whole space.
    using Src = ompl_mcoa::MetaheuristicPlanner::Source;
    std::vector<double> gains, costs;
    for (const char *box : {"0.05", "0.05", "0"})
    {
        testworlds::reseed(5);
        auto ss = testworlds::discWorld();
        auto p = planner(ss, 300);
        ASSERT_TRUE(p->params().setParam("seed_box", box));
        ASSERT_TRUE(p->params().setParam("seed_window", "2"));
        ASSERT_EQ(ss->solve(ob::PlannerTerminationCondition([] { return false; })), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(testworlds::pathValidFine(ss->getSolutionPath(), testworlds::oneDisc()));
        gains.push_back(p->improvementBy(Src::Optimizer));
        costs.push_back(ss->getSolutionPath().length());
    }
    EXPECT_EQ(costs[0], costs[1]);
    EXPECT_EQ(gains[0], gains[1]);
    EXPECT_GT(gains[0], 0.0);
    std::printf("optimizer gain with the seed box %.3g, without %.3g; length %.6f against %.6f (optimum %.6f)\n",
                gains[0], gains[2], costs[0], costs[2], testworlds::tangentArcTangent(4.0, 2.0));
    auto ss = testworlds::discWorld();
    auto p = planner(ss, 10);
    EXPECT_EQ(p->searchSettings().seedBox, 0.05);
    EXPECT_EQ(p->searchSettings().seedWindow, 2u);
    EXPECT_FALSE(p->params().setParam("seed_box", "1.5"));
    EXPECT_FALSE(p->params().setParam("seed_box", "-0.1"));
    EXPECT_FALSE(p->params().setParam("seed_window", "-1"));
    EXPECT_FALSE(p->params().setParam("seed_window", "1001"));
    EXPECT_THROW(p->set("seed_box", "nan"), std::invalid_argument);
    EXPECT_THROW(p->set("seed_window", "1001"), std::invalid_argument);
    EXPECT_EQ(p->searchSettings().seedBox, 0.05);  // refused values change nothing
}
