#!/bin/sh
# examples/aileron/figures.sh — the figures of docs/aileron.md, into
# docs/fig/aileron_*.svg: block schemes (oriented graphs) from
# `nutc graph --svg`, and the plots of the tasks from their simulators'
# --plot.  Run from anywhere after `make` (needs Graphviz's dot).
set -e
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
NUTC=${NUTC:-$ROOT/build/nutc}
M=$ROOT/examples/aileron/aileron.nut
C=$ROOT/tests/e2e/aileron/checks.nut
F=$ROOT/docs/fig
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$F"
# block schemes: the whole system for a transient, a static and a torque task; the valve alone
for t in step_fi static_fi torque_fi; do "$NUTC" graph "$M" -t $t --svg -o "$F/aileron_graph_$t.svg"; done
"$NUTC" graph "$C" -t valve_pressure --svg -o "$F/aileron_graph_valve.svg"
# the tasks of Table 1
for t in static_sweep steady_sweep step_fi step_om torque_om torque_fi; do
  "$NUTC" run "$M" -t $t -o "$TMP/$t.csv" --plot "$F/aileron_$t.svg"
done
"$NUTC" run "$M" -t step_fi -o "$TMP/tl.csv" --method twolevel --plot "$F/aileron_step_fi_twolevel.svg"
# validation (tests/e2e/aileron/checks.nut)
"$NUTC" run "$C" -t valve_flow_null -o "$TMP/vf.csv" --plot "$F/aileron_valve_flow.svg"
"$NUTC" run "$C" -t valve_pressure -o "$TMP/vp.csv" --plot "$F/aileron_valve_pressure.svg"
"$NUTC" run "$C" -t knock -o "$TMP/k.csv" --plot "$F/aileron_knock.svg"
TS=$("$NUTC" run "$C" -t static_point -o - | awk -F, 'NR == 2 { print $1 }')
"$NUTC" run "$C" -t hold -o "$TMP/h.csv" -p T="$TS" --plot "$F/aileron_hold.svg"
"$NUTC" run "$C" -t drive -o "$TMP/d.csv" --plot "$F/aileron_drive.svg"
# linear analysis and frequency response (linear.nut)
L=$ROOT/examples/aileron/linear.nut
for t in bode sine_small sine_large stiffness stiffness_sine_small stiffness_sine_large; do
  "$NUTC" run "$L" -t $t -o "$TMP/$t.csv" --plot "$F/aileron_$t.svg"
done
ls "$F"/aileron_*.svg
