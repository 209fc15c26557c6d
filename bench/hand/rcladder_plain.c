/* bench/hand/rcladder_plain.c — the RC ladder of bench/gen.sh rcladder N as
 * plain C would write it: the reciprocals 1/R and 1/C hoisted out of the
 * right-hand side (computed once, when the parameters are set), and one
 * fused loop that carries the current of the resistor on the left from one
 * segment to the next instead of storing every current.  bench/hand/
 * rcladder.c mirrors the generated code instead (divides by R and C, the
 * currents in an array); both against libnutrt's integrator.
 *   ./rcladder_plain N T1 DT R C  → v at the end, rhs evaluations, seconds per evaluation */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "nutrt.h"

typedef struct Model { int n; double R, C, u; double *unused; double G, Ci; } Model;

/* 1/R and 1/C: once per parameter change */
static void model_set(Model *m) { m->G = 1 / m->R; m->Ci = 1 / m->C; }

/* segment k: i_k = (v_k-1 - v_k)/R (v_0 = u), der(v_k) = (i_k - i_k+1)/C, i_N+1 = 0 */
static int rhs(void *ctx, double t, const double *v, double *vdot) {
  const Model *m = ctx;
  (void)t;
  int n = m->n;
  double G = m->G, Ci = m->Ci, left = (m->u - v[0]) * G;
  for (int k = 0; k < n - 1; k++) {
    double right = (v[k] - v[k + 1]) * G;
    vdot[k] = (left - right) * Ci;
    left = right;
  }
  vdot[n - 1] = left * Ci;
  return 0;
}

static int out(void *ctx, double t, const double *y) { (void)ctx; (void)t; (void)y; return 0; }

int main(int argc, char **argv) {
  Model m = {argc > 1 ? atoi(argv[1]) : 1000, 1, 1, 1, NULL, 0, 0};
  double t1 = argc > 2 ? atof(argv[2]) : 1, dt = argc > 3 ? atof(argv[3]) : 0.01;
  if (argc > 5) { m.R = atof(argv[4]); m.C = atof(argv[5]); }
  model_set(&m);
  double *y = calloc((size_t)m.n, sizeof *y);
  nrt_ivp_opts o = {.method = NRT_RK4, .t0 = 0, .t1 = t1, .dt = dt};
  nrt_ivp_stats st = {0};
  nrt_err err = {0};
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  int s = nrt_integrate(&o, rhs, out, &m, m.n, y, &st, &err);
  clock_gettime(CLOCK_MONOTONIC, &b);
  double sec = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
  if (s) { fprintf(stderr, "rcladder_plain: %s\n", err.msg); return 1; }
  printf("v[N] %.17g rhs %ld seconds %.6f per_rhs %.3e\n", y[m.n - 1], st.rhs_evals, sec, sec / (double)st.rhs_evals);
  free(y);
  return 0;
}
