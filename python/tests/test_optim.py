"""The optimizers from Python: the same runs as the C++ program paper_uav for the same seeds, a
batch objective and a point objective give the same run, bad input raises ValueError with the C++
message, budgets, resume, Ctrl-C. About 1.5 s."""
import csv
import io
import os
import signal
import threading
import warnings

import numpy as np
import pytest

import ompl_mcoa as om
from conftest import message, program, run


def sphere_batch(X):
    return np.einsum("ij,ij->i", X - 0.3, X - 0.3)


def sphere_point(x):
    return float(sphere_batch(x[np.newaxis])[0])  # the same arithmetic, one row


BOUNDS = [(-5.0, 5.0)] * 6


def test_paper_cost_runs_match_paper_uav():
    """paper_uav --budget evals=N: the same schedule T, iterations, evaluations, best value and
    J1..J4 (to the CSV's 10 digits) and the same decoded best paths, seed by seed."""
    specs, runs, budget = ["MCOA/opposition=init", "GWO"], 2, 3000
    out, _ = run(program("PAPER_UAV_EXE"), "--algorithms", ",".join(specs), "--runs", runs, "--seed", 7, "--budget",
                 f"evals={budget}", "--iterations", 200, "--paths", "/dev/stdout")
    table = out[:out.index("algorithm,budget,run,uav")]
    rows = list(csv.DictReader(io.StringIO(table)))
    paths = list(csv.DictReader(io.StringIO(out[out.index("algorithm,budget,run,uav"):])))
    problem = om.PaperCost()
    assert problem.dimension == 120 and problem.has_batch == (problem.kernel != "scalar")
    for row in rows:
        opt = om.Optimizer(row["algorithm"], population_size=50, seed=int(row["seed"]), threads=1)
        T = opt.schedule_for(problem, budget, paper_iterations=200)
        assert T == int(row["schedule_T"])
        r = opt.run(problem, T, max_evaluations=budget)
        assert (r.iterations, r.evaluations, r.stop_reason) == (int(row["iterations"]), int(row["evaluations"]),
                                                                row["stop"])
        assert r.fun == pytest.approx(float(row["total"]), rel=1e-9)
        terms = problem.evaluate(r.x)
        for j in ("J1", "J2", "J3", "J4"):
            assert terms[j] == pytest.approx(float(row[j]), rel=1e-9, abs=1e-9)
        assert terms["cost"] == problem(r.x) == r.fun
        mine = problem.decode(r.x)
        theirs = [p for p in paths if p["algorithm"] == row["algorithm"] and p["run"] == row["run"]]
        assert len(theirs) == mine.shape[0] * mine.shape[1]
        for p in theirs:
            got = mine[int(p["uav"]) - 1, int(p["point"])]
            assert got == pytest.approx([float(p[c]) for c in ("x", "y", "z_rel", "z_abs")], rel=1e-9, abs=1e-9)


@pytest.mark.parametrize("spec", ["MCOA", "GWO", "DE", "CMAES"])
def test_batch_and_point_objectives_give_the_same_run(spec):
    """Same seed, same budget (cut mid-population by max_evaluations): the same run, bit for bit,
    whether the objective takes one point or the whole population, on one thread or three."""
    runs = []
    for batch, fun, threads in ((False, sphere_point, 1), (True, sphere_batch, 1), (False, sphere_point, 3),
                                (True, sphere_batch, 3)):
        runs.append(om.minimize(fun, BOUNDS, batch=batch, algorithm=spec, iterations=20, max_evaluations=437,
                                seed=11, threads=threads))
    for r in runs[1:]:
        assert np.array_equal(r.x, runs[0].x) and r.fun == runs[0].fun
        assert r.evaluations == runs[0].evaluations == 437
        assert np.array_equal(r.history, runs[0].history)


def test_a_python_objective_of_cxx_values_runs_as_the_cxx_problem():
    """The values a Python objective returns are the ones the optimizer ranks: wrapping the C++
    Rastrigin in a Python batch objective gives the C++ problem's run."""
    cxx = om.test_problem("rastrigin", 8, -5.12, 5.12, shift=om.test_shift(8, 2.0))
    a = om.Optimizer("MCOA", seed=4).run(cxx, 60)
    b = om.minimize(lambda X: cxx(X), [(-5.12, 5.12)] * 8, batch=True, iterations=60, seed=4)
    assert np.array_equal(a.x, b.x) and a.fun == b.fun and a.evaluations == b.evaluations
    assert a.history.dtype.names == ("iteration", "evaluations", "best")
    assert np.all(np.diff(a.history["best"]) <= 0) and a.history["iteration"][-1] == 60


def test_every_algorithm_runs_by_name_with_typed_parameters():
    names = [a["name"] for a in om.algorithms()]
    assert names[0] == "MCOA" and {"COA", "GWO", "PSO", "CMAES", "SaDE", "xNES"} <= set(names)
    problem = om.test_problem("sphere", 4, -1.0, 1.0)
    for name in names:
        opt = om.Optimizer(name, seed=2)
        params = opt.params
        assert isinstance(params["population_size"], int) and isinstance(params["seed"], int)
        opt.set("population_size", max(opt.get("population_size"), 10))
        r = opt.run(problem, 3)
        assert r.evaluations > 0 and r.fun == problem(r.x), name
    opt = om.Optimizer("MCOA/opposition=off", centroid=False)
    assert opt.params["opposition"] == "off" and opt.params["centroid"] is False
    assert opt.param_info["population_size"]["range"] == "1:1:1000000"


def test_bad_input_raises_value_error_with_the_cxx_message():
    exe = program("PAPER_UAV_EXE")
    for spec in ("MCOA/opposition=maybe", "NOPE", "MCOA//"):
        _, err = run(exe, "--algorithms", spec, "--runs", 1, expect=2)
        with pytest.raises(ValueError) as e:
            om.Optimizer(spec)
        assert str(e.value) == message(err, "paper_uav")
    with pytest.raises(ValueError) as e:
        om.Optimizer("MCOA", population_size=-5)
    assert str(e.value) == "MCOA: parameter 'population_size': -5 is outside [1, 1000000]"
    with pytest.raises(ValueError, match="lower bound 2 > upper bound 1|lower.*upper"):
        om.FunctionProblem(sphere_point, [0.0, 2.0], [1.0, 1.0])
    with pytest.raises(ValueError, match=r"iterations: -1 is outside \[0, "):
        om.minimize(sphere_point, BOUNDS, iterations=-1)
    with pytest.raises(ValueError, match=r"time_limit: 0.0 is outside \(0, 86400\]"):
        om.minimize(sphere_point, BOUNDS, time_limit=0)
    with pytest.raises(ValueError, match=r"returned an array of shape \(30, 1\) for 30 points; expected shape \(30,\)"):
        om.minimize(lambda X: X[:, :1], BOUNDS, batch=True, iterations=2)
    with pytest.raises(TypeError, match="returned str, not a real number"):
        om.minimize(lambda x: "1", BOUNDS, iterations=2)
    with pytest.raises(ValueError, match=r"x: expected 6 values, got 5"):
        om.FunctionProblem(sphere_point, [0] * 6, [1] * 6)(np.zeros(5))


def test_an_error_of_the_objective_stops_the_run_and_is_raised():
    calls = []

    def failing(x):
        calls.append(1)
        if len(calls) == 50:
            raise ZeroDivisionError("the objective's own error")
        return 0.0

    with pytest.raises(ZeroDivisionError, match="the objective's own error"):
        om.minimize(failing, BOUNDS, iterations=1000, threads=2)
    assert len(calls) <= 52


def test_budgets_and_resume():
    problem = om.test_problem("ackley", 5, -30.0, 30.0)
    opt = om.Optimizer("MCOA", seed=9)
    a = opt.run(problem, 1000, max_evaluations=500)
    assert a.evaluations == 500 and a.stop_reason == "evaluations"
    b = opt.resume(1000, max_evaluations=300)
    assert b.evaluations == 800 and b.fun <= a.fun and b.history.shape[0] > a.history.shape[0]
    X, f = opt.population
    assert X.shape == (30, 5) and f.shape == (30,) and f.min() >= b.fun
    c = opt.run(problem, 10**9, time_limit=0.05)
    assert c.stop_reason == "time" and 0.04 < c.time < 1.0
    with pytest.raises(ValueError, match="resume"):
        om.Optimizer("GWO").resume(10)


def test_a_kept_view_is_reported_and_results_are_copies():
    kept = []
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        r = om.minimize(lambda x: kept.append(x) or float(x.sum()), BOUNDS, iterations=2)
    assert [str(e.message) for e in w if "keep a copy" in str(e.message)]
    assert not kept[0].flags.writeable
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a result that is a view of the argument is not kept
        om.minimize(lambda X: X[:, 0], BOUNDS, batch=True, iterations=2)
    r.x[0] = 99.0  # the result owns its memory
    assert r.x[0] == 99.0


def interrupt_soon(seconds):
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.parametrize("objective", ["cxx", "python"])
def test_ctrl_c_stops_the_run_with_its_best_point(objective):
    problem = om.test_problem("rastrigin", 10, -5.0, 5.0) if objective == "cxx" else om.FunctionProblem(
        sphere_batch, [-5.0] * 10, [5.0] * 10, batch=True)
    timer = interrupt_soon(0.15)
    with pytest.raises(om.Interrupted) as e:
        om.Optimizer("MCOA", seed=3).run(problem, 10**9)
    timer.join()
    r = e.value.result
    assert isinstance(e.value, KeyboardInterrupt) and r.stop_reason == "interrupted"
    assert r.evaluations > 100 and r.fun == problem(r.x) and 0.1 < r.time < 2.0
