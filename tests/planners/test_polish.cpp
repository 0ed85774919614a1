// PathPolish: the generic, deterministic tightening the planners and the worlds share.
#include <cmath>

#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "ompl_mcoa/planners/PathPolish.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    og::PathGeometric polyline(const ob::SpaceInformationPtr &si, const std::vector<std::pair<double, double>> &pts)
    {
        og::PathGeometric p(si);
        ob::ScopedState<> s(si->getStateSpace());
        for (const auto &q : pts)
        {
            s[0] = q.first;
            s[1] = q.second;
            p.append(s.get());
        }
        return p;
    }
}  // namespace

TEST(PathPolish, GreedyShortcutKeepsEndpointsAndDropsWhatIsVisible)
{
    auto ss = testworlds::discWorld();
    const auto si = ss->getSpaceInformation();
    // Around the disc's top with redundant vertices: (1,5) -> (2,7.5) -> (3,7.6) -> (5,7.5) -> (7,7.6) -> (9,5).
    auto path = polyline(si, {{1, 5}, {2, 7.5}, {3, 7.6}, {5, 7.5}, {7, 7.6}, {9, 5}});
    ASSERT_TRUE(path.check());
    auto cut = ompl_mcoa::greedyShortcut(path);
    EXPECT_TRUE(cut.check());
    EXPECT_LT(cut.getStateCount(), path.getStateCount());
    EXPECT_GE(cut.getStateCount(), 3u);  // the disc blocks the straight line
    EXPECT_EQ(si->distance(cut.getState(0), path.getState(0)), 0.0);
    EXPECT_EQ(si->distance(cut.getStates().back(), path.getStates().back()), 0.0);
    EXPECT_LT(cut.length(), path.length());
}

TEST(PathPolish, GreedyShortcutStopsWhenTheConditionIsTrue)
{
    auto ss = testworlds::discWorld();
    const auto si = ss->getSpaceInformation();
    auto path = polyline(si, {{1, 5}, {2, 7.5}, {3, 7.6}, {5, 7.5}, {7, 7.6}, {9, 5}});
    // Already true: every state is kept, no motion is checked.
    const auto kept = ompl_mcoa::greedyShortcut(path, ob::plannerAlwaysTerminatingCondition());
    ASSERT_EQ(kept.getStateCount(), path.getStateCount());
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        EXPECT_EQ(si->distance(kept.getState(i), path.getState(i)), 0.0);
    // Never true: the same as without a condition.
    const auto cut = ompl_mcoa::greedyShortcut(path, ob::plannerNonTerminatingCondition());
    EXPECT_EQ(cut.getStateCount(), ompl_mcoa::greedyShortcut(path).getStateCount());
}

TEST(PathPolish, TautenReachesTheOptimumAroundABox)
{
    // A box [4, 6] x [3, 7] between (1, 5) and (9, 5): the shortest path runs through the
    // corners (4, 7) and (6, 7), length 2 sqrt(13) + 2.
    const testworlds::Obstacles box{{}, {testworlds::Box{4.0, 3.0, 6.0, 7.0}}};
    auto ss = testworlds::plane(box, {1.0, 5.0}, {9.0, 5.0});
    const auto si = ss->getSpaceInformation();
    auto path = polyline(si, {{1, 5}, {1, 9}, {9, 9}, {9, 5}});
    ASSERT_TRUE(path.check());
    const double before = path.length();
    EXPECT_TRUE(ompl_mcoa::tautenPath(si, path));
    EXPECT_TRUE(path.check());
    EXPECT_TRUE(testworlds::pathValidFine(path, box));
    const double opt = 2.0 * std::sqrt(13.0) + 2.0;
    EXPECT_LT(path.length(), before);
    EXPECT_GE(path.length(), opt - 1e-6);
    EXPECT_LT(path.length(), opt * 1.001);
}

TEST(PathPolish, TautenRefusesAnInvalidPath)
{
    auto ss = testworlds::discWorld();
    const auto si = ss->getSpaceInformation();
    auto path = polyline(si, {{1, 5}, {9, 5}});
    EXPECT_FALSE(ompl_mcoa::tautenPath(si, path));
    EXPECT_EQ(path.getStateCount(), 2u);
}
