#!/bin/sh
# examples/accumulator/figures.sh -- the figure of docs/accumulator.md, into
# docs/fig/accumulator_charge.svg from the simulator's --plot.  Run after `make`.
set -e
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
NUTC=${NUTC:-$ROOT/build/nutc}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$ROOT/docs/fig"
"$NUTC" run "$ROOT/examples/accumulator/accumulator.nut" -t charge -o "$TMP/charge.csv" --plot "$ROOT/docs/fig/accumulator_charge.svg"
ls "$ROOT"/docs/fig/accumulator_*.svg
