// OmplCompat.h: the headers compiled against are the OMPL that CMake found, and each wrapper
// does on this OMPL what it promises on every supported one.
#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/RandomNumbers.h>

#include "TestWorlds.h"
#include "ompl_mcoa/planners/OmplCompat.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

TEST(OmplCompat, HeadersAreTheVersionCMakeFound)
{
    // A mismatch means the include path and the package config point at different OMPLs.
    EXPECT_EQ(ompl_mcoa::compat::omplVersion(), OMPL_MCOA_EXPECTED_OMPL_VERSION);
    EXPECT_TRUE(OMPL_MCOA_OMPL_AT_LEAST(1, 5, 0));
    EXPECT_FALSE(OMPL_MCOA_OMPL_AT_LEAST(OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION, OMPL_PATCH_VERSION + 1));
}

TEST(OmplCompat, PartialShortcutShortensADetourAndKeepsItValid)
{
    ompl::RNG::setSeed(11);
    auto ss = testworlds::discWorld();  // disc r = 2 at (5, 5), start (1, 5), goal (9, 5)
    auto si = ss->getSpaceInformation();
    og::PathGeometric path(si);
    ob::ScopedState<> s(si->getStateSpace());
    for (auto [x, y] : {std::pair{1.0, 5.0}, {1.0, 9.0}, {9.0, 9.0}, {9.0, 5.0}})
    {
        s[0] = x;
        s[1] = y;
        path.append(s.get());
    }
    path.interpolate(60);  // many states, so that the random attempts have segments to cut
    ASSERT_TRUE(path.check());
    const double before = path.length();  // 4 + 8 + 4
    ASSERT_NEAR(before, 16.0, 1e-9);

    og::PathSimplifier simplifier(si);
    EXPECT_TRUE(ompl_mcoa::compat::partialShortcutPath(simplifier, path));
    EXPECT_TRUE(path.check());
    EXPECT_LT(path.length(), before - 1.0);
    EXPECT_GE(path.length(), testworlds::tangentArcTangent(4.0, 2.0) - 1e-9);  // the true optimum
    const double *a = path.getState(0)->as<ob::RealVectorStateSpace::StateType>()->values;
    const double *b = path.getStates().back()->as<ob::RealVectorStateSpace::StateType>()->values;
    EXPECT_DOUBLE_EQ(a[0], 1.0);
    EXPECT_DOUBLE_EQ(a[1], 5.0);
    EXPECT_DOUBLE_EQ(b[0], 9.0);
    EXPECT_DOUBLE_EQ(b[1], 5.0);
}
