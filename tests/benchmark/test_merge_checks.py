#!/usr/bin/python3
"""merge_logs.py by hand cannot lose runs silently, and the cluster scripts refuse bad input
(run by ctest; no Slurm needed):

    test_merge_checks.py MCOA_BENCHMARK WORKDIR

From three shards of one tiny experiment (2 planners, runs 0:2, 2:3 of 3; iteration budget) and
one of another seed:
- a merge with a shard missing is refused (exit 1, nothing written), naming each planner's
  missing runs; with --partial it is written and records partial = 1 and missing_runs, in the
  log and in the database's experiments table; a complete merge records neither;
- refused even with --partial: a run in two logs, a run whose seed is not base_seed + run
  index, a run outside its log's run range, logs of different experiments;
- an unreadable (truncated) log is refused, named; --partial merges the rest and says so;
- submit.sh and study.py refuse: --resume of a folder without a study, --resume with the
  study's options, an option submit.sh sets itself after "--", --chunk 0.
About 3 s."""
import os
import shutil
import sqlite3
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, os.path.join(root, "benchmark", "analysis"))
import ompl_log  # noqa: E402

PY = "/usr/bin/python3"
MERGE = os.path.join(root, "benchmark", "analysis", "merge_logs.py")
SUBMIT = os.path.join(root, "benchmark", "cluster", "submit.sh")
STUDY = os.path.join(root, "benchmark", "cluster", "study.py")
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)
    return cond


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)


def merge(work, out, logs, *extra):
    target = os.path.join(work, out)
    return run([PY, MERGE, "-o", target] + logs + list(extra)), target


def edited(src, dst, edit):
    log = ompl_log.read(src)
    edit(log)
    ompl_log.write(log, dst)
    return dst


def refusals(work, s02, s23, other):
    r, out = merge(work, "dup.log", [s02, s02, s23], "--partial")
    check(r.returncode == 1 and f"planner MCOA: run 0 is also in {s02}" in r.stderr and not os.path.exists(out),
          f"a run in two logs is refused, also with --partial: {r.stderr.strip()}")

    def bad_seed(log):
        log.planners[1].runs[1]["seed INTEGER"] = "99"
    r, _ = merge(work, "seed.log", [edited(s02, os.path.join(work, "seed.runs0-2.log"), bad_seed), s23], "--partial")
    check(r.returncode == 1 and "planner COA: run 1 has seed 99, expected 2" in r.stderr,
          f"a wrong seed is refused: {r.stderr.strip()}")

    def bad_range(log):
        log.set_param("run_range", "0:1")
    r, _ = merge(work, "range.log", [edited(s02, os.path.join(work, "range.runs0-2.log"), bad_range), s23])
    check(r.returncode == 1 and "run 1 is outside the log's run range 0:1" in r.stderr,
          f"a run outside its log's range is refused: {r.stderr.strip()}")
    r, _ = merge(work, "mixed.log", [s02, other], "--partial")
    check(r.returncode == 1 and "experiment properties differ" in r.stderr and "base_seed" in r.stderr,
          f"logs of different experiments are refused: {r.stderr.strip()}")


def partial(work, s02, s23, have_db):
    r, out = merge(work, "gap.log", [s02])
    check(r.returncode == 1 and "planner MCOA: 1 of 3 runs missing: 2" in r.stderr and
          "planner COA: 1 of 3 runs missing: 2" in r.stderr and "--partial" in r.stderr and not os.path.exists(out),
          f"a merge with a shard missing is refused, naming the runs: {r.stderr.strip()}")
    r, out = merge(work, "gap.log", [s02], "--partial", *(["--db"] if have_db else []))
    log = ompl_log.read(out) if r.returncode == 0 else None
    check(log is not None and log.param("partial") == "1" and log.param("missing_runs") == "MCOA: 2; COA: 2"
          and [len(p.runs) for p in log.planners] == [2, 2], "--partial writes the runs there and records it")
    if have_db and log is not None:
        row = sqlite3.connect(out[:-4] + ".db").execute("SELECT partial, missing_runs FROM experiments").fetchall()
        check(row == [(1, "MCOA: 2; COA: 2")], f"the database records partial and missing_runs: {row}")
    r, out = merge(work, "full.log", [s02, s23])
    log = ompl_log.read(out) if r.returncode == 0 else None
    check(log is not None and log.param("partial") is None and log.run_count == "3", "a complete merge: no partial")

    cut = os.path.join(work, "cut.runs0-2.log")
    with open(s02) as f, open(cut, "w") as g:
        g.write(f.read()[:2500])
    r, out = merge(work, "cut.log", [cut, s23])
    check(r.returncode == 1 and f"{cut}: unreadable" in r.stderr, f"an unreadable log is refused: {r.stderr.strip()}")
    r, out = merge(work, "cut.log", [cut, s23], "--partial")
    log = ompl_log.read(out) if r.returncode == 0 else None
    check(log is not None and "unreadable logs: cut.runs0-2.log" in log.param("missing_runs", ""),
          "--partial merges the readable logs and names the unreadable one")


def scripts(work, bench):
    r = run([SUBMIT, "--resume", work])
    check(r.returncode == 2 and "no study there" in r.stderr, f"--resume of a folder without a study: {r.stderr}")
    r = run([SUBMIT, "--resume", work, "--runs", "3"])
    check(r.returncode == 2 and "--resume DIR takes only" in r.stderr, f"--resume with --runs: {r.stderr}")
    r = run([SUBMIT, "--bench", bench, "--out", work, "--name", "x", "--runs", "3", "--", "--scenario", "grid20",
             "--runs", "5"])
    check(r.returncode == 2 and "'--runs' after '--'" in r.stderr, f"--runs after '--' is refused: {r.stderr}")
    r = run([SUBMIT, "--bench", bench, "--out", work, "--name", "x", "--chunk", "0", "--", "--scenario", "grid20"])
    check(r.returncode == 2 and "--chunk '0'" in r.stderr, f"--chunk 0 is refused: {r.stderr}")
    r = run([PY, STUDY, "status", os.path.join(work, "none.plan.json")])
    check(r.returncode == 2 and "cannot read the plan" in r.stderr, f"study.py status of no plan: {r.stderr}")


def main():
    bench, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    have_db = shutil.which("ompl_benchmark_statistics") is not None
    common = ["--scenario", "grid20", "--planners", "MCOA,COA", "--runs", "3", "--time", "10", "--budget", "paper",
              "--iterations", "15", "--population", "12", "--name", "t", "-q", "--no-db", "--out", work]
    for rr, seed in (("0:2", "1"), ("2:3", "1"), ("0:3", "2")):
        out = os.path.join(work, f"seed{seed}")
        r = run([bench] + common[:-1] + [out, "--run-range", rr, "--seed", seed])
        check(r.returncode == 0, f"shard {rr} seed {seed}: {r.stderr.strip()}")
    s02, s23 = (os.path.join(work, "seed1", f"t.runs{x}.log") for x in ("0-2", "2-3"))
    other = os.path.join(work, "seed2", "t.runs0-3.log")
    partial(work, s02, s23, have_db)
    refusals(work, s02, s23, other)
    scripts(work, bench)
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)


if __name__ == "__main__":
    main()
