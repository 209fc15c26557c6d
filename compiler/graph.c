/*
 * graph.c — the bipartite graph of variables and relations for one task
 * (its Graphviz rendering is dot.c's).
 *
 * Each relation lists the variables (union-find representatives) it holds:
 * an equation can compute a variable it may be solved for (`solvable`: the
 * variable occurs outside conditions); a method computes its outputs from
 * its inputs.  Which variables count depends on the task: in a static task
 * pre(x) is x itself, in a transient task it is a known memory.
 */
#include "graph.h"

#include <stdlib.h>
#include <string.h>

/* Where var sits in the relation being collected: occ_rel[var] == that
 * relation + 1 when it is already listed, at occ_at[var] (graph_build's
 * scratch), so that a relation of many variables is not searched. */
static int *occ_rel, *occ_at, occ_cur;
/* Every relation's occurrences, one after the other in one vector (the
 * relation being collected at its end), so that the graph is a few big
 * chunks that graph_free gives back, not a small array per relation. */
static struct { Occ *data; long len, cap; } occ_pool;

static void add_occ(Graph *g, RelVars *rv, int var, bool solvable, bool is_out) {
  long base = occ_pool.len - rv->n;
  if (occ_rel[var] == occ_cur + 1) {
    Occ *o = &occ_pool.data[base + occ_at[var]];
    o->solvable |= solvable;
    o->is_out |= is_out;
    return;
  }
  occ_rel[var] = occ_cur + 1;
  occ_at[var] = rv->n;
  if (occ_pool.len == occ_pool.cap) {
    long nc = occ_pool.cap ? 2 * occ_pool.cap : 256;
    occ_pool.data = xrealloc_arr(occ_pool.data, (size_t)occ_pool.cap, (size_t)nc, sizeof *occ_pool.data);
    occ_pool.cap = nc;
  }
  occ_pool.data[occ_pool.len++] = (Occ){var, solvable, is_out};
  rv->n++;
  g->nocc++;
}

static void collect(Graph *g, RelVars *rv, const FExpr *e, bool cond) {
  if (!e) return;
  Model *m = g->m;
  switch (e->kind) {
  case FX_VAR: add_occ(g, rv, var_rep(m, e->id), !cond, false); return;
  case FX_PRE:
    if (g->pre_is_var) add_occ(g, rv, var_rep(m, e->id), !cond, false);
    return;
  case FX_IF:
    collect(g, rv, fx_cond(e), true);
    collect(g, rv, e->a, cond);
    collect(g, rv, e->b, cond);
    return;
  case FX_BINARY: {
    bool cmp = e->op >= OP_LT && e->op <= OP_OR;
    collect(g, rv, e->a, cond || cmp);
    collect(g, rv, e->b, cond || cmp);
    return;
  }
  case FX_UNARY: collect(g, rv, e->a, cond || e->op == OP_NOT); return;
  case FX_CALL: {
    bool flat = e->id == FN_SIGN || e->id == FN_FLOOR;
    for (int i = 0; i < e->nargs; i++) collect(g, rv, e->args[i], cond || flat);
    return;
  }
  default: return;
  }
}

Graph *graph_build(Model *m, bool pre_is_var) {
  Graph *g = xalloc(sizeof *g);
  g->m = m;
  g->pre_is_var = pre_is_var;
  g->nrels = m->rels.len;
  g->nvars = m->vars.len;
  g->rv = xalloc(sizeof(RelVars) * (size_t)(g->nrels ? g->nrels : 1));
  occ_rel = xalloc(sizeof(int) * (size_t)(g->nvars + 1));
  occ_at = xalloc(sizeof(int) * (size_t)(g->nvars + 1));
  occ_pool.data = NULL; occ_pool.len = occ_pool.cap = 0;
  for (int r = 0; r < g->nrels; r++) {
    FRel *rel = &m->rels.data[r];
    RelVars *rv = &g->rv[r];
    occ_cur = r;
    if (rel->kind == REL_EQ) {
      collect(g, rv, rel->lhs, false);
      collect(g, rv, rel->rhs, false);
      continue;
    }
    for (int i = 0; i < rel->meth->nins; i++) collect(g, rv, rel->meth->ins[i], true);
    for (int i = 0; i < rel->meth->nouts; i++) add_occ(g, rv, var_rep(m, rel->meth->outs[i]), false, true);
    for (int s = 0; s < rel->meth->nsubs; s++) {
      /* a subtask's own inputs and outputs are computed inside it */
    }
  }
  g->occ = occ_pool.data ? occ_pool.data : xalloc(sizeof(Occ));
  for (long r = 0, at = 0; r < g->nrels; at += g->rv[r].n, r++) {
    g->rv[r].occ = g->occ + at;
    g->rv[r].cap = g->rv[r].n;
  }
  occ_pool.data = NULL; occ_pool.len = occ_pool.cap = 0;
  xfree(occ_rel); xfree(occ_at);
  occ_rel = occ_at = NULL;
  /* var → relations, in compressed rows */
  g->vr_start = xalloc(sizeof(int) * (size_t)(g->nvars + 1));
  for (int r = 0; r < g->nrels; r++)
    for (int i = 0; i < g->rv[r].n; i++) g->vr_start[g->rv[r].occ[i].var + 1]++;
  for (int v = 0; v < g->nvars; v++) g->vr_start[v + 1] += g->vr_start[v];
  g->vr = xalloc(sizeof(int) * (size_t)(g->nocc ? g->nocc : 1));
  int *fill = xalloc(sizeof(int) * (size_t)(g->nvars ? g->nvars : 1));
  for (int r = 0; r < g->nrels; r++)
    for (int i = 0; i < g->rv[r].n; i++) {
      int v = g->rv[r].occ[i].var;
      g->vr[g->vr_start[v] + fill[v]++] = r;
    }
  xfree(fill);
  return g;
}

void graph_free(Graph *g) {
  if (!g) return;
  xfree(g->occ); xfree(g->rv); xfree(g->vr_start); xfree(g->vr);
  g->occ = NULL; g->rv = NULL; g->vr_start = g->vr = NULL;
}
