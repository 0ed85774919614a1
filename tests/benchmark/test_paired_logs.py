#!/usr/bin/python3
"""benchmark/analysis/paired_logs.py on real logs: two worlds' folders of mcoa_benchmark runs
(MCOA and the null optimizer, 6 seeds each at 0.05 s on grid20, 3 on grid40), every run counted,
the means those of the runs' own costs, the pairs split into lower / higher / equal; and its
refusals (no log, an unknown reference) with exit code 1 and a message, and those of
bench_tables.py (a missing log or database).
Usage: test_paired_logs.py MCOA_BENCHMARK WORK_DIR"""
import glob
import os
import re
import shutil
import subprocess
import sys

bench, work = sys.argv[1], sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
script = os.path.join(here, "..", "..", "benchmark", "analysis", "paired_logs.py")
sys.path.insert(0, os.path.dirname(script))
import bench_tables  # noqa: E402

shutil.rmtree(work, ignore_errors=True)
for world, runs in (("grid20", 6), ("grid40", 3)):
    subprocess.run([bench, "--scenario", world, "--planners", "MCOA,Random", "--runs", str(runs), "--seed", "1",
                    "--budget", "time", "--time", "0.05", "--optimum-time", "0", "--no-db", "-q",
                    "--out", os.path.join(work, world)], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
out = subprocess.run(["/usr/bin/python3", script, work], check=True, capture_output=True, text=True).stdout
rows = {m.group(1): m.groups()[1:] for m in re.finditer(r"^\| (\S+) \| (\d+)/(\d+) \| ([\d.]+) \| (\d+) / (\d+) \| (\S+) \|$",
                                                         out, re.M)}
fail = []
if set(rows) != {"MCOA", "Random"}:
    fail.append(f"rows {sorted(rows)}, expected MCOA and Random:\n{out}")
else:
    costs = {}
    for world in ("grid20", "grid40"):
        for path in glob.glob(os.path.join(work, world, "*.log")):
            e = bench_tables.from_log(path)
            for label in e.planners:
                costs.setdefault(label, []).extend(r["raw_cost"] for r in e.runs[label])
    for label, (ok, n, mean, lower, higher, p) in rows.items():
        if int(n) != 9 or int(ok) != 9:
            fail.append(f"{label}: {ok}/{n} runs, expected 9/9 (every run solves grid20 and grid40)")
        expected = sum(costs[label]) / len(costs[label])
        if abs(float(mean) - expected) > 0.05:
            fail.append(f"{label}: mean {mean}, the runs' own mean is {expected:.3f}")
        if int(lower) + int(higher) > 9:
            fail.append(f"{label}: {lower} lower and {higher} higher of 9 pairs")
    if rows["MCOA"][3:] != ("0", "0", "-"):
        fail.append(f"the reference's own row: {rows['MCOA']}")
for args, words in (([os.path.join(work, "none")], "no mcoa_benchmark log"), ([work, "--ref", "XYZ"], "no planner 'XYZ'")):
    r = subprocess.run(["/usr/bin/python3", script] + args, capture_output=True, text=True)
    if r.returncode != 1 or words not in r.stderr:
        fail.append(f"{args}: exit {r.returncode}, stderr {r.stderr!r}, expected 1 and '{words}'")
# bench_tables.py, which paired_logs.py builds on, on inputs that are not there: a message and
# exit 1, not a traceback, and no empty database left where sqlite3 would have created one.
tables = os.path.join(os.path.dirname(script), "bench_tables.py")
for missing in (os.path.join(work, "missing.log"), os.path.join(work, "missing.db")):
    r = subprocess.run(["/usr/bin/python3", tables, missing], capture_output=True, text=True)
    if r.returncode != 1 or not r.stderr.startswith("bench_tables.py: ") or "Traceback" in r.stderr \
            or os.path.exists(missing):
        fail.append(f"bench_tables.py {missing}: exit {r.returncode}, stderr {r.stderr[-300:]!r}")
print("\n".join(fail) if fail else "paired_logs.py: OK")
sys.exit(1 if fail else 0)
