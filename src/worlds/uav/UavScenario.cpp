#include "ompl_mcoa/worlds/uav/UavScenario.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl_mcoa/planners/objectives/PathObjective.h"
#include "ompl_mcoa/worlds/uav/WorldFile.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa::worlds::uav
{
    namespace
    {
        World withOptions(World w, const ScenarioOptions &o)
        {
            auto apply = [](const char *what, const std::optional<std::vector<double>> &v, std::array<double, 3> &p)
            {
                if (!v)
                    return;
                if (v->size() != 2 && v->size() != 3)
                    throw std::invalid_argument(std::string(what) +
                                                ": expected x,y or x,y,z (z above the terrain), got " +
                                                std::to_string(v->size()) + " values");
                p[0] = (*v)[0];
                p[1] = (*v)[1];
                if (v->size() == 3)
                    p[2] = (*v)[2];
            };
            apply("start", o.start, w.start);
            apply("goal", o.goal, w.goal);
            return w;
        }
    }  // namespace

    UavScenario::UavScenario(World world, std::string name, const ScenarioOptions &options)
      : name_(std::move(name)), model_(std::make_shared<const UavModel>(withOptions(std::move(world), options)))
    {
        const std::string where = options.objective ? "--objective: " : "path_objective: ";
        try
        {
            terms_ = objectives::parsePathTerms(options.objective ? *options.objective : model_->world.pathObjective);
        }
        catch (const std::invalid_argument &e)
        {
            throw std::invalid_argument(where + e.what());
        }
        for (const auto &t : terms_)
            if (!(t.weight > 0) && !std::isnan(t.share))
                throw std::invalid_argument(where + "path term '" + objectives::termName(t.kind) +
                                            "': share needs a reference path to calibrate on, and the UAV world "
                                            "has none: give weight=W");
    }

    Point3 UavScenario::startPoint() const
    {
        const World &w = world();
        return {w.start[0], w.start[1], w.absoluteZ(w.start[0], w.start[1], w.start[2])};
    }
    Point3 UavScenario::goalPoint() const
    {
        const World &w = world();
        return {w.goal[0], w.goal[1], w.absoluteZ(w.goal[0], w.goal[1], w.goal[2])};
    }

    og::SimpleSetupPtr UavScenario::makeSetup() const
    {
        auto space = makeUavStateSpace(*model_);
        auto ss = std::make_shared<og::SimpleSetup>(space);
        const ob::SpaceInformationPtr &si = ss->getSpaceInformation();
        ss->setStateValidityChecker(std::make_shared<UavValidityChecker>(si, model_));
        si->setMotionValidator(std::make_shared<UavMotionValidator>(si, model_));
        // The motion validator is exact and does not use this resolution; only code that samples
        // motions itself does (the planner layer's invalid-length fraction, ranking infeasible
        // candidates): 0.5% of the extent, about 7 map units in the paper's world.
        si->setStateValidityCheckingResolution(0.005);
        ob::ScopedState<> s(space), g(space);
        const Point3 a = startPoint(), b = goalPoint();
        for (int i = 0; i < 3; ++i)
        {
            s[i] = a[i];
            g[i] = b[i];
        }
        ss->setStartAndGoalStates(s, g);
        auto objective = std::make_shared<UavObjective>(si, model_, world().weights);
        if (terms_.empty())
            ss->setOptimizationObjective(objective);
        else
            ss->setOptimizationObjective(std::make_shared<objectives::PathObjective>(si, objective, terms_));
        return ss;
    }

    std::vector<double> UavScenario::toWorld(const ob::State *state) const
    {
        const Point3 p = toPoint(state);
        return {p[0], p[1], p[2]};
    }

    nlohmann::json UavScenario::describe() const
    {
        const World &w = world();
        const Terrain &T = *w.terrain;
        nlohmann::json j;
        j["kind"] = "uav";
        j["name"] = name_;
        j["bounds"] = {{"x", {w.xmin, w.xmax}}, {"y", {w.ymin, w.ymax}}, {"z", {model_->zlo, model_->zhi}}};
        // The terrain, resampled (bilinear) on at most 200 x 200 points for contour plots.
        const std::size_t nx = std::min<std::size_t>(200, std::max<std::size_t>(2, T.cols()));
        const std::size_t ny = std::min<std::size_t>(200, std::max<std::size_t>(2, T.rows()));
        std::vector<double> xs(nx), ys(ny);
        for (std::size_t i = 0; i < nx; ++i)
            xs[i] = w.xmin + (w.xmax - w.xmin) * static_cast<double>(i) / static_cast<double>(nx - 1);
        for (std::size_t i = 0; i < ny; ++i)
            ys[i] = w.ymin + (w.ymax - w.ymin) * static_cast<double>(i) / static_cast<double>(ny - 1);
        std::vector<std::vector<double>> H(ny, std::vector<double>(nx));
        for (std::size_t r = 0; r < ny; ++r)
            for (std::size_t c = 0; c < nx; ++c)
                H[r][c] = T.height(xs[c], ys[r]);
        j["terrain"] = {{"source", w.terrainSource.kind},
                        {"file", w.terrainSource.path},
                        {"scale", w.terrainSource.scale},
                        {"x", xs},
                        {"y", ys},
                        {"height", H},
                        {"min", T.minHeight()},
                        {"max", T.maxHeight()}};
        nlohmann::json threats = nlohmann::json::array();
        for (const auto &c : w.threats)
        {
            nlohmann::json t = {{"x", c.x}, {"y", c.y}, {"radius", c.radius}};
            if (std::isfinite(c.zmin))
                t["zmin"] = c.zmin;
            if (std::isfinite(c.zmax))
                t["zmax"] = c.zmax;
            threats.push_back(t);
        }
        j["threats"] = threats;
        const Point3 a = startPoint(), b = goalPoint();
        j["start"] = {a[0], a[1], a[2]};
        j["goal"] = {b[0], b[1], b[2]};
        j["altitude"] = {{"min", w.altitudeMin}, {"max", w.altitudeMax}};
        j["drone_radius"] = w.droneRadius;
        j["danger_margin"] = w.dangerMargin;
        j["terrain_clearance"] = w.terrainClearance;
        j["weights"] = {{"length", w.weights.length},
                        {"threat", w.weights.threat},
                        {"altitude", w.weights.altitude},
                        {"smoothness", w.weights.smoothness}};
        return j;
    }

    ScenarioPtr makeUavScenario(const std::string &spec, const ScenarioOptions &options)
    {
        if (spec.empty() || spec == "uav")
            return std::make_shared<UavScenario>(World::paper(), "uav", options);
        World w = loadWorldFile(spec);
        try
        {
            return std::make_shared<UavScenario>(std::move(w), spec, options);
        }
        catch (const std::invalid_argument &e)
        {
            throw std::runtime_error(spec + ": " + e.what());
        }
    }
}  // namespace ompl_mcoa::worlds::uav
