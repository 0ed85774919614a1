// One planning run from Python (PlanRun.h).
#include "PlanRun.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_mcoa/planners/MetaheuristicPlanner.h"
#include "ompl_mcoa/planners/objectives/PathObjective.h"
#include "ompl_mcoa/programs/PathMetrics.h"
#include "ompl_mcoa/programs/RunRecord.h"
#include "ompl_mcoa/worlds/uav/UavProblem.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_mcoa::python
{
    namespace
    {
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

        /// What one run gave, gathered without the GIL.
        struct Outcome
        {
            og::SimpleSetupPtr ss;
            ob::PlannerPtr planner;
            ob::PlannerStatus status;
            double elapsed{0};
            std::mutex curveMutex;
            std::vector<double> curve;  // time, cost, evaluations (NaN for OMPL's planners) per improvement
            bool hasPath{false};
            std::vector<double> path;
            std::size_t dims{0};
            programs::PathQuality quality;
            std::optional<worlds::uav::UavCostTerms> terms;
            ompl::tools::Benchmark::RunProperties properties;
            double optimum{kNaN};
            std::string optimumNote;
        };

        /// OMPL's global seed, its "already started" message silenced (programs::seedRun's way).
        void seedOmpl(std::uint64_t seed)
        {
            const auto level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
            ompl::msg::setLogLevel(level);
        }

        /// Builds and solves as mcoa_plan does (seed, setup, planner, time limit or stop request).
        void solve(const worlds::ScenarioPtr &scenario, const PlanRequest &rq, RunScope &scope, Outcome &out)
        {
            seedOmpl(rq.seed);
            out.ss = scenario->makeSetup();
            if (rq.settings.evaluationBudget > 0)
                out.ss->getSpaceInformation()->setup();  // scheduleFor's pilot needs it (mcoa_benchmark's order)
            out.planner = programs::buildPlanner(rq.spec, *scenario, out.ss->getSpaceInformation(), rq.settings);
            out.ss->setPlanner(out.planner);
            out.ss->setup();
            const auto t0 = std::chrono::steady_clock::now();
            const ob::Planner &planner = *out.planner;
            out.ss->getProblemDefinition()->setIntermediateSolutionCallback(
                [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost cost)
                {
                    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    const auto evaluations = programs::evaluationsSoFar(planner);
                    std::lock_guard<std::mutex> lk(out.curveMutex);
                    out.curve.insert(out.curve.end(), {t, cost.value(), evaluations ? double(*evaluations) : kNaN});
                });
            const ob::PlannerTerminationCondition stop([&scope] { return scope.stop(); });
            try
            {
                out.status = out.ss->solve(
                    ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(rq.seconds), stop));
            }
            catch (const std::exception &e)
            {
                throw std::runtime_error(std::string("planner failed: ") + e.what());
            }
            out.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            out.ss->getProblemDefinition()->setIntermediateSolutionCallback({});
        }

        /// J1..J4 of a path under a UAV objective (or a PathObjective whose base is one), else none.
        std::optional<worlds::uav::UavCostTerms> uavTerms(const ob::OptimizationObjectivePtr &objective,
                                                          const og::PathGeometric &path)
        {
            const auto *whole = dynamic_cast<const objectives::PathObjective *>(objective.get());
            const auto *uav =
                dynamic_cast<const worlds::uav::UavObjective *>(whole ? whole->base().get() : objective.get());
            if (!uav)
                return std::nullopt;
            std::vector<const ob::State *> states;
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                states.push_back(path.getState(static_cast<unsigned>(i)));
            return uav->terms(states);
        }

        /// The path and its figures, the planner's counters, the world's optimum (within its limit).
        void measure(const worlds::ScenarioPtr &scenario, const PlanRequest &rq, Outcome &out)
        {
            scenario->setOptimumTimeLimit(rq.optimumSeconds);
            const bool solved = out.status == ob::PlannerStatus::EXACT_SOLUTION ||
                                out.status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
            if (solved && out.ss->haveSolutionPath())
            {
                const og::PathGeometric &path = out.ss->getSolutionPath();
                out.hasPath = true;
                for (std::size_t i = 0; i < path.getStateCount(); ++i)
                {
                    const auto w = scenario->toWorld(path.getState(static_cast<unsigned>(i)));
                    out.dims = w.size();
                    out.path.insert(out.path.end(), w.begin(), w.end());
                }
                out.quality = programs::PathMeter(scenario, out.ss).measure(path);
                out.terms = uavTerms(out.ss->getProblemDefinition()->getOptimizationObjective(), path);
            }
            out.properties["time REAL"] = programs::logNumber(out.elapsed);
            out.properties["solved BOOLEAN"] = solved ? "1" : "0";
            out.properties["status VARCHAR(32)"] = out.status.asString();
            programs::recordPlannerRun(*out.planner, out.properties);
            out.optimum = scenario->optimum();
            out.optimumNote = scenario->optimumNote();
        }

        /// A Benchmark property "NAME TYPE" = text as (name in snake_case, typed value).
        std::pair<std::string, py::object> property(const std::string &key, const std::string &text)
        {
            const auto space = key.rfind(' ');
            std::string name = key.substr(0, space);
            const std::string type = key.substr(space + 1);
            std::replace(name.begin(), name.end(), ' ', '_');
            if (type == "INTEGER")
                return {name, py::int_(py::str(text))};
            if (type == "REAL")
                return {name, py::float_(std::stod(text))};
            if (type == "BOOLEAN")
                return {name, py::bool_(text == "1")};
            return {name, py::str(text)};
        }

        py::dict qualityDict(const programs::PathQuality &q)
        {
            py::dict d;
            d["cost"] = q.cost, d["additive_cost"] = q.additiveCost, d["length"] = q.length;
            d["clearance"] = q.clearance, d["turning"] = q.turning, d["states"] = q.states;
            d["correct"] = q.correct, d["ratio"] = q.ratio;
            d["base_cost"] = q.baseCost, d["within_limits"] = q.withinLimits;
            d["max_curvature"] = q.maxCurvature, d["aol"] = q.aol;
            py::dict terms;
            for (const auto &[name, value] : q.terms)
                terms[py::str(name)] = value;
            d["path_terms"] = terms;
            return d;
        }

        py::object termsObject(const std::optional<worlds::uav::UavCostTerms> &t)
        {
            if (!t)
                return py::none();
            py::dict d;
            d["J1"] = t->J1, d["J2"] = t->J2, d["J3"] = t->J3, d["J4"] = t->J4, d["cost"] = t->cost;
            return d;
        }

        py::dict toDict(const worlds::Scenario &scenario, const PlanRequest &rq, Outcome &out, bool interrupted)
        {
            py::dict d;
            d["planner"] = rq.spec.name;
            d["spec"] = rq.spec.text;
            d["scenario"] = scenario.name();
            d["seed"] = rq.seed;
            d["solved"] = out.properties["solved BOOLEAN"] == "1";
            d["exact"] = out.status == ob::PlannerStatus::EXACT_SOLUTION;
            d["status"] = out.status.asString();
            d["interrupted"] = interrupted;
            const auto rows = static_cast<py::ssize_t>(out.dims ? out.path.size() / out.dims : 0);
            d["path"] = toArray(std::move(out.path), {rows, static_cast<py::ssize_t>(out.dims)});
            d["cost"] = out.hasPath ? out.quality.cost : kNaN;
            d["length"] = out.hasPath ? out.quality.length : kNaN;
            d["time"] = out.elapsed;
            const auto effort = programs::plannerEffort(*out.planner, *out.ss->getSpaceInformation());
            d["evaluations"] = effort.evaluations;
            d["iterations"] = effort.iterations;
            const auto *mh = dynamic_cast<const MetaheuristicPlanner *>(out.planner.get());
            d["stop_reason"] = interrupted ? std::string("interrupted") : mh ? mh->stopReason() : std::string();
            d["quality"] = qualityDict(out.quality);
            d["terms"] = termsObject(out.terms);
            py::dict props;
            for (const auto &[key, text] : out.properties)
            {
                auto [name, value] = property(key, text);
                props[py::str(name)] = value;
            }
            d["properties"] = props;
            d["optimum"] = out.optimum;
            d["optimum_note"] = out.optimumNote;
            d["ratio"] = out.hasPath ? programs::lengthRatio(out.quality.length, out.optimum) : kNaN;
            const auto points = static_cast<py::ssize_t>(out.curve.size() / 3);
            d["convergence"] = toArray(std::move(out.curve), {points, 3});
            return d;
        }
    }  // namespace

    py::dict planRun(const worlds::ScenarioPtr &scenario, const PlanRequest &rq)
    {
        RunScope scope;
        Outcome out;
        {
            py::gil_scoped_release nogil;
            solve(scenario, rq, scope, out);
            measure(scenario, rq, out);
        }
        const bool interrupted = scope.finish();
        return toDict(*scenario, rq, out, interrupted);
    }

    py::dict scorePath(const worlds::ScenarioPtr &scenario, py::handle points)
    {
        const og::SimpleSetupPtr ss = scenario->makeSetup();
        const ob::SpaceInformationPtr si = ss->getSpaceInformation();
        const auto *space = dynamic_cast<const ob::RealVectorStateSpace *>(si->getStateSpace().get());
        if (!space)
            throw py::value_error("score_path: this scenario's states are not a real vector");
        const auto P = rowsArg(points, "points", space->getDimension());
        if (P.shape(0) < 2)
            throw py::value_error("points: a path needs at least 2 states, got " + std::to_string(P.shape(0)));
        // A point outside the world is no state of it; a far one would also make the re-check's
        // walk along the segment endless.
        const ob::RealVectorBounds &b = space->getBounds();
        const auto text = [](double v) { return py::str(py::float_(v)).cast<std::string>(); };
        for (py::ssize_t i = 0; i < P.shape(0); ++i)
            for (unsigned k = 0; k < space->getDimension(); ++k)
                if (const double v = P.at(i, k); !(v >= b.low[k] && v <= b.high[k]))
                    throw py::value_error(
                        "points: row " + std::to_string(i) + ", coordinate " + std::to_string(k) + " = " + text(v) +
                        (std::isfinite(v) ?
                             " is outside the world's bounds [" + text(b.low[k]) + ", " + text(b.high[k]) + "]" :
                             " is not a finite number"));
        og::PathGeometric path(si);
        ob::State *state = si->allocState();
        for (py::ssize_t i = 0; i < P.shape(0); ++i)
        {
            for (unsigned k = 0; k < space->getDimension(); ++k)
                state->as<ob::RealVectorStateSpace::StateType>()->values[k] = P.at(i, k);
            path.append(state);
        }
        si->freeState(state);
        programs::PathQuality quality;
        std::optional<worlds::uav::UavCostTerms> terms;
        {
            py::gil_scoped_release nogil;
            if (!si->isSetup())
                si->setup();
            quality = programs::PathMeter(scenario, ss).measure(path);
            terms = uavTerms(ss->getProblemDefinition()->getOptimizationObjective(), path);
        }
        py::dict d = qualityDict(quality);
        d["terms"] = termsObject(terms);
        return d;
    }
}  // namespace ompl_mcoa::python
