#!/bin/sh
# examples/waterhammer/figures.sh -- the figures of docs/waterhammer.md (scripts/example-figures.sh).
exec sh "$(dirname "$0")/../../scripts/example-figures.sh" waterhammer hammer hammer_steady
