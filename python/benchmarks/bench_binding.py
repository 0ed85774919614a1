#!/usr/bin/python3
"""What the Python binding costs (benchmark/RESULTS.md, "The Python module (issue 27)").

1. A C++ objective (the paper's 5-UAV cost, PaperCost) run from Python against the same runs of
   the C++ program paper_uav (same optimizer, seeds and budget; identical results): the median
   wall time per run of each. paper_uav's time_s is measured around Algorithm::run inside the
   program; Python's around Optimizer.run (the whole call).
2. A batch objective and 3. a point objective: the same run (optimizer, seed, population,
   evaluations) on a C++ problem (the sphere in d dimensions, test_problem) and on a Python
   objective that returns the same values (it calls that C++ problem: f = lambda X: cxx(X)), so
   the two runs do the same work. The binding's own cost per evaluation is what the Python run
   takes beyond the C++ run and beyond the objective itself:
       (T_python_run - T_cxx_run - (T_objective - T_cxx_arithmetic)) / evaluations,
   with T_objective the time of the same objective calls made directly from Python (the same
   array shapes, views of one buffer as in the run, the same number of calls) and T_cxx_arithmetic the C++ sphere's own arithmetic
   (one call on all the evaluated rows at once, where any call overhead vanishes). A NumPy
   objective (einsum) is timed beside it for scale.

    flock /tmp/ompl-mcoa-measure.lock env PYTHONPATH=build/python /usr/bin/python3 \\
        python/benchmarks/bench_binding.py --paper-uav build/benchmark/paper_uav
"""
import argparse
import csv
import io
import statistics
import subprocess
import time

import numpy as np

import ompl_mcoa as om


def paper_cost(paper_uav, runs, iterations):
    out = subprocess.run([paper_uav, "--algorithms", "MCOA", "--runs", str(runs), "--iterations", str(iterations)],
                         capture_output=True, text=True, check=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    problem = om.PaperCost()
    wall, cpu = [], []
    for row in rows:
        opt = om.Optimizer("MCOA", population_size=50, seed=int(row["seed"]), threads=1)
        t0, c0 = time.perf_counter(), time.thread_time()
        r = opt.run(problem, iterations)
        cpu.append(time.thread_time() - c0)
        wall.append(time.perf_counter() - t0)
        assert r.evaluations == int(row["evaluations"]) and abs(r.fun - float(row["total"])) <= 1e-9 * r.fun, row
    cxx_wall = statistics.median(float(r["time_s"]) for r in rows)
    cxx_cpu = statistics.median(float(r["cpu_s"]) for r in rows)
    py_wall, py_cpu = statistics.median(wall), statistics.median(cpu)
    evals = int(statistics.median(int(r["evaluations"]) for r in rows))
    print(f"1. PaperCost, MCOA 50 x {iterations} ({evals} evaluations, the same results), {runs} runs, median per run: "
          f"paper_uav {cxx_wall * 1e3:.1f} ms wall, {cxx_cpu * 1e3:.1f} ms CPU; Python {py_wall * 1e3:.1f} ms wall, "
          f"{py_cpu * 1e3:.1f} ms CPU; ratio {py_wall / cxx_wall:.3f} wall, {py_cpu / cxx_cpu:.3f} CPU")


def best_of(k, fn):
    """The least CPU time of this thread over k calls of fn() (the runs are on it: one thread,
    the GIL released but the same thread), and the last result."""
    best, result = float("inf"), None
    for _ in range(k):
        t0 = time.thread_time()
        result = fn()
        best = min(best, time.thread_time() - t0)
    return best, result


def objective_overhead(algorithm, batch, dim, evaluations, repeats):
    lo, hi = [-100.0] * dim, [100.0] * dim
    cxx = om.test_problem("sphere", dim, -100.0, 100.0)
    same = lambda x: cxx(x)  # noqa: E731  (the C++ values: the same run)
    numpy = (lambda X: np.einsum("ij,ij->i", X, X)) if batch else (lambda x: float(np.dot(x, x)))  # noqa: E731
    shapes = []
    run = lambda p: om.Optimizer(algorithm, population_size=50, seed=1).run(p, 10**6,  # noqa: E731
                                                                            max_evaluations=evaluations)
    run(om.FunctionProblem(lambda X: shapes.append(X.shape) or same(X), lo, hi, batch=batch))
    t_cxx, r_cxx = best_of(repeats, lambda: run(cxx))
    t_py, r_py = best_of(repeats, lambda: run(om.FunctionProblem(same, lo, hi, batch=batch)))
    t_np, _ = best_of(repeats, lambda: run(om.FunctionProblem(numpy, lo, hi, batch=batch)))
    assert r_cxx.evaluations == r_py.evaluations == evaluations and np.array_equal(r_cxx.x, r_py.x)
    buf = np.random.default_rng(1).uniform(-100, 100, (max(s[0] for s in shapes) if batch else 1, dim))
    arrays = [buf[:s[0]] if batch else buf[0] for s in shapes]  # views of one buffer, as in the run

    def objective_alone():
        for a in arrays:
            same(a)

    t_objective, _ = best_of(repeats, objective_alone)
    rows = np.random.default_rng(2).uniform(-100, 100, (evaluations, dim))
    t_arith, _ = best_of(repeats, lambda: cxx(rows))
    per = (t_py - t_cxx - (t_objective - t_arith)) / evaluations
    print(f"{'2. batch' if batch else '3. point'} objective, {algorithm}, sphere d = {dim}, population 50, "
          f"{evaluations} evaluations in {len(shapes)} calls (least CPU time of {repeats}): C++ run {t_cxx * 1e3:.1f} ms, "
          f"Python run {t_py * 1e3:.1f} ms (NumPy objective {t_np * 1e3:.1f} ms), the objective's calls alone "
          f"{t_objective * 1e3:.1f} ms, C++ arithmetic {t_arith * 1e3:.2f} ms: binding {per * 1e6:.3f} us per "
          f"evaluation")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--paper-uav", help="the paper_uav program (skip part 1 without it)")
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--iterations", type=int, default=1000)
    ap.add_argument("--dim", type=int, default=30)
    ap.add_argument("--evaluations", type=int, default=200000)
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    if args.paper_uav:
        paper_cost(args.paper_uav, args.runs, args.iterations)
    for algorithm in ("MCOA", "GWO"):
        objective_overhead(algorithm, True, args.dim, args.evaluations, args.repeats)
    for algorithm in ("MCOA", "GWO"):
        objective_overhead(algorithm, False, args.dim, args.evaluations, args.repeats)


if __name__ == "__main__":
    main()
