#!/bin/sh
# Runs the five tasks of the paper's Table 1 on the aileron EHPCS (and the
# two characteristic curves), monolithic and two-level, and says where the
# results are.  Called by `make demo`.
set -e
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
OUT="$ROOT/build/aileron"
NUTC="$ROOT/build/nutc"
MODEL="$ROOT/examples/aileron/aileron.nut"
mkdir -p "$OUT"
cd "$OUT"
run() {  # run TASK [simulator options]: CSV and SVG named after the task
  task=$1; shift
  start=$(date +%s.%N)
  "$NUTC" run "$MODEL" -t "$task" -o "$task.csv" --plot "$task.svg" "$@" 2>"$task.log" || {
    echo "demo: task $task failed:" >&2; cat "$task.log" >&2; exit 1; }
  end=$(date +%s.%N)
  printf '  %-22s %6.2f s  %s\n' "$task" "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" "$OUT/$task.csv"
}
echo "aileron EHPCS (examples/aileron/aileron.nut), results in $OUT:"
echo " static and steady-state (Table 1, rows 1-2):"
"$NUTC" run "$MODEL" -t static_fi -o static_fi.csv 2>static_fi.log
printf '  %-22s           %s\n' static_fi "$OUT/static_fi.csv"
"$NUTC" run "$MODEL" -t steady_om -o steady_om.csv 2>steady_om.log
printf '  %-22s           %s\n' steady_om "$OUT/steady_om.csv"
run static_sweep
run steady_sweep
echo " transient responses (Table 1, rows 3-5):"
run step_fi
run step_om
run torque_om
run torque_fi
echo " the position step again: Dormand-Prince, CVODE and the paper's two-level method:"
run step_fi --method dopri5 --dt 1e-4 -o step_fi_dopri5.csv --plot step_fi_dopri5.svg
run step_fi --method cvode --dt 1e-4 -o step_fi_cvode.csv --plot step_fi_cvode.svg
run step_fi --method twolevel --stats -o step_fi_twolevel.csv --plot step_fi_twolevel.svg
sed -n 's/^ *coupling */  two-level coupling: /p' step_fi.log
echo "plots: $OUT/*.svg"
