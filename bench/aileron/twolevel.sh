#!/bin/bash
# bench/aileron/twolevel.sh — the paper's claim about the two-level method
# (section 4): "if no less than 100 points are calculated for one period of
# oscillation, commonly, no more than two iterations are necessary to
# connect the subsystems".  The position step (step_fi, 0.5 s) two-level at
# several steps dt: Wegstein iterations per step (mean, max) and the error
# of fi against the monolithic RK4 at the same dt and against a reference
# (monolithic RK4, dt = 2.5e-6).  Points per period are those of the fastest
# oscillation that crosses subsystems: the piston against the cylinder body
# on the two chambers' oil springs, 1027 Hz (docs/aileron.md, modes).
# Usage: bench/aileron/twolevel.sh   (after make; ~1 min)
set -e
. "$(dirname "$0")/common.sh"
build step_fi
S=$OUT/step_fi
$S -o "$OUT/ref.csv" --plot /dev/null --dt 2.5e-6
F=1027
echo "| dt [s] | points per period ($F Hz) | mean iterations | max | steps with 1 / 2 / 3+ iterations | fi: two-level vs monolithic | monolithic vs reference | two-level vs reference | CPU monolithic / two-level [s] |"
echo "|---|---|---|---|---|---|---|---|---|"
for dt in 2.5e-6 5e-6 1e-5 2e-5 3e-5 3.5e-5 4e-5; do
  $S -o "$OUT/m.csv" --plot /dev/null --dt $dt 2>/dev/null || true
  if $S -o "$OUT/t.csv" --plot /dev/null --dt $dt --method twolevel --stats 2>"$OUT/t.err"; then ok=1; else ok=0; fi
  cm=$(timed 3 $S -o /dev/null --dt $dt | cut -d' ' -f3)
  ct=$(timed 3 $S -o /dev/null --dt $dt --method twolevel | cut -d' ' -f3)
  ppp=$(awk -v dt=$dt -v f=$F 'BEGIN { printf "%.0f", 1/(f*dt) }')
  mean=$(sed -n 's/.*mean \([0-9.]*\) iterations.*max \([0-9]*\).*/\1 | \2/p' "$OUT/t.err")
  hist=$(sed -n 's/.*steps by iterations *//p' "$OUT/t.err" | awk '{ for (i = 1; i <= NF; i += 2) { k = $i; v = $(i+1); sub(":", "", k); if (k == "1") a = v; else if (k == "2") b = v; else c += v } } END { printf "%d / %d / %d", a, b, c }')
  if [ $ok = 1 ]; then
    e1=$(maxrel "$OUT/m.csv" "$OUT/t.csv" fi); e2=$(maxrel "$OUT/ref.csv" "$OUT/m.csv" fi); e3=$(maxrel "$OUT/ref.csv" "$OUT/t.csv" fi)
  else
    at=$(sed -n 's/.*(at t = \([^)]*\)).*/\1/p' "$OUT/t.err")
    e1="coupling diverged at t = $at s"; e2=$(maxrel "$OUT/ref.csv" "$OUT/m.csv" fi); e3="–"
  fi
  echo "| $dt | $ppp | $mean | $hist | $e1 | $e2 | $e3 | $cm / $ct |"
done
