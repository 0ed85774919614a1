"""The planners of the factory from Python: plan() runs one on a world and returns the path as
an array, its cost terms and the run's properties, the way mcoa_plan and mcoa_benchmark do."""
from . import _core
from ._results import Interrupted, PlanResult


def planners():
    """Every planner plan() knows: [{'name', 'description', 'metaheuristic'}]: the core's
    optimizers as MetaheuristicPlanners (MCOA first), the portfolio
    'MCOA+InformedRRTstar+SerialPRMstar', then OMPL's planners (RRTstar, PRMstar, BITstar, ...)."""
    return _core.planners()


def plan(scenario="uav", planner="MCOA", *, time_limit=1.0, iterations=None, max_evaluations=None, population=50,
         waypoints=8, seed=1, world_refiner=True, optimum_time=1.0, warm_start=None):
    """Plans a path on ``scenario`` (a Scenario, or its spec: 'uav', 'grid20', a world file or a
    map) with ``planner``, a spec ``'NAME[/param=value...]'`` as every program reads it (e.g.
    'MCOA/opposition=init', 'RRTstar/range=5'). The defaults are mcoa_plan's: the same arguments
    and seed give the same run as ``mcoa_plan --scenario S --planner P --seed N ...``.

    time_limit       seconds, (0, 86400]: every planner's budget
    iterations       a budget of one schedule of this many iterations (mcoa_plan --iterations:
                     deterministic for a seed); metaheuristics only (ValueError for OMPL's)
    max_evaluations  the equal-evaluation budget (mcoa_benchmark --budget evals=N): at most this
                     many evaluations, the schedule T set to end with them (T from ``iterations``
                     when given, else the paper's 1000 as the pilot's); metaheuristics only
                     (ValueError for OMPL's, as for warm_start)
    population, waypoints, seed, warm_start ('off', 'line', 'auto', 'planner'): the
                     metaheuristics' settings (seed also seeds OMPL's generator)
    world_refiner    give the metaheuristics the world's path refiner (grids: through corners)
    optimum_time     seconds the world's exact optimum may take after the run (0: skip)

    Returns a PlanResult. Bad input raises ValueError with the programs' message; Ctrl-C stops
    the planner and raises Interrupted with the best path so far in ``result``.
    """
    if isinstance(scenario, str):
        scenario = _core.Scenario(scenario)
    d = _core._plan(scenario, planner, time_limit, iterations, max_evaluations, population, waypoints, seed,
                    world_refiner, optimum_time, warm_start or "")
    result = PlanResult(**d)
    if result.interrupted:
        raise Interrupted(result)
    return result
