#pragma once
/// \file Refinement.h
/// \brief The pipeline's path improvement: what a found path goes through before it seeds the
/// search or is reported, and what the best path goes through at a restart and at the end.
///
/// In order, each result kept only when it is valid and better under the objective: the greedy
/// shortcut (`polish`), the local refinement (`local_refinement`: PathPolish.h's slideVertices
/// and greedyShortcut, on the search's waypoints), a world's own refiner
/// (MetaheuristicPlanner::setPathRefiner), and before the report OMPL's B-spline smoothing
/// (`simplify`) and the corners rounded to the objective's turning radius (`fillet`). So no step
/// can make a path worse or invalid. A found path that breaks a hard limit is rounded before it
/// is offered as the best (roundToLimits, SearchContext::offerRounded), and the local refinement
/// judges such a path by its rounding's cost (judged()). Every path a step checks
/// and costs counts as an evaluation of the search, within its budget (WaypointSearch::takePath).

#include <functional>

#include <ompl/base/Cost.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/GenericParam.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/pipeline/WaypointSearch.h"

namespace ompl_mcoa
{
    class Refinement
    {
    public:
        struct Settings
        {
            bool polish{false};             ///< greedy deterministic shortcut (parameter polish)
            bool localRefinement{true};     ///< slideVertices + greedyShortcut (local_refinement)
            unsigned int maxWaypoints{32};  ///< the seeds' bound (max_waypoints)
            /// OMPL's B-spline smoothing of the best path before it is reported (simplify).
            bool simplify{true};
            /// The local refinement also cuts every corner as deep as the motion validator allows
            /// (PathPolish.h's tautenPath), kept when better under the objective (tauten).
            bool tauten{true};
            /// Before the report, the corners rounded by arcs of the objective's minimum turning
            /// radius (CornerFillet.h; objectives with a curvature term only), kept when valid
            /// and better (fillet).
            bool fillet{true};
            /// A path that breaks a hard climb limit gets the least altitudes above its own that
            /// meet it (ClimbLimit.h), kept when valid and better, wherever a path is rounded to
            /// the limits (lift).
            bool lift{true};
        };
        /// A world's refiner: may change the path in place, returns whether it did; should stop
        /// soon once the condition is true.
        using PathRefiner =
            std::function<bool(ompl::geometric::PathGeometric &, const ompl::base::PlannerTerminationCondition &)>;

        Settings &settings()
        {
            return settings_;
        }
        const Settings &settings() const
        {
            return settings_;
        }
        /// Declares the stage's parameters on a planner's ParamSet (messages name \p planner,
        /// which must outlive the parameters, as a planner's name does).
        void declareParams(ompl::base::ParamSet &params, const std::string &planner);
        void setRefiner(PathRefiner refiner)
        {
            refiner_ = std::move(refiner);
        }
        bool hasRefiner() const
        {
            return static_cast<bool>(refiner_);
        }

        /// Polish, local refinement and the world's refiner on \p path of cost \p cost, on
        /// \p search's problem; keeps what is valid and better (updating path and cost). With
        /// \p seed the refined path may keep up to max_waypoints interior states (a planner's
        /// path before it seeds the search, whose waypoint count then adapts to it). Returns
        /// whether it changed.
        bool improve(const WaypointSearch &search, const ompl::base::OptimizationObjectivePtr &opt,
                     ompl::geometric::PathGeometric &path, ompl::base::Cost &cost,
                     const ompl::base::PlannerTerminationCondition &ptc, bool seed = false) const;

        /// The local refinement alone (two rounds of subdivide, slideVertices, greedyShortcut),
        /// represented on the search's waypoints when it fits them.
        bool refine(const WaypointSearch &search, const ompl::base::OptimizationObjectivePtr &opt,
                    ompl::geometric::PathGeometric &path, ompl::base::Cost &cost,
                    const ompl::base::PlannerTerminationCondition &ptc, bool seed = false) const;

        /// OMPL's B-spline smoothing (PathSimplifier::smoothBSpline, as simplifySolution() ends
        /// with) and the greedy shortcut, kept when valid and better (the final polish; with
        /// `simplify`); a result that breaks a hard limit is judged rounded (roundToLimits). The
        /// path may then have more states than the search's waypoints.
        bool simplify(const WaypointSearch &search, const ompl::base::OptimizationObjectivePtr &opt,
                      ompl::geometric::PathGeometric &path, ompl::base::Cost &cost,
                      const ompl::base::PlannerTerminationCondition &ptc) const;

        /// The path's corners rounded with arcs of the objective's curvature radius
        /// (filletCorners), kept when valid and better (the final step, with `fillet`). The path
        /// may then have more states than the search's waypoints.
        bool fillet(const WaypointSearch &search, const ompl::base::OptimizationObjectivePtr &opt,
                    ompl::geometric::PathGeometric &path, ompl::base::Cost &cost,
                    const ompl::base::PlannerTerminationCondition &ptc) const;

        /// The path's altitudes lifted to meet the objective's hard climb limit
        /// (liftToClimbLimit), kept when valid and better; only for a path that breaks a hard
        /// limit (with `lift`).
        bool lift(const WaypointSearch &search, const ompl::base::OptimizationObjectivePtr &opt,
                  ompl::geometric::PathGeometric &path, ompl::base::Cost &cost) const;

        /// fillet(), then lift(), for a path that breaks a hard limit
        /// (PathObjective::withinLimits): what a found path gets before it is offered as the
        /// best, so that under a curvature or a climb limit a path is a solution as soon as it
        /// can be rounded or lifted, not only at the report.
        bool roundToLimits(const WaypointSearch &search, const ompl::base::OptimizationObjectivePtr &opt,
                           ompl::geometric::PathGeometric &path, ompl::base::Cost &cost,
                           const ompl::base::PlannerTerminationCondition &ptc) const;

        /// What the best path goes through before the report: rounded (fillet, then lift),
        /// improved, rounded, smoothed (simplify), rounded; each step keeps only what is better.
        /// Under an evaluation budget the search has kept reserve() evaluations back: each
        /// rounding and each lift releases one, the other steps run without them.
        bool finish(WaypointSearch &search, const ompl::base::OptimizationObjectivePtr &opt,
                    ompl::geometric::PathGeometric &path, ompl::base::Cost &cost,
                    const ompl::base::PlannerTerminationCondition &ptc) const;

        /// Evaluations the search keeps back for the final roundings under an evaluation budget:
        /// kFilletReserve for each of fillet() and lift() that can act (rounds(), lifts()).
        std::size_t reserve(const ompl::base::OptimizationObjective &opt) const;
        /// Whether fillet() can round a path under \p opt: `fillet` on and the objective has a
        /// curvature radius.
        bool rounds(const ompl::base::OptimizationObjective &opt) const;
        /// Whether lift() can lift a path under \p opt: `lift` on and the objective has a hard
        /// climb limit.
        bool lifts(const ompl::base::OptimizationObjective &opt) const;
        /// The hard climb limit lift() lifts to, radians: 0 without one or with `lift` off.
        double liftLimit(const ompl::base::OptimizationObjective &opt) const;
        /// One per rounding of finish().
        static constexpr std::size_t kFilletReserve = 3;

    private:
        /// \p candidate becomes \p path (and its cost \p cost) when it is valid and better under
        /// the objective; the caller has counted it (WaypointSearch::takePath). With
        /// \p roundWithin, a candidate that breaks a hard limit is judged rounded
        /// (roundToLimits, under that condition).
        bool adoptIfBetter(const WaypointSearch &search, const ompl::base::OptimizationObjectivePtr &opt,
                           ompl::geometric::PathGeometric candidate, ompl::geometric::PathGeometric &path,
                           ompl::base::Cost &cost, const ompl::base::PlannerTerminationCondition *roundWithin) const;
        /// The cost \p path (of cost \p cost) is judged by in the local refinement: its own, or
        /// where it breaks a hard limit, its rounding's (roundToLimits), as every found path is
        /// offered. So a taut cut that meets a turning radius with corners on an obstacle, which
        /// a costly term (a threat, a clearance band) punishes, does not win over a bend that
        /// breaks the radius only until it is rounded. An infinite \p cost (a path not costed
        /// yet, which any valid refinement may replace) stays infinite unless the path breaks a
        /// hard limit that the rounding serves.
        ompl::base::Cost judged(const WaypointSearch &search, const ompl::base::OptimizationObjectivePtr &opt,
                                ompl::geometric::PathGeometric path, ompl::base::Cost cost,
                                const ompl::base::PlannerTerminationCondition &ptc) const;
        /// The candidate cut taut (tautenPath) when that is better under the objective (judged())
        /// and fits \p most states.
        void tautenIfBetter(const WaypointSearch &search, const ompl::base::OptimizationObjectivePtr &opt,
                            ompl::geometric::PathGeometric &candidate, std::size_t most,
                            const ompl::base::PlannerTerminationCondition &ptc) const;
        /// Rounds of tautenPath's corner cuts per refinement.
        static constexpr unsigned kTautenRounds = 5;
        /// Sweeps of slideVertices per refinement.
        static constexpr unsigned kSlideSweeps = 30;
        /// B-spline steps of the final smoothing (PathSimplifier::simplify uses 3).
        static constexpr unsigned kSmoothSteps = 3;

        Settings settings_;
        PathRefiner refiner_;
    };
}  // namespace ompl_mcoa
