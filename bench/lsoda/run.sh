#!/bin/sh
# bench/lsoda/run.sh [SIZES] — CVODE in the generated simulator against
# scipy's LSODA on the RC ladder (bench/gen.sh rcladder N: t1 = 1, rows every
# 0.01, rtol 1e-6, atol 1e-9, a band Jacobian by differences in both).
# nutc: the simulator's processor time (bench/lsoda/cputime.py: user + sys,
# CSV rows included) less that of the same simulator run to t1 = 0 (its
# start-up: loading the shared libraries, ~8 ms; printed beside); LSODA: the processor time of the
# odeint call alone (bench/lsoda/ladder.py: numpy right-hand side, the
# integration in Fortran).  Minimum of ROUNDS runs each, interleaved.
#   sh bench/lsoda/run.sh "1000 10000"      ROUNDS=7 sh bench/lsoda/run.sh 1000
# Needs Debian's python3-scipy (bench only).  Writes bench/out/lsoda.csv:
# n,nutc_s,lsoda_s,ratio,nutc_steps,lsoda_steps (nutc_s: without the start-up)
set -eu
cd "$(dirname "$0")/../.."
OUT=${OUT:-bench/out}
ROUNDS=${ROUNDS:-5}
PY=${PY:-/usr/bin/python3}
mkdir -p "$OUT"
csv=$OUT/lsoda.csv
echo "n,nutc_s,lsoda_s,ratio,nutc_steps,lsoda_steps" >"$csv"
lower() { awk -v a="$1" -v b="${2:-}" 'BEGIN { print (b == "" || a + 0 < b + 0) ? a : b }'; }
for n in ${1:-1000 10000}; do
  base=$OUT/lsoda-rcladder-$n
  sh bench/gen.sh rcladder "$n" >"$base.nut"
  NUTC_CACHE=off build/nutc build "$base.nut" -o "$base.sim"
  r=0 g= z= l=
  while [ $r -lt "$ROUNDS" ]; do
    t=$("$PY" bench/lsoda/cputime.py "$base.sim" --stats -o "$base.csv" 2>"$base.stats")
    g=$(lower "$t" "$g")
    z=$(lower "$("$PY" bench/lsoda/cputime.py "$base.sim" --t1 0 -o /dev/null)" "$z")
    "$PY" bench/lsoda/ladder.py "$n" 1 >"$base.lsoda"
    l=$(lower "$(awk '{ print $5 }' "$base.lsoda")" "$l")
    r=$((r + 1))
  done
  whole=$g g=$(awk -v g="$g" -v z="$z" 'BEGIN { printf "%.6f", g - z }')   # less the start-up (t1 = 0)
  gs=$(awk '$1 == "steps" { print $2 }' "$base.stats")
  ls=$(awk '{ print $7 }' "$base.lsoda")
  echo "$n,$g,$l,$(awk -v g="$g" -v l="$l" 'BEGIN { printf "%.3f", g / l }'),$gs,$ls" | tee -a "$csv"
  echo "  nutc whole process $whole s, start-up (--t1 0) $z s, v[N](1) $(tail -1 "$base.csv" | awk -F, '{ print $NF }'); $(cat "$base.lsoda")"
done
