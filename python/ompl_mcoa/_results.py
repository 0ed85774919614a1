"""What a run returns: OptimizeResult (an optimizer on a problem), PlanResult (a planner on a
world), and Interrupted, the KeyboardInterrupt that carries the result of a run Ctrl-C stopped."""
from dataclasses import dataclass, field
from typing import Optional

import numpy as np


class Interrupted(KeyboardInterrupt):
    """Ctrl-C (SIGINT) stopped a run. ``result`` holds what it had: the best point so far
    (OptimizeResult) or the best path so far (PlanResult). A subclass of KeyboardInterrupt, so an
    uncaught one ends a script as Ctrl-C does."""

    def __init__(self, result):
        super().__init__("interrupted; the best result so far is in .result")
        self.result = result


@dataclass
class OptimizeResult:
    """The result of an optimizer's run (cumulative over run() and resume() calls).

    x            best point ever evaluated, shape (d,) (empty when none was)
    fun          its value (inf when none)
    evaluations  objective evaluations since run()
    iterations   iterations since run()
    stop_reason  'iterations', 'evaluations', 'time' (time_limit), 'interrupted' (Ctrl-C) or
                 'stop predicate'
    history      structured array, one entry after the initial population then one per
                 iteration: fields 'iteration', 'evaluations', 'best'
    algorithm    the optimizer's spec as given, e.g. 'MCOA/opposition=off'
    time         wall time of this call, seconds
    """

    x: np.ndarray
    fun: float
    evaluations: int
    iterations: int
    stop_reason: str
    history: np.ndarray
    algorithm: str = ""
    time: float = 0.0

    @property
    def nfev(self) -> int:
        """SciPy's name for ``evaluations``."""
        return self.evaluations

    @property
    def nit(self) -> int:
        """SciPy's name for ``iterations``."""
        return self.iterations


@dataclass
class PlanResult:
    """The result of one planning run, as mcoa_plan and mcoa_benchmark record it.

    path         the solution's states in world coordinates, shape (states, 2 or 3); empty when
                 no solution was found
    solved       a path was found (exact or approximate); exact: it reaches the goal
    cost         the whole-path cost the planners minimise (programs::pathCost; UAV: J1..J4)
    length       path length in world units
    time         wall time of solve(), seconds
    evaluations  the metaheuristics' evaluations (OMPL's planners: motion checks)
    iterations   iterations (the metaheuristics', or OMPL's progress property)
    stop_reason  why a metaheuristic's solve() returned ('' for OMPL's planners; 'interrupted')
    quality      programs::PathMeter's figures: cost, additive_cost, length, clearance, turning,
                 states, correct (an independent re-check), ratio (length / optimum)
    terms        UAV worlds: the path's J1..J4 and cost (weighted), else None
    properties   the run's properties as mcoa_benchmark records them (programs::recordPlannerRun:
                 evaluations, iterations, optimizer_seed, first_path_time, co_planner_rounds,
                 routes, stop_reason, gain_*; time, solved, status)
    optimum      the world's exact optimum length (grids; NaN when unknown), ratio length/optimum
    convergence  every improvement the planner reported: rows (time, cost, evaluations)
    """

    planner: str
    spec: str
    scenario: str
    seed: int
    solved: bool
    exact: bool
    status: str
    interrupted: bool
    path: np.ndarray
    cost: float
    length: float
    time: float
    evaluations: int
    iterations: int
    stop_reason: str
    quality: dict
    terms: Optional[dict]
    properties: dict
    optimum: float
    optimum_note: str
    ratio: float
    convergence: np.ndarray = field(repr=False)
