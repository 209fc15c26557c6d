/* signal.c — disturbance signals: step, ramp, sine, pulse.
 *
 * Each is a pure function of time.  Edges are closed on the right side
 * (a step is already `to` at t == at) so that an integrator stopping exactly
 * at a discontinuity (a tstop) sees the new value from there on. */
#include "nutrt.h"

#include <math.h>

static const double two_pi = 6.283185307179586476925286766559;

double nrt_sig_step(double t, double from, double to, double at) {
  return t < at ? from : to;
}

/* v0 before t0, v1 after t1, linear in between; a ramp with t1 <= t0 is a
 * step at t0. */
double nrt_sig_ramp(double t, double t0, double t1, double v0, double v1) {
  if (t < t0) return v0;
  if (t >= t1) return v1;
  return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
}

double nrt_sig_sine(double t, double amp, double freq_hz, double phase, double offset) {
  return offset + amp * sin(two_pi * freq_hz * t + phase);
}

/* high on [t_on + k*period, t_on + k*period + width), low otherwise.
 * period <= 0: a single pulse.  The edges are computed as the integrator's
 * tstops would be (t_on + k*period + width), so that t == an edge time is
 * on the new side; and a time within a few ulps below the start of a period
 * counts as in that period, since k*period may round either way. */
double nrt_sig_pulse(double t, double low, double high, double t_on, double width,
                     double period) {
  if (t < t_on) return low;
  double start = t_on;
  if (period > 0) {
    double k = floor((t - t_on) / period);
    if (t_on + (k + 1) * period - t <= 1e-12 * period) k++;
    start = t_on + k * period;
  }
  return t < start + width ? high : low;
}
