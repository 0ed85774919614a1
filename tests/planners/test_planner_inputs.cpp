// The planner's answers to OMPL-level inputs that cannot be planned as given: start equal to the
// goal, start or goal outside the bounds, a goal region with no valid sample, a search too big
// for the memory limit, and a deadline inside a huge initial population. Each gives its
// PlannerStatus and, for errors, an OMPL_ERROR that names the problem.
#include <atomic>
#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/Console.h>

#include "TestWorlds.h"
#include "ompl_mcoa/planners/MCOAPlanner.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_mcoa::MetaheuristicPlanner;

namespace
{
    /// Collects OMPL's messages (errors and warnings) for the assertions.
    class Capture : public ompl::msg::OutputHandler
    {
    public:
        Capture() : previous_(ompl::msg::getOutputHandler())
        {
            ompl::msg::useOutputHandler(this);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
        ~Capture() override
        {
            if (previous_)
                ompl::msg::useOutputHandler(previous_);
            else
                ompl::msg::restorePreviousOutputHandler();
        }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level >= ompl::msg::LOG_WARN)
                text_ += text + "\n";
        }
        const std::string &text() const
        {
            return text_;
        }

    private:
        ompl::msg::OutputHandler *previous_;
        std::string text_;
    };

    std::shared_ptr<MetaheuristicPlanner> planner(const og::SimpleSetupPtr &ss)
    {
        auto p = std::make_shared<ompl_mcoa::MCOAPlanner>(ss->getSpaceInformation());
        p->setPopulationSize(20);
        p->setIterations(50);
        p->set("schedules", "1");
        p->setSeed(3);
        p->setWarmStart("off");
        ss->setPlanner(p);
        return p;
    }

    ob::PlannerStatus solveAll(const og::SimpleSetupPtr &ss)
    {
        return ss->solve(ob::PlannerTerminationCondition([] { return false; }));
    }
}  // namespace

TEST(PlannerInputs, StartEqualToGoalIsSolvedAtOnce)
{
    auto ss = testworlds::free({3, 4}, {3, 4});
    auto p = planner(ss);
    EXPECT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(p->evaluationCount(), 0u);  // no search
    const auto &path = ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    EXPECT_DOUBLE_EQ(path.length(), 0.0);
}

TEST(PlannerInputs, StartOutsideTheBoundsIsAnInvalidStart)
{
    Capture log;
    auto ss = testworlds::free({-1, 5}, {9, 5});
    planner(ss);
    EXPECT_EQ(solveAll(ss), ob::PlannerStatus::INVALID_START);
    EXPECT_NE(log.text().find("no valid initial states"), std::string::npos) << log.text();
}

TEST(PlannerInputs, GoalOutsideTheBoundsIsAnInvalidGoal)
{
    Capture log;
    auto ss = testworlds::free({1, 5}, {11, 5});
    planner(ss);
    EXPECT_EQ(solveAll(ss), ob::PlannerStatus::INVALID_GOAL);
    EXPECT_NE(log.text().find("Unable to sample any valid states for goal"), std::string::npos) << log.text();
}

namespace
{
    /// A goal region inside the disc: every sample is invalid.
    class GoalInsideTheDisc : public ob::GoalSampleableRegion
    {
    public:
        using ob::GoalSampleableRegion::GoalSampleableRegion;
        double distanceGoal(const ob::State *s) const override
        {
            const double *x = s->as<ob::RealVectorStateSpace::StateType>()->values;
            return std::max(0.0, std::hypot(x[0] - 5.0, x[1] - 5.0) - 0.5);
        }
        void sampleGoal(ob::State *s) const override
        {
            auto *x = s->as<ob::RealVectorStateSpace::StateType>()->values;
            x[0] = 5.0;
            x[1] = 5.2;
        }
        unsigned int maxSampleCount() const override
        {
            return 1000;
        }
    };
}  // namespace

TEST(PlannerInputs, UnsampleableGoalRegionIsAnInvalidGoal)
{
    Capture log;
    auto ss = testworlds::discWorld();
    ss->setGoal(std::make_shared<GoalInsideTheDisc>(ss->getSpaceInformation()));
    planner(ss);
    EXPECT_EQ(solveAll(ss), ob::PlannerStatus::INVALID_GOAL);
    EXPECT_NE(log.text().find("Unable to sample any valid states for goal"), std::string::npos) << log.text();
}

TEST(PlannerInputs, SearchAboveTheMemoryLimitIsRefusedBeforeAllocating)
{
    Capture log;
    auto ss = testworlds::free({1, 1}, {9, 9});
    auto p = planner(ss);
    // 2 reals per state: population x waypoints x 2 x 8 bytes just above the limit.
    const std::size_t waypoints = 1000;
    const auto population = static_cast<unsigned>(ompl_mcoa::kMaxSearchMemoryBytes / (8 * 2 * waypoints) + 1);
    p->setPopulationSize(population);
    p->setWaypoints(waypoints);
    EXPECT_EQ(solveAll(ss), ob::PlannerStatus::ABORT);
    EXPECT_NE(log.text().find("exceeds the limit of"), std::string::npos) << log.text();
    EXPECT_NE(log.text().find(std::to_string(population)), std::string::npos) << log.text();
    EXPECT_EQ(p->optimizer().population().size(), 0u);
    // One individual fewer fits, and plans.
    p->setPopulationSize(20);
    p->setWaypoints(8);
    ss->getPlanner()->clear();
    EXPECT_EQ(solveAll(ss), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST(PlannerInputs, DeadlineInsideTheLargestAcceptedPopulationIsKept)
{
    // Behavioural, not a timing test: a population of the largest accepted size with a deadline
    // of 50 ms returns long before it could evaluate it (the bound is loose on purpose).
    auto ss = testworlds::discWorld();
    auto p = planner(ss);
    const std::size_t waypoints = 8;
    p->setWaypoints(waypoints);
    p->setPopulationSize(static_cast<unsigned>(ompl_mcoa::kMaxSearchMemoryBytes / (8 * 2 * waypoints)));
    const auto t0 = std::chrono::steady_clock::now();
    ss->solve(ob::timedPlannerTerminationCondition(0.05));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, 2.0);
}

TEST(PlannerInputs, ADeadlineInsideOneLongEvaluationCutsIt)
{
    // Structural, not a timing test: every motion check costs 20 us (a busy wait), so one
    // evaluation of a 1000-waypoint candidate costs 1001 checks, about 20 ms. The condition
    // turns true 50 checks into the search, inside the first evaluation: the evaluation is cut (the
    // planner asks the condition within 1 ms of an evaluation's progress), so far fewer than
    // one evaluation's checks are made and no evaluation completes.
    class Slow : public ob::MotionValidator
    {
    public:
        Slow(const ob::SpaceInformationPtr &si, ob::MotionValidatorPtr inner)
          : ob::MotionValidator(si), inner_(std::move(inner))
        {
        }
        bool checkMotion(const ob::State *a, const ob::State *b) const override
        {
            wait();
            return inner_->checkMotion(a, b);
        }
        bool checkMotion(const ob::State *a, const ob::State *b, std::pair<ob::State *, double> &last) const override
        {
            wait();
            return inner_->checkMotion(a, b, last);
        }
        mutable std::atomic<std::size_t> checks{0};

    private:
        void wait() const
        {
            ++checks;
            const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
            while (std::chrono::steady_clock::now() < until)
            {
            }
        }
        ob::MotionValidatorPtr inner_;
    };
    auto ss = testworlds::free({1.0, 5.0}, {9.0, 5.0});
    auto si = ss->getSpaceInformation();
    auto slow = std::make_shared<Slow>(si, si->getMotionValidator());
    si->setMotionValidator(slow);
    auto p = planner(ss);
    p->setWaypoints(1000);
    p->setPopulationSize(50);
    p->set("polish", "0");
    p->set("local_refinement", "0");
    ss->setup();
    // The checks before the search (the straight line, evaluated to choose the endpoints) are
    // not counted: the count starts at the condition's first call.
    std::size_t base = 0;
    bool asked = false;
    const auto status = ss->solve(ob::PlannerTerminationCondition(
        [&]
        {
            if (!asked)
                base = slow->checks.load();
            asked = true;
            return slow->checks.load() >= base + 50;
        }));
    EXPECT_EQ(p->evaluationCount(), 0u);
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
    EXPECT_LT(slow->checks.load() - base, 500u) << "the first evaluation ran on after the deadline";
}
