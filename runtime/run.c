/* run.c — one run of a model instance: the solve of a static or steady
 * task, the sweep of one parameter, or the integration of a transient, with
 * every output row into the CSV and the kept columns of the plot, or into a
 * sample function (nrt_run_model: the optimiser's runs); failures worded as
 * "TASK: error: MESSAGE".  Below the simulator's command line (driver.c)
 * and the optimiser (optim.c), which both run the model through here. */
#include "run.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* ---- failures ------------------------------------------------------------------------- */
/* Whether a message already names a time: "t = 0.1", "t=0.1", "at t 0.1". */
static int mentions_time(const char *msg) {
  for (const char *s = msg; *s; s++) {
    if (*s != 't' || (s > msg && (isalnum((unsigned char)s[-1]) || s[-1] == '_' || s[-1] == '.'))) continue;
    const char *q = s + 1;
    while (*q == ' ') q++;
    if (*q == '=') return 1;
  }
  return 0;
}

/* "TASK: error: MESSAGE (at WHERE)"; where may be NULL.  A sampled run
 * (nrt_run_model) keeps the whole message in in.err instead. */
int nrt_report_failure(Run *r, int status, const char *where) {
  nrt_err *e = &r->in.err;
  const char *msg = e->msg[0] ? e->msg : nrt_status_name(status);
  char at[80] = "", line[sizeof e->msg + 400];
  if (!isnan(e->t) && !mentions_time(msg)) snprintf(at, sizeof at, " (at t = %.9g)", e->t);
  snprintf(line, sizeof line, "%s%s%s%.300s%s", msg, at, where ? " (at " : "", where ? where : "", where ? ")" : "");
  if (r->sample) {
    size_t n = strlen(line);
    if (n >= sizeof e->msg) n = sizeof e->msg - 1;
    memcpy(e->msg, line, n);
    e->msg[n] = '\0';
    e->t = NAN;
    if (!e->status) e->status = status;
    return EXIT_FAILED;
  }
  fprintf(stderr, "%s: error: %s\n", r->m->task, line);
  long rows = nrt_csv_rows(r->csv);
  const char *kept = nrt_csv_path(r->csv);
  if (rows > 0 && kept)
    fprintf(stderr, "%s: note: the %ld row%s computed before it %s kept in %s\n", r->m->task, rows,
            rows == 1 ? "" : "s", rows == 1 ? "is" : "are", kept);
  return EXIT_FAILED;
}

/* A callback that failed without a message still gets one. */
int nrt_callback_failed(nrt_inst *in, int status, const char *what) {
  if (!in->err.msg[0]) nrt_fail(&in->err, status, in->err.t, "%s failed: %s", what, nrt_status_name(status));
  if (!in->err.status) in->err.status = status;
  return status;
}

/* ---- output rows ---------------------------------------------------------------------------- */
/* Output k as plotted series s: a row holds it in its find's unit, the plot
 * may ask for another (find Q; plot Q [L/min]). */
static double plot_value(const nrt_model *m, int s, int k, double shown) {
  const nrt_unit *u = plot_unit(m, s, k), *o = m->out_units ? &m->out_units[k] : NULL;
  if (!u->text || u == o) return shown;
  return nrt_unit_show(u, o && o->text ? o->scale * shown + o->offset : shown);
}

static int keep_row(Run *r, const double *row) {
  Keep *k = &r->keep;
  if (!k->ncols) return 0;
  if (k->n == k->cap) {
    long cap = k->cap ? 2 * k->cap : 1024;
    for (int c = 0; c < k->ncols; c++) {
      double *col = realloc(k->cols[c], (size_t)cap * sizeof *col);
      if (!col) return nrt_fail(&r->in.err, NRT_ENOMEM, NAN, "out of memory keeping rows for the plot");
      k->cols[c] = col;
    }
    k->cap = cap;
  }
  k->cols[0][k->n] = row[0];
  for (int s = 0; s < r->nplot; s++) k->cols[1 + s][k->n] = plot_value(r->m, s, r->plot_out[s], row[1 + r->plot_out[s]]);
  k->n++;
  return 0;
}

/* row[0] is x (t or the swept value), row[1..] the outputs; a single static
 * point writes no x column. */
static int emit_row(Run *r, const double *row, int with_x, double t) {
  if (r->sample) return r->sample(r->sample_ctx, &r->in, with_x ? row[0] : NAN);
  for (int i = 0; i < r->m->nout; i++)   /* what the steps did not check (a state, a given) */
    if (!isfinite(row[1 + i]))
      return nrt_fail(&r->in.err, NRT_ENAN, t, "%s is not a number (%g)", r->m->out_names[i], row[1 + i]);
  int st = nrt_csv_row(r->csv, with_x ? row : row + 1);
  if (st == NRT_ESIGNAL) return nrt_fail(&r->in.err, st, t, "stopped by signal %d", nrt_stopped());
  if (st != NRT_OK) return nrt_fail(&r->in.err, NRT_EIO, t, "cannot write the results: the output is not writable");
  return keep_row(r, row);
}

static int open_csv(Run *r, const char *xname) {
  const nrt_model *m = r->m;
  if (r->sample) return 0;
  int n = m->nout + (xname ? 1 : 0);
  const char **names = alloc_array(n, sizeof *names);
  if (!names) return nrt_fail(&r->in.err, NRT_ENOMEM, NAN, "out of memory");
  int c = 0;
  if (xname) names[c++] = xname;
  for (int i = 0; i < m->nout; i++) names[c++] = m->out_names[i];
  r->csv = nrt_csv_open(r->o.out_path, n, names, &r->in.err);
  free(names);
  return r->csv ? 0 : r->in.err.status;
}

/* ---- static and steady tasks -------------------------------------------------------------------- */
static int solve_point(Run *r) {
  nrt_inst *in = &r->in;
  const nrt_model *m = r->m;
  int st = m->solve(in);
  if (st) return nrt_callback_failed(in, st, "solve");
  m->output(in, r->row + 1);
  r->points++;
  return 0;
}

static int run_static(Run *r) {
  int st = open_csv(r, NULL);
  if (!st) st = solve_point(r);
  if (!st) st = emit_row(r, r->row, 0, NAN);
  return st ? nrt_report_failure(r, st, NULL) : 0;
}

/* ---- sweeps: natural-parameter continuation ----------------------------------------------------
 * One row per value of the swept parameter.  Each point is solved from the
 * previous point's solution (v), which follows a characteristic curve far
 * more robustly than cold starts.  A point that fails from there is reached
 * in halves of the way from the last point solved, down to 2^-20 of it.
 * When the first point fails from the start values, the sweep starts at
 * its other end instead (where the start values may hold) and runs back,
 * the rows then written in the sweep's own order.  docs/simulation.md,
 * "Sweeps", says what each costs. */
typedef struct Sweep {
  Run *r;
  int k, n;
  double *good;              /* v at the last point solved */
  long tries;                /* solves the continuation added */
} Sweep;

enum { SWEEP_HALVINGS = 20 };   /* down to 1e-6 of the way; a point that cannot be reached costs about one solve per halving */

static double sweep_x(const nrt_model *m, int i) {
  int n = m->sweep_n;
  return n == 1 ? m->sweep_a : m->sweep_a + (m->sweep_b - m->sweep_a) * i / (n - 1);
}

/* Solves at x from the values in from; on success good holds them. */
static int solve_at(Sweep *s, double x, const double *from) {
  Run *r = s->r;
  nrt_inst *in = &r->in;
  const nrt_model *m = r->m;
  if (from != in->v) memcpy(in->v, from, sizeof *in->v * (size_t)m->nvars);
  in->p[s->k] = x;
  in->pset[s->k] = 1;
  in->err.msg[0] = '\0';   /* a failure must not inherit an earlier point's words */
  in->err.t = NAN;
  int st = m->derive ? m->derive(in) : 0;
  if (st) nrt_callback_failed(in, st, "derive");
  if (!st) st = solve_point(r);
  if (!st) memcpy(s->good, in->v, sizeof *in->v * (size_t)m->nvars);
  return st;
}

/* From the last point solved (x0, in good) to x: directly, else in two
 * halves, each of them again at most `depth` times. */
static int reach(Sweep *s, double x0, double x, int depth) {
  int st = solve_at(s, x, s->good);
  if (!st || depth == 0) return st;
  nrt_err first = s->r->in.err;
  double mid = x0 + (x - x0) / 2;
  s->tries++;
  int sub = reach(s, x0, mid, depth - 1);
  if (!sub) { s->tries++; sub = reach(s, mid, x, depth - 1); }
  if (sub) s->r->in.err = first;   /* the direct attempt's words say the most */
  return sub;
}

static int sweep_failed(Run *r, int st, double x, int i, long tries) {
  const nrt_model *m = r->m;
  char where[400];
  int len = snprintf(where, sizeof where, "%s = %.9g, point %d of %d", m->param_names[m->sweep_param], x, i + 1,
                     m->sweep_n);
  if (tries && len > 0 && (size_t)len < sizeof where)
    snprintf(where + len, sizeof where - (size_t)len, "; also approached in steps down to 1/%d of the way from "
             "the last point solved", 1 << SWEEP_HALVINGS);
  return nrt_report_failure(r, st, where);
}

static int sweep_row(Run *r, double x) {
  const nrt_model *m = r->m;
  int k = m->sweep_param;
  r->row[0] = m->param_units ? nrt_unit_show(&m->param_units[k], x) : x;   /* in the unit it was given in */
  return emit_row(r, r->row, 1, NAN);
}

/* The first point failed from the start values: from the last point back
 * to the first, the rows kept, then written in order.  0 when that worked;
 * the first point's failure stands otherwise. */
static int sweep_backwards(Sweep *s, const double *start) {
  Run *r = s->r;
  const nrt_model *m = r->m;
  int n = s->n, w = m->nout + 1;
  if (n < 2 || solve_at(s, sweep_x(m, n - 1), start)) return -1;
  double *rows = malloc(sizeof *rows * (size_t)n * (size_t)w);
  if (!rows) return -1;
  memcpy(rows + (size_t)(n - 1) * w, r->row, sizeof *rows * (size_t)w);
  for (int i = n - 2; i >= 0; i--) {
    if (reach(s, sweep_x(m, i + 1), sweep_x(m, i), SWEEP_HALVINGS)) { free(rows); return -1; }
    memcpy(rows + (size_t)i * w, r->row, sizeof *rows * (size_t)w);
  }
  int st = 0;
  for (int i = 0; i < n && !st; i++) {
    memcpy(r->row, rows + (size_t)i * w, sizeof *rows * (size_t)w);
    st = sweep_row(r, sweep_x(m, i));
  }
  free(rows);
  return st ? nrt_report_failure(r, st, NULL) : 0;
}

static int run_sweep(Run *r) {
  const nrt_model *m = r->m;
  nrt_inst *in = &r->in;
  int n = m->sweep_n;
  if (n < 1) {
    fprintf(stderr, "%s: error: sweep of %s has %d points\n", m->task, m->param_names[m->sweep_param], n);
    return EXIT_FAILED;
  }
  int st = open_csv(r, m->param_names[m->sweep_param]);
  if (st) return nrt_report_failure(r, st, NULL);
  Sweep s = {.r = r, .k = m->sweep_param, .n = n};
  s.good = malloc(sizeof *s.good * (size_t)(m->nvars + 1));
  double *start = malloc(sizeof *start * (size_t)(m->nvars + 1));
  if (!s.good || !start) { free(s.good); free(start); return nrt_report_failure(r, NRT_ENOMEM, NULL); }
  memcpy(start, in->v, sizeof *start * (size_t)m->nvars);
  st = solve_at(&s, sweep_x(m, 0), start);
  if (st) {
    nrt_err first = in->err;
    int back = sweep_backwards(&s, start);
    free(s.good); free(start);
    if (back >= 0) return back;
    in->err = first;
    return sweep_failed(r, st, sweep_x(m, 0), 0, 0);
  }
  free(start);
  st = sweep_row(r, sweep_x(m, 0));
  for (int i = 1; i < n && !st; i++) {
    double x = sweep_x(m, i);
    long before = s.tries;
    st = reach(&s, sweep_x(m, i - 1), x, SWEEP_HALVINGS);
    if (st) { st = sweep_failed(r, st, x, i, s.tries - before); break; }
    st = sweep_row(r, x);
    if (st) st = nrt_report_failure(r, st, NULL);
  }
  free(s.good);
  return st;
}

/* ---- transient tasks ----------------------------------------------------------------------------- */
/* The adapters: ctx is &run->in (first member of Run). */
static int rhs_adapter(void *ctx, double t, const double *y, double *ydot) {
  Run *r = ctx;
  r->in.t = t;
  int st = r->m->rhs(&r->in, t, y, ydot);
  if (st && isnan(r->in.err.t)) r->in.err.t = t;
  return st ? nrt_callback_failed(&r->in, st, "rhs") : 0;
}

/* The integrator's last rhs call may have been at another stage point: one
 * more at (t, y) makes v consistent with the row written. */
static int out_adapter(void *ctx, double t, const double *y) {
  Run *r = ctx;
  r->in.diagnose = 1;   /* at a row: every value checked, as for a static task */
  int st = rhs_adapter(ctx, t, y, r->scratch);
  /* a sample() instant due here is taken first: the row shows what it holds from now on */
  if (!st && r->m->sample_take && r->m->sample_take(&r->in, t) > 0) st = rhs_adapter(ctx, t, y, r->scratch);
  r->in.diagnose = 0;
  if (st) return st;
  r->row[0] = t;
  r->m->output(&r->in, r->row + 1);
  return emit_row(r, r->row, 1, t);
}

static int step_adapter(void *ctx, double t, const double *y) {
  Run *r = ctx;
  r->in.t = t;
  int st = r->m->step_done(&r->in, t, y);
  if (st && isnan(r->in.err.t)) r->in.err.t = t;
  return st ? nrt_callback_failed(&r->in, st, "step") : 0;
}

static int roots_adapter(void *ctx, double t, const double *y, double *g) {
  Run *r = ctx;
  r->in.t = t;
  int st = r->m->roots(&r->in, t, y, g);
  if (st && isnan(r->in.err.t)) r->in.err.t = t;
  return st ? nrt_callback_failed(&r->in, st, "event function") : 0;
}

/* RK4's hot path: the derivatives' test off, the new state tested instead */
static void check_rhs_adapter(void *ctx, int on) { ((Run *)ctx)->in.unchecked = !on; }

/* Rows written to a terminal: the progress bar on the same screen would
 * run into them (and an error after it into the bar's line). */
static int rows_on_terminal(const Options *o) {
  return (!o->out_path || strcmp(o->out_path, "-") == 0) && isatty(1);
}

/* A step-size collapse: the integrator could not get past err.t.  What
 * runs away (or jumps) there is the state whose derivative is fastest
 * against its own size, at the last point the integrator reached (y):
 * its name, value and rate and the relation giving the rate go into the
 * message, with what to look at. */
static void name_runaway(Run *r) {
  const nrt_model *m = r->m;
  nrt_err *e = &r->in.err;
  if (e->status != NRT_ESTEP || !strstr(e->msg, "step size collapsed") || m->nstates < 1 || isnan(e->t)) return;
  nrt_err keep = *e;
  r->in.diagnose = 1;
  int st = m->rhs(&r->in, e->t, r->y, r->scratch);
  r->in.diagnose = 0;
  *e = keep;
  if (st) return;
  double atol = r->o.atol > 0 ? r->o.atol : 1e-9;
  int k = 0;
  for (int i = 1; i < m->nstates; i++)
    if (fabs(r->scratch[i]) / (fabs(r->y[i]) + atol) > fabs(r->scratch[k]) / (fabs(r->y[k]) + atol)) k = i;
  char name[32];
  snprintf(name, sizeof name, "y[%d]", k);
  const char *x = m->state_names ? m->state_names[k] : name;
  size_t n = strlen(e->msg);
  snprintf(e->msg + n, sizeof e->msg - n,
           "; the fastest state there is %s = %.6g, changing at %.6g per second (from %s): it grows without "
           "bound or jumps at this time; look at that relation and what it reads%s", x, r->y[k], r->scratch[k],
           m->der_where ? m->der_where(k) : "its derivative",
           r->o.method == NRT_CVODE ? "" : ", or try method = cvode if the model is stiff");
}

/* RK4 with a fixed step: a dt beyond the stability limit of the model's
 * fastest mode at the start makes rows that grow without bound (a lag of
 * 1 ms at dt = 50 ms reached 1e64 in 0.6 s, still finite, exit 0).  The
 * mode is measured at t0 and such a dt refused, with the largest dt that
 * is stable and what else to do.  NUTC_RK4_STEP_CHECK=0 skips it. */
static int rk4_step_check(Run *r, const nrt_ivp_opts *opts) {
  const nrt_model *m = r->m;
  const char *off = getenv("NUTC_RK4_STEP_CHECK");
  if (opts->method != NRT_RK4 || m->nstates < 1 || (off && strcmp(off, "0") == 0)) return 0;
  double *work = alloc_array(5 * m->nstates, sizeof *work), rho;
  if (!work) return 0;
  int k, st = nrt_fastest_mode(rhs_adapter, &r->in, m->nstates, opts->t0, r->y, opts->atol, work, &rho, &k);
  free(work);
  r->in.err = (nrt_err){.t = NAN};   /* a trial point outside the domain: no verdict */
  if (st || !(rho * opts->dt > 3)) return 0;
  char name[32];
  snprintf(name, sizeof name, "y[%d]", k);
  return nrt_fail(&r->in.err, NRT_ESTEP, opts->t0,
                  "dt = %g is too long for RK4 on this model: its fastest mode at t = %g has |lambda| = %.3g 1/s "
                  "(time scale %.3g s; it moves %s most, whose rate is %s), and RK4 with a fixed step grows every mode "
                  "with dt*|lambda| above about 2.8 without bound; use dt <= %.2g, or method = dopri5 or cvode, which "
                  "choose their own steps (cvode for a stiff model)",
                  opts->dt, opts->t0, rho, 1 / rho, m->state_names ? m->state_names[k] : name,
                  m->der_where ? m->der_where(k) : "its derivative", 2.5 / rho);
}

static int run_transient(Run *r) {
  const nrt_model *m = r->m;
  const Options *o = &r->o;
  nrt_ivp_opts opts = {
    .method = o->method, .t0 = o->t0, .t1 = o->t1, .dt = o->dt, .rtol = o->rtol, .atol = o->atol,
    .tstops = m->tstops, .ntstops = m->ntstops,
    .nroots = m->roots ? m->nroots : 0, .roots = m->roots ? roots_adapter : NULL,
    .root_names = m->root_names,
    .on_step = m->step_done ? step_adapter : NULL,
    .progress = isatty(2) && !r->sample && !rows_on_terminal(o),
    .band = m->band, .band_ml = m->band_ml, .band_mu = m->band_mu,
    .jac = m->jac, .linsol = o->linsol, .check_rhs = check_rhs_adapter,
  };
  int st = open_csv(r, "t");
  if (!st && o->start != NRT_START_VALUES) {   /* every state at rest at t0 */
    char note[600];
    st = nrt_equilibrium(m, &r->in, o->t0, r->y, &r->in.newton, note, sizeof note, &r->in.err);
    if (!st && note[0] && !r->sample) fprintf(stderr, "%s: note: start = static: %s\n", m->task, note);
    r->in.t = o->t0;
  }
  if (!st) st = rk4_step_check(r, &opts);
  if (!st && o->method == NRT_TWOLEVEL)
    st = nrt_twolevel(m, &r->in, &opts, 1, out_adapter, r, r->y, &r->ivp, &r->tl, &r->in.err);
  else if (!st)
    st = nrt_integrate(&opts, rhs_adapter, out_adapter, &r->in, m->nstates, r->y, &r->ivp, &r->in.err);
  if (st) name_runaway(r);
  return st ? nrt_report_failure(r, st, NULL) : 0;
}

int nrt_run_task(Run *r) {
  const nrt_model *m = r->m;
  return m->kind == NRT_TRANSIENT ? run_transient(r) : m->sweep_param >= 0 ? run_sweep(r) : run_static(r);
}

/* ---- a run for the optimiser ------------------------------------------------------------------------ */
int nrt_run_model(const nrt_model *m, nrt_inst *in, const nrt_ivp_opts *base, nrt_samplefn sample,
                  void *ctx, nrt_ivp_stats *stats) {
  Run r = {.m = m, .in = *in, .sample = sample, .sample_ctx = ctx};
  r.o = (Options){.method = base->method, .t0 = base->t0, .t1 = base->t1, .dt = base->dt,
                  .rtol = base->rtol, .atol = base->atol, .linsol = base->linsol, .start = m->start_kind};
  r.in.err = (nrt_err){.t = NAN};
  r.in.t = r.o.t0;
  r.y = alloc_array(m->nstates, sizeof *r.y);
  r.scratch = alloc_array(m->nstates, sizeof *r.scratch);
  r.row = alloc_array(m->nout + 1, sizeof *r.row);
  int st = r.y && r.scratch && r.row ? 0 : nrt_fail(&r.in.err, NRT_ENOMEM, NAN, "out of memory");
  if (!st && m->derive && (st = m->derive(&r.in))) nrt_callback_failed(&r.in, st, "derive");
  if (!st && m->start && (st = m->start(&r.in, r.y))) nrt_callback_failed(&r.in, st, "start");
  if (st) nrt_report_failure(&r, st, NULL);
  else st = nrt_run_task(&r);
  if (st && !r.in.err.status) r.in.err.status = NRT_EUSER;
  *in = r.in;
  if (stats) *stats = r.ivp;
  free(r.y);
  free(r.scratch);
  free(r.row);
  return st ? in->err.status : 0;
}
