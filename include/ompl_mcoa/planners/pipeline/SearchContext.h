#pragma once
/// \file SearchContext.h
/// \brief What the stages of a metaheuristic planner's pipeline share during one search (from
/// the first solve() to clear()): the world as OMPL gives it, the optimizer's side of the search,
/// the best path, the refinement, and the counted copy of the world the OMPL planners inside run
/// on. The planner owns all of it; the stages (FirstPath.h, Search.h, Rescue.h, CoPlannerStage.h)
/// hold none of it.

#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/BestPath.h"
#include "ompl_mcoa/planners/CountedChecks.h"
#include "ompl_mcoa/planners/WarmStart.h"
#include "ompl_mcoa/planners/pipeline/Refinement.h"
#include "ompl_mcoa/planners/pipeline/RouteSet.h"
#include "ompl_mcoa/planners/pipeline/WaypointSearch.h"

namespace ompl_mcoa
{
    struct SearchContext
    {
        std::string name;  ///< the planner's name, for log lines
        ompl::base::SpaceInformationPtr si;
        ompl::base::OptimizationObjectivePtr opt;
        std::shared_ptr<const StateEncoder> encoder;
        std::unique_ptr<WaypointSearch> search;
        BestPath *best{nullptr};
        const Refinement *refinement{nullptr};
        WarmStartMode mode{WarmStartMode::Auto};
        /// Whether the straight line of the search is valid (set by the first-path stage).
        bool lineValid{false};
        /// A path the user gave (MetaheuristicPlanner::setWarmStartPath), or null.
        std::shared_ptr<const ompl::geometric::PathGeometric> userPath;
        /// Schedules the search has begun in the current solve().
        unsigned int schedules{0};
        /// Wall time the OMPL planners of the pipeline spent (first path, rescue, restarts' new
        /// routes; seconds, the whole search).
        double plannerSeconds{0.0};
        /// Why the last solve() ended (for the log and the Benchmark's properties).
        std::string stopReason;
        /// The route classes the search holds (Routes.h; empty in the portfolio).
        RouteSet routes;
        /// The first-path race's planners and roadmap (the route stage and the portfolio's
        /// roadmap co-planner go on with the roadmap).
        ompl::base::PlannerPtr raceRoadmap;
        ompl::base::ProblemDefinitionPtr raceRoadmapPdef;
        /// The checks and the time the route stage has had since the first path (its share).
        std::uint64_t routeChecks{0};
        double routeSeconds{0.0};
        /// The scalarised cost of the last any-angle route the route stage refined, and the
        /// roadmap's milestones when its any-angle route was last searched.
        double lastRouteCost{std::numeric_limits<double>::infinity()};
        std::size_t routeMilestones{0};

        /// Whether the mode runs OMPL planners in this search (the line is invalid, or always).
        bool runsPlanners() const
        {
            return runsPlanner(mode, lineValid);
        }
        /// The counted copy of the world, created at its first use (its set-up draws OMPL's
        /// random numbers for the projection planners, so when it is made is part of a seed's
        /// run).
        bool hasCounted() const
        {
            return counted_ != nullptr;
        }
        const std::shared_ptr<const CountedSpace> &counted() const
        {
            return counted_;
        }
        const std::shared_ptr<const CountedSpace> &counted()
        {
            if (!counted_)
                counted_ = std::make_shared<const CountedSpace>(si, opt);
            return counted_;
        }
        /// The search's cost of a path (the problem is read at each call: it can be replaced).
        ompl::base::Cost pathCost(const ompl::geometric::PathGeometric &path) const
        {
            return search->problem().pathCost(path);
        }
        /// Offers a path to the best path with its cost: true when it became the best.
        bool offer(const ompl::geometric::PathGeometric &path, const ompl::base::Cost &cost, BestPath::Source source)
        {
            return best->offer(std::make_shared<ompl::geometric::PathGeometric>(path), cost, source);
        }
        /// offer() of a found path, its corners rounded first when it breaks a hard limit and
        /// the rounding makes it better (Refinement::roundToLimits).
        bool offerRounded(ompl::geometric::PathGeometric path, ompl::base::Cost cost, BestPath::Source source,
                          const ompl::base::PlannerTerminationCondition &ptc)
        {
            refinement->roundToLimits(*search, opt, path, cost, ptc);
            return offer(path, cost, source);
        }

    private:
        std::shared_ptr<const CountedSpace> counted_;
    };
}  // namespace ompl_mcoa
