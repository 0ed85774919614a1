// Shared helpers of the Python module (Common.h).
#include "Common.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_mcoa/programs/Cli.h"

namespace ompl_mcoa::python
{
    std::string shapeText(const py::array &a)
    {
        std::string s = "(";
        for (py::ssize_t i = 0; i < a.ndim(); ++i)
            s += (i ? ", " : "") + std::to_string(a.shape(i));
        return s + (a.ndim() == 1 ? ",)" : ")");
    }

    std::uint64_t countArg(py::handle value, const char *what, std::uint64_t lo, std::uint64_t hi)
    {
        if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value))
            throw py::type_error(std::string(what) + " must be an int, not " +
                                 py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>());
        return programs::parseInteger(what, py::str(value).cast<std::string>(), lo, hi);
    }

    double secondsArg(py::handle value, const char *what)
    {
        if (value.is_none())
            return std::numeric_limits<double>::infinity();
        if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)))
            throw py::type_error(std::string(what) + " must be a number of seconds, not " +
                                 py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>());
        const std::string text = py::repr(py::float_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
        return programs::parseReal(what, text, 0.0, programs::kMaxSeconds, true);
    }

    py::array readOnlyView(const double *data, py::ssize_t rows, py::ssize_t d, py::handle owner)
    {
        // NumPy's C API directly (pybind11's array constructor allocates shape and stride vectors):
        // the objective's argument is made once per call. Flags 0: read-only; NumPy computes the
        // contiguity. Without an owner the view owns nothing and keeps nothing alive.
        auto &api = py::detail::npy_api::get();
        static PyObject *const descr = api.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_);
        Py_intptr_t shape[2] = {rows, d};
        const int nd = rows >= 0 ? 2 : 1;
        Py_INCREF(descr);  // PyArray_NewFromDescr steals it
        PyObject *view = api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, nd, rows >= 0 ? shape : shape + 1, nullptr,
                                                   const_cast<double *>(data), 0, nullptr);
        if (!view)
            throw py::error_already_set();
        if (owner && !owner.is_none() && api.PyArray_SetBaseObject_(view, owner.inc_ref().ptr()) != 0)
        {
            Py_DECREF(view);
            throw py::error_already_set();
        }
        return py::reinterpret_steal<py::array>(view);
    }

    namespace
    {
        /// obj as a C-contiguous array of doubles (a copy only when it is not one already).
        py::array_t<double, py::array::c_style | py::array::forcecast> realArray(py::handle obj, const char *what)
        {
            try
            {
                return py::cast<py::array_t<double, py::array::c_style | py::array::forcecast>>(obj);
            }
            catch (const py::cast_error &)
            {
                throw py::value_error(std::string(what) + ": expected an array of real numbers");
            }
        }
    }  // namespace

    py::array_t<double, py::array::c_style | py::array::forcecast> vectorArg(py::handle obj, const char *what,
                                                                             std::size_t size)
    {
        auto a = realArray(obj, what);
        if (a.ndim() != 1)
            throw py::value_error(std::string(what) + ": expected a 1-D array, got shape " + shapeText(a));
        if (size && static_cast<std::size_t>(a.shape(0)) != size)
            throw py::value_error(std::string(what) + ": expected " + std::to_string(size) + " values, got " +
                                  std::to_string(a.shape(0)));
        return a;
    }

    std::vector<double> toVector(py::handle obj, const char *what, std::size_t size)
    {
        const auto a = vectorArg(obj, what, size);
        return std::vector<double>(a.data(), a.data() + a.shape(0));
    }

    py::array_t<double, py::array::c_style | py::array::forcecast> rowsArg(py::handle obj, const char *what,
                                                                           std::size_t d)
    {
        auto a = realArray(obj, what);
        if (a.ndim() == 1 && static_cast<std::size_t>(a.shape(0)) == d)
            return a.reshape({py::ssize_t{1}, static_cast<py::ssize_t>(d)});
        if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(1)) != d)
            throw py::value_error(std::string(what) + ": expected shape (n, " + std::to_string(d) + ") or (" +
                                  std::to_string(d) + ",), got " + shapeText(a));
        return a;
    }

    std::string paramText(py::handle value)
    {
        if (py::isinstance<py::bool_>(value))
            return value.cast<bool>() ? "true" : "false";
        if (py::isinstance<py::int_>(value))
            return py::str(value).cast<std::string>();
        if (py::isinstance<py::float_>(value))
            return py::repr(value).cast<std::string>();
        if (py::isinstance<py::str>(value))
            return value.cast<std::string>();
        throw py::type_error("a parameter value is a bool, an int, a float or a str, not " +
                             py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>());
    }

    py::object paramValue(const optim::Param &p)
    {
        const std::string v = p.get();
        if (p.range == "0,1")
            return py::bool_(v == "1");
        if (p.range.find(':') != std::string::npos)
        {
            if (p.range.find('.') != std::string::npos)
                return py::float_(std::stod(v));
            return py::int_(py::str(v));
        }
        return py::str(v);
    }

    py::dict describeParams(const std::vector<optim::Param> &params)
    {
        py::dict d;
        for (const auto &p : params)
        {
            py::dict e;
            e["value"] = paramValue(p);
            e["description"] = p.description;
            e["range"] = p.range;
            d[py::str(p.name)] = e;
        }
        return d;
    }

    py::object fromJson(const std::string &text)
    {
        static py::handle loads = py::object(py::module_::import("json").attr("loads")).release();  // never freed
        return loads(text);
    }

    void ErrorSlot::capture(py::error_already_set &e)
    {
        std::lock_guard<std::mutex> lk(mutex_);
        failed_.store(true);
        if (error_ || interrupted_)
            return;  // the first error wins
        if (e.matches(PyExc_KeyboardInterrupt))
            interrupted_ = true;
        else
            error_ = std::make_exception_ptr(e);
    }

    void ErrorSlot::reset()
    {
        std::lock_guard<std::mutex> lk(mutex_);
        failed_.store(false);
        error_ = nullptr;
        interrupted_ = false;
    }

    bool ErrorSlot::rethrow()
    {
        std::exception_ptr error;
        bool interrupted;
        {
            std::lock_guard<std::mutex> lk(mutex_);
            error = error_;
            interrupted = interrupted_;
        }
        reset();
        if (error)
            std::rethrow_exception(error);
        return interrupted;
    }

    RunScope::RunScope(ErrorSlot *objective, unsigned stride)
      : objective_(objective)
      , owner_(std::this_thread::get_id())
      , stride_(stride == 0 ? 1 : stride)
      , nextPoll_(std::chrono::steady_clock::now() + std::chrono::milliseconds(20))
    {
        if (objective_)
            objective_->reset();
    }

    bool RunScope::stop()
    {
        if (interrupted_.load(std::memory_order_relaxed) || (objective_ && objective_->failed()))
            return true;
        // Only the calling thread may run Python's signal handlers; the clock is read every
        // stride-th call (a few nanoseconds per evaluation of an optimizer).
        if (std::this_thread::get_id() != owner_ || ++calls_ % stride_ != 0)
            return false;
        const auto now = std::chrono::steady_clock::now();
        if (now < nextPoll_)
            return false;
        nextPoll_ = now + std::chrono::milliseconds(20);
        poll();
        return interrupted_.load(std::memory_order_relaxed);
    }

    void RunScope::poll()
    {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() == 0)
            return;
        // A handler raised: KeyboardInterrupt for Ctrl-C (the run stops and returns its best
        // point; the Python layer raises ompl_mcoa.Interrupted, a KeyboardInterrupt, with it), or
        // another exception of a user's handler (raised after the run).
        py::error_already_set e;
        signals_.capture(e);
        interrupted_.store(true);
    }

    bool RunScope::finish()
    {
        const bool objectiveInterrupted = objective_ && objective_->rethrow();
        const bool signalled = signals_.rethrow();
        return objectiveInterrupted || signalled || interrupted_.load();
    }

    std::function<bool()> stopPredicate(RunScope &scope, double seconds)
    {
        if (!(seconds > 0) || !std::isfinite(seconds))
            return [&scope] { return scope.stop(); };
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        return [&scope, deadline] { return scope.stop() || std::chrono::steady_clock::now() >= deadline; };
    }
}  // namespace ompl_mcoa::python
