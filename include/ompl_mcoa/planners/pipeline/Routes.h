#pragma once
/// \file Routes.h
/// \brief The pipeline's route stage: the route classes of the first-path race's feasibility
/// roadmap, for the search to choose among (RouteSet.h says why).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <ompl/base/Cost.h>
#include <ompl/base/GenericParam.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/pipeline/PlannerRunner.h"
#include "ompl_mcoa/planners/SerialPRMstar.h"
#include "ompl_mcoa/planners/pipeline/RouteSet.h"

namespace ompl_mcoa
{
    /// The pipeline's route stage (MetaheuristicPlanner; the portfolio has none): after the first
    /// paths, the race's roadmap grows on while its shortest path keeps getting shorter (within the
    /// first-path time) and gives up to `routes` distinct paths; each is reduced, refined and
    /// reported like a first path, and held as a route with the first paths.
    class RouteStage
    {
    public:
        struct Settings
        {
            /// Routes taken from the roadmap (routes; 1: its shortest path only).
            unsigned int routes{4};
            /// After the first path the roadmap doubles its milestones (at most kMaxDoublings
            /// times) while its any-angle route, cut taut, gets shorter by more than this fraction
            /// within kPatience doublings (route_gain; 0: no growth).
            double gain{0.005};
            /// The roadmap's share of the search from then on, in validity and motion checks
            /// against the optimizer's (one per segment of an evaluation) (route_share): at a
            /// restart, while it has had less, it grows by one doubling at most within what is
            /// left of its share and its any-angle route joins the routes; 0: it grows only after
            /// the first path. Checks, not seconds, so that a run is the same for one seed.
            double share{0.2};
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

        /// Fills \p routes from the first paths and, when the race had a roadmap (ctx.raceRoadmap),
        /// from it (grown first, see Settings::gain).
        void run(SearchContext &ctx, const std::vector<ompl::geometric::PathGeometric> &paths, RouteSet &routes,
                 const ompl::base::PlannerTerminationCondition &ptc) const;
        /// At a restart: the roadmap grows within its share (Settings::share) and its new routes
        /// join \p routes.
        void extend(SearchContext &ctx, RouteSet &routes, const ompl::base::PlannerTerminationCondition &ptc) const;

    private:
        /// Doublings without a gain after which the roadmap stops growing, and doublings at most.
        static constexpr unsigned kPatience = 2;
        static constexpr unsigned kMaxDoublings = 2;
        /// Rounds of tautenPath on the any-angle route when the growth is judged.
        static constexpr unsigned kTautenRounds = 5;

        /// The scalarised cost of the roadmap's any-angle route cut taut (infinity when there is
        /// none).
        double shortestTaut(SearchContext &ctx, const SerialPRM &prm) const;
        /// The counted checks so far (the roadmap runs on the counted copy of the world).
        static std::uint64_t checks(SearchContext &ctx);
        /// The roadmap's routes (its any-angle route and, with \p alternatives, its distinct
        /// shortest paths), each reduced, refined and reported like a first path, into \p routes.
        void harvest(SearchContext &ctx, const SerialPRM &prm, RouteSet &routes,
                     const ompl::base::PlannerTerminationCondition &ptc, bool alternatives) const;
        /// Grows the roadmap (see Settings::gain).
        void grow(SearchContext &ctx, SerialPRM &prm, const ompl::base::PlannerTerminationCondition &ptc) const;

        Settings settings_;
    };
}  // namespace ompl_mcoa
