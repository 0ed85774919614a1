// The climb-limit lift (ClimbLimit.h): known answers, the profile against its definition on
// random paths (every segment within the slope, start and goal kept, the least profile above the
// path within their reach), what it leaves alone, and the refinement that meets a hard climb
// limit with it (the planner's `lift`). Well under a second.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "TestWorlds.h"
#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/planners/ClimbLimit.h"
#include "ompl_mcoa/planners/pipeline/Refinement.h"
#include "ompl_mcoa/planners/objectives/PathObjective.h"
#include "ompl_mcoa/planners/objectives/PathTerms.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_mcoa::liftToClimbLimit;
using ompl_mcoa::objectives::PathObjective;
using Points = std::vector<std::vector<double>>;
using testworlds::pathOf;
using testworlds::pointsOf;

namespace
{
    const testworlds::LogLevel quiet(ompl::msg::LOG_ERROR);
    const ob::PlannerTerminationCondition never([] { return false; });
    const double kPi = 3.14159265358979323846;
    const double kDeg = kPi / 180.0;  // the lift takes radians, as the climb term does

    /// A 3-D box [0, 100]^2 x [0, 50] whose ground is z >= ground(x) (every state above it valid).
    ob::SpaceInformationPtr air(std::function<double(double)> ground = [](double) { return -1.0; })
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(3);
        ob::RealVectorBounds b(3);
        b.setLow(0.0);
        b.setHigh(100.0);
        b.setHigh(2, 50.0);
        space->setBounds(b);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(
            [space, ground](const ob::State *s)
            {
                const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
                return space->satisfiesBounds(s) && v[2] >= ground(v[0]);
            });
        si->setStateValidityCheckingResolution(0.001);
        si->setup();
        return si;
    }

    /// The profile by its definition, O(n^2): each interior state at the highest of every state's
    /// altitude less slope times their horizontal distance along the path, within the start's and
    /// the goal's reach.
    std::vector<double> expectedProfile(const Points &p, double slope)
    {
        const std::size_t n = p.size();
        std::vector<double> s(n, 0.0), z(n);
        for (std::size_t i = 1; i < n; ++i)
            s[i] = s[i - 1] + std::hypot(p[i][0] - p[i - 1][0], p[i][1] - p[i - 1][1]);
        for (std::size_t i = 0; i < n; ++i)
        {
            double lifted = -1e300;
            for (std::size_t j = 0; j < n; ++j)
                lifted = std::max(lifted, p[j][2] - slope * std::fabs(s[i] - s[j]));
            z[i] = std::min({lifted, p[0][2] + slope * s[i], p[n - 1][2] + slope * (s[n - 1] - s[i])});
        }
        z.front() = p.front()[2], z.back() = p.back()[2];
        return z;
    }
}  // namespace

TEST(ClimbLimit, AKnownAnswer)
{
    // A spike of 10 over a horizontal run of 10 each way, limit 30 degrees (slope 0.577): the
    // spike stays, its neighbours rise to 10 - 5.77 (the least that meets the slope), the rest
    // is within it.
    const auto si = air();
    og::PathGeometric p = pathOf(si, {{0, 0, 0}, {10, 0, 0}, {20, 0, 10}, {30, 0, 0}, {40, 0, 0}});
    ASSERT_TRUE(liftToClimbLimit(p, 30.0 * kDeg));
    const Points q = pointsOf(p);
    const double t = std::tan(30.0 * kPi / 180.0);
    EXPECT_NEAR(q[1][2], 10.0 - 10.0 * t, 1e-6);
    EXPECT_DOUBLE_EQ(q[2][2], 10.0);
    EXPECT_NEAR(q[3][2], 10.0 - 10.0 * t, 1e-6);
    EXPECT_DOUBLE_EQ(q[0][2], 0.0);
    EXPECT_DOUBLE_EQ(q[4][2], 0.0);
    for (std::size_t i = 0; i < q.size(); ++i)
        EXPECT_DOUBLE_EQ(q[i][0], 10.0 * static_cast<double>(i));
}

TEST(ClimbLimit, AStateBeyondTheStartsReachComesDown)
{
    // One unit from a start at 0, a state at 10 cannot be reached within 30 degrees: it comes
    // down to the start's reach, tan(30) above it.
    const auto si = air();
    og::PathGeometric p = pathOf(si, {{0, 0, 0}, {1, 0, 10}, {20, 0, 0}});
    ASSERT_TRUE(liftToClimbLimit(p, 30.0 * kDeg));
    EXPECT_NEAR(pointsOf(p)[1][2], std::tan(30.0 * kPi / 180.0), 1e-9);
}

TEST(ClimbLimit, WhatItLeavesAlone)
{
    const auto si = air();
    const Points within{{0, 0, 0}, {10, 0, 5}, {20, 0, 0}};
    og::PathGeometric p = pathOf(si, within);
    EXPECT_FALSE(liftToClimbLimit(p, 30.0 * kDeg));  // already within the limit
    EXPECT_EQ(pointsOf(p), within);
    // A goal 40 above a start 10 away: no altitudes meet 30 degrees on these positions.
    const Points beyond{{0, 0, 0}, {5, 0, 30}, {10, 0, 40}};
    og::PathGeometric far = pathOf(si, beyond);
    EXPECT_FALSE(liftToClimbLimit(far, 30.0 * kDeg));
    EXPECT_EQ(pointsOf(far), beyond);
    // Limits outside (0, 90), two states, a plane.
    og::PathGeometric steep = pathOf(si, {{0, 0, 0}, {10, 0, 20}, {20, 0, 0}});
    EXPECT_FALSE(liftToClimbLimit(steep, 0.0 * kDeg));
    EXPECT_FALSE(liftToClimbLimit(steep, 90.0 * kDeg));
    og::PathGeometric two = pathOf(si, {{0, 0, 0}, {1, 0, 0.9}});
    EXPECT_FALSE(liftToClimbLimit(two, 30.0 * kDeg));
    const auto si2 = testworlds::freeSe2(10);
    og::PathGeometric flat = pathOf(si2, {{0, 0, 0}, {1, 0, 3}, {2, 0, 0}});
    EXPECT_FALSE(liftToClimbLimit(flat, 30.0 * kDeg));
}

TEST(ClimbLimit, RandomPathsGetTheLeastProfileWithinTheSlope)
{
    const auto si = air();
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> xy(0.0, 100.0), z(0.0, 50.0), limit(5.0, 60.0);
    std::size_t changed = 0;
    for (int trial = 0; trial < 300; ++trial)
    {
        const std::size_t n = 3 + trial % 12;
        Points pts(n);
        for (auto &q : pts)
            q = {xy(rng), xy(rng), z(rng)};
        // The lift takes the slope 1e-9 of itself below the limit's (ClimbLimit.cpp).
        const double lim = limit(rng), slope = std::tan(lim * kPi / 180.0) * (1.0 - 1e-9);
        og::PathGeometric p = pathOf(si, pts);
        if (!liftToClimbLimit(p, lim * kDeg))
            continue;
        ++changed;
        const Points q = pointsOf(p);
        const std::vector<double> want = expectedProfile(pts, slope);
        for (std::size_t i = 0; i < n; ++i)
        {
            EXPECT_EQ(q[i][0], pts[i][0]);
            EXPECT_EQ(q[i][1], pts[i][1]);
            EXPECT_NEAR(q[i][2], want[i], 1e-9 * (1.0 + std::fabs(want[i]))) << "trial " << trial << ", state " << i;
            if (i + 1 < n)
            {
                EXPECT_LE(std::fabs(q[i + 1][2] - q[i][2]),
                          slope * std::hypot(q[i + 1][0] - q[i][0], q[i + 1][1] - q[i][1]) + 1e-9);
            }
        }
    }
    EXPECT_GT(changed, 100u);  // most random paths are steep and within the goal's reach
}

TEST(ClimbLimit, TheRefinementLiftsAPathOverARidgeToAHardLimit)
{
    // A ridge of height 20 between x = 45 and 55; the path jumps it in 4 units of run each way
    // (79 degrees). Under a hard climb limit of 30 degrees only the lift meets it (the corners
    // have no radius to round to); with `lift` off the path stays outside the limit.
    const auto si = air([](double x) { return x > 45.0 && x < 55.0 ? 20.0 : 0.0; });
    const auto opt =
        std::make_shared<PathObjective>(si, nullptr, ompl_mcoa::objectives::parsePathTerms("climb/limit=30/hard"));
    const og::PathGeometric jump =
        pathOf(si, {{5, 50, 1}, {41, 50, 1}, {45, 50, 21}, {55, 50, 21}, {59, 50, 1}, {95, 50, 1}});
    ASSERT_TRUE(jump.check());
    auto pso = ompl_mcoa::optim::createAlgorithm("PSO");
    ompl_mcoa::WaypointSearch search(*pso, {}, ompl_mcoa::Frame::Line);
    search.setProblem(std::make_unique<ompl_mcoa::WaypointProblem>(si, opt, jump.getState(0), jump.getState(5), 4));
    const auto limited = [&](bool lift)
    {
        ompl_mcoa::Refinement r;
        r.settings().lift = lift;
        EXPECT_EQ(r.lifts(*opt), lift);
        og::PathGeometric p(jump);
        ob::Cost c = search.problem().pathCost(p);
        EXPECT_FALSE(PathObjective::withinLimits(c));
        r.roundToLimits(search, opt, p, c, never);
        EXPECT_TRUE(p.check());
        return PathObjective::withinLimits(c) && PathObjective::withinLimits(search.problem().pathCost(p));
    };
    EXPECT_TRUE(limited(true));
    EXPECT_FALSE(limited(false));
    EXPECT_DOUBLE_EQ(ompl_mcoa::hardClimbLimit(*opt), 30.0 * kDeg);  // radians, as the term's
    const auto soft =
        std::make_shared<PathObjective>(si, nullptr, ompl_mcoa::objectives::parsePathTerms("climb/limit=30/weight=1"));
    EXPECT_EQ(ompl_mcoa::hardClimbLimit(*soft), 0.0);  // a soft term is no limit to lift to
}
