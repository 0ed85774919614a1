// Worlds as scenarios and every planner of the factory in Python: Scenario, planners(), plan().
#include <memory>
#include <optional>
#include <string>

#include <ompl/base/GenericParam.h>
#include <ompl/util/Console.h>
#include <pybind11/stl.h>

#include "Bindings.h"
#include "Common.h"
#include "PlanRun.h"
#include "ompl_mcoa/planners/PlannerFactory.h"
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/worlds/grid/GridScenario.h"
#include "ompl_mcoa/worlds/uav/UavScenario.h"

namespace ob = ompl::base;

namespace ompl_mcoa::python
{
    namespace
    {
        namespace pr = programs;

        std::optional<std::vector<double>> coordinates(py::handle v, const char *what)
        {
            if (v.is_none())
                return std::nullopt;
            return toVector(v, what);
        }

        /// A scenario by name or file; a malformed or missing file is bad input (ValueError).
        worlds::ScenarioPtr makeScenario(const std::string &spec, py::handle start, py::handle goal,
                                         std::optional<std::string> objective)
        {
            worlds::ScenarioOptions o;
            o.start = coordinates(start, "start");
            o.goal = coordinates(goal, "goal");
            o.objective = std::move(objective);
            try
            {
                return worlds::makeScenario(spec, o);
            }
            catch (const std::invalid_argument &)
            {
                throw;
            }
            catch (const std::runtime_error &e)
            {
                throw py::value_error(e.what());
            }
        }

        py::dict plannerParams(const worlds::Scenario &scenario, const std::string &specText)
        {
            const auto spec = pr::parsePlannerSpec(specText);
            const auto ss = scenario.makeSetup();
            const auto planner = pr::buildPlanner(spec, scenario, ss->getSpaceInformation(), {});
            py::dict d;
            for (const auto &[name, p] : planner->params().getParams())
            {
                py::dict e;
                e["value"] = p->getValue();
                e["range"] = p->getRangeSuggestion();
                d[py::str(name)] = e;
            }
            return d;
        }

        py::object gridMap(const worlds::ScenarioPtr &s)
        {
            if (const auto *g = dynamic_cast<const worlds::grid::GridScenario *>(s.get()))
                return py::cast(std::const_pointer_cast<worlds::grid::GridMap>(g->validity().mapPtr()));
            return py::none();
        }

        py::object uavWorld(const worlds::ScenarioPtr &s)
        {
            if (const auto *u = dynamic_cast<const worlds::uav::UavScenario *>(s.get()))
                return py::cast(std::make_shared<worlds::uav::World>(u->world()));
            return py::none();
        }

        void bindScenario(py::module_ &m)
        {
            py::class_<worlds::Scenario, worlds::ScenarioPtr>(
                m, "Scenario",
                "A ready-to-solve world, as the programs' --scenario names it: 'uav' (the paper's world), a UAV "
                "world file (.yaml/.yml/.json), 'grid20'/'grid40'/'grid60', a MovingAI .map or a .ppm/.pgm/.png "
                "image. start/goal: x, y[, z] (UAV: z above the terrain) or a grid cell (c, r). objective: whole-path "
                "terms added to the world's objective, as mcoa_plan --objective takes them "
                "('turn/limit=45/leg=1/share=0.3+curvature/radius=1/hard'; docs/objectives.md).")
                .def(py::init(&makeScenario), py::arg("spec") = "uav", py::arg("start") = py::none(),
                     py::arg("goal") = py::none(), py::arg("objective") = py::none())
                .def_property_readonly("name", &worlds::Scenario::name)
                .def_property_readonly("kind", &worlds::Scenario::kind, "'uav' or 'grid'.")
                .def_property_readonly(
                    "optimum",
                    [](const worlds::Scenario &s)
                    {
                        py::gil_scoped_release nogil;
                        return s.optimum();
                    },
                    "The exact optimal path length when the world knows it (grids), else NaN.")
                .def("set_optimum_time_limit", &worlds::Scenario::setOptimumTimeLimit, py::arg("seconds"),
                     "How long the first optimum may take (0: not computed; default no limit).")
                .def_property_readonly("optimum_note", &worlds::Scenario::optimumNote)
                .def(
                    "describe",
                    [](const worlds::Scenario &s)
                    {
                        std::string text;
                        {
                            py::gil_scoped_release nogil;  // a grid's first describe() computes the optimum
                            text = s.describe().dump();
                        }
                        return fromJson(text);
                    },
                    "The world as the plot scripts read it, a dict (grids: rows, start, goal, optimal_path).")
                .def_property_readonly("grid_map", &gridMap, "The GridMap of a grid world, else None.")
                .def_property_readonly("world", &uavWorld, "The World of a UAV world, else None.")
                .def("score_path", &scorePath, py::arg("points"),
                     "Scores a path (rows of world coordinates, as PlanResult.path) as the programs score a "
                     "run's: cost under the world's objective, within_limits, path_terms, correct (the "
                     "benchmark's re-check), length, clearance, max_curvature, aol; terms J1..J4 in UAV worlds.")
                .def("planner_params", &plannerParams, py::arg("planner"),
                     "The parameters of a planner spec on this world: {name: {'value', 'range'}} (OMPL's names).");
            m.def("builtin_scenarios", &worlds::builtinScenarios, "The scenario names known without a file.");
        }

        /// plan()'s keyword arguments, checked by the programs' parsers (the C++ options' messages).
        PlanRequest request(const std::string &planner, double timeLimit, py::handle iterations,
                            py::handle maxEvaluations, py::handle population, py::handle waypoints, py::handle seed,
                            bool worldRefiner, double optimumTime, const std::string &warmStart)
        {
            PlanRequest rq;
            rq.spec = pr::parsePlannerSpec(planner);
            rq.seconds = pr::parseReal("time_limit", py::repr(py::float_(timeLimit)), 0.0, pr::kMaxSeconds, true);
            rq.optimumSeconds =
                pr::parseReal("optimum_time", py::repr(py::float_(optimumTime)), 0.0, pr::kMaxSeconds, false);
            auto text = [](py::handle v, const char *what)
            {
                if (py::isinstance<py::bool_>(v) || !py::isinstance<py::int_>(v))
                    throw py::type_error(std::string(what) + " must be an int");
                return py::str(v).cast<std::string>();
            };
            rq.seed = pr::parseSeed("seed", text(seed, "seed"));
            rq.settings.seed = rq.seed;
            rq.settings.population = static_cast<unsigned>(
                pr::parsePlannerCount("population", text(population, "population"), "population_size"));
            rq.settings.waypoints =
                static_cast<unsigned>(pr::parsePlannerCount("waypoints", text(waypoints, "waypoints"), "waypoints"));
            if (!iterations.is_none())
                rq.settings.paperIterations =
                    pr::parsePlannerCount("iterations", text(iterations, "iterations"), "iterations");
            if (!maxEvaluations.is_none())
                rq.settings.evaluationBudget =
                    pr::parseInteger("max_evaluations", text(maxEvaluations, "max_evaluations"), 1, 1000000000000ULL);
            else if (!iterations.is_none())
            {
                // As mcoa_plan --iterations N: a budget of one schedule of N iterations.
                rq.settings.iterations = static_cast<unsigned>(rq.settings.paperIterations);
                rq.settings.schedules = 1;
            }
            rq.settings.worldRefiner = worldRefiner;
            rq.settings.warmStart = warmStart;
            rq.settings.warmStartOption = "warm_start";
            if (!iterations.is_none())
                pr::refuseForOmplPlanner(rq.spec, "iterations", "time_limit");
            if (!maxEvaluations.is_none())
                pr::refuseForOmplPlanner(rq.spec, "max_evaluations", "time_limit");
            if (!warmStart.empty())
                pr::refuseForOmplPlanner(rq.spec, "warm_start", "time_limit");
            return rq;
        }

        py::dict plan(const worlds::ScenarioPtr &scenario, const std::string &planner, double timeLimit,
                      py::handle iterations, py::handle maxEvaluations, py::handle population, py::handle waypoints,
                      py::handle seed, bool worldRefiner, double optimumTime, const std::string &warmStart)
        {
            return planRun(scenario, request(planner, timeLimit, iterations, maxEvaluations, population, waypoints,
                                             seed, worldRefiner, optimumTime, warmStart));
        }

        py::list planners()
        {
            py::list l;
            for (const auto &p : listPlanners())
            {
                py::dict d;
                d["name"] = p.name;
                d["description"] = p.description;
                d["metaheuristic"] = p.metaheuristic;
                l.append(d);
            }
            return l;
        }
    }  // namespace

    void bindPlanning(py::module_ &m)
    {
        bindScenario(m);
        m.def("planners", &planners,
              "Every planner of the factory: [{'name', 'description', 'metaheuristic'}] (the core's optimizers, "
              "the portfolio, OMPL's planners).");
        m.def("_plan", &plan, py::arg("scenario"), py::arg("planner"), py::arg("time_limit"), py::arg("iterations"),
              py::arg("max_evaluations"), py::arg("population"), py::arg("waypoints"), py::arg("seed"),
              py::arg("world_refiner"), py::arg("optimum_time"), py::arg("warm_start"));
        m.def(
            "set_log_level",
            [](const std::string &level)
            {
                static const std::pair<const char *, ompl::msg::LogLevel> levels[] = {{"debug", ompl::msg::LOG_DEBUG},
                                                                                      {"info", ompl::msg::LOG_INFO},
                                                                                      {"warn", ompl::msg::LOG_WARN},
                                                                                      {"error", ompl::msg::LOG_ERROR},
                                                                                      {"none", ompl::msg::LOG_NONE}};
                for (const auto &[name, l] : levels)
                    if (level == name)
                        return ompl::msg::setLogLevel(l);
                throw py::value_error("unknown log level '" + level + "'; known: debug, info, warn, error, none");
            },
            py::arg("level"), "OMPL's log level (default 'warn', as the programs').");
    }
}  // namespace ompl_mcoa::python
