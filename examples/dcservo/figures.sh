#!/bin/sh
# examples/dcservo/figures.sh -- the figure of docs/dcservo.md, into
# docs/fig/dcservo_step.svg from the simulator's --plot.  Run after `make`.
set -e
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
NUTC=${NUTC:-$ROOT/build/nutc}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$ROOT/docs/fig"
"$NUTC" run "$ROOT/examples/dcservo/dcservo.nut" -t step -o "$TMP/step.csv" --plot "$ROOT/docs/fig/dcservo_step.svg"
ls "$ROOT"/docs/fig/dcservo_*.svg
