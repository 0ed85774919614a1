#pragma once
/// \file PathRefiner.h
/// \brief Post-processing of a found path: the generic tautening of the planner layer
/// (tautenPath, planners/PathPolish.h: it only uses the SpaceInformation's MotionValidator), and
/// a grid-specific refinement through the visibility of the walls' convex corners. Both only
/// ever return a valid path no longer than their input.
///
/// Why two: the optimizer (MCOA, or any planner) decides the route - which side of each wall
/// the path passes; it converges only slowly to the exact corner positions, so its raw length
/// stays a little above the route's best. tautenPath() pulls the path tight generically (any
/// OMPL space with interpolate()); refineThroughCorners() makes it exactly taut on a grid and
/// may also switch to a better route close by (within `corridor` cells of the path).

#include <functional>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/PathPolish.h"
#include "ompl_mcoa/worlds/grid/Optimum.h"

namespace ompl_mcoa::worlds::grid
{
    /// The generic tautening lives once, in the planner layer (PathPolish.h).
    using ompl_mcoa::tautenPath;

    /// Grid-specific: the shortest path through the path's own vertices and the convex corners
    /// within `corridor` cells of it (A* with exact visibility), repeated while it improves (at
    /// most `maxPasses`). The input's own edges are in that graph, so the result is never
    /// longer. With a corridor covering the map this is the exact optimum. Points are (x, y)
    /// map coordinates. \p stop (may be empty) is asked at every step of the search; once it
    /// answers true the best path of the passes finished so far is returned (the input itself
    /// when none finished).
    GridPath refineThroughCorners(const GridValidity &validity, const std::vector<Point> &path, double corridor = 2.0,
                                  unsigned int maxPasses = 4, const std::function<bool()> &stop = {});

    /// The same on an OMPL path whose states are RealVectorStateSpace(2) (x, y); replaces the
    /// path's states when it got shorter and returns whether it did.
    bool refineThroughCorners(const GridValidity &validity, ompl::geometric::PathGeometric &path, double corridor = 2.0,
                              unsigned int maxPasses = 4, const std::function<bool()> &stop = {});
}  // namespace ompl_mcoa::worlds::grid
