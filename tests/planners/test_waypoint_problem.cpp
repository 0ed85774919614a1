// WaypointProblem and StateEncoder: encodings, refusals, fitness ranking, scalarisation.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DiscreteStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/TimeStateSpace.h>

#include "TestWorlds.h"
#include "ompl_mcoa/optim/Problem.h"
#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/WaypointProblem.h"
#include "ompl_mcoa/planners/pipeline/WaypointSearch.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_mcoa::StateEncoder;
using ompl_mcoa::WaypointProblem;

namespace
{
    ob::SpaceInformationPtr setUp(const ob::StateSpacePtr &space)
    {
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    std::shared_ptr<ob::SE3StateSpace> se3()
    {
        auto s = std::make_shared<ob::SE3StateSpace>();
        ob::RealVectorBounds b(3);
        b.setLow(-2.0);
        b.setHigh(3.0);
        s->setBounds(b);
        return s;
    }
}  // namespace

TEST(StateEncoder, RealVectorRoundTrip)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(5);
    space->setBounds(-1.0, 4.0);
    auto si = setUp(space);
    StateEncoder enc(space);
    ASSERT_EQ(enc.dimension(), 5u);
    EXPECT_EQ(enc.lowerBounds()[3], -1.0);
    EXPECT_EQ(enc.upperBounds()[3], 4.0);
    ob::ScopedState<> s(space);
    const double x[5] = {0.5, -1.0, 4.0, 2.25, 3.0};
    enc.decode(x, s.get());
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(s[i], x[i]);
    double y[5];
    enc.encode(s.get(), y);
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(y[i], x[i]);
}

TEST(StateEncoder, SE2AndSE3)
{
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds b(2);
    b.setLow(0.0);
    b.setHigh(10.0);
    se2->setBounds(b);
    setUp(se2);
    StateEncoder e2(se2);
    EXPECT_EQ(e2.dimension(), 3u);
    EXPECT_NEAR(e2.upperBounds()[2], M_PI, 1e-15);

    auto space = se3();
    auto si = setUp(space);
    StateEncoder e3(space);
    EXPECT_EQ(e3.dimension(), 6u);  // 3 position + 3 rotation vector
    std::vector<double> reals;
    ob::ScopedState<ob::SE3StateSpace> s(space);
    s.random();
    space->copyToReals(reals, s.get());
    EXPECT_EQ(reals.size(), 7u);  // copyToReals: x y z qx qy qz qw

    // Every point of the box decodes to a valid state with a unit quaternion, and
    // encode(decode(x)) == x for |v| <= pi.
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 500; ++k)
    {
        double x[6], y[6];
        for (int i = 0; i < 6; ++i)
            x[i] = e3.lowerBounds()[i] + u(gen) * (e3.upperBounds()[i] - e3.lowerBounds()[i]);
        e3.decode(x, s.get());
        EXPECT_TRUE(si->satisfiesBounds(s.get()));
        const auto &r = s->rotation();
        EXPECT_NEAR(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w, 1.0, 1e-12);
        e3.encode(s.get(), y);
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(x[i], y[i], 1e-12);
        ob::ScopedState<ob::SE3StateSpace> t(space);
        e3.decode(y, t.get());
        EXPECT_NEAR(space->distance(s.get(), t.get()), 0.0, 1e-9);
        if (std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5]) < M_PI - 1e-6)
        {
            for (int i = 3; i < 6; ++i)
                EXPECT_NEAR(x[i], y[i], 1e-9);
        }
    }
    // A known rotation: 90 degrees about z.
    const double q[6] = {0, 0, 0, 0, 0, M_PI / 2};
    e3.decode(q, s.get());
    EXPECT_NEAR(s->rotation().z, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(s->rotation().w, std::sqrt(0.5), 1e-12);
}

TEST(StateEncoder, CompoundOfSpaces)
{
    auto r2 = std::make_shared<ob::RealVectorStateSpace>(2);
    r2->setBounds(0.0, 1.0);
    auto space = r2 + se3();
    setUp(space);
    StateEncoder enc(space);
    EXPECT_EQ(enc.dimension(), 8u);
}

TEST(StateEncoder, RefusesUnsupportedSpacesNamingThem)
{
    auto unbounded = std::make_shared<ob::RealVectorStateSpace>(2);
    unbounded->setName("MyUnboundedPlane");
    ob::RealVectorBounds b(2);
    b.setLow(0.0);
    b.setHigh(std::numeric_limits<double>::infinity());
    unbounded->setBounds(b);
    try
    {
        StateEncoder e(unbounded);
        FAIL() << "accepted an unbounded space";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("MyUnboundedPlane"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("unbounded"), std::string::npos) << e.what();
    }
    // Finite bounds whose width overflows: as good as unbounded.
    auto wide = std::make_shared<ob::RealVectorStateSpace>(1);
    wide->setBounds(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
    try
    {
        StateEncoder e(wide);
        FAIL() << "accepted a space of infinite width";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("too wide"), std::string::npos) << e.what();
    }
    auto discrete = std::make_shared<ob::DiscreteStateSpace>(0, 5);
    discrete->setName("Cells");
    setUp(discrete);
    try
    {
        StateEncoder e(discrete);
        FAIL() << "accepted a discrete space";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("Cells"), std::string::npos) << e.what();
    }
    auto time = std::make_shared<ob::TimeStateSpace>();
    EXPECT_THROW(StateEncoder{time}, std::invalid_argument);
}

TEST(WaypointProblem, FreeStraightLineFitnessIsItsLength)
{
    auto ss = testworlds::free({1.0, 1.0}, {9.0, 7.0});
    auto si = ss->getSpaceInformation();
    auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    WaypointProblem p(si, opt, ss->getProblemDefinition()->getStartState(0),
                      ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState(), 4);
    EXPECT_EQ(p.dimension(), 8u);
    EXPECT_TRUE(p.ascending());
    const auto line = p.straightLine();
    EXPECT_NEAR(p.fitness(line.data()), 10.0, 1e-12);
    EXPECT_EQ(p.fitnessCalls(), 1u);
    const auto e = p.evaluate(line.data());
    EXPECT_TRUE(e.valid);
    EXPECT_NEAR(e.cost.value(), 10.0, 1e-12);
    // a detour is longer
    auto detour = line;
    detour[1] += 1.0;
    EXPECT_GT(p.fitness(detour.data()), 10.0);
}

TEST(WaypointProblem, FeasibleAlwaysRanksAboveInfeasible)
{
    auto ss = testworlds::discWorld();
    auto si = ss->getSpaceInformation();
    auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    WaypointProblem p(si, opt, ss->getProblemDefinition()->getStartState(0),
                      ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState(), 3);
    // straight line crosses the disc: infeasible
    const auto line = p.straightLine();
    const auto e = p.evaluate(line.data());
    EXPECT_FALSE(e.valid);
    EXPECT_GT(e.invalidFraction, 0.0);
    EXPECT_LT(e.invalidFraction, 1.0);
    // the chord through the disc is 4 of the 8 units: about half invalid
    EXPECT_NEAR(e.invalidFraction, 0.5, 0.05);
    // a huge feasible detour (along the top border) still ranks better
    const std::vector<double> far = {1.0, 10.0, 5.0, 10.0, 9.0, 10.0};
    const auto f = p.evaluate(far.data());
    EXPECT_TRUE(f.valid);
    EXPECT_LT(f.fitness, e.fitness);
    // a path that grazes less of the disc is less invalid
    const std::vector<double> partial = {3.0, 6.5, 5.0, 6.5, 7.0, 6.5};
    const auto g = p.evaluate(partial.data());
    EXPECT_FALSE(g.valid);
    EXPECT_LT(g.invalidFraction, e.invalidFraction);
    EXPECT_LT(g.fitness, e.fitness);
    EXPECT_FALSE(WaypointProblem::isFeasibleFitness(g.fitness));
    EXPECT_TRUE(WaypointProblem::isFeasibleFitness(f.fitness));
}

TEST(WaypointProblem, ReversedOrderObjectiveIsScalarisedDescending)
{
    auto ss = testworlds::discWorld();
    auto si = ss->getSpaceInformation();
    auto opt = std::make_shared<ob::MaximizeMinClearanceObjective>(si);
    WaypointProblem p(si, opt, ss->getProblemDefinition()->getStartState(0),
                      ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState(), 3);
    EXPECT_FALSE(p.ascending());
    const std::vector<double> near = {3.0, 7.5, 5.0, 7.5, 7.0, 7.5};  // passes 0.5 above the disc
    const std::vector<double> far = {3.0, 9.5, 5.0, 9.5, 7.0, 9.5};   // passes 2.5 above it
    const auto a = p.evaluate(near.data()), b = p.evaluate(far.data());
    ASSERT_TRUE(a.valid && b.valid);
    EXPECT_TRUE(opt->isCostBetterThan(b.cost, a.cost));
    EXPECT_LT(b.fitness, a.fitness);  // better in the objective's order => smaller fitness
}

namespace
{
    class TurnCount : public ob::PathLengthOptimizationObjective, public ompl_mcoa::PathCostObjective
    {
    public:
        using ob::PathLengthOptimizationObjective::PathLengthOptimizationObjective;
        mutable int calls{0};
        ob::Cost pathCost(const std::vector<const ob::State *> &states) const override
        {
            ++calls;
            return ob::Cost(static_cast<double>(states.size()) * 100.0);
        }
    };
}  // namespace

TEST(WaypointProblem, UsesWholePathCostWhenTheObjectiveOffersIt)
{
    auto ss = testworlds::free({1.0, 1.0}, {9.0, 1.0});
    auto si = ss->getSpaceInformation();
    auto opt = std::make_shared<TurnCount>(si);
    WaypointProblem p(si, opt, ss->getProblemDefinition()->getStartState(0),
                      ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState(), 2);
    const auto line = p.straightLine();
    EXPECT_EQ(p.fitness(line.data()), 400.0);
    EXPECT_EQ(opt->calls, 1);
}

TEST(WaypointProblem, EncodeKeepsAShortPathsGeometry)
{
    auto ss = testworlds::discWorld();
    auto si = ss->getSpaceInformation();
    auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    const ob::State *start = ss->getProblemDefinition()->getStartState(0);
    const ob::State *goal = ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState();
    WaypointProblem p(si, opt, start, goal, 7);
    og::PathGeometric path(si);
    ob::ScopedState<> mid(si->getStateSpace());
    mid[0] = 5.0;
    mid[1] = 8.0;
    path.append(start);
    path.append(mid.get());
    path.append(goal);
    ASSERT_TRUE(path.check());
    const auto x = p.encode(path);
    ASSERT_EQ(x.size(), 14u);
    const auto e = p.evaluate(x.data());
    EXPECT_TRUE(e.valid);
    EXPECT_NEAR(e.cost.value(), path.length(), 1e-9);
    // a long path is resampled at equal arc length
    path.interpolate(50);
    const auto y = p.encode(path);
    EXPECT_NEAR(p.decode(y.data()).length(), path.length(), 1e-9);
}

TEST(WaypointSearch, LineFrameIsATranslationWhoseZeroIsTheStraightLine)
{
    auto ss = testworlds::discWorld();
    auto si = ss->getSpaceInformation();
    auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    const ob::State *start = ss->getProblemDefinition()->getStartState(0);
    const ob::State *goal = ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState();
    auto pso = ompl_mcoa::optim::createAlgorithm("PSO");
    ompl_mcoa::WaypointSearch search(*pso, {}, ompl_mcoa::Frame::Line);
    search.setProblem(std::make_unique<WaypointProblem>(si, opt, start, goal, 3));
    const WaypointProblem &abs = search.problem();
    for (double v : search.straightLine())
        EXPECT_EQ(v, 0.0);
    // waypoints at x = 3, 5, 7 on y = 5: the box [0, 10] shifts by them
    EXPECT_EQ(search.frame().lowerBounds()[0], -3.0);
    EXPECT_EQ(search.frame().upperBounds()[3], 5.0);
    const std::vector<double> xa = {3.0, 8.0, 5.0, 8.0, 7.0, 8.0};
    std::vector<double> xl = xa;
    const auto ref = abs.straightLine();
    for (std::size_t j = 0; j < xl.size(); ++j)
        xl[j] -= ref[j];
    EXPECT_DOUBLE_EQ(search.frame().fitness(xl.data()), abs.fitness(xa.data()));
    const auto back = search.encodeInFrame(search.decode(xl.data()));
    for (std::size_t j = 0; j < xl.size(); ++j)
        EXPECT_NEAR(back[j], xl[j], 1e-12);
}

TEST(WaypointProblem, RejectsZeroWaypoints)
{
    auto ss = testworlds::free({1.0, 1.0}, {9.0, 1.0});
    auto si = ss->getSpaceInformation();
    auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    EXPECT_THROW(WaypointProblem(si, opt, ss->getProblemDefinition()->getStartState(0),
                                 ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState(), 0),
                 std::invalid_argument);
}

TEST(WaypointProblem, TheInterruptStopsAFitnessBetweenSegments)
{
    auto ss = testworlds::discWorld();
    auto si = ss->getSpaceInformation();
    auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    const ob::State *start = ss->getProblemDefinition()->getStartState(0);
    const ob::State *goal = ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState();
    WaypointProblem p(si, opt, start, goal, 1000);
    std::mt19937 gen(3);
    std::vector<double> x(p.dimension());
    for (std::size_t j = 0; j < x.size(); ++j)
        x[j] = std::uniform_real_distribution<double>(p.lowerBounds()[j], p.upperBounds()[j])(gen);
    std::size_t polls = 0;
    p.setInterrupt([&] { return ++polls >= 10; });
    EXPECT_THROW(p.fitness(x.data()), ompl_mcoa::optim::EvaluationInterrupted);
    EXPECT_EQ(polls, 10u);                             // stops at the first true answer
    EXPECT_EQ(p.fitnessCalls(), 0u);                   // an interrupted evaluation is not counted
    const double full = p.evaluate(x.data()).fitness;  // evaluate() is never interrupted
    EXPECT_EQ(polls, 10u);
    // Never true: polled before each segment it checks, and the same value. evaluate() has
    // recorded every segment (SegmentCache.h), so p checks none; a new problem checks them all.
    polls = 0;
    p.setInterrupt([&] { return ++polls == 0; });
    EXPECT_EQ(p.fitness(x.data()), full);
    EXPECT_EQ(polls, 0u);
    EXPECT_EQ(p.fitnessCalls(), 1u);
    WaypointProblem q(si, opt, start, goal, 1000);
    q.setInterrupt([&] { return ++polls == 0; });
    EXPECT_EQ(q.fitness(x.data()), full);
    EXPECT_GE(polls, 1001u);
}

TEST(WaypointProblem, EncodeSplitsTheFirstLongestSegmentFirst)
{
    // Segments of lengths 2, 2, 1 on y = 0: four waypoints split the first 2, then the second
    // (1, 1, 1, 1, 1); a fifth splits the first of the five equal ones.
    auto ss = testworlds::free({0.0, 0.0}, {5.0, 0.0});
    auto si = ss->getSpaceInformation();
    auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    const ob::State *start = ss->getProblemDefinition()->getStartState(0);
    const ob::State *goal = ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState();
    og::PathGeometric path(si);
    ob::ScopedState<> s(si->getStateSpace());
    for (double px : {0.0, 2.0, 4.0, 5.0})
    {
        s[0] = px;
        s[1] = 0.0;
        path.append(s.get());
    }
    WaypointProblem four(si, opt, start, goal, 4);
    EXPECT_EQ(four.encode(path), (std::vector<double>{1, 0, 2, 0, 3, 0, 4, 0}));
    WaypointProblem five(si, opt, start, goal, 5);
    EXPECT_EQ(five.encode(path), (std::vector<double>{0.5, 0, 1, 0, 2, 0, 3, 0, 4, 0}));
}

TEST(WaypointSearch, ARunsBoxMovesTheZeroOntoItsAnchorButNotTheEncoding)
{
    // A run anchored at a path (the planner's seed box): the frame's zero becomes the path, the
    // box shrinks around it within the space's, and a path outside the box still encodes
    // exactly (the optimizer clamps its own initial points).
    auto ss = testworlds::discWorld();
    auto si = ss->getSpaceInformation();
    auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    const ob::State *start = ss->getProblemDefinition()->getStartState(0);
    const ob::State *goal = ss->getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState();
    auto pso = ompl_mcoa::optim::createAlgorithm("PSO");
    ompl_mcoa::optim::Restarts::Settings box;
    box.margin = 0.05;  // of the range 10: 0.5
    box.block = 2;
    ompl_mcoa::WaypointSearch search(*pso, box, ompl_mcoa::Frame::Line);
    search.setProblem(std::make_unique<WaypointProblem>(si, opt, start, goal, 2));
    const std::vector<double> detour = {4.0, 8.0, 6.0, 8.0};  // absolute: (4, 8), (6, 8)
    const og::PathGeometric detourPath = search.problem().decode(detour.data());
    ompl_mcoa::optim::Restarts::Seeds seeds;
    seeds.anchor = detour;
    seeds.boxed = {{5.0, 9.8, 6.0, 8.0}};
    search.restarts().startRun(seeds);
    for (double v : search.encodeInFrame(detourPath))
        EXPECT_NEAR(v, 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(search.frame().lowerBounds()[0], -0.5);
    EXPECT_DOUBLE_EQ(search.frame().upperBounds()[0], 1.5);  // the boxed seed's 5, plus the margin
    EXPECT_DOUBLE_EQ(search.frame().upperBounds()[1], 2.0);  // 9.8 + 0.5, cut at the space's 10
    // the straight line lies outside the box and still round-trips exactly
    const og::PathGeometric line(si, start, goal);
    const auto xl = search.encodeInFrame(line);
    EXPECT_LT(xl[1], search.frame().lowerBounds()[1]);
    const og::PathGeometric back = search.decode(xl.data());
    ASSERT_EQ(back.getStateCount(), 4u);
    EXPECT_NEAR(back.length(), line.length(), 1e-12);
}
