#pragma once
/// \file MCOA.h
/// \brief The drop-in planner: MetaheuristicPlanner with the MCOA optimizer.
///
/// \code
/// #include <ompl_mcoa/planners/MCOA.h>
/// ss.setPlanner(std::make_shared<ompl_mcoa::MCOA>(ss.getSpaceInformation()));
/// ss.solve(1.0);
/// \endcode
///
/// Parameters: those of MetaheuristicPlanner plus MCOA's strategy switches `opposition`
/// (every | init | off), `centroid` (0/1) and `competition` (0/1), and
/// `opposition_updates_best`, all through params().setParam(name, value).

#include "ompl_mcoa/planners/MetaheuristicPlanner.h"

namespace ompl_mcoa
{
    class MCOA : public MetaheuristicPlanner
    {
    public:
        explicit MCOA(const ompl::base::SpaceInformationPtr &si) : MetaheuristicPlanner(si, "MCOA") {}
    };
}  // namespace ompl_mcoa
