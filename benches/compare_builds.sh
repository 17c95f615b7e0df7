#!/usr/bin/env bash
# Times two entrobot binaries against each other on the study benchmark of issue 16,
# alternating them run by run so that both see the same minutes of a machine whose speed
# drifts (a shared 2-core machine spreads by a third within two minutes). Prints each
# binary's wall times and the median of the paired ratios NEW / OLD.
#
#   benches/compare_builds.sh OLD_BINARY NEW_BINARY [ROUNDS] [TRIALS] [RUNS] [THREADS]
#
# Defaults: 8 rounds of `study --trials 10000 --runs 20 --threads 2` (the issue's binding
# target: under 3 s). Every run writes into a fresh temporary directory, removed at the end.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 OLD_BINARY NEW_BINARY [ROUNDS] [TRIALS] [RUNS] [THREADS]" >&2
  exit 2
fi
old=$1 new=$2 rounds=${3:-8} trials=${4:-10000} runs=${5:-20} threads=${6:-2}
for b in "$old" "$new"; do
  [ -x "$b" ] || { echo "$0: not an executable: $b" >&2; exit 2; }
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
timed() { # binary -> wall seconds of one study
  rm -rf "$work/out"
  local t0 t1
  t0=$(date +%s.%N)
  "$1" study --trials "$trials" --runs "$runs" --threads "$threads" --out "$work/out" >/dev/null 2>&1
  t1=$(date +%s.%N)
  echo "$t0 $t1" | awk '{printf "%.3f\n", $2 - $1}'
}
echo "study --trials $trials --runs $runs --threads $threads, $rounds rounds, alternated"
for i in $(seq "$rounds"); do
  # Swap the order every round, so neither binary always runs first.
  if [ $((i % 2)) -eq 1 ]; then a=$(timed "$old"); b=$(timed "$new"); else b=$(timed "$new"); a=$(timed "$old"); fi
  echo "$a $b"
done | python3 -c '
import statistics, sys
pairs = [tuple(map(float, l.split())) for l in sys.stdin]
old = [a for a, _ in pairs]; new = [b for _, b in pairs]
ratio = sorted(b / a for a, b in pairs)
print("old s:", " ".join(f"{x:.2f}" for x in old), f"(median {statistics.median(old):.2f})")
print("new s:", " ".join(f"{x:.2f}" for x in new), f"(median {statistics.median(new):.2f})")
print(f"new/old paired: median {statistics.median(ratio):.3f}, range {ratio[0]:.3f}-{ratio[-1]:.3f}")
'
