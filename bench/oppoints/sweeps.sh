#!/bin/sh
# Random sweeps through the compiler: the networks of compiled.sh (netgen.c),
# each with its supply swept over 20 points from one drawn pressure to
# another (up or down), the gaps, conductances and start values drawn once;
# a swept static task, solved by continuation (each point from the last
# one's solution, halving on failure, from the other end when the first
# point fails: runtime/run.c).  Every row checked against the answer and
# the flow balance; a sweep that stops names its failure.
#   sh bench/oppoints/sweeps.sh [TOPS [SEED]]     (100 1: 2000 points)
set -e
cd "$(dirname "$0")/../.."
tops=${1:-100} seed=${2:-1}
make -j2 >/dev/null
out=${TMPDIR:-/tmp}/nutc-sweeps-$$
mkdir -p "$out"
trap 'rm -rf "$out"' EXIT
cc -O2 -std=c11 -o "$out/netgen" bench/oppoints/netgen.c -lm
t=0 solved=0 points=0 evals=0 done=0
while [ "$t" -lt "$tops" ]; do
  "$out/netgen" model "$t" "$seed" 0 sweep >"$out/net.nut"
  if ! NUTC_CACHE=off build/nutc build "$out/net.nut" -t op -o "$out/net.sim" 2>"$out/build.err"; then
    echo "FAIL net $t: nutc build: $(head -1 "$out/build.err")"
    points=$((points + 20)); t=$((t + 1)); continue
  fi
  "$out/net.sim" --stats -o "$out/net.csv" 2>"$out/run.err" || echo "FAIL net $t: the sweep stopped: $(grep -m1 'error' "$out/run.err")"
  "$out/netgen" check "$t" "$seed" "$out/net.csv" >"$out/check.txt"
  grep '^FAIL' "$out/check.txt" || true
  line=$(tail -1 "$out/check.txt")
  echo "$line"
  ok=$(echo "$line" | sed 's/.*: \([0-9]*\) of \([0-9]*\) solved.*/\1/')
  ev=$(sed -n 's/^  loop residuals *\([0-9]*\) evaluations.*/\1/p' "$out/run.err")
  solved=$((solved + ok)); points=$((points + 20)); evals=$((evals + ${ev:-0}))
  t=$((t + 1))
done
awk -v s="$solved" -v p="$points" -v e="$evals" -v t="$tops" 'BEGIN {
  printf "%d sweeps of 20 points: %d of %d points solved (%.2f %%), %.1f loop residual evaluations per point\n", t, s, p, 100 * s / p, e / p }'
