#!/usr/bin/python3
"""The least CPU time of each benchmark over its repetitions, from Google Benchmark's JSON.

    ./build/benchmark/bench_uav --benchmark_repetitions=10 --benchmark_format=json | \\
        /usr/bin/python3 benchmark/analysis/bench_least.py

Prints one line per benchmark: its name and the least, over the repetitions, of its "s/eval"
counter when it has one, else of its CPU time per iteration, in nanoseconds. The least is the
figure least disturbed by other processes on a shared machine (benchmark/RESULTS.md).
"""
import json
import sys

UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def main():
    data = json.load(sys.stdin)
    least = {}
    for b in data["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        seconds = b["s/eval"] if "s/eval" in b else b["cpu_time"] * UNIT[b["time_unit"]]
        name = b["run_name"] + (f" [{b['label']}]" if b.get("label") else "")
        least[name] = min(least.get(name, float("inf")), seconds)
    for name, seconds in least.items():
        print(f"{name:60s} {seconds * 1e9:14.1f} ns")


if __name__ == "__main__":
    main()
