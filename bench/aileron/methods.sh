#!/bin/bash
# bench/aileron/methods.sh — the transient tasks of Table 1 (rows 3-5),
# monolithic with RK4 (the tasks' dt = 1e-5), Dormand-Prince 5(4) and CVODE
# BDF (adaptive, rtol 1e-6, output every 1e-4 s), and two-level (RK4 per
# subsystem, dt = 1e-5, Wegstein coupling): steps, right-hand sides,
# CPU time of the simulator, and the largest difference of the outputs
# from RK4 at dt = 1e-5, relative to each output's largest magnitude.
# Usage: bench/aileron/methods.sh   (after make; ~1 min)
set -e
. "$(dirname "$0")/common.sh"
echo "| task | method | steps | rhs evaluations | CPU [s] | main output vs RK4 | Qp vs RK4 |"
echo "|---|---|---|---|---|---|---|"
for task in step_fi step_om torque_om torque_fi; do
  build $task
  S=$OUT/$task
  case $task in step_fi) y=fi ;; step_om) y=om ;; *) y=T ;; esac
  $S -o "$OUT/$task.rk4.csv" --plot /dev/null
  for m in rk4 dopri5 cvode twolevel; do
    case $m in dopri5|cvode) opt="--dt 1e-4" ;; *) opt="" ;; esac
    $S -o "$OUT/$task.$m.csv" --plot /dev/null --method $m $opt --stats 2>"$OUT/$task.$m.err"
    steps=$(sed -n 's/^  steps  *\([0-9]*\)$/\1/p' "$OUT/$task.$m.err")
    it=$(sed -n 's/.*mean \([0-9.]*\) iterations.*/, \1 iterations per step/p' "$OUT/$task.$m.err")
    rhs=$(sed -n 's/^  rhs evaluations  *//p' "$OUT/$task.$m.err")
    cpu=$(timed 3 $S -o /dev/null --method $m $opt | cut -d' ' -f3)
    if [ $m = rk4 ]; then e1="(reference)"; e2=""; else
      e1="$y $(maxrel "$OUT/$task.rk4.csv" "$OUT/$task.$m.csv" $y)"; e2=$(maxrel "$OUT/$task.rk4.csv" "$OUT/$task.$m.csv" Qp); fi
    echo "| $task | $m | $steps$it | $rhs | $cpu | $e1 | $e2 |"
  done
done
