#pragma once
/// \file PlannerFactory.h
/// \brief Planners by name: every optimizer of the core as a MetaheuristicPlanner (MCOA as
/// MCOAPlanner), and the OMPL planners of OmplPlanners.h (the benchmarks' references and the
/// warm-start planners; Benchmark-safe BIT*/ABIT*).

#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "ompl_mcoa/planners/OmplPlanners.h"

namespace ompl_mcoa
{
    struct PlannerInfo
    {
        std::string name;         ///< canonical name, e.g. "MCOA" or "RRTstar"
        std::string description;  ///< one line
        bool metaheuristic;       ///< true for the optimizers of the core
    };

    /// Every planner makePlanner() knows: the core's optimizers (in the registry's order), then
    /// the OMPL planners of listOmplPlanners().
    std::vector<PlannerInfo> listPlanners();

    /// Creates a planner by name, case-insensitively. Throws std::invalid_argument listing the
    /// valid names when the name is unknown.
    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /// The canonical spelling of a planner name, or "" when unknown.
    std::string canonicalPlannerName(const std::string &name);
}  // namespace ompl_mcoa
