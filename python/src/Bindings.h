#pragma once
/// \file Bindings.h
/// \brief The parts of the extension module ompl_mcoa._core, one function per part.

#include <pybind11/pybind11.h>

namespace ompl_mcoa::python
{
    /// Problem, FunctionProblem, the test functions (ProblemBindings.cpp).
    void bindProblems(pybind11::module_ &m);
    /// Algorithm (every optimizer of the registry), algorithms(), schedule_for() (AlgorithmBindings.cpp).
    void bindAlgorithms(pybind11::module_ &m);
    /// World, load_world() (UavBindings.cpp), PaperCost (bindPaperCost, PaperCostBindings.cpp).
    void bindUav(pybind11::module_ &m);
    void bindPaperCost(pybind11::module_ &m);
    /// GridMap, GridValidity, the exact optimum (GridBindings.cpp).
    void bindGrid(pybind11::module_ &m);
    /// Scenario, planners(), plan() (PlanBindings.cpp).
    void bindPlanning(pybind11::module_ &m);
}  // namespace ompl_mcoa::python
