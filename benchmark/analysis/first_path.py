#!/usr/bin/python3
"""When each planner's first exact path came, pooled over one or more ompl::tools::Benchmark
logs (e.g. mcoa_hypercube's, one per base seed): the count of runs, of exactly solved runs, and
the median and the 90th and 95th percentiles of the first exact path's time. A run without an
exact path counts as never (infinite), so a percentile above the share of solved runs is "-".
mcoa_hypercube's table gives each command's means; this gives the tail across commands.

    for s in 1 101 202; do
      build/benchmark/mcoa_hypercube --runs 20 --time 0.3 --planners MCOA,PRM --seed $s \\
        --out hc/seed$s.log -q --no-db
    done
    /usr/bin/python3 benchmark/analysis/first_path.py hc/seed*.log

The time is the log's "first exact solution time" (mcoa_hypercube writes it), else the run's
"time" (a planner that reports no intermediate solution stops at its first path there).
Exits 2, naming the file, when a log cannot be read or has no runs."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ompl_log  # noqa: E402


def first_exact(run):
    """Seconds to the run's first exact path; infinity when it has none."""
    solved = run.get("solved BOOLEAN") == "1" and run.get("approximate solution BOOLEAN", "0") == "0"
    if not solved:
        return math.inf
    t = ompl_log.value(run, "first exact solution time REAL")
    return t if math.isfinite(t) else ompl_log.value(run, "time REAL")


def quantile(sorted_times, q):
    """The smallest time at or below which a share q of the runs lies (nearest rank)."""
    rank = max(1, math.ceil(q * len(sorted_times)))
    return sorted_times[rank - 1]


def main(paths):
    times, order = {}, []
    for path in paths:
        try:
            log = ompl_log.read(path)
        except (OSError, ValueError, IndexError) as e:
            print("first_path.py: cannot read %s: %s" % (path, e), file=sys.stderr)
            return 2
        for p in log.planners:
            if p.label not in times:
                times[p.label] = []
                order.append(p.label)
            times[p.label] += [first_exact(r) for r in p.runs]
    if not any(times.values()):
        print("first_path.py: no runs in %s" % ", ".join(paths), file=sys.stderr)
        return 2
    width = max(12, max(len(label) for label in order) + 1)
    fmt = lambda t: "-" if math.isinf(t) else "%.3f" % t  # noqa: E731
    print("%-*s %6s %7s %11s %11s %11s" % (width, "planner", "runs", "exact", "median [s]", "90 % [s]", "95 % [s]"))
    for label in order:
        ts = sorted(times[label])
        if not ts:
            continue
        solved = sum(math.isfinite(t) for t in ts)
        print("%-*s %6d %7d %11s %11s %11s" % (width, label, len(ts), solved, fmt(quantile(ts, 0.5)),
                                                fmt(quantile(ts, 0.9)), fmt(quantile(ts, 0.95))))
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if len(sys.argv) > 1 else 2)
    sys.exit(main(sys.argv[1:]))
