#!/usr/bin/python3
"""MCOA on a NumPy function against SciPy's differential_evolution at equal evaluations.

Both minimise the same vectorised objective (a shifted Rastrigin by default): SciPy's DE runs
first, seed by seed, and MCOA then gets exactly the evaluations DE used (counted here, point by
point: SciPy 1.10's nfev counts a vectorized call as one), its schedule T set to end with them.
Both call the objective on whole populations (DE: vectorized=True, which passes the points as
columns; ompl_mcoa: batch=True, as rows).

    PYTHONPATH=build/python /usr/bin/python3 python/examples/mcoa_vs_scipy.py --runs 5
"""
import argparse
import statistics
import time

import numpy as np
from scipy.optimize import differential_evolution

import ompl_mcoa as om

SHIFT_SEED = 12345


def rastrigin(X, shift):
    """Rows of X (n, d) -> n values; the optimum 0 at x = shift."""
    Z = X - shift
    return 10.0 * Z.shape[1] + np.sum(Z * Z - 10.0 * np.cos(2.0 * np.pi * Z), axis=1)


def sphere(X, shift):
    Z = X - shift
    return np.einsum("ij,ij->i", Z, Z)


FUNCTIONS = {"rastrigin": (rastrigin, 5.12), "sphere": (sphere, 5.0)}


def run_pair(fun, bound, dim, seed, maxiter, algorithm):
    """One seed: DE, then the optimizer at DE's evaluations. Returns the two results and times."""
    shift = np.random.default_rng(SHIFT_SEED).uniform(-0.5 * bound, 0.5 * bound, dim)
    bounds = [(-bound, bound)] * dim
    evaluations = [0]

    def de_objective(x):  # x: (d, S), one point per column
        evaluations[0] += x.shape[1]
        return fun(x.T, shift)

    t0 = time.perf_counter()
    de = differential_evolution(de_objective, bounds, seed=seed, maxiter=maxiter, polish=False, tol=0,
                                vectorized=True, updating="deferred")
    t1 = time.perf_counter()
    de.nfev = evaluations[0]
    mine = om.minimize(lambda X: fun(X, shift), bounds, batch=True, algorithm=algorithm, seed=seed,
                       max_evaluations=de.nfev)
    t2 = time.perf_counter()
    return de, mine, t1 - t0, t2 - t1


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--function", choices=sorted(FUNCTIONS), default="rastrigin")
    ap.add_argument("--dim", type=int, default=10)
    ap.add_argument("--runs", type=int, default=5, help="seeds 1..runs")
    ap.add_argument("--maxiter", type=int, default=300, help="DE's generations (sets the budget)")
    ap.add_argument("--algorithm", default="MCOA", help="an ompl_mcoa optimizer spec")
    args = ap.parse_args()
    fun, bound = FUNCTIONS[args.function]
    print(f"{args.function}, d = {args.dim}: SciPy differential_evolution vs {args.algorithm} at equal evaluations")
    print(f"| seed | evaluations | DE best | {args.algorithm} best | DE s | {args.algorithm} s |")
    print("|---:|---:|---:|---:|---:|---:|")
    de_best, my_best = [], []
    for seed in range(1, args.runs + 1):
        de, mine, tde, tmine = run_pair(fun, bound, args.dim, seed, args.maxiter, args.algorithm)
        assert mine.evaluations <= de.nfev
        de_best.append(de.fun)
        my_best.append(mine.fun)
        print(f"| {seed} | {de.nfev} / {mine.evaluations} | {de.fun:.6g} | {mine.fun:.6g} | {tde:.3f} | {tmine:.3f} |")
    print(f"median best: DE {statistics.median(de_best):.6g}, {args.algorithm} {statistics.median(my_best):.6g}")


if __name__ == "__main__":
    main()
