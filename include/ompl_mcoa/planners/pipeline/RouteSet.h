#pragma once
/// \file RouteSet.h
/// \brief The route classes a waypoint search chooses among, kept apart (niching).
///
/// Why: the optimizer tightens a path inside its route class (the thin tube of valid paths
/// around it, which feasible-above-infeasible ranking keeps it in); it does not cross an
/// obstacle to a better class. So the search holds several routes, each with the best path the
/// search has made of it, and runs the optimizer on one route at a time (a run's box is around
/// that route alone): the route the search makes cheapest is the one it keeps, whatever route
/// the first planner happened to find.
///
/// The routes come from the first-path race's feasibility roadmap (RouteStage: the roadmap grown
/// on a little, then its distinct shortest paths, SerialPRM::routes) and from the first-path
/// planner's new paths at restarts (restart_planner). Two paths are one route when the straight
/// segments between their points at equal arc-length fractions are all valid (sameRoute).

#include <cstddef>
#include <vector>

#include <ompl/base/Cost.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_mcoa
{
    /// Whether \p a and \p b (valid paths between the same ends) are one route class as far as
    /// \p samples matched points show: every motion from a's point to b's point at the same
    /// arc-length fraction is valid (then the straight-line homotopy between them is valid at
    /// those fractions).
    bool sameRoute(const ompl::base::SpaceInformationPtr &si, const ompl::geometric::PathGeometric &a,
                   const ompl::geometric::PathGeometric &b, std::size_t samples = 32);

    class RouteSet
    {
    public:
        struct Route
        {
            ompl::geometric::PathGeometric path;  ///< the best path of the route so far
            ompl::base::Cost cost;
            unsigned int runs{0};  ///< optimizer runs on it so far
        };

        void clear()
        {
            routes_.clear();
            current_ = 0;
            turn_ = 0;
        }
        bool empty() const
        {
            return routes_.empty();
        }
        std::size_t size() const
        {
            return routes_.size();
        }
        const Route &operator[](std::size_t i) const
        {
            return routes_[i];
        }
        /// The route the current run searches.
        std::size_t current() const
        {
            return current_;
        }
        /// The cheapest route.
        std::size_t cheapest(const ompl::base::OptimizationObjective &opt) const;

        /// Adds a valid path of cost \p cost as a route unless it is on one already held: then
        /// that route keeps the better of the two paths. Returns the route's index.
        std::size_t add(const ompl::base::SpaceInformationPtr &si, const ompl::base::OptimizationObjective &opt,
                        ompl::geometric::PathGeometric path, const ompl::base::Cost &cost);
        /// Route \p r's path when \p cost is better than its own.
        void improve(std::size_t r, const ompl::base::OptimizationObjective &opt,
                     const ompl::geometric::PathGeometric &path, const ompl::base::Cost &cost);

        /// The route of the next run, which becomes current(): every other run the cheapest
        /// route, the runs between go to the routes not searched yet, cheapest first (once each);
        /// when every route has had its run, the cheapest.
        std::size_t next(const ompl::base::OptimizationObjective &opt);

    private:
        std::vector<Route> routes_;
        std::size_t current_{0};
        unsigned int turn_{0};
    };

}  // namespace ompl_mcoa
