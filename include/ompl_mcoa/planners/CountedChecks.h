#pragma once
/// \file CountedChecks.h
/// \brief A SpaceInformation that counts the validity and motion checks made through it, and an
/// OptimizationObjective that counts the motion costs computed through it.
///
/// Why: the metaheuristic planners share their time with OMPL planners (the co-planners) in
/// rounds bounded by counts, not clocks, so that a run is reproducible per seed. An iteration of
/// one planner can cost a hundred times another's (one RRT* iteration rewires through dozens of
/// motion checks; a PRM* milestone connects to dozens of neighbours), so the fair count is the
/// checks themselves: the currency an optimizer's evaluation spends too (one motion check per
/// path segment). A call is a unit whatever its motion's length, so the
/// count is fair in calls, not in time: in the UAV world a co-planner's call (a tree's short
/// edges) took about a sixth of the time of an evaluation's (a path's long segments), measured
/// at 0.1 s (docs/planner.md, "Co-planner"). Weighing each call by the motion's segment count at
/// the checking resolution was tried and erred the other way (the UAV world's validator is exact,
/// its cost does not follow the resolution), so calls it is. The copy forwards every check to the original space
/// information's checker and validator (whatever they are), so paths, validity and costs are the same; only the count
/// is new. The counter is atomic: planners that check from several threads count correctly. Motion costs count too
/// (countedObjective): in a world whose cost is costly per motion (the UAV world's J1..J3 sample the terrain and the
/// threats along a segment) an RRT* iteration computes the costs of motions to dozens of neighbours and checks few of
/// them, and an optimizer's evaluation computes a cost per segment as well as a check. Not carried over: a valid state
/// sampler allocator set on the original (OMPL has no getter for it); planners on the copy sample with the space's
/// default.

#include <atomic>
#include <cstdint>
#include <memory>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_mcoa
{
    /// A new SpaceInformation over the same state space whose state validity checker and motion
    /// validator forward to `si`'s, adding one to `counter` per call (isValid, clearance is not
    /// counted; checkMotion). Same validity-checking resolution. Set up.
    ompl::base::SpaceInformationPtr countedSpaceInformation(const ompl::base::SpaceInformationPtr &si,
                                                            std::shared_ptr<std::atomic<std::uint64_t>> counter);

    /// The same path on `si` (paths of planners that ran on a counted copy have the copy as their
    /// space information; a path reported to a user must be on the user's).
    ompl::geometric::PathGeometric onSpaceInformation(const ompl::geometric::PathGeometric &path,
                                                      const ompl::base::SpaceInformationPtr &si);

    /// An objective that forwards everything to `opt` (costs, comparisons, heuristics, the cost
    /// threshold, the cost-to-go heuristic, the informed sampler), adding one to `counter` per
    /// motionCost() call. Only motionCost counts:
    /// it is the call whose cost depends on the world; the heuristics and the cost algebra are
    /// cheap by OMPL's contract.
    ompl::base::OptimizationObjectivePtr countedObjective(const ompl::base::OptimizationObjectivePtr &opt,
                                                          std::shared_ptr<std::atomic<std::uint64_t>> counter);

    /// A counted copy of a space information and of an objective that count into one counter:
    /// what the first-path race and the co-planners bound their turns with.
    struct CountedSpace
    {
        CountedSpace(const ompl::base::SpaceInformationPtr &si, const ompl::base::OptimizationObjectivePtr &opt);
        std::shared_ptr<std::atomic<std::uint64_t>> counter;
        ompl::base::SpaceInformationPtr si;              ///< countedSpaceInformation()
        ompl::base::OptimizationObjectivePtr objective;  ///< countedObjective()
    };
}  // namespace ompl_mcoa
