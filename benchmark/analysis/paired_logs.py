#!/usr/bin/python3
"""Every planner of a set of mcoa_benchmark logs against one of them, paired by scenario and seed:
success, the mean cost (on a grid the length over the log's exact optimum when it has one; a
failure at twice the largest cost of the set), the pairs where the planner is lower / higher than
the reference, and the two-sided Wilcoxon signed-rank p (not adjusted; NaN below 6 pairs). Each
run is scored as objective_study.py scores it (the optimisers' returned path, the better of
returned and simplified for OMPL's planners, success with every hard limit met), over every log
found below the folders given, so the logs should share one time limit.

    build/benchmark/mcoa_benchmark --scenario W --planners MCOA,STOMP,... --runs R --seed 1 \\
        --budget time --time T --no-db -q --out DIR/W      # one folder per world
    /usr/bin/python3 benchmark/analysis/paired_logs.py DIR [DIR ...] [--ref MCOA]"""
import argparse
import glob
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_tables  # noqa: E402
import objective_study as study  # noqa: E402


def load(folders):
    runs = []
    for folder in folders:
        for path in sorted(glob.glob(os.path.join(folder, "**", "*.log"), recursive=True)):
            e = bench_tables.from_log(path)
            scen = e.params.get("scenario", "?")
            optimum = bench_tables.as_float(e.params.get("optimum", "nan"))  # grids: the cost over it
            scale = optimum if math.isfinite(optimum) and optimum > 0 else 1.0
            for label in e.planners:
                runs += [study.Run("time", "", scen, 0.0, label, r, scale) for r in e.runs[label]]
    return runs


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folders", nargs="+", help="folders holding mcoa_benchmark logs (searched recursively)")
    ap.add_argument("--ref", default="MCOA", help="the reference planner's label (default MCOA)")
    args = ap.parse_args()
    runs = load(args.folders)
    if not runs:
        sys.exit("paired_logs.py: no mcoa_benchmark log found below " + ", ".join(args.folders))
    pen = study.penalised(runs)
    if args.ref not in pen:
        sys.exit(f"paired_logs.py: no planner '{args.ref}' in the logs (planners: {', '.join(pen)})")
    ok = {}
    for r in runs:
        ok[r.label] = ok.get(r.label, 0) + (1 if r.ok else 0)
    ref = pen[args.ref]
    print("| planner | success | mean cost | lower / higher than " + args.ref + " | p |")
    print("|---|---:|---:|---:|---:|")
    for label in pen:
        keys = sorted(set(pen[label]) & set(ref))
        lower = sum(pen[label][k] < ref[k] for k in keys)
        higher = sum(pen[label][k] > ref[k] for k in keys)
        mean, _, p = study.paired_test(pen[label], ref)
        shown = "-" if label == args.ref or math.isnan(p) else f"{p:.2g}"
        print(f"| {label} | {ok[label]}/{len(pen[label])} | {mean:.6g} | {lower} / {higher} | {shown} |")


if __name__ == "__main__":
    main()
