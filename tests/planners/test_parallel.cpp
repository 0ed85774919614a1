// Several planners solving at once in separate threads give exactly what each gives alone with
// the same seed (no shared mutable state between planner instances), also with evaluation
// threads inside each planner. Run under ThreadSanitizer by scripts/run-tests.sh --tsan.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include <ompl/util/Console.h>

#include "TestWorlds.h"
#include "ompl_mcoa/planners/MetaheuristicPlanner.h"

namespace ob = ompl::base;

namespace
{
    struct Outcome
    {
        ob::PlannerStatus::StatusType status{ob::PlannerStatus::UNKNOWN};
        std::vector<double> path;  // every coordinate of every state
        double cost{0.0};
    };

    /// One search on its own world, to the end of its iteration budget (no clock involved).
    Outcome solveOne(const std::string &optimizer, unsigned seed, unsigned evaluationThreads)
    {
        auto ss = testworlds::discWorld();
        auto p = std::make_shared<ompl_mcoa::MetaheuristicPlanner>(ss->getSpaceInformation(), optimizer);
        p->setPopulationSize(16);
        p->setIterations(25);
        p->set("schedules", "1");
        p->setWaypoints(4);
        p->setSeed(seed);
        p->setThreads(evaluationThreads);
        p->setWarmStart("off");
        ss->setPlanner(p);
        Outcome o;
        o.status =
            ss->solve(ob::PlannerTerminationCondition([] { return false; })).operator ob::PlannerStatus::StatusType();
        if (ss->haveSolutionPath())
        {
            const auto &path = ss->getSolutionPath();
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                for (unsigned d = 0; d < 2; ++d)
                    o.path.push_back(path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values[d]);
            o.cost = path.cost(ss->getProblemDefinition()->getOptimizationObjective()).value();
        }
        return o;
    }

    struct Job
    {
        std::string optimizer;
        unsigned seed, threads;
    };
}  // namespace

TEST(ParallelPlanners, SolvingInThreadsEqualsSolvingOneByOne)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::vector<Job> jobs = {{"MCOA", 1, 1}, {"MCOA", 2, 2}, {"MCOA", 1, 2}, {"DE", 3, 1},
                                   {"GWO", 4, 2},  {"PSO", 5, 1},  {"COA", 6, 1}};
    std::vector<Outcome> alone;
    for (const auto &j : jobs)
        alone.push_back(solveOne(j.optimizer, j.seed, j.threads));
    std::vector<Outcome> together(jobs.size());
    std::vector<std::thread> pool;
    for (std::size_t i = 0; i < jobs.size(); ++i)
        pool.emplace_back([&, i] { together[i] = solveOne(jobs[i].optimizer, jobs[i].seed, jobs[i].threads); });
    for (auto &t : pool)
        t.join();
    for (std::size_t i = 0; i < jobs.size(); ++i)
    {
        EXPECT_EQ(alone[i].status, ob::PlannerStatus::EXACT_SOLUTION) << jobs[i].optimizer;
        EXPECT_EQ(together[i].status, alone[i].status) << jobs[i].optimizer;
        EXPECT_EQ(together[i].path, alone[i].path) << jobs[i].optimizer << " seed " << jobs[i].seed;
        EXPECT_EQ(together[i].cost, alone[i].cost) << jobs[i].optimizer;
    }
    // Same optimizer and seed, 1 or 2 evaluation threads: the same search (bit for bit).
    EXPECT_EQ(alone[0].path, alone[2].path);
    // Different seeds give different searches (the comparison above is not vacuous).
    EXPECT_NE(alone[0].path, alone[1].path);
}
