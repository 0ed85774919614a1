#!/usr/bin/python3
"""Per-function statistics of mcoa_cec2014's CSV: mean error of each optimizer and the
Wilcoxon rank-sum test (scipy.stats.ranksums, two-sided, alpha 0.05) of the first optimizer
against each other one, counted as win / tie / loss as the reference repository reports them.

    /usr/bin/python3 benchmark/analysis/cec2014_stats.py results/cec2014-d10.csv [--alpha 0.05]

A "win" is a significant difference (p < alpha) with the first optimizer's median error lower,
a "loss" the reverse, a "tie" no significant difference."""
import argparse
import csv
import sys
from collections import defaultdict

import numpy as np
from scipy.stats import ranksums


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--alpha", type=float, default=0.05)
    args = ap.parse_args()

    errors = defaultdict(list)  # (algorithm, function) -> errors
    order = []
    with open(args.csv) as f:
        for row in csv.DictReader(f):
            a = row["algorithm"]
            if a not in order:
                order.append(a)
            errors[(a, int(row["function"]))].append(float(row["error"]))
    if len(order) < 2:
        sys.exit("need at least two optimizers in the CSV")
    # Only functions every optimizer has results for (a CSV still being written is usable).
    functions = sorted(fn for fn in {fn for (_, fn) in errors} if all(errors.get((a, fn)) for a in order))
    ref = order[0]
    runs = len(errors[(ref, functions[0])])

    print(f"| F | " + " | ".join(f"{a} mean error" for a in order) + " | " +
          " | ".join(f"p ({ref} vs {a}) | verdict" for a in order[1:]) + " |")
    print("|---" * (1 + len(order) + 2 * (len(order) - 1)) + "|")
    tally = {a: [0, 0, 0] for a in order[1:]}
    for fn in functions:
        cells = [f"{np.mean(errors[(a, fn)]):.4g}" for a in order]
        ps = []
        for a in order[1:]:
            x, y = np.array(errors[(ref, fn)]), np.array(errors[(a, fn)])
            if np.all(x == x[0]) and np.all(y == y[0]) and x[0] == y[0]:
                p = 1.0
            else:
                p = ranksums(x, y).pvalue
            if p < args.alpha:
                k = 0 if np.median(x) < np.median(y) else 2
            else:
                k = 1
            tally[a][k] += 1
            ps.append(f"{p:.3g} | {('win', 'tie', 'loss')[k]}")
        print(f"| {fn} | " + " | ".join(cells) + " | " + " | ".join(ps) + " |")
    print()
    for a, (w, t, l) in tally.items():
        print(f"{ref} vs {a} over {len(functions)} functions, {runs} runs each "
              f"(Wilcoxon rank-sum, alpha {args.alpha}): {w} wins / {t} ties / {l} losses")


if __name__ == "__main__":
    main()
