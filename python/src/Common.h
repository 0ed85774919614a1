#pragma once
/// \file Common.h
/// \brief What every part of the Python module shares: NumPy arrays over C++ memory (views, and
/// vectors handed over without a copy), Python values as parameter text, and RunScope, which
/// lets a C++ run with the GIL released stop on Ctrl-C or on an error of a Python objective.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "ompl_mcoa/optim/Params.h"

namespace ompl_mcoa::python
{
    namespace py = pybind11;

    /// A NumPy array that owns \p v (moved, not copied), of the given shape (default: 1-D).
    template <class T>
    py::array_t<T> toArray(std::vector<T> &&v, std::vector<py::ssize_t> shape = {})
    {
        auto *owned = new std::vector<T>(std::move(v));
        py::capsule free(owned, [](void *p) { delete static_cast<std::vector<T> *>(p); });
        if (shape.empty())
            shape.push_back(static_cast<py::ssize_t>(owned->size()));
        return py::array_t<T>(shape, owned->data(), free);
    }

    /// "(3, 4)" or "(3,)".
    std::string shapeText(const py::array &a);

    /// A read-only NumPy view of n rows of d doubles at \p data (1-D when rows < 0), no copy; it
    /// keeps \p owner alive. The caller keeps the memory valid as long as the view is used.
    py::array readOnlyView(const double *data, py::ssize_t rows, py::ssize_t d, py::handle owner);

    /// A C-contiguous float64 array of \p obj (a view when it already is one): 1-D of \p size
    /// values (size 0: any), else ValueError naming \p what.
    py::array_t<double, py::array::c_style | py::array::forcecast> vectorArg(py::handle obj, const char *what,
                                                                             std::size_t size = 0);
    /// \p obj as a vector of doubles (1-D; size 0: any size), ValueError naming \p what otherwise.
    std::vector<double> toVector(py::handle obj, const char *what, std::size_t size = 0);
    /// \p obj as an (n, d) C-contiguous float64 array; a 1-D array of d values is one row.
    /// ValueError naming \p what when its columns are not d.
    py::array_t<double, py::array::c_style | py::array::forcecast> rowsArg(py::handle obj, const char *what,
                                                                           std::size_t d);

    /// An int argument in [lo, hi] (the programs' parseInteger: the same ValueError message as
    /// the C++ options, named \p what); TypeError for a value that is not an int.
    std::uint64_t countArg(py::handle value, const char *what, std::uint64_t lo, std::uint64_t hi);
    /// Seconds in (0, 86400] (the programs' --time range), or +infinity for None.
    double secondsArg(py::handle value, const char *what);

    /// The text a parameter setter reads for a Python value: bool -> true/false, int -> digits,
    /// float -> the shortest text that reads back to it, str as is. TypeError otherwise.
    std::string paramText(py::handle value);
    /// A parameter's value as a Python value, by the form of its range: int, float, bool or str.
    py::object paramValue(const optim::Param &p);
    /// {name: {"value", "description", "range"}} of every parameter.
    py::dict describeParams(const std::vector<optim::Param> &params);

    /// The Python object of a JSON text (json.loads).
    py::object fromJson(const std::string &text);

    /// Errors of a Python objective, caught with the GIL held on whatever thread called it, kept
    /// until the run is over: the first one wins; a KeyboardInterrupt only marks the run
    /// interrupted.
    class ErrorSlot
    {
    public:
        /// Inside a catch of py::error_already_set (GIL held).
        void capture(py::error_already_set &e);
        bool failed() const
        {
            return failed_.load(std::memory_order_relaxed);
        }
        /// Forgets any error (GIL held).
        void reset();
        /// GIL held: rethrows a captured error other than KeyboardInterrupt; true when a
        /// KeyboardInterrupt was caught.
        bool rethrow();

    private:
        std::atomic<bool> failed_{false};
        std::mutex mutex_;
        std::exception_ptr error_;
        bool interrupted_{false};
    };

    /// One C++ run called from Python: created with the GIL held on the calling thread, it polls
    /// Python's signal handlers (PyErr_CheckSignals, the GIL taken briefly) at most every 20 ms
    /// from that thread, so Ctrl-C stops the run, and reports a failed objective. A signal handler
    /// that raises KeyboardInterrupt marks the run interrupted (the exception is dropped: the
    /// Python layer raises ompl_mcoa.Interrupted instead); another exception is raised by finish().
    class RunScope
    {
    public:
        /// \p objective: the errors of the run's Python objective (may be null); the clock is
        /// read at every \p stride-th call of stop() on the calling thread.
        explicit RunScope(ErrorSlot *objective = nullptr, unsigned stride = 1);
        /// True when the run should stop (callable from any thread, without the GIL).
        bool stop();
        /// GIL held, after the run: rethrows the objective's error; true when interrupted.
        bool finish();

    private:
        void poll();

        ErrorSlot *objective_;
        ErrorSlot signals_;  // an exception of a signal handler
        std::thread::id owner_;
        unsigned stride_;
        std::atomic<bool> interrupted_{false};
        unsigned calls_{0};
        std::chrono::steady_clock::time_point nextPoll_;
    };

    /// A deadline (seconds from now; infinite or <= 0: none) and a RunScope as one predicate.
    std::function<bool()> stopPredicate(RunScope &scope, double seconds);
}  // namespace ompl_mcoa::python
