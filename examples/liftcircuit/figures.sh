#!/bin/sh
# examples/liftcircuit/figures.sh -- the figures of docs/liftcircuit.md (scripts/example-figures.sh).
exec sh "$(dirname "$0")/../../scripts/example-figures.sh" liftcircuit cycle unit_curve speed_curve
