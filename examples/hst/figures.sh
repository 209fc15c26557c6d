#!/bin/sh
# examples/hst/figures.sh -- the figure of docs/hst.md, into docs/fig/hst_drive.svg
# from the simulator's --plot.  Run after `make`.
set -e
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
NUTC=${NUTC:-$ROOT/build/nutc}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$ROOT/docs/fig"
"$NUTC" run "$ROOT/examples/hst/hst.nut" -t drive -o "$TMP/drive.csv" --plot "$ROOT/docs/fig/hst_drive.svg"
ls "$ROOT"/docs/fig/hst_*.svg
