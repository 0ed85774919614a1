#!/usr/bin/python3
"""Compares two Planner Arena databases built by ompl_benchmark_statistics run by run, ignoring
what depends on the clock or the machine (times, memory, host, date, cpu, setup text, progress
samples). Exit status 0 when equal, 1 with the first differences otherwise.

    /usr/bin/python3 tests/benchmark/compare_db.py single.db merged.db"""
import sqlite3
import sys

# Run properties whose value depends on time or the machine, not on the seeded computation, as
# mcoa_benchmark logs them (test_shards.py and test_slurm.py compare logs without them).
VOLATILE_PROPERTIES = {"time REAL", "memory REAL", "simplify time REAL", "first solution time REAL",
                       "co_planner time REAL", "first_path time REAL"}
# The same as database columns (ompl_benchmark_statistics: the name without its type, spaces as
# underscores), and the database's own ids.
VOLATILE_RUN = {p.rsplit(" ", 1)[0].replace(" ", "_") for p in VOLATILE_PROPERTIES} | {"id", "experimentid", "plannerid"}
VOLATILE_EXP = {"id", "totaltime", "hostname", "cpuinfo", "date", "setup"}


def rows(db, table, volatile, order):
    con = sqlite3.connect(db)
    cols = [r[1] for r in con.execute(f"PRAGMA table_info({table})")]
    keep = [c for c in cols if c not in volatile]
    data = con.execute(f"SELECT {', '.join(keep)} FROM {table} ORDER BY {order}").fetchall()
    return keep, data


def main():
    a, b = sys.argv[1], sys.argv[2]
    problems = []
    for table, volatile, order in (("experiments", VOLATILE_EXP, "id"),
                                   ("plannerConfigs", {"id"}, "id"),
                                   ("runs", VOLATILE_RUN, "plannerid, run_index")):
        ca, ra = rows(a, table, volatile, order)
        cb, rb = rows(b, table, volatile, order)
        if ca != cb:
            problems.append(f"{table}: columns differ: {sorted(set(ca) ^ set(cb))}")
            continue
        if len(ra) != len(rb):
            problems.append(f"{table}: {len(ra)} rows vs {len(rb)}")
            continue
        for i, (x, y) in enumerate(zip(ra, rb)):
            for c, u, v in zip(ca, x, y):
                if u != v:
                    problems.append(f"{table} row {i} column {c}: {u!r} vs {v!r}")
    if problems:
        print("\n".join(problems[:30]))
        sys.exit(1)
    print(f"{a} and {b}: same runs (volatile columns ignored)")


if __name__ == "__main__":
    main()
