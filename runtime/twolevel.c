/*
 * twolevel.c — the paper's two-level method.
 *
 * First level: every subsystem integrates its own states over the step
 * with its own RK4, seeing the other subsystems only through the coupling
 * variables, linearly interpolated across the step between their value at
 * the step's start and a guess for its end.  Second level: the guess is
 * iterated — G(c) is what the subsystems produce at the step's end when
 * they were fed c — by Wegstein's method until G(c) = c.
 */
#include "nutrt.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#define TL_MAXIT 50

typedef struct TL {
  const nrt_model *m;
  nrt_inst *in;
  int n, nc, substeps;
  double t0, h;          /* the current step */
  double *y0, *c0, *c1;  /* states and couplings at the step's start; end guess */
  double *cm, hp;        /* couplings at the previous step's start, and its length (0: none) */
  double *a, *b;         /* c(t0 + tau) = c0 + a*tau + b*tau^2 across the step */
  double cap;            /* stages sample no later than this (just before an input's jump) */
  double *k1, *k2, *k3, *k4, *ys;   /* RK4 work */
  int **idx; int *nidx;  /* state indices of each subsystem */
  long rhs_evals;
} TL;

/* Couplings as the subsystems see them at time tau into the step: the
 * parabola through the previous step's start, this step's start and the
 * guess for its end (a line on the first step).  A line alone made the
 * method first order in dt; the parabola makes it second.  Its
 * coefficients are set once per guess (fit_couplings), so that each of the
 * many stages costs two multiply-adds per coupling, not three divisions. */
static void fit_couplings(TL *T) {
  double h = T->h, hp = T->hp;
  for (int j = 0; j < T->nc; j++) {
    double c0 = T->c0[j], s1 = (T->c1[j] - c0) / h;
    if (hp > 0) {
      double s0 = (c0 - T->cm[j]) / hp;
      T->a[j] = (s1 * hp + s0 * h) / (h + hp);
      T->b[j] = (s1 - s0) / (h + hp);
    } else {
      T->a[j] = s1; T->b[j] = 0;
    }
  }
}

static void set_couplings(TL *T, double tau) {
  const int *var = T->m->coup_vars;
  double *v = T->in->v;
  for (int j = 0; j < T->nc; j++) v[var[j]] = T->c0[j] + tau * (T->a[j] + tau * T->b[j]);
}

static int stage(TL *T, int s, double t, const double *y, double *k) {
  set_couplings(T, t - T->t0);
  T->rhs_evals++;
  return T->m->sub_rhs(T->in, s, fmin(t, T->cap), y, k);
}

/* y_s += a*k_s over the indices of subsystem s, into out (other entries: y) */
static void axpy(TL *T, int s, double *out, const double *y, double a, const double *k) {
  memcpy(out, y, sizeof(double) * (size_t)T->n);
  for (int i = 0; i < T->nidx[s]; i++) {
    int j = T->idx[s][i];
    out[j] = y[j] + a * k[j];
  }
}

/* Classic RK4 for subsystem s over the whole step, in substeps. */
static int advance(TL *T, int s, double *y) {
  if (T->nidx[s] == 0) return 0;
  double hs = T->h / T->substeps;
  for (int k = 0; k < T->substeps; k++) {
    double t = T->t0 + k * hs;
    int st;
    if ((st = stage(T, s, t, y, T->k1))) return st;
    axpy(T, s, T->ys, y, hs / 2, T->k1);
    if ((st = stage(T, s, t + hs / 2, T->ys, T->k2))) return st;
    axpy(T, s, T->ys, y, hs / 2, T->k2);
    if ((st = stage(T, s, t + hs / 2, T->ys, T->k3))) return st;
    axpy(T, s, T->ys, y, hs, T->k3);
    if ((st = stage(T, s, t + hs, T->ys, T->k4))) return st;
    for (int i = 0; i < T->nidx[s]; i++) {
      int j = T->idx[s][i];
      y[j] += hs / 6 * (T->k1[j] + 2 * T->k2[j] + 2 * T->k3[j] + T->k4[j]);
    }
  }
  return 0;
}

/* G(c): integrate every subsystem across the step fed with guess c, then
 * read the couplings at the step's end: states as integrated, algebraic
 * couplings from the whole model at those states (its plan is in
 * dependency order, so a chain of algebraic couplings needs no iteration;
 * only what the subsystems' integrations did with the guess does). */
static int evaluate(TL *T, const double *c, double *y, double *gc) {
  const nrt_model *m = T->m;
  memcpy(T->c1, c, sizeof(double) * (size_t)T->nc);
  fit_couplings(T);
  memcpy(y, T->y0, sizeof(double) * (size_t)T->n);
  for (int s = 0; s < m->nsubsys; s++) {
    int st = advance(T, s, y);
    if (st) return st;
  }
  T->rhs_evals++;
  int st = m->rhs(T->in, T->t0 + T->h, y, T->k1);
  if (st) return st;
  for (int j = 0; j < T->nc; j++)
    gc[j] = m->coup_state[j] >= 0 ? y[m->coup_state[j]] : T->in->v[m->coup_vars[j]];
  return 0;
}

static int alloc_tl(TL *T, const nrt_model *m, nrt_inst *in, int substeps) {
  T->m = m; T->in = in;
  T->n = m->nstates; T->nc = m->ncoup;
  T->substeps = substeps > 0 ? substeps : 1;
  size_t n = (size_t)(T->n ? T->n : 1), nc = (size_t)(T->nc ? T->nc : 1);
  T->y0 = calloc(n, sizeof(double)); T->ys = calloc(n, sizeof(double));
  T->k1 = calloc(n, sizeof(double)); T->k2 = calloc(n, sizeof(double));
  T->k3 = calloc(n, sizeof(double)); T->k4 = calloc(n, sizeof(double));
  T->c0 = calloc(nc, sizeof(double)); T->c1 = calloc(nc, sizeof(double));
  T->a = calloc(nc, sizeof(double)); T->b = calloc(nc, sizeof(double));
  T->idx = calloc((size_t)m->nsubsys, sizeof(int *));
  T->nidx = calloc((size_t)m->nsubsys, sizeof(int));
  if (!T->y0 || !T->ys || !T->k1 || !T->k2 || !T->k3 || !T->k4 || !T->c0 || !T->c1 || !T->a || !T->b || !T->idx || !T->nidx)
    return NRT_ENOMEM;
  for (int s = 0; s < m->nsubsys; s++) {
    T->idx[s] = calloc(n, sizeof(int));
    if (!T->idx[s]) return NRT_ENOMEM;
  }
  for (int i = 0; i < T->n; i++) {
    int s = m->state_subsys[i];
    T->idx[s][T->nidx[s]++] = i;
  }
  return 0;
}

static void free_tl(TL *T) {
  free(T->y0); free(T->ys); free(T->k1); free(T->k2); free(T->k3); free(T->k4);
  free(T->c0); free(T->c1); free(T->a); free(T->b);
  for (int s = 0; T->idx && s < T->m->nsubsys; s++) free(T->idx[s]);
  free(T->idx); free(T->nidx);
}

/* Wegstein on the couplings of one step; y receives the states at its end. */
static int couple_step(TL *T, const nrt_ivp_opts *opts, double *c, double *scale, double *y,
                       double *work, long *iters, nrt_err *err) {
  int nc = T->nc;
  double *g = work, *cprev = work + nc, *gprev = work + 2 * nc;
  double rtol = opts->rtol > 0 ? opts->rtol : 1e-6, atol = opts->atol > 0 ? opts->atol : 1e-12;
  int worst = -1;
  double worst_change = 0;
  for (int it = 1; it <= TL_MAXIT; it++) {
    int st = evaluate(T, c, y, g);
    if (st) return st;
    *iters = it;
    bool done = true;
    worst = -1; worst_change = 0;
    for (int j = 0; j < nc; j++) {
      if (!isfinite(g[j]))
        return nrt_fail(err, NRT_ENAN, T->t0 + T->h, "two-level: coupling variable %s is not a number",
                        T->m->coup_names[j]);
      double tol = rtol * fmax(scale[j], fabs(g[j])) + atol;
      double change = fabs(g[j] - c[j]) / tol;
      if (change > 1) done = false;
      if (change > worst_change) { worst_change = change; worst = j; }
    }
    if (done) { memcpy(c, g, sizeof(double) * (size_t)nc); return 0; }
    for (int j = 0; j < nc; j++) {
      double next = g[j];
      if (it > 1 && c[j] != cprev[j]) {
        double slope = (g[j] - gprev[j]) / (c[j] - cprev[j]);
        double q = slope / (slope - 1);
        if (!isfinite(q)) q = 0;
        q = fmin(0.9, fmax(-5, q));   /* accelerate a creeping iteration, damp an oscillating one */
        next = q * c[j] + (1 - q) * g[j];
      }
      cprev[j] = c[j]; gprev[j] = g[j];
      c[j] = next;
    }
  }
  return nrt_fail(err, NRT_ENOCONV, T->t0 + T->h,
                  "two-level: the subsystems' coupling did not converge in %d iterations (%s still moves %.3g "
                  "times its tolerance); take a smaller dt", TL_MAXIT, worst >= 0 ? T->m->coup_names[worst] : "?",
                  worst_change);
}

int nrt_twolevel(const nrt_model *m, nrt_inst *in, const nrt_ivp_opts *opts, int substeps,
                 nrt_outfn out, void *out_ctx, double *y, nrt_ivp_stats *stats,
                 nrt_twolevel_stats *tl, nrt_err *err) {
  if (m->nsubsys <= 0 || !m->sub_rhs)
    return nrt_fail(err, NRT_EARG, NAN, "method twolevel is not available for this task (no subsystems)");
  if (!(opts->dt > 0)) return nrt_fail(err, NRT_EARG, NAN, "two-level: dt must be positive");
  TL T = {0};
  int st = alloc_tl(&T, m, in, substeps);
  size_t nc = (size_t)(m->ncoup ? m->ncoup : 1);
  double *c = calloc(nc, sizeof(double)), *cold = calloc(nc, sizeof(double));
  double *scale = calloc(nc, sizeof(double)), *work = calloc(3 * nc, sizeof(double));
  double *ydot = calloc((size_t)(m->nstates ? m->nstates : 1), sizeof(double));
  if (st || !c || !cold || !scale || !work || !ydot) { st = nrt_fail(err, NRT_ENOMEM, NAN, "out of memory"); goto done; }
  double t = opts->t0;
  /* consistent couplings at t0 from the whole model */
  if ((st = m->rhs(in, t, y, ydot))) goto done;
  for (int j = 0; j < m->ncoup; j++) { T.c0[j] = in->v[m->coup_vars[j]]; scale[j] = fabs(T.c0[j]); }
  if (out && (st = out(out_ctx, t, y))) goto done;
  long nsteps = (long)ceil((opts->t1 - opts->t0) / opts->dt - 1e-9);
  nrt_progress pb;
  nrt_progress_begin(&pb, opts->progress, opts->t0, opts->t1);
  T.cm = cold;
  bool first = true;
  for (long k = 1; k <= nsteps; k++) {
    double target = k == nsteps ? opts->t1 : opts->t0 + (double)k * opts->dt;
    while (t < target) {   /* up to the grid point, stopping at every known jump of an input */
      double stop = nrt_next_stop(opts, t), t1 = fmin(target, stop);
      T.cap = stop <= target && stop < opts->t1 ? nextafter(t1, -INFINITY) : INFINITY;
      T.hp = first ? 0 : T.h;
      T.t0 = t; T.h = t1 - t;
      memcpy(T.y0, y, sizeof(double) * (size_t)T.n);
      /* first guess: extrapolation of the last two steps */
      for (int j = 0; j < m->ncoup; j++) c[j] = T.hp > 0 ? T.c0[j] + (T.c0[j] - cold[j]) * T.h / T.hp : T.c0[j];
      long iters = 0;
      st = couple_step(&T, opts, c, scale, y, work, &iters, err);
      tl->steps++;
      tl->iterations += iters;
      if (iters > tl->max_iterations) tl->max_iterations = iters;
      tl->hist[iters > 5 ? 5 : iters - 1 < 0 ? 0 : iters - 1]++;
      if (st) { tl->failures++; goto done; }
      for (int j = 0; j < m->ncoup; j++) {
        cold[j] = T.c0[j];
        T.c0[j] = c[j];
        scale[j] = fmax(scale[j], fabs(c[j]));
      }
      t = t1;
      first = false;
      stats->steps++;
      /* outputs before on_step: at t_n, pre(x) is still x(t_{n-1}) */
      if (t >= target && out && (st = out(out_ctx, t, y))) goto done;
      if (opts->on_step && (st = opts->on_step(out_ctx, t, y))) goto done;
      nrt_progress_update(&pb, t);
    }
  }
  nrt_progress_end(&pb);
done:
  stats->rhs_evals += T.rhs_evals;
  free(c); free(cold); free(scale); free(work); free(ydot);
  free_tl(&T);
  return st;
}
