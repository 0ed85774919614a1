#pragma once
/// \file MCOA.h
/// \brief Source compatibility: the planner is ompl_mcoa::MCOAPlanner (MCOAPlanner.h), named
/// apart from the algorithm ompl_mcoa::optim::MCOA. `ompl_mcoa::MCOA` remains an alias of it.

#include "ompl_mcoa/planners/MCOAPlanner.h"

namespace ompl_mcoa
{
    /// The planner under its former name (prefer MCOAPlanner).
    using MCOA = MCOAPlanner;
}  // namespace ompl_mcoa
