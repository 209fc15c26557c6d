#!/bin/sh
# examples/hst/figures.sh -- the figures of docs/hst.md (scripts/example-figures.sh).
exec sh "$(dirname "$0")/../../scripts/example-figures.sh" hst drive speed_step
