#!/bin/sh
# examples/servoaxis/figures.sh -- the figures of docs/servoaxis.md (scripts/example-figures.sh).
exec sh "$(dirname "$0")/../../scripts/example-figures.sh" servoaxis track wave
