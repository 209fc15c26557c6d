/*
 * stops.c — the times where a transient's integrator must stop: where a
 * given signal jumps (step, ramp, pulse), where a relation switches on the
 * time alone (time > t_on), and the instants of sample(); sorted, each once,
 * for the simulator's tstops table (emit.c).
 */
#include "model.h"

#include <math.h>
#include <stdlib.h>

/* The value of numbers and parameters at their defaults (a stop found from
 * them is only a place to stop: a parameter changed with -p moves the
 * switch, and event location still finds it). */
static bool default_value(Model *m, const FExpr *e, double *out, int depth) {
  double a, b;
  if (depth > 50) return false;
  switch (e->kind) {
  case FX_NUM: *out = e->num; return true;
  case FX_PARAM: {
    FParam *p = &m->params.data[e->id];
    if (p->is_num) { *out = p->num; return true; }
    return p->value && default_value(m, p->value, out, depth + 1);
  }
  case FX_UNARY:
    if (e->op != OP_NEG || !default_value(m, e->a, &a, depth + 1)) return false;
    *out = -a;
    return true;
  case FX_BINARY:
    if (e->op > OP_POW || !default_value(m, e->a, &a, depth + 1) || !default_value(m, e->b, &b, depth + 1)) return false;
    *out = e->op == OP_ADD ? a + b : e->op == OP_SUB ? a - b : e->op == OP_MUL ? a * b : e->op == OP_DIV ? a / b : pow(a, b);
    return isfinite(*out);
  default: return false;
  }
}

static void push_stop(Model *m, const FExpr *e, DoubleVec *stops) {
  double v;
  if (default_value(m, e, &v, 0)) vec_push(stops, v);
}

/* Times where a signal jumps or a relation switches on the time alone. */
static void collect_stops(Model *m, const FExpr *e, DoubleVec *stops) {
  if (!e) return;
  if (e->kind == FX_CALL) {
    FExpr **a = e->args;
    if (e->id == FN_STEP) push_stop(m, a[2], stops);
    if (e->id == FN_RAMP) { push_stop(m, a[0], stops); push_stop(m, a[1], stops); }
    double on, width;
    if (e->id == FN_PULSE && e->nargs == 4 && default_value(m, a[2], &on, 0) && default_value(m, a[3], &width, 0)) {
      vec_push(stops, on); vec_push(stops, on + width);
    }
    for (int i = 0; i < e->nargs; i++) collect_stops(m, e->args[i], stops);
  }
  if (fx_time_switch(e)) push_stop(m, e->a->kind == FX_TIME ? e->b : e->a, stops);
  collect_stops(m, e->a, stops);
  collect_stops(m, e->b, stops);
  collect_stops(m, fx_cond(e), stops);
}

static void collect_rel_stops(Model *m, int rel, DoubleVec *stops) {
  FRel *r = &m->rels.data[rel];
  collect_stops(m, r->lhs, stops);
  collect_stops(m, r->rhs, stops);
}

static void collect_plan_stops(Model *m, Step **steps, int n, DoubleVec *stops) {
  for (int i = 0; i < n; i++) {
    Step *s = steps[i];
    if (s->kind == ST_LOOP) {
      collect_plan_stops(m, s->loop->inner, s->loop->ninner, stops);
      for (int k = 0; k < s->loop->nresid; k++)
        if (s->loop->resid_var[k] < 0) collect_rel_stops(m, s->loop->resid[k], stops);
    } else if (s->kind == ST_ASSIGN) {
      collect_stops(m, s->expr, stops);
    } else if (s->kind == ST_SOLVE1) {
      collect_rel_stops(m, s->rel, stops);
    }
  }
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

void plan_stops(Model *m, Step **steps, int n, DoubleVec *stops) {
  collect_plan_stops(m, steps, n, stops);
  for (int i = 0; i < m->samples.len; i++) {   /* sample() instants after t0 */
    double T = m->samples.data[i].period;
    if ((m->t1 - m->t0)/T > 1e6) error_at(m->vars.data[m->samples.data[i].var].pos, "more than 10^6 sample instants in the transient (the limit): a longer period or a shorter run");
    for (long k = 1; m->t0 + (double)k*T < m->t1; k++) vec_push(stops, m->t0 + (double)k*T);
  }
  if (!stops->len) return;
  qsort(stops->data, (size_t)stops->len, sizeof(double), cmp_double);
  int u = 0;   /* each time once */
  for (int i = 0; i < stops->len; i++)
    if (!u || stops->data[i] != stops->data[u - 1]) stops->data[u++] = stops->data[i];
  stops->len = u;
}
