#pragma once
/// \file Routes.h
/// \brief The pipeline's route stage: the route classes of the first-path race's feasibility
/// roadmap, for the search to choose among (RouteSet.h says why).

#include <cstddef>
#include <string>
#include <vector>

#include <ompl/base/Cost.h>
#include <ompl/base/GenericParam.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/pipeline/PlannerRunner.h"
#include "ompl_mcoa/planners/pipeline/RouteSet.h"

namespace ompl_mcoa
{
    /// The pipeline's route stage (MetaheuristicPlanner; the portfolio has none): after the first
    /// paths, the race's roadmap grows on to `route_growth` times its milestones (within the
    /// first-path time) and gives up to `routes` distinct paths; each is reduced, refined and
    /// reported like a first path, and held as a route with the first paths.
    class RouteStage
    {
    public:
        struct Settings
        {
            /// Routes taken from the roadmap (routes; 1: its shortest path only).
            unsigned int routes{4};
            /// The roadmap's milestones after the first path, as a multiple of those it had then
            /// (route_growth; 1: no growth).
            double growth{4.0};
        };

        Settings &settings()
        {
            return settings_;
        }
        const Settings &settings() const
        {
            return settings_;
        }
        void declareParams(ompl::base::ParamSet &params, const std::string &planner);

        /// Fills \p routes from the first paths and, when the race had a roadmap, from it
        /// (growing for at most \p seconds).
        void run(SearchContext &ctx, const PlannerRunner::Runs &race,
                 const std::vector<ompl::geometric::PathGeometric> &paths, RouteSet &routes,
                 const ompl::base::PlannerTerminationCondition &ptc, double seconds) const;

    private:
        Settings settings_;
    };
}  // namespace ompl_mcoa
