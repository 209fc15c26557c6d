#!/bin/sh
# examples/coil/figures.sh -- the figure of docs/coil.md (scripts/example-figures.sh).
exec sh "$(dirname "$0")/../../scripts/example-figures.sh" coil switch_on
