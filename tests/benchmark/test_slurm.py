#!/usr/bin/python3
"""benchmark/cluster/ on a real Slurm (run by ctest, label `slurm`):

    test_slurm.py MCOA_BENCHMARK WORKDIR

On the private one-node cluster of slurm_cluster.py (this folder):
1. benchmark/cluster/submit.sh submits a small mcoa_benchmark experiment (2 planners, 5 runs in
   chunks of 2: a 3-task array) and the merge job; the merged log and database equal a
   single-process run of the same seeds (compare_db.py, clock and machine fields ignored),
   and the merge job wrote the tables.
2. A failing array (an unknown planner): the merge job still runs (afterany), refuses to merge
   and fails, naming the runs missing and how to resume; no merged log appears. submit.sh
   refuses an --out that already holds shard logs of the same --name.
The faults a study survives (a task killed, a task failed, --resume) are test_slurm_faults.py's."""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import slurm_cluster as sc  # noqa: E402
from slurm_cluster import check, run  # noqa: E402
import ompl_log  # noqa: E402  (benchmark/analysis, on the path through slurm_cluster)

BENCH = os.path.abspath(sys.argv[1])


def experiments(tmp, env):
    args = ["--scenario", "grid20", "--planners", "MCOA,COA", "--time", "10", "--budget", "paper",
            "--iterations", "15", "--population", "12", "--seed", "3"]
    single = os.path.join(tmp, "single")
    r = run([BENCH] + args + ["--runs", "5", "--name", "t", "--out", single, "-q", "--no-plot"], env, timeout=60)
    check(r.returncode == 0, "single-process run")

    good = os.path.join(tmp, "cluster")
    bad = os.path.join(tmp, "failing")
    common = ["--bench", BENCH, "--sbatch", f"--partition={sc.PARTITION}"]
    array, merge = sc.submit(common + ["--out", good, "--name", "t", "--runs", "5", "--chunk", "2", "--"] + args,
                             env, "t", tasks=3, cwd=tmp)
    # Submitted at once: the failing array queues behind or beside the good one.
    bad_array, bad_merge = sc.submit(common + ["--out", bad, "--name", "f", "--runs", "2", "--chunk", "1", "--",
                                               "--scenario", "grid20", "--planners", "NoSuchPlanner", "--seed", "1"],
                                     env, "f", tasks=2, cwd=tmp)
    if merge:
        s = sc.wait_final(merge, env, 150)
        a = sc.job_states(array, env)
        check(len(a) == 3 and all(v == "COMPLETED" for v in a.values()), f"array tasks completed: {a}")
        check(s.get(merge) == "COMPLETED", f"merge job completed: {s}")
        log_path, db_path = os.path.join(good, "t.log"), os.path.join(good, "t.db")
        if check(os.path.exists(log_path), "merged log written"):
            mlog, slog = ompl_log.read(log_path), ompl_log.read(os.path.join(single, "t.log"))
            check(mlog.run_count == "5" and mlog.param("run_range") == "0:5", "merged log: 5 runs, range 0:5")
            check(sc.same_runs(slog, mlog), "merged log has the single-process runs")
            check(mlog.param("partial") is None, "a complete merge records no 'partial' property")
        if check(os.path.exists(db_path), "merged database written"):
            r = run([sc.PY, os.path.join(here, "compare_db.py"), os.path.join(single, "t.db"), db_path], env)
            check(r.returncode == 0, "merged database equals the single-process database: " + r.stdout.strip())
        outs = sorted(f for f in os.listdir(good) if f.startswith("slurm-") and f.endswith(".out"))
        check(len(outs) == 4, f"the jobs' output files are in --out: {outs}")
        md = os.path.join(good, "t.md")
        check(os.path.exists(md) and "MCOA" in open(md).read(), "merge job wrote the Markdown tables")
    if bad_merge:
        s = sc.wait_final(bad_merge, env, 60)
        a = sc.job_states(bad_array, env)
        check(a and all(v == "FAILED" for v in a.values()), f"failing array tasks failed: {a}")
        check(s.get(bad_merge) == "FAILED", f"merge job after a failed array runs and fails: {s}")
        out = os.path.join(bad, f"slurm-mcoa-merge-{bad_merge}.out")
        text = open(out).read() if os.path.exists(out) else ""
        check("merge refused" in text and "shard 1 (runs 1:2, f.runs1-2.log): no log" in text and
              "--resume " + bad in text, "the merge job names the runs missing and the resume command:\n" + text)
        check(not os.path.exists(os.path.join(bad, "f.log")), "no merged log after a failed array")
    if array:
        r = run([sc.SUBMIT, "--bench", BENCH, "--out", good, "--name", "t", "--runs", "5", "--", "--scenario",
                 "grid20"], env)
        check(r.returncode == 2 and "already holds shard logs" in r.stderr and "--resume" in r.stderr,
              "submit.sh refuses stale shard logs and names --resume")


if __name__ == "__main__":
    sc.main(experiments)
