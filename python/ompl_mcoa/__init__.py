"""ompl_mcoa: the Multi-Strategy Enhanced Crayfish Optimization Algorithm (MCOA) and its peers,
the paper's UAV world and grid maps, and every planner of the library, from Python.

Optimizers (the C++ core; any Python objective, on one point or a batch at a time):
    minimize(fun, bounds, ...)          one call, SciPy's style -> OptimizeResult
    Optimizer(name, **params)           run(), resume(), params, population, schedule_for()
    algorithms()                        every registered optimizer
    FunctionProblem(f, lower, upper, batch=False), test_problem(name, d, lower, upper)
Worlds:
    World.paper(), load_world(path), PaperCost(world, uavs)   the paper's UAV cost
    UavValidity(world)                  the UAV planners' checkers (exact motions)
    GridMap, read_map(path), GridValidity, any_angle_shortest_path()   grid maps, exact
    Scenario(spec)                      a world as the programs' --scenario names it; score_path()
Planners:
    plan(scenario, planner, ...)        -> PlanResult (path array, cost terms, properties)
    planners()                          MCOA, the portfolio, OMPL's planners
    benchmark_db.read_benchmark(db)     a benchmark database as plain rows

The GIL is released while C++ runs; Ctrl-C stops a run and raises Interrupted (a
KeyboardInterrupt) carrying the best result so far. Bad input raises ValueError with the C++
validation's message. See docs/python.md.
"""
from . import benchmark_db
from ._core import (FunctionProblem, GridMap, GridValidity, PaperCost, Problem, Scenario, World, __version__,
                    any_angle_shortest_path, builtin_scenarios, convex_corners, evaluate_test_function, load_world,
                    octile_shortest_path, random_block_map, read_map, set_log_level, test_problem, test_shift,
                    UavValidity)
from ._optimize import Optimizer, algorithms, minimize
from ._planning import plan, planners
from ._results import Interrupted, OptimizeResult, PlanResult

__all__ = [
    "FunctionProblem", "GridMap", "GridValidity", "Interrupted", "OptimizeResult", "Optimizer", "PaperCost",
    "PlanResult", "Problem", "Scenario", "World", "__version__", "algorithms", "any_angle_shortest_path",
    "benchmark_db", "builtin_scenarios", "convex_corners", "evaluate_test_function", "load_world", "minimize",
    "octile_shortest_path", "plan", "planners", "random_block_map", "read_map", "set_log_level", "test_problem",
    "test_shift", "UavValidity",
]
