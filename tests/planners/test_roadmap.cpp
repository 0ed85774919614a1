// SerialPRMstar (OMPL's PRM* grown in one thread) and CountedChecks (the co-planners' space
// information): what the metaheuristic planners rely on when they share time with a roadmap.
#include <atomic>
#include <chrono>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "TestWorlds.h"
#include "ompl_mcoa/planners/CountedChecks.h"
#include "ompl_mcoa/planners/OmplPlanners.h"
#include "ompl_mcoa/planners/SerialPRMstar.h"
#include "ompl_mcoa/planners/WarmStart.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    const testworlds::LogLevel quiet(ompl::msg::LOG_ERROR);

    /// A count of termination-condition calls: the only bound of a reproducible run.
    ob::PlannerTerminationCondition calls(std::size_t n)
    {
        auto c = std::make_shared<std::size_t>(0);
        return ob::PlannerTerminationCondition([c, n] { return ++*c > n; });
    }

    struct RoadmapRun
    {
        ob::PlannerStatus status;
        std::vector<double> xy;  ///< the path's coordinates
        double cost;
        std::size_t vertices;
    };

    RoadmapRun solveOnce(const og::SimpleSetupPtr &ss, std::size_t n, bool firstSolution = false, int solves = 1)
    {
        auto p = std::make_shared<ompl_mcoa::SerialPRMstar>(ss->getSpaceInformation());
        p->setFirstSolution(firstSolution);
        auto pdef = ss->getProblemDefinition();
        pdef->setOptimizationObjective(
            std::make_shared<ob::PathLengthOptimizationObjective>(ss->getSpaceInformation()));
        p->setProblemDefinition(pdef);
        p->setup();
        RoadmapRun r{ob::PlannerStatus::UNKNOWN, {}, 0.0, 0};
        for (int i = 0; i < solves; ++i)
            r.status = p->solve(calls(n));
        if (auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath()))
        {
            for (const auto *s : path->getStates())
                for (int k = 0; k < 2; ++k)
                    r.xy.push_back(s->as<ob::RealVectorStateSpace::StateType>()->values[k]);
            r.cost = path->length();
            EXPECT_TRUE(path->check());
        }
        r.vertices = p->milestoneCount();
        return r;
    }
}  // namespace

TEST(SerialPRMstar, IsInTheFactoryUnderItsName)
{
    auto ss = testworlds::discWorld();
    auto p = ompl_mcoa::makeOmplPlanner("serialprmstar", ss->getSpaceInformation());
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->getName(), "SerialPRMstar");
    EXPECT_TRUE(p->params().hasParam("first_solution"));
    EXPECT_FALSE(p->params().hasParam("max_nearest_neighbors"));  // PRM*'s rule sets k
}

TEST(SerialPRMstar, TheSameSeedAndCountGiveTheSameRoadmapAndPath)
{
    std::vector<RoadmapRun> runs;
    for (int i = 0; i < 2; ++i)
    {
        testworlds::reseed(21);
        runs.push_back(solveOnce(testworlds::discWorld(), 3000));
    }
    ASSERT_EQ(runs[0].status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(runs[0].xy, runs[1].xy);  // bit for bit
    EXPECT_EQ(runs[0].vertices, runs[1].vertices);
    // Around the disc of radius 2: longer than the tangent-arc-tangent optimum, not far off.
    const double optimum = testworlds::tangentArcTangent(4.0, 2.0);
    EXPECT_GE(runs[0].cost, optimum - 1e-9);
    EXPECT_LT(runs[0].cost, 1.2 * optimum);
}

TEST(SerialPRMstar, FirstSolutionStopsEarlyAndASecondSolveGrowsTheRoadmap)
{
    testworlds::reseed(5);
    const RoadmapRun first = solveOnce(testworlds::discWorld(), 100000, true);
    ASSERT_EQ(first.status, ob::PlannerStatus::EXACT_SOLUTION);
    // 100000 calls would grow thousands of milestones; the first path comes long before.
    EXPECT_LT(first.vertices, 2000u);
    const RoadmapRun grown = solveOnce(testworlds::discWorld(), 2000, false, 2);
    ASSERT_EQ(grown.status, ob::PlannerStatus::EXACT_SOLUTION);
    const RoadmapRun once = solveOnce(testworlds::discWorld(), 2000, false, 1);
    EXPECT_GT(grown.vertices, once.vertices);
}

TEST(SerialPRMstar, NoPathThroughAWallIsAnApproximateSolutionOrATimeout)
{
    const RoadmapRun r = solveOnce(testworlds::wallWorld(), 2000);
    EXPECT_TRUE(r.status == ob::PlannerStatus::APPROXIMATE_SOLUTION || r.status == ob::PlannerStatus::TIMEOUT)
        << r.status.asString();
}

TEST(CountedChecks, CountsEveryCheckAndAnswersLikeTheOriginal)
{
    auto ss = testworlds::discWorld();
    const auto si = ss->getSpaceInformation();
    auto counter = std::make_shared<std::atomic<std::uint64_t>>(0);
    const auto counted = ompl_mcoa::countedSpaceInformation(si, counter);
    EXPECT_EQ(counted->getStateSpace(), si->getStateSpace());
    EXPECT_EQ(counted->getStateValidityCheckingResolution(), si->getStateValidityCheckingResolution());
    ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace()), c(si->getStateSpace());
    a[0] = 1.0, a[1] = 5.0;  // start, free
    b[0] = 9.0, b[1] = 5.0;  // goal, free; the segment a-b crosses the disc
    c[0] = 5.0, c[1] = 5.0;  // the disc's centre
    EXPECT_EQ(counted->isValid(a.get()), si->isValid(a.get()));
    EXPECT_EQ(counted->isValid(c.get()), si->isValid(c.get()));
    EXPECT_FALSE(counted->isValid(c.get()));
    EXPECT_EQ(counter->load(), 3u);
    EXPECT_EQ(counted->checkMotion(a.get(), b.get()), si->checkMotion(a.get(), b.get()));
    EXPECT_FALSE(counted->checkMotion(a.get(), b.get()));
    std::pair<ob::State *, double> last{nullptr, 0.0};
    EXPECT_FALSE(counted->checkMotion(a.get(), b.get(), last));
    EXPECT_EQ(counter->load(), 6u);  // three motion checks; the inner validator's own state checks are not counted
    EXPECT_GT(last.second, 0.0);
    EXPECT_LT(last.second, 1.0);
}

namespace
{
    /// Informed RRT* for `n` termination-condition calls on the disc world, with `objective` (a
    /// function of the problem's space information): the path's coordinates and its cost.
    template <typename MakeObjective>
    std::pair<std::vector<double>, double> informedRun(std::size_t n, MakeObjective makeObjective)
    {
        testworlds::reseed(17);
        auto ss = testworlds::discWorld();
        auto p = ompl_mcoa::makeOmplPlanner("InformedRRTstar", ss->getSpaceInformation());
        auto pdef = ss->getProblemDefinition();
        pdef->setOptimizationObjective(makeObjective(ss->getSpaceInformation()));
        p->setProblemDefinition(pdef);
        p->setup();
        EXPECT_EQ(p->solve(calls(n)), ob::PlannerStatus::EXACT_SOLUTION);
        std::pair<std::vector<double>, double> out{{}, 0.0};
        if (auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath()))
        {
            for (const auto *s : path->getStates())
                for (int k = 0; k < 2; ++k)
                    out.first.push_back(s->as<ob::RealVectorStateSpace::StateType>()->values[k]);
            out.second = path->length();
        }
        return out;
    }
}  // namespace

TEST(CountedChecks, TheObjectiveCountsMotionCostsAndAnswersLikeTheOriginal)
{
    auto ss = testworlds::discWorld();
    const auto si = ss->getSpaceInformation();
    auto inner = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    inner->setCostThreshold(ob::Cost(12.5));
    inner->setCostToGoHeuristic(&ob::goalRegionCostToGo);
    auto counter = std::make_shared<std::atomic<std::uint64_t>>(0);
    const auto counted = ompl_mcoa::countedObjective(inner, counter);
    ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
    a[0] = 1.0, a[1] = 5.0;
    b[0] = 4.0, b[1] = 9.0;
    EXPECT_DOUBLE_EQ(counted->motionCost(a.get(), b.get()).value(), 5.0);
    EXPECT_DOUBLE_EQ(counted->motionCost(b.get(), a.get()).value(), 5.0);
    EXPECT_EQ(counter->load(), 2u);
    // The cost algebra, the heuristics and the threshold forward and do not count.
    EXPECT_DOUBLE_EQ(counted->motionCostHeuristic(a.get(), b.get()).value(), 5.0);
    EXPECT_DOUBLE_EQ(counted->combineCosts(ob::Cost(1.0), ob::Cost(2.0)).value(), 3.0);
    EXPECT_TRUE(counted->isCostBetterThan(ob::Cost(1.0), ob::Cost(2.0)));
    EXPECT_FALSE(counted->isFinite(counted->infiniteCost()));
    EXPECT_DOUBLE_EQ(counted->getCostThreshold().value(), 12.5);
    EXPECT_TRUE(counted->isSatisfied(ob::Cost(12.0)));
    EXPECT_FALSE(counted->isSatisfied(ob::Cost(13.0)));
    EXPECT_TRUE(counted->hasCostToGoHeuristic());
    EXPECT_EQ(counted->getDescription(), inner->getDescription());
    EXPECT_EQ(counter->load(), 2u);
}

TEST(CountedChecks, InformedRRTstarOnTheCountedObjectivePlansAsOnTheOriginalAndIsCounted)
{
    // The informed sampler comes from the original objective (the direct path-length sampler),
    // so the same seed gives the same path bit for bit.
    auto counter = std::make_shared<std::atomic<std::uint64_t>>(0);
    const auto plain = informedRun(3000, [](const ob::SpaceInformationPtr &si)
                                   { return std::make_shared<ob::PathLengthOptimizationObjective>(si); });
    const auto counted = informedRun(
        3000, [&](const ob::SpaceInformationPtr &si)
        { return ompl_mcoa::countedObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si), counter); });
    ASSERT_FALSE(plain.first.empty());
    EXPECT_EQ(counted.first, plain.first);
    EXPECT_EQ(counted.second, plain.second);
    // Every iteration costs the motions to its new state's neighbours: thousands of calls.
    EXPECT_GT(counter->load(), 3000u);
}

namespace
{
    /// What a warm-start race gave: the paths' coordinates in the order found, how many paths the
    /// improver saw, and whether the rival's planner and problem were handed out.
    struct RaceRun
    {
        std::vector<std::vector<double>> paths;
        int improved{0};
        bool rivalKept{false};
        bool allValid{true};
        int found{0};  ///< paths handed to the onFound callback (before the reduction)
        std::size_t roadmapMilestones{0};
        double seconds{0.0};  ///< wall time of the race
    };

    RaceRun race(const og::SimpleSetupPtr &ss, bool withRival, double runTime, const char *explorer = nullptr,
                 double patience = 0.0)
    {
        const auto si = ss->getSpaceInformation();
        auto counter = std::make_shared<std::atomic<std::uint64_t>>(0);
        const auto counted = ompl_mcoa::countedSpaceInformation(si, counter);
        const auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(counted);
        const auto alloc = [](const char *name)
        { return [name](const ob::SpaceInformationPtr &s) { return ompl_mcoa::makeOmplPlanner(name, s); }; };
        ompl_mcoa::WarmStart ws(counted, opt, alloc("RRTConnect"), "RRTConnect");
        ws.setRuns(1);
        ws.setRunTime(runTime);
        if (withRival)
            ws.setRival(alloc("SerialPRMstar"), "SerialPRMstar", counter);
        if (explorer)
            ws.setExplorer(alloc(explorer), explorer, counter);
        ws.setRivalPatience(patience);
        RaceRun r;
        ws.setOnFound([&r](const og::PathGeometric &) { ++r.found; });
        const auto t0 = std::chrono::steady_clock::now();
        const auto found =
            ws.paths(ss->getProblemDefinition()->getStartState(0), ss->getGoal()->as<ob::GoalState>()->getState(), 64,
                     ob::plannerNonTerminatingCondition(), [&r](og::PathGeometric &) { ++r.improved; });
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        for (auto p : found)
        {
            r.allValid = r.allValid && ompl_mcoa::onSpaceInformation(p, si).check();
            std::vector<double> xy;
            for (const auto *s : p.getStates())
                for (int k = 0; k < 2; ++k)
                    xy.push_back(testworlds::xy(*si->getStateSpace(), s)[k]);
            r.paths.push_back(std::move(xy));
        }
        r.rivalKept = ws.rivalPlanner() != nullptr && ws.rivalProblem() != nullptr;
        if (auto roadmap = std::dynamic_pointer_cast<ompl_mcoa::SerialPRMstar>(ws.rivalPlanner()))
            r.roadmapMilestones = roadmap->milestoneCount();
        return r;
    }
}  // namespace

TEST(WarmStartRace, BothPlannersFindTheirPathTheSameWayForOneSeedAndEachIsHandedOver)
{
    std::vector<RaceRun> runs;
    for (int i = 0; i < 2; ++i)
    {
        testworlds::reseed(33);
        runs.push_back(race(testworlds::discWorld(), true, 30.0));
    }
    ASSERT_EQ(runs[0].paths.size(), 2u);  // the tree's path and the roadmap's
    EXPECT_EQ(runs[0].improved, 2);       // each refined (and reportable) as it is found
    EXPECT_TRUE(runs[0].allValid);
    EXPECT_TRUE(runs[0].rivalKept);
    // Turns are bounded by counted checks, not by the clock: the same seed, the same race.
    EXPECT_EQ(runs[0].paths, runs[1].paths);
}

TEST(WarmStartRace, WithoutARivalOnePathAndNoRoadmap)
{
    testworlds::reseed(33);
    const RaceRun r = race(testworlds::discWorld(), false, 30.0);
    EXPECT_EQ(r.paths.size(), 1u);
    EXPECT_EQ(r.improved, 1);
    EXPECT_FALSE(r.rivalKept);
}

TEST(WarmStartRace, NoPathEndsWithinTheRunTimeWithNothingAndKeepsTheRoadmap)
{
    // Through a wall neither planner finds a path: both stop at the run time, nothing is
    // handed over, and the roadmap is still there for the co-planner to go on with.
    const RaceRun r = race(testworlds::wallWorld(), true, 0.2);
    EXPECT_TRUE(r.paths.empty());
    EXPECT_EQ(r.improved, 0);
    EXPECT_TRUE(r.rivalKept);
}

TEST(WarmStartRace, TheExplorerWaitsWhileTheOthersFindAPathInTime)
{
    // Around the disc RRTConnect and the roadmap find their paths well within the run time:
    // the explorer (BKPIECE1) never takes a turn, so the race is the one without it, path for
    // path, and every path is shown to onFound before it is reduced and improved.
    testworlds::reseed(33);
    const RaceRun without = race(testworlds::discWorld(), true, 30.0);
    testworlds::reseed(33);
    const RaceRun with = race(testworlds::discWorld(), true, 30.0, "BKPIECE1");
    ASSERT_EQ(with.paths.size(), 2u);
    EXPECT_EQ(with.paths, without.paths);
    EXPECT_EQ(with.found, 2);
    EXPECT_EQ(with.improved, 2);
    EXPECT_TRUE(with.allValid);
}

TEST(WarmStartRace, ThroughAWallTheExplorerEndsWithinTheRunTimeAndThePatientRoadmapGrowsOn)
{
    // No path exists: without patience every entrant stops at the run time (0.05 s); with a
    // patience of 0.5 s the roadmap goes on growing alone, so the race lasts at least that long
    // and the roadmap ends larger. (Bounds that load cannot break: a busy machine makes a race
    // longer, never shorter; a milestone ratio was flaky under a parallel build.)
    const RaceRun brief = race(testworlds::wallWorld(), true, 0.05, "BKPIECE1");
    const RaceRun patient = race(testworlds::wallWorld(), true, 0.05, "BKPIECE1", 0.5);
    EXPECT_TRUE(brief.paths.empty());
    EXPECT_TRUE(patient.paths.empty());
    EXPECT_EQ(patient.found, 0);
    ASSERT_TRUE(patient.rivalKept);
    EXPECT_GE(patient.seconds, 0.5);
    EXPECT_GT(patient.roadmapMilestones, brief.roadmapMilestones)
        << brief.roadmapMilestones << " against " << patient.roadmapMilestones;
}
