#!/usr/bin/python3
"""A cluster study survives faults, on a real Slurm (run by ctest, label `slurm`):

    test_slurm_faults.py MCOA_BENCHMARK WORKDIR

On the private one-node cluster of slurm_cluster.py (this folder), benchmark/cluster/submit.sh
submits a study of 2 metaheuristics under an iteration budget (deterministic runs), 8 runs per
planner in chunks of 3: a 3-task array. Two faults are injected:
- task 1 is killed mid-run (`scancel ARRAY_1`, which sends SIGTERM): mcoa_benchmark leaves a
  valid log of the runs it finished (fewer than its 6) and exits 143;
- task 2 fails at start (its --bench is a wrapper that exits 1 the first time task 2 runs).
The merge job (afterany) then refuses to merge, naming the incomplete shard and the shard
without a log, and so does `study.py merge` run by hand. `submit.sh --resume` submits only the
runs missing (the killed task's rest, task 2's shard) and the merge; the merged log and
database then equal a single-process run of the same study run for run (compare_db.py, clock
and machine fields ignored), every run of every planner exactly once: no run lost or run twice.
About 30 s on the 2-core machine."""
import os
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import slurm_cluster as sc  # noqa: E402
from slurm_cluster import check, run  # noqa: E402
import ompl_log  # noqa: E402  (benchmark/analysis, on the path through slurm_cluster)

BENCH = os.path.abspath(sys.argv[1])
RUNS, CHUNK = 8, 3
ARGS = ["--scenario", "grid20", "--planners", "MCOA,COA", "--time", "10", "--budget", "paper", "--iterations", "100",
        "--population", "6", "--seed", "3"]
STUDY = os.path.join(sc.root, "benchmark", "cluster", "study.py")


def wrapper(tmp):
    """A --bench that fails at start the first time array task 2 runs, then is mcoa_benchmark."""
    path, mark = os.path.join(tmp, "bench-wrapper.sh"), os.path.join(tmp, "task2-failed-once")
    with open(path, "w") as f:
        f.write(f"""#!/bin/sh
if [ "${{SLURM_ARRAY_TASK_ID:-}}" = 2 ] && [ ! -e '{mark}' ]; then
  : > '{mark}'
  echo "test_slurm_faults.py: task 2 fails at start (injected)" >&2
  exit 1
fi
exec '{BENCH}' "$@"
""")
    os.chmod(path, 0o755)
    return path


def task_state(states, task):
    return next((v for k, v in states.items() if k.endswith(f"_{task}")), None)


def kill_mid_run(array, env, delay):
    """Waits for task 1 to run, lets it work `delay` seconds, then scancels it."""
    def running():
        return task_state(sc.job_states(array, env), 1) == "RUNNING"
    if not check(sc.wait_for("task 1 to run", running, 60) is not None, "task 1 runs"):
        return
    time.sleep(delay)
    r = run(["scancel", f"{array}_1"], env, timeout=10)
    check(r.returncode == 0, f"scancel {array}_1 after {delay:.1f} s of work")


def run_counts(path):
    return [len(p.runs) for p in ompl_log.read(path).planners]


def experiments(tmp, env):
    single = os.path.join(tmp, "single")
    t0 = time.monotonic()
    r = run([BENCH] + ARGS + ["--runs", str(RUNS), "--name", "t", "--out", single, "-q", "--no-plot"], env, 120)
    took = time.monotonic() - t0
    check(r.returncode == 0, f"single-process run ({took:.1f} s)")
    # Half of a task's share of the work: the killed task is then mid-run, past its start-up.
    delay = max(0.6, 0.5 * took * CHUNK / RUNS)

    out = os.path.join(tmp, "study")
    array, merge = sc.submit(["--bench", wrapper(tmp), "--out", out, "--name", "t", "--runs", str(RUNS), "--chunk",
                              str(CHUNK), "--sbatch", f"--partition={sc.PARTITION}", "--"] + ARGS, env, "study",
                             tasks=3, cwd=tmp)
    if not merge:
        return
    kill_mid_run(array, env, delay)
    s = sc.wait_final(merge, env, 120)
    a = sc.job_states(array, env)
    check([task_state(a, i) for i in range(3)] == ["COMPLETED", "CANCELLED", "FAILED"],
          f"task 0 completed, task 1 cancelled, task 2 failed: {a}")

    # The killed task: a valid log of the runs it finished, not all of them.
    killed = os.path.join(out, "t.runs3-6.log")
    held = 0
    if check(os.path.exists(killed), "the killed task left its log"):
        counts = run_counts(killed)
        held = sum(counts)
        check(0 < held < 2 * CHUNK, f"the killed task's log holds some of its runs: {counts} of {CHUNK} each")
    outs = [f for f in os.listdir(out) if f.startswith(f"slurm-mcoa-bench-{array}_1")]
    text = open(os.path.join(out, outs[0])).read() if outs else ""
    check("interrupted (SIGTERM)" in text, "the killed task said it was interrupted by SIGTERM: " + text[-300:])

    # The merge refuses, naming what is missing; by hand too.
    check(s.get(merge) == "FAILED", f"the merge job refused (failed): {s}")
    mtext = open(os.path.join(out, f"slurm-mcoa-merge-{merge}.out")).read()
    named = ("merge refused" in mtext and "shard 1 (runs 3:6, t.runs3-6.log): incomplete" in mtext and
             "shard 2 (runs 6:8, t.runs6-8.log): no log" in mtext and "--resume" in mtext)
    check(named, "the merge job names the incomplete shard, the shard without a log and --resume:\n" + mtext)
    check(not os.path.exists(os.path.join(out, "t.log")), "no merged log")
    r = run([sc.PY, STUDY, "merge", os.path.join(out, "t.plan.json")], env)
    check(r.returncode == 1 and "shard 2 (runs 6:8, t.runs6-8.log): no log" in r.stderr,
          "study.py merge by hand refuses with the same message")

    # --resume: only what is missing, then the merge.
    array2, merge2 = sc.submit(["--resume", out], env, "resume", cwd=tmp)
    if not merge2:
        return
    s = sc.wait_final(merge2, env, 120)
    check(s.get(merge2) == "COMPLETED", f"the merge after --resume completed: {s}")
    resumed = os.path.join(out, "t.resume1")
    logs = [os.path.join(resumed, f) for f in os.listdir(resumed) if f.endswith(".log")] if os.path.isdir(resumed) \
        else []
    ran = sum(sum(run_counts(f)) for f in logs)
    check(ran == 2 * RUNS - 2 * CHUNK - held, f"--resume ran only the missing runs: {ran} = {2 * RUNS} - "
          f"{2 * CHUNK} (task 0) - {held} (the killed task's)")
    log_path, db_path = os.path.join(out, "t.log"), os.path.join(out, "t.db")
    if check(os.path.exists(log_path), "merged log written"):
        mlog, slog = ompl_log.read(log_path), ompl_log.read(os.path.join(single, "t.log"))
        check(all([int(r["run index INTEGER"]) for r in p.runs] == list(range(RUNS)) for p in mlog.planners),
              "every planner has runs 0..7, each once")
        check(sc.same_runs(slog, mlog), "merged log has the single-process runs, run for run")
    if check(os.path.exists(db_path), "merged database written"):
        r = run([sc.PY, os.path.join(here, "compare_db.py"), os.path.join(single, "t.db"), db_path], env)
        check(r.returncode == 0, "merged database equals the single-process database: " + r.stdout.strip())
    r = run([sc.PY, STUDY, "status", os.path.join(out, "t.plan.json")], env)
    check(r.returncode == 0 and "complete" in r.stdout, "study.py status: complete")


if __name__ == "__main__":
    sc.main(experiments, deadline=200)
