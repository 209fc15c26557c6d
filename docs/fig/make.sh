#!/bin/sh
# Renders the tutorial's figures (docs/fig/FIGURES) with nutc graph and Graphviz.
# Run from the repository root after `make`: sh docs/fig/make.sh
set -e
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
NUTC=${NUTC:-$ROOT/build/nutc}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cd "$ROOT"
EXTRACT_ONLY="$TMP" NUTC="$NUTC" sh tests/e2e/docs.sh
grep -v '^#' docs/fig/FIGURES | while read -r name file task all; do
  [ -n "$name" ] || continue
  (cd "$TMP" && "$NUTC" graph "$file" -t "$task" $all) >"docs/fig/$name.dot"
  (cd "$TMP" && "$NUTC" graph "$file" -t "$task" $all --svg) >"docs/fig/$name.svg"
  echo "docs/fig/$name.svg"
done
