#!/bin/sh
# scripts/example-figures.sh EXAMPLE TASK... -- the figures of docs/EXAMPLE.md:
# each task of examples/EXAMPLE/EXAMPLE.nut run with the simulator's --plot
# into docs/fig/EXAMPLE_TASK.svg.  Run from anywhere after `make`.
set -e
ROOT=$(cd "$(dirname "$0")/.." && pwd)
NUTC=${NUTC:-$ROOT/build/nutc}
E=$1; shift
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$ROOT/docs/fig"
for t in "$@"; do
  "$NUTC" run "$ROOT/examples/$E/$E.nut" -t "$t" -o "$TMP/$t.csv" --plot "$ROOT/docs/fig/${E}_$t.svg"
done
ls "$ROOT"/docs/fig/"$E"_*.svg
