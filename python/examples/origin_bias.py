#!/usr/bin/python3
"""Where an optimizer's search is drawn: a sphere whose minimum sits at the origin or off it.

The MCOA planner runs each optimizer on a frame whose zero is the path the run starts from
(docs/planner.md, "Search"), and the better path lies somewhere off that zero. This script
measures that situation without OMPL: the sphere sum((x - c)^2) on [-1, 1]^d with its minimum c
at the origin (the run's own start) and at offsets 0.2 and 0.5 in every coordinate, each
optimizer seeded, at an equal evaluation budget. An optimizer that is invariant to translation
(PSO, DE, CMA-ES) gives the same accuracy for every c; one with a pull toward the origin is far
better at c = 0 than off it. Prints the median final value over the seeds.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/origin_bias.py --runs 10
"""
import argparse
import statistics

import numpy as np

import ompl_mcoa as om

OFFSETS = (0.0, 0.2, 0.5)


def sphere(X, c):
    """Rows of X (n, d) -> n values; the minimum 0 at x = c."""
    Z = X - c
    return np.einsum("ij,ij->i", Z, Z)


def median_value(algorithm, dim, offset, runs, evaluations):
    c = np.full(dim, offset)
    values = [om.minimize(lambda X: sphere(X, c), [(-1.0, 1.0)] * dim, batch=True, algorithm=algorithm,
                          seed=s, max_evaluations=evaluations).fun for s in range(1, runs + 1)]
    return statistics.median(values)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--algorithms", default="MCOA,COA,PSO,DE,CMAES,Random")
    ap.add_argument("--dim", type=int, default=6, help="dimension (default 6: two 3-D waypoints, "
                    "the planner's seed_window)")
    ap.add_argument("--evaluations", type=int, default=3000)
    ap.add_argument("--runs", type=int, default=10)
    args = ap.parse_args()
    if args.dim < 1 or args.evaluations < 1 or args.runs < 1:
        ap.error("--dim, --evaluations and --runs must be positive")
    print(f"sphere on [-1, 1]^{args.dim}, {args.evaluations} evaluations, median over seeds 1..{args.runs}")
    print("| algorithm | " + " | ".join(f"minimum at {o}" for o in OFFSETS) + " |")
    print("|---|" + "---:|" * len(OFFSETS))
    for name in args.algorithms.split(","):
        row = [median_value(name, args.dim, o, args.runs, args.evaluations) for o in OFFSETS]
        print(f"| {name} | " + " | ".join(f"{v:.2e}" for v in row) + " |")


if __name__ == "__main__":
    main()
