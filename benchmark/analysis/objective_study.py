#!/usr/bin/python3
"""Report of the path-objective study (benchmark/experiments/objective-study.sh, issue 25).

    /usr/bin/python3 benchmark/analysis/objective_study.py --out results/objective-study \\
        [--timing FILE] [--results benchmark/RESULTS.md] [--figures docs/images] [--quick]

Reads OUT/{time,evals}/OBJECTIVE/*.log (mcoa_benchmark logs) and writes OUT/objective-study.md
(and, with --results, replaces the block between the objective-study markers of that file).

Per run, the path scored is the planner's own path (`raw`) for the optimisers of this library,
and for OMPL's planners the better of their raw path and the copy OMPL's PathSimplifier made
(`kept`) on the true objective (a user of OMPL simplifies; taking the better can only help them).
A run succeeds when its solution is exact, passes the independent re-check and meets every hard
limit. Costs are normalised per scenario: the true objective's cost divided by the length of the
world's exact shortest path (grids) or by 1 (the UAV world, its J1..J3 units). A failed run
counts as twice the largest normalised cost of its cell (scenario class, objective, limit), so it
ranks below every success; means over runs use the same rule (say so where they are shown).

Verdicts: MCOA against the best OMPL planner of the cell (the lowest mean), the paired Wilcoxon
signed-rank test over (scenario, seed), two-sided, Holm's correction over every test of the
report; "20 % better" means MCOA's mean is at most 0.8 of the peer's. MCOA against CMA-ES and
STOMP in the same pipeline from the same first path likewise."""
import argparse
import glob
import math
import os
import shutil
import sys
import warnings

import numpy as np
from scipy.stats import wilcoxon

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_tables  # noqa: E402

BEGIN = "<!-- BEGIN benchmark/experiments/objective-study.sh -->"
END = "<!-- END benchmark/experiments/objective-study.sh -->"
REF = "MCOA"
OMPL = {"InformedRRTstar", "BITstar", "kBITstar", "AITstar", "RRTstar", "DubinsRRTstar", "OwenRRTstar", "OwenBITstar"}
CLASSES = ("random", "game", "uav", "fresh-uav")


def scenario_class(scenario):
    base = os.path.basename(scenario)
    if base.startswith("random-"):
        return "random"
    if base.startswith("hog2-"):
        return "game"
    if base.startswith("fresh-uav-"):  # benchmark/experiments/uav_worlds.py
        return "fresh-uav"
    if base.endswith(".yaml") or base == "uav":
        return "uav"
    return "other"


def base_name(label):
    return label.split("(")[0]


def success(r, kind):
    within = r.get(f"{kind}_within_limits", 1.0)
    return (r.get("solved", 0) == 1 and r.get("approximate_solution", 0) != 1 and r.get(f"{kind}_correct", 0) == 1
            and within != 0 and math.isfinite(r.get(f"{kind}_cost", math.nan)))


def chosen(label, r):
    """The path kind scored: raw for the optimisers, the better of raw and kept for OMPL's."""
    if base_name(label) not in OMPL or not success(r, "kept"):
        return "raw"
    if not success(r, "raw") or r["kept_cost"] < r["raw_cost"]:
        return "kept"
    return "raw"


class Run:
    def __init__(self, part, obj, scen, limit, label, r, scale):
        self.part, self.obj, self.scen, self.limit, self.label = part, obj, scen, limit, label
        self.cls = scenario_class(scen)
        self.seed = int(r.get("seed", 0))
        kind = chosen(label, r)
        self.ok = success(r, kind)
        self.cost = r[f"{kind}_cost"] / scale if self.ok else math.inf
        self.terms = {k[len(kind) + 6:]: v for k, v in r.items() if k.startswith(f"{kind}_term_")}
        self.metrics = {m: r.get(f"{kind}_{m}", math.nan) for m in ("length", "max_curvature", "aol", "min_clearance")}


def load(out, part):
    runs = []
    for path in sorted(glob.glob(os.path.join(out, part, "*", "*.log"))):
        e = bench_tables.from_log(path)
        obj = os.path.basename(os.path.dirname(path))
        scen = e.params.get("scenario", "?")
        optimum = bench_tables.as_float(e.params.get("optimum", "nan"))
        scale = optimum if math.isfinite(optimum) and optimum > 0 else 1.0
        limit = float(e.params["time_limit"]) if part == "time" else 0.0
        for label in e.planners:
            for r in e.runs[label]:
                runs.append(Run(part, obj, scen, limit, label, r, scale))
    return runs


def penalised(cell):
    """{label: {(scen, seed): cost}}, a failure at twice the cell's largest finite cost."""
    finite = [x.cost for x in cell if math.isfinite(x.cost)]
    worst = 2.0 * max(finite) if finite else math.nan  # no success at all: nothing to rank
    out = {}
    for x in cell:
        out.setdefault(x.label, {})[(x.scen, x.seed)] = x.cost if math.isfinite(x.cost) else worst
    return out


def paired_test(a, b):
    """(mean of a, mean of b, p) over the keys both have; p NaN below 6 pairs."""
    keys = sorted(set(a) & set(b))
    if not keys:
        return math.nan, math.nan, math.nan
    x, y = np.array([a[k] for k in keys]), np.array([b[k] for k in keys])
    if np.isnan(x).any() or np.isnan(y).any():
        return math.nan, math.nan, math.nan
    if len(keys) < 6 or np.all(x == y):
        return float(x.mean()), float(y.mean()), (1.0 if np.all(x == y) else math.nan)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return float(x.mean()), float(y.mean()), float(wilcoxon(x, y).pvalue)


def holm(pvalues):
    """Holm's step-down adjustment of a list of p-values (NaN stays NaN)."""
    idx = [i for i, p in enumerate(pvalues) if not math.isnan(p)]
    order = sorted(idx, key=lambda i: pvalues[i])
    adj, running = list(pvalues), 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (len(order) - rank) * pvalues[i]))
        adj[i] = running
    return adj


def fmt(v, d=4):
    return bench_tables.fmt(v, d)


def fmt_p(p):
    if p is None or math.isnan(p):
        return "-"
    return f"{p:.2g}" if p >= 1e-4 else f"{p:.1e}"


def cells(runs):
    """{(obj, cls, limit): [runs]}."""
    out = {}
    for x in runs:
        out.setdefault((x.obj, x.cls, x.limit), []).append(x)
    return out


def order_of(labels):
    seen = []
    for label in labels:
        if label not in seen:
            seen.append(label)
    ref = [l for l in seen if l == REF]
    opt = [l for l in seen if base_name(l) not in OMPL and l != REF]
    return ref + sorted(opt, key=lambda l: ("warm_start=off" in l, l)) + sorted(l for l in seen if base_name(l) in OMPL)


def mean_of(values):
    v = [x for x in values if isinstance(x, float) and math.isfinite(x)]
    return float(np.mean(v)) if v else math.nan


def planner_table(cell, title):
    pen = penalised(cell)
    labels = order_of([x.label for x in cell])
    terms = sorted({t for x in cell for t in x.terms})
    head = ["planner", "success", "mean cost (failures penalised)", "mean cost of successes"] + \
        [f"term {t}" for t in terms] + ["length", "max curvature", "AOL", "min clearance"]
    lines = [f"#### {title}", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for label in labels:
        mine = [x for x in cell if x.label == label]
        good = [x for x in mine if x.ok]
        row = [label, f"{len(good)}/{len(mine)}", fmt(mean_of(list(pen[label].values()))),
               fmt(mean_of([x.cost for x in good]))]
        row += [fmt(mean_of([x.terms.get(t, math.nan) for x in good])) for t in terms]
        row += [fmt(mean_of([x.metrics[m] for x in good])) for m in ("length", "max_curvature", "aol", "min_clearance")]
        lines.append("| " + " | ".join(row) + " |")
    return lines + [""]


def best_ompl(pen):
    peers = [l for l in pen if base_name(l) in OMPL]
    if not peers:
        return None
    return min(peers, key=lambda l: mean_of(list(pen[l].values())))


def verdicts(time_cells):
    """[(obj, cls, limit, mcoa mean, peer, peer mean, ratio, p, success mcoa, success peer)] and the
    MCOA-vs-CMAES/STOMP rows [(obj, cls, limit, other, mcoa mean, other mean, p)]."""
    vs_peer, vs_opt = [], []
    for (obj, cls, limit), cell in sorted(time_cells.items()):
        pen = penalised(cell)
        if REF not in pen:
            continue
        peer = best_ompl(pen)
        rate = lambda label: f"{sum(x.ok for x in cell if x.label == label)}/{sum(x.label == label for x in cell)}"
        if peer:
            a, b, p = paired_test(pen[REF], pen[peer])
            vs_peer.append([obj, cls, limit, a, peer, b, a / b if b else math.nan, p, rate(REF), rate(peer)])
        for other in ("CMAES", "STOMP"):
            if other in pen:
                a, b, p = paired_test(pen[REF], pen[other])
                vs_opt.append([obj, cls, limit, other, a, b, p])
    return vs_peer, vs_opt


def verdict_lines(vs_peer, vs_opt):
    adj = holm([r[7] for r in vs_peer] + [r[6] for r in vs_opt])
    lines = ["### MCOA against the best OMPL planner of each cell", "",
             "Mean normalised cost (failures penalised as above), paired by (scenario, seed); p: two-sided "
             "Wilcoxon signed-rank, Holm-adjusted over every test of this section and the next. Goal: ratio "
             "<= 0.8 at 1 s and 5 s with p < 0.01, < 1 at 0.1 s.", "",
             "| objective | class | limit | MCOA | best OMPL | its cost | ratio | p (Holm) | success MCOA | success peer | goal |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r, p in zip(vs_peer, adj[:len(vs_peer)]):
        obj, cls, limit, a, peer, b, ratio, _, sa, sb = r
        need = 1.0 if limit < 0.5 else 0.8
        goal = "met" if ratio <= need and (limit < 0.5 or p < 0.01) and ratio < 1 else "not met"
        lines.append(f"| {obj} | {cls} | {limit:g} s | {fmt(a)} | {peer} | {fmt(b)} | {fmt(ratio, 3)} | {fmt_p(p)} | "
                     f"{sa} | {sb} | {goal} |")
    lines += ["", "### MCOA against CMA-ES and STOMP (same pipeline, same first path)", "",
              "| objective | class | limit | other | MCOA | other's | ratio | p (Holm) | better |",
              "|---|---|---|---|---|---|---|---|---|"]
    for r, p in zip(vs_opt, adj[len(vs_peer):]):
        obj, cls, limit, other, a, b, _ = r
        better = "tie" if math.isnan(p) or p >= 0.01 else ("MCOA" if a < b else other)
        lines.append(f"| {obj} | {cls} | {limit:g} s | {other} | {fmt(a)} | {fmt(b)} | {fmt(a / b if b else math.nan, 3)} "
                     f"| {fmt_p(p)} | {better} |")
    return lines + [""]


def is_ompl(label):
    """OMPL's planners (dashed in the plots): RRT*, BIT*, AIT* and the curved-space ones."""
    return label.endswith("star") or label.startswith(("Dubins", "Owen"))


def anytime_plots(time_cells, out):
    """One PNG per objective: median normalised cost of the successful runs against the limit."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    files = []
    for obj in sorted({k[0] for k in time_cells}):
        classes = [c for c in CLASSES if any(k[0] == obj and k[1] == c for k in time_cells)]
        fig, axes = plt.subplots(1, len(classes), figsize=(5 * len(classes), 3.6), squeeze=False)
        for ax, cls in zip(axes[0], classes):
            keys = sorted(k for k in time_cells if k[0] == obj and k[1] == cls)
            labels = order_of([x.label for k in keys for x in time_cells[k] if "warm_start=off" not in x.label])
            colours = plt.get_cmap("tab20").colors
            for i, label in enumerate(labels):
                xs, ys = [], []
                for k in keys:
                    c = [x.cost for x in time_cells[k] if x.label == label and x.ok]
                    if c:
                        xs.append(k[2])
                        ys.append(float(np.median(c)))
                if xs:
                    ax.plot(xs, ys, marker="o", lw=2.2 if label == REF else 1.0, label=label,
                            color=colours[2 * i % 20 + 2 * i // 20 % 2], ls="--" if is_ompl(label) else "-")
            ax.set_xscale("log")
            ax.set_xlabel("time limit (s)")
            ax.set_ylabel("median cost" if cls.endswith("uav") else "median cost / shortest path")
            ax.set_title(f"{obj}: {cls}")
        if axes[0][-1].get_legend_handles_labels()[0]:
            axes[0][-1].legend(fontsize=6, loc="upper right")
        fig.tight_layout()
        path = os.path.join(out, f"anytime-{obj}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        files.append(path)
    return files


def evals_lines(runs):
    if not runs:
        return []
    lines = ["### Equal evaluations (the optimisers seeded from the planner's first path)", ""]
    for key, cell in sorted(cells(runs).items()):
        obj, cls, _ = key
        pen = penalised(cell)
        lines += [f"{obj}, {cls}: mean normalised cost (failures penalised), success, p against MCOA (Wilcoxon, "
                  "not adjusted)", "", "| planner | mean | success | p vs MCOA |", "|---|---|---|---|"]
        for label in order_of(list(pen)):
            _, _, p = paired_test(pen[REF], pen[label]) if REF in pen and label != REF else (0, 0, math.nan)
            good = sum(x.ok for x in cell if x.label == label)
            lines.append(f"| {label} | {fmt(mean_of(list(pen[label].values())))} | {good}/{len(pen[label])} | {fmt_p(p)} |")
        lines.append("")
    return lines


def report(out, timing, quick, figures):
    time_runs, eval_runs = load(out, "time"), load(out, "evals")
    time_cells = cells(time_runs)
    lines = [BEGIN, "", "## Path objectives (issue 25)" + (" -- quick smoke run" if quick else ""), ""]
    if timing and os.path.exists(timing):
        lines += ["Command and cost: " + open(timing).read().strip(), ""]
    scen = sorted({x.scen for x in time_runs + eval_runs})
    lines += [f"Scenarios: {len(scen)} ({', '.join(os.path.basename(s) for s in scen)}). Cost: the true objective "
              "of each run's path divided by the exact shortest path's length (grids) or as is (UAV); OMPL's "
              "planners scored on the better of their raw and PathSimplifier path. Objectives: docs/objectives.md.",
              ""]
    vs_peer, vs_opt = verdicts(time_cells)
    lines += verdict_lines(vs_peer, vs_opt)
    for f in anytime_plots(time_cells, out):
        name = os.path.basename(f)
        if figures:
            os.makedirs(figures, exist_ok=True)
            shutil.copyfile(f, os.path.join(figures, "objective-study-" + name))
            lines += [f"![{name}](../docs/images/objective-study-{name})" if figures.endswith("docs/images")
                      else f"![{name}](objective-study-{name})", ""]
        else:
            lines += [f"Anytime plot (not committed): `{os.path.relpath(f, out)}` in the output folder.", ""]
    lines += ["### Every planner, per objective, class and limit", ""]
    for (obj, cls, limit), cell in sorted(time_cells.items()):
        lines += planner_table(cell, f"{obj}, {cls}, {limit:g} s")
    lines += evals_lines(eval_runs)
    return lines + [END]


def replace_block(path, lines):
    text = open(path).read() if os.path.exists(path) else ""
    block = "\n".join(lines)
    if BEGIN in text and END in text:
        head, rest = text.split(BEGIN, 1)
        text = head + block + rest.split(END, 1)[1]
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    with open(path, "w") as f:
        f.write(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--timing")
    ap.add_argument("--results")
    ap.add_argument("--figures")
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    lines = report(a.out, a.timing, a.quick, a.figures)
    with open(os.path.join(a.out, "objective-study.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    if a.results:
        replace_block(a.results, lines)


if __name__ == "__main__":
    main()
