/*
 * structure.c — the structure of a transient plan's Jacobian d(ydot)/dy,
 * for the stiff integrator: when every derivative depends only on states
 * near its own index (a line, a rod, a ladder), CVODE factorises a band
 * matrix instead of a dense one (O(n b^2) instead of O(n^3), and O(n b)
 * memory instead of O(n^2)).
 *
 * Each variable gets the range [lo, hi] of the state indices it depends on,
 * following the plan's steps in order — an interval, not a set, so that the
 * pass is linear in the plan; a loop's variables depend on everything its
 * relations read.  The half bandwidths are the largest distances of those
 * ranges from the diagonal.
 */
#include "model.h"

#include <limits.h>
#include <string.h>

typedef struct Range { int *lo, *hi; Model *m; } Range;

static void hull(Range *R, int v, int *lo, int *hi) {
  if (R->lo[v] < *lo) *lo = R->lo[v];
  if (R->hi[v] > *hi) *hi = R->hi[v];
}

/* the states an expression reads (pre() is a memory: constant within a step) */
static void expr_range(Range *R, const FExpr *e, int *lo, int *hi) {
  if (!e) return;
  if (e->kind == FX_VAR) { hull(R, var_rep(R->m, e->id), lo, hi); return; }
  expr_range(R, e->a, lo, hi);
  expr_range(R, e->b, lo, hi);
  expr_range(R, fx_cond(e), lo, hi);
  for (int i = 0; i < e->nargs; i++) expr_range(R, e->args[i], lo, hi);
}

static void rel_range(Range *R, int r, int *lo, int *hi) {
  FRel *rel = &R->m->rels.data[r];
  if (rel->kind == REL_EQ) { expr_range(R, rel->lhs, lo, hi); expr_range(R, rel->rhs, lo, hi); return; }
  for (int i = 0; i < rel->meth->nins; i++) expr_range(R, rel->meth->ins[i], lo, hi);
}

static void set(Range *R, int v, int lo, int hi) { R->lo[v] = lo; R->hi[v] = hi; }

static bool steps_range(Range *R, Step **steps, int n) {
  Model *m = R->m;
  for (int i = 0; i < n; i++) {
    Step *s = steps[i];
    int lo = INT_MAX, hi = -1;
    switch (s->kind) {
    case ST_ASSIGN:
      expr_range(R, s->expr, &lo, &hi);
      set(R, s->var, lo, hi);
      break;
    case ST_SOLVE1:
      rel_range(R, s->rel, &lo, &hi);
      set(R, s->var, lo, hi);
      break;
    case ST_METHOD: {
      if (s->nsubplans) return false;   /* a subtask reads what it likes: dense */
      FRel *rel = &m->rels.data[s->rel];
      rel_range(R, s->rel, &lo, &hi);
      for (int k = 0; k < rel->meth->nouts; k++) set(R, var_rep(m, rel->meth->outs[k]), lo, hi);
      break;
    }
    case ST_LOOP: {
      Loop *L = s->loop;
      /* the block's own variables first count as nothing, then as the whole */
      for (int k = 0; k < L->nvars; k++) set(R, L->vars[k], INT_MAX, -1);
      for (int k = 0; k < L->ntears; k++) set(R, L->tears[k], INT_MAX, -1);
      for (int k = 0; k < L->ninner; k++)
        if (L->inner[k]->rel >= 0) rel_range(R, L->inner[k]->rel, &lo, &hi);
      for (int k = 0; k < L->nresid; k++) rel_range(R, L->resid[k], &lo, &hi);
      for (int k = 0; k < L->nvars; k++) set(R, L->vars[k], lo, hi);
      for (int k = 0; k < L->ntears; k++) set(R, L->tears[k], lo, hi);
      break;
    }
    }
  }
  return true;
}

bool plan_band(Plan *p, int *ml, int *mu) {
  Model *m = p->m;
  *ml = *mu = -1;
  if (m->kind != TASK_TRANSIENT || p->nstates == 0) return false;
  int nv = m->vars.len;
  Range R = {xalloc(sizeof(int) * (size_t)(nv + 1)), xalloc(sizeof(int) * (size_t)(nv + 1)), m};
  for (int v = 0; v < nv; v++) { R.lo[v] = INT_MAX; R.hi[v] = -1; }
  for (int i = 0; i < p->nstates; i++) set(&R, p->states[i], i, i);
  if (!steps_range(&R, p->steps.data, p->steps.len)) return false;
  int lower = 0, upper = 0;
  for (int i = 0; i < p->nstates; i++) {
    int d = var_rep(m, m->vars.data[p->states[i]].der);
    if (R.hi[d] < 0) continue;   /* a constant derivative */
    if (i - R.lo[d] > lower) lower = i - R.lo[d];
    if (R.hi[d] - i > upper) upper = R.hi[d] - i;
  }
  *ml = lower;
  *mu = upper;
  return true;
}
