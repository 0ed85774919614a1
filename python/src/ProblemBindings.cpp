// The optimizer core's problems in Python: Problem, FunctionProblem (a Python objective), the
// test functions.
#include <algorithm>
#include <cctype>
#include <memory>

#include <pybind11/stl.h>

#include "Bindings.h"
#include "Common.h"
#include "PyProblem.h"
#include "ompl_mcoa/optim/TestFunctions.h"

namespace ompl_mcoa::python
{
    namespace
    {
        using ProblemPtr = std::shared_ptr<optim::Problem>;

        /// Problem.__call__: one point (d,) -> float, or rows (n, d) -> (n,) values.
        py::object callProblem(const ProblemPtr &p, py::handle x)
        {
            const std::size_t d = p->dimension();
            const py::array probe = py::array::ensure(x);
            PyProblemRun run(*p);
            RunScope scope(run.errors());
            py::object out;
            try
            {
                if (probe && probe.ndim() == 1)
                {
                    const auto a = vectorArg(x, "x", d);
                    double v;
                    {
                        py::gil_scoped_release nogil;
                        v = p->fitness(a.data());
                    }
                    out = py::float_(v);
                }
                else
                {
                    const auto a = rowsArg(x, "X", d);
                    const auto n = static_cast<std::size_t>(a.shape(0));
                    std::vector<double> values(n);
                    {
                        py::gil_scoped_release nogil;
                        p->batchFitness(a.data(), n, values.data());
                    }
                    out = toArray(std::move(values));
                }
            }
            catch (const optim::EvaluationInterrupted &)
            {
            }
            if (scope.finish())  // a KeyboardInterrupt in the objective: raised again
            {
                PyErr_SetNone(PyExc_KeyboardInterrupt);
                throw py::error_already_set();
            }
            return out;
        }

        optim::TestFunction testFunction(const std::string &name)
        {
            static const std::pair<const char *, optim::TestFunction> table[] = {
                {"sphere", optim::TestFunction::Sphere},       {"rosenbrock", optim::TestFunction::Rosenbrock},
                {"rastrigin", optim::TestFunction::Rastrigin}, {"ackley", optim::TestFunction::Ackley},
                {"griewank", optim::TestFunction::Griewank},   {"schwefel226", optim::TestFunction::Schwefel226}};
            std::string lower = name;
            std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
            std::string known;
            for (const auto &[n, f] : table)
            {
                if (lower == n)
                    return f;
                known += std::string(known.empty() ? "" : ", ") + n;
            }
            throw py::value_error("unknown test function '" + name + "'; known: " + known);
        }

        void bindProblemClass(py::module_ &m)
        {
            py::class_<optim::Problem, ProblemPtr>(m, "Problem",
                                                   "A box-bounded minimisation problem of the optimizer core.")
                .def_property_readonly("dimension", &optim::Problem::dimension, "Number of variables d.")
                .def_property_readonly(
                    "lower_bounds",
                    [](const ProblemPtr &p)
                    { return readOnlyView(p->lowerBounds().data(), -1, p->dimension(), py::cast(p)); },
                    "Lower bounds, shape (d,) (read-only).")
                .def_property_readonly(
                    "upper_bounds",
                    [](const ProblemPtr &p)
                    { return readOnlyView(p->upperBounds().data(), -1, p->dimension(), py::cast(p)); },
                    "Upper bounds, shape (d,) (read-only).")
                .def_property_readonly("name", &optim::Problem::name)
                .def_property_readonly("has_batch", &optim::Problem::hasBatchFitness,
                                       "True when the optimizers hand it whole populations at once.")
                .def("__call__", &callProblem, py::arg("x"),
                     "The objective of one point x (shape (d,)) as a float, or of the rows of X (shape (n, d)) "
                     "as an array of n values.")
                .def("__repr__",
                     [](const optim::Problem &p) {
                         return "<ompl_mcoa.Problem '" + p.name() + "', dimension " + std::to_string(p.dimension()) +
                                ">";
                     });
        }

        std::shared_ptr<PyProblem> makeFunctionProblem(py::object f, py::handle lower, py::handle upper, bool batch,
                                                       std::string name)
        {
            return std::make_shared<PyProblem>(std::move(f), toVector(lower, "lower"), toVector(upper, "upper"), batch,
                                               std::move(name));
        }

        /// lower / upper: floats (the same in every dimension) or arrays of \p dim values.
        ProblemPtr makeTest(const std::string &name, std::size_t dim, py::handle lower, py::handle upper,
                            py::handle shift)
        {
            std::vector<double> s;
            if (!shift.is_none())
                s = toVector(shift, "shift", dim);
            const bool scalar = (py::isinstance<py::float_>(lower) || py::isinstance<py::int_>(lower)) &&
                                (py::isinstance<py::float_>(upper) || py::isinstance<py::int_>(upper));
            if (scalar)
            {
                ProblemPtr p = optim::makeTestProblem(testFunction(name), dim, py::cast<double>(lower),
                                                      py::cast<double>(upper), std::move(s));
                p->validate();
                return p;
            }
            std::shared_ptr<const optim::Problem> f =
                optim::makeTestProblem(testFunction(name), dim, 0, 1, std::move(s));
            auto p = std::make_shared<optim::FunctionProblem>(
                toVector(lower, "lower", dim), toVector(upper, "upper", dim),
                [f](const double *x, std::size_t) { return f->fitness(x); }, f->name());
            p->validate();
            return p;
        }
    }  // namespace

    void bindProblems(py::module_ &m)
    {
        bindProblemClass(m);
        py::class_<PyProblem, optim::Problem, std::shared_ptr<PyProblem>>(
            m, "FunctionProblem",
            "A Python objective on the box [lower, upper]: f(x) -> float on one point x of shape (d,), or with "
            "batch=True f(X) -> array of n values on the rows of X, shape (n, d). x and X are read-only views of "
            "the optimizer's memory, valid during the call: copy what you keep. With threads > 1 the objective is "
            "called from several threads at once (each holding the GIL) and must be thread-safe.")
            .def(py::init(&makeFunctionProblem), py::arg("function"), py::arg("lower"), py::arg("upper"),
                 py::arg("batch") = false, py::arg("name") = "objective")
            .def_property_readonly("function", &PyProblem::function, "The Python callable.");
        m.def("test_problem", &makeTest, py::arg("name"), py::arg("dimension"), py::arg("lower"), py::arg("upper"),
              py::arg("shift") = py::none(),
              "A classical test function on the box [lower, upper] (floats or arrays of dimension values) with "
              "z = x - shift, in C++ (no Python in the loop): sphere, rosenbrock, rastrigin, ackley, griewank, "
              "schwefel226.");
        m.def(
            "test_shift",
            [](std::size_t dim, double a, std::uint64_t seed) { return toArray(optim::testShift(dim, a, seed)); },
            py::arg("dimension"), py::arg("a"), py::arg("seed") = 12345,
            "The deterministic shift vector in [-a, a]^dimension the C++ tests use.");
        m.def(
            "evaluate_test_function",
            [](const std::string &name, py::handle z)
            {
                const auto a = vectorArg(z, "z");
                return optim::evaluateTestFunction(testFunction(name), a.data(), static_cast<std::size_t>(a.shape(0)));
            },
            py::arg("name"), py::arg("z"), "The raw test function at z (no shift).");
    }
}  // namespace ompl_mcoa::python
