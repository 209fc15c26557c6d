#!/bin/sh
# examples/loadhold/figures.sh -- the figure of docs/loadhold.md (scripts/example-figures.sh).
exec sh "$(dirname "$0")/../../scripts/example-figures.sh" loadhold cycle
