#pragma once
/// \file PathPolish.h
/// \brief Generic, deterministic path tightening for any OMPL space: it uses only the
/// SpaceInformation's MotionValidator and the state space's interpolate(). The planners'
/// polish (parameter `polish`) and the worlds' post-processing share these, so each lives once.
///
/// Deterministic on purpose: OMPL's PathSimplifier draws from a fresh ompl::RNG, which makes
/// its result depend on what ran before in the process.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_mcoa
{
    /// Greedy shortcut: from each kept state, jump to the farthest later state the
    /// MotionValidator connects to it. The endpoints are kept; the result has a subset of the
    /// path's states, in order. With \p ptc: once it is true (polled before every motion check)
    /// the states not yet passed are kept as they are, so the cost after a deadline is one
    /// motion check (the full pass makes up to n^2 / 2 of them on an n-state path).
    ompl::geometric::PathGeometric greedyShortcut(const ompl::geometric::PathGeometric &path);
    ompl::geometric::PathGeometric greedyShortcut(const ompl::geometric::PathGeometric &path,
                                                  const ompl::base::PlannerTerminationCondition &ptc);

    /// Shortcut (greedyShortcut) then, for `rounds` rounds, cut every interior vertex's corner as
    /// deep as the MotionValidator allows (bisection) and shortcut again; stops early once a
    /// round gains less than `tolerance` (relative length). Requires a valid path (returns false
    /// and leaves it untouched otherwise). Returns true when the path got shorter (by
    /// `si->distance`) and is valid.
    bool tautenPath(const ompl::base::SpaceInformationPtr &si, ompl::geometric::PathGeometric &path,
                    unsigned int rounds = 20, double tolerance = 1e-9);
}  // namespace ompl_mcoa

namespace ompl_mcoa
{
    /// Local refinement that keeps the number of states: every interior state slides toward the
    /// midpoint of its neighbours, as far as the MotionValidator accepts both of its segments
    /// (tried whole, then by bisection). A sweep never lengthens the path (the sum of the two
    /// distances is convex along the slide and smallest at the midpoint); the sweeps stop when
    /// one moves nothing, after `sweeps`, or when `ptc` is true. Returns whether a state moved.
    /// A valid path stays valid.
    bool slideVertices(ompl::geometric::PathGeometric &path, unsigned int sweeps,
                       const ompl::base::PlannerTerminationCondition &ptc);

    /// Each segment split at its middle (the geometry is unchanged), so that slideVertices() has
    /// states to bend the path around obstacles with.
    void subdivide(ompl::geometric::PathGeometric &path);
}  // namespace ompl_mcoa
