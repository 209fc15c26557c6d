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

/* ---- the sparse structure -------------------------------------------------
 * For a Jacobian that a band would fill poorly (a ring, a mesh, a network):
 * each variable gets the set of states it depends on, gathered along the
 * plan like the ranges above.  A loop's variables share one set.  A set of
 * more than SET_CAP states makes the Jacobian dense enough that a sparse
 * factorisation would not pay: the pass gives up there, so that it stays
 * linear in the plan (at most SET_CAP entries per variable read). */
enum { SET_CAP = 256 };

typedef struct Sets {
  Model *m;
  int *start, *len;     /* per variable: its states, pool[start .. start + len) */
  IntVec pool;
  IntVec cur;           /* the set being gathered */
  int *stamp, gen;      /* per state: == gen when already in cur */
  bool full;            /* a set grew past SET_CAP */
} Sets;

static void gather_var(Sets *S, int v) {
  for (int k = 0; k < S->len[v] && !S->full; k++) {
    int j = S->pool.data[S->start[v] + k];
    if (S->stamp[j] == S->gen) continue;
    S->stamp[j] = S->gen;
    vec_push(&S->cur, j);
    S->full = S->cur.len > SET_CAP;
  }
}

static void gather_expr(Sets *S, const FExpr *e) {
  if (!e || S->full) return;
  if (e->kind == FX_VAR) { gather_var(S, var_rep(S->m, e->id)); return; }
  gather_expr(S, e->a);
  gather_expr(S, e->b);
  gather_expr(S, fx_cond(e));
  for (int i = 0; i < e->nargs; i++) gather_expr(S, e->args[i]);
}

static void gather_rel(Sets *S, int r) {
  FRel *rel = &S->m->rels.data[r];
  if (rel->kind == REL_EQ) { gather_expr(S, rel->lhs); gather_expr(S, rel->rhs); return; }
  for (int i = 0; i < rel->meth->nins; i++) gather_expr(S, rel->meth->ins[i]);
}

static void begin(Sets *S) { S->gen++; S->cur.len = 0; }

/* cur becomes v's set; the variables of one loop share it */
static void commit(Sets *S, int v) {
  S->start[v] = S->pool.len;
  S->len[v] = S->cur.len;
  for (int k = 0; k < S->cur.len; k++) vec_push(&S->pool, S->cur.data[k]);
}

static void share(Sets *S, int v, int from) { S->start[v] = S->start[from]; S->len[v] = S->len[from]; }

static bool steps_sets(Sets *S, Step **steps, int n) {
  Model *m = S->m;
  for (int i = 0; i < n && !S->full; i++) {
    Step *s = steps[i];
    begin(S);
    switch (s->kind) {
    case ST_ASSIGN: gather_expr(S, s->expr); commit(S, s->var); break;
    case ST_SOLVE1: gather_rel(S, s->rel); commit(S, s->var); break;
    case ST_METHOD: {
      if (s->nsubplans) return false;
      FRel *rel = &m->rels.data[s->rel];
      gather_rel(S, s->rel);
      for (int k = 0; k < rel->meth->nouts; k++) {
        int v = var_rep(m, rel->meth->outs[k]);
        if (k == 0) commit(S, v); else share(S, v, var_rep(m, rel->meth->outs[0]));
      }
      break;
    }
    case ST_LOOP: {
      Loop *L = s->loop;
      for (int k = 0; k < L->nvars; k++) S->len[L->vars[k]] = 0;
      for (int k = 0; k < L->ntears; k++) S->len[L->tears[k]] = 0;
      for (int k = 0; k < L->ninner; k++)
        if (L->inner[k]->rel >= 0) gather_rel(S, L->inner[k]->rel);
      for (int k = 0; k < L->nresid; k++) gather_rel(S, L->resid[k]);
      int first = L->nvars ? L->vars[0] : L->ntears ? L->tears[0] : -1;
      if (first < 0) break;
      commit(S, first);
      for (int k = 0; k < L->nvars; k++) share(S, L->vars[k], first);
      for (int k = 0; k < L->ntears; k++) share(S, L->tears[k], first);
      break;
    }
    }
  }
  return !S->full;
}

bool plan_jac_pattern(Plan *p, int **colptr_out, int **rowind_out, int *nnz_out) {
  Model *m = p->m;
  int n = p->nstates, nv = m->vars.len;
  if (m->kind != TASK_TRANSIENT || n == 0) return false;
  Sets S = {.m = m, .start = xalloc(sizeof(int) * (size_t)(nv + 1)), .len = xalloc(sizeof(int) * (size_t)(nv + 1)),
            .stamp = xalloc(sizeof(int) * (size_t)(n + 1))};
  for (int i = 0; i < n; i++) { begin(&S); vec_push(&S.cur, i); commit(&S, p->states[i]); }
  bool ok = steps_sets(&S, p->steps.data, p->steps.len);
  int *colptr = NULL, *rowind = NULL;
  long nnz = 0;
  if (ok) {
    /* row i (der of state i) holds the states of its set and the diagonal,
     * which CVODE's I - gamma J needs in the structure */
    int *der = xalloc(sizeof(int) * (size_t)(n + 1));
    colptr = xalloc(sizeof(int) * (size_t)(n + 1));
    for (int i = 0; i < n; i++) {
      der[i] = var_rep(m, m->vars.data[p->states[i]].der);
      begin(&S);
      gather_var(&S, der[i]);
      nnz += S.cur.len + (S.stamp[i] != S.gen);
      for (int k = 0; k < S.cur.len; k++) colptr[S.cur.data[k] + 1]++;
      if (S.stamp[i] != S.gen) colptr[i + 1]++;
    }
    ok = nnz <= (long)n * n / 4 && nnz < INT_MAX;   /* denser than that: dense LU is as good */
    if (ok) {
      for (int j = 0; j < n; j++) colptr[j + 1] += colptr[j];
      int *fill = xalloc(sizeof(int) * (size_t)(n + 1));
      rowind = xalloc(sizeof(int) * (size_t)(nnz + 1));
      for (int i = 0; i < n; i++) {   /* rows ascending within each column */
        begin(&S);
        gather_var(&S, der[i]);
        if (S.stamp[i] != S.gen) vec_push(&S.cur, i);
        for (int k = 0; k < S.cur.len; k++) {
          int j = S.cur.data[k];
          rowind[colptr[j] + fill[j]++] = i;
        }
      }
      xfree(fill);
    }
    xfree(der);
  }
  xfree(S.start); xfree(S.len); xfree(S.stamp); xfree(S.pool.data); xfree(S.cur.data);
  *colptr_out = colptr;
  *rowind_out = rowind;
  *nnz_out = (int)nnz;
  return ok;
}
