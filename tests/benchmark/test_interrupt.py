#!/usr/bin/python3
"""A killed mcoa_benchmark keeps its finished runs, and a shard resumed from it runs only the
rest (run by ctest; no Slurm needed):

    test_interrupt.py MCOA_BENCHMARK WORKDIR

1. SIGTERM and SIGINT while a 60-s RRT* run is in progress (after 2 fast MCOA runs): the
   program ends within seconds (the run is abandoned, not waited for), exit 143 and 130, and
   leaves a valid log with MCOA's 2 runs and RRT* with none (the interrupted run is not
   recorded), the paths of those 2 runs, no database, no temporary file, and a message.
2. A study planned by benchmark/cluster/study.py (2 metaheuristics under an iteration budget,
   6 runs, one shard), its one task run here and killed by SIGTERM once a third of its runs
   started (OMPL's progress display tells): `study.py status`
   names the shard incomplete and exits 1, `study.py merge` refuses; `study.py resume` writes
   tasks for exactly the runs missing; run here, they complete the study, and the merged log
   and database equal a single-process run's (compare_db.py), every run once. Then one of the
   resumed logs is cut in half: `status` names it unreadable, `resume` moves it aside (.bad)
   and runs its runs again, and the merge equals the single-process run again.
About 15 s on the 2-core machine."""
import os
import shutil
import signal
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, os.path.join(root, "benchmark", "analysis"))
import ompl_log  # noqa: E402
from compare_db import VOLATILE_PROPERTIES  # noqa: E402  (this script's folder)

PY = "/usr/bin/python3"
STUDY = os.path.join(root, "benchmark", "cluster", "study.py")
ARGS = ["--scenario", "grid20", "--planners", "MCOA,COA", "--time", "10", "--budget", "paper", "--iterations", "100",
        "--population", "6", "--seed", "3"]
RUNS = 6
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)
    return cond


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120, **kw)


def stop(p, sig, after):
    """Sends sig to p `after` seconds after its start; (exit code, seconds it took to end, stderr)."""
    time.sleep(after)
    p.send_signal(sig)
    t = time.monotonic()
    try:
        _, err = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        _, err = p.communicate()
        return None, 30.0, err
    return p.returncode, time.monotonic() - t, err


def signals(bench, work, single):
    long_args = ["--scenario", "grid20", "--planners", "MCOA,RRTstar", "--runs", "2", "--time", "60", "--budget",
                 "paper", "--iterations", "15", "--population", "12", "-q", "--no-plot", "--name", "k"]
    procs = {sig: subprocess.Popen([bench] + long_args + ["--out", os.path.join(work, sig.name)],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
             for sig in (signal.SIGTERM, signal.SIGINT)}
    # The single-process reference of part 2, meanwhile (the two above mostly wait in RRT*).
    ref = subprocess.Popen([bench] + ARGS + ["--runs", str(RUNS), "--name", "s", "--out", single, "-q", "--no-plot"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    for sig, code in ((signal.SIGTERM, 143), (signal.SIGINT, 130)):
        rc, took, err = stop(procs[sig], sig, max(0.0, 3.0 - (time.monotonic() - t0)))
        check(rc == code and took < 5.0, f"{sig.name}: exit {rc} (expected {code}) {took:.2f} s after the signal "
              "(a 60-s run in progress is abandoned)")
        check(f"interrupted ({sig.name}): the log holds the 2 runs finished" in err, f"{sig.name}: message: {err}")
        out = os.path.join(work, sig.name)
        try:
            log = ompl_log.read(os.path.join(out, "k.log"))
            counts = {p.label: len(p.runs) for p in log.planners}
        except (OSError, ValueError) as e:
            counts = str(e)
        check(counts == {"MCOA": 2, "RRTstar": 0}, f"{sig.name}: a valid log, MCOA's 2 runs, RRT*'s none: {counts}")
        paths = os.path.join(out, "k.paths.jsonl")
        n = len(open(paths).read().splitlines()) if os.path.exists(paths) else -1
        check(n == 2, f"{sig.name}: the paths of the 2 runs finished ({n})")
        check(sorted(os.listdir(out)) == ["k.log", "k.paths.jsonl", "k.world.json"],
              f"{sig.name}: no database, no temporary file: {sorted(os.listdir(out))}")
    check(ref.wait(timeout=120) == 0, "single-process run")


def kill_at_a_third(cmd):
    """Runs cmd without -q and sends SIGTERM once OMPL's progress display (a '*' per 2 %) shows a
    third of the runs started: the kill then falls mid-shard on any machine. Its exit code."""
    p = subprocess.Popen([a for a in cmd if a != "-q"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    stars = 0
    while stars < 17:  # 17 stars: 33 %
        c = p.stdout.read(1)
        if not c:
            break
        stars += c == b"*"
    p.send_signal(signal.SIGTERM)
    p.stdout.read()
    return p.wait(timeout=30)


def run_tasks(bench, tasks_file, kill_first=False):
    """Runs the task lines as mcoa_benchmark.sbatch would (the first one killed a third in)."""
    codes = []
    for line in open(tasks_file).read().splitlines():
        cmd = [bench] + line.split("\t")
        if kill_first:
            codes.append(kill_at_a_third(cmd))
            kill_first = False
        else:
            codes.append(subprocess.run(cmd, capture_output=True).returncode)
    return codes


def study_output(lines, key):
    return next((line.split()[2:] for line in lines.splitlines() if line.startswith("submit: " + key)), None)


def resume(bench, work, single):
    out = os.path.join(work, "study")
    plan = os.path.join(out, "s.plan.json")
    r = run([PY, STUDY, "plan", "--bench", bench, "--out", out, "--name", "s", "--runs", str(RUNS), "--chunk",
             str(RUNS), "--src", root, "--"] + ARGS)
    tasks = study_output(r.stdout, "tasks")
    if not check(r.returncode == 0 and tasks and tasks[1] == "1", f"study.py plan: one task: {r.stdout}{r.stderr}"):
        return
    codes = run_tasks(bench, tasks[0], kill_first=True)
    check(codes == [143], f"the task killed a third in exits 143: {codes}")
    shard = os.path.join(out, f"s.runs0-{RUNS}.log")
    held = sum(len(p.runs) for p in ompl_log.read(shard).planners) if os.path.exists(shard) else 0
    check(4 <= held < 2 * RUNS, f"its log holds the runs it finished, 4 or more of the {2 * RUNS}: {held}")
    r = run([PY, STUDY, "status", plan])
    check(r.returncode == 1 and f"shard 0 (runs 0:{RUNS}, s.runs0-{RUNS}.log): incomplete ({held} of" in r.stdout,
          f"study.py status names the incomplete shard: {r.stdout.strip()}")
    r = run([PY, STUDY, "merge", plan])
    check(r.returncode == 1 and "merge refused" in r.stderr and "incomplete" in r.stderr,
          f"study.py merge refuses: {r.stderr.strip()}")
    check(not os.path.exists(os.path.join(out, "s.log")), "no merged log")

    r = run([PY, STUDY, "resume", plan])
    tasks = study_output(r.stdout, "tasks")
    if not check(r.returncode == 0 and tasks and int(tasks[1]) in (1, 2), f"study.py resume: {r.stdout}{r.stderr}"):
        return
    check(run_tasks(bench, tasks[0]) == [0] * int(tasks[1]), "the resumed tasks succeed")
    resumed = os.path.join(out, "s.resume1")
    ran = sum(len(p.runs) for f in os.listdir(resumed) if f.endswith(".log")
              for p in ompl_log.read(os.path.join(resumed, f)).planners)
    check(ran == 2 * RUNS - held, f"the resumed tasks ran only the {2 * RUNS - held} runs missing: {ran}")
    r = run([PY, STUDY, "merge", plan])
    check(r.returncode == 0, f"study.py merge after the resume: {r.stdout}{r.stderr}")
    if os.path.exists(os.path.join(out, "s.log")):
        mlog, slog = ompl_log.read(os.path.join(out, "s.log")), ompl_log.read(os.path.join(single, "s.log"))
        strip = lambda runs: [{k: v for k, v in x.items() if k not in VOLATILE_PROPERTIES} for x in runs]  # noqa
        check([strip(p.runs) for p in mlog.planners] == [strip(p.runs) for p in slog.planners],
              "merged log = single-process log, run for run")
    if shutil.which("ompl_benchmark_statistics"):
        r = run([PY, os.path.join(here, "compare_db.py"), os.path.join(single, "s.db"), os.path.join(out, "s.db")])
        check(r.returncode == 0, f"merged database = single-process database: {r.stdout.strip()}")
    unreadable(bench, out, plan, single)


def unreadable(bench, out, plan, single):
    """A log cut short (a disk that filled up): set aside, its runs run again."""
    victim = sorted(f for f in os.listdir(os.path.join(out, "s.resume1")) if f.endswith(".log"))[0]
    victim = os.path.join(out, "s.resume1", victim)
    lost = sum(len(p.runs) for p in ompl_log.read(victim).planners)
    with open(victim) as f:
        text = f.read()
    with open(victim, "w") as f:
        f.write(text[:len(text) // 2])
    r = run([PY, STUDY, "status", plan])
    check(r.returncode == 1 and f"{victim}: unreadable" in r.stdout, f"status names the unreadable log: {r.stdout}")
    r = run([PY, STUDY, "resume", plan])
    tasks = study_output(r.stdout, "tasks")
    check(r.returncode == 0 and os.path.exists(victim + ".bad") and not os.path.exists(victim),
          f"resume moves the unreadable log aside: {r.stdout}")
    if not tasks or tasks[0] == "-":
        check(False, "resume wrote tasks for the unreadable log's runs")
        return
    check(run_tasks(bench, tasks[0]) == [0] * int(tasks[1]), "the tasks of round 2 succeed")
    ran = sum(len(p.runs) for f in os.listdir(os.path.join(out, "s.resume2")) if f.endswith(".log")
              for p in ompl_log.read(os.path.join(out, "s.resume2", f)).planners)
    check(ran == lost, f"round 2 ran the {lost} runs of the unreadable log: {ran}")
    r = run([PY, STUDY, "merge", plan])
    if check(r.returncode == 0, f"study.py merge after round 2: {r.stderr}") and shutil.which("ompl_benchmark_statistics"):
        r = run([PY, os.path.join(here, "compare_db.py"), os.path.join(single, "s.db"), os.path.join(out, "s.db")])
        check(r.returncode == 0, f"merged database = single-process database again: {r.stdout.strip()}")


def main():
    bench, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    single = os.path.join(work, "single")
    t0 = time.monotonic()
    signals(bench, work, single)
    resume(bench, work, single)
    print(f"{time.monotonic() - t0:.0f} s")
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)


if __name__ == "__main__":
    main()
