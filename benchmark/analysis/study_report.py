#!/usr/bin/python3
"""Writes sections 1-5 of benchmark/RESULTS.md (issue 7) from the data run-all.sh generated,
replacing only the block between the markers below, so other sections of the file are kept.

    /usr/bin/python3 benchmark/analysis/study_report.py --out results/study --results benchmark/RESULTS.md \\
        --machine "..." [--quick] ...

Called by benchmark/run-all.sh; every table is printed with the command that produced it."""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_tables as bt  # noqa: E402
import paper_uav_table as pt  # noqa: E402

BEGIN = "<!-- BEGIN benchmark/run-all.sh: sections 1-5 (generated; edit the scripts, not this block) -->"
END = "<!-- END benchmark/run-all.sh -->"

# ../shared/docs/mcoa-reference.md section 3: MCOA's path lengths in the paper (mean/best/worst).
PAPER_GRID = {"grid20": (28.39, 27.02, 31.44), "grid40": (62.61, 57.73, 69.26), "grid60": (101.70, 89.78, 108.57)}


def rel(a, b):
    """How much larger a is than b, in percent."""
    return 100.0 * (a - b) / abs(b) if b else math.nan


def combine(exps, name):
    """One Experiment holding the planners of several (same scenario, different budgets)."""
    c = bt.Experiment()
    c.name = name
    c.params = dict(exps[0].params)
    c.params["budget"] = " / ".join(dict.fromkeys(e.params.get("budget", "?") for e in exps))
    c.params["time_limit"] = " / ".join(dict.fromkeys(e.params.get("time_limit", "?") for e in exps))
    for e in exps:
        for label in e.planners:
            c.planners.append(label)
            c.runs[label] = e.runs[label]
            c.progress[label] = e.progress.get(label, [])
    return c


def verdict(p, m_ref, m_other, alpha=0.05):
    if math.isnan(p):
        return "n/a"
    if p >= alpha:
        return "tie"
    return "win" if m_ref < m_other else "loss"


def section1(a, lines):
    csv = os.path.join(a.out, "paper-uav", "paper-uav.csv")
    if not os.path.exists(csv):
        return None
    data = pt.load(csv)
    lines += ["## 1. The paper's UAV table: every optimizer on the paper's 5-UAV cost", ""]
    lines += ["The reference's objective (`PaperCost`: 5 UAVs x 8 waypoints, dimension 120, cost "
              "5 J1 + J2 + 10 J3 + J4 summed over the UAVs), every optimizer of the registry, seeds 1..N. "
              "Two budgets: the paper's (population 50, 1000 iterations: each optimizer spends what its "
              f"rules spend, see the evaluations column) and an equal budget of {a.evals} evaluations each "
              "(the schedule T chosen so that it ends with the budget). Time per run is this machine's, "
              "single-threaded C++: CPU time of the run's thread (hardly affected by other processes "
              "sharing the machine) and wall time; the paper's column is MATLAB on the authors' machine.", ""]
    lines += ["Command: " + [l for l in a.commands if "Section 1" in l][0][len("- Section 1: "):] if any(
        "Section 1" in l for l in a.commands) else "", ""]
    table_md = run_capture(pt, [csv, "--history", os.path.join(a.out, "paper-uav", "paper-uav.history.csv"),
                                "--paths", os.path.join(a.out, "paper-uav", "paper-uav.paths.csv"),
                                "--world", os.path.join(a.out, "paper-uav", "world.json"),
                                "--plots", os.path.join(a.out, "plots")])
    lines += [table_md, ""]
    lines += ["A mean in the hundreds of thousands or millions means that some runs ended with a path "
              "through a threat: J2 then holds J_inf = 1e7 per colliding (threat, segment) pair (the "
              "collisions column is the mean count); the median and the rank-sum test are not swayed by "
              "them.", ""]
    summary = []
    for budget, by_label in data.items():
        ref = [float(r["total"]) for r in by_label.get("MCOA", [])]
        if not ref:
            continue
        means = {l: float(np.mean([float(r["total"]) for r in rows])) for l, rows in by_label.items()}
        order = sorted(means, key=means.get)
        w, t, l_ = [], [], []
        for label, rows in by_label.items():
            if label == "MCOA":
                continue
            p = pt.pvalue(ref, [float(r["total"]) for r in rows])
            v = verdict(p, means["MCOA"], means[label])
            entry = f"{label} ({rel(means['MCOA'], means[label]):+.1f}%)"
            (w if v == "win" else l_ if v == "loss" else t).append(entry)
        summary.append(f"- UAV paper cost, budget {budget}: MCOA ranks {order.index('MCOA') + 1} of {len(order)} "
                       f"by mean total (MCOA {means['MCOA']:.1f}"
                       + (f", best {order[0]} {means[order[0]]:.1f}" if order[0] != "MCOA" else "") + "). "
                       f"Significantly better than: {', '.join(w) or 'none'}; no significant difference: "
                       f"{', '.join(t) or 'none'}; significantly worse than: {', '.join(l_) or 'none'} "
                       "(percent: MCOA's mean total relative to the other's; Wilcoxon rank-sum, alpha 0.05).")
    return summary


def run_capture(module, argv):
    import contextlib
    import io
    buf = io.StringIO()
    old = sys.argv
    sys.argv = ["x"] + argv
    try:
        with contextlib.redirect_stdout(buf):
            module.main()
    finally:
        sys.argv = old
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))) + os.sep
    return buf.getvalue().rstrip().replace(root, "")


def exp_command(a, name):
    for l in a.commands:
        if f"--name {name}`" in l:
            return l.split(": ", 1)[1]
    return "?"


def section2(a, lines):
    summary = []
    have = [g for g in a.grids.split() if os.path.exists(os.path.join(a.out, f"{g}-meta", f"{g}-meta.log"))]
    if not have:
        return None
    lines += ["## 2. The paper's grid maps: every optimizer and the OMPL planners, exact model", ""]
    lines += ["Path length on the paper's maps under the exact validity model (no corner cutting, see "
              "docs/grid.md), start bottom-left, goal top-right. Metaheuristics: the planner "
              "MetaheuristicPlanner with its defaults (8 waypoints, more when a warm-start path needs them, "
              "up to 32; warm start `auto`: the straight line, and 8 RRTConnect paths of at most 0.25 s each "
              "when the line is blocked; no world refiner, so this is the planner alone: the default "
              "`mcoa_plan` run adds the grid's corner refinement, see docs/grid.md), paper budget "
              "(population 50, 1000 iterations) under a time cap; OMPL planners: time limit. Cost shown: "
              "**raw** (the path as the planner returned it; the simplified cost is beside it). Ratio = "
              "length / exact optimum. Success = exact solution whose path passes the independent "
              "fine-resolution re-check. The paper's MCOA numbers (its route model cuts corners, so they are "
              "not bounded by the exact optimum) are printed under each table.", ""]
    for g in have:
        exps = []
        for part in ("meta", "ompl"):
            f = os.path.join(a.out, f"{g}-{part}", f"{g}-{part}.log")
            if os.path.exists(f):
                exps.append(bt.from_log(f))
        c = combine(exps, g)
        opt = bt.as_float(c.params.get("optimum"))
        pm = PAPER_GRID.get(g)
        lines += [f"### {g} (exact optimum {opt:.4f})", ""]
        for part in ("meta", "ompl"):
            lines.append(f"- {exp_command(a, f'{g}-{part}')}")
        lines.append("")
        lines += bt.cost_table(c, "MCOA", "raw", True)
        if pm:
            lines += ["", f"Paper, MCOA on {g} (corner-cutting route model): mean {pm[0]}, best {pm[1]}, worst {pm[2]} "
                      f"(ratio to this optimum {pm[0] / opt:.3f} / {pm[1] / opt:.3f} / {pm[2] / opt:.3f})."]
        lines += ["", "Path quality and effort:", ""]
        lines += bt.quality_table(c, "raw")
        lines.append("")
        pngs = []
        os.makedirs(os.path.join(a.out, "plots"), exist_ok=True)
        for e in exps:
            for kind, fn in (("time", lambda p, e=e: bt.convergence_plot(e, "time", p, f"{e.name}: best cost vs time")),
                             ("evals", lambda p, e=e: bt.convergence_plot(e, "evaluations", p,
                                                                          f"{e.name}: best cost vs evaluations")),
                             ("paths", lambda p, e=e: bt.best_paths_plot(e, "raw", p, f"{e.name}: best path per planner"))):
                p = os.path.join(a.out, "plots", f"{e.name}-{kind}.png")
                if fn(p):
                    pngs.append(os.path.relpath(p, a.root))
        p = os.path.join(a.out, "plots", f"{g}-box.png")
        if bt.box_plot(c, "raw", p, f"{g}: final raw cost"):
            pngs.append(os.path.relpath(p, a.root))
        if pngs:
            lines += ["Plots (not committed; under results/): " + ", ".join(f"`{x}`" for x in pngs), ""]
        rows = bt.summary_rows(c, "MCOA", "raw")
        ref = [r for r in rows if r[0] == "MCOA"][0]
        w, t, l_ = [], [], []
        for label, sr, m, p in rows:
            if label == "MCOA":
                continue
            m_inf = m if sr > 0 else math.inf
            v = verdict(p, ref[2], m_inf)
            entry = f"{label} ({rel(ref[2], m):+.1f}%)" if math.isfinite(m) else f"{label} (no success)"
            (w if v == "win" else l_ if v == "loss" else t).append(entry)
        summary.append(f"- {g}: MCOA mean length {ref[2]:.3f} (ratio {ref[2] / opt:.3f}, success {100 * ref[1]:.0f}%). "
                       f"Better than: {', '.join(w) or 'none'}; tie: {', '.join(t) or 'none'}; worse than: "
                       f"{', '.join(l_) or 'none'}.")
    return summary


def section3_time(a, t, lines, cells, planners, runs_by_time):
    """One time limit of section 3: its tables and plots; fills cells, planners and runs_by_time."""
    name = f"uav-{t.replace('.', '_')}s"
    e = bt.from_log(os.path.join(a.out, name, name + ".log"))
    lines += [f"### {t} s", "", f"- {exp_command(a, name)}"]
    # MCOA with a schedule that fills the time limit (run-all.sh's "-long" experiment).
    long_log = os.path.join(a.out, name + "-long", name + "-long.log")
    both = e
    if os.path.exists(long_log):
        both = combine([e, bt.from_log(long_log)], name)
        lines.append(f"- {exp_command(a, name + '-long')}")
    lines.append("")
    runs_by_time[t] = both
    lines += bt.cost_table(both, "MCOA", "raw", False)
    lines += [""]
    lines += bt.quality_table(both, "raw")
    lines.append("")
    pngs = []
    for kind, fn in (("time", lambda p: bt.convergence_plot(e, "time", p, f"{e.name}: best cost vs time")),
                     ("paths", lambda p: bt.best_paths_plot(e, "raw", p, f"{e.name}: best path (x-y)"))):
        p = os.path.join(a.out, "plots", f"{name}-{kind}.png")
        os.makedirs(os.path.dirname(p), exist_ok=True)
        if fn(p):
            pngs.append(os.path.relpath(p, a.root))
    if pngs:
        lines += ["Plots (under results/): " + ", ".join(f"`{x}`" for x in pngs), ""]
    for label, sr, m, p in bt.summary_rows(both, "MCOA", "raw"):
        if label not in planners:
            planners.append(label)
        cells[(label, t)] = (sr, m, p, bt.mean_of([r for r in both.runs[label] if r.get("solved", 0) == 1],
                                                  "first_solution_time"))


def section3_verdicts(t, cells, planners, runs_by_time):
    """The summary lines of section 3 for one time limit: MCOA against each planner, and MCOA with
    a schedule filling the time limit against the OMPL planners."""
    summary = []
    ref = cells.get(("MCOA", t))
    if not ref:
        return summary
    w, ti, l_ = [], [], []
    for label in planners:
        if label == "MCOA" or (label, t) not in cells:
            continue
        sr, m, p, _ = cells[(label, t)]
        v = verdict(p, ref[1], m if sr > 0 else math.inf)
        entry = f"{label} ({rel(ref[1], m):+.1f}%)" if math.isfinite(m) else f"{label} (no success)"
        (w if v == "win" else l_ if v == "loss" else ti).append(entry)
    summary.append(f"- OMPL-native UAV at {t} s: MCOA cost {ref[1]:.1f} (success {100 * ref[0]:.0f}%). Better than: "
                   f"{', '.join(w) or 'none'}; tie: {', '.join(ti) or 'none'}; worse than: {', '.join(l_) or 'none'}.")
    # MCOA with a schedule that fills the time limit, against the OMPL planners.
    for label in planners:
        if not label.startswith("MCOA(") or (label, t) not in cells:
            continue
        e2 = runs_by_time[t]
        mine = bt.per_run_cost(e2.runs[label], "raw")
        parts = []
        for other in planners:
            if other.startswith("MCOA") or (other, t) not in cells:
                continue
            p = bt.pvalue(mine, bt.per_run_cost(e2.runs[other], "raw"))
            m_l, m_o = cells[(label, t)][1], cells[(other, t)][1]
            parts.append(f"{other} {rel(m_l, m_o):+.1f}% ({verdict(p, m_l, m_o)}, p={p:.2g})")
        summary.append(f"- OMPL-native UAV at {t} s, {label} (schedule filling the time limit): cost "
                       f"{cells[(label, t)][1]:.1f}; against " + "; ".join(parts) + ".")
    return summary


def section3(a, lines):
    times = [t for t in a.uav_times.split()
             if os.path.exists(os.path.join(a.out, f"uav-{t.replace('.', '_')}s", f"uav-{t.replace('.', '_')}s.log"))]
    if not times:
        return None
    lines += ["## 3. OMPL-native UAV: one UAV, additive objective J1-J3, against OMPL's planners", ""]
    lines += ["The UAV world as an OMPL problem (UavScenario: 3-D state, exact threat check, terrain "
              "check along motions; objective the additive J1-J3 of docs/uav.md), each planner under a "
              "time limit only (MCOA: budget `time`, its 1000-iteration schedule or the time limit, whichever "
              "ends first: the schedule takes about 0.9 s here, so at 5 s MCOA stops early; the row "
              "`MCOA(iterations=5750)` is MCOA with a schedule that fills the 5 s). Cost shown: **raw**. Time to first solution: the first intermediate solution "
              "the planner reported; for planners that report none (PRM*, RRTConnect) the run's time when "
              "solved (an upper bound). Under a time limit the results depend on this machine's speed; the "
              "runs are seeded, but not reproducible bit for bit.", ""]
    cells = {}
    planners = []
    runs_by_time = {}
    for t in times:
        section3_time(a, t, lines, cells, planners, runs_by_time)
    head = ["Planner"] + [f"{t} s: cost / success / first s / p" for t in times]
    lines += ["### Summary over the time limits", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for label in planners:
        row = [label]
        for t in times:
            if (label, t) not in cells:
                row.append("(not run)")
                continue
            sr, m, p, f = cells[(label, t)]
            row.append(f"{bt.fmt(m)} / {100 * sr:.0f}% / {bt.fmt(f)} / {bt.fmt(p, 3)}")
        lines.append("| " + " | ".join(row) + " |")
    lines.append("")
    summary = []
    for t in times:
        summary += section3_verdicts(t, cells, planners, runs_by_time)
    return summary


def section4(a, lines):
    csv = os.path.join(a.out, "ablation", "ablation.csv")
    if not os.path.exists(csv):
        return None
    lines += ["## 4. Ablation: MCOA's strategies one at a time, on the paper's 5-UAV cost", ""]
    lines += ["Full MCOA; without the opposition step (`opposition=off`); with the opposition step once "
              "after initialisation only, as the paper's text describes it (`opposition=init`; the reference "
              "code runs it every iteration); without the centroid-guided exploration (`centroid=0`); without "
              "the adaptive competition (`competition=0`); and COA. Same problem, seeds and budgets as "
              "section 1.", ""]
    cmd = [l for l in a.commands if "Section 4" in l]
    if cmd:
        lines += ["Command: " + cmd[0][len("- Section 4: "):], ""]
    lines += [run_capture(pt, [csv, "--no-paper", "--history", os.path.join(a.out, "ablation", "ablation.history.csv"),
                               "--plots", os.path.join(a.out, "plots")]), ""]
    data = pt.load(csv)
    summary = []
    for budget, by_label in data.items():
        if "MCOA" not in by_label:
            continue
        ref = [float(r["total"]) for r in by_label["MCOA"]]
        parts = []
        for label, rows in by_label.items():
            if label == "MCOA":
                continue
            tot = [float(r["total"]) for r in rows]
            p = pt.pvalue(ref, tot)
            parts.append(f"{label} {rel(float(np.mean(tot)), float(np.mean(ref))):+.1f}% "
                         f"({'p=' + format(p, '.2g')})")
        summary.append(f"- Ablation, budget {budget} (mean total of the variant relative to full MCOA; "
                       f"negative = the variant is better): " + "; ".join(parts) + ".")
    return summary


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--results", required=True)
    ap.add_argument("--sections", default="1,2,3,4")
    ap.add_argument("--machine", default="?")
    ap.add_argument("--timing", help="timing.md written by run-all.sh")
    ap.add_argument("--jobs", default="?")
    ap.add_argument("--evals", default="50000")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--commands", required=True)
    ap.add_argument("--grids", default="grid20 grid40 grid60")
    ap.add_argument("--uav-times", default="0.1 1 5")
    a = ap.parse_args()
    a.root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    with open(a.commands) as f:
        a.commands = [l.rstrip("\n") for l in f if l.strip()]
    lines = [BEGIN, ""]
    mode = "`benchmark/run-all.sh --quick` (smoke run: few runs, short times)" if a.quick else "`benchmark/run-all.sh`"
    timing = open(a.timing).read().strip() if a.timing and os.path.exists(a.timing) else ""
    lines += [f"Generated by {mode} (binaries from the build directory's benchmark/) on a "
              f"{a.machine}. Data and plots under `{os.path.relpath(a.out, a.root)}/` (not committed); "
              "the Planner Arena databases are the `*.db` files there (load them at plannerarena.org or a "
              "local Planner Arena). p = two-sided Wilcoxon rank-sum p-value of MCOA against the row's "
              "planner (scipy.stats.ranksums), a failed run ranking worst.", ""]
    if timing:
        lines += ["Wall time of the runs (GNU parallel over run-range shards):", "", timing, ""]
    summary = []
    # Every section whose data is in --out (sections may have been run separately).
    for fn in (section1, section2, section3, section4):
        s = fn(a, lines)
        if s:
            summary += s
    lines += ["## 5. Summary: where MCOA wins and where it loses", ""]
    lines += ["Generated from the tables above (win / loss = significant at alpha 0.05 with the lower / higher "
              "mean; percentages are MCOA's mean relative to the other's, negative = MCOA lower = better):", ""]
    lines += summary or ["- (no data)"]
    lines += ["", END]
    block = "\n".join(lines) + "\n"

    text = open(a.results).read() if os.path.exists(a.results) else "# Benchmark results\n\n"
    if BEGIN in text and END in text:
        i, j = text.index(BEGIN), text.index(END) + len(END)
        text = text[:i] + block.rstrip("\n") + text[j:]
    else:
        text = text.rstrip("\n") + "\n\n" + block
    with open(a.results, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
