/* bench/hand/cascade.c — CascadedFirstOrder written by hand against
 * libnutrt's integrator, to compare with the simulator nutc generates from
 * bench/gen.sh cascade N (same equations, same RK4, same flags).
 *   cc -O2 -std=c11 -Iruntime bench/hand/cascade.c build/libnutrt.a $(RT_LIBS) -o cascade
 *   ./cascade N T1 DT   → prints x[N](T1), rhs evaluations, seconds per evaluation */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "nutrt.h"

typedef struct Model { int n; double tau, u; } Model;

static int rhs(void *ctx, double t, const double *x, double *xdot) {
  const Model *m = ctx;
  (void)t;
  xdot[0] = (m->u - x[0]) / m->tau;   /* tau*der(x[1]) = u - x[1] */
  for (int i = 1; i < m->n; i++) xdot[i] = (x[i - 1] - x[i]) / m->tau;
  return 0;
}

static int out(void *ctx, double t, const double *y) { (void)ctx; (void)t; (void)y; return 0; }

int main(int argc, char **argv) {
  Model m = {argc > 1 ? atoi(argv[1]) : 1000, 0.1, 1};
  double t1 = argc > 2 ? atof(argv[2]) : 1, dt = argc > 3 ? atof(argv[3]) : 0.01;
  double *y = calloc((size_t)m.n, sizeof *y);
  nrt_ivp_opts o = {.method = NRT_RK4, .t0 = 0, .t1 = t1, .dt = dt};
  nrt_ivp_stats st = {0};
  nrt_err err = {0};
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  int s = nrt_integrate(&o, rhs, out, &m, m.n, y, &st, &err);
  clock_gettime(CLOCK_MONOTONIC, &b);
  double sec = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
  if (s) { fprintf(stderr, "cascade: %s\n", err.msg); return 1; }
  printf("x[N] %.17g rhs %ld seconds %.6f per_rhs %.3e\n", y[m.n - 1], st.rhs_evals, sec, sec / (double)st.rhs_evals);
  free(y);
  return 0;
}
