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
run() {  # run NAME TASK [simulator options]: NAME.csv, NAME.svg, NAME.log
  name=$1; task=$2; shift 2
  start=$(date +%s.%N)
  "$NUTC" run "$MODEL" -t "$task" -o "$name.csv" --plot "$name.svg" "$@" 2>"$name.log" || {
    echo "demo: task $task failed:" >&2; cat "$name.log" >&2; exit 1; }
  end=$(date +%s.%N)
  printf '  %-22s %6.2f s  %s\n' "$name" "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" "$OUT/$name.csv"
}
echo "aileron EHPCS (examples/aileron/aileron.nut), results in $OUT:"
echo " static and steady-state (Table 1, rows 1-2):"
"$NUTC" run "$MODEL" -t static_fi -o static_fi.csv 2>static_fi.log
printf '  %-22s           %s\n' static_fi "$OUT/static_fi.csv"
"$NUTC" run "$MODEL" -t steady_om -o steady_om.csv 2>steady_om.log
printf '  %-22s           %s\n' steady_om "$OUT/steady_om.csv"
run static_sweep static_sweep
run steady_sweep steady_sweep
echo " transient responses (Table 1, rows 3-5):"
run step_fi step_fi
run step_om step_om
run torque_om torque_om
run torque_fi torque_fi
echo " the position step again: Dormand-Prince, CVODE and the paper's two-level method:"
run step_fi_dopri5 step_fi --method dopri5 --dt 1e-4
run step_fi_cvode step_fi --method cvode --dt 1e-4
run step_fi_twolevel step_fi --method twolevel --stats
sed -n 's/^ *coupling */  two-level coupling: /p' step_fi_twolevel.log
echo " linear analysis and frequency response at the static point (linear.nut):"
LIN="$ROOT/examples/aileron/linear.nut"
"$NUTC" run "$LIN" -t poles -o poles.csv --matrices poles.mtx 2>poles.log
printf '  %-22s           %s (table with damping and participation: %s)\n' poles "$OUT/poles.csv" "$OUT/poles.log"
# the position loop gain at which a pole pair crosses: the poles over Kf (locus.nut, a root-locus study)
"$NUTC" run "$ROOT/examples/aileron/locus.nut" -t kf_locus -o kf_locus.csv 2>kf_locus.log
printf '  %-22s           %s\n' kf_locus "$OUT/kf_locus.csv"
sed -n 's/^kf_locus: note: the rightmost pole crosses into the right half-plane at \(par.Kf = [^ ]*\) .*, at \(.*\) Hz$/  the loop becomes unstable at \1 A\/m (a pair at \2 Hz)/p' kf_locus.log
LINM=$MODEL; MODEL=$LIN
run bode bode
run stiffness stiffness
run sine_small sine_small --stats
run sine_large sine_large --stats
run stiffness_sine_small stiffness_sine_small --stats
run stiffness_sine_large stiffness_sine_large --stats
MODEL=$LINM
echo " identification and tuning (identify.nut, NLopt):"
IDENT="$ROOT/examples/aileron/identify.nut"
"$NUTC" run "$IDENT" -t measure -o measured.csv 2>measure.log
"$NUTC" run "$IDENT" -t identify --data measured.csv -o identify.csv --plot identify.svg 2>identify.log
sed -n 's/^identify: optimum /  identified: /p' identify.log
"$NUTC" run "$IDENT" -t tune -o tune.csv --plot tune.svg 2>tune.log
sed -n 's/^tune: optimum /  tuned: /p' tune.log
echo "plots: $OUT/*.svg"
