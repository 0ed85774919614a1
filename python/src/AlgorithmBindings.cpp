// Every optimizer of the core's registry in Python (the Python layer's Optimizer wraps it).
#include <chrono>
#include <limits>
#include <memory>

#include <pybind11/stl.h>

#include "Bindings.h"
#include "Common.h"
#include "PyProblem.h"
#include "ompl_mcoa/optim/Registry.h"
#include "ompl_mcoa/programs/Cli.h"
#include "ompl_mcoa/programs/PlannerSpec.h"
#include "ompl_mcoa/programs/Schedule.h"

namespace ompl_mcoa::python
{
    namespace
    {
        using ProblemPtr = std::shared_ptr<optim::Problem>;

        /// An optimizer and the problem its state refers to (kept alive for resume()).
        struct PyAlgorithm
        {
            optim::AlgorithmPtr alg;
            ProblemPtr problem;
            std::string spec;
        };

        /// The most evaluations a budget may name (paper_uav's --budget evals=N range).
        constexpr std::uint64_t kMaxEvaluations = 1000000000000ULL;
        constexpr std::uint64_t kMaxIterations = 1000000000ULL;

        std::unique_ptr<PyAlgorithm> makeAlgorithm(const std::string &specText)
        {
            const programs::PlannerSpec spec = programs::parseOptimizerSpec(specText);
            auto a = std::make_unique<PyAlgorithm>();
            a->alg = optim::createAlgorithm(spec.name);
            programs::applyParams(*a->alg, spec);
            a->spec = spec.text;
            return a;
        }

        /// The budget of one call: iterations, evaluations, and the stop predicate.
        optim::Budget budgetOf(py::handle iterations, py::handle maxEvaluations)
        {
            optim::Budget b;
            b.iterations = countArg(iterations, "iterations", 0, kMaxIterations);
            if (!maxEvaluations.is_none())
                b.evaluations = countArg(maxEvaluations, "max_evaluations", 1, kMaxEvaluations);
            return b;
        }

        py::dict resultDict(const optim::Result &r, const char *reason)
        {
            py::dict d;
            d["x"] = toArray(std::vector<double>(r.bestPoint));
            d["fun"] = r.bestValue;
            d["evaluations"] = r.evaluations;
            d["iterations"] = r.iterations;
            d["stop_reason"] = reason;
            d["history"] = toArray(std::vector<optim::HistoryEntry>(r.history));
            return d;
        }

        /// run() (fresh start on \p problem) or resume() (problem null): the GIL released while
        /// the optimizer runs; the result as a dict; "interrupted" when Ctrl-C stopped it.
        py::dict runAlgorithm(PyAlgorithm &self, const ProblemPtr &problem, py::handle iterations,
                              py::handle maxEvaluations, py::handle timeLimit)
        {
            optim::Budget b = budgetOf(iterations, maxEvaluations);
            const double seconds = secondsArg(timeLimit, "time_limit");
            if (!problem && !self.alg->started())
                throw py::value_error(self.alg->name() + ": resume() before run()");
            if (problem)
            {
                programs::checkPopulationMemory(self.alg->populationSize(), problem->dimension());
                self.problem = problem;
            }
            PyProblemRun run(*self.problem);
            RunScope scope(run.errors(), 16);
            b.stop = stopPredicate(scope, seconds);
            const auto t0 = std::chrono::steady_clock::now();
            optim::Result r;
            {
                py::gil_scoped_release nogil;
                r = problem ? self.alg->run(*problem, b) : self.alg->resume(b);
            }
            const bool interrupted = scope.finish();
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const char *reason = optim::toString(r.reason);
            if (interrupted)
                reason = "interrupted";
            else if (r.reason == optim::StopReason::Predicate && elapsed >= seconds)
                reason = "time";
            py::dict d = resultDict(r, reason);
            d["interrupted"] = interrupted;
            d["time"] = elapsed;
            return d;
        }

        py::tuple population(const PyAlgorithm &self)
        {
            const optim::Population &p = self.alg->population();
            std::vector<double> x(p.x), f(p.f);
            return py::make_tuple(
                toArray(std::move(x), {static_cast<py::ssize_t>(p.size()), static_cast<py::ssize_t>(p.dim)}),
                toArray(std::move(f)));
        }

        void setInitialPoints(PyAlgorithm &self, py::handle points)
        {
            std::vector<std::vector<double>> rows;
            if (!points.is_none())
            {
                const py::array a = py::array::ensure(points);
                const std::size_t d = a && a.ndim() == 2 ? static_cast<std::size_t>(a.shape(1)) : 0;
                const auto X = rowsArg(points, "initial_points", d);
                for (py::ssize_t i = 0; i < X.shape(0); ++i)
                    rows.emplace_back(X.data(i, 0), X.data(i, 0) + d);
            }
            self.alg->setInitialPoints(std::move(rows));
        }

        std::uint64_t scheduleFor(const PyAlgorithm &self, const ProblemPtr &problem, py::handle evaluations,
                                  py::handle paperIterations)
        {
            const auto n = countArg(evaluations, "evaluations", 1, kMaxEvaluations);
            const auto T = countArg(paperIterations, "paper_iterations", 1, 1000000);
            PyProblemRun run(*problem);
            RunScope scope(run.errors());
            std::size_t t;
            {
                py::gil_scoped_release nogil;
                t = programs::scheduleFor(*self.alg, *problem, T, n);
            }
            if (scope.finish())  // a KeyboardInterrupt in the objective stopped the pilot
            {
                PyErr_SetNone(PyExc_KeyboardInterrupt);
                throw py::error_already_set();
            }
            return t;
        }

        py::list algorithms()
        {
            py::list l;
            for (const auto &info : optim::listAlgorithms())
            {
                py::dict d;
                d["name"] = info.name;
                d["description"] = info.description;
                l.append(d);
            }
            return l;
        }
    }  // namespace

    void bindAlgorithms(py::module_ &m)
    {
        PYBIND11_NUMPY_DTYPE(optim::HistoryEntry, iteration, evaluations, best);
        py::class_<PyAlgorithm>(m, "Algorithm", "An optimizer of the core (use ompl_mcoa.Optimizer).")
            .def(py::init(&makeAlgorithm), py::arg("spec"))
            .def_property_readonly("name", [](const PyAlgorithm &a) { return a.alg->name(); })
            .def_property_readonly("spec", [](const PyAlgorithm &a) { return a.spec; })
            .def_property_readonly("description", [](const PyAlgorithm &a) { return a.alg->description(); })
            .def_property_readonly("params", [](const PyAlgorithm &a) { return describeParams(a.alg->params().all()); })
            .def_property_readonly("min_population_size",
                                   [](const PyAlgorithm &a) { return a.alg->minPopulationSize(); })
            .def_property_readonly("started", [](const PyAlgorithm &a) { return a.alg->started(); })
            .def("get", [](const PyAlgorithm &a, const std::string &n) { return paramValue(a.alg->params().find(n)); })
            .def("set", [](PyAlgorithm &a, const std::string &n, py::handle v)
                 { programs::applyParam(*a.alg, n, paramText(v)); })
            .def("set_initial_points", &setInitialPoints, py::arg("points"))
            .def("run", &runAlgorithm, py::arg("problem"), py::arg("iterations"), py::arg("max_evaluations"),
                 py::arg("time_limit"))
            .def(
                "resume",
                [](PyAlgorithm &a, py::handle it, py::handle ev, py::handle tl)
                { return runAlgorithm(a, nullptr, it, ev, tl); },
                py::arg("iterations"), py::arg("max_evaluations"), py::arg("time_limit"))
            .def("population", &population)
            .def("schedule_for", &scheduleFor, py::arg("problem"), py::arg("evaluations"), py::arg("paper_iterations"));
        m.def("algorithms", &algorithms, "Every optimizer of the registry: [{'name', 'description'}], MCOA first.");
    }
}  // namespace ompl_mcoa::python
