/* ivp.c — what every integrator shares (ode.c, cvode.c, twolevel.c): the
 * output grid t0 + k*dt with the last point exactly at t1, the stops at
 * known input discontinuities, the chattering check of events, the state's
 * NaN/Inf check and the progress bar. */
#include <math.h>
#include <stdio.h>
#include <time.h>

#include "nutrt.h"

/* ---- output grid and stops ---------------------------------------------- */

/* Number of intervals: t1 a hair (1e-6 dt) past a grid point does not make
 * an extra interval of rounding width. */
static long grid_intervals(const nrt_ivp_opts *o) {
  if (!(o->t1 > o->t0)) return 0;
  double q = (o->t1 - o->t0) / o->dt;
  long k = (long)ceil(q - 1e-6);
  return k < 1 ? 1 : k;
}

long nrt_grid_count(const nrt_ivp_opts *opts) { return grid_intervals(opts) + 1; }

double nrt_grid_time(const nrt_ivp_opts *opts, long k) {
  if (k >= grid_intervals(opts)) return opts->t1;
  return opts->t0 + (double)k * opts->dt;   /* not accumulated: no drift */
}

int nrt_event_seen(nrt_chatter *c, const nrt_ivp_opts *o, double t, int root, nrt_err *err) {
  double window = 1e-4 * fmax(o->t1 - o->t0, 1e-300);
  if (c->n == 0 || t - c->t0 > window) { c->t0 = t; c->n = 0; }
  if (++c->n < NRT_CHATTER) return NRT_OK;
  char name[32];
  snprintf(name, sizeof name, "event function %d", root);
  return nrt_fail(err, NRT_ESTEP, t,
                  "chattering: the switch %s changed %d times within %.3g s up to t = %.17g; the model "
                  "slides along it.  Smooth it (docs/simulation.md, \"Smoothing instead\") or give it "
                  "hysteresis", o->root_names && root >= 0 ? o->root_names[root] : name, c->n, t - c->t0, t);
}

double nrt_next_stop(const nrt_ivp_opts *opts, double t) {
  double next = opts->t1;
  for (int i = 0; i < opts->ntstops; i++) {
    double s = opts->tstops[i];
    if (s > t && s < next) next = s;
  }
  return next;
}

int nrt_first_nonfinite(int n, const double *y) {
  for (int i = 0; i < n; i++)
    if (!isfinite(y[i])) return i;
  return -1;
}

/* ---- progress bar --------------------------------------------------------- */

static double wall_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

enum { BAR_WIDTH = 30 };

void nrt_progress_begin(nrt_progress *pb, int on, double t0, double t1) {
  pb->on = on;
  pb->drawn = 0;
  pb->t0 = t0;
  pb->t1 = t1;
  pb->start = pb->last = on ? wall_seconds() : 0;
}

void nrt_progress_update(nrt_progress *pb, double t) {
  if (!pb->on) return;
  double now = wall_seconds();
  if (now - pb->last < 0.1) return;   /* at most ~10 redraws a second */
  pb->last = now;
  double frac = pb->t1 > pb->t0 ? (t - pb->t0) / (pb->t1 - pb->t0) : 1;
  frac = fmin(fmax(frac, 0), 1);
  int filled = (int)(frac * BAR_WIDTH + 0.5);
  char bar[BAR_WIDTH + 1];
  for (int i = 0; i < BAR_WIDTH; i++) bar[i] = i < filled ? '#' : ' ';
  bar[BAR_WIDTH] = 0;
  fprintf(stderr, "\r[%s] %3d%%  t = %-12.6g", bar, (int)(frac * 100), t);
  fflush(stderr);
  pb->drawn = 1;
}

void nrt_progress_end(nrt_progress *pb) {
  if (!pb->on || !pb->drawn) return;
  fprintf(stderr, "\r%*s\r", BAR_WIDTH + 30, "");
  fflush(stderr);
  pb->drawn = 0;
}
