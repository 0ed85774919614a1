#!/usr/bin/python3
"""The paper's UAV table from paper_uav's CSV: per optimizer the mean / best / worst / standard
deviation of the total cost over the runs, the mean J1..J4 (summed over the 5 UAVs), the mean
evaluations and wall time per run beside the paper's MATLAB time, and the two-sided Wilcoxon
rank-sum p-value (scipy.stats.ranksums) of the reference optimizer (MCOA) against each other.

    /usr/bin/python3 benchmark/analysis/paper_uav_table.py results/paper-uav/paper.csv \\
        [--history results/paper-uav/paper.history.csv] [--paths ....paths.csv --world world.json]
        [--plots DIR] [--ref MCOA] [--no-paper]

One table per budget found in the CSV. With --plots: box plots of the final costs, and through
scripts/plot/plot_paper_uav.py the convergence (total and per UAV) and, with --paths and
--world, the 3-D and top views of the best MCOA run's five paths. The paper's row for MCOA (J1..J4 from its text) is
printed under the table; the paper's times are per run in MATLAB on the authors' machine."""
import argparse
import csv
import math
import os
import sys
from collections import OrderedDict

import numpy as np
from scipy.stats import ranksums

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "scripts", "plot"))
import plot_paper_uav as pictures  # noqa: E402  (the convergence and paths figures)

# ../shared/docs/mcoa-reference.md section 2 (seconds per run, MATLAB).
PAPER_TIME = {"DBO": 14.33, "WOA": 13.84, "NRBO": 15.51, "LEA": 16.32, "HLOA": 17.59, "HEOA": 181.14,
              "GOOSE": 44.69, "CPO": 42.19, "GWO": 84.51, "BKA": 78.18, "COA": 15.85, "MCOA": 13.80}
PAPER_MCOA_J = {"J1": 5206.08, "J2": 31.42, "J3": 528.66, "J4": 0.0}


def fmt(v, digits=5):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if abs(v) >= 1e6:
        return f"{v:.4g}" if abs(v - round(v)) > 1e-9 else f"{v:.0f}"
    return f"{v:.{digits}g}"


def pvalue(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    if np.all(a == a[0]) and np.all(b == b[0]) and a[0] == b[0]:
        return 1.0
    return float(ranksums(a, b).pvalue)


def load(path):
    data = OrderedDict()  # budget -> OrderedDict label -> rows
    with open(path) as f:
        for row in csv.DictReader(f):
            data.setdefault(row["budget"], OrderedDict()).setdefault(row["algorithm"], []).append(row)
    for budget in data:
        for label in data[budget]:
            data[budget][label].sort(key=lambda r: int(r["run"]))
    return data


def table(rows_by_label, ref, paper):
    head = ["Optimizer", "runs", "total mean", "median", "best", "worst", "std", "J1", "J2", "J3", "J4", "collisions",
            "evaluations", "CPU s/run", "wall s/run"]
    if paper:
        head.append("paper time s")
    head.append(f"p ({ref} vs)")
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    ref_tot = [float(r["total"]) for r in rows_by_label.get(ref, [])]
    for label, rows in rows_by_label.items():
        tot = np.array([float(r["total"]) for r in rows])
        cells = [label, str(len(rows)), fmt(tot.mean()), fmt(float(np.median(tot))), fmt(tot.min()), fmt(tot.max()),
                 fmt(tot.std(ddof=1) if len(tot) > 1 else 0.0)]
        for j in ("J1", "J2", "J3", "J4"):
            cells.append(fmt(float(np.mean([float(r[j]) for r in rows]))))
        cells.append(fmt(float(np.mean([float(r["collisions"]) for r in rows])), 3))
        cells.append(fmt(float(np.mean([float(r["evaluations"]) for r in rows])), 7))
        cells.append(fmt(float(np.mean([float(r.get("cpu_s", "nan") or "nan") for r in rows])), 3))
        cells.append(fmt(float(np.mean([float(r["time_s"]) for r in rows])), 3))
        if paper:
            cells.append(fmt(PAPER_TIME.get(rows[0]["optimizer"]) if label == rows[0]["optimizer"] else None, 5))
        cells.append("-" if label == ref or not ref_tot else fmt(pvalue(ref_tot, tot), 3))
        out.append("| " + " | ".join(cells) + " |")
    return out


def plots(csv_path, history_path, outdir, ref, paths_path=None, world_path=None):
    import warnings
    warnings.simplefilter("ignore", RuntimeWarning)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(outdir, exist_ok=True)
    made = []
    stem = os.path.splitext(os.path.basename(csv_path))[0]
    data = load(csv_path)
    for budget, by_label in data.items():
        tag = budget.replace("=", "")
        fig, ax = plt.subplots(figsize=(max(6, 0.6 * len(by_label) + 2), 4.5))
        ax.boxplot([[float(r["total"]) for r in rows] for rows in by_label.values()])
        ax.set_xticks(range(1, len(by_label) + 1))
        ax.set_xticklabels(list(by_label), rotation=35, ha="right", fontsize=9)
        ax.set_yscale("log")
        ax.set_ylabel("final total cost (log scale)")
        ax.set_title(f"paper UAV cost, budget {budget}")
        ax.grid(alpha=0.3, axis="y")
        fig.tight_layout()
        p = os.path.join(outdir, f"{stem}-{tag}-box.png")
        fig.savefig(p, dpi=110)
        plt.close(fig)
        made.append(p)
    if history_path and os.path.exists(history_path):
        made += pictures.convergence(csv_path, history_path, outdir, ref, stem)
    if paths_path and world_path and os.path.exists(paths_path) and os.path.exists(world_path):
        made += pictures.paths_figures(csv_path, paths_path, world_path, outdir, ref=ref, stem=stem)
    return made


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--history", help="paper_uav --history CSV (for the convergence plot)")
    ap.add_argument("--paths", help="paper_uav --paths CSV (with --world: the best run's paths figure)")
    ap.add_argument("--world", help="paper_uav --world JSON")
    ap.add_argument("--plots", help="directory for PNG plots")
    ap.add_argument("--ref", default="MCOA")
    ap.add_argument("--no-paper", action="store_true", help="no paper columns (ablation tables)")
    args = ap.parse_args()
    data = load(args.csv)
    out = []
    for budget, by_label in data.items():
        first = next(iter(by_label.values()))[0]
        out.append(f"Budget **{budget}** (population {first['population']}; "
                   + (f"{first['schedule_T']} iterations" if budget == "paper"
                      else "schedule T set so that it ends with the budget")
                   + "); total = 5 J1 + J2 + 10 J3 + J4 summed over the UAVs, mean over the runs:")
        out.append("")
        out += table(by_label, args.ref, not args.no_paper and budget == "paper")
        out.append("")
    if not args.no_paper:
        j = PAPER_MCOA_J
        total = 5 * j["J1"] + j["J2"] + 10 * j["J3"] + j["J4"]
        out.append(f"Paper (MCOA, from its text): J1 {j['J1']}, J2 {j['J2']}, J3 {j['J3']}, J4 {j['J4']} "
                   f"(total {total:.2f} by the same weights); its times are MATLAB seconds per run on the "
                   "authors' machine.")
        out.append("")
    if args.plots:
        made = plots(args.csv, args.history, args.plots, args.ref, args.paths, args.world)
        if made:
            out.append("Plots: " + ", ".join(f"`{p}`" for p in made))
            out.append("")
    print("\n".join(out))


if __name__ == "__main__":
    main()
