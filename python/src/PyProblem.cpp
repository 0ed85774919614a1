// A Python callable as a problem of the optimizer core (PyProblem.h).
#include "PyProblem.h"

#include <cstring>

namespace ompl_mcoa::python
{
    namespace
    {
        /// Sets a Python exception of \p type and captures it as the run's error.
        [[noreturn]] void fail(ErrorSlot &errors, PyObject *type, const std::string &message)
        {
            PyErr_SetString(type, message.c_str());
            py::error_already_set e;
            errors.capture(e);
            throw optim::EvaluationInterrupted{};
        }

        /// The values of \p r when it is a C-contiguous 1-D float64 array of n values, else null
        /// (then converted by NumPy, or refused).
        const double *contiguousValues(const py::object &r, std::size_t n)
        {
            auto &api = py::detail::npy_api::get();
            if (!api.PyArray_Check_(r.ptr()))
                return nullptr;
            const auto *a = py::detail::array_proxy(r.ptr());
            const bool ok =
                a->nd == 1 && static_cast<std::size_t>(a->dimensions[0]) == n &&
                py::detail::array_descriptor_proxy(a->descr)->type_num == py::detail::npy_api::NPY_DOUBLE_ &&
                (n < 2 || a->strides[0] == static_cast<Py_intptr_t>(sizeof(double))) &&
                py::detail::array_descriptor_proxy(a->descr)->byteorder != '>';
            return ok ? reinterpret_cast<const double *>(a->data) : nullptr;
        }

        std::string typeName(py::handle h)
        {
            return py::str(py::type::handle_of(h).attr("__name__")).cast<std::string>();
        }
    }  // namespace

    PyProblem::PyProblem(py::object function, std::vector<double> lower, std::vector<double> upper, bool batch,
                         std::string name)
      : function_(std::move(function))
      , lower_(std::move(lower))
      , upper_(std::move(upper))
      , batch_(batch)
      , name_(std::move(name))
    {
        if (!PyCallable_Check(function_.ptr()))
            throw py::type_error("the objective must be callable, not " + typeName(function_));
        validate();  // std::invalid_argument (ValueError) naming the defect of the bounds
    }

    PyProblem::~PyProblem()
    {
        py::gil_scoped_acquire gil;
        function_ = py::object();
    }

    void PyProblem::beginRun() const
    {
        if (running_.exchange(true))
            throw py::value_error("the problem '" + name_ +
                                  "' is already being optimised (by another thread): one run at a time per problem");
        warned_.store(false);
    }

    void PyProblem::endRun() const
    {
        running_.store(false);
    }

    py::object PyProblem::call(const double *X, py::ssize_t rows, py::object &view) const
    {
        view = readOnlyView(X, rows, static_cast<py::ssize_t>(lower_.size()), py::handle());
        PyObject *r = PyObject_CallOneArg(function_.ptr(), view.ptr());
        if (!r)
        {
            py::error_already_set e;
            errors_.capture(e);
            throw optim::EvaluationInterrupted{};
        }
        return py::reinterpret_steal<py::object>(r);
    }

    void PyProblem::checkKept(const py::object &view) const
    {
        // Called once the result is released: a result that is a view of the argument (X[:, 0])
        // is not kept.
        if (Py_REFCNT(view.ptr()) <= 1 || warned_.exchange(true))
            return;
        if (PyErr_WarnEx(PyExc_RuntimeWarning,
                         "ompl_mcoa: the objective kept its argument, a read-only view of the optimizer's memory "
                         "that is valid during the call only (it will change): keep a copy (x.copy()) instead",
                         1) != 0)
        {
            py::error_already_set e;  // the warning was turned into an error
            errors_.capture(e);
            throw optim::EvaluationInterrupted{};
        }
    }

    double PyProblem::pointValue(const double *x) const
    {
        py::object view;
        py::object r = call(x, -1, view);
        double v;
        if (PyFloat_CheckExact(r.ptr()))
            v = PyFloat_AS_DOUBLE(r.ptr());
        else if ((v = PyFloat_AsDouble(r.ptr())) == -1.0 && PyErr_Occurred())
        {
            PyErr_Clear();
            fail(errors_, PyExc_TypeError,
                 "the objective '" + name_ + "' returned " + typeName(r) + ", not a real number");
        }
        r = py::object();
        checkKept(view);
        return v;
    }

    double PyProblem::fitness(const double *x) const
    {
        if (batch_)
        {
            double v = 0;
            batchFitness(x, 1, &v);
            return v;
        }
        py::gil_scoped_acquire gil;
        if (errors_.failed())
            throw optim::EvaluationInterrupted{};
        return pointValue(x);
    }

    void PyProblem::batchFitness(const double *X, std::size_t n, double *out) const
    {
        py::gil_scoped_acquire gil;
        if (errors_.failed())
            throw optim::EvaluationInterrupted{};
        if (!batch_)  // a point objective on a slice of rows (the evaluation threads' way)
        {
            for (std::size_t i = 0; i < n; ++i)
                out[i] = pointValue(X + i * lower_.size());
            return;
        }
        py::object view;
        py::object r = call(X, static_cast<py::ssize_t>(n), view);
        readValues(r, n, out);
        r = py::object();
        checkKept(view);
    }

    void PyProblem::readValues(const py::object &r, std::size_t n, double *out) const
    {
        if (const double *v = contiguousValues(r, n))  // the usual answer: read in place
        {
            std::memcpy(out, v, n * sizeof(double));
            return;
        }
        using Values = py::array_t<double, py::array::c_style | py::array::forcecast>;
        const Values values = Values::ensure(r);
        if (!values)
            fail(errors_, PyExc_TypeError,
                 "the batch objective '" + name_ + "' returned " + typeName(r) + ", not an array of real numbers");
        if (values.ndim() != 1 || static_cast<std::size_t>(values.shape(0)) != n)
            fail(errors_, PyExc_ValueError,
                 "the batch objective '" + name_ + "' returned an array of shape " + shapeText(values) + " for " +
                     std::to_string(n) + " points; expected shape (" + std::to_string(n) + ",)");
        std::memcpy(out, values.data(), n * sizeof(double));
    }

    PyProblemRun::PyProblemRun(const optim::Problem &problem) : py_(dynamic_cast<const PyProblem *>(&problem))
    {
        if (py_)
            py_->beginRun();
    }

    PyProblemRun::~PyProblemRun()
    {
        if (py_)
            py_->endRun();
    }
}  // namespace ompl_mcoa::python
