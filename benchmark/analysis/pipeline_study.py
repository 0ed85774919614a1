#!/usr/bin/python3
"""Tables of the planner-identity study (issue 24): the MCOA planner (the optimizer's own search),
the portfolio (MCOA+InformedRRTstar+SerialPRMstar), the null optimizer in each, and OMPL's planners,
from the mcoa_benchmark logs that benchmark/experiments/route-study.sh wrote.

    ROUTE_MAP_SEED=S ROUTE_PLANNERS=... benchmark/experiments/route-study.sh --parts main --limits "0.1 1" --out DIR
    /usr/bin/python3 benchmark/analysis/pipeline_study.py --out DIR [--out RERUN ...] [--md FILE]

The score of a run is its "kept" path: OMPL's simplification of the returned path (simplifyMax,
what simplifySolution() does) when simplifyMax calls it valid, it is correct and it costs no more,
else the returned path; grids: its length over the exact optimum, the UAV world: the full
objective J1..J4. Success (an exact solution that passes the independent re-check) is reported apart from
the score; scores are compared over the pairs (same scenario and seed) both planners solved:
means over the pairs, the pairs where the reference is better / worse, and the two-sided
Wilcoxon signed-rank p (scipy.stats.wilcoxon; '-' below 6 pairs)."""
import argparse
import glob
import math
import os
import sys
import warnings
from collections import Counter, defaultdict

import numpy as np
from scipy.stats import wilcoxon

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_tables  # noqa: E402
import ompl_log  # noqa: E402
from route_study import map_class  # noqa: E402

REF = "MCOA"


def score_key(kind):
    return "kept_optimum_ratio" if kind == "grid" else "kept_cost"


def load(outs):
    """{(class, limit): {label: {(scenario, seed): run}}} and the stop reasons per (class, limit, label),
    over the studies' folders in order: a planner of a later folder replaces the same planner of an
    earlier one (a rerun of some planners on the same maps and seeds)."""
    runs = defaultdict(lambda: defaultdict(dict))
    reasons = defaultdict(Counter)
    for out in outs:
        later = defaultdict(lambda: defaultdict(dict))
        later_reasons = defaultdict(Counter)
        load_one(out, later, later_reasons)
        for key, table in later.items():
            for label, by in table.items():
                runs[key][label] = by
        for key, counts in later_reasons.items():
            reasons[key] = counts
    return runs, reasons


def load_one(out, runs, reasons):
    for path in sorted(glob.glob(os.path.join(out, "main", "*.log"))):
        e = bench_tables.from_log(path)
        scen, kind = e.params.get("scenario", "?"), e.params.get("scenario_kind", "?")
        cls = "uav" if kind == "uav" else map_class(scen)
        limit = float(e.params["time_limit"])
        for label in e.planners:
            for r in e.runs[label]:
                r["kind"] = kind
                # By the map file's name: a rerun regenerates the same maps in its own folder.
                runs[(cls, limit)][label][(os.path.basename(scen), int(r.get("seed", 0)))] = r
        for p in ompl_log.read(path).planners:
            for r in p.runs:
                reasons[(cls, limit, p.label)][r.get("stop reason VARCHAR(64)", "-")] += 1


def solved(r):
    return r.get("solved", 0) == 1 and r.get("raw_correct", 0) == 1


def score(r):
    return r.get(score_key(r["kind"]), math.nan)


def pairs(a, b):
    keys = sorted(k for k in set(a) & set(b) if solved(a[k]) and solved(b[k]))
    return np.array([score(a[k]) for k in keys]), np.array([score(b[k]) for k in keys])


def signed_rank(x, y):
    if len(x) < 6:
        return math.nan
    if np.all(x == y):
        return 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return float(wilcoxon(x, y).pvalue)


def fmt(v, d=4):
    if isinstance(v, float) and math.isfinite(v) and abs(v) >= 100:
        return f"{v:.1f}"  # the UAV world's costs
    return bench_tables.fmt(v, d)


def fmt_p(p):
    if p is None or math.isnan(p):
        return "-"
    return f"{p:.2g}" if p >= 1e-4 else f"{p:.1e}"


def mean_of(runs, key):
    v = [r.get(key, math.nan) for r in runs if solved(r)]
    v = [x for x in v if math.isfinite(x)]
    return float(np.mean(v)) if v else math.nan


def overview(runs):
    lines = ["### Success and score", "",
             "| class | limit | planner | solved | mean kept | mean raw | mean simplified (OMPL's, as it is) |",
             "|---|---:|---|---:|---:|---:|---:|"]
    for (cls, limit) in sorted(runs):
        for label, by in runs[(cls, limit)].items():
            rs = list(by.values())
            kind = rs[0]["kind"]
            raw = "raw_optimum_ratio" if kind == "grid" else "raw_cost"
            simp = "simplified_optimum_ratio" if kind == "grid" else "simplified_cost"
            d = 4 if kind == "grid" else 1
            lines.append(f"| {cls} | {limit:g} | {label} | {sum(solved(r) for r in rs)}/{len(rs)} | "
                         f"{fmt(mean_of(rs, score_key(kind)), d)} | {fmt(mean_of(rs, raw), d)} | "
                         f"{fmt(mean_of(rs, simp), d)} |")
    return lines + [""]


def against(runs, ref=REF):
    lines = [f"### {ref} against each planner (kept score, pairs both solved)", "",
             f"| class | limit | planner | pairs | mean {ref} / other | {ref} better / worse | p |",
             "|---|---:|---|---:|---:|---:|---:|"]
    for (cls, limit) in sorted(runs):
        table = runs[(cls, limit)]
        if ref not in table:
            continue
        for label, by in table.items():
            if label == ref:
                continue
            x, y = pairs(table[ref], by)
            d = 5 if cls != "uav" else 1
            means = f"{fmt(float(np.mean(x)), d)} / {fmt(float(np.mean(y)), d)}" if len(x) else "-"
            lines.append(f"| {cls} | {limit:g} | {label} | {len(x)} | {means} | "
                         f"{int(np.sum(x < y))} / {int(np.sum(x > y))} | {fmt_p(signed_rank(x, y))} |")
    return lines + [""]


def spending(runs, reasons):
    lines = ["### What the metaheuristic planners spend", "",
             "| class | limit | planner | first-path planners' share | co-planners' share | evaluations | "
             "optimizer's gain | routes | own path over its simplification (mean / worst) | stop reasons |",
             "|---|---:|---|---:|---:|---:|---:|---:|---:|---|"]
    for (cls, limit) in sorted(runs):
        for label, by in runs[(cls, limit)].items():
            rs = [r for r in by.values() if "evaluations" in r]
            if not rs:
                continue
            share = lambda k: np.mean([r.get(k, 0.0) / max(r.get("time", limit), 1e-9) for r in rs])  # noqa: E731
            over = [score_key_raw(r) / score(r) - 1.0 for r in rs if solved(r) and score(r) > 0]
            why = ", ".join(f"{k} {v}" for k, v in reasons[(cls, limit, label)].most_common())
            lines.append(f"| {cls} | {limit:g} | {label} | {share('first_path_time'):.2f} | "
                         f"{share('co_planner_time'):.2f} | {np.mean([r['evaluations'] for r in rs]):.0f} | "
                         f"{fmt(mean_of(rs, 'gain_optimizer'), 4)} | {np.mean([r.get('routes', 0) for r in rs]):.1f} | "
                         f"{100 * np.mean(over):.2f} % / {100 * np.max(over):.2f} % | {why} |")
    return lines + [""]


def score_key_raw(r):
    return r.get("raw_optimum_ratio" if r["kind"] == "grid" else "raw_cost", math.nan)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, action="append",
                    help="the route study's output folder (its main/ logs); repeat for reruns of some planners")
    ap.add_argument("--md", help="write the tables here (default OUT/pipeline-study.md)")
    ap.add_argument("--ref", default=REF, help="the reference planner of the paired table")
    args = ap.parse_args()
    runs, reasons = load(args.out)
    if not runs:
        sys.exit(f"pipeline_study.py: no logs in {', '.join(args.out)} (their main/ folders)")
    lines = ["## Planner identity study", ""] + overview(runs) + against(runs, args.ref) + spending(runs, reasons)
    md = args.md or os.path.join(args.out[-1], "pipeline-study.md")
    with open(md, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"pipeline_study.py: {md}")


if __name__ == "__main__":
    main()
