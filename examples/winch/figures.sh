#!/bin/sh
# examples/winch/figures.sh -- the figure of docs/winch.md (scripts/example-figures.sh).
exec sh "$(dirname "$0")/../../scripts/example-figures.sh" winch hoist
