/* bench/rhsbench.c — the cost of one right-hand-side evaluation, measured
 * without an integrator: the generated simulator's C is included here (its
 * main renamed), an instance is set up as the runtime's driver does, and
 * rhs(t, y) is called REPS times at the start values.
 *   cc -O2 -std=c11 -Iruntime -DGENERATED='"sim.c"' bench/rhsbench.c build/libnutrt.a LIBS
 *   ./a.out REPS   → "ns per rhs evaluation" and the state count
 * (CHECKED=1: with the test of the derivatives for NaN/Inf, as CVODE calls it) */
#define _POSIX_C_SOURCE 200809L
#include <time.h>

/* the generated main fills the big tables (tables_init_) and runs nrt_main:
 * here it only fills them */
#include "nutrt.h"
#define nrt_main(m, argc, argv) ((void)(m), (void)(argc), (void)(argv), 0)
#define main nutc_generated_main
#include GENERATED
#undef main
#undef nrt_main

int main(int argc, char **argv) {
  long reps = argc > 1 ? atol(argv[1]) : 100;
  nutc_generated_main(argc, argv);
  const nrt_model *m = &model;
  nrt_inst in = {0};
  in.p = calloc((size_t)(m->nparams + m->ncache + 1), sizeof *in.p);
  in.pset = calloc((size_t)m->nparams + 1, 1);
  in.v = calloc((size_t)m->nvars + 1, sizeof *in.v);
  in.pre = calloc((size_t)m->npre + 1, sizeof *in.pre);
  double *y = calloc((size_t)m->nstates + 1, sizeof *y), *ydot = calloc((size_t)m->nstates + 1, sizeof *ydot);
  for (int i = 0; i < m->nparams; i++) in.p[i] = m->param_defaults[i];
  in.err.t = NAN;
  /* as RK4 calls it: the derivatives' test left to the integrator (once a
   * step, on the new state); CHECKED=1: as CVODE and dopri5 call it */
  in.unchecked = !(getenv("CHECKED") && atoi(getenv("CHECKED")));
  if ((m->derive && m->derive(&in)) || (m->start && m->start(&in, y))) { fprintf(stderr, "%s\n", in.err.msg); return 1; }
  if (m->rhs(&in, m->t0, y, ydot)) { fprintf(stderr, "%s\n", in.err.msg); return 1; }
  struct timespec a, b;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
  for (long r = 0; r < reps; r++) m->rhs(&in, m->t0, y, ydot);
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
  double ns = ((double)(b.tv_sec - a.tv_sec) * 1e9 + (double)(b.tv_nsec - a.tv_nsec)) / (double)reps;
  double sum = 0;
  for (int i = 0; i < m->nstates; i++) sum += ydot[i];
  printf("generated %d states %.1f ns per rhs (%.3f ns per state) checksum %.17g\n", m->nstates, ns, ns / m->nstates, sum);
  return 0;
}
