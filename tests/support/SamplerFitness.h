#pragma once
/// \file SamplerFitness.h
/// \brief The check both worlds' segment samplers share: WaypointProblem's fitness with the
/// state validity checker's SegmentSampler and without it (one isValid() per sample) is the
/// same double, bit for bit, on random decision vectors.

#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <random>
#include <vector>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/base/goals/GoalState.h>

#include "ompl_mcoa/planners/WaypointProblem.h"

namespace ompl_mcoa::test
{
    /// Compares the two fitness values on `count` uniform vectors of the problem with
    /// `waypoints` waypoints between the setup's start and goal, drawn from `rng`. Returns how
    /// many of them were infeasible (a test wants enough rejected segments to mean something).
    inline std::size_t expectSameFitnessWithAndWithoutSampler(const ompl::geometric::SimpleSetup &ss,
                                                              std::size_t waypoints, std::mt19937_64 &rng,
                                                              int count = 3000)
    {
        const auto pd = ss.getProblemDefinition();
        const auto *start = pd->getStartState(0);
        const auto *goal = pd->getGoal()->as<ompl::base::GoalState>()->getState();
        WaypointProblem fast(ss.getSpaceInformation(), ss.getOptimizationObjective(), start, goal, waypoints);
        WaypointProblem plain(ss.getSpaceInformation(), ss.getOptimizationObjective(), start, goal, waypoints);
        plain.setSegmentSampler(false);
        EXPECT_TRUE(fast.usesSegmentSampler());
        EXPECT_FALSE(plain.usesSegmentSampler());
        std::size_t infeasible = 0;
        for (int k = 0; k < count; ++k)
        {
            std::vector<double> x(fast.dimension());
            for (std::size_t j = 0; j < x.size(); ++j)
                x[j] = std::uniform_real_distribution<double>(fast.lowerBounds()[j], fast.upperBounds()[j])(rng);
            const double f = fast.fitness(x.data()), g = plain.fitness(x.data());
            EXPECT_EQ(std::memcmp(&f, &g, sizeof f), 0) << "vector " << k;
            if (std::memcmp(&f, &g, sizeof f) != 0)
                break;
            infeasible += !WaypointProblem::isFeasibleFitness(f);
        }
        return infeasible;
    }
}  // namespace ompl_mcoa::test
