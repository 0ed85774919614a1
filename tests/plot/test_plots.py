#!/usr/bin/python3
"""The UAV pictures (run by ctest, label `plot`):

    test_plots.py PAPER_UAV MCOA_PLAN WORKDIR

1. paper_uav --history/--paths/--world on a small run: the per-UAV costs of the history sum to
   its best total, each run's paths go from the start to the goal (5 UAVs, n + 2 points), the
   world description has the terrain grid and the 10 threats.
2. scripts/plot/plot_paper_uav.py and benchmark/analysis/paper_uav_table.py --plots draw the paths and
   convergence figures: PNGs of the expected size; bad arguments exit non-zero with a message.
3. mcoa_plan --plot on the paper's world and on a world file with a finite threat: the
   four-panel picture (3-D view, top view, profile, convergence); plot_uav.py also draws a
   result without a path.
A failure inside a plot script fails the test (its exit status and stderr are checked)."""
import csv
import json
import math
import os
import shutil
import struct
import subprocess
import sys
from collections import defaultdict

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
PY = "/usr/bin/python3"
PLOT = os.path.join(root, "scripts", "plot")
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)
    return cond


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=240, **kw)
    if r.returncode != 0:
        print(f"$ {' '.join(cmd)}\n{r.stdout[-2000:]}{r.stderr[-3000:]}")
    return r


def png_size(path):
    """(width, height) from the PNG's IHDR chunk, None when it is not a PNG."""
    try:
        with open(path, "rb") as f:
            head = f.read(24)
    except OSError:
        return None
    if len(head) < 24 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def check_png(path, size, what):
    got = png_size(path)
    check(got == size and os.path.getsize(path) > 20000, f"{what}: {os.path.basename(path)} is a {size} PNG (got {got})")


def main():
    paper, plan, work = (os.path.abspath(a) for a in sys.argv[1:4])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    f = lambda name: os.path.join(work, name)  # noqa: E731

    # --- 1. paper_uav's data for the figures
    r = run([paper, "--algorithms", "MCOA,GWO", "--runs", "3", "--iterations", "20", "--population", "10",
             "--out", f("runs.csv"), "--history", f("history.csv"), "--paths", f("paths.csv"), "--world", f("world.json")])
    check(r.returncode == 0, "paper_uav writes runs, history, paths and world")
    with open(f("history.csv")) as fh:
        rows = list(csv.DictReader(fh))
    uav_cols = [c for c in rows[0] if c.startswith("uav")]
    check(uav_cols == [f"uav{k}" for k in range(1, 6)], f"history has uav1..uav5: {uav_cols}")
    check(all(math.isclose(sum(float(r[c]) for c in uav_cols), float(r["best"]), rel_tol=1e-9) for r in rows),
          "the per-UAV costs of every history row sum to its best total")
    world = json.load(open(f("world.json")))
    check(len(world["threats"]) == 10 and len(world["terrain"]["height"]) >= 2, "world: 10 threats and a terrain grid")
    paths = defaultdict(lambda: defaultdict(list))
    with open(f("paths.csv")) as fh:
        for p in csv.DictReader(fh):
            paths[(p["algorithm"], p["run"])][int(p["uav"])].append((float(p["x"]), float(p["y"])))
    check(len(paths) == 6 and all(len(u) == 5 for u in paths.values()), "paths: 5 UAVs for each of the 6 runs")
    ends = all(math.isclose(pts[0][0], world["start"][0]) and math.isclose(pts[0][1], world["start"][1]) and
               math.isclose(pts[-1][0], world["goal"][0]) and math.isclose(pts[-1][1], world["goal"][1]) and len(pts) == 10
               for u in paths.values() for pts in u.values())
    check(ends, "every path: start, 8 waypoints, goal")

    # --- 2. the paper figures
    figs = f("figs")
    r = run([PY, os.path.join(PLOT, "plot_paper_uav.py"), f("runs.csv"), "--history", f("history.csv"),
             "--paths", f("paths.csv"), "--world", f("world.json"), "--out", figs])
    if check(r.returncode == 0, "plot_paper_uav.py"):
        check_png(os.path.join(figs, "runs-paper-MCOA-paths.png"), (1600, 720), "paths figure")
        check_png(os.path.join(figs, "runs-paper-convergence.png"), (1600, 990), "convergence figure")
    r = run([PY, os.path.join(PLOT, "plot_paper_uav.py"), f("runs.csv"), "--paths", f("paths.csv"), "--world",
             f("world.json"), "--out", figs, "--algorithm", "GWO", "--stem", "gwo"])
    if check(r.returncode == 0, "plot_paper_uav.py --algorithm GWO"):
        check_png(os.path.join(figs, "gwo-paper-GWO-paths.png"), (1600, 720), "another optimizer's best run")
    r = subprocess.run([PY, os.path.join(PLOT, "plot_paper_uav.py"), f("runs.csv"), "--paths", f("paths.csv"),
                        "--out", figs], capture_output=True, text=True, timeout=60)
    check(r.returncode == 2 and "--world" in r.stderr, "--paths without --world is refused")
    r = subprocess.run([PY, os.path.join(PLOT, "plot_paper_uav.py"), f("runs.csv"), "--paths", f("paths.csv"),
                        "--world", f("world.json"), "--out", figs, "--algorithm", "NoSuch"],
                       capture_output=True, text=True, timeout=60)
    check(r.returncode != 0 and "NoSuch" in r.stderr, "an optimizer without runs is refused by name")
    table = f("table")
    r = run([PY, os.path.join(root, "benchmark", "analysis", "paper_uav_table.py"), f("runs.csv"), "--history", f("history.csv"),
             "--paths", f("paths.csv"), "--world", f("world.json"), "--plots", table])
    if check(r.returncode == 0 and "| MCOA |" in r.stdout, "paper_uav_table.py --plots"):
        for name, size in (("runs-paper-convergence.png", (1600, 990)), ("runs-paper-MCOA-paths.png", (1600, 720))):
            check_png(os.path.join(table, name), size, "paper_uav_table.py")
        check(png_size(os.path.join(table, "runs-paper-box.png")) is not None, "paper_uav_table.py: box plot")

    # --- 3. mcoa_plan --plot on UAV worlds, and plot_uav.py without a path
    for scenario, name in (("uav", "plan-uav.png"), (os.path.join(root, "data", "worlds", "ridges-uav.yaml"),
                                                     "plan-ridges.png")):
        r = run([plan, "--scenario", scenario, "--planner", "MCOA", "--iterations", "30", "--population", "20",
                 "--plot", f(name)])
        if check(r.returncode == 0 and "plotting failed" not in r.stderr, f"mcoa_plan --plot on {os.path.basename(scenario)}"):
            check_png(f(name), (1540, 1210), "mcoa_plan --plot")
    with open(f("nopath.json"), "w") as fh:
        json.dump({"planner": "RRTConnect", "scenario": "uav", "seed": 1, "solved": False, "waypoints": [],
                   "world": world, "convergence": []}, fh)
    r = run([PY, os.path.join(PLOT, "plot_uav.py"), f("nopath.json"), f("nopath.png")])
    if check(r.returncode == 0, "plot_uav.py draws a result without a path"):
        check_png(f("nopath.png"), (1540, 1210), "no path")

    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)


if __name__ == "__main__":
    main()
