#!/usr/bin/python3
"""The port against the reference MATLAB run under Octave (run_reference.m): per sample n, median,
mean, best, worst of the best values, and the exact two-sided Wilcoxon rank-sum (Mann-Whitney U)
p-value (scipy.stats.mannwhitneyu, method="exact"; the normal approximation when there are ties).

    /usr/bin/python3 benchmark/experiments/reference/compare.py --ref ref.csv --port paper_uav.csv [--algorithm MCOA]
    /usr/bin/python3 benchmark/experiments/reference/compare.py --ref ref-schwefel.csv --port classic.csv \\
        --port-fstar -12569.486618173014

A port CSV is paper_uav's (column total, rows of --algorithm) or mcoa_classic's (column error;
best = error + --port-fstar). A reference CSV is run_reference.m's (column best). Several --port
files (or labels LABEL=FILE) give one line each, all against the reference."""
import argparse
import csv
import math

import numpy as np
from scipy.stats import mannwhitneyu


def values(path, algorithm, fstar, ref_column="best"):
    out = []
    with open(path) as f:
        for row in csv.DictReader(f):
            if "best" in row:
                out.append(float(row[ref_column]))
            elif "total" in row:
                if row["algorithm"] == algorithm:
                    out.append(float(row["total"]))
            elif row["algorithm"] == algorithm:
                out.append(float(row["error"]) + fstar)
    return np.array(out)


def line(label, v, ref=None):
    s = f"| {label} | {len(v)} | {np.median(v):.1f} | {np.mean(v):.1f} | {v.min():.1f} | {v.max():.1f} |"
    if ref is not None:
        ties = len(np.unique(np.concatenate([v, ref]))) < len(v) + len(ref)
        p = mannwhitneyu(v, ref, alternative="two-sided", method="asymptotic" if ties else "exact").pvalue
        s += f" {p:.3g} |"
    else:
        s += " |"
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ref", required=True)
    ap.add_argument("--port", action="append", required=True, help="FILE or LABEL=FILE")
    ap.add_argument("--algorithm", default="MCOA", help="the port's rows (paper_uav / mcoa_classic algorithm column)")
    ap.add_argument("--port-fstar", type=float, default=0.0, help="f* added to mcoa_classic's error column")
    ap.add_argument("--ref-column", default="best",
                    help="best (what the reference returns, its XG) or best_evaluated (the best point it "
                         "evaluated, what the port returns)")
    args = ap.parse_args()
    ref = values(args.ref, None, 0.0, args.ref_column)
    print("| sample | runs | median | mean | best | worst | p (exact rank-sum vs reference) |")
    print("|---|---|---|---|---|---|---|")
    print(line(f"reference (Octave), {args.ref_column}", ref))
    for spec in args.port:
        label, _, path = spec.rpartition("=")
        print(line(label or f"port {args.algorithm}", values(path, args.algorithm, args.port_fstar), ref))


if __name__ == "__main__":
    main()
