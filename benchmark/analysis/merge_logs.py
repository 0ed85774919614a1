#!/usr/bin/python3
"""Merges the shard logs of one mcoa_benchmark experiment (written with --run-range a:b) into
one ompl::tools::Benchmark log, as if a single process had made every run, then builds the
SQLite database with ompl_benchmark_statistics (one log = one experiment in the database).

    /usr/bin/python3 benchmark/analysis/merge_logs.py -o results/grid20/grid20-paper.log \\
        results/grid20/grid20-paper.runs*-*.log [--db] [--plot] [--partial]

- The merge cannot lose runs silently. Every planner must have every run of the experiment,
  0 .. runs_total-1 (the shards' "runs_total" property), exactly once, each with seed
  base_seed + run index, inside its shard's run range; the shards must share the experiment
  name, every other experiment property and each planner's settings. A log that cannot be
  read, a run missing from every log, a run in two logs, a wrong seed: the merge is refused
  (exit 1) with a message naming them. With --partial the missing runs and unreadable logs are
  allowed (the rest still is not): the merged log then records the experiment properties
  "partial BOOLEAN = 1" and "missing_runs" (e.g. "MCOA: 4-5; COA: 2,4-5"), which the database
  keeps as columns of its experiments table. A complete merge adds no property, so its
  database equals a single-process run's.
- A shard may hold a subset of the planners (a resumed shard, benchmark/cluster/study.py); the
  merged planners keep the order of the log that lists the most.
- Runs are put back in run order by their "run index" property. The header (host, date,
  setup) is the first full shard's; "runs per planner" and "run_range" are the merged ones; the
  data-collection time is the sum of the shards'.
- The shards' *.paths.jsonl files (the best paths for the plots) are merged beside the log.
- --db runs `ompl_benchmark_statistics LOG -d DB` (and -p for its PDF with --plot); without
  that program on PATH it says so and keeps the merged log."""
import argparse
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ompl_log  # noqa: E402

RUN_INDEX = "run index INTEGER"
SEED = "seed INTEGER"


def ranges(indices):
    """[0, 1, 2, 5] -> '0-2,5'."""
    out, start = [], None
    for k, i in enumerate(indices):
        if start is None:
            start = i
        if k + 1 == len(indices) or indices[k + 1] != i + 1:
            out.append(str(start) if start == i else f"{start}-{i}")
            start = None
    return ",".join(out)


def read_logs(paths):
    """(path, Log) of each readable log and (path, reason) of each other one."""
    logs, unreadable = [], []
    for f in paths:
        try:
            logs.append((f, ompl_log.read(f)))
        except (OSError, ValueError, IndexError, UnicodeDecodeError) as e:
            unreadable.append((f, str(e) or type(e).__name__))
    return logs, unreadable


def _int(text):
    try:
        return int(text)
    except (TypeError, ValueError):
        return None


class Coverage:
    """What the readable logs of one experiment hold: each planner's runs, the runs missing,
    and the problems no resume or partial merge can fix (mixed experiments, a run in two logs,
    a wrong seed)."""

    def __init__(self, logs, planners=None, runs_total=None, base_seed=None, name=None):
        self.logs = logs
        self.problems = []
        self.runs = {}  # label -> {run index: (path, planner, position in planner.runs)}
        self.settings = {}  # label -> (path, common properties) of the first log with runs of it
        ref = self._reference(name, runs_total, base_seed)
        self.runs_total, self.base_seed = ref
        self.order = list(planners) if planners else self._planner_order()
        self.listed = {p.label for _, log in logs for p in log.planners}
        for label in self.order:
            self.runs.setdefault(label, {})
        for path, log in logs:
            if path not in self.foreign:
                self._collect(path, log)
        total = self.runs_total or 0
        self.missing = {p: [i for i in range(total) if i not in self.runs.get(p, {})] for p in self.order}

    def _reference(self, name, runs_total, base_seed):
        self.foreign = set()
        if not self.logs:
            return runs_total, base_seed
        path0, base = self.logs[0]
        strip = lambda log: [(k, v) for k, v in log.params if not k.startswith("run_range")]  # noqa: E731
        for path, log in self.logs:
            if name is not None and log.experiment != name:
                self.problems.append(f"{path}: experiment '{log.experiment}', expected '{name}'")
                self.foreign.add(path)
            elif log.experiment != base.experiment:
                self.problems.append(f"{path}: experiment '{log.experiment}', but {path0} has '{base.experiment}'")
                self.foreign.add(path)
            elif strip(log) != strip(base):
                diff = sorted(set(strip(log)) ^ set(strip(base)))
                self.problems.append(f"{path}: experiment properties differ from {path0}'s: {diff}")
                self.foreign.add(path)
        total, seed = _int(base.param("runs_total")), _int(base.param("base_seed"))
        if total is None or seed is None:
            self.problems.append(f"{path0}: no runs_total or base_seed property: was it written by mcoa_benchmark?")
        for what, expected, got in (("runs_total", runs_total, total), ("base_seed", base_seed, seed)):
            if expected is not None and got is not None and expected != got:
                self.problems.append(f"{path0}: {what} {got}, but the plan says {expected}")
        return (runs_total if runs_total is not None else total), (base_seed if base_seed is not None else seed)

    def _planner_order(self):
        order = []
        for _, log in sorted(self.logs, key=lambda e: -len(e[1].planners)):
            order += [p.label for p in log.planners if p.label not in order]
        return order

    def _collect(self, path, log):
        lo, _, hi = log.param("run_range", "").partition(":")
        lo, hi = _int(lo), _int(hi)
        settings = {}
        for p in log.planners:
            if p.label not in self.runs:
                self.problems.append(f"{path}: planner {p.label} is not one of the study's: {', '.join(self.order)}")
                continue
            if p.runs:
                settings[p.label] = p.common
            for k, run in enumerate(p.runs):
                i, seed = _int(run.get(RUN_INDEX)), _int(run.get(SEED))
                where = f"{path}: planner {p.label}"
                if i is None:
                    self.problems.append(f"{where}: a run has no run index: was the log written by mcoa_benchmark?")
                elif self.runs_total is not None and not 0 <= i < self.runs_total:
                    self.problems.append(f"{where}: run {i} is outside 0..{self.runs_total - 1}")
                elif lo is not None and hi is not None and not lo <= i < hi:
                    self.problems.append(f"{where}: run {i} is outside the log's run range {lo}:{hi}")
                elif self.base_seed is not None and seed != self.base_seed + i:
                    self.problems.append(f"{where}: run {i} has seed {seed}, expected {self.base_seed + i}")
                elif i in self.runs[p.label]:
                    self.problems.append(f"{where}: run {i} is also in {self.runs[p.label][i][0]}")
                else:
                    self.runs[p.label][i] = (path, p, k)
        for label, common in settings.items():
            first = self.settings.setdefault(label, (path, common))
            if first[1] != common:
                self.problems.append(f"{path}: planner {label}: settings differ from {first[0]}'s")

    def complete(self):
        return not any(self.missing.values())

    def missing_text(self):
        """'MCOA: 4-5; COA: 2,4-5' (planners with every run present left out)."""
        return "; ".join(f"{p}: {ranges(m)}" for p, m in self.missing.items() if m)

    def missing_lines(self):
        return [f"planner {p}: {len(m)} of {self.runs_total} runs missing: {ranges(m)}"
                for p, m in self.missing.items() if m]


def merge(cov, partial_note=None):
    """The merged Log of a Coverage without problems; partial_note, when given, is recorded as
    the experiment's missing_runs (with partial = 1)."""
    logs = sorted((log for _, log in cov.logs),
                  key=lambda l: (-len(l.planners), _int(l.param("run_range", "0:0").split(":")[0]) or 0))
    base = logs[0]
    merged = ompl_log.Log()
    merged.__dict__.update({k: v for k, v in base.__dict__.items() if k != "planners"})
    merged.params = list(base.params)
    merged.total_time = repr(sum(float(l.total_time) for l in logs))
    present = set()
    for label in (p for p in cov.order if p in cov.listed):
        runs = sorted(cov.runs[label].items())
        present.update(i for i, _ in runs)
        sources = [q for _, (_, q, _) in runs]
        m = ompl_log.Planner(next((q.name for q in sources), "geometric_" + label))
        m.common = list(cov.settings.get(label, (None, []))[1])
        m.properties = sorted({prop for q in sources for prop in q.properties})
        m.runs = [q.runs[k] for _, (_, q, k) in runs]
        if any(q.progress_names is not None for q in sources):
            m.progress_names = next(q.progress_names for q in sources if q.progress_names is not None)
            m.progress = [q.progress[k] if q.progress_names is not None and k < len(q.progress) else []
                          for _, (_, q, k) in runs]
        merged.planners.append(m)
    if partial_note is None:
        merged.set_param("run_range", f"0:{cov.runs_total}")
        merged.run_count = str(cov.runs_total)
    else:
        lo, hi = (min(present), max(present) + 1) if present else (0, 0)
        merged.set_param("run_range", f"{lo}:{hi}")
        merged.run_count = str(max((len(p.runs) for p in merged.planners), default=0))
        merged.params += [("partial BOOLEAN", "1"), ("missing_runs VARCHAR(4096)", partial_note)]
    return merged


def merge_paths(log_files, out_log):
    records, seen = [], {}
    for f in log_files:
        pj = f[:-len(".log")] + ".paths.jsonl"
        if os.path.exists(pj):
            with open(pj) as fh:
                for line in fh:
                    if line.strip():
                        r = json.loads(line)
                        key = (r["planner"], r["run"])
                        if key in seen:
                            raise SystemExit(f"{pj}: the path of {key[0]} run {key[1]} is also in {seen[key]}")
                        seen[key] = pj
                        records.append(r)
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
    if os.path.exists(db):
        os.remove(db)  # the tool would append this experiment to the old one
    cmd = ["ompl_benchmark_statistics", log_file, "-d", db] + (["-p"] if plot else [])
    res = subprocess.run(cmd, capture_output=True, text=True)
    with open(log_file[:-len(".log")] + ".statistics.txt", "w") as fh:
        fh.write(res.stdout + res.stderr)
    if res.returncode != 0:
        raise SystemExit(f"ompl_benchmark_statistics failed:\n{res.stderr}")
    print(f"database: {db}")
    return db


def verdict(cov, gaps, output, partial, hint=""):
    """None for a complete merge, the missing_runs note of an allowed partial one (gaps: what
    is missing, one line each); exits 1 naming every problem and gap otherwise."""
    problems = cov.problems + ([] if cov.logs else ["no readable shard log"])
    if problems or (gaps and not partial):
        what = "merge refused" + ("" if problems else " (a partial merge needs --partial)")
        raise SystemExit(f"{output}: {what}:\n  " + "\n  ".join(problems + gaps) + hint)
    for line in gaps:
        print(f"partial merge: {line}", file=sys.stderr)
    return (cov.missing_text() or "none") if gaps else None


def write_merged(cov, output, note):
    merged = merge(cov, note)
    ompl_log.write(merged, output)
    merge_paths([f for f, _ in cov.logs], output)
    print(f"merged {len(cov.logs)} shard log(s), {merged.run_count} runs per planner"
          f"{' (PARTIAL: ' + note + ')' if note else ''}: {output}")
    return merged


def check_and_merge(paths, output, partial=False):
    """merge_logs.py's checks against the logs' own runs_total and base_seed, then the merge."""
    logs, unreadable = read_logs(paths)
    cov = Coverage(logs)
    gaps = [f"{f}: unreadable: {why}" for f, why in unreadable] + cov.missing_lines()
    note = verdict(cov, gaps, output, partial)
    if note is not None and unreadable:
        note += "; unreadable logs: " + ", ".join(os.path.basename(f) for f, _ in unreadable)
    return write_merged(cov, output, note)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("logs", nargs="+", help="shard logs of one experiment")
    ap.add_argument("-o", "--output", required=True, help="merged log (ends in .log)")
    ap.add_argument("--db", action="store_true", help="build the SQLite database with ompl_benchmark_statistics")
    ap.add_argument("--plot", action="store_true", help="also its PDF plots (ompl_benchmark_statistics -p)")
    ap.add_argument("--partial", action="store_true",
                    help="merge although runs are missing or logs unreadable, and record it in the log")
    args = ap.parse_args()
    if not args.output.endswith(".log"):
        raise SystemExit("--output must end in .log")
    check_and_merge(args.logs, args.output, partial=args.partial)
    if args.db:
        build_db(args.output, args.plot)


if __name__ == "__main__":
    main()
