"""The planners from Python: plan() gives mcoa_plan's run for the same arguments and seed (an
iteration budget and a first path that races no planners: deterministic), OMPL's planners and
the portfolio on a grid, the evaluation budget, bad input, Ctrl-C. About 2 s."""
import json
import os
import signal
import threading

import numpy as np
import pytest

import ompl_mcoa as om
from conftest import SOURCE_DIR, message, program, run


# Runs mcoa_plan repeats exactly (8 of 8 on the loaded 2-core VM). Not every configuration does,
# even under an iteration budget: warm_start=auto races OMPL planners for the first path, and on
# the grids a search that does not end within the first stages meets time-shared ones (COA on
# grid20, seed 4, or MCOA on grid40: their paths or evaluations vary between runs of mcoa_plan).
@pytest.mark.parametrize("scenario,spec,seed", [("grid20", "MCOA/warm_start=line", 3), ("uav", "MCOA/warm_start=off", 5),
                                                ("uav", "COA/warm_start=off", 4)])
def test_plan_is_mcoa_plan(scenario, spec, seed):
    out, _ = run(program("MCOA_PLAN_EXE"), "--scenario", scenario, "--planner", spec, "--iterations", 20, "--seed",
                 seed, "--json")
    theirs = json.loads(out)
    r = om.plan(scenario, spec, iterations=20, seed=seed)
    assert np.array_equal(r.path, np.array(theirs["waypoints"]))
    assert (r.cost, r.length, r.evaluations, r.iterations) == (theirs["cost"], theirs["length"],
                                                                 theirs["evaluations"], theirs["iterations"])
    assert (r.solved, r.exact, r.planner, r.seed) == (theirs["solved"], theirs["exact"], theirs["planner"], seed)
    assert r.quality["correct"] and r.quality["cost"] == r.cost and r.properties["optimizer_seed"] == seed
    assert r.properties["evaluations"] == r.evaluations and r.stop_reason == r.properties["stop_reason"]
    if scenario == "uav":
        assert r.terms["cost"] == pytest.approx(r.cost, rel=1e-12) and r.path.shape[1] == 3
        assert om.UavValidity(om.World.paper()).path_valid(r.path)
    score = om.Scenario(scenario).score_path(r.path)  # as the run was scored
    assert score["cost"] == r.cost and score["correct"] and score["length"] == r.length
    if scenario == "uav":
        assert score["terms"] == r.terms and score["within_limits"] and score["path_terms"] == {}
    else:
        assert r.optimum == theirs["optimum"] and r.ratio == theirs["ratio"] and r.terms is None
        assert om.GridValidity(om.Scenario(scenario).grid_map).path_valid(r.path)


def test_ompl_planners_and_the_portfolio():
    sc = om.Scenario("grid20")
    v = om.GridValidity(sc.grid_map)
    names = [p["name"] for p in om.planners()]
    assert names[0] == "MCOA" and {"MCOA+InformedRRTstar+SerialPRMstar", "RRTstar", "RRTConnect"} <= set(names)
    for spec, seconds in (("RRTConnect/range=2", 1.0), ("MCOA+InformedRRTstar+SerialPRMstar", 0.3)):
        r = om.plan(sc, spec, time_limit=seconds, seed=4)
        assert r.solved and r.exact and v.path_valid(r.path) and r.quality["correct"], spec
        assert r.time <= seconds + 0.5 and r.length >= sc.optimum - 1e-9
        assert r.properties["solved"] is True and r.properties["time"] == pytest.approx(r.time, abs=1e-6)
    assert sc.planner_params("RRTstar/range=3")["range"]["value"] == "3"


def test_an_evaluation_budget_is_never_exceeded():
    r = om.plan("grid20", "MCOA/warm_start=line", max_evaluations=1500, time_limit=5)
    assert r.solved and r.evaluations <= 1500 and "evaluation" in r.stop_reason


def test_bad_input_raises_value_error_with_mcoa_plan_message():
    exe = program("MCOA_PLAN_EXE")
    for args, kwargs in ((["--planner", "MCOA/population_size=0"], {"planner": "MCOA/population_size=0"}),
                         (["--planner", "NOPE"], {"planner": "NOPE"}), (["--scenario", "nope"], {"scenario": "nope"}),
                         (["--planner", "RRTstar/range=-1"], {"planner": "RRTstar/range=-1"})):
        _, err = run(exe, *args, expect=2)
        with pytest.raises(ValueError) as e:
            om.plan(**kwargs)
        assert str(e.value) == message(err, "mcoa_plan"), args
    with pytest.raises(ValueError, match=r"time_limit: 0.0 is outside \(0, 86400\]"):
        om.plan("grid20", time_limit=0)
    with pytest.raises(ValueError, match=r"population: 1 is outside \[2, 100000\]"):
        om.plan("grid20", population=1)
    with pytest.raises(ValueError, match=r"seed: 0 is outside \[1, 4294967295\]"):
        om.plan("grid20", seed=0)
    # A budget or warm start only the metaheuristics have, given to one of OMPL's planners, is
    # refused rather than ignored; the names are plan()'s own.
    for kwargs in ({"iterations": 5}, {"max_evaluations": 100}, {"warm_start": "line"}):
        name = next(iter(kwargs))
        with pytest.raises(ValueError, match=f"^{name} applies to the metaheuristics only; RRTstar is an OMPL "
                                             r"planner \(its budget is time_limit\)$"):
            om.plan("grid20", "RRTstar", **kwargs)
    with pytest.raises(ValueError, match="^warm_start: 'maybe' is not one of off, line, auto, planner$"):
        om.plan("grid20", "MCOA", warm_start="maybe")


def test_ctrl_c_stops_the_planner_with_its_best_path():
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(om.Interrupted) as e:
        om.plan("grid40", "MCOA", time_limit=60)
    timer.join()
    r = e.value.result
    assert r.interrupted and r.stop_reason == "interrupted" and r.solved and 0.25 < r.time < 3
    assert om.GridValidity(om.Scenario("grid40").grid_map).path_valid(r.path)


def test_score_path_reports_a_broken_hard_limit_and_refuses_bad_paths():
    sc = om.Scenario(str(SOURCE_DIR / "data/worlds/uav-limits-hard.yaml"))
    w = sc.world
    start = np.array(w.start) + [0, 0, w.height(*w.start[:2])]
    goal = np.array(w.goal) + [0, 0, w.height(*w.goal[:2])]
    side = (start + goal) / 2 + [300, -300, 0]  # a sharp corner: far tighter than the turning radius
    side[2] = w.height(side[0], side[1]) + 0.5 * (w.altitude_min + w.altitude_max)
    straight, bent = sc.score_path(np.array([start, goal])), sc.score_path(np.array([start, side, goal]))
    assert set(bent["path_terms"]) == {"curvature", "climb"} and bent["path_terms"]["curvature"] > 0
    assert not bent["within_limits"] and bent["cost"] > 1e9  # a hard limit broken: not a solution
    assert straight["terms"]["cost"] == pytest.approx(straight["base_cost"], rel=1e-12)  # J1..J4 of the base
    assert straight["length"] == pytest.approx(np.linalg.norm(goal - start), rel=1e-12)
    with pytest.raises(ValueError, match="at least 2 states, got 1"):
        sc.score_path(np.array([start]))
    with pytest.raises(ValueError, match=r"points: expected shape \(n, 3\)"):
        sc.score_path(np.zeros((4, 2)))
    # A point outside the world, or not a number, is no state of it (a far one made the
    # re-check's walk endless).
    grid = om.Scenario("grid20")
    with pytest.raises(ValueError, match=r"^points: row 1, coordinate 0 = -1000000000.0 is outside the world's "
                                         r"bounds \[0.0, 20.0\]$"):
        grid.score_path([[0.5, 19.5], [-1e9, 5]])
    with pytest.raises(ValueError, match=r"^points: row 0, coordinate 1 = nan is not a finite number$"):
        grid.score_path([[0.5, float("nan")], [3, 5]])
    with pytest.raises(ValueError, match=r"coordinate 2 = 1e\+300 is outside the world's bounds"):
        sc.score_path(np.array([start, goal + [0, 0, 1e300]]))



def test_a_scenarios_objective_is_mcoa_plans_and_its_turning_radius_is_met_by_rounding():
    # The objective mcoa_plan --objective adds, on grid20 (deterministic: a line start, one
    # schedule); the rounding (fillet) is what meets the radius there.
    spec, exe = "curvature/radius=1/hard", program("MCOA_PLAN_EXE")
    out, _ = run(exe, "--scenario", "grid20", "--objective", spec, "--planner", "MCOA/warm_start=line",
                 "--iterations", 30, "--seed", 2, "--json")
    theirs = json.loads(out)
    sc = om.Scenario("grid20", objective=spec)
    r = om.plan(sc, "MCOA/warm_start=line", iterations=30, seed=2)
    assert np.array_equal(r.path, np.array(theirs["waypoints"])) and r.cost == theirs["cost"]
    assert theirs["within_limits"] and r.quality["within_limits"] and len(r.path) > 10
    assert not om.plan(sc, "MCOA/warm_start=line/fillet=0", iterations=30, seed=2).quality["within_limits"]
    assert sc.score_path(r.path)["within_limits"] and om.Scenario("grid20").score_path(r.path)["path_terms"] == {}
    _, err = run(exe, "--scenario", "grid20", "--objective", "curvature/radius=-1/hard", expect=2)
    with pytest.raises(ValueError) as e:
        om.Scenario("grid20", objective="curvature/radius=-1/hard")
    assert str(e.value) == message(err, "mcoa_plan")


def test_path_neighbourhood_counts_every_try(monkeypatch, capsys, tmp_path):
    """benchmark/analysis/path_neighbourhood.py (RESULTS.md's reading of a stuck run) on a
    straight path: each row's four counts add up to the tries."""
    sc = om.Scenario("grid20")
    r = om.plan(sc, "MCOA/warm_start=line", iterations=5, seed=2)
    paths = tmp_path / "run.paths.jsonl"
    paths.write_text(json.dumps({"run": 0, "raw": r.path.tolist()}) + "\n")
    script = SOURCE_DIR / "benchmark" / "analysis" / "path_neighbourhood.py"
    monkeypatch.setattr("sys.argv", [str(script), "grid20", str(paths), "--tries", "7", "--sigmas", "0.5,3"])
    import runpy
    runpy.run_path(str(script), run_name="__main__")
    rows = [line.split("|")[3:7] for line in capsys.readouterr().out.splitlines() if line.startswith("| one") or
            line.startswith("| a new")]
    assert len(rows) == 4 and all(sum(int(c) for c in row) == 7 for row in rows)
