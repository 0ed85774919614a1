#!/usr/bin/python3
"""Markdown tables and PNG plots from mcoa_benchmark results (the merged .log files, or the
SQLite .db that ompl_benchmark_statistics built from them).

    /usr/bin/python3 benchmark/analysis/bench_tables.py results/grid20/grid20-paper.log [more.log ...] \\
        [--ref MCOA] [--cost raw|simplified] [--plots DIR] [--title TEXT] > table.md

Per planner: success (exact solution whose path passes the independent fine-resolution
re-check), mean / best / worst / standard deviation of the path cost over successful runs,
path length, for grids the ratio to the exact optimum, time, time to first solution,
evaluations, minimum clearance, summed turning angle, waypoints, "correct" rates, and the
two-sided Wilcoxon rank-sum p-value (scipy.stats.ranksums) of the reference planner (MCOA)
against each other one on the per-run cost, a failed run counting as +infinity (worst rank).
The cost shown is the raw one (the planner's path as returned) unless --cost simplified; the
table says which.

Plots (--plots DIR): convergence of the best cost against time and against evaluations (median
and quartiles over runs), box plots of the final cost, and the best path of each planner on
the map (from the *.paths.jsonl and *.world.json files beside the log)."""
import argparse
import json
import math
import os
import sqlite3
import sys

import numpy as np
from scipy.stats import ranksums

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ompl_log  # noqa: E402


def norm(prop):
    """'raw cost REAL' -> 'raw_cost' (the database's column name)."""
    return "_".join(prop.split()[:-1])


class Experiment:
    def __init__(self):
        self.name = ""
        self.params = {}
        self.planners = []   # labels, in order
        self.runs = {}       # label -> list of dicts column -> float or None
        self.progress = {}   # label -> list (per run) of dicts column -> np.array
        self.source = ""


def as_float(text):
    """A log's value as a float; NaN for a missing or non-numeric one (the other scripts use it too)."""
    try:
        v = float(text)
        return v
    except (TypeError, ValueError):
        return math.nan


def from_log(path):
    log = ompl_log.read(path)
    e = Experiment()
    e.name, e.source = log.experiment, path
    e.params = {k.split(" ")[0]: v for k, v in log.params}
    e.params["time_limit"] = log.max_time
    for p in log.planners:
        e.planners.append(p.label)
        e.runs[p.label] = [{norm(k): as_float(v) for k, v in run.items()} for run in p.runs]
        series = []
        if p.progress_names:
            names = [norm(n) for n in p.progress_names]
            for samples in p.progress:
                cols = {n: np.array([as_float(s[i]) if i < len(s) else math.nan for s in samples])
                        for i, n in enumerate(names)}
                series.append(cols)
        e.progress[p.label] = series
    return e


def from_db(path):
    if not os.path.isfile(path):  # sqlite3 would create an empty database there
        raise FileNotFoundError(f"{path}: no such database")
    con = sqlite3.connect(path)
    c = con.cursor()
    exps = []
    for (eid, name, timelimit) in c.execute("SELECT id, name, timelimit FROM experiments").fetchall():
        e = Experiment()
        e.name, e.source = name, path
        cols = [r[1] for r in c.execute("PRAGMA table_info(experiments)").fetchall()]
        row = c.execute("SELECT * FROM experiments WHERE id=?", (eid,)).fetchone()
        e.params = {k: ("" if v is None else str(v)) for k, v in zip(cols, row)}
        e.params["time_limit"] = str(timelimit)
        rcols = [r[1] for r in c.execute("PRAGMA table_info(runs)").fetchall()]
        pcols = [r[1] for r in c.execute("PRAGMA table_info(progress)").fetchall()]
        for pid, pname in c.execute("SELECT DISTINCT plannerConfigs.id, plannerConfigs.name FROM runs JOIN "
                                    "plannerConfigs ON runs.plannerid = plannerConfigs.id WHERE experimentid=? "
                                    "ORDER BY plannerConfigs.id", (eid,)).fetchall():
            label = pname.replace("geometric_", "", 1)
            e.planners.append(label)
            runs, series = [], []
            for row in c.execute("SELECT * FROM runs WHERE experimentid=? AND plannerid=? ORDER BY id",
                                 (eid, pid)).fetchall():
                d = {k: (math.nan if v is None else as_float(v)) for k, v in zip(rcols, row)}
                runs.append(d)
                prog = c.execute("SELECT * FROM progress WHERE runid=? ORDER BY time", (d["id"],)).fetchall()
                series.append({k: np.array([as_float(r[i]) for r in prog]) for i, k in enumerate(pcols)})
            e.runs[label] = runs
            e.progress[label] = series
        exps.append(e)
    return exps


def load(paths):
    out = []
    for p in paths:
        out += from_db(p) if p.endswith(".db") else [from_log(p)]
    return out


def fmt(v, digits=4):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, float) and math.isinf(v):
        return "inf"
    if abs(v) >= 1e5 and abs(v) < 1e9 and digits >= 6:
        return f"{v:.0f}"
    if abs(v) >= 1e5 or (abs(v) < 1e-3 and v != 0):
        return f"{v:.3g}"
    return f"{v:.{digits}g}"


def success(run, cost_kind):
    return run.get("solved", 0) == 1 and run.get(f"{cost_kind}_correct", 0) == 1 and \
        math.isfinite(run.get(f"{cost_kind}_cost", math.nan))


def per_run_cost(runs, cost_kind):
    """Cost of every run, +inf for a failed run (for the rank-sum test)."""
    return np.array([r[f"{cost_kind}_cost"] if success(r, cost_kind) else math.inf for r in runs])


def pvalue(a, b):
    if len(a) == 0 or len(b) == 0:
        return math.nan
    if np.all(a == a[0]) and np.all(b == b[0]) and a[0] == b[0]:
        return 1.0
    fa, fb = a.copy(), b.copy()
    big = np.nanmax(np.concatenate([x[np.isfinite(x)] for x in (fa, fb)] + [np.array([0.0])])) * 10 + 1
    fa[~np.isfinite(fa)] = big  # ranksums needs finite values: failures rank worst, tied
    fb[~np.isfinite(fb)] = big
    return float(ranksums(fa, fb).pvalue)


def stats(values):
    v = np.array([x for x in values if math.isfinite(x)])
    if len(v) == 0:
        return (math.nan,) * 4
    return float(v.mean()), float(v.min()), float(v.max()), float(v.std(ddof=1)) if len(v) > 1 else 0.0


def mean_of(runs, key, only=None):
    v = [r.get(key, math.nan) for r in runs if only is None or only(r)]
    v = [x for x in v if math.isfinite(x)]
    return float(np.mean(v)) if v else math.nan


def cost_table(e, ref, cost_kind, grid):
    lines = []
    head = ["Planner", "runs", "success", f"{cost_kind} cost mean", "best", "worst", "std"]
    other = "simplified" if cost_kind == "raw" else "raw"
    head += [f"{other} cost mean"]
    if grid:
        head += [f"ratio to optimum mean ({cost_kind})", "best", "worst"]
    head += [f"p ({ref} vs)"]
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|" + "---|" * len(head))
    refcost = per_run_cost(e.runs[ref], cost_kind) if ref in e.runs else None
    for label in e.planners:
        runs = e.runs[label]
        ok = [r for r in runs if success(r, cost_kind)]
        m, b, w, s = stats([r[f"{cost_kind}_cost"] for r in ok])
        row = [label, str(len(runs)), f"{100.0 * len(ok) / max(1, len(runs)):.0f}%", fmt(m), fmt(b), fmt(w), fmt(s)]
        row += [fmt(mean_of(ok, f"{other}_cost"))]
        if grid:
            rm, rb, rw, _ = stats([r.get(f"{cost_kind}_optimum_ratio", math.nan) for r in ok])
            row += [fmt(rm), fmt(rb), fmt(rw)]
        if refcost is None or label == ref:
            row.append("-")
        else:
            row.append(fmt(pvalue(refcost, per_run_cost(runs, cost_kind)), 3))
        lines.append("| " + " | ".join(row) + " |")
    return lines


def quality_table(e, cost_kind):
    head = ["Planner", "time s", "first solution s", "evaluations", "iterations", f"min clearance ({cost_kind})",
            f"turning deg ({cost_kind})", f"waypoints ({cost_kind})", "correct raw", "correct simplified",
            "length raw", "length simplified"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for label in e.planners:
        runs = e.runs[label]
        solved = [r for r in runs if r.get("solved", 0) == 1]
        ok = [r for r in runs if success(r, cost_kind)]
        n = max(1, len(solved))
        row = [label, fmt(mean_of(runs, "time")), fmt(mean_of(solved, "first_solution_time")),
               fmt(mean_of(runs, "evaluations"), 6), fmt(mean_of(runs, "iterations"), 6),
               fmt(mean_of(ok, f"{cost_kind}_min_clearance")), fmt(mean_of(ok, f"{cost_kind}_turning_angle")),
               fmt(mean_of(ok, f"{cost_kind}_waypoints")),
               f"{100.0 * sum(r.get('raw_correct', 0) == 1 for r in solved) / n:.0f}%" if solved else "-",
               f"{100.0 * sum(r.get('simplified_correct', 0) == 1 for r in solved) / n:.0f}%" if solved else "-",
               fmt(mean_of(ok, "raw_length")), fmt(mean_of(ok, "simplified_length"))]
        lines.append("| " + " | ".join(row) + " |")
    return lines


def summary_rows(e, ref, cost_kind):
    """(label, success rate, mean cost, p) per planner, for the plain summary."""
    out = []
    refcost = per_run_cost(e.runs[ref], cost_kind) if ref in e.runs else None
    for label in e.planners:
        runs = e.runs[label]
        ok = [r for r in runs if success(r, cost_kind)]
        m = stats([r[f"{cost_kind}_cost"] for r in ok])[0]
        p = math.nan if refcost is None or label == ref else pvalue(refcost, per_run_cost(runs, cost_kind))
        out.append((label, len(ok) / max(1, len(runs)), m, p))
    return out


# ----------------------------------------------------------------------------- plots

def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def step_resample(x, y, grid):
    """Best-so-far y at each grid point (NaN before the first finite sample)."""
    out = np.full(len(grid), math.nan)
    order = np.argsort(x)
    x, y = x[order], y[order]
    best = math.inf
    j = 0
    for i, g in enumerate(grid):
        while j < len(x) and x[j] <= g:
            if math.isfinite(y[j]):
                best = min(best, y[j])
            j += 1
        out[i] = best if math.isfinite(best) else math.nan
    return out


def convergence_plot(e, xkey, path, title):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    drawn = 0
    for label in e.planners:
        series = [s for s in e.progress.get(label, []) if xkey in s and "best_cost" in s and len(s[xkey]) > 0]
        if not series:
            continue
        xmax = max(float(np.nanmax(s[xkey])) for s in series)
        if not math.isfinite(xmax) or xmax <= 0:
            continue
        grid = np.linspace(0, xmax, 200)
        Y = np.array([step_resample(s[xkey], s["best_cost"], grid) for s in series])
        with np.errstate(all="ignore"):
            Yi = np.where(np.isnan(Y), np.inf, Y)
            med = np.percentile(Yi, 50, axis=0)
            q1 = np.percentile(Yi, 25, axis=0)
            q3 = np.percentile(Yi, 75, axis=0)
        fin = np.isfinite(med)
        if not fin.any():
            continue
        line, = ax.plot(grid[fin], med[fin], label=label)
        band = np.isfinite(q3) & np.isfinite(q1)
        ax.fill_between(grid[band], q1[band], q3[band], color=line.get_color(), alpha=0.2)
        drawn += 1
    if drawn == 0:
        plt.close(fig)
        return False
    ax.set_xlabel("time (s)" if xkey == "time" else "evaluations")
    ax.set_ylabel("best cost (median, quartiles)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def box_plot(e, cost_kind, path, title):
    plt = _plt()
    data, labels = [], []
    for label in e.planners:
        v = [r[f"{cost_kind}_cost"] for r in e.runs[label] if success(r, cost_kind)]
        if v:
            data.append(v)
            labels.append(label)
    if not data:
        return False
    fig, ax = plt.subplots(figsize=(max(6, 0.6 * len(labels) + 2), 4.5))
    ax.boxplot(data)
    ax.set_xticks(range(1, len(labels) + 1))
    ax.set_xticklabels(labels, rotation=35, ha="right", fontsize=8)
    ax.set_ylabel(f"final {cost_kind} cost (successful runs)")
    ax.set_title(title)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def best_paths_plot(e, cost_kind, path, title):
    base = e.source[:-len(".log")] if e.source.endswith(".log") else None
    if base is None or not os.path.exists(base + ".paths.jsonl"):
        return False
    world_file = os.path.join(os.path.dirname(e.source), e.name + ".world.json")
    world = json.load(open(world_file)) if os.path.exists(world_file) else {}
    best = {}
    with open(base + ".paths.jsonl") as fh:
        for line in fh:
            r = json.loads(line)
            c = r.get(f"{cost_kind}_cost")
            if not r.get("exact") or c is None or not isinstance(c, (int, float)) or not math.isfinite(c):
                continue
            if r["planner"] not in best or c < best[r["planner"]][0]:
                best[r["planner"]] = (c, r[cost_kind])
    if not best:
        return False
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.5, 6))
    if world.get("kind") == "grid":
        rows = world["rows"]
        img = np.array([[1.0 if ch != "." else 0.0 for ch in row] for row in rows])
        ax.imshow(img, cmap="Greys", extent=(0, world["width"], world["height"], 0), vmin=0, vmax=1.5)
        if world.get("optimal_path"):
            op = np.array(world["optimal_path"])
            ax.plot(op[:, 0], op[:, 1], "k--", lw=2, label=f"optimum {world.get('optimum', 0):.4g}")
    else:
        terrain = world.get("terrain") or {}
        if terrain.get("height"):
            cs = ax.contourf(terrain["x"], terrain["y"], np.array(terrain["height"]), levels=12, cmap="terrain",
                             alpha=0.6)
            fig.colorbar(cs, ax=ax, shrink=0.7, label="terrain height")
        for t in world.get("threats", []):
            try:
                ax.add_patch(plt.Circle((t["x"], t["y"]), t["radius"], color="tab:red", alpha=0.3))
            except (KeyError, TypeError):
                pass
        ax.set_aspect("equal")
    for label in e.planners:
        if label in best:
            c, pts = best[label]
            pts = np.array(pts)
            if pts.ndim == 2 and pts.shape[1] >= 2:
                ax.plot(pts[:, 0], pts[:, 1], lw=1.2, label=f"{label} {c:.4g}")
    ax.set_title(title)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("inputs", nargs="+", help="merged .log files or .db databases")
    ap.add_argument("--ref", default="MCOA", help="reference planner of the rank-sum test")
    ap.add_argument("--cost", choices=["raw", "simplified"], default="raw")
    ap.add_argument("--plots", help="directory for the PNG plots")
    ap.add_argument("--title", help="heading of the tables (default: the experiment's name)")
    ap.add_argument("--no-quality", action="store_true", help="only the cost table")
    args = ap.parse_args()
    out = []
    try:
        experiments = load(args.inputs)
    except (OSError, ValueError, sqlite3.Error) as err:  # a missing, unreadable or malformed input
        sys.exit(f"bench_tables.py: {err}")
    for e in experiments:
        grid = e.params.get("scenario_kind", "") == "grid"
        out.append(f"**{args.title or e.name}** ({e.params.get('scenario', '?')}, budget "
                   f"{e.params.get('budget', '?')}, time limit {e.params.get('time_limit', '?')} s, "
                   f"{e.params.get('run_range', '?')} runs; cost shown: **{args.cost}**"
                   + (f"; exact optimum {fmt(as_float(e.params.get('optimum')), 6)}" if grid else "") + ")")
        out.append("")
        out += cost_table(e, args.ref, args.cost, grid)
        if not args.no_quality:
            out.append("")
            out += quality_table(e, args.cost)
        out.append("")
        if args.plots:
            os.makedirs(args.plots, exist_ok=True)
            pngs = []
            for kind, fn in (("time", lambda p: convergence_plot(e, "time", p, f"{e.name}: best cost vs time")),
                             ("evals", lambda p: convergence_plot(e, "evaluations", p,
                                                                  f"{e.name}: best cost vs evaluations")),
                             ("box", lambda p: box_plot(e, args.cost, p, f"{e.name}: final {args.cost} cost")),
                             ("paths", lambda p: best_paths_plot(e, args.cost, p, f"{e.name}: best path"))):
                p = os.path.join(args.plots, f"{e.name}-{kind}.png")
                if fn(p):
                    pngs.append(p)
            if pngs:
                out.append("Plots: " + ", ".join(f"`{p}`" for p in pngs))
                out.append("")
    print("\n".join(out))


if __name__ == "__main__":
    main()
