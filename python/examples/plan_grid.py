#!/usr/bin/python3
"""A grid map planned with MCOA (or any planner of the factory) and drawn with Matplotlib: the
map's cells, the exact any-angle optimum, the planner's path and its convergence.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/plan_grid.py --out grid40.png
    ... --scenario data/maps/hog2-603-crop64.map --planner MCOA+InformedRRTstar+SerialPRMstar --time 2
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402

import ompl_mcoa as om  # noqa: E402


def draw(scenario, result, out):
    """The map (y pointing down, as the map file's rows), the optimum, the path, the convergence."""
    g = scenario.grid_map
    d = scenario.describe()
    fig, (ax, cv) = plt.subplots(1, 2, figsize=(11, 5), gridspec_kw={"width_ratios": [1.2, 1]})
    ax.imshow(g.blocked, cmap="Greys", origin="upper", extent=(0, g.width, g.height, 0), interpolation="nearest")
    best = om.any_angle_shortest_path(g, d["start"], d["goal"])
    ax.plot(best["points"][:, 0], best["points"][:, 1], "g--", lw=2, zorder=3, label=f"optimum {best['length']:.3f}")
    if result.solved:
        ax.plot(result.path[:, 0], result.path[:, 1], "r-o", ms=3, lw=1.5,
                label=f"{result.planner} {result.length:.3f} (ratio {result.ratio:.4f})")
    ax.plot(*d["start"], "bs", label="start")
    ax.plot(*d["goal"], "b*", ms=10, label="goal")
    ax.set_title(f"{scenario.name}: {result.spec}, seed {result.seed}")
    ax.legend(loc="upper left", fontsize=8, framealpha=0.9)
    if len(result.convergence):
        cv.step(result.convergence[:, 0], result.convergence[:, 1], where="post")
    cv.axhline(best["length"], color="g", ls="--")
    cv.set_xlabel("time (s)")
    cv.set_ylabel("path length")
    cv.set_title("convergence")
    fig.tight_layout()
    fig.savefig(out, dpi=100)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="grid40", help="grid20, grid40, grid60 or a .map / image file")
    ap.add_argument("--planner", default="MCOA", help="a planner spec NAME[/param=value...]")
    ap.add_argument("--time", type=float, default=1.0, help="time limit, seconds")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="plan_grid.png")
    args = ap.parse_args()
    scenario = om.Scenario(args.scenario)
    if scenario.kind != "grid":
        ap.error(f"{args.scenario} is not a grid world")
    result = om.plan(scenario, args.planner, time_limit=args.time, seed=args.seed)
    print(f"{result.spec} on {scenario.name}: {result.status}, length {result.length:.6g} "
          f"(optimum {result.optimum:.6g}), {result.evaluations} evaluations, {result.time:.3f} s")
    draw(scenario, result, args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
