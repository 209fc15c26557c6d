/*
 * orient.c — the oriented graph of a plan (plan_orient, forms.h): which
 * relation computes each variable, which relations and variables take part,
 * the loops, tears, inputs, goals and states.  Shared by the multi-port
 * forms (forms.c), the plan in words (explain.c) and the Graphviz graph
 * (dot.c).
 *
 * Inside an algebraic loop the orientation is a complete matching of the
 * loop's relations to its unknowns (forms.h): the forms of elements in
 * a loop are those of the oriented graph that the loop closes.
 */
#include "forms.h"

#include <string.h>

/* der(x) = y with x given made y a given signal too (plan.c: derive_givens):
 * per variable the x it came from, or -1. */
static int *derived_givens(Model *m) {
  int *from = xalloc(sizeof(int) * (size_t)(m->vars.len + 1));
  for (int v = 0; v < m->vars.len; v++) from[v] = -1;
  for (int r = 0; r < m->rels.len; r++) {
    FRel *rel = &m->rels.data[r];
    if (!rel->implied) continue;
    int a = var_rep(m, rel->lhs->id), b = var_rep(m, rel->rhs->id);
    int d = m->vars.data[a].der_of >= 0 ? a : b, y = d == a ? b : a;
    from[y] = var_rep(m, m->vars.data[d].der_of);
  }
  return from;
}


static void use_rel(Orient *o, int r, int loop, bool sub) {
  o->rel_used[r] = true;
  if (loop) o->loop_of_rel[r] = loop;
  o->rel_sub[r] |= sub;
  RelVars *rv = &o->g->rv[r];
  for (int k = 0; k < rv->n; k++) o->var_used[rv->occ[k].var] = true;
}

static void set_by(Orient *o, int v, int r) {
  if (o->by[v] < 0 && !o->input[v]) o->by[v] = r;
}

typedef struct LoopScratch { int *rel_seen, *var_seen, *prev_rel, *prev_var, *queue, stamp; } LoopScratch;

/* Give residual r a variable of loop id: a shortest chain of re-assignments
 * r → v1 (computed by r1) → r1 → v2 ... ending at a variable nobody
 * computes yet (a tear).  Methods keep their outputs. */
static void match_residual(Orient *o, LoopScratch *S, int r, int id) {
  Model *m = o->p->m;
  int stamp = ++S->stamp, head = 0, tail = 0;
  S->queue[tail++] = r;
  S->rel_seen[r] = stamp;
  S->prev_rel[r] = -1;
  while (head < tail) {
    int x = S->queue[head++];
    RelVars *rv = &o->g->rv[x];
    for (int pass = 0; pass < 2; pass++)
      for (int k = 0; k < rv->n; k++) {
        Occ *oc = &rv->occ[k];
        int v = oc->var;
        if (!oc->solvable || oc->is_out || o->loop_of_var[v] != id || S->var_seen[v] == stamp) continue;
        int owner = o->by[v];
        if (pass == 0 && owner >= 0) continue;   /* free variables first: the shortest chain */
        S->var_seen[v] = stamp;
        if (owner < 0) {
          o->by[v] = x;
          while (x != r) { int pv = S->prev_var[x], px = S->prev_rel[x]; o->by[pv] = px; x = px; }
          return;
        }
        if (m->rels.data[owner].kind != REL_EQ || o->loop_of_rel[owner] != id || S->rel_seen[owner] == stamp) continue;
        S->rel_seen[owner] = stamp;
        S->prev_rel[owner] = x;
        S->prev_var[owner] = v;
        S->queue[tail++] = owner;
      }
  }
}

static void orient_steps(Orient *o, LoopScratch *S, Plan *p, Step **steps, int n, int loop, bool sub);

static void orient_loop(Orient *o, LoopScratch *S, Plan *p, Loop *L, bool sub) {
  for (int i = 0; i < L->nvars; i++) o->loop_of_var[L->vars[i]] = L->id;
  for (int i = 0; i < L->ntears; i++) o->tear[L->tears[i]] = true;
  orient_steps(o, S, p, L->inner, L->ninner, L->id, sub);
  for (int i = 0; i < L->nresid; i++) {
    use_rel(o, L->resid[i], L->id, sub);
    if (L->resid_var[i] >= 0) o->by[var_rep(p->m, L->resid_var[i])] = L->resid[i];
  }
  long work = (long)L->nresid * L->nvars;   /* a breadth-first search per residual: bounded */
  for (int i = 0; i < L->nresid && work <= 50000000L; i++)
    if (L->resid_var[i] < 0) match_residual(o, S, L->resid[i], L->id);
}

static void orient_steps(Orient *o, LoopScratch *S, Plan *p, Step **steps, int n, int loop, bool sub) {
  Model *m = p->m;
  for (int i = 0; i < n; i++) {
    Step *s = steps[i];
    switch (s->kind) {
    case ST_ASSIGN: case ST_SOLVE1:
      if (s->rel < 0) break;
      use_rel(o, s->rel, loop, sub);
      set_by(o, var_rep(m, s->var), s->rel);
      if (s->kind == ST_SOLVE1) o->rel_numeric[s->rel] = true;
      break;
    case ST_METHOD: {
      FRel *rel = &m->rels.data[s->rel];
      use_rel(o, s->rel, loop, sub);
      for (int k = 0; k < rel->meth->nouts; k++) set_by(o, var_rep(m, rel->meth->outs[k]), s->rel);
      for (int k = 0; k < s->nsubplans; k++) {
        Plan *sp = p->subplans.data[s->subplans[k]];
        orient_steps(o, S, sp, sp->steps.data, sp->steps.len, loop, true);
      }
      break;
    }
    case ST_LOOP: orient_loop(o, S, p, s->loop, sub); break;
    }
  }
}

Orient *plan_orient(Plan *p) {
  Model *m = p->m;
  Orient *o = xalloc(sizeof *o);
  int nv = m->vars.len, nr = m->rels.len;
  o->p = p;
  o->g = graph_build(m, m->kind != TASK_TRANSIENT);
  o->by = xalloc(sizeof(int) * (size_t)(nv + 1));
  o->loop_of_var = xalloc(sizeof(int) * (size_t)(nv + 1));
  o->loop_of_rel = xalloc(sizeof(int) * (size_t)(nr + 1));
  o->rel_used = xalloc((size_t)nr + 1);
  o->rel_sub = xalloc((size_t)nr + 1);
  o->rel_numeric = xalloc((size_t)nr + 1);
  o->var_used = xalloc((size_t)nv + 1);
  o->tear = xalloc((size_t)nv + 1);
  o->input = xalloc((size_t)nv + 1);
  o->goal = xalloc((size_t)nv + 1);
  for (int v = 0; v < nv; v++) {
    o->by[v] = -1;
    o->input[v] = var_rep(m, v) == v && p->is_input && p->is_input[v];
  }
  for (int i = 0; i < m->nfinds; i++) o->goal[var_rep(m, m->finds[i])] = true;
  o->derived = derived_givens(m);
  o->state = xalloc((size_t)nv + 1);
  for (int i = 0; i < p->nstates; i++) o->state[p->states[i]] = true;
  LoopScratch S = {0};
  S.rel_seen = xalloc(sizeof(int) * (size_t)(nr + 1));
  S.prev_rel = xalloc(sizeof(int) * (size_t)(nr + 1));
  S.prev_var = xalloc(sizeof(int) * (size_t)(nr + 1));
  S.queue = xalloc(sizeof(int) * (size_t)(nr + 1));
  S.var_seen = xalloc(sizeof(int) * (size_t)(nv + 1));
  orient_steps(o, &S, p, p->steps.data, p->steps.len, 0, false);
  for (int i = 0; i < m->nfinds; i++) o->var_used[var_rep(m, m->finds[i])] = true;
  return o;
}
