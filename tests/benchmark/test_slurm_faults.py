#!/usr/bin/python3
"""A cluster study survives faults, on a real Slurm (run by ctest, label `slurm`):

    test_slurm_faults.py MCOA_BENCHMARK WORKDIR

On the private one-node cluster of slurm_cluster.py (this folder), benchmark/cluster/submit.sh
submits a study of 2 metaheuristics under an iteration budget (deterministic runs), 8 runs per
planner in chunks of 3: a 3-task array. Two faults are injected:
- task 1 is killed mid-run (`scancel ARRAY_1`, which sends SIGTERM, once its progress display
  shows a third of its 6 runs started): mcoa_benchmark leaves a valid log of the runs it
  finished (2, or a few more) and exits 143;
- task 2 fails at start (its --bench is a wrapper that exits 1 the first time task 2 runs).
`submit.sh --resume` is refused while the jobs are queued. The merge job (afterany) then refuses to merge, naming the incomplete shard and the shard
without a log, and so does `study.py merge` run by hand. `submit.sh --resume` submits only the
runs missing (the killed task's rest, task 2's shard) and the merge; the merged log and
database then equal a single-process run of the same study run for run (compare_db.py, clock
and machine fields ignored), every run of every planner exactly once: no run lost or run twice.
About 25 s on the 2-core machine (ctest -R slurm_faults)."""
import os
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import slurm_cluster as sc  # noqa: E402
from slurm_cluster import check, run  # noqa: E402
import ompl_log  # noqa: E402  (benchmark/analysis, on the path through slurm_cluster)

BENCH = os.path.abspath(sys.argv[1])
RUNS, CHUNK = 8, 3
ARGS = ["--scenario", "grid20", "--planners", "MCOA,COA", "--time", "10", "--budget", "paper", "--iterations", "2000",
        "--population", "6", "--seed", "3"]
STUDY = os.path.join(sc.root, "benchmark", "cluster", "study.py")


def wrapper(tmp):
    """A --bench that is mcoa_benchmark, except the first time array task 2 runs: it fails at
    start; and the first time task 1 runs it drops -q, so that OMPL's progress display (a '*'
    per 2 % of the runs) tells the test when to kill it."""
    path = os.path.join(tmp, "bench-wrapper.sh")
    mark1, mark2 = os.path.join(tmp, "task1-seen"), os.path.join(tmp, "task2-failed-once")
    with open(path, "w") as f:
        f.write(f"""#!/bin/sh
if [ "${{SLURM_ARRAY_TASK_ID:-}}" = 2 ] && [ ! -e '{mark2}' ]; then
  : > '{mark2}'
  echo "test_slurm_faults.py: task 2 fails at start (injected)" >&2
  exit 1
fi
if [ "${{SLURM_ARRAY_TASK_ID:-}}" = 1 ] && [ ! -e '{mark1}' ]; then
  : > '{mark1}'
  for a do shift; [ "$a" = -q ] || set -- "$@" "$a"; done
fi
exec '{BENCH}' "$@"
""")
    os.chmod(path, 0o755)
    return path


def task_state(states, task):
    return next((v for k, v in states.items() if k.endswith(f"_{task}")), None)


def kill_mid_run(array, out, env):
    """scancels task 1 once its progress display shows a third of its 6 runs started (17 stars,
    33 %): mid-run on any machine, 2 runs finished."""
    path = os.path.join(out, f"slurm-mcoa-bench-{array}_1.out")

    def a_third():
        return os.path.exists(path) and open(path, errors="replace").read().count("*") >= 17
    end = time.monotonic() + min(60, sc.left())
    while not a_third() and time.monotonic() < end:
        time.sleep(0.05)
    if not check(a_third(), "task 1 started a third of its runs"):
        return
    r = run(["scancel", f"{array}_1"], env, timeout=10)
    check(r.returncode == 0, f"scancel {array}_1")


def run_counts(path):
    return [len(p.runs) for p in ompl_log.read(path).planners]


def experiments(tmp, env):
    # The single-process reference, meanwhile (the kill below waits for progress, not time).
    single = os.path.join(tmp, "single")
    ref = subprocess.Popen([BENCH] + ARGS + ["--runs", str(RUNS), "--name", "t", "--out", single, "-q", "--no-plot"],
                           env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    out = os.path.join(tmp, "study")
    array, merge = sc.submit(["--bench", wrapper(tmp), "--out", out, "--name", "t", "--runs", str(RUNS), "--chunk",
                              str(CHUNK), "--sbatch", f"--partition={sc.PARTITION}", "--"] + ARGS, env, "study",
                             tasks=3, cwd=tmp)
    if not merge:
        return
    r = run([sc.SUBMIT, "--resume", out], env)
    check(r.returncode == 2 and "still queued or running" in r.stderr and array in r.stderr,
          f"--resume while the study's jobs are queued is refused: {r.stderr.strip()}")
    kill_mid_run(array, out, env)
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
        check(2 <= held < 2 * CHUNK, f"the killed task's log holds the runs it finished: {counts} of {CHUNK} each")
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

    check(ref.wait(timeout=max(1.0, sc.left())) == 0, "single-process run")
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
