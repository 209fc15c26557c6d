#!/bin/bash
# bench/aileron/speed.sh [RUNS] — the position-angle transient of the
# aileron EHPCS (task step_fi: 0.5 s of simulated time, RK4, dt = 1e-5,
# 50 001 output rows) timed as a built simulator alone:
#   build/nutc build examples/aileron/aileron.nut -t step_fi -o sim
#   time ./sim -o /dev/null                   (monolithic)
#   time ./sim -o /dev/null --method twolevel (the paper's two-level method)
#   time ./sim -o step_fi.csv                 (the CSV written to a file)
# RUNS times each (default 10); prints the smallest and the median wall and
# CPU (user + system) times, and the machine's load while it ran: the
# figures of docs/performance.md, section "aileron".
set -e
. "$(dirname "$0")/common.sh"
n=${1:-10}
build step_fi
S=$OUT/step_fi
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)   cores: $(nproc 2>/dev/null)"
echo "| run | wall min | wall median | CPU min | CPU median |"
echo "|---|---|---|---|---|"
row() { local name=$1; shift; set -- $(timed "$n" "$@"); echo "| $name | $1 s | $2 s | $3 s | $4 s |"; }
row "monolithic RK4, -o /dev/null" $S -o /dev/null
row "two-level, -o /dev/null" $S -o /dev/null --method twolevel
row "monolithic RK4, -o step_fi.csv" $S -o "$OUT/step_fi.csv"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)"
