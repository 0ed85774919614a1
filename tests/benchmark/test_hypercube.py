#!/usr/bin/python3
"""Smoke test of mcoa_hypercube (benchmark/experiments/hypercube.cpp): one short run of MCOA and PRM on the
4-D narrow-passage hypercube, then the log (read with benchmark/analysis/ompl_log.py), the table and the
database are checked for structure, and bad input for exit code 2 with a message naming the
option. Solving is stochastic under a time limit, so success is not asserted; what must hold
whatever the planners do is: one run per planner, its seed, a solved run re-checked correct by
Benchmark, a first-exact time no later than the run, "gave up early" only for an unsolved run that
returned before the limit, and the table agreeing with the log.

Usage: test_hypercube.py MCOA_HYPERCUBE WORK_DIR"""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "benchmark", "analysis"))
import ompl_log  # noqa: E402

exe, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


limit = 0.5
log_path = os.path.join(work, "sub", "hypercube_4.log")
res = subprocess.run([exe, "--dimension", "4", "--runs", "1", "--time", str(limit), "--planners", "MCOA,prm",
                      "--seed", "7", "--out", log_path, "-q"], capture_output=True, text=True, timeout=120)
print(res.stdout)
print(res.stderr, file=sys.stderr)
check(res.returncode == 0, "exit code %d, expected 0" % res.returncode)
check(os.path.isfile(log_path), "no log at " + log_path)
if os.path.isfile(log_path):
    log = ompl_log.read(log_path)
    expected = "OMPL version " + os.environ.get("OMPL_MCOA_OMPL_VERSION", "(OMPL_MCOA_OMPL_VERSION not set)")
    check(log.version_line == expected, "version line '%s', expected '%s'" % (log.version_line, expected))
    check(log.experiment == "Hypercube", "experiment '%s'" % log.experiment)
    check(log.param("num_dims") == "4" and log.param("corridor_width") == "0.1" and log.param("range") == "0.05",
          "experiment parameters %s" % log.params)
    check([p.label for p in log.planners] == ["MCOA", "PRM"], "planners %s" % [p.name for p in log.planners])
    for p in log.planners:
        check(len(p.runs) == 1, "%s: %d runs" % (p.label, len(p.runs)))
        if not p.runs:
            continue
        run = p.runs[0]
        solved = run.get("solved BOOLEAN") == "1" and run.get("approximate solution BOOLEAN") == "0"
        time = float(run["time REAL"])
        first = run.get("first exact solution time REAL")
        early = run.get("gave up early BOOLEAN")
        check(run.get("seed INTEGER") == "7" and run.get("run index INTEGER") == "0", p.label + ": seed/run index")
        check(first is not None and early in ("0", "1"), p.label + ": the program's run properties are missing")
        if solved:
            check(run.get("correct solution BOOLEAN") == "1", p.label + ": solved but not a correct path")
            check(first != "nan" and 0 <= float(first) <= time + 1e-6, p.label + ": first exact time " + str(first))
            check(early == "0", p.label + ": solved yet 'gave up early'")
        else:
            check(first == "nan", p.label + ": unsolved but a first exact time " + str(first))
            check(early == ("1" if time < 0.99 * limit else "0"), p.label + ": 'gave up early' %s at %g s" % (early, time))
        # The table line agrees with the log.
        m = re.search(r"^%s\s+(\d)/1\s+(\d)/1\s+(\d)/1\s+([0-9.]+)\s+(\S+)$" % p.label, res.stdout, re.M)
        check(m is not None, p.label + ": no table line")
        if m:
            check(m.group(1) == ("1" if solved else "0") and m.group(3) == early, p.label + ": table " + m.group(0))
            check(abs(float(m.group(4)) - time) < 1e-3, p.label + ": table time " + m.group(4))
    if shutil.which("ompl_benchmark_statistics"):
        db = os.path.join(work, "sub", "hypercube_4.db")
        check(os.path.getsize(db) > 0 if os.path.exists(db) else False, "no database " + db)
        check("database: " + db in res.stdout, "the database is not announced")

# benchmark/analysis/first_path.py pools the first exact path's time over logs: on the log twice
# it counts two runs per planner, the solved ones as the log says, and a missing log exits 2.
fp = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "benchmark", "analysis", "first_path.py")
if os.path.isfile(log_path):
    r = subprocess.run([sys.executable, fp, log_path, log_path], capture_output=True, text=True, timeout=60)
    check(r.returncode == 0, "first_path.py: exit code %d (%s)" % (r.returncode, r.stderr))
    for p in ompl_log.read(log_path).planners:
        run = p.runs[0]
        solved = run.get("solved BOOLEAN") == "1" and run.get("approximate solution BOOLEAN") == "0"
        m = re.search(r"^%s\s+(\d+)\s+(\d+)\s+(\S+)" % p.label, r.stdout, re.M)
        check(m is not None and m.group(1) == "2" and m.group(2) == ("2" if solved else "0"),
              "first_path.py: %s line in %r" % (p.label, r.stdout))
        if m and solved:
            first = float(run["first exact solution time REAL"])
            check(abs(float(m.group(3)) - first) < 1e-3, "first_path.py: %s median %s, the log %g" % (p.label, m.group(3), first))
        if m and not solved:
            check(m.group(3) == "-", "first_path.py: %s unsolved but median %s" % (p.label, m.group(3)))
r = subprocess.run([sys.executable, fp, os.path.join(work, "no-such.log")], capture_output=True, text=True, timeout=60)
check(r.returncode == 2 and "no-such.log" in r.stderr, "first_path.py on a missing log: %d %r" % (r.returncode, r.stderr))

# The projection planners in 2-D, where OMPL's default projection (the identity) aborts: each
# gets the factory's safe projection (OmplPlanners.h), so the program runs to its end.
proj_log = os.path.join(work, "proj", "hypercube_2.log")
res2 = subprocess.run([exe, "--dimension", "2", "--runs", "1", "--time", "0.1", "--planners",
                       "KPIECE1,BKPIECE1,LBKPIECE1,SBL,STRIDE", "--out", proj_log, "--no-db", "-q"],
                      capture_output=True, text=True, timeout=120)
check(res2.returncode == 0, "2-D projection planners: exit code %d (%s)" % (res2.returncode, res2.stderr[-300:]))
if os.path.isfile(proj_log):
    check([p.label for p in ompl_log.read(proj_log).planners] == ["KPIECE1", "BKPIECE1", "LBKPIECE1", "SBL", "STRIDE"],
          "2-D projection planners: the log's planners")
else:
    check(False, "2-D projection planners: no log at " + proj_log)

# --version: exit code 0 and one line naming the program, the version, the source revision and OMPL.
r = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=60)
check(r.returncode == 0 and re.fullmatch(r"mcoa_hypercube \(ompl-mcoa \d+\.\d+\.\d+, revision [0-9a-z-]+, OMPL "
                                         r"\d+\.\d+\.\d+\)\n", r.stdout) is not None,
      "--version: %d %r" % (r.returncode, r.stdout))

# Bad input: exit code 2, the option and its range named, no log written.
bad = [(["--dimension", "1"], "--dimension: 1 is outside [2, 32]"),
       (["--dimension", "6x"], "--dimension: '6x' is not an integer in [2, 32]"),
       (["--runs", "0"], "--runs: 0 is outside [1, 100000]"),
       (["--runs=-2"], "--runs: -2 is outside [1, 100000]"),
       (["--time", "0"], "--time: 0 is outside (0, 86400]"),
       (["--time", "inf"], "--time: inf is outside (0, 86400]"),
       (["--seed", "0"], "--seed: 0 is outside [1, 4294967295]"),
       (["--width", "0.5"], "--width: 0.5 is outside (0, 0.5)"),
       (["--range", "-1"], "--range: -1 is outside (0, 2]"),
       (["--planners", "NoSuchPlanner"], "--planners: unknown planner 'NoSuchPlanner'; valid names: MCOA"),
       (["--planners", "MCOA,MCOA"], "--planners: 'MCOA' is listed twice"),
       (["--planners", "PRM/range"], "'range' is not param=value"),
       (["--planners", "EST//"], "planner spec 'EST//': parameter 1 is empty"),
       (["--planners", "PRM/range=0.1/range=0.2"], "planner spec 'PRM/range=0.1/range=0.2': parameter 'range' is given twice"),
       (["--planners", "MCOA/population_size=0"], "population_size"),
       (["--out", work], "--out: '%s' is a directory" % work),
       (["--no-such-option"], "no-such-option")]
bad_log = os.path.join(work, "bad.log")
for args, message in bad:
    base = {"--dimension": "4", "--runs": "1", "--time": "0.1", "--out": bad_log}
    given = [base_arg for k, v in base.items() if not any(a == k or a.startswith(k + "=") for a in args) for base_arg in (k, v)]
    r = subprocess.run([exe, "-q"] + given + args,
                       capture_output=True, text=True, timeout=60)
    check(r.returncode == 2, "%s: exit code %d, expected 2" % (args, r.returncode))
    check(message in r.stderr, "%s: message '%s' lacks '%s'" % (args, r.stderr.strip(), message))
check(not os.path.exists(bad_log), "bad input wrote a log")

if failures:
    sys.exit(1)
print("mcoa_hypercube: log, table, database and bad input as expected")
