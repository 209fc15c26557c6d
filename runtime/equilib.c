/* equilib.c — nrt_equilibrium: the static (steady) point of a transient
 * model at one time, the states where every derivative is zero.
 *
 * A transient that starts from the classes' start values first relaxes
 * towards equilibrium (a servo sags before anything happens, the pump's
 * flow differs from the tank's); the paper's dynamic models are deviations
 * from the static or steady state.  So the states are solved for
 * der(y) = f(t0, y) = 0 with the inputs at t0, by nrt_solve_loop (Newton,
 * the extended residual, the homotopy) from the start values.
 *
 * Not every state takes part: one that no derivative depends on (a
 * position integrated from a velocity that nothing feeds back) has no
 * equilibrium value, and one whose derivative no state changes (a
 * constant given rate: steady motion) cannot be brought to rest.  Both
 * keep their start values; the first Jacobian tells which they are. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutrt.h"

/* Dense differences: n states at most (beyond, the Jacobian costs more
 * than the transient it prepares). */
#define EQ_MAXSTATES 2000

typedef struct Eq {
  const nrt_model *m;
  nrt_inst *in;
  double t;
  double *y, *ydot;   /* all states; their derivatives */
  int nfree;
  int *free;          /* the states solved for */
} Eq;

/* der(y) of the free states, the others held */
static int eq_residual(void *ctx, const double *x, double *r) {
  Eq *q = ctx;
  for (int k = 0; k < q->nfree; k++) q->y[q->free[k]] = x[k];
  int st = q->m->rhs(q->in, q->t, q->y, q->ydot);
  if (st) return st;
  for (int k = 0; k < q->nfree; k++) r[k] = q->ydot[q->free[k]];
  return 0;
}

/* The differences' words for residual i, der(x), and unknown i, x. */
static const char *eq_name(void *ctx, int unknown, int i, char *buf, size_t size) {
  const Eq *q = ctx;
  if (!q->m->state_names || i < 0 || i >= q->nfree) return NULL;
  const char *s = q->m->state_names[q->free[i]];
  if (unknown) return s;
  snprintf(buf, size, "der(%s)", s);
  return buf;
}

/* "x keeps its start value 0.1 (...)" for each state held, into note. */
static void held_note(const Eq *q, int j, int rests, char *note, size_t size) {
  if (!note || !size) return;
  size_t len = strlen(note);
  if (len + 1 >= size) return;
  char fallback[32];
  const char *name = q->m->state_names ? q->m->state_names[j] : fallback;
  if (!q->m->state_names) snprintf(fallback, sizeof fallback, "state #%d", j + 1);
  snprintf(note + len, size - len, "%s%s keeps its start value %.6g (%s)", len ? "; " : "", name, q->y[j],
           rests ? "no derivative depends on it: nothing fixes its value at rest"
                 : "its derivative depends on no state: it cannot come to rest");
}

/* The states that take part: some derivative depends on them, and their
 * own derivative depends on some state.  nfree = n at first.  The others
 * are named in note. */
static int choose_free(Eq *q, int n, char *note, size_t size, nrt_err *err) {
  double *J = malloc(sizeof *J * ((size_t)n * n + 5 * (size_t)n));
  if (!J) return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory for the equilibrium of %d states", n);
  double *x = J + (size_t)n * n, *r = x + n, *work = r + n;
  double *typ = malloc(sizeof *typ * (size_t)n);
  int st = typ ? 0 : NRT_ENOMEM;
  for (int k = 0; k < n; k++) x[k] = q->y[q->free[k]];
  if (!st) st = eq_residual(q, x, r);
  long fevals = 0;
  nrt_solver_opts names = {.name = eq_name, .name_ctx = q};
  if (!st) st = nrt_fd_jacobian(eq_residual, q, n, x, r, 1e-12, J, typ, work, &fevals, &names, err);
  /* the differences left the last probed state moved: every state back */
  for (int k = 0; k < n; k++) q->y[q->free[k]] = x[k];
  if (!st) {
    int k2 = 0;
    for (int j = 0; j < n; j++) {
      int row = 0, col = 0;
      for (int i = 0; i < n; i++) {
        row |= J[j * n + i] != 0;
        col |= J[i * n + j] != 0;
      }
      if (row && col) q->free[k2++] = q->free[j];
      else held_note(q, q->free[j], row, note, size);
    }
    q->nfree = k2;
  }
  free(typ);
  free(J);
  return st;
}

int nrt_equilibrium(const nrt_model *m, nrt_inst *in, double t, double *y, nrt_solver_stats *stats,
                    char *note, size_t note_size, nrt_err *err) {
  if (note && note_size) note[0] = '\0';
  int n = m->nstates;
  if (n <= 0 || !m->rhs) return 0;
  if (n > EQ_MAXSTATES)
    return nrt_fail(err, NRT_EARG, t, "start = static: %d states are more than the %d it solves for", n,
                    EQ_MAXSTATES);
  Eq q = {.m = m, .in = in, .t = t, .y = y, .nfree = n};
  q.ydot = malloc(sizeof *q.ydot * (size_t)n);
  q.free = malloc(sizeof *q.free * (size_t)n);
  double *x = malloc(sizeof *x * (size_t)n);
  const char **names = malloc(sizeof *names * (size_t)n);
  if (!q.ydot || !q.free || !x || !names) {
    free(q.ydot); free(q.free); free(x); free(names);
    return nrt_fail(err, NRT_ENOMEM, t, "out of memory for the equilibrium of %d states", n);
  }
  for (int k = 0; k < n; k++) q.free[k] = k;
  in->t = t;
  /* the loops inside the derivatives to rounding: their error is noise in
   * the residual here, and Newton stalls on noise */
  nrt_solver_opts inner = in->solver;
  in->solver.rtol = 1e-14;
  in->solver.atol = 1e-300;
  int st = choose_free(&q, n, note, note_size, err);
  if (st && st != NRT_ENOMEM) {   /* the differences at the start values: in the task's words */
    char why[sizeof err->msg];
    snprintf(why, sizeof why, "%s", err->msg[0] ? err->msg : in->err.msg);
    nrt_fail(err, st, t, "start = static: the derivatives' Jacobian at the start values failed: %.700s; give the states "
             "start values inside the relations' domains, or start from the start values (--start values)", why);
  }
  if (!st) {
    char (*fallback)[24] = NULL;
    if (!m->state_names) fallback = malloc(sizeof *fallback * (size_t)q.nfree);
    for (int k = 0; k < q.nfree; k++) {
      x[k] = y[q.free[k]];
      if (m->state_names) names[k] = m->state_names[q.free[k]];
      else if (fallback) { snprintf(fallback[k], sizeof fallback[k], "state #%d", q.free[k] + 1); names[k] = fallback[k]; }
    }
    /* the residuals: "der(x)" */
    char *dtext = m->state_names ? malloc((size_t)q.nfree * 80) : NULL;
    const char **dnames = dtext ? malloc(sizeof *dnames * (size_t)q.nfree) : NULL;
    for (int k = 0; dnames && k < q.nfree; k++) {
      snprintf(dtext + 80 * k, 80, "der(%.70s)", names[k]);
      dnames[k] = dtext + 80 * k;
    }
    nrt_loop L = {q.nfree, NRT_LOOP_NEWTON, m->state_names || fallback ? names : NULL, dnames, NULL, NULL, NULL, 0};
    st = nrt_solve_loop(&L, eq_residual, &q, NULL, NULL, x, NULL, stats, err);
    if (!st) for (int k = 0; k < q.nfree; k++) y[q.free[k]] = x[k];
    if (st) {
      char why[sizeof err->msg];
      snprintf(why, sizeof why, "%s", err->msg);
      nrt_fail(err, st, t, "start = static: no state where every derivative is zero was found: %s; "
               "or start from the start values (--start values)", why);
    }
    free(fallback);
    free(dtext);
    free(dnames);
  }
  in->solver = inner;
  /* leave the model's values at the point found (or at the start values) */
  if (!st) st = m->rhs(in, t, y, q.ydot);
  free(q.ydot); free(q.free); free(x); free(names);
  return st;
}
