/* optim.c — optimisation and identification with NLopt.
 *
 * The generated simulator optimises itself: one evaluation of the objective
 * is one run of the model (nrt_run_model, run.c) with the varied
 * parameters set; the model's sample() gives the aggregates' arguments at
 * every output point, they are aggregated here, and finish() gives the
 * objective and the constraints.  A fit's objective is computed here: the
 * least squares of the simulated columns against the measured ones, at the
 * data's times (cubic interpolation between output points, exact on them),
 * each column divided by its largest measured magnitude and averaged over
 * its points, summed over the columns.
 *
 * Gradient-based algorithms get finite differences of the whole simulation:
 * central where both sides are within the bounds, one-sided at a bound, the
 * step a fraction (fdstep) of the bounds' width.  Every evaluation is cached
 * by x, so the objective and the constraints at one point cost one run.
 *
 * A failed run stops the optimisation with its message (on_failure = error,
 * the default) or counts as a penalty: the objective (and every constraint)
 * gets `penalty`, by default 1000 (1 + the largest |objective| so far).
 * The start point must simulate in either case. */
#include "nutrt.h"

#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* ---- the algorithms ------------------------------------------------------------ */
static const struct {
  const char *name;
  nlopt_algorithm alg;
  int ineq, eq, grad;
} algorithms[] = {
  {"bobyqa", NLOPT_LN_BOBYQA, 0, 0, 0},      {"cobyla", NLOPT_LN_COBYLA, 1, 1, 0},
  {"neldermead", NLOPT_LN_NELDERMEAD, 0, 0, 0}, {"sbplx", NLOPT_LN_SBPLX, 0, 0, 0},
  {"slsqp", NLOPT_LD_SLSQP, 1, 1, 1},        {"lbfgs", NLOPT_LD_LBFGS, 0, 0, 1},
  {"mma", NLOPT_LD_MMA, 1, 0, 1},            {"direct", NLOPT_GN_DIRECT_L, 0, 0, 0},
  {"crs", NLOPT_GN_CRS2_LM, 0, 0, 0},        {"isres", NLOPT_GN_ISRES, 1, 1, 0},
};
enum { NALG = sizeof algorithms / sizeof algorithms[0] };

static int algorithm_index(const char *name) {
  for (int i = 0; name && i < NALG; i++)
    if (strcmp(algorithms[i].name, name) == 0) return i;
  return -1;
}

int nrt_optim_algorithm(const char *name, int *ineq, int *eq, int *gradient) {
  int i = algorithm_index(name);
  if (i < 0) return -1;
  if (ineq) *ineq = algorithms[i].ineq;
  if (eq) *eq = algorithms[i].eq;
  if (gradient) *gradient = algorithms[i].grad;
  return (int)algorithms[i].alg;
}

const char *nrt_optim_algorithms(void) {
  return "bobyqa, cobyla, neldermead, sbplx, slsqp, lbfgs, mma, direct, crs, isres";
}

static void capable_list(char *buf, size_t size, int ineq, int eq) {
  size_t len = 0;
  buf[0] = '\0';
  for (int i = 0; i < NALG && len < size; i++)
    if ((!ineq || algorithms[i].ineq) && (!eq || algorithms[i].eq))
      len += (size_t)snprintf(buf + len, size - len, "%s%s", len ? ", " : "", algorithms[i].name);
}

static const char *result_words(nlopt_result r) {
  switch (r) {
  case NLOPT_SUCCESS: return "converged";
  case NLOPT_STOPVAL_REACHED: return "reached the stop value";
  case NLOPT_FTOL_REACHED: return "converged: the objective changed by less than ftol";
  case NLOPT_XTOL_REACHED: return "converged: the varied values changed by less than xtol";
  case NLOPT_MAXEVAL_REACHED: return "stopped after maxeval evaluations, not converged";
  case NLOPT_MAXTIME_REACHED: return "stopped after maxtime seconds, not converged";
  case NLOPT_FAILURE: return "failed (NLopt gives no reason)";
  case NLOPT_INVALID_ARGS: return "failed: invalid arguments (bounds, start point or settings)";
  case NLOPT_OUT_OF_MEMORY: return "failed: out of memory";
  case NLOPT_ROUNDOFF_LIMITED: return "stopped: round-off limited the progress (the point may still be good)";
  case NLOPT_FORCED_STOP: return "stopped: a simulation failed";
  default: return "ended with an unknown result";
  }
}

/* ---- the state of one optimisation ------------------------------------------------ */
typedef struct Opt {
  const nrt_model *m;
  const nrt_optim *op;
  nrt_inst *in;
  const nrt_ivp_opts *base;
  const nrt_optim_args *args;
  int n, nf;                 /* varied; 1 + constraints */
  int nineq, neq, *ineq_idx, *eq_idx;
  double *lo, *hi, *h;       /* bounds, finite-difference steps */
  /* one run */
  double *a, *agg, *first;   /* sampled arguments, aggregates, first values */
  double x0, xprev, xlast;
  long npoints;
  /* fit */
  nrt_table **tab;
  const double **dt, **dv;
  int *dn;
  double *scale;
  double *trx, *try_;        /* trajectory: x and the fitted columns, row by row */
  long ntr, captr;
  /* the last evaluation */
  double *cx, *cf, *cgrad;   /* cgrad: nf rows of n */
  int cvalid, cgvalid;
  double *tf;                /* scratch f for finite differences */
  /* counts */
  long evals, sims, failures;
  double worst;
  double best_f;
  /* trace */
  nrt_csv *trace;
  double *trow;
  int tracing;
  /* the final run at the optimum */
  int final;
  nrt_csv *response;
  double *rrow;
  double **keep; long nkeep, capkeep; int nkeepcols;
  /* failure that ends the optimisation */
  int hard;
  nrt_err fail;
  double *fail_x;
  nlopt_opt opt;
  nrt_ivp_stats ivp;
  double started, last_progress;
  int progress, drawn;
} Opt;

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const char *vary_name(const Opt *o, int i) { return o->m->param_names[o->op->vary_param[i]]; }

/* ---- sampling ------------------------------------------------------------------------ */
static int keep_point(Opt *o, double x) {
  const nrt_model *m = o->m;
  m->output(o->in, o->rrow + 1);
  o->rrow[0] = x;
  if (o->response && nrt_csv_row(o->response, m->kind != NRT_TRANSIENT && m->sweep_param < 0 ? o->rrow + 1 : o->rrow))
    return nrt_fail(&o->in->err, NRT_EIO, NAN, "cannot write the response: the output is not writable");
  if (!o->nkeepcols) return 0;
  if (o->nkeep == o->capkeep) {
    long nc = o->capkeep ? 2 * o->capkeep : 1024;
    for (int c = 0; c < o->nkeepcols; c++) {
      double *q = realloc(o->keep[c], (size_t)nc * sizeof *q);
      if (!q) return nrt_fail(&o->in->err, NRT_ENOMEM, NAN, "out of memory");
      o->keep[c] = q;
    }
    o->capkeep = nc;
  }
  o->keep[0][o->nkeep] = x;
  int np = m->nplot > 0 ? m->nplot : m->nout;
  for (int s = 0; s < np && s + 1 < o->nkeepcols; s++)
    o->keep[1 + s][o->nkeep] = o->rrow[1 + (m->nplot > 0 ? m->plot_out[s] : s)];
  o->nkeep++;
  return 0;
}

static int sample(void *ctx, nrt_inst *in, double x) {
  Opt *o = ctx;
  const nrt_optim *op = o->op;
  if (op->nagg) op->sample(in, x, o->a);
  int first = o->npoints == 0;
  for (int k = 0; k < op->nagg; k++) {
    double a = o->a[k], *g = &o->agg[k];
    switch (op->agg_kind[k]) {
    case NRT_AGG_FINAL: *g = a; break;
    case NRT_AGG_INITIAL: if (first) *g = a; break;
    case NRT_AGG_MAX: if (first || isnan(a) || (!isnan(*g) && a > *g)) *g = a; break;
    case NRT_AGG_MIN: if (first || isnan(a) || (!isnan(*g) && a < *g)) *g = a; break;
    case NRT_AGG_INTEGRAL: case NRT_AGG_MEAN:
      if (first) *g = 0;
      else *g += 0.5 * (x - o->xprev) * (a + o->first[k]);
      o->first[k] = a;   /* here: the previous value */
      break;
    case NRT_AGG_RATE:
      if (first) o->first[k] = a;
      *g = a;
      break;
    }
  }
  if (first) o->x0 = x;
  o->xprev = o->xlast = x;
  o->npoints++;
  if (op->nfit) {
    if (o->ntr > 0 && x == o->trx[o->ntr - 1]) o->ntr--;   /* a repeated point: keep the last */
    if (o->ntr == o->captr) {
      long nc = o->captr ? 2 * o->captr : 1024;
      double *nx = realloc(o->trx, (size_t)nc * sizeof *nx);
      if (nx) o->trx = nx;
      double *ny = nx ? realloc(o->try_, (size_t)nc * (size_t)op->nfit * sizeof *ny) : NULL;
      if (!ny) return nrt_fail(&in->err, NRT_ENOMEM, NAN, "out of memory keeping the fitted response");
      o->try_ = ny;
      o->captr = nc;
    }
    o->trx[o->ntr] = x;
    for (int j = 0; j < op->nfit; j++) o->try_[o->ntr * op->nfit + j] = in->v[op->fit_var[j]];
    o->ntr++;
  }
  if (o->final) return keep_point(o, x);
  return 0;
}

/* ---- the fit ---------------------------------------------------------------------------- */
/* The simulated column j at x: exact on an output point, else cubic
 * through the four output points around it (fewer near short runs). */
static double response_at(const Opt *o, int j, double x) {
  long n = o->ntr;
  int w = o->op->nfit;
  const double *X = o->trx;
  if (n == 1) return o->try_[j];
  long lo = 0, hi = n - 1;
  if (x <= X[0]) return o->try_[j];
  if (x >= X[n - 1]) return o->try_[(n - 1) * w + j];
  while (hi - lo > 1) {
    long mid = lo + (hi - lo) / 2;
    if (X[mid] <= x) lo = mid; else hi = mid;
  }
  double span = X[hi] - X[lo];
  if (x - X[lo] <= 1e-9 * span) return o->try_[lo * w + j];
  if (X[hi] - x <= 1e-9 * span) return o->try_[hi * w + j];
  long a = lo - 1, b = lo + 2;
  if (a < 0) { b -= a; a = 0; }
  if (b > n - 1) { a -= b - (n - 1); b = n - 1; }
  if (a < 0) a = 0;
  double y = 0;
  for (long i = a; i <= b; i++) {
    double l = 1;
    for (long k = a; k <= b; k++)
      if (k != i) l *= (x - X[k]) / (X[i] - X[k]);
    y += l * o->try_[i * w + j];
  }
  return y;
}

/* The trajectory in increasing x (a sweep may run downwards). */
static void order_trajectory(Opt *o) {
  if (o->ntr < 2 || o->trx[0] < o->trx[o->ntr - 1]) return;
  int w = o->op->nfit;
  for (long i = 0, k = o->ntr - 1; i < k; i++, k--) {
    double t = o->trx[i]; o->trx[i] = o->trx[k]; o->trx[k] = t;
    for (int j = 0; j < w; j++) {
      double *p = &o->try_[i * w + j], *q = &o->try_[k * w + j];
      double s = *p; *p = *q; *q = s;
    }
  }
}

static double fit_objective(const Opt *o) {
  double total = 0;
  for (int j = 0; j < o->op->nfit; j++) {
    double sum = 0;
    for (int k = 0; k < o->dn[j]; k++) {
      double r = (response_at(o, j, o->dt[j][k]) - o->dv[j][k]) / o->scale[j];
      sum += r * r;
    }
    total += sum / o->dn[j];
  }
  return total;
}

/* rms of the residual of column j, in its units */
static double fit_rms(const Opt *o, int j) {
  double sum = 0;
  for (int k = 0; k < o->dn[j]; k++) {
    double r = response_at(o, j, o->dt[j][k]) - o->dv[j][k];
    sum += r * r;
  }
  return sqrt(sum / o->dn[j]);
}

static int load_data(Opt *o) {
  const nrt_optim *op = o->op;
  const char *path = o->args->data ? o->args->data : op->fit_path;
  nrt_err *err = &o->in->err;
  o->tab = calloc((size_t)op->nfit, sizeof *o->tab);
  o->dt = calloc((size_t)op->nfit, sizeof *o->dt);
  o->dv = calloc((size_t)op->nfit, sizeof *o->dv);
  o->dn = calloc((size_t)op->nfit, sizeof *o->dn);
  o->scale = calloc((size_t)op->nfit, sizeof *o->scale);
  if (!o->tab || !o->dt || !o->dv || !o->dn || !o->scale) return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory");
  double lo, hi;
  const nrt_model *m = o->m;
  if (m->kind == NRT_TRANSIENT) { lo = o->base->t0; hi = o->base->t1; }
  else { lo = fmin(m->sweep_a, m->sweep_b); hi = fmax(m->sweep_a, m->sweep_b); }
  double slack = 1e-9 * (hi - lo);
  for (int j = 0; j < op->nfit; j++) {
    o->tab[j] = nrt_table_load(path, op->fit_names[j], err);
    if (!o->tab[j]) return err->status ? err->status : NRT_EIO;
    o->dn[j] = nrt_table_points(o->tab[j], &o->dt[j], &o->dv[j]);
    double s = 0;
    for (int k = 0; k < o->dn[j]; k++) {
      double x = o->dt[j][k];
      if (x < lo - slack || x > hi + slack)
        return nrt_fail(err, NRT_EARG, NAN, "%s: %s %.9g of the data is outside the simulated range [%.9g, %.9g]%s",
                        path, m->kind == NRT_TRANSIENT ? "time" : m->param_names[m->sweep_param], x, lo, hi,
                        m->kind == NRT_TRANSIENT ? "; set t1 (or --t1) to cover the data" : "");
      s = fmax(s, fabs(o->dv[j][k]));
    }
    o->scale[j] = s > 0 ? s : 1;
  }
  return 0;
}

/* ---- one evaluation -------------------------------------------------------------------------- */
static void progress(Opt *o) {
  if (!o->progress) return;
  double t = now();
  if (t - o->last_progress < 0.2) return;
  o->last_progress = t;
  fprintf(stderr, "\r%s: %ld evaluations, %ld simulations, best objective %.6g   ", o->m->task, o->evals, o->sims,
          o->best_f);
  o->drawn = 1;
}

static void trace_row(Opt *o, const double *x, const double *f, int fd, int st) {
  if (!o->trace || !o->tracing) return;
  int c = 0;
  o->trow[c++] = (double)o->sims;
  for (int i = 0; i < o->n; i++) o->trow[c++] = x[i];
  for (int k = 0; k < o->nf; k++) o->trow[c++] = f[k];
  o->trow[c++] = fd;
  o->trow[c++] = st ? 1 : 0;
  nrt_csv_row(o->trace, o->trow);
}

/* Runs the model at x into f[0..nf); 0, or the run's status (message in
 * in->err).  Config errors (the data) are hard whatever on_failure says. */
static int simulate(Opt *o, const double *x, double *f, int fd) {
  const nrt_optim *op = o->op;
  nrt_inst *in = o->in;
  for (int i = 0; i < o->n; i++) {   /* within the bounds, whatever the algorithm's rounding */
    in->p[op->vary_param[i]] = fmin(fmax(x[i], o->lo[i]), o->hi[i]);
    in->pset[op->vary_param[i]] = 1;
  }
  o->npoints = 0;
  o->ntr = 0;
  nrt_ivp_stats s = {0};
  int st = nrt_run_model(o->m, in, o->base, sample, o, &s);
  o->ivp.steps += s.steps; o->ivp.rejected += s.rejected; o->ivp.rhs_evals += s.rhs_evals;
  o->ivp.jacobians += s.jacobians; o->ivp.newton_iters += s.newton_iters; o->ivp.events += s.events;
  o->sims++;
  if (!st && o->npoints == 0) st = nrt_fail(&in->err, NRT_EUSER, NAN, "the run gave no output point");
  if (!st) {
    for (int k = 0; k < op->nagg; k++) {
      double g = o->agg[k];
      if (op->agg_kind[k] == NRT_AGG_MEAN) g = o->xlast != o->x0 ? g / (o->xlast - o->x0) : o->a[k];
      if (op->agg_kind[k] == NRT_AGG_RATE) g = o->xlast != o->x0 ? (g - o->first[k]) / (o->xlast - o->x0) : 0;
      in->v[op->agg_var[k]] = g;
    }
    op->finish(in, f);
    if (op->nfit) { order_trajectory(o); f[0] = fit_objective(o); }
    for (int k = 0; k < o->nf && !st; k++)
      if (!isfinite(f[k]))
        st = k == 0 ? nrt_fail(&in->err, NRT_ENAN, NAN, "the objective is not a number (%g)", f[0])
                    : nrt_fail(&in->err, NRT_ENAN, NAN, "constraint %d (%s) is not a number (%g)", k,
                               op->cons_text[k - 1], f[k]);
  }
  if (st) {
    o->failures++;
    for (int k = 0; k < o->nf; k++) f[k] = NAN;
  } else {
    if (fabs(f[0]) > o->worst) o->worst = fabs(f[0]);
    if (!fd && (o->sims == 1 || f[0] < o->best_f)) o->best_f = f[0];
  }
  trace_row(o, x, f, fd, st);
  progress(o);
  return st;
}

/* A failed run: stop (hard) or a penalty. */
static void failed(Opt *o, const double *x, double *f) {
  if (!o->op->penalize || o->hard) {
    if (!o->hard) {
      o->hard = 1;
      o->fail = o->in->err;
      memcpy(o->fail_x, x, (size_t)o->n * sizeof *x);
    }
    nlopt_force_stop(o->opt);
    for (int k = 0; k < o->nf; k++) f[k] = HUGE_VAL;
    return;
  }
  double pen = isnan(o->op->penalty) ? 1e3 * (1 + o->worst) : o->op->penalty;
  for (int k = 0; k < o->nf; k++) f[k] = pen;
}

static int same_x(const Opt *o, const double *x) {
  return o->cvalid && memcmp(x, o->cx, (size_t)o->n * sizeof *x) == 0;
}

static void gradient(Opt *o, const double *x) {
  double *xp = o->fail_x + o->n;   /* scratch after fail_x */
  double *fp = o->tf, *fm = o->tf + o->nf;
  for (int i = 0; i < o->n; i++) {
    memcpy(xp, x, (size_t)o->n * sizeof *x);
    double h = o->h[i];
    int up = x[i] + h <= o->hi[i], down = x[i] - h >= o->lo[i];
    int st = 0;
    double dx;
    if (up && down) {
      xp[i] = x[i] + h; st = simulate(o, xp, fp, 1);
      if (!st) { xp[i] = x[i] - h; st = simulate(o, xp, fm, 1); }
      dx = 2 * h;
    } else if (up) {
      xp[i] = x[i] + h; st = simulate(o, xp, fp, 1);
      memcpy(fm, o->cf, (size_t)o->nf * sizeof *fm);
      dx = h;
    } else {
      xp[i] = x[i] - h; st = simulate(o, xp, fm, 1);
      memcpy(fp, o->cf, (size_t)o->nf * sizeof *fp);
      dx = h;
    }
    if (st && (!o->op->penalize || o->hard)) { failed(o, xp, fp); return; }
    for (int k = 0; k < o->nf; k++) o->cgrad[k * o->n + i] = st ? 0 : (fp[k] - fm[k]) / dx;
  }
}

static void evaluate(Opt *o, const double *x, int need_grad) {
  if (!same_x(o, x)) {
    memcpy(o->cx, x, (size_t)o->n * sizeof *x);
    o->cvalid = 1;
    o->cgvalid = 0;
    if (simulate(o, x, o->cf, 0)) { failed(o, x, o->cf); o->cgvalid = 1; memset(o->cgrad, 0, (size_t)o->nf * (size_t)o->n * sizeof *o->cgrad); }
  }
  if (need_grad && !o->cgvalid) {
    gradient(o, x);
    o->cgvalid = 1;
  }
}

static double objective_cb(unsigned n, const double *x, double *grad, void *data) {
  Opt *o = data;
  o->evals++;
  evaluate(o, x, grad != NULL);
  if (grad) memcpy(grad, o->cgrad, n * sizeof *grad);
  return o->cf[0];
}

static void constraints_cb(Opt *o, const int *idx, unsigned mc, double *result, unsigned n, const double *x,
                           double *grad) {
  evaluate(o, x, grad != NULL);
  for (unsigned k = 0; k < mc; k++) {
    result[k] = o->cf[1 + idx[k]];
    if (grad) memcpy(grad + k * n, o->cgrad + (size_t)(1 + idx[k]) * n, n * sizeof *grad);
  }
}

static void ineq_cb(unsigned mc, double *result, unsigned n, const double *x, double *grad, void *data) {
  Opt *o = data;
  constraints_cb(o, o->ineq_idx, mc, result, n, x, grad);
}

static void eq_cb(unsigned mc, double *result, unsigned n, const double *x, double *grad, void *data) {
  Opt *o = data;
  constraints_cb(o, o->eq_idx, mc, result, n, x, grad);
}

/* ---- results ------------------------------------------------------------------------------------ */
static void print_point(const Opt *o, const double *x, FILE *f) {
  for (int i = 0; i < o->n; i++) fprintf(f, "%s%s = %.10g", i ? ", " : "", vary_name(o, i), x[i]);
}

static int write_result(const Opt *o, const double *x, double fopt) {
  int n = o->n;
  const char **names = calloc((size_t)n + 1, sizeof *names);
  double *row = calloc((size_t)n + 1, sizeof *row);
  if (!names || !row) { free(names); free(row); return NRT_ENOMEM; }
  for (int i = 0; i < n; i++) { names[i] = vary_name(o, i); row[i] = x[i]; }
  names[n] = "objective";
  row[n] = fopt;
  nrt_err err = {.t = NAN};
  nrt_csv *csv = nrt_csv_open(o->args->out_path, n + 1, names, &err);
  int st = csv ? nrt_csv_row(csv, row) : err.status;
  nrt_csv_close(csv);
  free(names);
  free(row);
  if (st) fprintf(stderr, "%s: error: %s\n", o->m->task, csv ? "cannot write the result" : err.msg);
  return st;
}

/* Linearised standard errors of a fit: J of the scaled residuals by
 * central differences at the optimum, cov = s^2 (J^T J)^-1 with s^2 the
 * residual variance.  0 when they could not be estimated. */
static int fit_errors(Opt *o, const double *x, double *se) {
  int n = o->n, nr = 0;
  for (int j = 0; j < o->op->nfit; j++) nr += o->dn[j];
  if (nr <= n) return 0;
  double *J = calloc((size_t)nr * (size_t)n, sizeof *J), *r0 = calloc((size_t)nr, sizeof *r0);
  double *rp = calloc((size_t)nr, sizeof *rp), *A = calloc((size_t)n * (size_t)n, sizeof *A);
  double *xp = calloc((size_t)n, sizeof *xp), *f = calloc((size_t)o->nf, sizeof *f);
  int *piv = calloc((size_t)n, sizeof *piv), ok = J && r0 && rp && A && xp && f && piv;
  o->tracing = 0;
  for (int pass = -1; ok && pass < 2 * n; pass++) {
    int i = pass < 0 ? -1 : pass / 2, sgn = pass < 0 ? 0 : pass % 2 ? -1 : 1;
    memcpy(xp, x, (size_t)n * sizeof *xp);
    double h = i >= 0 ? 0.1 * o->h[i] : 0;
    if (i >= 0 && (x[i] + h > o->hi[i] || x[i] - h < o->lo[i])) { ok = 0; break; }   /* at a bound */
    if (i >= 0) xp[i] += sgn * h;
    if (simulate(o, xp, f, 1)) { ok = 0; break; }
    double *r = pass < 0 ? r0 : rp;
    int c = 0;
    for (int j = 0; j < o->op->nfit; j++)
      for (int k = 0; k < o->dn[j]; k++)
        r[c++] = (response_at(o, j, o->dt[j][k]) - o->dv[j][k]) / (o->scale[j] * sqrt((double)o->dn[j]));
    if (i >= 0)
      for (int k = 0; k < nr; k++) J[(size_t)k * n + i] += sgn * r[k] / (2 * h);
  }
  if (ok) {
    double ss = 0;
    for (int k = 0; k < nr; k++) ss += r0[k] * r0[k];
    double s2 = ss / (nr - n);
    for (int a = 0; a < n; a++)
      for (int b = 0; b < n; b++) {
        double sum = 0;
        for (int k = 0; k < nr; k++) sum += J[(size_t)k * n + a] * J[(size_t)k * n + b];
        A[a * n + b] = sum;
      }
    if (nrt_lu_factor(n, A, piv)) ok = 0;
    for (int i = 0; ok && i < n; i++) {
      double *e = rp;   /* column i of the inverse */
      memset(e, 0, (size_t)n * sizeof *e);
      e[i] = 1;
      nrt_lu_solve(n, A, piv, e);
      se[i] = e[i] > 0 ? sqrt(s2 * e[i]) : NAN;
    }
  }
  free(J); free(r0); free(rp); free(A); free(xp); free(f); free(piv);
  return ok;
}

/* The plot of the optimum: a fit's columns against the data at the data's
 * times; otherwise the outputs over the run. */
static int write_plot(Opt *o) {
  const nrt_model *m = o->m;
  const nrt_optim *op = o->op;
  const char *path = o->args->plot_path;
  nrt_err err = {.t = NAN};
  int st = 0;
  if (op->nfit) {
    int ns = 2 * op->nfit, n = o->dn[0];
    const char **names = calloc((size_t)ns, sizeof *names);
    double **ys = calloc((size_t)ns, sizeof *ys);
    char **owned = calloc((size_t)ns, sizeof *owned);
    if (!names || !ys || !owned) st = NRT_ENOMEM;
    for (int j = 0; !st && j < op->nfit; j++) {
      ys[2 * j] = malloc((size_t)n * sizeof **ys);
      ys[2 * j + 1] = malloc((size_t)n * sizeof **ys);
      owned[2 * j] = malloc(strlen(op->fit_names[j]) + 12);
      owned[2 * j + 1] = malloc(strlen(op->fit_names[j]) + 12);
      if (!ys[2 * j] || !ys[2 * j + 1] || !owned[2 * j] || !owned[2 * j + 1]) { st = NRT_ENOMEM; break; }
      sprintf(owned[2 * j], "%s (model)", op->fit_names[j]);
      sprintf(owned[2 * j + 1], "%s (data)", op->fit_names[j]);
      names[2 * j] = owned[2 * j];
      names[2 * j + 1] = owned[2 * j + 1];
      for (int k = 0; k < n; k++) {
        double t = o->dt[0][k];
        ys[2 * j][k] = response_at(o, j, t);
        ys[2 * j + 1][k] = nrt_table_eval(o->tab[j], t);
      }
    }
    const char *xname = m->kind == NRT_TRANSIENT ? "t" : m->param_names[m->sweep_param];
    if (!st) st = nrt_plot_svg(path, m->task, xname, n, o->dt[0], ns, names, (const double *const *)ys, &err);
    for (int s = 0; ys && owned && s < ns; s++) { free(ys[s]); free(owned[s]); }
    free(names); free(ys); free(owned);
  } else if (o->nkeepcols && o->nkeep > 0) {
    int ns = o->nkeepcols - 1;
    const char **names = calloc((size_t)ns + 1, sizeof *names);
    if (!names) st = NRT_ENOMEM;
    for (int s = 0; !st && s < ns; s++) names[s] = m->out_names[m->nplot > 0 ? m->plot_out[s] : s];
    const char *xname = m->kind == NRT_TRANSIENT ? "t" : m->param_names[m->sweep_param];
    if (!st) st = nrt_plot_svg(path, m->task, xname, (int)o->nkeep, o->keep[0], ns, names,
                               (const double *const *)(o->keep + 1), &err);
    free(names);
  } else {
    fprintf(stderr, "%s: note: a single static point has nothing to plot; no plot written\n", m->task);
  }
  if (st) fprintf(stderr, "%s: error: %s\n", m->task, err.msg[0] ? err.msg : "cannot write the plot: out of memory");
  return st;
}

/* The run at the optimum: the response, the plot, the fit's statistics. */
static int final_run(Opt *o, const double *x) {
  const nrt_model *m = o->m;
  const nrt_optim_args *args = o->args;
  int with_x = m->kind == NRT_TRANSIENT || m->sweep_param >= 0;
  if (args->response) {
    int nc = m->nout + with_x;
    const char **names = calloc((size_t)nc + 1, sizeof *names);
    if (!names) return NRT_ENOMEM;
    int c = 0;
    if (with_x) names[c++] = m->kind == NRT_TRANSIENT ? "t" : m->param_names[m->sweep_param];
    for (int i = 0; i < m->nout; i++) names[c++] = m->out_names[i];
    nrt_err err = {.t = NAN};
    o->response = nrt_csv_open(args->response, nc, names, &err);
    free(names);
    if (!o->response) { fprintf(stderr, "%s: error: %s\n", m->task, err.msg); return NRT_EIO; }
  }
  if (args->plot_path && !o->op->nfit && with_x) {
    o->nkeepcols = 1 + (m->nplot > 0 ? m->nplot : m->nout);
    o->keep = calloc((size_t)o->nkeepcols, sizeof *o->keep);
    if (!o->keep) return NRT_ENOMEM;
  }
  o->final = 1;
  o->tracing = 0;
  double *f = calloc((size_t)o->nf, sizeof *f);
  int st = f ? simulate(o, x, f, 0) : NRT_ENOMEM;
  o->final = 0;
  nrt_csv_close(o->response);
  o->response = NULL;
  if (st) {
    fprintf(stderr, "%s: error: the run at the optimum failed: %s\n", m->task, o->in->err.msg);
    free(f);
    return st;
  }
  if (o->op->nfit) {
    for (int j = 0; j < o->op->nfit; j++)
      fprintf(stderr, "%s: fit %s: rms residual %.6g over %d points (data within +-%.6g)\n", m->task,
              o->op->fit_names[j], fit_rms(o, j), o->dn[j], o->scale[j]);
    double *se = calloc((size_t)o->n, sizeof *se);
    if (se && fit_errors(o, x, se)) {
      fprintf(stderr, "%s: standard errors (linearised):", m->task);
      for (int i = 0; i < o->n; i++) fprintf(stderr, "%s %s +- %.3g", i ? "," : "", vary_name(o, i), se[i]);
      fputc('\n', stderr);
    }
    free(se);
    /* the plot needs the optimum's trajectory again */
    if (args->plot_path) simulate(o, x, f, 1);
  }
  for (int k = 1; k < o->nf; k++) {
    int eq = o->op->cons_eq[k - 1];
    double c = f[k];
    const char *state = eq ? (fabs(c) <= 1e-6 * (1 + o->worst) ? "holds" : "VIOLATED")
                           : c > 1e-6 * (1 + fabs(f[0])) ? "VIOLATED" : c > -1e-6 * (1 + fabs(f[0])) ? "active" : "inactive";
    fprintf(stderr, "%s: subject to %s: %s (%s %.6g)\n", m->task, o->op->cons_text[k - 1], state,
            eq ? "difference" : "margin", eq ? c : -c);
  }
  free(f);
  if (args->plot_path) return write_plot(o);
  return 0;
}

static void print_stats(const Opt *o, const char *alg) {
  FILE *f = stderr;
  fprintf(f, "%s: statistics\n", o->m->task);
  fprintf(f, "  algorithm          %s (NLopt %s)\n", alg, nlopt_algorithm_name(nlopt_get_algorithm(o->opt)));
  fprintf(f, "  evaluations        %ld of the objective\n", o->evals);
  fprintf(f, "  simulations        %ld (%ld failed)\n", o->sims, o->failures);
  if (o->m->kind == NRT_TRANSIENT) {
    fprintf(f, "  steps              %ld (%ld rejected)\n", o->ivp.steps, o->ivp.rejected);
    fprintf(f, "  rhs evaluations    %ld\n", o->ivp.rhs_evals);
  }
  fprintf(f, "  Newton iterations  %ld (loops in the model)\n", o->in->newton.iterations);
}

static void free_opt(Opt *o) {
  if (o->opt) nlopt_destroy(o->opt);
  free(o->ineq_idx); free(o->eq_idx); free(o->lo); free(o->hi); free(o->h);
  free(o->a); free(o->agg); free(o->first);
  for (int j = 0; o->tab && j < o->op->nfit; j++) nrt_table_free(o->tab[j]);
  free(o->tab); free(o->dt); free(o->dv); free(o->dn); free(o->scale);
  free(o->trx); free(o->try_);
  free(o->cx); free(o->cf); free(o->cgrad); free(o->tf); free(o->trow); free(o->rrow); free(o->fail_x);
  for (int c = 0; o->keep && c < o->nkeepcols; c++) free(o->keep[c]);
  free(o->keep);
  nrt_csv_close(o->trace);
}

static void *zalloc(size_t n, size_t size, int *bad) {
  void *p = calloc(n ? n : 1, size);
  if (!p) *bad = 1;
  return p;
}

/* ---- the optimisation ----------------------------------------------------------------------------- */
int nrt_optimize(const nrt_model *m, nrt_inst *in, const nrt_ivp_opts *base, const nrt_optim_args *args) {
  const nrt_optim *op = m->optim;
  Opt O = {.m = m, .op = op, .in = in, .base = base, .args = args, .n = op->nvary, .nf = 1 + op->ncons};
  Opt *o = &O;
  const char *task = m->task;
  int n = o->n, bad = 0, status = 1;
  const char *alg = args->algorithm ? args->algorithm : op->algorithm;
  int ineq_ok = 0, eq_ok = 0, grad = 0;
  int a = nrt_optim_algorithm(alg, &ineq_ok, &eq_ok, &grad);
  if (a < 0) { fprintf(stderr, "%s: error: unknown algorithm '%s' (%s)\n", task, alg, nrt_optim_algorithms()); return 2; }
  for (int k = 0; k < op->ncons; k++) { if (op->cons_eq[k]) o->neq++; else o->nineq++; }
  if ((o->nineq && !ineq_ok) || (o->neq && !eq_ok)) {
    char list[200];
    capable_list(list, sizeof list, o->nineq > 0, o->neq > 0);
    fprintf(stderr, "%s: error: algorithm '%s' cannot handle %s constraints ('subject to'); use %s\n", task, alg,
            o->neq && !eq_ok ? "equality" : "inequality", list);
    return 2;
  }
  o->ineq_idx = zalloc((size_t)o->nineq, sizeof(int), &bad);
  o->eq_idx = zalloc((size_t)o->neq, sizeof(int), &bad);
  o->lo = zalloc((size_t)n, sizeof(double), &bad);
  o->hi = zalloc((size_t)n, sizeof(double), &bad);
  o->h = zalloc((size_t)n, sizeof(double), &bad);
  o->a = zalloc((size_t)op->nagg, sizeof(double), &bad);
  o->agg = zalloc((size_t)op->nagg, sizeof(double), &bad);
  o->first = zalloc((size_t)op->nagg, sizeof(double), &bad);
  o->cx = zalloc((size_t)n, sizeof(double), &bad);
  o->cf = zalloc((size_t)o->nf, sizeof(double), &bad);
  o->cgrad = zalloc((size_t)o->nf * (size_t)n, sizeof(double), &bad);
  o->tf = zalloc(2 * (size_t)o->nf, sizeof(double), &bad);
  o->fail_x = zalloc(2 * (size_t)n, sizeof(double), &bad);
  o->trow = zalloc((size_t)(n + o->nf + 3), sizeof(double), &bad);
  o->rrow = zalloc((size_t)m->nout + 1, sizeof(double), &bad);
  double *x = zalloc((size_t)n, sizeof(double), &bad);
  if (bad) { fprintf(stderr, "%s: error: out of memory\n", task); free(x); free_opt(o); return 1; }
  for (int k = 0, i = 0, e = 0; k < op->ncons; k++) {
    if (op->cons_eq[k]) o->eq_idx[e++] = k;
    else o->ineq_idx[i++] = k;
  }
  double fdstep = op->fdstep > 0 ? op->fdstep
                  : m->kind == NRT_TRANSIENT && base->method != NRT_RK4 ? 1e-4 : 1e-6;
  double *w = o->h;   /* x weights first, the steps after */
  for (int i = 0; i < n; i++) {
    int p = op->vary_param[i];
    o->lo[i] = op->vary_lo[i];
    o->hi[i] = op->vary_hi[i];
    x[i] = in->pset[p] ? in->p[p] : op->vary_start[i];
    if (x[i] < o->lo[i] || x[i] > o->hi[i]) {
      fprintf(stderr, "%s: error: -p %s=%.9g is outside the bounds [%.9g, %.9g] of the varied '%s'\n", task,
              vary_name(o, i), x[i], o->lo[i], o->hi[i], vary_name(o, i));
      free(x); free_opt(o); return 2;
    }
  }
  if (op->nfit) {
    int st = load_data(o);
    if (st) { fprintf(stderr, "%s: error: %s\n", task, in->err.msg); free(x); free_opt(o); return 1; }
  }
  if (args->trace) {
    int nc = 1 + n + o->nf + 2;
    const char **names = calloc((size_t)nc, sizeof *names);
    char **cn = calloc((size_t)o->nf, sizeof *cn);
    if (!names || !cn) { free(names); free(cn); free(x); free_opt(o); return 1; }
    int c = 0;
    names[c++] = "simulation";
    for (int i = 0; i < n; i++) names[c++] = vary_name(o, i);
    names[c++] = "objective";
    for (int k = 1; k < o->nf; k++) {
      cn[k] = malloc(16);
      if (cn[k]) snprintf(cn[k], 16, "c%d", k);
      names[c++] = cn[k] ? cn[k] : "c";
    }
    names[c++] = "gradient";
    names[c++] = "failed";
    o->trace = nrt_csv_open(args->trace, nc, names, &in->err);
    for (int k = 1; k < o->nf; k++) free(cn[k]);
    free(cn);
    free(names);
    if (!o->trace) { fprintf(stderr, "%s: error: %s\n", task, in->err.msg); free(x); free_opt(o); return 1; }
  }
  o->tracing = 1;
  o->progress = isatty(2);
  o->started = now();
  o->opt = nlopt_create((nlopt_algorithm)a, (unsigned)n);
  if (!o->opt) { fprintf(stderr, "%s: error: NLopt cannot create algorithm '%s' for %d variables\n", task, alg, n); free(x); free_opt(o); return 1; }
  nlopt_srand(1);   /* crs, isres: the same search every time */
  nlopt_set_lower_bounds(o->opt, o->lo);
  nlopt_set_upper_bounds(o->opt, o->hi);
  nlopt_set_min_objective(o->opt, objective_cb, o);
  if (o->nineq) nlopt_add_inequality_mconstraint(o->opt, (unsigned)o->nineq, ineq_cb, o, NULL);
  if (o->neq) nlopt_add_equality_mconstraint(o->opt, (unsigned)o->neq, eq_cb, o, NULL);
  if (op->xtol > 0) {
    for (int i = 0; i < n; i++) w[i] = 1 / fmax(fabs(o->lo[i]), fabs(o->hi[i]));
    nlopt_set_x_weights(o->opt, w);
    nlopt_set_xtol_rel(o->opt, op->xtol);
    for (int i = 0; i < n; i++) w[i] = op->xtol * 1e-3 * (o->hi[i] - o->lo[i]);
    nlopt_set_xtol_abs(o->opt, w);
  }
  if (op->ftol > 0) nlopt_set_ftol_rel(o->opt, op->ftol);
  long maxeval = args->maxeval > 0 ? args->maxeval : op->maxeval;
  if (maxeval > 0) nlopt_set_maxeval(o->opt, maxeval > 2000000000L ? 2000000000 : (int)maxeval);
  if (op->maxtime > 0) nlopt_set_maxtime(o->opt, op->maxtime);
  for (int i = 0; i < n; i++) o->h[i] = fdstep * (o->hi[i] - o->lo[i]);

  /* the start point must simulate */
  if (simulate(o, x, o->cf, 0)) {
    fprintf(stderr, "%s: error: the start point does not simulate (", task);
    print_point(o, x, stderr);
    fprintf(stderr, "): %s\n", in->err.msg);
    free(x); free_opt(o); return 1;
  }
  memcpy(o->cx, x, (size_t)n * sizeof *x);
  o->cvalid = 1;
  double fstart = o->cf[0], fopt = NAN;
  nlopt_result res = nlopt_optimize(o->opt, x, &fopt);
  if (o->drawn) fputc('\n', stderr);
  double secs = now() - o->started;
  if (o->hard) {
    fprintf(stderr, "%s: error: a simulation failed at ", task);
    print_point(o, o->fail_x, stderr);
    fprintf(stderr, ": %s (evaluation %ld; with on_failure = penalty it would count as a penalty)\n", o->fail.msg, o->evals);
  } else if (res < 0 && res != NLOPT_ROUNDOFF_LIMITED) {
    fprintf(stderr, "%s: error: %s: %s (NLopt %s%s%s)\n", task, alg, result_words(res), nlopt_result_to_string(res),
            nlopt_get_errmsg(o->opt) ? ": " : "", nlopt_get_errmsg(o->opt) ? nlopt_get_errmsg(o->opt) : "");
  } else {
    fprintf(stderr, "%s: %s: %s (NLopt %s) after %ld evaluations, %ld simulations%s, %.3g s\n", task, alg,
            result_words(res), nlopt_result_to_string(res), o->evals, o->sims,
            o->failures ? " (some failed: penalties)" : "", secs);
    fprintf(stderr, "%s: optimum ", task);
    print_point(o, x, stderr);
    fprintf(stderr, "; objective %.10g (start %.10g)\n", fopt, fstart);
    status = write_result(o, x, fopt) ? 1 : 0;
    if (!status) status = final_run(o, x) ? 1 : 0;
  }
  if (args->stats) print_stats(o, alg);
  free(x);
  free_opt(o);
  return status;
}
