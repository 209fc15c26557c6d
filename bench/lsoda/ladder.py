#!/usr/bin/python3
"""bench/lsoda/ladder.py N [REPS] -- the RC ladder of `bench/gen.sh rcladder N`
by scipy's LSODA (ODEPACK's, through scipy.integrate.odeint: the whole run in
Fortran, the right-hand side in numpy), the same problem the simulator solves:
N segments, R = C = 1/N, u = 1, v(0) = 0, t1 = 1, rows every 0.01, rtol 1e-6,
atol 1e-9, the Jacobian banded (ml = mu = 1) by LSODA's own differences, as
CVODE's band solver makes it.  Prints the minimum over REPS runs of the
integration's processor time, LSODA's counts and v_N(1).  Bench only: Debian's
python3-scipy (`apt-get install python3-scipy`), never a test dependency."""
import sys
import time

import numpy as np
from scipy.integrate import odeint

n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
reps = int(sys.argv[2]) if len(sys.argv) > 2 else 3
G = 1 / (1.0 / n)   # 1/R, as the generated code's reciprocal of R = Rtot/N
Ci = 1 / (1.0 / n)
u = 1.0
cur = np.empty(n + 1)


def rhs(v, t):
    cur[0] = (u - v[0]) * G
    np.multiply(v[:-1] - v[1:], G, out=cur[1:n])
    cur[n] = 0.0
    return (cur[:-1] - cur[1:]) * Ci


tgrid = np.linspace(0.0, 1.0, 101)
best = None
for r in range(reps):
    t0 = time.process_time()
    y, info = odeint(rhs, np.zeros(n), tgrid, rtol=1e-6, atol=1e-9, ml=1, mu=1,
                     full_output=True, mxstep=100000)
    sec = time.process_time() - t0
    best = sec if best is None else min(best, sec)
print("lsoda n %d seconds %.4f steps %d rhs %d jac %d v[N](1) %.10g"
      % (n, best, info["nst"][-1], info["nfe"][-1], info["nje"][-1], y[-1, -1]))
