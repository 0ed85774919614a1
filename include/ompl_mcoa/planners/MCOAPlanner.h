#pragma once
/// \file MCOAPlanner.h
/// \brief The drop-in planner: MetaheuristicPlanner with the MCOA optimizer (optim::MCOA, the
/// algorithm of Wang et al. 2025; this class is the OMPL planner around it).
///
/// \code
/// #include <ompl_mcoa/planners/MCOAPlanner.h>
/// ss.setPlanner(std::make_shared<ompl_mcoa::MCOAPlanner>(ss.getSpaceInformation()));
/// ss.solve(1.0);
/// \endcode
///
/// Parameters: those of MetaheuristicPlanner plus MCOA's strategy switches `opposition`
/// (every | init | off), `centroid` (0/1) and `competition` (0/1), and
/// `opposition_updates_best`, all through params().setParam(name, value). The planner's name
/// (getName()) is "MCOA".

#include "ompl_mcoa/planners/MetaheuristicPlanner.h"

namespace ompl_mcoa
{
    class MCOAPlanner : public MetaheuristicPlanner
    {
    public:
        explicit MCOAPlanner(const ompl::base::SpaceInformationPtr &si) : MetaheuristicPlanner(si, "MCOA")
        {
        }
    };
}  // namespace ompl_mcoa
