"""The optimizers of the core from Python: Optimizer (any registered algorithm, its parameters,
run and resume) and minimize() (one call, SciPy's style)."""
import numpy as np

from . import _core
from ._results import Interrupted, OptimizeResult


def algorithms():
    """Every optimizer of the registry, MCOA first: a list of {'name', 'description'}."""
    return _core.algorithms()


def _result(d, spec):
    return OptimizeResult(x=d["x"], fun=d["fun"], evaluations=d["evaluations"], iterations=d["iterations"],
                          stop_reason=d["stop_reason"], history=d["history"], algorithm=spec, time=d["time"])


class Optimizer:
    """An optimizer of the core, by name or spec ``'NAME[/param=value...]'`` (the programs' syntax,
    e.g. ``'MCOA/opposition=off'``), with its parameters as keywords::

        opt = Optimizer("MCOA", population_size=50, seed=3)
        result = opt.run(problem, iterations=1000)

    Every optimizer has population_size, seed and threads (evaluation threads; the result does
    not depend on them), then its own parameters (``params``). A bad name or value raises
    ValueError with the message of the C++ validation (the name, the value and the accepted
    range). The problem is a Problem (PaperCost, test_problem(): C++ throughout) or a
    FunctionProblem (a Python objective). The GIL is released while the optimizer runs; Ctrl-C
    stops it and raises Interrupted, whose ``result`` holds the best point so far.
    """

    def __init__(self, algorithm="MCOA", **params):
        self._alg = _core.Algorithm(algorithm)
        for name, value in params.items():
            self.set(name, value)

    @property
    def name(self):
        """The canonical name, e.g. 'MCOA'."""
        return self._alg.name

    @property
    def spec(self):
        """The spec as given."""
        return self._alg.spec

    @property
    def description(self):
        return self._alg.description

    @property
    def params(self):
        """Every parameter's current value, {name: value} (int, float, bool or str)."""
        return {name: p["value"] for name, p in self._alg.params.items()}

    @property
    def param_info(self):
        """Every parameter: {name: {'value', 'description', 'range'}} (range: OMPL's 'lo:step:hi',
        '0,1' for a bool, 'a,b,c' for a choice)."""
        return self._alg.params

    def set(self, name, value):
        """Sets a parameter (ValueError naming it and the accepted range when refused)."""
        self._alg.set(name, value)

    def get(self, name):
        return self._alg.get(name)

    def run(self, problem, iterations=1000, *, max_evaluations=None, time_limit=None, initial_points=None):
        """Starts afresh on ``problem`` and runs until the first of: ``iterations`` (the schedule
        length T of MCOA's C = 2 - t/T and the like; 0 evaluates the initial population only),
        ``max_evaluations`` (never exceeded), ``time_limit`` seconds, Ctrl-C. ``initial_points``
        (k, d): a warm start placed in the initial population. Returns an OptimizeResult."""
        self._alg.set_initial_points(initial_points)
        d = self._alg.run(problem, iterations, max_evaluations, time_limit)
        return self._finish(d)

    def resume(self, iterations=1000, *, max_evaluations=None, time_limit=None):
        """Continues the last run from its population under a fresh budget (a finished schedule
        starts a new one of ``iterations``). The result is cumulative."""
        return self._finish(self._alg.resume(iterations, max_evaluations, time_limit))

    def _finish(self, d):
        result = _result(d, self.spec)
        if d["interrupted"]:
            raise Interrupted(result)
        return result

    @property
    def population(self):
        """The current population: (X of shape (n, d), f of shape (n,)), copies."""
        return self._alg.population()

    def schedule_for(self, problem, evaluations, paper_iterations=1000):
        """The schedule length T that makes a run end when ``evaluations`` are spent (the rule
        of every program, programs::scheduleFor: a pilot run of this optimizer as configured,
        seed 0, on ``problem``, at most 200,000 evaluations)."""
        return self._alg.schedule_for(problem, evaluations, paper_iterations)

    def __repr__(self):
        return f"Optimizer({self.spec!r})"


def _bounds(bounds):
    """(lower, upper) from SciPy's forms: a sequence of (min, max) pairs, or an object with lb and ub."""
    if hasattr(bounds, "lb") and hasattr(bounds, "ub"):
        return np.asarray(bounds.lb, dtype=float), np.asarray(bounds.ub, dtype=float)
    b = np.asarray(bounds, dtype=float)
    if b.ndim != 2 or b.shape[1] != 2:
        raise ValueError(f"bounds: expected a sequence of (min, max) pairs, got shape {b.shape}")
    return np.ascontiguousarray(b[:, 0]), np.ascontiguousarray(b[:, 1])


def _problem(fun, bounds, batch):
    if isinstance(fun, _core.Problem):
        if bounds is not None:
            raise ValueError("bounds: a Problem has its own bounds; pass bounds with a callable only")
        return fun
    if bounds is None:
        raise ValueError("bounds: required with a callable objective")
    lower, upper = _bounds(bounds)
    return _core.FunctionProblem(fun, lower, upper, batch=batch, name=getattr(fun, "__name__", "objective"))


def _pilot_problem(problem):
    """What the schedule's pilot runs on: the problem itself when it is C++ (paper_uav's rule), a
    C++ sphere over the same box for a Python objective (the planner's rule: no Python calls)."""
    if not isinstance(problem, _core.FunctionProblem):
        return problem
    lo, hi = problem.lower_bounds, problem.upper_bounds
    return _core.test_problem("sphere", problem.dimension, lo, hi, shift=0.5 * (lo + hi) + 0.1 * (hi - lo))


def minimize(fun, bounds=None, *, batch=False, algorithm="MCOA", iterations=None, max_evaluations=None,
             time_limit=None, seed=1, population_size=None, threads=1, params=None, initial_points=None):
    """Minimises ``fun`` over a box with an optimizer of the core; returns an OptimizeResult.

    fun              a Problem (PaperCost, test_problem()), or a callable: f(x) -> float on one
                     point x of shape (d,), or with ``batch=True`` f(X) -> n values on the rows of
                     X, shape (n, d) (a NumPy-vectorised objective; SciPy's ``vectorized`` passes
                     the transpose). x and X are read-only views, valid during the call.
    bounds           a sequence of (min, max) pairs or scipy.optimize.Bounds (callables only)
    algorithm        a name or spec of algorithms(), e.g. 'MCOA' or 'GWO'
    iterations       the schedule length T (default 1000; with max_evaluations alone, the T
                     that ends the schedule with the budget, Optimizer.schedule_for's rule, the
                     pilot on a C++ sphere over the box for a Python objective)
    max_evaluations  at most this many evaluations
    time_limit       seconds
    seed, population_size, threads, params (a dict): the optimizer's parameters; with
                     threads > 1 a Python objective is called from several threads at once
    """
    problem = _problem(fun, bounds, batch)
    opt = Optimizer(algorithm, seed=seed, threads=threads, **(params or {}))
    if population_size is not None:
        opt.set("population_size", population_size)
    if iterations is None:
        iterations = 1000 if max_evaluations is None else opt.schedule_for(_pilot_problem(problem), max_evaluations)
    return opt.run(problem, iterations, max_evaluations=max_evaluations, time_limit=time_limit,
                   initial_points=initial_points)
