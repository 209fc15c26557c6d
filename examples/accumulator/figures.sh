#!/bin/sh
# examples/accumulator/figures.sh -- the figures of docs/accumulator.md (scripts/example-figures.sh).
exec sh "$(dirname "$0")/../../scripts/example-figures.sh" accumulator charge
