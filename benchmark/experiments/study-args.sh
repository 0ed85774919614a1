# Argument checks shared by the study scripts (objective-study.sh, route-study.sh), sourced.
# Each check prints "PROG: what is wrong (what is accepted)" and exits with 2. PROG is the
# sourcing script's name (study_prog, set before sourcing).

# check_counts VALUE...: every VALUE a positive integer.
check_counts() {
  local n
  for n in "$@"; do
    [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "$study_prog: '$n' is not a positive integer" >&2; exit 2; }
  done
}

# check_one_of OPTION VALUE ALLOWED...: every comma-separated item of VALUE is one of ALLOWED.
check_one_of() {
  local opt=$1 value=$2 item items
  shift 2
  IFS=, read -ra items <<< "$value"
  (( ${#items[@]} > 0 )) || { echo "$study_prog: $opt names nothing (one or more of: $*)" >&2; exit 2; }
  for item in "${items[@]}"; do
    [[ " $* " == *" $item "* ]] ||
      { echo "$study_prog: $opt: unknown '$item' (one or more of: $*)" >&2; exit 2; }
  done
}

# check_limits VALUE: a space-separated list of at least one time limit, seconds in (0, 86400].
check_limits() {
  local t
  [[ -n ${1// } ]] || { echo "$study_prog: --limits names no time limit" >&2; exit 2; }
  for t in $1; do
    [[ $t =~ ^([0-9]+\.?[0-9]*|\.[0-9]+)$ ]] && awk "BEGIN { exit !($t > 0 && $t <= 86400) }" ||
      { echo "$study_prog: --limits: '$t' is not a number of seconds in (0, 86400]" >&2; exit 2; }
  done
}
