#pragma once
/// \file PortfolioPlanner.h
/// \brief A portfolio: the metaheuristic planner's search with OMPL's optimising planners beside
/// it (co-planners: Informed RRT* and a roadmap PRM*, SerialPRMstar), in rounds bounded by
/// counts. Its name says what runs: "<optimizer>+InformedRRTstar+SerialPRMstar", e.g.
/// "MCOA+InformedRRTstar+SerialPRMstar" (with co_planner set to one planner, that planner's
/// name in their place).
///
/// \code
/// ss.setPlanner(std::make_shared<ompl_mcoa::PortfolioPlanner>(ss.getSpaceInformation(), "MCOA"));
/// \endcode
///
/// Everything of MetaheuristicPlanner, plus the parameters co_planner (auto | off | one OMPL
/// planner), co_planner_share, co_planner_slice, co_planner_costs and optimizer_credit
/// (CoPlannerStage.h, docs/planner.md "The portfolio"). Its first-path race's roadmap is
/// SerialPRMstar, which the roadmap co-planner goes on growing.

#include <string>

#include "ompl_mcoa/planners/MetaheuristicPlanner.h"

namespace ompl_mcoa
{
    class PortfolioPlanner : public MetaheuristicPlanner
    {
    public:
        /// What the name adds to the optimizer's with co_planner auto.
        static const char *const kSuffix;

        /// `optimizerName`: any name of optim::listAlgorithms(); throws std::invalid_argument for
        /// an unknown one.
        explicit PortfolioPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &optimizerName = "MCOA");

        /// The portfolio's name for an optimizer ("MCOA+InformedRRTstar+SerialPRMstar").
        static std::string nameFor(const std::string &optimizer);
        /// The optimizer of a portfolio's name ("" when the name is not one).
        static std::string optimizerOf(const std::string &name);

        /// The co-planners' settings (set them through params()).
        const CoPlannerStage::Settings &coPlannerSettings() const
        {
            return co_.settings();
        }

    private:
        CoPlannerStage &co_;
        std::string optimizer_;
    };
}  // namespace ompl_mcoa
