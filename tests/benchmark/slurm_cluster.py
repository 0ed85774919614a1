#!/usr/bin/python3
"""A private single-node Slurm cluster on localhost for the tests of benchmark/cluster/
(test_slurm.py, test_slurm_faults.py): munged, slurmctld and slurmd of Debian's slurm-wlm and
munge, with a configuration generated in a fresh temporary folder: its own munge key and
socket, free TCP ports, state and spool folders, the node's CPUs and RealMemory from
`slurmd -C`, SlurmUser root. Daemons already running on the machine (a real cluster's) are not
touched: every path and port is the test's own, and the clients reach the test's controller
through SLURM_CONF.

main(experiments) starts it, runs experiments(tmp, env), and stops every daemon by its pid on
the way out, also on failure, SIGTERM or SIGINT; the daemons receive SIGTERM from the kernel if
the test is killed (PR_SET_PDEATHSIG). Every wait is bounded (DEADLINE seconds in all, below
ctest's timeout). Exit 77 (ctest: skipped) when not root, as slurmd must run jobs as root here;
missing Slurm or munge programs fail the test (scripts/setup.sh installs them)."""
import ctypes
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, os.path.join(root, "benchmark", "analysis"))
from compare_db import VOLATILE_PROPERTIES  # noqa: E402  (this script's folder)

PY = "/usr/bin/python3"
SUBMIT = os.path.join(root, "benchmark", "cluster", "submit.sh")
DEADLINE = 240  # seconds for the whole test; ctest's TIMEOUT is 300
PROGRAMS = ("munged", "munge", "slurmctld", "slurmd", "sbatch", "scontrol", "squeue", "scancel", "sinfo")
NODE = "mcoatest1"
PARTITION = "mcoatest"
start_time = time.monotonic()
failures = []
daemons = []  # (name, Popen) in start order


def check(cond, what):
    print(f"{time.monotonic() - start_time:5.1f} s " + ("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)
    return cond


def left():
    return DEADLINE - (time.monotonic() - start_time)


def wait_for(what, predicate, timeout, daemon=None):
    """Polls predicate() until it returns a true value (returned) or timeout seconds (or the
    test's deadline) have passed, or the daemon (a Popen) has exited (None)."""
    end = time.monotonic() + min(timeout, max(0.0, left()))
    while True:
        v = predicate()
        if v:
            return v
        if daemon is not None and daemon.poll() is not None:
            print(f"gave up waiting for {what}: the daemon exited with status {daemon.returncode}", flush=True)
            return None
        if time.monotonic() >= end:
            print(f"timed out waiting for {what}", flush=True)
            return None
        time.sleep(0.5)


def free_ports(n):
    socks = []
    for _ in range(n):
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        socks.append(s)
    ports = [s.getsockname()[1] for s in socks]
    for s in socks:
        s.close()
    return ports


def die_with_parent():
    # PR_SET_PDEATHSIG = 1: the daemon gets SIGTERM when this script ends, however it ends.
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM, 0, 0, 0)


def start(name, cmd, env, log):
    out = open(log, "ab")
    p = subprocess.Popen(cmd, env=env, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                         preexec_fn=die_with_parent)
    out.close()
    daemons.append((name, p))
    return p


def stop_daemons():
    for name, p in reversed(daemons):
        if p.poll() is None:
            p.terminate()
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                print(f"{name} (pid {p.pid}) ignored SIGTERM: SIGKILL", flush=True)
                p.kill()
                p.wait(timeout=5)
    daemons.clear()


def on_signal(signum, _frame):
    raise SystemExit(f"signal {signum}")


def run(cmd, env, timeout=30, **kw):
    try:
        return subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=max(1.0, min(timeout, left())),
                              **kw)
    except subprocess.TimeoutExpired:
        return subprocess.CompletedProcess(cmd, 124, "", f"timed out: {' '.join(cmd)}")


def job_states(job, env):
    """{job id (array tasks as A_i): state} of every record of the job, {} when unknown."""
    r = run(["scontrol", "-o", "show", "job", str(job)], env, timeout=10)
    if r.returncode != 0:
        return {}
    states = {}
    for line in r.stdout.splitlines():
        jid = re.search(r"\bJobId=(\d+)", line)
        task = re.search(r"\bArrayTaskId=(\S+)", line)
        state = re.search(r"\bJobState=(\S+)", line)
        if jid and state:
            states[jid.group(1) + ("_" + task.group(1) if task else "")] = state.group(1)
    return states


FINAL = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "BOOT_FAIL", "DEADLINE",
         "PREEMPTED"}


def wait_final(job, env, timeout):
    def final():
        s = job_states(job, env)
        return s if s and all(v in FINAL for v in s.values()) else None
    return wait_for(f"job {job} to end", final, timeout) or job_states(job, env)


def write_config(tmp, ports, env):
    # The node as slurmd sees the hardware (CPUs, sockets, cores, RealMemory), under our name.
    r = run(["slurmd", "-C"], env, timeout=20)
    if r.returncode != 0 or "RealMemory=" not in r.stdout:
        raise RuntimeError(f"slurmd -C did not describe the node: {r.stdout.strip()} {r.stderr.strip()}")
    hw = re.sub(r"^NodeName=\S+\s*", "", r.stdout.splitlines()[0])
    conf = os.path.join(tmp, "slurm.conf")
    host = socket.gethostname().split(".")[0]
    with open(conf, "w") as f:
        f.write(f"""# Generated by tests/benchmark/test_slurm.py: a private one-node cluster.
ClusterName=mcoatest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={ports[0]}
SlurmdPort={ports[1]}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={tmp}/munge.socket
StateSaveLocation={tmp}/state
SlurmdSpoolDir={tmp}/spool
SlurmctldPidFile={tmp}/slurmctld.pid
SlurmdPidFile={tmp}/slurmd.pid
SlurmctldLogFile={tmp}/slurmctld.log
SlurmdLogFile={tmp}/slurmd.log
PlugStackConfig={tmp}/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=600
KillWait=5
NodeName={NODE} NodeAddr=127.0.0.1 {hw} State=UNKNOWN
PartitionName={PARTITION} Nodes={NODE} Default=YES MaxTime=INFINITE State=UP
""")
    open(os.path.join(tmp, "plugstack.conf"), "w").close()
    for d in ("state", "spool"):
        os.makedirs(os.path.join(tmp, d))
    return conf


def start_cluster(tmp, env):
    key = os.path.join(tmp, "munge.key")
    with open(os.open(key, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600), "wb") as f:
        f.write(os.urandom(1024))
    sock = os.path.join(tmp, "munge.socket")
    m = start("munged", ["munged", "-F", "--key-file", key, "--socket", sock, "--pid-file", f"{tmp}/munged.pid",
                     "--log-file", f"{tmp}/munged.log", "--seed-file", f"{tmp}/munged.seed"], env,
          f"{tmp}/munged.out")

    def munge_ok():
        r = subprocess.run(["munge", "-n", "-S", sock], capture_output=True, timeout=10)
        return r.returncode == 0
    if not check(wait_for("munged", munge_ok, 15, m), "munged answers on the test's socket"):
        return False

    conf = env["SLURM_CONF"]
    c = start("slurmctld", ["slurmctld", "-D", "-i", "-f", conf], env, f"{tmp}/slurmctld.out")
    ping = lambda: "is UP" in run(["scontrol", "ping"], env, timeout=10).stdout  # noqa: E731
    if not check(wait_for("slurmctld", ping, 30, c), "slurmctld is up"):
        return False
    d = start("slurmd", ["slurmd", "-D", "-N", NODE, "-f", conf], env, f"{tmp}/slurmd.out")

    def idle():
        r = run(["sinfo", "-h", "-n", NODE, "-o", "%T"], env, timeout=10)
        return r.returncode == 0 and r.stdout.strip() == "idle"
    return check(wait_for("the node to be idle", idle, 40, d), f"node {NODE} is idle")


def same_runs(a, b):
    """Two Logs hold the same planners and runs, clock and machine fields aside."""
    strip = lambda runs: [{k: v for k, v in r.items() if k not in VOLATILE_PROPERTIES} for r in runs]  # noqa: E731
    return len(a.planners) == len(b.planners) and all(
        x.name == y.name and strip(x.runs) == strip(y.runs) for x, y in zip(a.planners, b.planners))


def submit(cmd, env, what, tasks=None, cwd=None):
    """Runs submit.sh with cmd's arguments; (array job id or None, merge job id) or (None, None)."""
    r = run([SUBMIT] + cmd, env, timeout=30, cwd=cwd)
    m = re.search(r"(?:array job (\d+) \((\d+) tasks\),|nothing to run;) merge job (\d+)", r.stdout)
    if not check(r.returncode == 0 and m is not None, f"{what}: submit.sh submitted the jobs"):
        print(r.stdout, r.stderr)
        return None, None
    if tasks is not None:
        check(m.group(2) is not None and int(m.group(2)) == tasks, f"{what}: {m.group(2)} array tasks, expected {tasks}")
    print(r.stdout.strip())
    return m.group(1), m.group(3)


def main(experiments, deadline=DEADLINE):
    """Runs experiments(tmp, env) on a private cluster started in the temporary folder tmp
    (env: the clients' environment), then stops it; exit 77 when not root, 1 on a failure."""
    global DEADLINE
    DEADLINE = deadline
    work = os.path.abspath(sys.argv[2])
    if os.geteuid() != 0:
        print("skipped: the private Slurm cluster needs root (slurmd runs the jobs as root)")
        sys.exit(77)
    missing = [p for p in PROGRAMS if shutil.which(p) is None]
    if missing:
        sys.exit(f"FAIL missing {', '.join(missing)}: apt-get install slurm-wlm munge (scripts/setup.sh does)")
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # Short paths: a Unix socket path has at most 107 characters.
    tmp = tempfile.mkdtemp(prefix="mcoa-slurm-")
    os.chmod(tmp, 0o711)  # munged wants every folder above its socket searchable by all
    env = {k: v for k, v in os.environ.items() if not k.startswith(("SLURM_", "SBATCH_", "SQUEUE_", "SINFO_"))}
    env["SLURM_CONF"] = os.path.join(tmp, "slurm.conf")
    try:
        write_config(tmp, free_ports(2), env)
        if start_cluster(tmp, env):
            experiments(tmp, env)
            t = time.monotonic() - start_time
            print(f"cluster up and the experiments done in {t:.0f} s", flush=True)
    except BaseException as e:  # noqa: B902 (report, then clean up below)
        check(False, f"unexpected {type(e).__name__}: {e}")
    finally:
        if daemons and any(n == "slurmctld" and p.poll() is None for n, p in daemons):
            run(["scancel", "--full", f"--partition={PARTITION}"], env, timeout=10)
            wait_for("the queue to drain", lambda: not run(["squeue", "-h"], env, timeout=10).stdout.strip(), 20)
        stop_daemons()
        if failures:
            for log in ("munged.log", "slurmctld.log", "slurmd.log"):
                p = os.path.join(tmp, log)
                if os.path.exists(p):
                    print(f"--- tail of {p}")
                    print("".join(open(p, errors="replace").readlines()[-25:]))
            for f in sorted(os.listdir(tmp)):
                for g in ([os.path.join(tmp, f)] if f.endswith(".out") else []):
                    print(f"--- {g}\n" + open(g, errors="replace").read()[-1500:])
            dest = os.path.join(work, "cluster")
            shutil.copytree(tmp, dest, ignore=shutil.ignore_patterns("*.socket", "munge.key"), dirs_exist_ok=True)
            print(f"the cluster's folder is kept in {dest}")
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{time.monotonic() - start_time:.0f} s")
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)


