"""Reads a benchmark database (the SQLite file ompl_benchmark_statistics builds from a
mcoa_benchmark log, Planner Arena's format) into plain rows: lists of dicts, one per row,
column names as the database has them (OMPL's property names with '_' for ' ')."""
import os
import sqlite3

_PREFIX = "geometric_"  # OMPL's planner names in the database: geometric_MCOA


def _connect(path):
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no such benchmark database")
    con = sqlite3.connect(f"file:{os.path.abspath(path)}?mode=ro", uri=True)
    con.row_factory = sqlite3.Row
    try:
        tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
    except sqlite3.DatabaseError as e:
        con.close()
        raise ValueError(f"{path}: not a benchmark database ({e})") from None
    missing = {"experiments", "plannerConfigs", "runs"} - tables
    if missing:
        con.close()
        raise ValueError(f"{path}: not a benchmark database (no table {', '.join(sorted(missing))})")
    return con, tables


def _rows(con, sql):
    return [dict(r) for r in con.execute(sql)]


def read_runs(path):
    """Every run, with 'experiment' (the experiment's name) and 'planner' (its name as the
    benchmark wrote it, e.g. 'MCOA' or 'MCOA(opposition=off)', without OMPL's 'geometric_')
    beside the run's own columns (time, solved, evaluations, raw_cost, stop_reason, ...)."""
    con, _ = _connect(path)
    try:
        rows = _rows(con, "SELECT e.name AS experiment, p.name AS planner, r.* FROM runs r "
                          "JOIN experiments e ON e.id = r.experimentid JOIN plannerConfigs p ON p.id = r.plannerid "
                          "ORDER BY r.id")
    finally:
        con.close()
    for r in rows:
        if r["planner"].startswith(_PREFIX):
            r["planner"] = r["planner"][len(_PREFIX):]
    return rows


def read_benchmark(path):
    """The whole database: {'experiments': [...], 'planners': [...], 'runs': read_runs(path),
    'progress': [...] (the progress table's rows: runid, time, best_cost, ...; empty when the
    benchmark recorded none)}. FileNotFoundError for a missing file, ValueError for a file that is
    not a benchmark database."""
    con, tables = _connect(path)
    try:
        out = {
            "experiments": _rows(con, "SELECT * FROM experiments ORDER BY id"),
            "planners": _rows(con, "SELECT * FROM plannerConfigs ORDER BY id"),
            "progress": _rows(con, "SELECT * FROM progress ORDER BY runid, time") if "progress" in tables else [],
        }
    finally:
        con.close()
    for p in out["planners"]:
        if p["name"].startswith(_PREFIX):
            p["name"] = p["name"][len(_PREFIX):]
    out["runs"] = read_runs(path)
    return out
