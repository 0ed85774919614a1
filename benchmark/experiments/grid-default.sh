#!/usr/bin/env bash
# What the default `mcoa_plan` run gives on grids: mean / worst ratio to the exact optimum and
# time per run, on the paper's three maps (seeds 1..10) and on unseen random block maps
# (generated here, deterministic; 3 seeds each, maps whose corners are not connected skipped),
# with the grid's path refiner (the default), without it (--no-world-refiner), and with one
# iteration instead of 1000 (what the warm start and the refiner give without MCOA's search).
#
#   benchmark/experiments/grid-default.sh [BUILD_DIR]        (default build/)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
plan="${1:-$root/build}/apps/mcoa_plan"
maps="$(mktemp -d)"
trap 'rm -rf "$maps"' EXIT

/usr/bin/python3 - "$maps" <<'PY'
# Random block maps of the paper's sizes: rectangles of 1..n/8 cells until 22 % are blocked;
# the start and goal corners and their neighbours stay free.
import random, sys
out = sys.argv[1]
for n in (20, 40, 60):
    for s in range(1, 6):
        rng = random.Random(1000 * n + s)
        g = [['.'] * n for _ in range(n)]
        count = 0
        while count < 0.22 * n * n:
            w, h = rng.randint(1, max(1, n // 8)), rng.randint(1, max(1, n // 8))
            c, r = rng.randint(0, n - w), rng.randint(0, n - h)
            for rr in range(r, r + h):
                for cc in range(c, c + w):
                    if g[rr][cc] == '.':
                        g[rr][cc] = '@'
                        count += 1
        for (r, c) in [(n - 1, 0), (0, n - 1)]:
            for dr in (-1, 0, 1):
                for dc in (-1, 0, 1):
                    if 0 <= r + dr < n and 0 <= c + dc < n:
                        g[r + dr][c + dc] = '.'
        with open(f"{out}/random{n}-{s}.map", "w") as f:
            f.write(f"type octile\nheight {n}\nwidth {n}\nmap\n" + "\n".join("".join(x) for x in g) + "\n")
PY

run() {  # label scenario seeds extra-args...
  local label="$1" scen="$2" seeds="$3"; shift 3
  for s in $(seq 1 "$seeds"); do
    "$plan" --scenario "$scen" --seed "$s" --json "$@" 2>/dev/null |
      /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin)
if d.get('optimum') is not None: print('$label', d['exact'], d['ratio'], d['time_s'])" || true
  done
}
{
  for mode in default no-refiner one-iteration; do
    case $mode in default) extra=() ;; no-refiner) extra=(--no-world-refiner) ;; one-iteration) extra=(--iterations 1) ;; esac
    for m in grid20 grid40 grid60; do run "$mode|$m" "$m" 10 "${extra[@]}"; done
    for n in 20 40 60; do for f in "$maps"/random$n-*.map; do run "$mode|random$n" "$f" 3 "${extra[@]}"; done; done
  done
} | /usr/bin/python3 -c "
import sys, collections
rows = collections.OrderedDict()
for line in sys.stdin:
    key, exact, ratio, t = line.split()
    rows.setdefault(key, []).append((exact == 'True', float(ratio), float(t)))
print('| mode | map | runs | exact | mean ratio | worst ratio | mean time (s) |')
print('|---|---|---|---|---|---|---|')
for key, v in rows.items():
    mode, m = key.split('|')
    r = [x[1] for x in v]
    print(f'| {mode} | {m} | {len(v)} | {sum(x[0] for x in v)} | {sum(r)/len(r):.4f} | {max(r):.4f} | {sum(x[2] for x in v)/len(v):.2f} |')
"
