/* freq.c — frequency response at the operating point, two ways.
 *
 * linear: H(jw) = C (jwI - A)^-1 B + D from the linear model (linear.c),
 *   one complex LU per frequency: of the Hessenberg form H = Q^T A Q, formed
 *   once, from NRT_LIN_HESS states (LAPACK zgbtf2 with one subdiagonal, O(n^2)
 *   a frequency), of the band of a band model of more than NRT_LIN_DENSE
 *   states, whose A is kept by its band, or of A itself (zgesv).
 * sine: the nonlinear model itself, driven by u = u0 + a sin(wt) on one
 *   input at a time (the others at their values), and, when the input's
 *   time derivatives enter (a given coordinate), by d^r u/dt^r = a w^r
 *   sin(wt + r pi/2) through their parameters (nrt_linear.der_param).  It starts where the
 *   linear model's periodic solution starts, x0 + a Im((jwI - A)^-1 B), and
 *   runs period by period (CVODE) until the periodic steady state is
 *   reached: the first harmonic and the state at the period's end both
 *   repeat the previous period's (to 1e-5 of the harmonic, 1e-4 of each
 *   state's amplitude).  The first harmonic of each output is the
 *   Fourier integral over the last whole period, integrated with the states
 *   (two quadratures per output).  H = Y/U is then a describing function:
 *   at small amplitude the linear model's, at large the saturated one's.
 *
 * The CSV: f, then per output y and input u mag(y/u) (the ratio |Y/U| in
 * the model's units) and phase(y/u) (degrees, unwrapped from the lowest f). */
#include "nutrt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* jwI - A: dense and row-major for zgesv; or, by its band or as the
 * Hessenberg H (one subdiagonal, n - 1 above), in LAPACK's band layout
 * (nrt_zsolve_band), column by column. */
static double *shifted(const nrt_lin *L, double w, int *kl, int *ku) {
  size_t n = (size_t)L->n;
  if (L->A && !L->Hh) {
    double *M = malloc(sizeof *M * 2 * (n * n + 1));
    if (!M) return NULL;
    for (size_t i = 0; i < n; i++)
      for (size_t j = 0; j < n; j++) {
        M[2 * (i * n + j)] = -L->A[i * n + j];
        M[2 * (i * n + j) + 1] = i == j ? w : 0;
      }
    return M;
  }
  *kl = L->Hh ? 1 : L->kl;
  *ku = L->Hh ? (int)n - 1 : L->ku;
  size_t ld = (size_t)(2 * *kl + *ku + 1), off = (size_t)(*kl + *ku), bw = (size_t)(L->kl + L->ku + 1);
  double *M = malloc(sizeof *M * 2 * (ld * n + 1));
  if (!M) return NULL;
  for (size_t j = 0; j < n; j++) {
    size_t lo = j > (size_t)*ku ? j - (size_t)*ku : 0, hi = j + (size_t)*kl < n ? j + (size_t)*kl : n - 1;
    for (size_t i = lo; i <= hi; i++) {
      double a = L->Hh ? L->Hh[j * n + i] : L->Ab[i * bw + (j - i + (size_t)L->kl)];
      double *e = M + 2 * (j * ld + off + i - j);
      e[0] = -a;
      e[1] = i == j ? w : 0;
    }
  }
  return M;
}

/* (jw)^r = w^r j^r: its real and imaginary parts */
static void jw_power(double w, int r, double *re, double *im) {
  double m = pow(w, r);
  static const double cr[4] = {1, 0, -1, 0}, ci[4] = {0, 1, 0, -1};
  *re = m * cr[r % 4];
  *im = m * ci[r % 4];
}

/* The inputs' time derivatives: R += sum_r (jw)^r B_r (in the Hessenberg
 * coordinates when those are used). */
static void derivative_terms(const nrt_lin *L, double w, double *R) {
  int n = L->n, nu = L->nu, nd = (L->nord - 1) * nu;
  const double *Bd = L->Hh ? L->Bdh : L->Bd;
  for (int r = 1; r < L->nord; r++) {
    double sr, si;
    jw_power(w, r, &sr, &si);
    for (int i = 0; i < n; i++)
      for (int k = 0; k < nu; k++) {
        double b = Bd[(size_t)i * nd + (r - 1) * nu + k];
        R[2 * ((size_t)i * nu + k)] += sr * b;
        R[2 * ((size_t)i * nu + k) + 1] += si * b;
      }
  }
}

/* ... and D's: H_ik += sum_r (jw)^r D_r,ik */
static void derivative_feedthrough(const nrt_lin *L, double w, int i, int k, double *re, double *im) {
  int nd = (L->nord - 1) * L->nu;
  for (int r = 1; r < L->nord; r++) {
    double sr, si, d = L->Dd[(size_t)i * nd + (r - 1) * L->nu + k];
    jw_power(w, r, &sr, &si);
    *re += sr * d;
    *im += si * d;
  }
}

int nrt_lin_response(const nrt_lin *L, double f, double *H, double *X, nrt_err *err) {
  int n = L->n, nu = L->nu, ny = L->ny;
  double w = 2 * M_PI * f;
  int kl = 0, ku = 0;
  double *M = shifted(L, w, &kl, &ku);
  double *R = malloc(sizeof *R * 2 * ((size_t)n * nu + 1));
  if (!M || !R) { free(M); free(R); return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (%d states)", n); }
  const double *B = L->Hh ? L->Bh : L->B, *C = L->Hh ? L->Ch : L->C;
  for (size_t i = 0; i < (size_t)n * nu; i++) { R[2 * i] = B[i]; R[2 * i + 1] = 0; }
  if (L->nord > 1) derivative_terms(L, w, R);
  int st = L->A && !L->Hh ? nrt_zsolve(n, nu, M, R, NULL, err) : nrt_zsolve_band(n, kl, ku, nu, M, R, err);
  for (int i = 0; i < ny && !st; i++)
    for (int k = 0; k < nu; k++) {
      double re = L->D[(size_t)i * nu + k], im = 0;
      if (L->nord > 1) derivative_feedthrough(L, w, i, k, &re, &im);
      for (int j = 0; j < n; j++) {
        re += C[(size_t)i * n + j] * R[2 * ((size_t)j * nu + k)];
        im += C[(size_t)i * n + j] * R[2 * ((size_t)j * nu + k) + 1];
      }
      H[2 * (i * nu + k)] = re;
      H[2 * (i * nu + k) + 1] = im;
    }
  if (!st && X && !L->Hh) memcpy(X, R, sizeof *X * 2 * (size_t)n * nu);
  if (!st && X && L->Hh) {   /* back from the Hessenberg coordinates: X = Q R */
    memset(X, 0, sizeof *X * 2 * (size_t)n * nu);
    for (size_t i = 0; i < (size_t)n; i++)
      for (size_t j = 0; j < (size_t)n; j++)
        for (size_t k = 0; k < (size_t)nu; k++) {
          X[2 * (i * nu + k)] += L->Qh[i * n + j] * R[2 * (j * nu + k)];
          X[2 * (i * nu + k) + 1] += L->Qh[i * n + j] * R[2 * (j * nu + k) + 1];
        }
  }
  free(M); free(R);
  if (st == NRT_ESINGULAR) nrt_fail(err, st, NAN, "jwI - A is singular at f = %g Hz (a pole on the imaginary axis)", f);
  return st;
}

/* ---- the sine method ------------------------------------------------------------------- */
typedef struct Sine {
  const nrt_model *m;
  nrt_inst *in;
  const nrt_lin *L;
  int input;                   /* the driven input */
  double a, w;                 /* amplitude, angular frequency */
  double *y, *ydot, *out, *u;  /* the model's states, derivatives, outputs, inputs */
  double *sx, *sq;             /* scales of the states' deviations and of the quadratures */
  double *qprev, *zprev, *Hprev, *H;
  int nz;                      /* n + 2 ny */
  long periods, rhs_evals;
  int done;
  double change;               /* the last period's relative change of the harmonic */
} Sine;

/* The driven input's time derivatives, where they enter the model (the
 * plan reads them from parameters of their own, lindiff.c): d^r/dt^r of
 * a sin(wt) is a w^r sin(wt + r pi/2); on = 0 puts them back to 0, the
 * operating point's. */
static void drive_derivatives(Sine *s, double sn, double cs, int on) {
  const nrt_linear *lin = s->m->linear;
  int nu = s->L->nu;
  static const double fs[4] = {1, 0, -1, 0}, fc[4] = {0, 1, 0, -1};   /* sin^(r) = fs[r % 4] sin + fc[r % 4] cos */
  double wr = 1;
  for (int r = 1; r < s->L->nord; r++) {
    int p = lin->der_param[(r - 1) * nu + s->input];
    wr *= s->w;
    if (p >= 0) s->in->p[p] = on ? s->a * wr * (fs[r % 4] * sn + fc[r % 4] * cs) : 0;
  }
}

static int sine_rhs(void *ctx, double t, const double *z, double *zdot) {
  Sine *s = ctx;
  const nrt_lin *L = s->L;
  const nrt_linear *lin = s->m->linear;
  int n = L->n;
  for (int i = 0; i < n; i++) s->y[L->state[i]] = L->x0[L->state[i]] + s->sx[i] * z[i];
  double sn = sin(s->w * t), cs = cos(s->w * t);
  s->in->p[lin->input_param[s->input]] = L->u0[s->input] + s->a * sn;
  if (L->nord > 1) drive_derivatives(s, sn, cs, 1);
  int st = s->m->derive ? s->m->derive(s->in) : 0;
  s->in->t = s->m->t0;
  s->rhs_evals++;
  if (!st) st = s->m->rhs(s->in, s->m->t0, s->y, s->ydot);
  if (st) return st;
  s->m->output(s->in, s->out);
  for (int i = 0; i < n; i++) zdot[i] = s->ydot[L->state[i]] / s->sx[i];
  for (int i = 0; i < L->ny; i++) {
    double dy = s->out[i] - L->y0[i];
    zdot[n + 2 * i] = dy * sn / s->sq[i];
    zdot[n + 2 * i + 1] = dy * cs / s->sq[i];
  }
  return 0;
}

/* At the end of every period: the period's harmonic, and whether it and
 * the state repeat the previous period's. */
static int sine_period(void *ctx, double t, const double *z) {
  Sine *s = ctx;
  const nrt_lin *L = s->L;
  int n = L->n, ny = L->ny;
  if (t == 0) { memcpy(s->qprev, z + n, sizeof *z * 2 * (size_t)ny); memcpy(s->zprev, z, sizeof *z * (size_t)n); return 0; }
  s->periods++;
  double T = 2 * M_PI / s->w, hmax = 0, dh = 0, dz = 0;
  for (int i = 0; i < ny; i++) {
    double S = (z[n + 2 * i] - s->qprev[2 * i]) * s->sq[i], C = (z[n + 2 * i + 1] - s->qprev[2 * i + 1]) * s->sq[i];
    s->H[2 * i] = 2 / T * S / s->a;          /* y = |Y| sin(wt + phi): (2/T) int y sin = |Y| cos(phi) */
    s->H[2 * i + 1] = 2 / T * C / s->a;
    hmax = fmax(hmax, hypot(s->H[2 * i], s->H[2 * i + 1]));
    dh = fmax(dh, hypot(s->H[2 * i] - s->Hprev[2 * i], s->H[2 * i + 1] - s->Hprev[2 * i + 1]));
  }
  for (int i = 0; i < n; i++) dz = fmax(dz, fabs(z[i] - s->zprev[i]));
  s->change = hmax > 0 ? dh / hmax : dh;
  memcpy(s->qprev, z + n, sizeof *z * 2 * (size_t)ny);
  memcpy(s->zprev, z, sizeof *z * (size_t)n);
  memcpy(s->Hprev, s->H, sizeof *s->H * 2 * (size_t)ny);
  /* repeated to 1e-5 of the harmonic (1e-4 dB) and 1e-4 of each state's amplitude */
  if (s->periods >= 2 && s->change <= 1e-5 && dz <= 1e-4) { s->done = 1; return NRT_EUSER; }
  return 0;
}

/* The slowest decay of the linear model: how many periods may pass before
 * the start's transient has gone (at least 50, at most 10^5). */
static long max_periods(const nrt_lin *L, double f) {
  double slow = INFINITY;
  int n = L->n;
  double *re = malloc(sizeof *re * ((size_t)n + 1)), *im = malloc(sizeof *im * ((size_t)n + 1));
  nrt_err e = {0};
  if (re && im && L->A && n <= 2000 && !nrt_eigen(n, L->A, re, im, NULL, NULL, &e))
    for (int k = 0; k < n; k++)
      if (re[k] < 0) slow = fmin(slow, -re[k]);
  free(re); free(im);
  double periods = isfinite(slow) ? 40 / slow * f : 1e5;
  return periods < 50 ? 50 : periods > 1e5 ? 100000 : (long)periods;
}

static int sine_response(const nrt_model *m, nrt_inst *in, const nrt_lin *L, int input, double a, double f,
                         double *H, long maxp, long *periods, long *evals, nrt_err *err) {
  int n = L->n, ny = L->ny, nu = L->nu;
  Sine s = {.m = m, .in = in, .L = L, .input = input, .a = a, .w = 2 * M_PI * f, .nz = n + 2 * ny};
  size_t big = (size_t)(n + 2 * ny + L->nall + 4);
  double *mem = calloc(big * 12 + 2 * (size_t)n * nu + 2 * (size_t)ny * nu, sizeof *mem);
  if (!mem) return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory");
  double *z = mem, *X = mem + 11 * big, *Hl = X + 2 * (size_t)n * nu;
  s.y = mem + big; s.ydot = mem + 2 * big; s.out = mem + 3 * big; s.sx = mem + 4 * big; s.sq = mem + 5 * big;
  s.qprev = mem + 6 * big; s.zprev = mem + 7 * big; s.Hprev = mem + 8 * big; s.H = mem + 9 * big;
  memcpy(s.y, L->x0, sizeof *s.y * (size_t)L->nall);
  int st = nrt_lin_response(L, f, Hl, X, err);
  double T = 2 * M_PI / s.w, ymax = 0;
  for (int i = 0; i < ny; i++) ymax = fmax(ymax, a * hypot(Hl[2 * (i * nu + input)], Hl[2 * (i * nu + input) + 1]));
  for (int i = 0; i < n && !st; i++) {
    double xr = X[2 * ((size_t)i * nu + input)], xi = X[2 * ((size_t)i * nu + input) + 1];
    s.sx[i] = fmax(a * hypot(xr, xi), 1e-12 * fmax(fabs(L->x0[L->state[i]]), 1e-12));
    z[i] = a * xi / s.sx[i];   /* the linear periodic solution at t = 0: Im(a X) */
  }
  for (int i = 0; i < ny; i++) {
    double yi = a * hypot(Hl[2 * (i * nu + input)], Hl[2 * (i * nu + input) + 1]);
    s.sq[i] = fmax(yi, 1e-9 * ymax + 1e-300) * T / 2;
  }
  nrt_ivp_opts o = {.method = NRT_CVODE, .t0 = 0, .t1 = T * (double)maxp, .dt = T, .rtol = 1e-9, .atol = 1e-9,
                    .hmax = T / 16};
  nrt_ivp_stats is = {0};
  if (!st) st = nrt_integrate(&o, sine_rhs, sine_period, &s, s.nz, z, &is, err);
  if (s.done) st = 0;
  else if (!st)
    st = nrt_fail(err, NRT_ENOCONV, NAN, "sine at f = %g Hz on %s: no periodic steady state after %ld periods "
                  "(the harmonic still changes by %.2g per period)", f, m->linear->input_names[input], s.periods, s.change);
  else {
    char why[sizeof err->msg];
    snprintf(why, sizeof why, "%s", err->msg[0] ? err->msg : in->err.msg);
    nrt_fail(err, st, NAN, "sine at f = %g Hz on %s, period %ld: %.800s", f, m->linear->input_names[input],
             s.periods + 1, why);
  }
  for (int i = 0; i < ny && !st; i++) { H[2 * (i * nu + input)] = s.H[2 * i]; H[2 * (i * nu + input) + 1] = s.H[2 * i + 1]; }
  /* the model back at its operating point */
  in->p[m->linear->input_param[input]] = L->u0[input];
  if (L->nord > 1) drive_derivatives(&s, 0, 0, 0);
  int s2 = m->derive ? m->derive(in) : 0;
  if (!st) st = s2;
  *periods += s.periods;
  *evals += s.rhs_evals;
  free(mem);
  return st;
}

static double unwrap(double deg, double prev, int first);

/* The plot: the task's curves; beside the sine method's, the linear
 * model's on a fine grid (200 points over the same span). */
static int bode_plot(const nrt_model *m, const nrt_lin *L, const char *path, int method, int nf, const double *f,
                     const double *mag, const double *ph, nrt_err *err) {
  const nrt_linear *lin = m->linear;
  int nu = L->nu, npair = L->ny * nu, sine = method == NRT_FR_SINE, nfine = 200;
  int ncurves = sine ? 2 * npair : npair, st = 0;
  const double **cm = calloc((size_t)ncurves + 1, sizeof *cm), **cp = calloc((size_t)ncurves + 1, sizeof *cp);
  const double **cf = calloc((size_t)ncurves + 1, sizeof *cf);
  const char **cn = calloc((size_t)ncurves + 1, sizeof *cn);
  int *dashed = calloc((size_t)ncurves + 1, sizeof *dashed), *npts = calloc((size_t)ncurves + 1, sizeof *npts);
  char *lab = calloc((size_t)ncurves + 1, 600);
  double *fine = sine ? calloc((size_t)nfine * (1 + 2 * (size_t)npair) + 2 * (size_t)npair + 2, sizeof *fine) : NULL;
  if (!cm || !cp || !cf || !cn || !dashed || !npts || !lab || (sine && !fine)) st = nrt_fail(err, NRT_ENOMEM, NAN, "out of memory");
  double *fm = sine && fine ? fine + nfine : NULL, *fp = fm ? fm + (size_t)nfine * npair : NULL;
  double *H = fp ? fp + (size_t)nfine * npair : NULL;
  for (int j = 0; sine && j < nfine && !st; j++) {
    fine[j] = pow(10, log10(lin->f1) + (log10(lin->f2) - log10(lin->f1)) * j / (nfine - 1));
    st = nrt_lin_response(L, fine[j], H, NULL, err);
    for (int c = 0; c < npair && !st; c++) {
      size_t at = (size_t)c * nfine + j;
      fm[at] = hypot(H[2 * c], H[2 * c + 1]);
      fp[at] = unwrap(atan2(H[2 * c + 1], H[2 * c]) * 180 / M_PI, j ? fp[at - 1] : 0, j == 0);
    }
  }
  for (int c = 0; c < npair && !st; c++) {
    int i = c / nu, k = c % nu, at = sine ? 2 * c : c;
    snprintf(lab + (size_t)at * 600, 600, "%s/%s%s", m->out_names[i], lin->input_names[k], sine ? " (sine)" : "");
    cm[at] = mag + (size_t)c * nf; cp[at] = ph + (size_t)c * nf; cn[at] = lab + (size_t)at * 600;
    cf[at] = f; npts[at] = nf; dashed[at] = sine;
    if (sine) {
      snprintf(lab + (size_t)(at + 1) * 600, 600, "%s/%s (linear)", m->out_names[i], lin->input_names[k]);
      cm[at + 1] = fm + (size_t)c * nfine; cp[at + 1] = fp + (size_t)c * nfine; cn[at + 1] = lab + (size_t)(at + 1) * 600;
      cf[at + 1] = fine; npts[at + 1] = nfine;
    }
  }
  if (!st) st = nrt_plot_bode(path, m->task, ncurves, npts, cf, cn, cm, cp, dashed, err);
  free(cm); free(cp); free(cf); free(cn); free(dashed); free(npts); free(lab); free(fine);
  return st;
}

/* ---- the task ---------------------------------------------------------------------------- */
static double unwrap(double deg, double prev, int first) {
  if (first) return deg;
  while (deg - prev > 180) deg -= 360;
  while (deg - prev < -180) deg += 360;
  return deg;
}

int nrt_frequency_run(const nrt_model *m, nrt_inst *in, const nrt_lin *L, const nrt_linear_args *args,
                      nrt_err *err) {
  const nrt_linear *lin = m->linear;
  int nf = lin->n, ny = L->ny, nu = L->nu, npair = ny * nu;
  int method = args->method >= 0 ? args->method : lin->method;
  double a = args->amplitude > 0 ? args->amplitude : lin->amplitude;
  if (nf < 1) return nrt_fail(err, NRT_EARG, NAN, "the frequency task has %d frequencies", nf);
  if (method == NRT_FR_SINE && !(a > 0)) return nrt_fail(err, NRT_EARG, NAN, "the sine method needs an amplitude > 0");
  if (method == NRT_FR_SINE && L->nord > 1 && !lin->der_param)   /* nutc writes der_param for method = sine */
    return nrt_fail(err, NRT_EARG, NAN, "the sine method would move an input's parameter, but the input's time "
                    "derivatives enter the model (%.300s) and this simulator holds them at 0 (it was not built "
                    "for method = sine): use method = linear", lin->tangent->orders);
  size_t cells = (size_t)nf * npair;
  double *f = calloc((size_t)nf, sizeof *f), *mag = calloc(cells, sizeof *mag), *ph = calloc(cells, sizeof *ph);
  double *lmag = calloc(cells, sizeof *lmag), *lph = calloc(cells, sizeof *lph);
  double *H = calloc(2 * (size_t)npair + 2, sizeof *H), *Hl = calloc(2 * (size_t)npair + 2, sizeof *Hl);
  const char **names = calloc(2 * (size_t)npair + 1, sizeof *names);
  char *text = calloc((size_t)npair * 2 + 1, 512);
  if (!f || !mag || !ph || !lmag || !lph || !H || !Hl || !names || !text) {
    free(f); free(mag); free(ph); free(lmag); free(lph); free(H); free(Hl); free(names); free(text);
    return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (%d frequencies)", nf);
  }
  names[0] = "f";
  for (int i = 0; i < ny; i++)
    for (int k = 0; k < nu; k++) {
      int c = i * nu + k;
      char *mg = text + (size_t)(2 * c) * 512, *pp = mg + 512;
      snprintf(mg, 512, "mag(%s/%s)", m->out_names[i], lin->input_names[k]);
      snprintf(pp, 512, "phase(%s/%s)", m->out_names[i], lin->input_names[k]);
      names[1 + 2 * c] = mg;
      names[2 + 2 * c] = pp;
    }
  int st = 0;
  nrt_csv *csv = nrt_csv_open(args->out_path, 1 + 2 * npair, names, err);
  if (!csv) st = err->status ? err->status : NRT_EIO;
  long periods = 0, evals = 0;
  long maxp = method == NRT_FR_SINE ? 0 : 1;
  double *row = calloc(1 + 2 * (size_t)npair, sizeof *row);
  if (!row && !st) st = nrt_fail(err, NRT_ENOMEM, NAN, "out of memory");
  for (int j = 0; j < nf && !st; j++) {
    /* by powers of ten, so that decades fall on round numbers; the ends exact */
    f[j] = j == 0 || nf == 1 ? lin->f1 : j == nf - 1 ? lin->f2
         : pow(10, log10(lin->f1) + (log10(lin->f2) - log10(lin->f1)) * j / (nf - 1));
    st = nrt_lin_response(L, f[j], Hl, NULL, err);
    if (!st && method == NRT_FR_SINE) {
      if (!maxp) maxp = max_periods(L, lin->f1);
      long mp = (long)fmin(1e5, fmax(50, (double)maxp * f[j] / lin->f1));
      for (int k = 0; k < nu && !st; k++) st = sine_response(m, in, L, k, a, f[j], H, mp, &periods, &evals, err);
    } else if (!st) {
      memcpy(H, Hl, sizeof *H * 2 * (size_t)npair);
    }
    row[0] = f[j];
    for (int c = 0; c < npair && !st; c++) {
      size_t at = (size_t)c * nf + j;
      mag[at] = hypot(H[2 * c], H[2 * c + 1]);
      ph[at] = unwrap(atan2(H[2 * c + 1], H[2 * c]) * 180 / M_PI, j ? ph[at - 1] : 0, j == 0);
      lmag[at] = hypot(Hl[2 * c], Hl[2 * c + 1]);
      lph[at] = unwrap(atan2(Hl[2 * c + 1], Hl[2 * c]) * 180 / M_PI, j ? lph[at - 1] : 0, j == 0);
      row[1 + 2 * c] = mag[at];
      row[2 + 2 * c] = ph[at];
    }
    if (!st && nrt_csv_row(csv, row)) st = nrt_fail(err, NRT_EIO, NAN, "cannot write the results");
  }
  nrt_csv_close(csv);
  if (!st && args->plot_path) st = bode_plot(m, L, args->plot_path, method, nf, f, mag, ph, err);
  if (!st && args->stats && method == NRT_FR_SINE)
    fprintf(stderr, "%s: sine method: amplitude %g, %ld periods in all (%.1f per frequency and input), %ld rhs evaluations\n",
            m->task, a, periods, (double)periods / ((double)nf * nu), evals);
  free(f); free(mag); free(ph); free(lmag); free(lph); free(H); free(Hl); free(names); free(text); free(row);
  return st;
}
