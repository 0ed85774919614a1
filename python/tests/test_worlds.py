"""The worlds from Python: the paper's UAV cost on one vector or a batch, world files, the grid
maps' exact validity model and optimum; bad files raise ValueError with the programs' message.
About 1 s."""
import numpy as np
import pytest

import ompl_mcoa as om
from conftest import SOURCE_DIR, message, program, run


@pytest.fixture(scope="module")
def paper():
    return om.PaperCost()


def random_points(problem, n, seed):
    rng = np.random.default_rng(seed)
    return problem.lower_bounds + rng.random((n, problem.dimension)) * (problem.upper_bounds - problem.lower_bounds)


def test_paper_cost_on_one_vector_and_on_a_batch(paper):
    X = random_points(paper, 37, 1)
    batch = paper(X)
    assert batch.shape == (37,)
    assert [paper(x) for x in X] == pytest.approx(batch, rel=1e-12)
    terms = paper.evaluate(X)
    assert np.array_equal(terms["cost"], np.array([paper.evaluate(x)["cost"] for x in X]))
    w = paper.world.weights
    assert terms["cost"] == pytest.approx(w["length"] * terms["J1"] + w["threat"] * terms["J2"] +
                                          w["altitude"] * terms["J3"] + w["smoothness"] * terms["J4"], rel=1e-12)
    per_uav = paper.evaluate_uavs(X[0])
    assert per_uav["cost"].shape == (5,) and per_uav["cost"].sum() == pytest.approx(paper(X[0]), rel=1e-12)
    paths = paper.decode(X[0])
    assert paths.shape == (5, paper.waypoints + 2, 4)
    assert np.allclose(paths[:, 0, :3], np.array(paper.world.start)) and np.allclose(paths[:, -1, :3],
                                                                                     np.array(paper.world.goal))


def test_every_kernel_gives_the_same_cost_to_the_last_bits(paper):
    X = random_points(paper, 16, 2)
    best = paper(X)
    for kernel in om.PaperCost.kernels():
        c = om.PaperCost()
        c.kernel = kernel
        assert c.kernel == kernel and c(X) == pytest.approx(best, rel=1e-12)
    with pytest.raises(ValueError, match="unknown kernel 'sse'"):
        paper.kernel = "sse"


def test_the_world_file_is_the_paper_world(paper):
    world = om.load_world(str(SOURCE_DIR / "data/worlds/paper-uav.yaml"))
    paper_world = om.World.paper()
    assert np.array_equal(world.threats, paper_world.threats) and world.start == paper_world.start
    assert world.threats.shape == (10, 5) and world.threats[8, 2] == 50  # threat 9: radius 50 in the code
    X = random_points(paper, 8, 3)
    assert np.array_equal(om.PaperCost(world)(X), paper(X))
    assert om.PaperCost(uavs=1).dimension == 24
    heights = world.terrain_heights
    assert heights.shape == (1000, 1000) and not heights.flags.writeable
    assert world.nearest_height(np.array([1.0, 500.0]), 10.0) == pytest.approx(heights[[9, 9], [0, 499]])


def test_a_bad_world_file_raises_the_programs_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = (SOURCE_DIR / "data/worlds/paper-uav.yaml").read_text()
    bad.write_text(text.replace("radius: 30}", "radius: -3}", 1))
    _, err = run(program("MCOA_PLAN_EXE"), "--scenario", bad, "--time", "0.1", expect=2)
    for load in (om.load_world, om.Scenario):
        with pytest.raises(ValueError) as e:
            load(str(bad))
        assert str(e.value) == message(err, "mcoa_plan") and "threats[0].radius" in str(e.value)
    with pytest.raises(ValueError, match="uavs: 51 is outside"):
        om.PaperCost(uavs=51)


def test_uav_validity_is_the_planners_checker():
    world = om.World.paper()
    v = om.UavValidity(world)
    c = world.terrain_clearance
    x, y = 400.0, 300.0
    ground = world.height(x, y)
    assert v.point_valid((x, y, ground + c + 1e-9)) and not v.point_valid((x, y, ground + c - 1e-9))
    t = world.threats[0]  # inside a threat at an altitude it covers
    assert not v.point_valid((t[0], t[1], 0.5 * (t[3] + t[4])))
    top = world.height(x, y) + 400
    high = [(x, y, top), (x + 50, y + 20, top)]
    assert v.segment_valid(*high) and v.path_valid(np.array(high))
    assert not v.segment_valid(high[0], (x + 50, y + 20, world.height(x + 50, y + 20) + c - 1e-6))
    assert not v.path_valid(np.empty((0, 3)))
    with pytest.raises(ValueError, match="a: expected 3 values, got 2"):
        v.segment_valid((1.0, 2.0), high[1])
    with pytest.raises(ValueError, match=r"points: expected shape \(n, 3\)"):
        v.path_valid([[1.0, 2.0]])


def test_grid_validity_is_the_exact_model():
    g = om.GridMap(["..@", ".@.", "..."])
    v = om.GridValidity(g)
    assert g.width == 3 and g.blocked.tolist() == [[False, False, True], [False, True, False], [False] * 3]
    assert v.point_valid(0.5, 0.5) and not v.point_valid(1.5, 1.5)
    assert not v.point_valid(2.0, 1.0)  # pinch vertex: cells (2, 0) and (1, 1) are diagonal and blocked
    assert v.segment_valid([0.5, 2.5], [1.0, 2.0]) and not v.segment_valid([0.5, 0.5], [2.5, 2.5])
    assert v.segment_valid([0.0, 1.0], [1.0, 1.0])  # along a wall's outer edge
    assert v.point_valid(np.array([[0.5, 0.5], [1.5, 1.5]])).tolist() == [True, False]
    assert v.clearance(0.5, 0.5) == pytest.approx(0.5)


def test_grid_optimum_matches_the_scenario_and_mcoa_plan():
    sc = om.Scenario("grid20")
    g = sc.grid_map
    d = sc.describe()
    best = om.any_angle_shortest_path(g, d["start"], d["goal"])
    assert best["length"] == sc.optimum and not best["stopped"]
    assert om.GridValidity(g).path_valid(best["points"])
    assert best["points"][0].tolist() == d["start"] and best["points"][-1].tolist() == d["goal"]
    octile = om.octile_shortest_path(g, (0, 19), (19, 0))
    assert octile["length"] >= best["length"]
    read = om.read_map(str(SOURCE_DIR / "data/maps/mcoa-20x20.map"))
    assert read.rows() == g.rows() and read.free_count == g.free_count
    assert g.rows() == d["rows"]
    assert om.GridMap.from_array(g.blocked).rows() == g.rows()


def test_a_bad_map_raises_the_programs_message(tmp_path):
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 2\nwidth 3\nmap\n...\n.X.\n")
    _, err = run(program("MCOA_PLAN_EXE"), "--scenario", bad, "--time", "0.1", expect=2)
    with pytest.raises(ValueError) as e:
        om.Scenario(str(bad))
    assert str(e.value) == message(err, "mcoa_plan") and ":6:" in str(e.value)
    with pytest.raises(ValueError) as e:
        om.read_map(str(bad))
    assert str(e.value) == message(err, "mcoa_plan")
    with pytest.raises(ValueError, match="unknown scenario 'nope'"):
        om.Scenario("nope")
