#!/usr/bin/python3
"""What lies around a run's path: random moves of its states, each scored as the benchmark
scores a path (ompl_mcoa.Scenario.score_path), counted as invalid, over a hard limit, valid but
costlier, or better. Tells whether a search that stays on a path could have improved on it, and
at what step size.

    /usr/bin/python3 benchmark/analysis/path_neighbourhood.py SCENARIO RUN.paths.jsonl \\
        [--run 0] [--tries 200] [--sigmas 1,5,20,50] [--seed 1]

SCENARIO is what mcoa_benchmark's --scenario took (a world file or a built-in name). Each try moves
one intermediate state by a normal step (sigma in world units; in 3-D the z step is 0.3 sigma)
or inserts a state at a leg's midpoint moved the same way ("leg" rows; the path's first and last
legs). Needs the module built (PYTHONPATH=build/python, as ctest sets it).
"""
import argparse
import json

import numpy as np

import ompl_mcoa as om


def classify(scenario, path, base_cost):
    try:
        s = scenario.score_path(path)
    except ValueError as e:  # a move out of the world: score_path refuses it, no state of the world
        if "outside the world's bounds" not in str(e):
            raise
        return "invalid"
    if not s["correct"]:
        return "invalid"
    if not s["within_limits"]:
        return "over a limit"
    return "better" if s["cost"] < base_cost else "costlier"


def step(rng, sigma, dims):
    scale = np.ones(dims)
    if dims == 3:
        scale[2] = 0.3
    return rng.normal(0.0, sigma, dims) * scale


def moved(rng, path, sigma, leg):
    if not leg:
        q = path.copy()
        q[rng.integers(1, len(path) - 1)] += step(rng, sigma, path.shape[1])
        return q
    first = rng.integers(0, 2) == 0
    a, b = (path[0], path[1]) if first else (path[-2], path[-1])
    mid = (a + b) / 2 + step(rng, sigma, path.shape[1])
    return np.vstack([path[:1], mid, path[1:]]) if first else np.vstack([path[:-1], mid, path[-1:]])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("paths")
    ap.add_argument("--run", type=int, default=0)
    ap.add_argument("--tries", type=int, default=200)
    ap.add_argument("--sigmas", default="1,5,20,50")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    with open(args.paths) as f:
        runs = [json.loads(line) for line in f if line.strip()]
    path = np.array(next(r for r in runs if r["run"] == args.run)["raw"])
    scenario = om.Scenario(args.scenario)
    base = scenario.score_path(path)
    print(f"path: {len(path)} states, cost {base['cost']:.6g}, within limits {base['within_limits']}")
    rng = np.random.default_rng(args.seed)
    kinds = ("invalid", "over a limit", "costlier", "better")
    print("| move | sigma | " + " | ".join(kinds) + " |")
    print("|---|---:|" + "---:|" * len(kinds))
    for leg in (False, True):
        for sigma in (float(x) for x in args.sigmas.split(",")):
            counts = dict.fromkeys(kinds, 0)
            for _ in range(args.tries):
                counts[classify(scenario, moved(rng, path, sigma, leg), base["cost"])] += 1
            name = "a new state on a leg" if leg else "one state"
            print(f"| {name} | {sigma:g} | " + " | ".join(str(counts[k]) for k in kinds) + " |")


if __name__ == "__main__":
    main()
