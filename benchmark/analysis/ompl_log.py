#!/usr/bin/python3
"""Reader and writer of ompl::tools::Benchmark log files (OMPL 1.5.2's format, the one
ompl_benchmark_statistics parses), shared by merge_logs.py and bench_tables.py.

    import ompl_log
    log = ompl_log.read("results/grid20/grid20-paper.log")
    for p in log.planners:
        print(p.name, len(p.runs), p.runs[0]["raw cost REAL"])
    ompl_log.write(log, "copy.log")

write(read(f)) reproduces f byte for byte (tested by tests/benchmark)."""
import math


class Planner:
    def __init__(self, name):
        self.name = name          # "geometric_MCOA"
        self.common = []          # raw "key = value" lines, in file order
        self.properties = []      # "raw cost REAL", ... in file order
        self.runs = []            # one dict property -> string value per run ("" when absent)
        self.progress_names = None  # None when the planner reported no progress properties
        self.progress = []        # one list of samples per run; a sample is a list of strings

    @property
    def label(self):
        for prefix in ("geometric_", "control_"):
            if self.name.startswith(prefix):
                return self.name[len(prefix):]
        return self.name


class Log:
    def __init__(self):
        self.version_line = ""
        self.experiment = ""
        self.params = []          # (key "name TYPE", value) in file order
        self.host = ""
        self.date = ""
        self.setup = []           # lines between <<<| and |>>>
        self.cpuinfo = []
        self.seed = ""
        self.max_time = ""
        self.max_mem = ""
        self.run_count = ""
        self.total_time = ""
        self.enum_lines = []      # "1 enum type" then the enum lines
        self.planners = []

    def param(self, name, default=None):
        for key, value in self.params:
            if key.split(" ")[0] == name:
                return value
        return default

    def set_param(self, name, value):
        for i, (key, _) in enumerate(self.params):
            if key.split(" ")[0] == name:
                self.params[i] = (key, value)
                return
        raise KeyError(name)


class _Lines:
    def __init__(self, path):
        with open(path) as f:
            self.lines = f.read().split("\n")
        self.i = 0
        self.path = path

    def next(self):
        if self.i >= len(self.lines):
            raise ValueError(f"{self.path}: unexpected end of file")
        line = self.lines[self.i]
        self.i += 1
        return line

    def expect_count(self, suffix):
        line = self.next()
        if not line.endswith(suffix):
            raise ValueError(f"{self.path}:{self.i}: expected '<n> {suffix}', got '{line}'")
        return int(line.split()[0])

    def block(self):
        line = self.next()
        if line != "<<<|":
            raise ValueError(f"{self.path}:{self.i}: expected '<<<|', got '{line}'")
        out = []
        while True:
            line = self.next()
            if line.startswith("|>>>"):
                return out
            out.append(line)


def read(path):
    """Parses one Benchmark log; raises ValueError naming the file and line on a bad format."""
    r = _Lines(path)
    log = Log()
    log.version_line = r.next()
    line = r.next()
    if not line.startswith("Experiment "):
        raise ValueError(f"{path}:{r.i}: expected 'Experiment NAME'")
    log.experiment = line[len("Experiment "):]
    for _ in range(r.expect_count("experiment properties")):
        key, _, value = r.next().partition(" = ")
        log.params.append((key, value))
    log.host = r.next()[len("Running on "):]
    log.date = r.next()[len("Starting at "):]
    log.setup = r.block()
    log.cpuinfo = r.block()
    log.seed = r.next().split()[0]
    log.max_time = r.next().split()[0]
    log.max_mem = r.next().split()[0]
    log.run_count = r.next().split()[0]
    log.total_time = r.next().split()[0]
    nenum = r.expect_count("enum type")
    log.enum_lines = [r.next() for _ in range(nenum)]
    for _ in range(r.expect_count("planners")):
        p = Planner(r.next())
        for _ in range(r.expect_count("common properties")):
            p.common.append(r.next())
        for _ in range(r.expect_count("properties for each run")):
            p.properties.append(r.next())
        for _ in range(r.expect_count("runs")):
            values = r.next().split("; ")[:-1]
            if len(values) != len(p.properties):
                raise ValueError(f"{path}:{r.i}: {len(values)} values for {len(p.properties)} properties")
            p.runs.append(dict(zip(p.properties, values)))
        line = r.next()
        if line != ".":
            if not line.endswith("progress properties for each run"):
                raise ValueError(f"{path}:{r.i}: expected '.' or progress properties, got '{line}'")
            p.progress_names = [r.next() for _ in range(int(line.split()[0]))]
            for _ in range(r.expect_count("runs")):
                samples = r.next().split(";")[:-1]
                p.progress.append([s.split(",")[:-1] for s in samples])
            if r.next() != ".":
                raise ValueError(f"{path}:{r.i}: expected '.' after the progress data")
        log.planners.append(p)
    return log


def write(log, path):
    out = [log.version_line, "Experiment " + log.experiment, f"{len(log.params)} experiment properties"]
    out += [f"{k} = {v}" for k, v in log.params]
    out += ["Running on " + log.host, "Starting at " + log.date, "<<<|"] + log.setup + ["|>>>", "<<<|"] + log.cpuinfo + ["|>>>",
            f"{log.seed} is the random seed", f"{log.max_time} seconds per run", f"{log.max_mem} MB per run",
            f"{log.run_count} runs per planner", f"{log.total_time} seconds spent to collect the data",
            f"{len(log.enum_lines)} enum type"] + log.enum_lines
    out.append(f"{len(log.planners)} planners")
    for p in log.planners:
        out.append(p.name)
        out.append(f"{len(p.common)} common properties")
        out += p.common
        out.append(f"{len(p.properties)} properties for each run")
        out += p.properties
        out.append(f"{len(p.runs)} runs")
        for run in p.runs:
            out.append("".join(run.get(k, "") + "; " for k in p.properties))
        if p.progress_names is not None:
            out.append(f"{len(p.progress_names)} progress properties for each run")
            out += p.progress_names
            out.append(f"{len(p.progress)} runs")
            for samples in p.progress:
                out.append("".join("".join(v + "," for v in s) + ";" for s in samples))
        out.append(".")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def value(run, prop):
    """A run property as a float (NaN when absent, empty, 'nan' or not a number)."""
    text = run.get(prop, "")
    try:
        return float(text)
    except ValueError:
        return math.nan
