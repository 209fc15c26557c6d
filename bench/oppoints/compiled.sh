#!/bin/sh
# Random orifice/laminar networks through the compiler: TOPS networks
# written as NUT class files (bench/oppoints/netgen.c), each compiled once
# by nutc (tearing, generated C) and its Monte Carlo static task solved for
# SAMPLES random draws of pressures, conductances and start values; every
# row checked against the answer the network is built to have and against
# the flow balance at every node.  Prints each failure, then the totals.
#   sh bench/oppoints/compiled.sh [TOPS [SAMPLES [SEED]]]     (100 100 1: 10 000 problems)
set -e
cd "$(dirname "$0")/../.."
tops=${1:-100} samples=${2:-100} seed=${3:-1}
make -j2 >/dev/null
out=${TMPDIR:-/tmp}/nutc-oppoints-$$
mkdir -p "$out"
trap 'rm -rf "$out"' EXIT
cc -O2 -std=c11 -o "$out/netgen" bench/oppoints/netgen.c -lm
t=0 solved=0 points=0 evals=0 nodes=0
while [ "$t" -lt "$tops" ]; do
  "$out/netgen" model "$t" "$seed" "$samples" >"$out/net.nut"
  if ! NUTC_CACHE=off build/nutc build "$out/net.nut" -t op -o "$out/net.sim" 2>"$out/build.err"; then
    echo "FAIL net $t: nutc build: $(head -1 "$out/build.err")"
    points=$((points + samples)); t=$((t + 1)); continue
  fi
  "$out/net.sim" --jobs 1 --stats -o "$out/net.csv" 2>"$out/run.err" || true
  "$out/netgen" check "$t" "$seed" "$out/net.csv" >"$out/check.txt"
  grep '^FAIL' "$out/check.txt" || true
  line=$(tail -1 "$out/check.txt")
  echo "$line"
  ok=$(echo "$line" | sed 's/.*: \([0-9]*\) of \([0-9]*\) solved.*/\1/')
  all=$(echo "$line" | sed 's/.*: \([0-9]*\) of \([0-9]*\) solved.*/\2/')
  ev=$(sed -n 's/^  loop residuals *\([0-9]*\) evaluations.*/\1/p' "$out/run.err")
  solved=$((solved + ok)); points=$((points + all)); evals=$((evals + ${ev:-0}))
  t=$((t + 1))
done
awk -v s="$solved" -v p="$points" -v e="$evals" -v t="$tops" 'BEGIN {
  printf "%d networks, %d problems: %d solved (%.2f %%), %.1f loop residual evaluations per problem\n", t, p, s, 100 * s / p, e / p }'
