#!/usr/bin/python3
"""Merges the shard logs of one mcoa_benchmark experiment (written with --run-range a:b) into
one ompl::tools::Benchmark log, as if a single process had made every run, then builds the
SQLite database with ompl_benchmark_statistics (one log = one experiment in the database).

    /usr/bin/python3 benchmark/analysis/merge_logs.py -o results/grid20/grid20-paper.log \\
        results/grid20/grid20-paper.runs*-*.log [--db] [--plot]

- Runs are put back in run order by their "run index" property; shards must not overlap.
  The header (host, date, setup) is the first shard's; "runs per planner" and "run_range" are
  the merged ones; the data-collection time is the sum of the shards'.
- The shards' *.paths.jsonl files (the best paths for the plots) are merged beside the log.
- --db runs `ompl_benchmark_statistics LOG -d DB` (and -p for its PDF with --plot); without
  that program on PATH it says so and keeps the merged log.
Exits non-zero, naming the problem, when the shards do not belong to one experiment."""
import argparse
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ompl_log  # noqa: E402

RUN_INDEX = "run index INTEGER"


def run_index(run):
    try:
        return int(run[RUN_INDEX])
    except (KeyError, ValueError):
        raise SystemExit("a run has no 'run index' property: was the log written by mcoa_benchmark?")


def merge(logs):
    logs = sorted(logs, key=lambda l: int(l.param("run_range", "0:0").split(":")[0]))
    base = logs[0]
    for other in logs[1:]:
        if other.experiment != base.experiment:
            raise SystemExit(f"different experiments: '{base.experiment}' and '{other.experiment}'")
        a = [(k, v) for k, v in base.params if not k.startswith("run_range")]
        b = [(k, v) for k, v in other.params if not k.startswith("run_range")]
        if a != b:
            raise SystemExit(f"experiment '{base.experiment}': shards with different parameters:\n{a}\n{b}")
        if [p.name for p in other.planners] != [p.name for p in base.planners]:
            raise SystemExit(f"experiment '{base.experiment}': shards with different planners")
        for p, q in zip(base.planners, other.planners):
            if p.common != q.common:
                raise SystemExit(f"planner {p.name}: shards with different settings")
    merged = ompl_log.Log()
    merged.__dict__.update({k: v for k, v in base.__dict__.items() if k != "planners"})
    merged.params = list(base.params)
    total = 0.0
    for l in logs:
        total += float(l.total_time)
    merged.total_time = repr(total)
    seen = None
    for i, p in enumerate(base.planners):
        m = ompl_log.Planner(p.name)
        m.common = list(p.common)
        props = sorted({prop for l in logs for prop in l.planners[i].properties})
        m.properties = props
        entries = []
        has_progress = any(l.planners[i].progress_names is not None for l in logs)
        for l in logs:
            q = l.planners[i]
            if has_progress and q.progress_names is not None and m.progress_names is None:
                m.progress_names = q.progress_names
            for k, run in enumerate(q.runs):
                prog = q.progress[k] if q.progress_names is not None and k < len(q.progress) else []
                entries.append((run_index(run), run, prog))
        entries.sort(key=lambda e: e[0])
        indices = [e[0] for e in entries]
        if len(set(indices)) != len(indices):
            raise SystemExit(f"planner {p.name}: a run index appears in two shards: {indices}")
        if seen is None:
            seen = indices
        m.runs = [e[1] for e in entries]
        if m.progress_names is not None:
            m.progress = [e[2] for e in entries]
        merged.planners.append(m)
    lo, hi = min(seen), max(seen) + 1
    if seen != list(range(lo, hi)):
        print(f"warning: runs {sorted(set(range(lo, hi)) - set(seen))} are missing", file=sys.stderr)
    merged.set_param("run_range", f"{lo}:{hi}")
    merged.run_count = str(len(seen))
    return merged


def merge_paths(log_files, out_log):
    records = []
    for f in log_files:
        pj = f[:-len(".log")] + ".paths.jsonl"
        if os.path.exists(pj):
            with open(pj) as fh:
                records += [json.loads(line) for line in fh if line.strip()]
    if not records:
        return
    order = {}
    records.sort(key=lambda r: (order.setdefault(r["planner"], len(order)), r["run"]))
    with open(out_log[:-len(".log")] + ".paths.jsonl", "w") as fh:
        for r in records:
            fh.write(json.dumps(r) + "\n")


def build_db(log_file, plot):
    if shutil.which("ompl_benchmark_statistics") is None:
        print("ompl_benchmark_statistics is not on PATH (Debian package ompl-demos): no database; "
              f"the merged log is kept: {log_file}")
        return None
    db = log_file[:-len(".log")] + ".db"
    cmd = ["ompl_benchmark_statistics", log_file, "-d", db] + (["-p"] if plot else [])
    res = subprocess.run(cmd, capture_output=True, text=True)
    with open(log_file[:-len(".log")] + ".statistics.txt", "w") as fh:
        fh.write(res.stdout + res.stderr)
    if res.returncode != 0:
        raise SystemExit(f"ompl_benchmark_statistics failed:\n{res.stderr}")
    print(f"database: {db}")
    return db


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("logs", nargs="+", help="shard logs of one experiment")
    ap.add_argument("-o", "--output", required=True, help="merged log (ends in .log)")
    ap.add_argument("--db", action="store_true", help="build the SQLite database with ompl_benchmark_statistics")
    ap.add_argument("--plot", action="store_true", help="also its PDF plots (ompl_benchmark_statistics -p)")
    args = ap.parse_args()
    if not args.output.endswith(".log"):
        raise SystemExit("--output must end in .log")
    logs = [ompl_log.read(f) for f in args.logs]
    merged = merge(logs)
    ompl_log.write(merged, args.output)
    merge_paths(args.logs, args.output)
    print(f"merged {len(args.logs)} shard(s), {merged.run_count} runs per planner: {args.output}")
    if args.db:
        build_db(args.output, args.plot)


if __name__ == "__main__":
    main()
