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
from conftest import message, program, run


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


def test_ctrl_c_stops_the_planner_with_its_best_path():
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(om.Interrupted) as e:
        om.plan("grid40", "MCOA", time_limit=60)
    timer.join()
    r = e.value.result
    assert r.interrupted and r.stop_reason == "interrupted" and r.solved and 0.25 < r.time < 3
    assert om.GridValidity(om.Scenario("grid40").grid_map).path_valid(r.path)
