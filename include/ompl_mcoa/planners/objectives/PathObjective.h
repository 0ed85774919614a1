#pragma once
/// \file PathObjective.h
/// \brief A whole-path objective (docs/objectives.md): a base objective (path length, the UAV
/// world's J1..J4, any additive objective that prefers smaller costs) plus the terms of
/// PathTerms.h, soft and hard.
///
/// \code
/// auto base = std::make_shared<ob::PathLengthOptimizationObjective>(si);
/// auto obj = std::make_shared<objectives::PathObjective>(si, base,
///     objectives::parsePathTerms("turn/limit=45/leg=1/weight=2+curvature/radius=1/hard"));
/// ss.setOptimizationObjective(obj);
/// \endcode
///
/// It is an OMPL OptimizationObjective and a PathCostObjective:
/// - the waypoint planners of this library minimise pathCost(): the base's whole-path cost plus
///   every soft term's weight x value;
/// - OMPL's planners see motionCost(): the base's motion cost plus the soft clearance term over
///   the motion, the additive part (turns, curvature, climbs and AOL need more than two states).
/// A path that breaks a hard limit costs kHardLimitCost x (1 + v / (1 + v)), v > 0 the sum of the
/// terms' normalised violations (PathEvaluation::violation), in [kHardLimitCost,
/// 2 kHardLimitCost): a finite cost, so a waypoint search ranks such paths among themselves by
/// how far they are from the limits (the feasibility signal), above every path within them.
/// Such a path is no solution: withinLimits(cost) is false, and mcoa_benchmark counts the run as
/// a failure. A soft cost of kHardLimitCost or more is cut just below it.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_mcoa/planners/PathCostObjective.h"
#include "ompl_mcoa/planners/objectives/PathGeometry.h"
#include "ompl_mcoa/planners/objectives/PathTerms.h"

namespace ompl_mcoa::objectives
{
    /// The clearance of a state, of which only min(clearance, cap) matters (a world may stop
    /// searching at cap). Must be thread-safe.
    using ClearanceFunction = std::function<double(const ompl::base::State *state, double cap)>;

    /// Everything about one path under a PathObjective.
    struct PathEvaluation
    {
        double base{0};              ///< the base objective's cost
        std::vector<double> values;  ///< each term's value(), in the order of terms()
        std::vector<bool> met;       ///< each term's hard limit met (true for a soft-only term)
        double violation{0};         ///< sum of the hard terms' normalised violations (0: all met)
        bool withinLimits{true};     ///< every hard limit met
        double cost{0};              ///< what pathCost() returns
    };

    class PathObjective : public ompl::base::OptimizationObjective, public PathCostObjective
    {
    public:
        /// The penalty band of a path that breaks a hard limit (see the file comment).
        static constexpr double kHardLimitCost = 1e9;

        /// \p base: null means path length. \p terms: each with its weight resolved (a term with
        /// a share but no weight is refused: resolve it with calibrateTerms()). \p clearance:
        /// empty means the validity checker's clearance(). Throws std::invalid_argument naming
        /// the problem (a space without a position part, climb on fewer than 3 coordinates,
        /// horizontal on other than 3, a base that prefers larger costs, a share not resolved).
        PathObjective(const ompl::base::SpaceInformationPtr &si, ompl::base::OptimizationObjectivePtr base,
                      std::vector<PathTerm> terms, ClearanceFunction clearance = {});

        ompl::base::Cost stateCost(const ompl::base::State *s) const override;
        ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        ompl::base::Cost initialCost(const ompl::base::State *s) const override;
        ompl::base::Cost terminalCost(const ompl::base::State *s) const override;
        /// The base's informed sampler: valid because every term adds a non-negative cost.
        ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                 unsigned int maxNumberCalls) const override;

        ompl::base::Cost pathCost(const std::vector<const ompl::base::State *> &states) const override;

        /// The base cost, every term and the hard limits of a path (start to goal).
        PathEvaluation evaluate(const std::vector<const ompl::base::State *> &states) const;
        PathEvaluation evaluate(const ompl::geometric::PathGeometric &path) const;

        /// True for a cost of a path within every hard limit.
        static bool withinLimits(ompl::base::Cost c)
        {
            return c.value() < kHardLimitCost;
        }

        /// True when \p objective is a PathObjective with at least one hard limit.
        static bool hasHardLimit(const ompl::base::OptimizationObjective &objective);

        /// How far \p path is from the hard limits of \p objective (PathEvaluation::violation):
        /// 0 when it meets them all or \p objective has none. A planner reports a path above 0
        /// as an approximate solution with this difference (docs/objectives.md).
        static double limitViolation(const ompl::base::OptimizationObjective &objective,
                                     const ompl::geometric::PathGeometric &path);

        /// The base's threshold, and never by a path that breaks a hard limit: such a path is no
        /// solution whatever the threshold (an infinite one included).
        bool isSatisfied(ompl::base::Cost c) const override;

        const std::vector<PathTerm> &terms() const
        {
            return terms_;
        }
        const ompl::base::OptimizationObjectivePtr &base() const
        {
            return base_;
        }
        const PositionReader &positions() const
        {
            return reader_;
        }
        /// The clearance term's sampling step along a motion (band / 4), 0 without one.
        double clearanceStep() const
        {
            return clearanceStep_;
        }
        /// The soft terms' part of the cost of a path's states (without the base, without limits).
        double softCost(const PathEvaluation &e) const;

    private:
        double baseCost(const std::vector<const ompl::base::State *> &states) const;
        /// Integral of max(0, band - clearance) over the motion (midpoint samples), and the least
        /// sample into \p least.
        double clearanceDeficit(const ompl::base::State *a, const ompl::base::State *b, double band,
                                double *least) const;
        void evaluateTerm(std::size_t k, const Polyline &line, const std::vector<const ompl::base::State *> &states,
                          PathEvaluation &e) const;

        ompl::base::OptimizationObjectivePtr base_;
        const PathCostObjective *baseWhole_{nullptr};
        std::vector<PathTerm> terms_;
        ClearanceFunction clearance_;
        PositionReader reader_;
        double clearanceStep_{0};
        int clearanceTerm_{-1};  ///< index of the clearance term, -1 when none
    };

    /// Resolves every share of \p terms into a weight from a reference path (the world's exact
    /// shortest path on the grids): weight = share x base cost(reference) / value(reference),
    /// where value is the term's value on the reference; when that value is 0 (a straight
    /// reference), one unit of the value stands in for it (weight = share x base cost). Terms
    /// with a weight are unchanged. Throws std::invalid_argument when \p reference is empty and a
    /// share is to be resolved.
    std::vector<PathTerm> calibrateTerms(const ompl::base::SpaceInformationPtr &si,
                                         const ompl::base::OptimizationObjectivePtr &base, std::vector<PathTerm> terms,
                                         const std::vector<const ompl::base::State *> &reference,
                                         const ClearanceFunction &clearance = {});
}  // namespace ompl_mcoa::objectives
