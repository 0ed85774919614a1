#!/usr/bin/python3
"""The plan of a cluster study (one mcoa_benchmark experiment split into shards) and what its
logs hold against it: submit.sh's helper, also for a user at the login node.

    study.py plan --bench B --out OUT --name NAME --runs R --chunk C --src SRC [--sbatch S] [--plot]
                  [--dry-run] -- MCOA_BENCHMARK_ARGS...   (submit.sh; writes OUT/NAME.plan.json)
    study.py status OUT/NAME.plan.json      # per shard: complete, incomplete, log missing or unreadable
    study.py resume OUT/NAME.plan.json [--sbatch S] [--dry-run]   # the next round's tasks (submit.sh --resume)
    study.py submitted PLAN ROUND JOB...    # records the job ids of a round (submit.sh)
    study.py merge OUT/NAME.plan.json [--partial] [--plot]        # check, merge, database, tables (merge.sbatch)

The plan (JSON) holds the study: the executable, the user's mcoa_benchmark arguments, the
planners (specs, in order), runs per planner, base seed, and its rounds. Round 0 is the array
submit.sh submits, one task per shard of CHUNK runs (every planner), its logs in OUT. Each
--resume adds a round whose logs go to OUT/NAME.resume<N>/: for each shard and planner the runs
no readable log holds, grouped into one task per run range (a shard killed while planner P ran
its run k gets one task for P's runs k.. and one for the planners after P). A round's tasks are
written to OUT/NAME.round<N>.tasks, one line per array task: mcoa_benchmark's arguments
separated by tabs (mcoa_benchmark.sbatch reads line TASK_ID+1).

A log that cannot be read, or that does not list the planners of its task, is moved aside to
LOG.bad by resume, and its runs are run again. Problems no rerun can fix (a run in two logs, a
wrong seed, logs of different experiments) stop resume and merge with a message. Exit status: 0,
1 when status finds runs missing or a merge is refused, 2 on bad input."""
import argparse
import json
import os
import re
import shlex
import shutil
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "analysis"))
import merge_logs  # noqa: E402

RESERVED = ("--runs", "--run-range", "--name", "--out", "--help", "--list", "-h")


def fail(msg, code=2):
    print(f"study.py: {msg}", file=sys.stderr)
    sys.exit(code)


def option(args, name):
    """The value of --name V or --name=V in args (the last one), or None."""
    value = None
    for k, a in enumerate(args):
        if a == name and k + 1 < len(args):
            value = args[k + 1]
        elif a.startswith(name + "="):
            value = a[len(name) + 1:]
    return value


def without(args, name):
    out, skip = [], False
    for a in args:
        if skip:
            skip = False
        elif a == name:
            skip = True
        elif not a.startswith(name + "="):
            out.append(a)
    return out


def defaults(bench):
    """mcoa_benchmark's default --planners and --seed, from its --help (one source)."""
    r = subprocess.run([bench, "--help"], capture_output=True, text=True)
    p = re.search(r"--planners arg \(=([^)\s]*)\)", r.stdout)
    s = re.search(r"--seed arg \(=(\d+)\)", r.stdout)
    if r.returncode != 0 or not p or not s:
        fail(f"'{bench} --help' does not show the default --planners and --seed: pass both after '--'")
    return p.group(1), s.group(1)


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"cannot read the plan '{path}': {e}")


def save(plan, path):
    with open(path + ".tmp", "w") as f:
        json.dump(plan, f, indent=1)
    os.replace(path + ".tmp", path)


def plan_path(plan):
    return os.path.join(plan["out"], plan["name"] + ".plan.json")


def task_args(plan, rnd, task):
    a, b = task["range"]
    specs = ",".join(plan["planners"][i] for i in task["planners"])
    return (["--out", rnd["out"], "--name", plan["name"], "--runs", str(plan["runs"]), "--run-range", f"{a}:{b}",
             "-q", "--planners", specs] + without(plan["args"], "--planners"))


def task_log(plan, rnd, task):
    a, b = task["range"]
    return os.path.join(rnd["out"], f"{plan['name']}.runs{a}-{b}.log")


def write_tasks(plan, n):
    path = os.path.join(plan["out"], f"{plan['name']}.round{n}.tasks")
    rnd = plan["rounds"][n]
    with open(path, "w") as f:
        for task in rnd["tasks"]:
            f.write("\t".join(task_args(plan, rnd, task)) + "\n")
    return path


def announce(plan, n):
    """What submit.sh reads: round n's task file, task count and sbatch options."""
    rnd = plan["rounds"][n]
    print(f"submit: tasks {write_tasks(plan, n) if rnd['tasks'] else '-'} {len(rnd['tasks'])} {n}")
    print(f"submit: sbatch {rnd['sbatch']}")
    print(f"submit: bench {plan['bench']}")


def cmd_plan(a):
    args = a.args[1:] if a.args[:1] == ["--"] else a.args
    for x in args:
        if x.split("=")[0] in RESERVED:
            fail(f"'{x}' after '--': submit.sh sets --runs, --run-range, --name and --out itself")
        if "\t" in x or "\n" in x:
            fail(f"argument {x!r}: tabs and newlines cannot be passed to the array tasks")
    if "/" in a.name or not a.name:
        fail(f"--name '{a.name}' is not a file name (no '/'; the files go to --out)")
    planners, seed = option(args, "--planners"), option(args, "--seed")
    if planners is None or seed is None:
        dp, ds = defaults(a.bench)
        planners, seed = planners or dp, seed or ds
    if not re.fullmatch(r"[0-9]+", seed):
        fail(f"--seed '{seed}': expected a whole number (mcoa_benchmark says more)")
    specs = [s for s in planners.split(",") if s]
    shards = [[i, min(i + a.chunk, a.runs)] for i in range(0, a.runs, a.chunk)]
    plan = {"format": 1, "name": a.name, "out": a.out, "bench": a.bench, "src": a.src, "runs": a.runs,
            "chunk": a.chunk, "seed": int(seed), "args": args, "planners": specs, "sbatch": a.sbatch,
            "plot": a.plot,
            "rounds": [{"out": a.out, "sbatch": a.sbatch, "jobs": [],
                        "tasks": [{"range": s, "planners": list(range(len(specs)))} for s in shards]}]}
    if a.dry_run:
        for task in plan["rounds"][0]["tasks"]:
            print("task:", shlex.join(task_args(plan, plan["rounds"][0], task)))
        return
    os.makedirs(a.out, exist_ok=True)
    save(plan, plan_path(plan))
    announce(plan, 0)


class Study:
    """Every log the plan's rounds name, read and checked: which runs each planner has."""

    def __init__(self, plan):
        self.plan = plan
        self.bad = []      # (log, reason): unreadable, or not the planners of its task
        self.absent = []   # logs of tasks that wrote none
        logs, labels = [], {}
        for rnd in plan["rounds"]:
            for task in rnd["tasks"]:
                path = task_log(plan, rnd, task)
                if not os.path.exists(path):
                    self.absent.append(path)
                    continue
                found, why = merge_logs.read_logs([path])
                if why:
                    self.bad.append((path, "unreadable: " + why[0][1]))
                    continue
                log = found[0][1]
                if len(log.planners) != len(task["planners"]):
                    self.bad.append((path, f"not its task's log: {len(log.planners)} planners, the task ran "
                                           f"{len(task['planners'])}"))
                    continue
                for i, p in zip(task["planners"], log.planners):
                    labels.setdefault(i, set()).add(p.label)
                logs.append((path, log))
        # A planner no log lists yet keeps its spec as its name: all its runs are missing.
        self.labels = [sorted(labels[i])[0] if i in labels else f"{s} (no log yet)"
                       for i, s in enumerate(plan["planners"])]
        self.cov = merge_logs.Coverage(logs, self.labels, plan["runs"], plan["seed"], plan["name"])
        self.cov.problems += [f"planner {plan['planners'][i]}: logs name it {sorted(l)}"
                              for i, l in labels.items() if len(l) > 1]
        self.problems = self.cov.problems

    def missing(self, i, lo, hi):
        return [r for r in self.cov.missing[self.labels[i]] if lo <= r < hi]

    def report(self):
        lines = []
        for path, why in self.bad:
            lines.append(f"{path}: {why}")
        for k, task in enumerate(self.plan["rounds"][0]["tasks"]):
            lo, hi = task["range"]
            gone = [(self.plan["planners"][i], self.missing(i, lo, hi)) for i in range(len(self.labels))]
            if not any(m for _, m in gone):
                continue
            log = task_log(self.plan, self.plan["rounds"][0], task)
            held = sum(hi - lo - len(m) for _, m in gone)
            state = ("log unreadable" if log in dict(self.bad) else "no log" if held == 0 else
                     f"incomplete ({held} of {(hi - lo) * len(gone)} runs)")
            runs = "; ".join(f"{p} runs {merge_logs.ranges(m)}" for p, m in gone if m)
            lines.append(f"shard {k} (runs {lo}:{hi}, {os.path.basename(log)}): {state}: missing {runs}")
        return lines

    def next_tasks(self):
        tasks = []
        for task in self.plan["rounds"][0]["tasks"]:
            lo, hi = task["range"]
            pieces = {}
            for i in range(len(self.labels)):
                for part in merge_logs.ranges(self.missing(i, lo, hi)).split(","):
                    if part:
                        a, _, b = part.partition("-")
                        pieces.setdefault((int(a), int(b or a) + 1), []).append(i)
            tasks += [{"range": list(r), "planners": ps} for r, ps in sorted(pieces.items())]
        return tasks


def active_jobs(plan):
    ids = {j for rnd in plan["rounds"] for j in rnd["jobs"]}
    if not ids or shutil.which("squeue") is None:
        return []
    r = subprocess.run(["squeue", "-h", "-o", "%i %F %A"], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"squeue failed: {r.stderr.strip()}", 1)
    return [line.split()[0] for line in r.stdout.splitlines() if set(line.split()[1:]) & ids]


def cmd_status(a):
    s = Study(load(a.plan))
    for line in s.problems + s.report():
        print(line)
    if s.problems or not s.cov.complete():
        sys.exit(1)
    print(f"complete: {s.plan['runs']} runs of each of {len(s.labels)} planners")


def cmd_resume(a):
    plan = load(a.plan)
    running = active_jobs(plan)
    if running:
        fail(f"jobs of '{plan['name']}' are still queued or running ({', '.join(running)}): wait for them, or "
             "scancel them, before resuming")
    s = Study(plan)
    if s.problems:
        fail("cannot resume, the logs disagree (fix by hand):\n  " + "\n  ".join(s.problems), 1)
    for line in s.report():
        print(line)
    n = len(plan["rounds"])
    rnd = {"out": os.path.join(plan["out"], f"{plan['name']}.resume{n}"), "sbatch": a.sbatch or plan["sbatch"],
           "jobs": [], "tasks": s.next_tasks()}
    if not rnd["tasks"]:
        print("every run of every planner is present: only the merge is needed")
    if a.dry_run:
        for task in rnd["tasks"]:
            print("task:", shlex.join(task_args(plan, rnd, task)))
        return
    for path, _ in s.bad:
        for f in (path, path[:-len(".log")] + ".paths.jsonl"):
            if os.path.exists(f):
                os.replace(f, f + ".bad")
                print(f"moved aside: {f}.bad")
    if not rnd["tasks"]:
        rnd["out"] = plan["out"]
    plan["rounds"].append(rnd)
    save(plan, a.plan)
    announce(plan, n)


def cmd_submitted(a):
    plan = load(a.plan)
    plan["rounds"][a.round]["jobs"] += a.jobs
    save(plan, a.plan)


def cmd_merge(a):
    plan = load(a.plan)
    s = Study(plan)
    out = os.path.join(plan["out"], plan["name"] + ".log")
    hint = f"\nresume with: {os.path.join(here, 'submit.sh')} --resume {plan['out']} --name {plan['name']}"
    if s.cov.logs:
        hint += f"\nor merge what is there: {os.path.join(here, 'study.py')} merge {os.path.abspath(a.plan)} --partial"
    try:
        note = merge_logs.verdict(s.cov, s.report(), out, a.partial, hint)
        if note is not None and s.bad:
            note += "; logs set aside: " + ", ".join(os.path.basename(f) for f, _ in s.bad)
        merge_logs.write_merged(s.cov, out, note)
    except SystemExit as e:
        fail(str(e), 1)
    world = os.path.join(plan["out"], plan["name"] + ".world.json")
    for rnd in plan["rounds"]:  # the tables' map plots want it beside the log
        there = os.path.join(rnd["out"], plan["name"] + ".world.json")
        if not os.path.exists(world) and os.path.exists(there):
            shutil.copyfile(there, world)
    merge_logs.build_db(out, a.plot or plan["plot"])
    md = os.path.join(plan["out"], plan["name"] + ".md")
    tables = os.path.join(plan["src"], "benchmark", "analysis", "bench_tables.py")
    with open(md, "w") as f:
        r = subprocess.run([sys.executable, tables, out, "--plots", os.path.join(plan["out"], "plots")], stdout=f)
    if r.returncode != 0:
        fail("bench_tables.py failed", 1)
    print(f"merged: {out}, tables: {md}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("plan")
    for opt in ("--bench", "--out", "--name", "--src"):
        p.add_argument(opt, required=True)
    p.add_argument("--runs", type=int, required=True)
    p.add_argument("--chunk", type=int, required=True)
    p.add_argument("--sbatch", default="")
    p.add_argument("--plot", action="store_true")
    p.add_argument("--dry-run", action="store_true")
    p.add_argument("args", nargs=argparse.REMAINDER)
    for name in ("status", "resume", "merge"):
        q = sub.add_parser(name)
        q.add_argument("plan")
        if name == "resume":
            q.add_argument("--sbatch", default=None)
            q.add_argument("--dry-run", action="store_true")
        if name == "merge":
            q.add_argument("--partial", action="store_true")
            q.add_argument("--plot", action="store_true")
    q = sub.add_parser("submitted")
    q.add_argument("plan")
    q.add_argument("round", type=int)
    q.add_argument("jobs", nargs="+")
    a = ap.parse_args()
    {"plan": cmd_plan, "status": cmd_status, "resume": cmd_resume, "submitted": cmd_submitted,
     "merge": cmd_merge}[a.cmd](a)


if __name__ == "__main__":
    main()
