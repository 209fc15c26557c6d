#!/bin/bash
# bench/aileron/tasks.sh — how long each task of Table 1 takes: the whole
#   NUTC_CACHE=off build/nutc run examples/aileron/aileron.nut -t TASK -o /dev/null
# (parse, plan, emit, cc -O2, run) and the built simulator alone
#   ./TASK -o /dev/null
# smallest and median wall time of 3 and 5 runs.
set -e
. "$(dirname "$0")/common.sh"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)"
echo "| task | kind | nutc run, no cache: min / median | simulator alone: min / median |"
echo "|---|---|---|---|"
for t in static_fi static_sweep steady_om steady_sweep step_fi step_om torque_om torque_fi; do
  build $t
  kind=$(sed -n "s/^Simulator of task '$t' at .*, \(.*\)\.$/\1/p" <("$OUT/$t" --help))
  set -- $(NUTC_CACHE=off timed 3 "$NUTC" run "$MODEL" -t $t -o /dev/null)
  a="$1 / $2 s"
  set -- $(timed 5 "$OUT/$t" -o /dev/null)
  echo "| $t | $kind | $a | $1 / $2 s |"
done
