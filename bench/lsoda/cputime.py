#!/usr/bin/python3
"""bench/lsoda/cputime.py CMD... -- run CMD, print its processor time (user +
sys, microseconds as getrusage counts them; /usr/bin/time rounds to 10 ms)."""
import resource
import subprocess
import sys

before = resource.getrusage(resource.RUSAGE_CHILDREN)
status = subprocess.call(sys.argv[1:], stdout=subprocess.DEVNULL)
after = resource.getrusage(resource.RUSAGE_CHILDREN)
print("%.6f" % (after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime))
sys.exit(status)
