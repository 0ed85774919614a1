#pragma once
/// \file PathMetrics.h
/// \brief How every program scores and measures a path: one pathCost(), and the quality
/// figures the benchmark logs and mcoa_plan reports.

#include <cstddef>
#include <string>
#include <utility>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include "ompl_mcoa/worlds/Scenario.h"

namespace ompl_mcoa::programs
{
    /// The cost of a whole path under \p objective, as the planners of this library minimise
    /// it: PathCostObjective::pathCost() when the objective implements it (the UAV objective's
    /// J4 smoothness term needs three states at a time and is missing from OMPL's additive
    /// path.cost(objective)), else path.cost(objective). Null objective: the path's length.
    double pathCost(const ompl::base::OptimizationObjectivePtr &objective, const ompl::geometric::PathGeometric &path);

    /// Quality of one path in a scenario.
    struct PathQuality
    {
        static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
        double cost{nan};          ///< pathCost() under the setup's objective (the whole-path cost)
        double additiveCost{nan};  ///< OMPL's sum of motion costs (PathGeometric::cost): what RRT* minimises
        double length{nan};        ///< Scenario::pathLength()
        double clearance{nan};     ///< least StateValidityChecker::clearance() on the re-check's samples
        double turning{nan};       ///< sum of the angles between consecutive segments, degrees
        std::size_t states{0};     ///< states of the path, start and goal included
        bool correct{false};       ///< the independent re-check found every sample valid and in bounds
        double ratio{nan};         ///< length / Scenario::optimum() when the world knows its optimum
        double baseCost{nan};      ///< a PathObjective's base cost (the world's own objective)
        bool withinLimits{true};   ///< every hard limit of a PathObjective met
        std::vector<std::pair<std::string, double>> terms;  ///< a PathObjective's terms: name, value
        double maxCurvature{nan};                           ///< Bench-MR's maximum curvature (window kBenchMrWindow)
        double aol{nan};                                    ///< Bench-MR's angle over length, radians per unit length
        nlohmann::json world = nlohmann::json::array();     ///< the states in world coordinates
    };

    /// Bench-MR's point spacing for its maximum curvature (its maps' units; here world units).
    constexpr double kBenchMrWindow = 0.3;

    /// Measures paths of one scenario's setup. The validity re-check is independent of the
    /// planner's motion validator: point validity (and the state space's bounds) every
    /// 1e-4 of the space's maximum extent along every segment; the clearance is the validity
    /// checker's own clearance() on the same samples.
    class PathMeter
    {
    public:
        PathMeter(worlds::ScenarioPtr scenario, ompl::geometric::SimpleSetupPtr setup);
        PathQuality measure(const ompl::geometric::PathGeometric &path) const;

    private:
        worlds::ScenarioPtr scenario_;
        ompl::geometric::SimpleSetupPtr setup_;
        double step_;
    };

    /// A path's length over the world's optimum; NaN where there is no ratio: an optimum of 0 (the
    /// start is the goal), an infinite one (no path exists) or an unknown one (NaN).
    double lengthRatio(double length, double optimum);

    /// Sum of the angles between consecutive non-zero segments of a polyline, in degrees.
    double turningDegrees(const std::vector<std::vector<double>> &points);
}  // namespace ompl_mcoa::programs
