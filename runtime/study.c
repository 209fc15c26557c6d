/* study.c — the points of a study: a grid of sweeps or a Monte Carlo
 * sample (docs/studies.md).  Each point is an independent run of the model
 * in a worker's own instance; the rows are written in point order, one per
 * point, a failed one with its reason; a summary gives the mean, standard
 * deviation, extremes and quantiles of each output.  nrt_study_run does it
 * on a pool of threads; mpi.c uses the same pieces on MPI ranks.  The
 * runtime keeps no global state, so the workers share only the model's
 * constant tables. */
#include "study.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

int nrt_study_sets(const nrt_model *m, int i) {
  for (int j = 0; m->study && j < m->study->ndims; j++)
    if (m->study->dims[j].param == i) return 1;
  return 0;
}

static int is_mc(const Study *s) { return s->samples > 0; }

/* A linear task's study writes the poles of each point, not its outputs. */
static const char *const pole_cols[NRT_POLE_COLS] = {"re_max", "fn_re_max", "zeta_min", "fn_zeta_min", "unstable",
                                                     "at_origin"};
static const char *out_name(const Study *s, int i) { return s->poles ? pole_cols[i] : s->m->out_names[i]; }

/* ---- setting up ------------------------------------------------------------------- */
static int study_error(const Study *s, const char *msg) {
  fprintf(stderr, "%s: error: %s\n", s->m->task, msg);
  return EXIT_FAILED;
}

static int open_output(Study *s) {
  const nrt_model *m = s->m;
  const char *path = s->base->o.out_path;
  int e = nrt_wopen(&s->w, path);
  if (e) {
    char msg[600];
    snprintf(msg, sizeof msg, "cannot write '%.500s': %s", path ? path : "-", strerror(e));
    return study_error(s, msg);
  }
  s->writing = 1;
  FILE *f = s->w.f;
  if (is_mc(s)) fputs("point,", f);
  for (int j = 0; j < s->ndims; j++) fprintf(f, "%s,", m->param_names[s->S->dims[j].param]);
  for (int i = 0; i < s->nout; i++) fprintf(f, "%s,", out_name(s, i));
  fputs("error\n", f);
  return ferror(f) ? study_error(s, "cannot write the results") : 0;
}

int nrt_study_open(Study *s, const Run *r, int write, int workers) {
  const nrt_model *m = r->m;
  const nrt_study *S = m->study;
  *s = (Study){.m = m, .S = S, .base = r, .ndims = S->ndims, .nout = m->nout, .err = {.t = NAN}};
  s->poles = m->linear && m->linear->kind == NRT_AN_LINEAR;
  if (s->poles) s->nout = NRT_POLE_COLS;
  s->ncols = s->ndims + s->nout;
  s->samples = r->o.study.samples ? r->o.study.samples : S->samples;
  s->seed = r->o.study.seed_set ? (uint64_t)r->o.study.seed : S->seed;
  const Options *o = &r->o;
  s->ivp = (nrt_ivp_opts){.method = o->method, .t0 = o->t0, .t1 = o->t1, .dt = o->dt, .rtol = o->rtol,
                          .atol = o->atol, .linsol = o->linsol};
  int transient = m->kind == NRT_TRANSIENT;
  if (is_mc(s)) {
    s->npoints = s->samples;
    s->sum_from = 0;                    /* the random givens are summarised too */
  } else {
    s->npoints = 1;
    for (int j = 0; j < s->ndims; j++) s->npoints *= S->dims[j].n;
    s->lines = !transient;
    s->per_unit = S->dims[s->ndims - 1].n;
    s->sum_from = s->ndims;
  }
  /* Points that start from the start values, each on its own, travel in
   * units of up to 64: at least 64 units a worker, so that the last ones
   * even out the workers' ends, and no more, so that a cheap point does not
   * cost a message (the rows do not depend on it: each point is computed
   * alone) */
  if (!s->lines) {
    long k = s->npoints / (64L * (workers > 0 ? workers : 1));
    s->per_unit = k < 1 ? 1 : k > 64 ? 64 : k;
  }
  s->nunits = (s->npoints + s->per_unit - 1) / s->per_unit;
  s->nsum = s->ncols - s->sum_from;
  return write ? open_output(s) : 0;
}

/* ---- one worker's instance ------------------------------------------------------------ */
int nrt_worker_init(Worker *w, const Study *s) {
  const nrt_model *m = s->m;
  const nrt_inst *b = &s->base->in;
  *w = (Worker){.s = s};
  nrt_inst *in = &w->in;
  in->p = alloc_array(m->nparams + m->ncache, sizeof *in->p);
  in->pset = alloc_array(m->nparams, sizeof *in->pset);
  in->v = alloc_array(m->nvars, sizeof *in->v);
  in->pre = alloc_array(m->npre, sizeof *in->pre);
  w->y = alloc_array(m->nstates, sizeof *w->y);
  w->row = alloc_array(m->nout > NRT_POLE_COLS ? m->nout : NRT_POLE_COLS, sizeof *w->row);
  if (!in->p || !in->pset || !in->v || !in->pre || !w->y || !w->row) return NRT_ENOMEM;
  in->solver = b->solver;
  in->err.t = NAN;
  return 0;
}

void nrt_worker_free(Worker *w) {
  free(w->in.p);
  free(w->in.pset);
  free(w->in.v);
  free(w->in.pre);
  nrt_loops_free(&w->in);
  if (w->s->m->ntables && w->in.user) {   /* the tables start() loaded */
    nrt_table **tab = w->in.user;
    for (int i = 0; i < w->s->m->ntables; i++) nrt_table_free(tab[i]);
    free(tab);
  }
  free(w->y);
  free(w->row);
}

/* ---- one point ---------------------------------------------------------------------------- */
/* Point g's coordinates (from 0): a grid's indices, the first dimension
 * outermost; a Monte Carlo point k = g + 1 draws from the block (k, j). */
static void coordinates(const Study *s, long g, double *x) {
  const nrt_study *S = s->S;
  long rest = g;
  for (int j = s->ndims - 1; j >= 0; j--) {
    const nrt_study_dim *d = &S->dims[j];
    if (d->kind != NRT_DIM_SWEEP) {
      x[j] = nrt_random_draw(s->seed, (uint64_t)g + 1, (uint32_t)j, d->kind, d->a, d->b);
      continue;
    }
    long i = rest % d->n;
    rest /= d->n;
    x[j] = d->n == 1 ? d->a : d->a + (d->b - d->a) * (double)i / (double)(d->n - 1);
  }
}

static int outputs_finite(Worker *w) {
  for (int i = 0; i < w->s->nout; i++)
    if (!isfinite(w->row[i]))
      return nrt_fail(&w->in.err, NRT_ENAN, NAN, "%s is not a number (%g)", out_name(w->s, i), w->row[i]);
  return 0;
}

/* A point on its own starts from the instance a single run starts from:
 * every value 0 until start() puts the start values in (a loop's first
 * guess is the value it finds), no memory, no flags, no counts.  Only the
 * arrays, the tables loaded and the solver's settings stay: otherwise the
 * previous point's solution would be the next one's first guess, and a
 * point's row would depend on which points its worker computed before. */
static void fresh(Worker *w) {
  const nrt_model *m = w->s->m;
  nrt_inst *in = &w->in;
  memset(in->v, 0, sizeof *in->v * (size_t)(m->nvars > 0 ? m->nvars : 1));
  memset(in->pre, 0, sizeof *in->pre * (size_t)(m->npre > 0 ? m->npre : 1));
  memset(w->y, 0, sizeof *w->y * (size_t)(m->nstates > 0 ? m->nstates : 1));
  *in = (nrt_inst){.p = in->p, .pset = in->pset, .v = in->v, .pre = in->pre, .t = w->s->ivp.t0,
                   .solver = in->solver, .user = in->user, .loops = in->loops, .err = {.t = NAN}};
}

/* A static or steady point, from the start values (cold) or from the last
 * point's solution. */
static int static_point(Worker *w, int cold) {
  const nrt_model *m = w->s->m;
  nrt_inst *in = &w->in;
  int st = m->derive ? m->derive(in) : 0;
  if (st) return nrt_callback_failed(in, st, "derive");
  if (cold && m->start && (st = m->start(in, w->y))) return nrt_callback_failed(in, st, "start");
  in->t = w->s->ivp.t0;
  if ((st = m->solve(in))) return nrt_callback_failed(in, st, "solve");
  m->output(in, w->row);
  return outputs_finite(w);
}

/* A transient point's row: the outputs at the last output time, t1. */
static int keep_last(void *ctx, nrt_inst *in, double t) {
  Worker *w = ctx;
  w->s->m->output(in, w->row);
  w->have_row = 1;
  w->row_t = t;
  return 0;
}

static int transient_point(Worker *w) {
  w->have_row = 0;
  int st = nrt_run_model(w->s->m, &w->in, &w->s->ivp, keep_last, w, &w->ivp);
  if (!st && !w->have_row) st = nrt_fail(&w->in.err, NRT_EUSER, NAN, "the run wrote no row");
  return st ? st : outputs_finite(w);
}

/* A linear task's point: the operating point from the start values, the
 * linear model there, its poles in a row. */
static int linear_point(Worker *w) {
  const nrt_model *m = w->s->m;
  nrt_inst *in = &w->in;
  int st = m->derive ? m->derive(in) : 0;
  if (st) return nrt_callback_failed(in, st, "derive");
  nrt_lin L;
  nrt_err err = {.t = NAN};
  st = nrt_lin_form(m, in, &L, &err);
  if (!st) { st = nrt_lin_pole_row(&L, w->row, &err); nrt_lin_free(&L); }
  if (st) in->err = err;
  return st ? st : outputs_finite(w);
}

/* The failure's words, as a single run would print them after "error: ". */
static void failure_words(Worker *w, int st, char *out, size_t size) {
  nrt_err *e = &w->in.err;
  const char *msg = e->msg[0] ? e->msg : nrt_status_name(st);
  if (!isnan(e->t) && !strstr(msg, "t = ")) snprintf(out, size, "%s (at t = %.9g)", msg, e->t);
  else snprintf(out, size, "%s", msg);
}

static int push_msg(Unit *U, size_t *cap, const char *msg) {
  size_t n = strlen(msg) + 1;
  if (U->msgs_len + n > *cap) {
    size_t c = 2 * (U->msgs_len + n) + 64;
    char *m = realloc(U->msgs, c);
    if (!m) return NRT_ENOMEM;
    U->msgs = m;
    *cap = c;
  }
  memcpy(U->msgs + U->msgs_len, msg, n);
  U->msgs_len += n;
  return 0;
}

int nrt_study_compute(Worker *w, long u, Unit *U) {
  const Study *s = w->s;
  const nrt_model *m = s->m;
  const nrt_inst *b = &s->base->in;
  *U = (Unit){.unit = u, .first = u * s->per_unit};
  long n = s->npoints - U->first;
  U->npts = (int)(n < s->per_unit ? n : s->per_unit);
  U->vals = calloc((size_t)U->npts * (size_t)s->ncols, sizeof *U->vals);
  U->status = calloc((size_t)U->npts, sizeof *U->status);
  size_t cap = 0;
  if (!U->vals || !U->status) return NRT_ENOMEM;
  for (int i = 0; i < U->npts; i++) {
    double *x = U->vals + (size_t)i * (size_t)s->ncols;
    coordinates(s, U->first + i, x);
    memcpy(w->in.p, b->p, sizeof *b->p * (size_t)m->nparams);
    memcpy(w->in.pset, b->pset, sizeof *b->pset * (size_t)m->nparams);
    for (int j = 0; j < s->ndims; j++) {
      w->in.p[s->S->dims[j].param] = x[j];
      w->in.pset[s->S->dims[j].param] = 1;
    }
    w->in.err = (nrt_err){.t = NAN};   /* a failure must not inherit an earlier point's words */
    int cold = !s->lines || i == 0 || U->status[i - 1] != 0;
    if (cold) fresh(w);
    long fevals0 = w->in.newton.fevals;
    int st = s->poles ? linear_point(w) : m->kind == NRT_TRANSIENT ? transient_point(w) : static_point(w, cold);
    char words[sizeof w->in.err.msg + 64] = "";
    if (st) failure_words(w, st, words, sizeof words);
    else memcpy(x + s->ndims, w->row, sizeof *x * (size_t)s->nout);
    U->status[i] = st ? st : 0;
    U->fevals += w->in.newton.fevals - fevals0;
    if (push_msg(U, &cap, words)) return NRT_ENOMEM;
  }
  return 0;
}

void nrt_unit_free(Unit *U) {
  free(U->vals);
  free(U->status);
  free(U->msgs);
  *U = (Unit){0};
}

/* ---- rows, in point order ------------------------------------------------------------------ */
static void put_number(FILE *f, double x) {
  char num[NRT_FMT_MAX + 1];
  int n = nrt_fmt_g17(x, num);
  fwrite(num, 1, (size_t)n, f);
}

/* A CSV field: quoted, quotes doubled, line breaks as blanks. */
static void put_quoted(FILE *f, const char *s) {
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"') fputc('"', f);
    fputc(*s == '\n' || *s == '\r' ? ' ' : *s, f);
  }
  fputc('"', f);
}

/* Dimension j's value as written: in the unit its given was written in. */
static double shown(const Study *s, int j, double x) {
  const nrt_unit *u = s->m->param_units;
  return u ? nrt_unit_show(&u[s->S->dims[j].param], x) : x;
}

static int keep_values(Study *s, const double *x) {
  if (s->nkept == s->kept_cap) {
    long cap = s->kept_cap ? 2 * s->kept_cap : 1024;
    double *k = realloc(s->kept, (size_t)cap * (size_t)(s->nsum ? s->nsum : 1) * sizeof *k);
    if (!k) return NRT_ENOMEM;
    s->kept = k;
    s->kept_cap = cap;
  }
  double *k = s->kept + (size_t)s->nkept * (size_t)s->nsum;
  for (int c = 0; c < s->nsum; c++) {
    int j = s->sum_from + c;
    k[c] = j < s->ndims ? shown(s, j, x[j]) : x[j];
  }
  s->nkept++;
  return 0;
}

/* A sweep of one parameter in a linear task: the brackets where the
 * rightmost pole's real part changes sign between neighbouring points. */
static void note_crossing(Study *s, const double *x, int status) {
  if (!s->poles || s->ndims != 1 || is_mc(s)) return;
  if (status) { s->have_prev = 0; return; }
  double re = x[1];
  if (s->have_prev && (s->prev_re < 0) != (re < 0) && s->ncross < 4) {
    s->cross[s->ncross][0] = s->prev_x;
    s->cross[s->ncross][1] = x[0];
    s->ncross++;
  }
  s->prev_x = x[0], s->prev_re = re, s->have_prev = 1;
}

int nrt_study_write(Study *s, const Unit *U) {
  FILE *f = s->w.f;
  const char *msg = U->msgs;
  for (int i = 0; i < U->npts; i++) {
    const double *x = U->vals + (size_t)i * (size_t)s->ncols;
    if (is_mc(s)) fprintf(f, "%ld,", U->first + i + 1);
    for (int j = 0; j < s->ndims; j++) { put_number(f, shown(s, j, x[j])); fputc(',', f); }
    for (int k = 0; k < s->nout; k++) {
      if (!U->status[i]) put_number(f, x[s->ndims + k]);
      fputc(',', f);
    }
    if (U->status[i]) { put_quoted(f, msg); s->failed++; }
    else if (keep_values(s, x)) return nrt_fail(&s->err, NRT_ENOMEM, NAN, "out of memory keeping the study's values");
    note_crossing(s, x, U->status[i]);
    fputc('\n', f);
    msg += strlen(msg) + 1;
  }
  s->written++;
  s->fevals += U->fevals;
  if (ferror(f)) return nrt_fail(&s->err, NRT_EIO, NAN, "cannot write the results: the output is not writable");
  return 0;
}

/* ---- the summary ----------------------------------------------------------------------------- */
static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Quantile q of sorted x[0..n): linear between order statistics, at
 * h = (n - 1) q (Hyndman and Fan's definition 7, R's and NumPy's default). */
static double quantile(const double *x, long n, double q) {
  double h = (double)(n - 1) * q;
  long lo = (long)floor(h);
  if (lo >= n - 1) return x[n - 1];
  return x[lo] + (h - (double)lo) * (x[lo + 1] - x[lo]);
}

static void summary_header(const Study *s, FILE *f) {
  fputs("name,points,failed,mean,sd,min,max", f);
  for (int q = 0; q < s->S->nquantiles; q++) fprintf(f, ",q%g", s->S->quantiles[q]);
  fputc('\n', f);
}

static const char *column_name(const Study *s, int c) {
  int j = s->sum_from + c;
  return j < s->ndims ? s->m->param_names[s->S->dims[j].param] : out_name(s, j - s->ndims);
}

/* One row per summarised column: over the successful points, in point order. */
static int write_summary(const Study *s, FILE *f) {
  long n = s->nkept;
  double *col = malloc((size_t)(n ? n : 1) * sizeof *col);
  if (!col) return NRT_ENOMEM;
  summary_header(s, f);
  for (int c = 0; c < s->nsum; c++) {
    double sum = 0, dev = 0;
    for (long i = 0; i < n; i++) col[i] = s->kept[(size_t)i * (size_t)s->nsum + (size_t)c];
    for (long i = 0; i < n; i++) sum += col[i];
    double mean = n ? sum / (double)n : NAN;
    for (long i = 0; i < n; i++) dev += (col[i] - mean) * (col[i] - mean);
    qsort(col, (size_t)n, sizeof *col, cmp_double);
    fprintf(f, "%s,%ld,%ld", column_name(s, c), n, s->failed);
    double stats[4] = {mean, n > 1 ? sqrt(dev / (double)(n - 1)) : NAN, n ? col[0] : NAN, n ? col[n - 1] : NAN};
    for (int k = 0; k < 4; k++) {
      fputc(',', f);
      if (isfinite(stats[k])) put_number(f, stats[k]);
    }
    for (int q = 0; q < s->S->nquantiles; q++) {
      fputc(',', f);
      if (n) put_number(f, quantile(col, n, s->S->quantiles[q]));
    }
    fputc('\n', f);
  }
  free(col);
  return 0;
}

/* --summary F, else beside a CSV file X.csv as X-summary.csv; a Monte
 * Carlo study without either prints it on standard error. */
static int summarise(const Study *s) {
  const char *path = s->base->o.study.summary, *out = s->base->o.out_path;
  char *beside = NULL;
  if (!path && out && strcmp(out, "-") != 0 && strcmp(out, "/dev/null") != 0) {
    size_t n = strlen(out);
    if (n > 4 && strcmp(out + n - 4, ".csv") == 0) n -= 4;
    beside = malloc(n + 13);
    if (beside) { memcpy(beside, out, n); strcpy(beside + n, "-summary.csv"); }
    path = beside;
  }
  if (!path && !is_mc(s)) return 0;
  int st = 0;
  if (!path) {
    fprintf(stderr, "%s: summary of the %ld points (--summary FILE.csv writes it to a file):\n", s->m->task, s->npoints);
    st = write_summary(s, stderr);
  } else {
    nrt_wfile w;
    int e = nrt_wopen(&w, path);
    if (e) fprintf(stderr, "%s: error: cannot write '%s': %s\n", s->m->task, path, strerror(e));
    else {
      st = write_summary(s, w.f);
      if (st || ferror(w.f) || nrt_wclose(&w, 1)) {
        fprintf(stderr, "%s: error: cannot write the summary '%s'\n", s->m->task, path);
        st = st ? st : NRT_EIO;
      }
    }
    if (e) st = NRT_EIO;
  }
  free(beside);
  return st;
}

/* re_max of the linear model at parameter value x (the sweep's). */
static int re_max_at(Worker *w, double x, double *row) {
  const Study *s = w->s;
  const nrt_inst *b = &s->base->in;
  memcpy(w->in.p, b->p, sizeof *b->p * (size_t)s->m->nparams);
  w->in.p[s->S->dims[0].param] = x;
  fresh(w);
  int st = linear_point(w);
  if (!st) memcpy(row, w->row, sizeof *row * NRT_POLE_COLS);
  return st;
}

/* Where the rightmost pole crosses the imaginary axis, between the two
 * points that bracket it: regula falsi with the Illinois rule (a
 * bisection when the bracket does not halve in three steps), to 1e-10
 * of the parameter's magnitude; the crossing's frequency is the pole's. */
static void refine_crossings(Study *s) {
  if (!s->ncross) return;
  Worker w;
  if (nrt_worker_init(&w, s)) { nrt_worker_free(&w); return; }
  const char *name = s->m->param_names[s->S->dims[0].param];
  for (int c = 0; c < s->ncross; c++) {
    double a = s->cross[c][0], b = s->cross[c][1], ra[NRT_POLE_COLS], rb[NRT_POLE_COLS], rx[NRT_POLE_COLS];
    if (re_max_at(&w, a, ra) || re_max_at(&w, b, rb) || (ra[0] < 0) == (rb[0] < 0)) continue;
    double fa = ra[0], fb = rb[0], x = b, width = fabs(b - a);
    int side = 0, it, st = 0, since = 0;
    memcpy(rx, rb, sizeof rx);
    for (it = 0; it < 60 && fabs(b - a) > 1e-10 * fmax(fabs(a), fabs(b)) && fb != 0; it++) {
      x = since >= 3 ? (a + b) / 2 : (a * fb - b * fa) / (fb - fa);
      if (!(x > fmin(a, b) && x < fmax(a, b))) x = (a + b) / 2;
      if ((st = re_max_at(&w, x, rx))) break;
      double fx = rx[0];
      if ((fx < 0) == (fb < 0)) { b = x; fb = fx; if (side == -1) fa /= 2; side = -1; }
      else { a = x; fa = fx; if (side == 1) fb /= 2; side = 1; }
      if (fabs(b - a) <= width / 2) { width = fabs(b - a); since = 0; } else since++;
    }
    const nrt_unit *u = s->m->param_units ? &s->m->param_units[s->S->dims[0].param] : NULL;
    double shown_x = u ? nrt_unit_show(u, x) : x, from = u ? nrt_unit_show(u, s->cross[c][0]) : s->cross[c][0];
    double to = u ? nrt_unit_show(u, s->cross[c][1]) : s->cross[c][1];
    if (st)
      fprintf(stderr, "%s: note: the rightmost pole crosses the imaginary axis between %s = %.9g and %.9g "
              "(a point between them failed: %s)\n", s->m->task, name, from, to, w.in.err.msg);
    else
      fprintf(stderr, "%s: note: the rightmost pole crosses into the %s half-plane at %s = %.10g (on the way from "
              "the point %.9g to %.9g; %d linear models), at %.6g Hz\n", s->m->task, ra[0] < 0 ? "right" : "left",
              name, shown_x, from, to, it + 2, rx[1]);
  }
  nrt_worker_free(&w);
}

int nrt_study_close(Study *s, int stats, double seconds, int workers, const char *how) {
  const char *task = s->m->task;
  if (!s->err.status && !nrt_stopped()) refine_crossings(s);
  int bad = s->err.status;
  if (bad) fprintf(stderr, "%s: error: %s\n", task, s->err.msg);
  if (s->writing && nrt_wclose(&s->w, 1) && !bad) {
    fprintf(stderr, "%s: error: cannot write the results\n", task);
    bad = NRT_EIO;
  }
  long done = s->nkept + s->failed;
  if (!bad && !nrt_stopped() && summarise(s)) bad = NRT_EIO;
  if (s->failed)
    fprintf(stderr, "%s: note: %ld of the %ld points failed; the column 'error' of their rows says why\n",
            task, s->failed, done);
  if (stats) {
    fprintf(stderr, "%s: statistics\n  study              %s, %ld points in %ld units, %ld failed\n", task,
            is_mc(s) ? "Monte Carlo" : "grid", done, s->written, s->failed);
    if (s->m->kind != NRT_TRANSIENT)
      fprintf(stderr, "  loop residuals     %ld evaluations, %.1f per point\n", s->fevals,
              done ? (double)s->fevals / (double)done : 0.0);
    fprintf(stderr, "  workers            %d %s\n  wall time          %.3g s\n  points per second  %.4g\n",
            workers, how, seconds, seconds > 0 ? (double)done / seconds : 0.0);
  }
  free(s->kept);
  if (bad) return EXIT_FAILED;
  return done > 0 && s->failed == done ? EXIT_FAILED : 0;
}

/* ---- units as bytes (MPI) ---------------------------------------------------------------------- */
size_t nrt_unit_pack(const Study *s, const Unit *U, char **bytes) {
  size_t nv = (size_t)U->npts * (size_t)s->ncols;
  size_t n = 3 * sizeof(long) + sizeof(int) + nv * sizeof(double) + (size_t)U->npts * sizeof(int) + U->msgs_len;
  char *b = malloc(n), *p = b;
  if (!b) return 0;
  memcpy(p, &U->unit, sizeof(long)); p += sizeof(long);
  memcpy(p, &U->first, sizeof(long)); p += sizeof(long);
  memcpy(p, &U->fevals, sizeof(long)); p += sizeof(long);
  memcpy(p, &U->npts, sizeof(int)); p += sizeof(int);
  memcpy(p, U->vals, nv * sizeof(double)); p += nv * sizeof(double);
  memcpy(p, U->status, (size_t)U->npts * sizeof(int)); p += (size_t)U->npts * sizeof(int);
  memcpy(p, U->msgs, U->msgs_len);
  *bytes = b;
  return n;
}

int nrt_unit_unpack(const Study *s, const char *b, size_t n, Unit *U) {
  *U = (Unit){0};
  size_t head = 3 * sizeof(long) + sizeof(int);
  if (n < head) return NRT_EARG;
  memcpy(&U->unit, b, sizeof(long));
  memcpy(&U->first, b + sizeof(long), sizeof(long));
  memcpy(&U->fevals, b + 2 * sizeof(long), sizeof(long));
  memcpy(&U->npts, b + 3 * sizeof(long), sizeof(int));
  if (U->npts < 0 || U->npts > s->per_unit) return NRT_EARG;
  size_t nv = (size_t)U->npts * (size_t)s->ncols, fixed = head + nv * sizeof(double) + (size_t)U->npts * sizeof(int);
  if (n < fixed) return NRT_EARG;
  U->vals = malloc(nv ? nv * sizeof(double) : 1);
  U->status = malloc(U->npts ? (size_t)U->npts * sizeof(int) : 1);
  U->msgs_len = n - fixed;
  U->msgs = malloc(U->msgs_len ? U->msgs_len : 1);
  if (!U->vals || !U->status || !U->msgs) { nrt_unit_free(U); return NRT_ENOMEM; }
  memcpy(U->vals, b + head, nv * sizeof(double));
  memcpy(U->status, b + head + nv * sizeof(double), (size_t)U->npts * sizeof(int));
  memcpy(U->msgs, b + fixed, U->msgs_len);
  return 0;
}

/* ---- on threads -------------------------------------------------------------------------------- */
typedef struct Pool {
  Study *s;
  pthread_mutex_t mu;
  pthread_cond_t ready;
  long next;                 /* the next unit to hand out */
  Unit **done;               /* per unit, once computed */
  int running;               /* workers still working */
} Pool;

static void *work(void *arg) {
  Pool *P = arg;
  Worker w;
  int st = nrt_worker_init(&w, P->s);
  for (;;) {
    pthread_mutex_lock(&P->mu);
    long u = st || nrt_stopped() ? P->s->nunits : P->next++;
    pthread_mutex_unlock(&P->mu);
    if (u >= P->s->nunits) break;
    Unit *U = malloc(sizeof *U);
    if (!U || nrt_study_compute(&w, u, U)) {   /* out of memory: the writer stops at this unit */
      if (U) nrt_unit_free(U);
      free(U);
      break;
    }
    pthread_mutex_lock(&P->mu);
    P->done[u] = U;
    pthread_cond_broadcast(&P->ready);
    pthread_mutex_unlock(&P->mu);
  }
  nrt_worker_free(&w);
  pthread_mutex_lock(&P->mu);
  P->running--;
  pthread_cond_broadcast(&P->ready);
  pthread_mutex_unlock(&P->mu);
  return NULL;
}

static int default_jobs(void) {
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? (int)(n < 1024 ? n : 1024) : 1;
}

static double seconds_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* One thread: the units in order, written as they come. */
static void run_serial(Study *s) {
  Worker w;
  if (nrt_worker_init(&w, s)) { nrt_fail(&s->err, NRT_ENOMEM, NAN, "out of memory"); nrt_worker_free(&w); return; }
  for (long u = 0; u < s->nunits && !s->err.status && !nrt_stopped(); u++) {
    Unit U;
    if (nrt_study_compute(&w, u, &U)) nrt_fail(&s->err, NRT_ENOMEM, NAN, "out of memory");
    else nrt_study_write(s, &U);
    nrt_unit_free(&U);
  }
  nrt_worker_free(&w);
}

static void run_threads(Study *s, int jobs) {
  Pool P = {.s = s, .running = jobs};
  P.done = calloc((size_t)s->nunits, sizeof *P.done);
  pthread_t *th = calloc((size_t)jobs, sizeof *th);
  if (!P.done || !th) { nrt_fail(&s->err, NRT_ENOMEM, NAN, "out of memory"); free(P.done); free(th); return; }
  pthread_mutex_init(&P.mu, NULL);
  pthread_cond_init(&P.ready, NULL);
  int started = 0;
  for (; started < jobs; started++)
    if (pthread_create(&th[started], NULL, work, &P)) break;
  pthread_mutex_lock(&P.mu);
  P.running -= jobs - started;
  pthread_mutex_unlock(&P.mu);
  if (!started) nrt_fail(&s->err, NRT_ENOMEM, NAN, "cannot start a thread");
  for (long u = 0; u < s->nunits && started; u++) {
    pthread_mutex_lock(&P.mu);
    while (!P.done[u] && P.running > 0) pthread_cond_wait(&P.ready, &P.mu);
    Unit *U = P.done[u];
    P.done[u] = NULL;
    pthread_mutex_unlock(&P.mu);
    if (!U) {   /* the workers stopped before it: a signal, or out of memory */
      if (!nrt_stopped()) nrt_fail(&s->err, NRT_ENOMEM, NAN, "out of memory computing the study's points");
      break;
    }
    if (!s->err.status) nrt_study_write(s, U);
    nrt_unit_free(U);
    free(U);
  }
  for (int i = 0; i < started; i++) pthread_join(th[i], NULL);
  for (long u = 0; u < s->nunits; u++)
    if (P.done[u]) { nrt_unit_free(P.done[u]); free(P.done[u]); }
  pthread_mutex_destroy(&P.mu);
  pthread_cond_destroy(&P.ready);
  free(P.done);
  free(th);
}

int nrt_study_run(const Run *r, double started) {
  Study s;
  int jobs = r->o.study.jobs > 0 ? r->o.study.jobs : default_jobs();
  int st = nrt_study_open(&s, r, 1, jobs);
  if (st) return st;
  if (jobs > s.nunits) jobs = s.nunits > 0 ? (int)s.nunits : 1;
  if (jobs == 1) run_serial(&s);
  else run_threads(&s, jobs);
  double t = seconds_now();
  return nrt_study_close(&s, r->o.stats, t - started, jobs, jobs == 1 ? "thread" : "threads");
}
