#!/usr/bin/python3
"""The paper's UAV figures (arXiv 2503.02700, Exp1) from what paper_uav writes:

    paper_uav --algorithms all --runs 30 --out runs.csv --history history.csv \\
              --paths paths.csv --world world.json
    /usr/bin/python3 scripts/plot/plot_paper_uav.py runs.csv --history history.csv \\
              --paths paths.csv --world world.json --out DIR [--algorithm MCOA] [--stem NAME]

Per budget found in runs.csv:
- DIR/STEM-BUDGET-paths.png: the best run of each --algorithm (default: MCOA, or the best run
  overall when MCOA is absent), its five UAV paths in a 3-D view of the terrain with the threat
  cylinders, and a top view (terrain contours, threats with their danger band). Needs --paths
  and --world.
- DIR/STEM-BUDGET-convergence.png: the best total cost against evaluations of every optimizer,
  median and quartiles over the runs, and the same for each UAV's cost in the best solution so
  far (the uav1.. columns of the history) in one panel per UAV (quartiles there only for up
  to 4 optimizers). A UAV's curve can rise: the best solution is the best sum. Needs --history.
STEM defaults to the name of runs.csv without its extension. benchmark/analysis/paper_uav_table.py
--plots calls convergence() for its plots; the paths figure is this script's."""
import argparse
import csv
import os
import sys
import warnings
from collections import OrderedDict, defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import uav_draw  # noqa: E402

REF_COLOR = "black"


def save(fig, path, dpi, small):
    """PNG; small: 256 colours (Pillow's octree quantizer, no dithering), about a quarter of
    the bytes and no visible change: for pictures that are committed."""
    fig.savefig(path, dpi=dpi)
    if small:
        from PIL import Image
        with Image.open(path) as im:
            q = im.convert("RGB").quantize(colors=256, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)
        q.save(path, optimize=True)


def load_runs(path):
    """budget -> label -> rows sorted by run."""
    data = OrderedDict()
    with open(path) as f:
        for row in csv.DictReader(f):
            data.setdefault(row["budget"], OrderedDict()).setdefault(row["algorithm"], []).append(row)
    for by_label in data.values():
        for rows in by_label.values():
            rows.sort(key=lambda r: int(r["run"]))
    return data


def load_history(path):
    """(budget, label) -> run -> (columns, array of rows [evaluations, best, uav1, ...])."""
    hist = defaultdict(lambda: defaultdict(list))
    with open(path) as f:
        reader = csv.DictReader(f)
        cols = ["best"] + [c for c in reader.fieldnames if c.startswith("uav")]
        for row in reader:
            hist[(row["budget"], row["algorithm"])][row["run"]].append(
                [float(row["evaluations"])] + [float(row[c]) if row[c] not in ("", "nan") else np.nan for c in cols])
    out = {}
    for key, runs in hist.items():
        out[key] = {r: np.array(sorted(v)) for r, v in runs.items()}
    return cols, out


def label_style(labels, ref):
    """The reference optimizer black and thick; the others tab10's ten colours (grey left out,
    it reads as black), solid, then dashed, then dotted."""
    colors = [c for i, c in enumerate(plt.get_cmap("tab10").colors) if i != 7]
    styles, k = {}, 0
    for label in labels:
        if label == ref:
            styles[label] = dict(color=REF_COLOR, lw=2.4, zorder=5)
        else:
            styles[label] = dict(color=colors[k % len(colors)], lw=1.4, ls=["-", "--", ":"][(k // len(colors)) % 3])
            k += 1
    return styles


def quartiles(runs, column, grid):
    """Median and quartiles over the runs of a step function (value after each history entry)
    sampled on grid (evaluations)."""
    Y = []
    for arr in runs.values():
        e, v = arr[:, 0], arr[:, column]
        idx = np.searchsorted(e, grid, side="right") - 1
        Y.append(np.where(idx >= 0, v[np.clip(idx, 0, None)], np.nan))
    Y = np.array(Y)
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)
        return np.nanpercentile(Y, 25, axis=0), np.nanmedian(Y, axis=0), np.nanpercentile(Y, 75, axis=0)


def convergence(runs_csv, history_csv, outdir, ref="MCOA", stem=None, dpi=100, small=False):
    """One PNG per budget: total cost, and one panel per UAV when the history has uav columns."""
    os.makedirs(outdir, exist_ok=True)
    stem = stem or os.path.splitext(os.path.basename(runs_csv))[0]
    data = load_runs(runs_csv)
    cols, hist = load_history(history_csv)
    made = []
    for budget, by_label in data.items():
        labels = [label for label in by_label if hist.get((budget, label))]
        if not labels:
            continue
        styles = label_style(labels, ref)
        npanels = len(cols)
        ncols = 1 if npanels == 1 else 3
        nrows = (npanels + ncols - 1) // ncols
        fig = plt.figure(figsize=(7.5, 5.6) if npanels == 1 else (16, 4.4 * nrows + 1.1), constrained_layout=True)
        gs = fig.add_gridspec(nrows + 1, ncols, height_ratios=[1] * nrows + [0.16 if npanels > 1 else 0.22])
        xmaxes = [max(a[-1, 0] for a in hist[(budget, label)].values()) for label in labels]
        logx = max(xmaxes) > 5 * min(xmaxes)  # e.g. HEOA's 2.5 M next to LEA's 1,000 evaluations
        handles = []
        # Quartile bands in every panel for a few optimizers; for more, only in the total's
        # (a dozen overlapping bands per UAV hide the medians).
        bands = lambda p: p == 0 or len(labels) <= 4  # noqa: E731
        for p, col in enumerate(cols):
            ax = fig.add_subplot(gs[p // ncols, p % ncols])
            finals = []
            for label, xmax in zip(labels, xmaxes):
                grid = np.geomspace(1, xmax, 300)
                q1, med, q3 = quartiles(hist[(budget, label)], 1 + p, grid)
                line, = ax.plot(grid, med, label=label, **styles[label])
                if bands(p):
                    ax.fill_between(grid, q1, q3, color=line.get_color(), alpha=0.12, lw=0)
                finals.append((q1[-1], med[-1]))
                if p == 0:
                    handles.append(line)
            ax.set_yscale("log")
            lo = [f[0] for f in finals if np.isfinite(f[0]) and f[0] > 0]
            hi = [f[1] for f in finals if np.isfinite(f[1]) and f[1] > 0]
            if lo and hi:
                # The first evaluations cost ~1e7 (collisions): zoom on where the runs end.
                ax.set_ylim(0.95 * min(lo), 1.6 * max(hi))
            if logx:
                ax.set_xscale("log")
            ax.set_xlabel("evaluations")
            if col == "best":
                ax.set_ylabel("best total cost (sum over the UAVs)")
                ax.set_title(f"total, budget {budget}")
            else:
                ax.set_ylabel(f"cost of UAV {col[3:]} in the best solution")
                ax.set_title(f"UAV {col[3:]}")
            ax.grid(alpha=0.3, which="both")
        lax = fig.add_subplot(gs[nrows, :])
        lax.axis("off")
        lax.legend(handles=handles, loc="center", ncol=min(len(handles), 8 if npanels > 1 else 4), fontsize=10,
                   frameon=False, title="median over the runs; band: quartiles" + ("" if bands(1) else " (total only)"))
        fig.suptitle(f"paper UAV cost, budget {budget}: convergence of every optimizer", fontsize=13)
        p = os.path.join(outdir, f"{stem}-{budget.replace('=', '')}-convergence.png")
        save(fig, p, dpi, small)
        plt.close(fig)
        made.append(p)
    return made


def load_paths(path):
    """(budget, label, run) -> [array (n, 3) of x, y, z_abs per UAV]."""
    pts = defaultdict(lambda: defaultdict(list))
    with open(path) as f:
        for row in csv.DictReader(f):
            pts[(row["budget"], row["algorithm"], row["run"])][int(row["uav"])].append(
                (int(row["point"]), float(row["x"]), float(row["y"]), float(row["z_abs"])))
    out = {}
    for key, uavs in pts.items():
        out[key] = [np.array([q[1:] for q in sorted(uavs[u])]) for u in sorted(uavs)]
    return out


def best_run(rows):
    return min(rows, key=lambda r: float(r["total"]))


def paths_figures(runs_csv, paths_csv, world_json, outdir, algorithms=None, ref="MCOA", stem=None, dpi=100,
                  small=False):
    import json
    os.makedirs(outdir, exist_ok=True)
    stem = stem or os.path.splitext(os.path.basename(runs_csv))[0]
    with open(world_json) as f:
        world = json.load(f)
    data = load_runs(runs_csv)
    paths = load_paths(paths_csv)
    made = []
    for budget, by_label in data.items():
        wanted = algorithms or ([ref] if ref in by_label else [])
        if not wanted:  # no reference optimizer: the best run of all
            wanted = [min(by_label, key=lambda a: float(best_run(by_label[a])["total"]))]
        for label in wanted:
            if label not in by_label:
                sys.exit(f"plot_paper_uav.py: no runs of '{label}' under budget {budget} in {runs_csv}")
            r = best_run(by_label[label])
            uavs = paths.get((budget, label, r["run"]))
            if not uavs:
                sys.exit(f"plot_paper_uav.py: {paths_csv} has no paths of {label} run {r['run']} ({budget})")
            names = [f"UAV {k + 1}" for k in range(len(uavs))]
            fig = plt.figure(figsize=(16, 7.2), constrained_layout=True)
            gs = fig.add_gridspec(1, 2, width_ratios=[1.35, 1])
            ax = uav_draw.new_3d_axes(fig, gs[0])
            uav_draw.draw_3d(ax, world, uavs, labels=names)
            ax.set_title("3-D view: terrain, threat cylinders (red), the UAVs' paths")
            ax.legend(loc="upper left", fontsize=10, ncol=2)
            ax = fig.add_subplot(gs[1])
            uav_draw.draw_top(ax, fig, world, uavs, labels=names)
            ax.set_title("top view (threats: radius, dashed = danger band)")
            ax.legend(loc="best", fontsize=9, framealpha=0.85)
            fig.suptitle(f"{label}, budget {budget}: best of {len(by_label[label])} runs (run {r['run']}, seed "
                         f"{r['seed']}): total cost {float(r['total']):.6g}; J1 {float(r['J1']):.6g}, "
                         f"J2 {float(r['J2']):.4g}, J3 {float(r['J3']):.4g}, J4 {float(r['J4']):.4g}, "
                         f"{int(float(r['collisions']))} collisions", fontsize=12)
            tag = label.replace("/", "_").replace("=", "")
            p = os.path.join(outdir, f"{stem}-{budget.replace('=', '')}-{tag}-paths.png")
            save(fig, p, dpi, small)
            plt.close(fig)
            made.append(p)
    return made


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", help="paper_uav --out CSV")
    ap.add_argument("--history", help="paper_uav --history CSV (convergence figure)")
    ap.add_argument("--paths", help="paper_uav --paths CSV (paths figure, with --world)")
    ap.add_argument("--world", help="paper_uav --world JSON (paths figure, with --paths)")
    ap.add_argument("--out", required=True, help="directory for the PNGs")
    ap.add_argument("--algorithm", action="append", help="optimizer whose best run is drawn (repeatable)")
    ap.add_argument("--ref", default="MCOA", help="optimizer drawn in black, and drawn by default")
    ap.add_argument("--stem", help="file name prefix (default: the CSV's name)")
    ap.add_argument("--dpi", type=int, default=100, help="pixels per inch (default 100: 1600 pixels wide)")
    ap.add_argument("--small", action="store_true", help="256-colour PNGs, about a quarter of the size")
    a = ap.parse_args()
    if bool(a.paths) != bool(a.world):
        ap.error("--paths and --world go together")
    if not (a.history or a.paths):
        ap.error("nothing to draw: give --history and/or --paths with --world")
    made = []
    if a.paths:
        made += paths_figures(a.csv, a.paths, a.world, a.out, a.algorithm, a.ref, a.stem, a.dpi, a.small)
    if a.history:
        made += convergence(a.csv, a.history, a.out, a.ref, a.stem, a.dpi, a.small)
    for p in made:
        print(p)


if __name__ == "__main__":
    main()
