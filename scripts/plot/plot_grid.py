#!/usr/bin/python3
"""Draw a grid-world result of mcoa_plan: the map, the planned path, the exact optimal path and,
when the JSON has one, the convergence curve.

    mcoa_plan --scenario grid40 --plot out.png        (mcoa_plan runs: plot_grid.py IN.json OUT.png)
    scripts/plot/plot_grid.py result.json -o out.png

The map plane is [0, W] x [0, H] with y pointing DOWN (row 0 of the .map file at the top), as
the JSON waypoints are given; the picture shows it the same way round as the file.

Accepted JSON (fields looked up leniently so the script survives small format changes):
  world / scenario / map : GridScenario::describe() - width, height, rows, start, goal,
                           optimum, optimal_path
  waypoints / path       : [[x, y], ...] the planned path, start and goal included
  length, optimum, ratio : numbers (optional)
  history / convergence  : [[evaluations or iteration, best], ...] or
                           [{"evaluations" | "iteration" | "time_s": .., "cost" | "best": ..}, ...]
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def find_world(doc):
    for key in ("world", "scenario", "map", "describe"):
        w = doc.get(key)
        if isinstance(w, dict) and "rows" in w:
            return w
    if "rows" in doc:
        return doc
    sys.exit("plot_grid.py: no grid description (a 'world' object with 'rows') in the JSON")


def find_path(doc):
    for key in ("waypoints", "path", "solution"):
        p = doc.get(key)
        if isinstance(p, list) and p and isinstance(p[0], (list, tuple)):
            return np.asarray(p, dtype=float)
        if isinstance(p, dict):
            for sub in ("waypoints", "states", "points"):
                if isinstance(p.get(sub), list) and p[sub]:
                    return np.asarray(p[sub], dtype=float)
    return None


def find_history(doc):
    for key in ("history", "convergence", "curve"):
        h = doc.get(key)
        if isinstance(h, list) and h:
            xs, ys = [], []
            for i, item in enumerate(h):
                if isinstance(item, (list, tuple)) and len(item) >= 2:
                    xs.append(item[0])
                    ys.append(item[1])
                elif isinstance(item, dict):
                    y = item.get("best", item.get("cost", item.get("value")))
                    x = item.get("evaluations", item.get("iteration", item.get("time_s", item.get("time", i))))
                    if i == 0:
                        key = ("evaluations" if "evaluations" in item else
                               "iteration" if "iteration" in item else
                               "time (s)" if ("time_s" in item or "time" in item) else key)
                    if y is not None:
                        xs.append(x)
                        ys.append(y)
                elif isinstance(item, (int, float)):
                    xs.append(i)
                    ys.append(item)
            if ys:
                return np.asarray(xs, dtype=float), np.asarray(ys, dtype=float), key
        if isinstance(h, dict):
            ys = h.get("best") or h.get("cost")
            if ys:
                xs = h.get("evaluations") or h.get("iteration") or list(range(len(ys)))
                return np.asarray(xs, dtype=float), np.asarray(ys, dtype=float), key
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("json", help="mcoa_plan --json output")
    ap.add_argument("output_pos", nargs="?", default=None, metavar="OUTPUT", help="image file (as mcoa_plan calls it)")
    ap.add_argument("-o", "--output", default=None, help="image file (default: JSON name with .png)")
    ap.add_argument("--no-grid", action="store_true", help="do not draw cell lines")
    args = ap.parse_args()

    with open(args.json) as f:
        doc = json.load(f)
    world = find_world(doc)
    rows = world["rows"]
    H, W = len(rows), len(rows[0])
    blocked = np.array([[ch != "." for ch in r] for r in rows], dtype=float)
    path = find_path(doc)
    hist = find_history(doc)
    optimum = doc.get("optimum", world.get("optimum"))
    opt_path = world.get("optimal_path") or doc.get("optimal_path")

    if hist is not None:
        fig, (ax, axc) = plt.subplots(1, 2, figsize=(13, 6), gridspec_kw={"width_ratios": [1.1, 1]})
    else:
        fig, ax = plt.subplots(figsize=(7, 7))
        axc = None

    ax.imshow(blocked, cmap="Greys", vmin=0, vmax=1.6, extent=(0, W, H, 0), interpolation="nearest")
    if not args.no_grid and max(W, H) <= 100:
        ax.set_xticks(np.arange(0, W + 1, 1), minor=True)
        ax.set_yticks(np.arange(0, H + 1, 1), minor=True)
        ax.grid(which="minor", color="0.85", linewidth=0.4)
    if opt_path:
        op = np.asarray(opt_path, dtype=float)
        label = "exact optimum" + (f" {optimum:.4f}" if isinstance(optimum, (int, float)) else "")
        ax.plot(op[:, 0], op[:, 1], "--", color="tab:green", linewidth=2.2, label=label, zorder=3)
    if path is not None:
        length = doc.get("length", doc.get("cost"))
        if not isinstance(length, (int, float)):
            length = float(np.sum(np.hypot(np.diff(path[:, 0]), np.diff(path[:, 1]))))
        label = f"{doc.get('planner', 'planned')} path {length:.4f}"
        ratio = doc.get("ratio")
        if isinstance(ratio, (int, float)):
            label += f" (ratio {ratio:.4f})"
        ax.plot(path[:, 0], path[:, 1], "-o", color="tab:red", markersize=3, linewidth=1.6, label=label, zorder=4)
    start, goal = world.get("start"), world.get("goal")
    if start:
        ax.plot(*start, "s", color="tab:blue", markersize=9, label="start", zorder=5)
    if goal:
        ax.plot(*goal, "*", color="tab:orange", markersize=14, label="goal", zorder=5)
    ax.set_xlim(0, W)
    ax.set_ylim(H, 0)  # y down, row 0 at the top as in the file
    ax.set_aspect("equal")
    ax.set_xlabel("x (columns)")
    ax.set_ylabel("y (rows from the top)")
    ax.set_title(str(world.get("name", doc.get("scenario", "grid"))))
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=2, fontsize=9)

    if axc is not None:
        xs, ys, key = hist
        finite = np.isfinite(ys) & (ys < 1e11)  # infeasible candidates rank above 1e12
        axc.plot(xs[finite], ys[finite], color="tab:red", label="best path length")
        if isinstance(optimum, (int, float)):
            axc.axhline(optimum, color="tab:green", linestyle="--", label=f"exact optimum {optimum:.4f}")
        axc.set_xlabel(key if key in ("evaluations", "iteration", "time (s)") else "evaluations")
        if len(xs) == 1:
            axc.plot(xs, ys, "o", color="tab:red")
        axc.set_ylabel("best length")
        axc.set_title("convergence")
        axc.grid(alpha=0.3)
        axc.legend()

    fig.tight_layout()
    out = args.output or args.output_pos or (args.json.rsplit(".", 1)[0] + ".png")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
