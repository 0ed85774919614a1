#pragma once
/// \file CountedChecks.h
/// \brief A SpaceInformation that counts the validity and motion checks made through it.
///
/// Why: the metaheuristic planners share their time with OMPL planners (the co-planners) in
/// rounds bounded by counts, not clocks, so that a run is reproducible per seed. An iteration of
/// one planner can cost a hundred times another's (one RRT* iteration rewires through dozens of
/// motion checks; a PRM* milestone connects to dozens of neighbours), so the fair count is the
/// checks themselves: the currency an optimizer's evaluation spends too (one motion check per
/// path segment). The copy forwards every check to the original space information's checker and
/// validator (whatever they are), so paths, validity and costs are the same; only the count is
/// new. The counter is atomic: planners that check from several threads count correctly.
/// Not carried over: a valid state sampler allocator set on the original (OMPL has no getter for
/// it); planners on the copy sample with the space's default.

#include <atomic>
#include <cstdint>
#include <memory>

#include <ompl/base/SpaceInformation.h>

namespace ompl_mcoa
{
    /// A new SpaceInformation over the same state space whose state validity checker and motion
    /// validator forward to `si`'s, adding one to `counter` per call (isValid, clearance is not
    /// counted; checkMotion). Same validity-checking resolution. Set up.
    ompl::base::SpaceInformationPtr countedSpaceInformation(const ompl::base::SpaceInformationPtr &si,
                                                            std::shared_ptr<std::atomic<std::uint64_t>> counter);
}  // namespace ompl_mcoa
