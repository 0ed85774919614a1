#!/usr/bin/python3
"""The study scripts (objective-study.sh, route-study.sh) refuse bad arguments with exit code 2,
one line naming the option and what is accepted, and write nothing: an unknown part, planner
group or objective, a time limit that is not a number of seconds in (0, 86400], no limit at all,
a count that is not a positive integer (benchmark/experiments/study-args.sh). About 1 s.
Usage: test_study_args.py SOURCE_DIR BUILD_DIR WORK_DIR"""
import os
import shutil
import signal
import subprocess
import sys

src, build, work = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(work, ignore_errors=True)
CASES = {
    "objective-study.sh": [
        (["--parts", "time,nope"], "--parts: unknown 'nope' (one or more of: time evals)"),
        (["--parts", ","], "--parts: unknown '' (one or more of: time evals)"),
        (["--planners", "seeded,sideways"], "--planners: unknown 'sideways' (one or more of: seeded cold ompl curved)"),
        (["--objectives", "turn,wiggle"], "--objectives: unknown 'wiggle' (one or more of: turn aol curvature "
                                          "clearance turn-hard curvature-hard uav-limits uav-limits-hard)"),
        (["--limits", "0.1 abc"], "--limits: 'abc' is not a number of seconds in (0, 86400]"),
        (["--limits", "0"], "--limits: '0' is not a number of seconds in (0, 86400]"),
        (["--limits", "90000"], "--limits: '90000' is not a number of seconds in (0, 86400]"),
        (["--limits", " "], "--limits names no time limit"),
        (["--seeds", "0"], "'0' is not a positive integer"),
    ],
    "route-study.sh": [
        (["--parts", "main,extra"], "--parts: unknown 'extra' (one or more of: main ablation)"),
        (["--limits", "1e3"], "--limits: '1e3' is not a number of seconds in (0, 86400]"),
        (["--maps", "-2"], "'-2' is not a positive integer"),
    ],
}
fail = []
for script, cases in CASES.items():
    for args, message in cases:
        out = os.path.join(work, "out")
        # A script that does not refuse starts the study: its process group is stopped after 20 s.
        p = subprocess.Popen([os.path.join(src, "benchmark", "experiments", script), "--build", build, "--out", out]
                             + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             start_new_session=True)
        try:
            stdout, stderr = p.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            stdout, stderr = p.communicate()
        want = f"{script}: {message}\n"
        if p.returncode != 2 or stderr != want or stdout:
            fail.append(f"{script} {args}: exit {p.returncode}, stderr {stderr[:300]!r}, stdout {stdout[:200]!r}; "
                        f"expected exit 2 and {want!r}")
        if os.path.exists(out):
            fail.append(f"{script} {args}: wrote {out}")
            shutil.rmtree(out)
for f in fail:
    print("FAIL:", f)
print(f"{sum(len(c) for c in CASES.values()) - len(fail)} of {sum(len(c) for c in CASES.values())} refusals as "
      "expected" if not fail else "")
sys.exit(1 if fail else 0)
