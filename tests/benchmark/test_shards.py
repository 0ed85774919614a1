#!/usr/bin/python3
"""Benchmark pipeline checks (run by ctest):

    test_shards.py MCOA_BENCHMARK PAPER_UAV WORKDIR

1. mcoa_benchmark: metaheuristic planners under an iteration budget, once in one process and
   once as two --run-range shards merged by benchmark/analysis/merge_logs.py; the two databases built by
   ompl_benchmark_statistics hold the same runs (tests/benchmark/compare_db.py, clock and
   machine fields ignored). A different base seed gives different runs (so the comparison can
   fail). The log's first line names the OMPL version; ompl_log reads and writes it back byte
   for byte; the per-run quality properties are present and sane.
2. paper_uav: two shards concatenated equal the single-process CSV (time columns ignored).
3. Error paths: an unknown planner, a bad run range, a bad budget exit non-zero with a message."""
import csv
import os
import shutil
import sqlite3
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, os.path.join(root, "benchmark", "analysis"))
import ompl_log  # noqa: E402
from compare_db import VOLATILE_PROPERTIES  # noqa: E402  (this script's folder)

PY = "/usr/bin/python3"
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def run(cmd, quiet=False, **kw):
    res = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if res.returncode != 0 and not quiet:
        print(res.stdout[-2000:], res.stderr[-2000:])
    return res


def main():
    bench, paper, work = sys.argv[1], sys.argv[2], sys.argv[3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    have_stats = shutil.which("ompl_benchmark_statistics") is not None
    common = ["--scenario", "grid20", "--planners", "MCOA,COA/opposition=x", "--runs", "3", "--time", "10",
              "--budget", "paper", "--iterations", "15", "--population", "12", "--name", "t", "-q", "--no-plot"]

    # --- error paths
    r = run([bench] + common[:3] + ["NoSuchPlanner"] + ["--out", work])
    check(r.returncode != 0 and "unknown planner" in r.stderr, "unknown planner is refused with a message")
    r = run([bench, "--scenario", "grid20", "--planners", "MCOA", "--runs", "3", "--run-range", "2:5"])
    check(r.returncode != 0 and "--run-range" in r.stderr, "a run range beyond --runs is refused")
    r = run([bench, "--scenario", "grid20", "--planners", "MCOA", "--budget", "fast"])
    check(r.returncode != 0 and "--budget" in r.stderr, "an unknown budget is refused")
    r = run([bench] + common + ["--out", work])
    check(r.returncode != 0 and "opposition" in r.stderr, "a bad planner parameter is refused with its name")
    common[3] = "MCOA,COA"

    # --- single process vs two shards
    single, shards, other = (os.path.join(work, d) for d in ("single", "shards", "seed2"))
    r = run([bench] + common + ["--out", single])
    check(r.returncode == 0, "single-process run")
    for rr in ("0:2", "2:3"):
        r = run([bench] + common + ["--run-range", rr, "--out", shards])
        check(r.returncode == 0, f"shard {rr}")
    r = run([bench] + common + ["--seed", "2", "--out", other, "--no-db"])
    check(r.returncode == 0, "run with base seed 2")
    merged = os.path.join(shards, "t.log")
    r = run([PY, os.path.join(root, "benchmark", "analysis", "merge_logs.py"), "-o", merged,
             os.path.join(shards, "t.runs0-2.log"), os.path.join(shards, "t.runs2-3.log")] +
            (["--db"] if have_stats else []))
    check(r.returncode == 0, "merge_logs.py")

    log = ompl_log.read(os.path.join(single, "t.log"))
    expected = "OMPL version " + os.environ.get("OMPL_MCOA_OMPL_VERSION", "(OMPL_MCOA_OMPL_VERSION not set)")
    check(log.version_line == expected, f"version line written: '{log.version_line}', expected '{expected}'")
    ompl_log.write(log, os.path.join(work, "roundtrip.log"))
    check(open(os.path.join(work, "roundtrip.log")).read() == open(os.path.join(single, "t.log")).read(),
          "ompl_log round trip is byte for byte")
    mlog = ompl_log.read(merged)
    check(mlog.run_count == "3" and mlog.param("run_range") == "0:3", "merged log: 3 runs, run range 0:3")
    check([int(r["run index INTEGER"]) for r in mlog.planners[0].runs] == [0, 1, 2], "merged runs in run order")
    p = log.planners[0]
    ok = all(ompl_log.value(r, "raw cost REAL") > 0 for r in p.runs)
    check(ok, "raw cost present in every run")
    check(all(ompl_log.value(r, "raw optimum ratio REAL") >= 1.0 - 1e-9 for r in p.runs),
          "grid: raw length / exact optimum >= 1")
    check(all(ompl_log.value(r, "simplified length REAL") <= ompl_log.value(r, "raw length REAL") + 1e-9
              for r in p.runs), "simplified length <= raw length")
    check(all(r["raw correct BOOLEAN"] == "1" for r in p.runs), "every raw path passes the fine re-check")
    check(all(int(r["seed INTEGER"]) == 1 + int(r["run index INTEGER"]) for r in p.runs), "seed = base + run")
    check(all(int(r["evaluations INTEGER"]) > 0 for r in p.runs), "evaluations recorded")
    s2 = ompl_log.read(os.path.join(other, "t.log"))
    check([r["raw cost REAL"] for r in s2.planners[0].runs] != [r["raw cost REAL"] for r in p.runs],
          "base seed 2 gives other runs")
    # Same runs in the single log and the merged log (volatile fields aside) ...
    volatile = VOLATILE_PROPERTIES
    same = all(
        [{k: v for k, v in r.items() if k not in volatile} for r in a.runs] ==
        [{k: v for k, v in r.items() if k not in volatile} for r in b.runs]
        for a, b in zip(log.planners, mlog.planners))
    check(same, "merged shard log has the single-process runs")
    # ... and in the databases.
    if have_stats:
        r = run([PY, os.path.join(here, "compare_db.py"), os.path.join(single, "t.db"), os.path.join(shards, "t.db")])
        check(r.returncode == 0, "merged database equals the single-process database (compare_db.py)")
        con = sqlite3.connect(os.path.join(single, "t.db"))
        tables = {t[0] for t in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        check({"experiments", "plannerConfigs", "runs", "progress"} <= tables, "Planner Arena tables present")
        run([PY, os.path.join(root, "benchmark", "analysis", "merge_logs.py"), "-o", os.path.join(other, "m.log"),
             os.path.join(other, "t.log"), "--db"])
        r = run([PY, os.path.join(here, "compare_db.py"), os.path.join(single, "t.db"), os.path.join(other, "m.db")],
                quiet=True)
        check(r.returncode != 0, "compare_db.py sees the difference of another seed")
    else:
        print("note: ompl_benchmark_statistics not on PATH (Debian ompl-demos): database checks skipped")

    # --- paper_uav shards
    base = [paper, "--algorithms", "MCOA,GWO", "--runs", "3", "--iterations", "10", "--population", "10"]
    r = run(base + ["--out", os.path.join(work, "pu.csv")])
    check(r.returncode == 0, "paper_uav single")
    for rr in ("0:1", "1:3"):
        run(base + ["--run-range", rr, "--out", os.path.join(work, f"pu{rr[0]}.csv")])

    def rows(files):
        out = []
        for f in files:
            with open(f) as fh:
                out += [{k: v for k, v in row.items() if k not in ("time_s", "cpu_s")} for row in csv.DictReader(fh)]
        return sorted(out, key=lambda r: (r["algorithm"], int(r["run"])))
    check(rows([os.path.join(work, "pu.csv")]) == rows([os.path.join(work, "pu0.csv"), os.path.join(work, "pu1.csv")]),
          "paper_uav shards equal the single run")
    r = run([paper, "--algorithms", "MCOA/nosuch=1", "--runs", "1"])
    check(r.returncode != 0 and "nosuch" in r.stderr, "paper_uav refuses an unknown parameter")

    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)


if __name__ == "__main__":
    main()
