"""benchmark_db: a database that mcoa_benchmark and ompl_benchmark_statistics built, read into
plain rows that agree with the benchmark's own per-run records. About 1.5 s (mostly the
statistics tool)."""
import json
import shutil

import pytest

from ompl_mcoa import benchmark_db
from conftest import program, run


@pytest.fixture(scope="module")
def database(tmp_path_factory):
    if not shutil.which("ompl_benchmark_statistics"):
        pytest.skip("ompl_benchmark_statistics (package ompl-demos) is not installed")
    out = tmp_path_factory.mktemp("bench")
    run(program("MCOA_BENCHMARK_EXE"), "--scenario", "grid20", "--planners", "MCOA/warm_start=line,RRTConnect",
        "--runs", 2, "--time", 0.2, "--budget", "paper", "--iterations", 10, "--population", 10, "--seed", 5,
        "--out", out, "--no-plot", "-q")
    return out / "grid20-paper.db", out / "grid20-paper.paths.jsonl"


def test_runs_are_the_benchmarks_runs(database):
    db, paths = database
    records = [json.loads(line) for line in paths.read_text().splitlines()]
    rows = benchmark_db.read_runs(str(db))
    assert [(r["planner"], r["run_index"], r["seed"]) for r in rows] == [
        ("MCOA(warm_start=line)", 0, 5), ("MCOA(warm_start=line)", 1, 6), ("RRTConnect", 0, 5), ("RRTConnect", 1, 6)]
    for r, rec in zip(rows, records):
        assert (r["planner"], r["run_index"]) == (rec["planner"], rec["run"])
        assert r["raw_cost"] == pytest.approx(rec["raw_cost"], rel=1e-9) and r["experiment"] == "grid20-paper"
    mcoa = rows[0]
    assert mcoa["evaluations"] > 0 and mcoa["iterations"] >= 10 and mcoa["stop_reason"]


def test_the_whole_database(database):
    d = benchmark_db.read_benchmark(str(database[0]))
    assert [p["name"] for p in d["planners"]] == ["MCOA(warm_start=line)", "RRTConnect"]
    assert d["experiments"][0]["scenario"] == "grid20" and d["experiments"][0]["base_seed"] == 5
    assert len(d["runs"]) == 4 and {p["runid"] for p in d["progress"]} <= {r["id"] for r in d["runs"]}


def test_bad_files(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such benchmark database"):
        benchmark_db.read_runs(str(tmp_path / "missing.db"))
    text = tmp_path / "text.db"
    text.write_text("not sqlite")
    with pytest.raises(ValueError, match="not a benchmark database"):
        benchmark_db.read_benchmark(str(text))
