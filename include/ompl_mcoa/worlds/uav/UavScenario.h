#pragma once
/// \file UavScenario.h
/// \brief The UAV world as an ompl_mcoa::worlds::Scenario (for mcoa_plan and the benchmark).

#include <string>

#include "ompl_mcoa/planners/objectives/PathTerms.h"
#include "ompl_mcoa/worlds/Scenario.h"
#include "ompl_mcoa/worlds/uav/UavProblem.h"
#include "ompl_mcoa/worlds/uav/World.h"

namespace ompl_mcoa::worlds::uav
{
    class UavScenario : public Scenario
    {
    public:
        /// options.start / options.goal: x, y[, z] with z above the terrain, as in a world
        /// file (two values keep the world's altitude). Throws std::invalid_argument naming
        /// the problem (a start inside a threat, ...). options.objective replaces the world's
        /// path_objective; a term with a share is refused (the UAV world has no reference path
        /// to calibrate it on).
        UavScenario(World world, std::string name, const ScenarioOptions &options = {});

        std::string name() const override
        {
            return name_;
        }
        std::string kind() const override
        {
            return "uav";
        }
        std::string plotScript() const override
        {
            return "plot_uav.py";
        }
        ompl::geometric::SimpleSetupPtr makeSetup() const override;
        /// (x, y, absolute z): the state itself.
        std::vector<double> toWorld(const ompl::base::State *state) const override;
        nlohmann::json describe() const override;

        const UavModelPtr &model() const
        {
            return model_;
        }
        const World &world() const
        {
            return model_->world;
        }
        /// Absolute start and goal (z = altitude above terrain + bilinear terrain height).
        Point3 startPoint() const;
        Point3 goalPoint() const;
        /// The whole-path terms added to J1..J4 (empty: none).
        const std::vector<objectives::PathTerm> &pathTerms() const
        {
            return terms_;
        }

    private:
        std::string name_;
        UavModelPtr model_;
        std::vector<objectives::PathTerm> terms_;
    };

    /// "uav" (the paper's world) or a .yaml/.yml/.json world file.
    ScenarioPtr makeUavScenario(const std::string &spec, const ScenarioOptions &options = {});
}  // namespace ompl_mcoa::worlds::uav
