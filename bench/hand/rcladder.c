/* bench/hand/rcladder.c — the RC ladder of bench/gen.sh rcladder N written
 * by hand against libnutrt's integrator (same equations, same RK4, same
 * flags), to compare the right-hand side's cost with the generated one.
 *   ./rcladder N T1 DT R C  → v at the end, rhs evaluations, seconds per evaluation */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "nutrt.h"

typedef struct Model { int n; double R, C, u; double *i; } Model;

/* segment k: v1 - v2 = R i1 (its resistor), C der(v2) = i1 - i2 (its
 * capacitor); v1 of the first is u, i2 of the last is 0 (open end) */
static int rhs(void *ctx, double t, const double *v, double *vdot) {
  Model *m = ctx;
  (void)t;
  int n = m->n;
  m->i[0] = (m->u - v[0]) / m->R;
  for (int k = 1; k < n; k++) m->i[k] = (v[k - 1] - v[k]) / m->R;
  for (int k = 0; k < n - 1; k++) vdot[k] = (m->i[k] - m->i[k + 1]) / m->C;
  vdot[n - 1] = (m->i[n - 1] - 0.0) / m->C;
  return 0;
}

static int out(void *ctx, double t, const double *y) { (void)ctx; (void)t; (void)y; return 0; }

int main(int argc, char **argv) {
  Model m = {argc > 1 ? atoi(argv[1]) : 1000, 1, 1, 1, NULL};
  double t1 = argc > 2 ? atof(argv[2]) : 1, dt = argc > 3 ? atof(argv[3]) : 0.01;
  if (argc > 5) { m.R = atof(argv[4]); m.C = atof(argv[5]); }
  m.i = calloc((size_t)m.n, sizeof *m.i);
  double *y = calloc((size_t)m.n, sizeof *y);
  nrt_ivp_opts o = {.method = NRT_RK4, .t0 = 0, .t1 = t1, .dt = dt};
  nrt_ivp_stats st = {0};
  nrt_err err = {0};
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  int s = nrt_integrate(&o, rhs, out, &m, m.n, y, &st, &err);
  clock_gettime(CLOCK_MONOTONIC, &b);
  double sec = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
  if (s) { fprintf(stderr, "rcladder: %s\n", err.msg); return 1; }
  printf("v[N] %.17g rhs %ld seconds %.6f per_rhs %.3e\n", y[m.n - 1], st.rhs_evals, sec, sec / (double)st.rhs_evals);
  free(y); free(m.i);
  return 0;
}
