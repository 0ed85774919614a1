// ompl_mcoa._core: the C++ side of the Python package ompl_mcoa (docs/python.md). The package's
// Python layer (python/ompl_mcoa/) adds the Pythonic entry points: Optimizer, minimize(), plan(),
// the result classes and the benchmark database reader.
#include <ompl/util/Console.h>
#include <pybind11/pybind11.h>

#include "Bindings.h"

#ifndef OMPL_MCOA_VERSION
#define OMPL_MCOA_VERSION "unknown"
#endif

PYBIND11_MODULE(_core, m)
{
    m.doc() = "ompl_mcoa's C++ core: the optimizers, the worlds and the planners (use the package ompl_mcoa).";
    m.attr("__version__") = OMPL_MCOA_VERSION;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // OMPL's info messages would go to stdout
    ompl_mcoa::python::bindProblems(m);
    ompl_mcoa::python::bindAlgorithms(m);
    ompl_mcoa::python::bindUav(m);
    ompl_mcoa::python::bindGrid(m);
    ompl_mcoa::python::bindPlanning(m);
}
