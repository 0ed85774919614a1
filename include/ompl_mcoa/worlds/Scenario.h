#pragma once
/// \file Scenario.h
/// \brief A ready-to-solve world: an OMPL SimpleSetup (space, validity checker, motion
/// validator, start, goal, objective) plus what the command line and the benchmark need to
/// report and draw a result. The planner never sees this type: a world is data plus OMPL objects.
/// The clearance of a state (for reports) is the validity checker's clearance().

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

namespace ompl_mcoa::worlds
{
    /// Options that apply to every world; a world ignores what it has no use for.
    struct ScenarioOptions
    {
        std::optional<std::vector<double>> start;  ///< world coordinates (grid: cell "c,r")
        std::optional<std::vector<double>> goal;
        /// Whole-path terms added to the world's objective (docs/objectives.md), as a spec
        /// "turn/limit=45/leg=1/share=0.3+curvature/radius=2/hard"; replaces a UAV world file's
        /// path_objective. Unset: the world's own objective.
        std::optional<std::string> objective;
    };

    class Scenario
    {
    public:
        virtual ~Scenario() = default;

        /// "uav", "grid20", or the file it was read from.
        virtual std::string name() const = 0;
        /// "uav" or "grid": a label for logs and the plot data. Behaviour never depends on it:
        /// what differs between worlds is asked of the virtual methods below.
        virtual std::string kind() const = 0;

        /// A fresh SimpleSetup with start, goal and objective set; no planner chosen.
        virtual ompl::geometric::SimpleSetupPtr makeSetup() const = 0;

        /// World coordinates of a state, as the JSON output reports them.
        virtual std::vector<double> toWorld(const ompl::base::State *state) const = 0;

        /// Length of a path in world units.
        virtual double pathLength(const ompl::geometric::PathGeometric &path) const
        {
            return path.length();
        }

        /// The true optimal path length when the world knows it (grids), NaN otherwise (and NaN
        /// when computing it did not finish within setOptimumTimeLimit(); optimumNote() says so).
        /// Worlds whose optimum is costly compute it at the first call, not before.
        virtual double optimum() const
        {
            return std::numeric_limits<double>::quiet_NaN();
        }

        /// How long optimum() may spend computing the optimum, in seconds; 0: do not compute it;
        /// +infinity (the default): no limit. Takes effect at the first optimum() call.
        virtual void setOptimumTimeLimit(double seconds)
        {
            (void)seconds;
        }

        /// Why optimum() is NaN in a world that has one (skipped, or not computed in time); empty
        /// otherwise.
        virtual std::string optimumNote() const
        {
            return {};
        }

        /// A world-specific refinement of a found path (grids: through the walls' convex corners),
        /// for planners that accept one (MetaheuristicPlanner::setPathRefiner); empty when the
        /// world has none. It changes the path in place and returns whether it did; it stops soon
        /// once the termination condition it is given is true.
        using PathRefiner =
            std::function<bool(ompl::geometric::PathGeometric &, const ompl::base::PlannerTerminationCondition &)>;
        virtual PathRefiner pathRefiner() const
        {
            return {};
        }

        /// The script under scripts/plot/ that draws this world and a result on it
        /// ("plot_grid.py"); programs run it through programs::plotResult().
        virtual std::string plotScript() const = 0;

        /// Everything a plot needs about the world (map cells or terrain and threats, the
        /// optimal path when known), as JSON.
        virtual nlohmann::json describe() const = 0;
    };

    using ScenarioPtr = std::shared_ptr<Scenario>;

    /// Builds a scenario from a name or a file: "uav" (the paper's world, default), a UAV world
    /// file (.yaml/.yml/.json), "grid20"/"grid40"/"grid60", a MovingAI .map or a .ppm/.pgm image.
    /// Throws std::invalid_argument (unknown name) or std::runtime_error (a malformed file; the
    /// message names the file, the line and the problem).
    ScenarioPtr makeScenario(const std::string &spec, const ScenarioOptions &options = {});

    /// The names makeScenario() knows without a file.
    std::vector<std::string> builtinScenarios();
}  // namespace ompl_mcoa::worlds
