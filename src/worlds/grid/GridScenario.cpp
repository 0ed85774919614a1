/// \file GridScenario.cpp
/// \brief Grid maps as Scenarios (built-ins, .map/.ppm/.pgm files).

#include "ompl_mcoa/worlds/grid/GridScenario.h"
#include "ompl_mcoa/worlds/grid/PathRefiner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <stdexcept>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl_mcoa/planners/objectives/PathObjective.h"

#ifndef OMPL_MCOA_GRID_DATA_DIR
#define OMPL_MCOA_GRID_DATA_DIR "data"
#endif

namespace ompl_mcoa::worlds::grid
{
    namespace
    {
        /// GridValidity::clearance() of a state, capped (the clearance band asks no more).
        objectives::ClearanceFunction clearanceFunction(const GridValidity &validity)
        {
            return [validity](const ompl::base::State *s, double cap)
            {
                const double *v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                return validity.clearance(v[0], v[1], cap);
            };
        }

        std::string fmt(double v)
        {
            std::ostringstream ss;
            ss << v;
            return ss.str();
        }

        std::string where(const GridMap &map, long row)
        {
            std::string s = map.source();
            if (map.firstRowLine() > 0 && row >= 0 && row < map.height())
                s += ":" + std::to_string(map.firstRowLine() + row);
            else if (map.firstRowLine() > 0)
                s += ":2";  // the header's height/width lines
            return s;
        }
    }  // namespace

    Point cellCentre(const GridMap &map, const std::vector<double> &cell, const std::string &what)
    {
        if (cell.size() != 2)
            throw std::runtime_error(map.source() + ": " + what + " must be a cell \"c,r\" (two numbers), got " +
                                     std::to_string(cell.size()) + " numbers");
        const double c = cell[0], r = cell[1];
        if (!(c == std::floor(c) && r == std::floor(r)))
            throw std::runtime_error(map.source() + ": " + what + " cell (" + fmt(c) + "," + fmt(r) +
                                     ") must have integer column and row");
        if (!(c >= 0 && r >= 0 && c < map.width() && r < map.height()))
            throw std::runtime_error(
                where(map, -1) + ": " + what + " cell (" + fmt(c) + "," + fmt(r) + ") is outside the " +
                std::to_string(map.width()) + "x" + std::to_string(map.height()) + " map (columns 0.." +
                std::to_string(map.width() - 1) + ", rows 0.." + std::to_string(map.height() - 1) + " from the top)");
        const long ci = static_cast<long>(c), ri = static_cast<long>(r);
        if (map.blocked(ci, ri))
            throw std::runtime_error(where(map, ri) + ": " + what + " cell (" + fmt(c) + "," + fmt(r) +
                                     ") is on a blocked cell (row " + std::to_string(ri) + ", column " +
                                     std::to_string(ci + 1) + " of that line)");
        return {c + 0.5, r + 0.5};
    }

    GridScenario::GridScenario(GridMapPtr map, std::string name, Point start, Point goal)
      : name_(std::move(name)), validity_(std::move(map)), start_(start), goal_(goal)
    {
        const GridMap &m = validity_.map();
        for (const auto &[p, what] : {std::pair<Point, const char *>{start_, "start"}, {goal_, "goal"}})
        {
            if (!validity_.pointValid(p[0], p[1]))
            {
                const bool inside = p[0] >= 0 && p[1] >= 0 && p[0] <= m.width() && p[1] <= m.height();
                throw std::runtime_error(where(m, inside ? static_cast<long>(std::floor(p[1])) : -1) + ": " + what +
                                         " (" + fmt(p[0]) + "," + fmt(p[1]) + ") is " +
                                         (inside ? "not in free space (blocked cell)" : "outside the map"));
            }
        }
    }

    void GridScenario::setOptimumTimeLimit(double seconds)
    {
        std::lock_guard<std::mutex> lk(optimumMutex_);
        optimumLimit_ = seconds;
    }

    const GridPath &GridScenario::optimalPath() const
    {
        std::lock_guard<std::mutex> lk(optimumMutex_);
        if (optimumDone_)
            return optimal_;
        optimumDone_ = true;
        if (!(optimumLimit_ > 0.0))
        {
            optimal_.length = std::numeric_limits<double>::quiet_NaN();
            optimal_.stopped = true;
            optimumNote_ = "the exact optimum was not computed (time limit 0)";
            return optimal_;
        }
        std::function<bool()> stop;
        if (std::isfinite(optimumLimit_))
        {
            const auto end =
                std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                       std::chrono::duration<double>(optimumLimit_));
            stop = [end] { return std::chrono::steady_clock::now() >= end; };
        }
        optimal_ = anyAngleShortestPath(validity_, start_, goal_, stop);
        if (optimal_.stopped)
        {
            std::ostringstream s;
            s << "the exact optimum was not computed within its time limit of " << optimumLimit_ << " s ("
              << map().width() << " x " << map().height() << " map; the search grows about with the number of wall "
              << "corners squared)";
            optimumNote_ = s.str();
        }
        return optimal_;
    }

    std::string GridScenario::optimumNote() const
    {
        optimalPath();
        std::lock_guard<std::mutex> lk(optimumMutex_);
        return optimumNote_;
    }

    ompl::geometric::SimpleSetupPtr GridScenario::makeSetup() const
    {
        namespace ob = ompl::base;
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, 0.0);
        bounds.setHigh(0, map().width());
        bounds.setLow(1, 0.0);
        bounds.setHigh(1, map().height());
        space->setBounds(bounds);
        auto ss = std::make_shared<ompl::geometric::SimpleSetup>(space);
        const auto &si = ss->getSpaceInformation();
        ss->setStateValidityChecker(std::make_shared<GridStateValidityChecker>(si, validity_));
        si->setMotionValidator(std::make_shared<GridMotionValidator>(si, validity_));
        ob::ScopedState<> s(space), g(space);
        s[0] = start_[0];
        s[1] = start_[1];
        g[0] = goal_[0];
        g[1] = goal_[1];
        ss->setStartAndGoalStates(s, g);
        auto length = std::make_shared<ob::PathLengthOptimizationObjective>(si);
        if (terms_.empty())
            ss->setOptimizationObjective(length);
        else
            ss->setOptimizationObjective(
                std::make_shared<objectives::PathObjective>(si, length, pathTerms(), clearanceFunction(validity_)));
        return ss;
    }

    void GridScenario::setPathTerms(std::vector<objectives::PathTerm> terms)
    {
        std::lock_guard<std::mutex> lk(termsMutex_);
        terms_ = std::move(terms);
        termsResolved_ = false;
    }

    const std::vector<objectives::PathTerm> &GridScenario::pathTerms() const
    {
        {
            std::lock_guard<std::mutex> lk(termsMutex_);
            if (termsResolved_)
                return resolved_;
        }
        const bool needsReference = std::any_of(terms_.begin(), terms_.end(),
                                                [](const auto &t) { return !(t.weight > 0) && !std::isnan(t.share); });
        std::vector<objectives::PathTerm> resolved = terms_;
        if (needsReference)
        {
            const GridPath &ref = optimalPath();
            if (!ref.found())
                throw std::runtime_error(
                    map().source() +
                    ": a path term's share is calibrated on the exact shortest "
                    "path, which is not known (" +
                    (optimumNote().empty() ? std::string("no path from start to goal") : optimumNote()) +
                    "); give weight=W instead, or a longer --optimum-time");
            resolved = calibrateOnPath(ref);
        }
        std::lock_guard<std::mutex> lk(termsMutex_);
        resolved_ = std::move(resolved);
        termsResolved_ = true;
        return resolved_;
    }

    std::vector<objectives::PathTerm> GridScenario::calibrateOnPath(const GridPath &ref) const
    {
        namespace ob = ompl::base;
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(-1e9, 1e9);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(std::make_shared<GridStateValidityChecker>(si, validity_));
        si->setup();
        std::vector<ob::State *> owned;
        std::vector<const ob::State *> states;
        for (const auto &p : ref.points)
        {
            ob::State *s = si->allocState();
            s->as<ob::RealVectorStateSpace::StateType>()->values[0] = p[0];
            s->as<ob::RealVectorStateSpace::StateType>()->values[1] = p[1];
            owned.push_back(s);
            states.push_back(s);
        }
        auto terms = objectives::calibrateTerms(si, std::make_shared<ob::PathLengthOptimizationObjective>(si), terms_,
                                                states, clearanceFunction(validity_));
        for (auto *s : owned)
            si->freeState(s);
        return terms;
    }

    std::vector<double> GridScenario::toWorld(const ompl::base::State *state) const
    {
        const double *v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        return {v[0], v[1]};
    }

    nlohmann::json GridScenario::describe() const
    {
        nlohmann::json j;
        j["kind"] = "grid";
        j["name"] = name_;
        j["source"] = map().source();
        j["width"] = map().width();
        j["height"] = map().height();
        j["rows"] = map().rows();
        j["y_axis"] = "down";
        j["start"] = {start_[0], start_[1]};
        j["goal"] = {goal_[0], goal_[1]};
        const GridPath &optimal = optimalPath();
        if (optimal.found())
        {
            j["optimum"] = optimal.length;
            nlohmann::json pts = nlohmann::json::array();
            for (const auto &p : optimal.points)
                pts.push_back({p[0], p[1]});
            j["optimal_path"] = pts;
        }
        else
        {
            j["optimum"] = nullptr;
            j["optimal_path"] = nlohmann::json::array();
        }
        return j;
    }

    std::string gridDataDir()
    {
        if (const char *env = std::getenv("OMPL_MCOA_DATA_DIR"); env != nullptr && *env != '\0')
            return env;
        return OMPL_MCOA_GRID_DATA_DIR;
    }

    std::vector<std::string> builtinGridScenarios()
    {
        return {"grid20", "grid40", "grid60"};
    }

    bool isGridSpec(const std::string &spec)
    {
        for (const auto &b : builtinGridScenarios())
            if (spec == b)
                return true;
        return isMapFile(spec);
    }

    ScenarioPtr makeGridScenario(const std::string &spec, const ScenarioOptions &options)
    {
        std::string file = spec;
        if (spec == "grid20" || spec == "grid40" || spec == "grid60")
        {
            const std::string n = spec.substr(4);
            file = gridDataDir() + "/maps/mcoa-" + n + "x" + n + ".map";
        }
        else if (!isMapFile(spec))
            throw std::invalid_argument("not a grid scenario: \"" + spec +
                                        "\" (expected grid20, grid40, grid60 or a .map/.ppm/.pgm file)");
        auto map = std::make_shared<GridMap>(readMap(file));
        const Point start = options.start ? cellCentre(*map, *options.start, "start") :
                                            cellCentre(*map, {0.0, map->height() - 1.0}, "start");
        const Point goal = options.goal ? cellCentre(*map, *options.goal, "goal") :
                                          cellCentre(*map, {map->width() - 1.0, 0.0}, "goal");
        auto scenario = std::make_shared<GridScenario>(map, spec, start, goal);
        if (options.objective)
        {
            std::vector<objectives::PathTerm> terms;
            try
            {
                terms = objectives::parsePathTerms(*options.objective);
            }
            catch (const std::invalid_argument &e)
            {
                throw std::invalid_argument(std::string("--objective: ") + e.what());
            }
            for (const auto &t : terms)
                if (t.kind == objectives::TermKind::Climb || t.horizontal)
                    throw std::invalid_argument(std::string("--objective: path term '") + objectives::termName(t.kind) +
                                                "'" + (t.horizontal ? " with horizontal" : "") +
                                                " needs a 3-D position; the grid worlds are 2-D");
            scenario->setPathTerms(std::move(terms));
        }
        return scenario;
    }
    Scenario::PathRefiner GridScenario::pathRefiner() const
    {
        const GridValidity *v = &validity_;  // the scenario outlives the planners it configures
        return [v](ompl::geometric::PathGeometric &path, const ompl::base::PlannerTerminationCondition &ptc)
        { return refineThroughCorners(*v, path, 2.0, 4, [&ptc] { return ptc(); }); };
    }
}  // namespace ompl_mcoa::worlds::grid
