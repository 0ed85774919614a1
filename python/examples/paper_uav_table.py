#!/usr/bin/python3
"""The paper's UAV table (arXiv 2503.02700, Exp1) for three optimizers, from Python.

Each optimizer minimises the paper's 5-UAV cost (PaperCost, dimension 120: C++ throughout, so a
run is as fast as in paper_uav) in seeded runs; the table shows mean and standard deviation of
J1..J4 and the total, and the Wilcoxon rank-sum p-value of the first optimizer against each
other. Run r of every optimizer uses seed base + r, as paper_uav does, so its figures are the
ones `paper_uav --algorithms MCOA,COA,GWO --runs N --budget ...` writes.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/paper_uav_table.py --runs 10
    ... --budget paper              population 50 x 1000 iterations (the reference's budget)
    ... --budget evals=50000        every optimizer gets 50,000 evaluations
"""
import argparse

import numpy as np
from scipy.stats import ranksums

import ompl_mcoa as om

TERMS = ("J1", "J2", "J3", "J4", "cost")


def runs_of(spec, problem, args, evaluations):
    """Every run of one optimizer: the terms of its best point, one dict per run."""
    rows = []
    opt = om.Optimizer(spec, population_size=args.population, seed=args.seed, threads=1)
    T = args.iterations if evaluations is None else opt.schedule_for(problem, evaluations, args.iterations)
    for r in range(args.runs):
        opt.set("seed", args.seed + r)
        res = opt.run(problem, T, max_evaluations=evaluations)
        terms = problem.evaluate(res.x)
        terms["evaluations"] = res.evaluations
        rows.append(terms)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--algorithms", default="MCOA,COA,GWO", help="comma-separated optimizer specs")
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--budget", default="paper", help="paper or evals=N")
    ap.add_argument("--population", type=int, default=50)
    ap.add_argument("--iterations", type=int, default=1000)
    args = ap.parse_args()
    evaluations = int(args.budget[6:]) if args.budget.startswith("evals=") else None
    problem = om.PaperCost()
    specs = args.algorithms.split(",")
    results = {s: runs_of(s, problem, args, evaluations) for s in specs}
    print(f"The paper's UAV cost, {args.runs} runs, budget {args.budget} (mean ± std; p: rank-sum vs {specs[0]})")
    print("| optimizer | " + " | ".join(TERMS) + " | evaluations | p |")
    print("|---|" + "---:|" * (len(TERMS) + 2))
    first = [r["cost"] for r in results[specs[0]]]
    for s in specs:
        cells = [f"{np.mean([r[t] for r in results[s]]):.2f} ± {np.std([r[t] for r in results[s]]):.2f}" for t in TERMS]
        p = "" if s == specs[0] else f"{ranksums(first, [r['cost'] for r in results[s]]).pvalue:.3g}"
        evals = int(np.mean([r["evaluations"] for r in results[s]]))
        print(f"| {s} | " + " | ".join(cells) + f" | {evals} | {p} |")


if __name__ == "__main__":
    main()
