#!/usr/bin/python3
"""Draw a UAV plan written by `mcoa_plan --plot`: plot_uav.py IN.json OUT.png

IN.json holds mcoa_plan's JSON result plus "world" (UavScenario::describe(): terrain grid,
threats, start, goal, altitude band) and "convergence" (improved solutions: time_s, cost,
evaluations). The picture has four panels: a 3-D view (terrain surface, threat cylinders, the
path), a top view (terrain contours, threats with their danger band, the path), a side profile
(altitude and the altitude band against the terrain under the path) and the convergence curve.
The terrain and threat drawing is shared with plot_paper_uav.py (uav_draw.py).
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.interpolate import RegularGridInterpolator  # noqa: E402

import uav_draw  # noqa: E402


def main(inp, out):
    with open(inp) as f:
        d = json.load(f)
    w = d["world"]
    t = w["terrain"]
    xs, ys, H = np.array(t["x"]), np.array(t["y"]), np.array(t["height"])
    height = RegularGridInterpolator((ys, xs), H, bounds_error=False, fill_value=None)
    path = np.array(d.get("waypoints") or [], dtype=float).reshape(-1, 3)

    fig = plt.figure(figsize=(14, 11), constrained_layout=True)
    gs = fig.add_gridspec(2, 2, width_ratios=[1.25, 1], height_ratios=[1.15, 0.85])
    title = "%s on %s (seed %s): " % (d.get("planner"), d.get("scenario"), d.get("seed"))
    if d.get("solved"):
        title += "%s, cost %.1f, length %.1f, %.2f s, %d evaluations" % (
            "exact" if d.get("exact") else "approximate", d["cost"], d["length"], d["time_s"],
            d.get("evaluations", 0))
    else:
        title += "no solution"
    fig.suptitle(title)

    # --- 3-D view and top view -----------------------------------------------------------
    paths = [path] if len(path) else []
    ax = uav_draw.new_3d_axes(fig, gs[0, 0])
    uav_draw.draw_3d(ax, w, paths, labels=["path"])
    ax.set_title("3-D view (threat cylinders in red)")
    ax.legend(loc="upper left", fontsize=9)
    ax = fig.add_subplot(gs[0, 1])
    uav_draw.draw_top(ax, fig, w, paths, labels=["path"])
    ax.set_title("top view (threats: radius, dashed = danger band,\nhatched = finite z range)", fontsize=10)
    ax.legend(loc="best", fontsize=9, framealpha=0.85)

    # --- Side profile ----------------------------------------------------------------------
    ax = fig.add_subplot(gs[1, 0])
    if len(path) >= 2:
        seg = np.linalg.norm(np.diff(path[:, :2], axis=0), axis=1)
        s_nodes = np.concatenate([[0], np.cumsum(seg)])
        s = np.linspace(0, s_nodes[-1], 800)
        px, py = np.interp(s, s_nodes, path[:, 0]), np.interp(s, s_nodes, path[:, 1])
        pz = np.interp(s, s_nodes, path[:, 2])
        ground = height(np.column_stack([py, px]))
        lo, hi = w["altitude"]["min"], w["altitude"]["max"]
        ax.fill_between(s, 0, ground, color="saddlebrown", alpha=0.55, label="terrain under the path")
        ax.fill_between(s, ground + lo, ground + hi, color="skyblue", alpha=0.35,
                        label="altitude band [%g, %g] above ground" % (lo, hi))
        ax.plot(s, pz, color=uav_draw.PATH_COLORS[0], lw=1.6, label="flight altitude")
        ax.plot(s_nodes, path[:, 2], "o", color=uav_draw.PATH_COLORS[0], ms=3)
        ax.set_xlim(0, s_nodes[-1])
        ax.set_ylim(bottom=min(0, ground.min()))
        ax.legend(loc="upper left", fontsize=8)
    else:
        ax.text(0.5, 0.5, "no path", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("distance along the path (x-y)")
    ax.set_ylabel("altitude above the terrain's zero level")
    ax.set_title("side profile")

    # --- Convergence ---------------------------------------------------------------------
    ax = fig.add_subplot(gs[1, 1])
    conv = d.get("convergence") or []
    if conv:
        use_evals = all("evaluations" in e for e in conv)
        xk = "evaluations" if use_evals else "time_s"
        xv = [e[xk] for e in conv]
        cv = [e["cost"] for e in conv]
        end = d.get("evaluations") if use_evals else d.get("time_s")
        if end and end > xv[-1]:
            xv.append(end)
            cv.append(cv[-1])
        ax.step(xv, cv, where="post", color="black")
        ax.plot(xv[:len(conv)], cv[:len(conv)], ".", color="black", ms=4)
        ax.set_xlabel("function evaluations" if use_evals else "time (s)")
        if max(cv) / max(min(cv), 1e-12) > 20:
            ax.set_yscale("log")
    else:
        ax.text(0.5, 0.5, "no improvement reported", ha="center", va="center", transform=ax.transAxes)
    ax.set_ylabel("best cost (objective)")
    ax.set_title("convergence")
    ax.grid(alpha=0.3)

    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_uav.py IN.json OUT.png")
    main(sys.argv[1], sys.argv[2])
