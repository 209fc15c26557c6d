#!/bin/sh
# examples/dcservo/figures.sh -- the figures of docs/dcservo.md (scripts/example-figures.sh).
exec sh "$(dirname "$0")/../../scripts/example-figures.sh" dcservo step
