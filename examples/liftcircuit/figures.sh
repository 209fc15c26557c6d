#!/bin/sh
# examples/liftcircuit/figures.sh -- the figures of docs/liftcircuit.md, into
# docs/fig/liftcircuit_*.svg: the plots of the tasks from their simulators'
# --plot.  Run from anywhere after `make`.
set -e
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
NUTC=${NUTC:-$ROOT/build/nutc}
M=$ROOT/examples/liftcircuit/liftcircuit.nut
F=$ROOT/docs/fig
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$F"
for t in cycle unit_curve speed_curve; do
  "$NUTC" run "$M" -t $t -o "$TMP/$t.csv" --plot "$F/liftcircuit_$t.svg"
done
ls "$F"/liftcircuit_*.svg
