/* newton.c — damped Newton and Wegstein iteration for algebraic loops.
 *
 * Hydraulic unknowns span seventeen decades (leakage flows of 1e-10 m³/s,
 * pressures of 1e7 Pa), so nothing here assumes unit scale: perturbations
 * are sized per unknown, residual rows are weighted by a scaling taken from
 * the Jacobian, and convergence is judged per unknown (rtol*|x|+atol). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutrt.h"

/* Below this, a row-scaled residual is zero for all practical purposes. */
#define SCALED_RES_TINY 1e-14
/* Line search: Armijo constant and smallest damping factor tried. */
#define ARMIJO 1e-4
#define LAMBDA_MIN 1e-4
/* A residual resolved a perturbation when it moved by at least this
 * fraction of itself; below that its difference is mostly rounding. */
#define FD_SIGNAL 1e-10

const char *nrt_solver_name(const nrt_solver_opts *opts, int unknown, int i, char *buf, size_t size) {
  const char *s = opts && opts->name ? opts->name(opts->name_ctx, unknown, i, buf, size) : NULL;
  if (s) return s;
  snprintf(buf, size, unknown ? "unknown #%d" : "equation #%d", i);
  return buf;
}

static int all_finite(int n, const double *v, int *bad) {
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i])) {
      if (bad) *bad = i;
      return 0;
    }
  return 1;
}

/* ---- forward-difference Jacobian ----------------------------------------
 *
 * h_j = sqrt(eps)*max(|x_j|, floor) is right for an unknown of known size.
 * An unknown at zero has no size: its floor (atol) may be 1e-12 while it is
 * a pressure of 1e7 Pa, and then most residuals cannot see the perturbation
 * at all.  So the probe grows (x1000) while some row has not yet resolved
 * it, and each row keeps the difference quotient of the smallest probe it
 * resolved: a flow row keeps its tiny step, a weakly coupled pressure row
 * gets the large one it needs. */

/* Row i resolved the probe: it moved by more than rounding noise. */
static int row_resolved(double r, double rp) {
  double d = fabs(rp - r);
  return d > 0 && d >= FD_SIGNAL * fmax(fabs(r), fabs(rp));
}

/* f at x + h e_j into rp, from the other side when that side is outside the
 * domain (NaN/Inf, e.g. sqrt of a negative pressure drop); *h receives the
 * step actually taken.  Returns f's status, or NRT_ENAN. */
static int fd_probe(nrt_resfn f, void *ctx, int n, double *xp, int j, double *h,
                    double *rp, long *fevals) {
  double xj = xp[j];
  for (int side = 0; side < 2; side++) {
    xp[j] = xj + *h;
    double step = xp[j] - xj;   /* the step actually representable */
    int st = f(ctx, xp, rp);
    (*fevals)++;
    xp[j] = xj;
    if (st) return st;
    if (all_finite(n, rp, NULL) && step != 0) {
      *h = step;
      return NRT_OK;
    }
    *h = -*h;
  }
  return NRT_ENAN;
}

/* Stores the quotients of the rows not yet resolved; returns how many rows
 * still want a larger probe (noise-level rows; for an unknown at zero, also
 * rows that did not move). */
static int fd_take(int n, double *J, int j, const double *r, const double *rp, double h,
                   double *resolved, int at_zero, double *sized) {
  int want = 0;
  for (int i = 0; i < n; i++) {
    if (resolved[i]) continue;
    J[i * n + j] = (rp[i] - r[i]) / h;
    if (row_resolved(r[i], rp[i])) {
      resolved[i] = 1;
      if (r[i] != 0) *sized = fabs(h);   /* a row at zero resolves any probe: it tells no scale */
    } else if (at_zero || rp[i] != r[i])
      want++;
  }
  return want;
}

static int fd_column(nrt_resfn f, void *ctx, int n, double *xp, const double *r,
                     double floor, int j, double *J, double *typ, double *rp,
                     double *resolved, long *fevals, const nrt_solver_opts *opts, nrt_err *err) {
  const double sqeps = sqrt(DBL_EPSILON);
  double xj = xp[j];
  int at_zero = fabs(xj) <= floor;
  double h = sqeps * fmax(fabs(xj), floor);
  if (!(h > 0)) h = sqeps * DBL_MIN;   /* guard h = 0 */
  /* growth stops at 0.1% of the unknown, or at 1e-2 for one at zero */
  double hcap = at_zero ? 1e-2 : 1e-3 * fabs(xj);
  int st = fd_probe(f, ctx, n, xp, j, &h, rp, fevals);
  if (st == NRT_ENAN) {
    char name[256];
    return nrt_fail(err, NRT_ENAN, NAN, "residual is NaN/Inf on both sides of %s = %g",
                    nrt_solver_name(opts, 1, j, name, sizeof name), xj);
  }
  if (st) return st;
  for (int i = 0; i < n; i++) resolved[i] = 0;
  double sized = 0;   /* the largest probe a row needed: the unknown's scale */
  int want = fd_take(n, J, j, r, rp, h, resolved, at_zero, &sized);
  for (double size = fabs(h); want > 0 && size < hcap;) {
    size = fmin(size * 1e3, hcap);
    double hbig = copysign(size, h);
    /* a probe of our own making: failing there only ends the growth */
    if (fd_probe(f, ctx, n, xp, j, &hbig, rp, fevals)) break;
    want = fd_take(n, J, j, r, rp, hbig, resolved, at_zero, &sized);
  }
  /* an unknown at zero that no row gave a scale to: a unit one, the same for
   * all of them (scales of 1e-300 against 1 would ruin the LU's equilibration) */
  typ[j] = sized > 0 ? sized / sqeps : at_zero ? 1 : fabs(h) / sqeps;
  return NRT_OK;
}

int nrt_fd_jacobian(nrt_resfn f, void *ctx, int n, const double *x, const double *r,
                    double floor, double *J, double *typ, double *work, long *fevals,
                    const nrt_solver_opts *opts, nrt_err *err) {
  double *xp = work, *rp = work + n, *resolved = work + 2 * n;
  memcpy(xp, x, n * sizeof *xp);
  for (int j = 0; j < n; j++) {
    int st = fd_column(f, ctx, n, xp, r, floor, j, J, typ, rp, resolved, fevals, opts, err);
    if (st) return st;
  }
  return NRT_OK;
}

void nrt_row_scale(int n, const double *J, const double *typ, const double *r, double *D) {
  for (int i = 0; i < n; i++) {
    double m = 0;
    for (int j = 0; j < n; j++) m = fmax(m, fabs(J[i * n + j] * typ[j]));
    if (!(m > 0 && isfinite(m))) m = fabs(r[i]) > 0 ? fabs(r[i]) : 1;
    D[i] = 1 / m;
  }
}

/* ---- Newton ------------------------------------------------------------- */

typedef struct newton {
  nrt_resfn f;
  void *ctx;
  int n, maxit, careful;
  double rtol, atol;
  const nrt_solver_opts *opts;   /* the names of residuals and unknowns */
  nrt_err *err;
  /* work arrays */
  double *J, *r, *dx, *xt, *rt, *D, *typ, *fdwork;
  int *piv;
  /* counters */
  long iterations, fevals, jacobians;
} newton;

static void solver_defaults(const nrt_solver_opts *o, int maxit, int *out_maxit,
                            double *rtol, double *atol) {
  *out_maxit = o && o->maxit > 0 ? o->maxit : maxit;
  *rtol = o && o->rtol > 0 ? o->rtol : 1e-10;
  *atol = o && o->atol > 0 ? o->atol : 1e-12;
}

static int newton_alloc(newton *nw) {
  int n = nw->n;
  double *block = calloc((size_t)n * n + 10 * (size_t)n, sizeof *block);
  nw->piv = calloc(n, sizeof *nw->piv);
  if (!block || !nw->piv) {
    free(block);
    free(nw->piv);
    return NRT_ENOMEM;
  }
  nw->J = block;
  nw->r = nw->J + (size_t)n * n;
  nw->dx = nw->r + n;
  nw->xt = nw->dx + n;
  nw->rt = nw->xt + n;
  nw->D = nw->rt + n;
  nw->typ = nw->D + n;
  nw->fdwork = nw->typ + n;   /* 3n */
  return NRT_OK;
}

static void newton_free(newton *nw) {
  free(nw->J);
  free(nw->piv);
}

static int eval(newton *nw, const double *x, double *r) {
  nw->fevals++;
  return nw->f(nw->ctx, x, r);
}

/* 0.5*||D r||², the merit function of the line search. */
static double merit(int n, const double *D, const double *r) {
  double s = 0;
  for (int i = 0; i < n; i++) s += (D[i] * r[i]) * (D[i] * r[i]);
  return 0.5 * s;
}

/* ||D r||_inf, and the row where it is largest. */
static double scaled_max(int n, const double *D, const double *r, int *row) {
  double m = 0;
  *row = 0;
  for (int i = 0; i < n; i++)
    if (fabs(D[i] * r[i]) > m) {
      m = fabs(D[i] * r[i]);
      *row = i;
    }
  return m;
}

/* The step is within tolerance: |dx_i| <= rtol*|x_i| + atol_i; careful:
 * the absolute part is atol only for an unknown whose scale (typ, from the
 * Jacobian's probes) is above atol/rtol: a flow of 2e-10 m3/s judged
 * against 1e-12 would stop at a relative error of 0.5 %.  (Not so in a
 * transient's loops: a tolerance tighter than the one they were tuned with
 * changed the load-holding circuit's trajectory by 3e-3.) */
static int step_within_tol(const newton *nw, const double *x, int careful) {
  for (int i = 0; i < nw->n; i++) {
    double a = careful ? fmin(nw->atol, nw->rtol * nw->typ[i]) : nw->atol;
    if (!(fabs(nw->dx[i]) <= nw->rtol * fabs(x[i]) + a)) return 0;
  }
  return 1;
}

static int zero_column(int n, const double *J) {
  for (int j = 0; j < n; j++) {
    int zero = 1;
    for (int i = 0; i < n && zero; i++) zero = J[i * n + j] == 0;
    if (zero) return j;
  }
  return -1;
}

static int fail_noconv(newton *nw, const char *why) {
  int row;
  char name[256];
  double res = scaled_max(nw->n, nw->D, nw->r, &row);
  return nrt_fail(nw->err, NRT_ENOCONV, NAN,
                  "Newton %s after %ld iterations (scaled residual %.3g, largest in "
                  "%s, where it is %.6g)",
                  why, nw->iterations, res, nrt_solver_name(nw->opts, 0, row, name, sizeof name), nw->r[row]);
}

/* Jacobian at x, then the Newton correction dx = -J⁻¹ r. */
static int newton_direction(newton *nw, const double *x, int first) {
  int n = nw->n;
  int st = nrt_fd_jacobian(nw->f, nw->ctx, n, x, nw->r, nw->atol, nw->J, nw->typ,
                           nw->fdwork, &nw->fevals, nw->opts, nw->err);
  if (st) return st;
  nw->jacobians++;
  if (first) nrt_row_scale(n, nw->J, nw->typ, nw->r, nw->D);
  int k = zero_column(n, nw->J);
  char name[256];
  if (k >= 0)
    return nrt_fail(nw->err, NRT_ESINGULAR, NAN,
                    "singular Jacobian: no residual depends on %s (= %g)",
                    nrt_solver_name(nw->opts, 1, k, name, sizeof name), x[k]);
  /* The LU works on the equilibrated Jacobian E*J*diag(typ): each row in
   * the units of its residual, each column in those of its unknown.  Its
   * singularity test compares a pivot with its column, and unscaled, a
   * column holding a force row (1e2 N/Pa) and flow rows (1e-12 m3/s/Pa)
   * called the flow rows' pivot rounding noise. */
  double *E = nw->fdwork;
  for (int i = 0; i < n; i++) {
    double m = 0;
    for (int j = 0; j < n; j++) m = fmax(m, fabs(nw->J[i * n + j] * nw->typ[j]));
    E[i] = m > 0 && isfinite(m) ? 1 / m : 1;
    for (int j = 0; j < n; j++) nw->J[i * n + j] *= E[i] * nw->typ[j];
  }
  if (nrt_lu_factor(n, nw->J, nw->piv))
    return nrt_fail(nw->err, NRT_ESINGULAR, NAN,
                    "singular Jacobian: the column of %s depends on the "
                    "others (after %ld iterations)",
                    nrt_solver_name(nw->opts, 1, nw->piv[0], name, sizeof name), nw->iterations);
  for (int i = 0; i < n; i++) nw->dx[i] = -E[i] * nw->r[i];
  nrt_lu_solve(n, nw->J, nw->piv, nw->dx);
  for (int j = 0; j < n; j++) nw->dx[j] *= nw->typ[j];
  return NRT_OK;
}

/* Backtracking along dx: accepts xt = x + lambda*dx when the merit falls by
 * the Armijo amount (for a full step that is already within tolerance, when
 * it merely does not grow).  Returns 0 and sets *accepted, or f's status. */
static int line_search(newton *nw, const double *x, double phi, int small,
                       double *phi_new, int *accepted) {
  int n = nw->n;
  *accepted = 0;
  for (double lambda = 1; lambda >= LAMBDA_MIN; lambda *= 0.5) {
    for (int i = 0; i < n; i++) nw->xt[i] = x[i] + lambda * nw->dx[i];
    int st = eval(nw, nw->xt, nw->rt);
    if (st) return st;
    if (!all_finite(n, nw->rt, NULL)) continue;   /* left the domain: shorten */
    double phit = merit(n, nw->D, nw->rt);
    /* the Newton direction lowers the merit at rate -2*phi */
    if (phit <= (1 - 2 * ARMIJO * lambda) * phi || (small && lambda == 1 && phit <= phi)) {
      *phi_new = phit;
      *accepted = 1;
      return NRT_OK;
    }
    if (small) return NRT_OK;   /* within tolerance, only rounding noise is left */
  }
  return NRT_OK;
}

static int newton_iterate(newton *nw, double *x) {
  int n = nw->n, row, bad;
  int st = eval(nw, x, nw->r);
  if (st) return st;
  char name[256];
  if (!all_finite(n, nw->r, &bad))
    return nrt_fail(nw->err, NRT_ENAN, NAN, "residual of %s is NaN/Inf at the start point",
                    nrt_solver_name(nw->opts, 0, bad, name, sizeof name));
  double phi = 0;
  for (int it = 0; it < nw->maxit; it++) {
    int all_zero = 1;
    for (int i = 0; i < n; i++) all_zero &= nw->r[i] == 0;
    if (all_zero) return NRT_OK;
    st = newton_direction(nw, x, it == 0);
    if (st) return st;
    if (it == 0) phi = merit(n, nw->D, nw->r);
    int small = step_within_tol(nw, x, nw->careful), accepted;
    /* a tiny scaled residual is a root when the Newton step agrees, within
     * the plain tolerance (an unknown at 0 by symmetry has steps of noise):
     * rows are scaled by their largest entry, which a square root's slope
     * near its kink makes huge (careful only) */
    if ((!nw->careful || step_within_tol(nw, x, 0)) && scaled_max(n, nw->D, nw->r, &row) <= SCALED_RES_TINY)
      return NRT_OK;
    double phi_new;
    st = line_search(nw, x, phi, small, &phi_new, &accepted);
    if (st) return st;
    if (!accepted) {
      if (small) return NRT_OK;
      return fail_noconv(nw, "stalled (no descent along the Newton direction)");
    }
    nw->iterations++;
    memcpy(x, nw->xt, n * sizeof *x);
    memcpy(nw->r, nw->rt, n * sizeof *x);
    phi = phi_new;
    if (small) return NRT_OK;
    if (scaled_max(n, nw->D, nw->r, &row) <= SCALED_RES_TINY) return NRT_OK;
  }
  return fail_noconv(nw, "did not converge");
}

static void add_stats(nrt_solver_stats *s, long its, long fevals, long jacs, int st) {
  if (!s) return;
  s->iterations += its;
  s->fevals += fevals;
  s->jacobians += jacs;
  s->calls++;
  if (st) s->failures++;
}

int nrt_newton(nrt_resfn f, void *ctx, int n, double *x, const nrt_solver_opts *opts,
               nrt_solver_stats *stats, nrt_err *err) {
  newton nw = {.f = f, .ctx = ctx, .n = n, .opts = opts, .err = err, .careful = opts && opts->careful};
  solver_defaults(opts, 50, &nw.maxit, &nw.rtol, &nw.atol);
  int st = NRT_OK;
  if (n < 0) st = nrt_fail(err, NRT_EARG, NAN, "Newton: negative system size %d", n);
  else if (n > 0 && newton_alloc(&nw))
    st = nrt_fail(err, NRT_ENOMEM, NAN, "Newton: out of memory for %d unknowns", n);
  else if (n > 0) {
    st = newton_iterate(&nw, x);
    newton_free(&nw);
  }
  add_stats(stats, nw.iterations, nw.fevals, nw.jacobians, st);
  return st;
}

/* ---- Wegstein ----------------------------------------------------------- */

typedef struct wegstein {
  nrt_fixfn g;
  void *ctx;
  int n, maxit;
  double rtol, atol, qmin, qmax;
  const nrt_solver_opts *opts;   /* the names of the components (the tears) */
  nrt_err *err;
  double *xold, *gold, *gx, *best, *x0;
  double best_ratio;
  int best_worst;   /* the component furthest from converged at best */
  long iterations, fevals;
} wegstein;

/* Worst ratio |g(x)-x| / (rtol*|ref|+atol) over the components; with
 * ref = x, <= 1 means converged.  *worst receives the component. */
static double fix_ratio(const wegstein *w, const double *x, const double *gx,
                        const double *ref, int *worst) {
  double m = 0;
  *worst = 0;
  for (int i = 0; i < w->n; i++) {
    double q = fabs(gx[i] - x[i]) / (w->rtol * fabs(ref[i]) + w->atol);
    if (!(q <= m)) {
      m = q;
      *worst = i;
    }
  }
  return m;
}

/* Per component: q = s/(s-1) with s the secant slope of g, clamped. */
static double wegstein_q(const wegstein *w, int i, const double *x) {
  double dx = x[i] - w->xold[i];
  if (dx == 0) return 0;
  double s = (w->gx[i] - w->gold[i]) / dx;
  double q = s / (s - 1);
  if (!isfinite(q)) return 0;   /* s = 1: no information, substitute directly */
  return fmin(fmax(q, w->qmin), w->qmax);
}

static int apply_g(wegstein *w, const double *x) {
  w->fevals++;
  int st = w->g(w->ctx, x, w->gx);
  if (st) return st;
  int bad;
  char name[256];
  if (!all_finite(w->n, w->gx, &bad))
    return nrt_fail(w->err, NRT_ENAN, NAN, "Wegstein: the next iterate of %s is NaN/Inf after %ld iterations",
                    nrt_solver_name(w->opts, 1, bad, name, sizeof name), w->iterations);
  return NRT_OK;
}

static int wegstein_iterate(wegstein *w, double *x) {
  int n = w->n, worst = 0;
  for (int it = 0; it <= w->maxit; it++) {
    int st = apply_g(w, x);
    if (st) {
      if (it > 0) memcpy(x, w->best, n * sizeof *x);
      return st;
    }
    if (it == 0) memcpy(w->x0, x, n * sizeof *x);
    /* "best" is judged on the start point's scale: relative to itself, a
     * diverging iterate would look ever better (|g(x)-x|/|x| -> const) */
    double ratio0 = fix_ratio(w, x, w->gx, w->x0, &worst);
    if (ratio0 < w->best_ratio) {
      w->best_ratio = ratio0;
      w->best_worst = worst;
      memcpy(w->best, x, n * sizeof *x);
    }
    if (fix_ratio(w, x, w->gx, x, &worst) <= 1) {
      memcpy(x, w->gx, n * sizeof *x);   /* one more substitution is free */
      return NRT_OK;
    }
    if (it == w->maxit) break;
    for (int i = 0; i < n; i++) {
      double q = it == 0 ? 0 : wegstein_q(w, i, x);
      w->xold[i] = x[i];
      w->gold[i] = w->gx[i];
      x[i] = q * x[i] + (1 - q) * w->gx[i];
    }
    w->iterations++;
  }
  memcpy(x, w->best, n * sizeof *x);
  char name[256];
  return nrt_fail(w->err, NRT_ENOCONV, NAN,
                  "Wegstein did not converge in %ld iterations (at best |g(x)-x| was "
                  "%.3g start-point tolerances in %s)",
                  w->iterations, w->best_ratio, nrt_solver_name(w->opts, 1, w->best_worst, name, sizeof name));
}

int nrt_wegstein(nrt_fixfn g, void *ctx, int n, double *x, const nrt_solver_opts *opts,
                 nrt_solver_stats *stats, nrt_err *err) {
  wegstein w = {.g = g, .ctx = ctx, .n = n, .opts = opts, .err = err, .best_ratio = INFINITY};
  solver_defaults(opts, 200, &w.maxit, &w.rtol, &w.atol);
  int bounds = opts && (opts->qmin != 0 || opts->qmax != 0);
  w.qmin = bounds ? opts->qmin : -5;
  w.qmax = bounds ? opts->qmax : 0;
  int st = NRT_OK;
  double *block = NULL;
  if (n < 0) st = nrt_fail(err, NRT_EARG, NAN, "Wegstein: negative system size %d", n);
  else if (w.qmin > w.qmax)
    st = nrt_fail(err, NRT_EARG, NAN, "Wegstein: qmin %g > qmax %g", w.qmin, w.qmax);
  else if (n > 0 && !(block = calloc(5 * (size_t)n, sizeof *block)))
    st = nrt_fail(err, NRT_ENOMEM, NAN, "Wegstein: out of memory for %d unknowns", n);
  else if (n > 0) {
    w.xold = block;
    w.gold = block + n;
    w.gx = block + 2 * n;
    w.best = block + 3 * n;
    w.x0 = block + 4 * n;
    st = wegstein_iterate(&w, x);
  }
  free(block);
  add_stats(stats, w.iterations, w.fevals, 0, st);
  return st;
}
