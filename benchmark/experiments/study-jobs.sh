# Shared by the studies (route-study.sh, objective-study.sh): run a job list and record its timing.
# Sourced, not run.
#
#   run_study_jobs JOBSFILE JOBS BENCH OUT INVOCATION ESTIMATE
#
# Runs JOBSFILE's lines with GNU parallel on JOBS jobs (stopping at the first failure), or one
# after another with bash -e without it, then writes OUT/timing.txt: the invocation, the job count,
# the wall time against the estimate, the revision the binaries were built from (BENCH prints it:
# with --build it may differ from the checkout's), the machine, the time.
run_study_jobs() {
  local jobsfile=$1 jobs=$2 bench=$3 out=$4 invocation=$5 est=$6
  local njobs start elapsed machine revision
  njobs=$(wc -l < "$jobsfile")
  start=$(date +%s)
  if command -v parallel > /dev/null; then
    parallel --will-cite --halt now,fail=1 -j "$jobs" < "$jobsfile"
  else
    bash -e "$jobsfile"
  fi
  elapsed=$(( $(date +%s) - start ))
  machine="$(nproc)-core $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $jobs parallel jobs"
  revision="$("$bench" --version 2>/dev/null | sed -n 's/.*revision \([^,]*\),.*/\1/p')"
  echo "\`$invocation\`: $njobs experiments, $elapsed s of wall time (estimate $est s), binaries of revision ${revision:-unknown}, $machine, finished $(date -u '+%F %H:%M') UTC" > "$out/timing.txt"
}
