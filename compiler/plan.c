/*
 * plan.c — which relation computes each variable, in which order.
 *
 *  1. value propagation (structural synthesis): a worklist fires every
 *     equation with one unknown it can be solved for, every method whose
 *     inputs are known, every method with subtasks whose subtasks plan;
 *  2. the rest is matched (Hopcroft–Karp) and split into strongly connected
 *     blocks (Tarjan); a block of one is a step, a larger one an algebraic
 *     loop, torn greedily so that the solver iterates on few unknowns;
 *  3. pruning backwards from the goals.
 * A goal that stays unknown is a structural diagnosis, with file:line.
 */
#include "explain.h"
#include "index.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct Planner {
  Model *m;
  Graph *g;
  Plan *p;
  bool *known;
  bool *fired;
  bool *excluded;   /* relations that may not fire (inside a subtask: the method itself) */
  int *count;       /* EQ: unknown vars; METHOD: unknown inputs */
  int *queue, qhead, qtail;
  bool *queued;
  VEC(int) pending_subs;  /* methods with subtasks whose inputs are known */
  StepVec *steps;
  int *computed_by; /* var → rel, -1 input */
  int *rel_local;   /* make_loop: relation → its index in the block, else -1 */
  int *var_mark;    /* whole_loop: var → the id of the loop it is in */
} Planner;

static Step *new_step(StepKind kind, int rel, int var) {
  Step *s = xalloc(sizeof *s);
  s->kind = kind; s->rel = rel; s->var = var;
  return s;
}

/* ---- propagation -------------------------------------------------------------------- */
static void enqueue(Planner *P, int r) {
  if (P->queued[r] || P->fired[r] || P->excluded[r]) return;
  P->queued[r] = true;
  P->queue[P->qtail++ % (P->g->nrels + 1)] = r;
}

static void set_known(Planner *P, int v, bool wake) {
  if (P->known[v]) return;
  P->known[v] = true;
  Graph *g = P->g;
  for (int k = g->vr_start[v]; k < g->vr_start[v + 1]; k++) {
    int r = g->vr[k];
    FRel *rel = &P->m->rels.data[r];
    if (rel->kind == REL_METHOD) {
      bool as_input = false;
      for (int i = 0; i < g->rv[r].n; i++)
        if (g->rv[r].occ[i].var == v && !g->rv[r].occ[i].is_out) as_input = true;
      if (!as_input) continue;
      if (--P->count[r] == 0 && wake) enqueue(P, r);
    } else if (--P->count[r] <= 1 && wake) {
      enqueue(P, r);
    }
  }
}

static int only_unknown(Planner *P, int r, bool *solvable) {
  RelVars *rv = &P->g->rv[r];
  for (int i = 0; i < rv->n; i++)
    if (!P->known[rv->occ[i].var]) { *solvable = rv->occ[i].solvable; return rv->occ[i].var; }
  return -1;
}

static void fire_eq(Planner *P, int r, int v, bool wake) {
  FRel *rel = &P->m->rels.data[r];
  /* a dependent state (index.c) keeps its branch: from its last value */
  bool dep = P->m->index && v < P->m->index->nvars0 && P->m->index->is_dep[v];
  FExpr *x = (dep ? fx_solve_unique : fx_solve_for)(P->m, rel->lhs, rel->rhs, v);
  Step *s = new_step(x ? ST_ASSIGN : ST_SOLVE1, r, v);
  s->expr = x;
  s->how = x ? "symbolic" : "numeric";
  vec_push(P->steps, s);
  P->fired[r] = true;
  P->computed_by[v] = r;
  set_known(P, v, wake);
}

static bool method_has_unknown_out(Planner *P, int r) {
  FRel *rel = &P->m->rels.data[r];
  for (int i = 0; i < rel->meth->nouts; i++)
    if (!P->known[var_rep(P->m, rel->meth->outs[i])]) return true;
  return false;
}

static void fire_method(Planner *P, int r, Step *s, bool wake) {
  FRel *rel = &P->m->rels.data[r];
  if (!s) s = new_step(ST_METHOD, r, -1);
  s->how = "method";
  vec_push(P->steps, s);
  P->fired[r] = true;
  for (int i = 0; i < rel->meth->nouts; i++) {
    int v = var_rep(P->m, rel->meth->outs[i]);
    if (P->known[v]) continue;
    P->computed_by[v] = r;
    set_known(P, v, wake);
  }
}

static void propagate(Planner *P) {
  while (P->qhead < P->qtail) {
    int r = P->queue[P->qhead++ % (P->g->nrels + 1)];
    P->queued[r] = false;
    if (P->fired[r] || P->excluded[r]) continue;
    FRel *rel = &P->m->rels.data[r];
    if (rel->kind == REL_METHOD) {
      if (P->count[r] != 0 || !method_has_unknown_out(P, r)) continue;
      if (rel->meth->nsubs) { vec_push(&P->pending_subs, r); continue; }
      fire_method(P, r, NULL, true);
      continue;
    }
    if (P->count[r] != 1) continue;
    bool solvable = false;
    int v = only_unknown(P, r, &solvable);
    if (v >= 0 && solvable) fire_eq(P, r, v, true);
  }
}

/* ---- methods with subtasks ------------------------------------------------------------------ */
/* plan_with's modes: a subtask's plan (NULL when it fails), the task's
 * (a diagnosis when it fails), a try (NULL when it would be diagnosed) */
enum { PLAN_QUIET, PLAN_REPORT, PLAN_TRY };
static Plan *plan_with(Model *m, Graph *g, const bool *known, int exclude_rel, const int *goals,
                       int ngoals, int mode);

static bool try_subtasks(Planner *P) {
  bool progress = false;
  for (int i = 0; i < P->pending_subs.len; i++) {
    int r = P->pending_subs.data[i];
    if (P->fired[r] || !method_has_unknown_out(P, r)) continue;
    FRel *rel = &P->m->rels.data[r];
    Step *s = new_step(ST_METHOD, r, -1);
    s->nsubplans = rel->meth->nsubs;
    s->subplans = xalloc(sizeof(int) * (size_t)rel->meth->nsubs);
    bool ok = true;
    for (int k = 0; k < rel->meth->nsubs && ok; k++) {
      FSub *sub = &rel->meth->subs[k];
      bool *known = xalloc((size_t)P->g->nvars);
      memcpy(known, P->known, (size_t)P->g->nvars);
      for (int j = 0; j < sub->nins; j++) known[var_rep(P->m, sub->ins[j])] = true;
      int *goals = xalloc(sizeof(int) * (size_t)sub->nouts);
      for (int j = 0; j < sub->nouts; j++) goals[j] = var_rep(P->m, sub->outs[j]);
      Plan *sp = plan_with(P->m, P->g, known, r, goals, sub->nouts, PLAN_QUIET);
      if (!sp) { ok = false; break; }
      sp->sub_nins = sub->nins; sp->sub_ins = sub->ins;
      sp->sub_nouts = sub->nouts; sp->sub_outs = sub->outs;
      vec_push(&P->p->subplans, sp);
      s->subplans[k] = P->p->subplans.len - 1;
    }
    if (!ok) continue;
    fire_method(P, r, s, true);
    progress = true;
  }
  return progress;
}

/* ---- matching (Hopcroft–Karp) on what propagation left ------------------------------------- */
typedef struct Slot { int rel; int var; } Slot;   /* var: fixed output for method slots, else -1 */

typedef struct Match {
  VEC(Slot) slots;
  int *slot_var;    /* slot → var or -1 */
  int *var_slot;    /* var → slot or -1 */
  int *dist;
} Match;

static bool slot_can_take(Planner *P, Slot *s, Occ *o) {
  if (P->known[o->var]) return false;
  if (s->var >= 0) return o->var == s->var;
  return o->solvable && !o->is_out;
}

static bool hk_bfs(Planner *P, Match *M, int *q) {
  int n = M->slots.len, head = 0, tail = 0;
  bool found = false;
  for (int s = 0; s < n; s++) {
    if (M->slot_var[s] < 0) { M->dist[s] = 0; q[tail++] = s; }
    else M->dist[s] = -1;
  }
  while (head < tail) {
    int s = q[head++];
    RelVars *rv = &P->g->rv[M->slots.data[s].rel];
    for (int i = 0; i < rv->n; i++) {
      if (!slot_can_take(P, &M->slots.data[s], &rv->occ[i])) continue;
      int t = M->var_slot[rv->occ[i].var];
      if (t < 0) found = true;
      else if (M->dist[t] < 0) { M->dist[t] = M->dist[s] + 1; q[tail++] = t; }
    }
  }
  return found;
}

/* Augmenting path search from slot s0, iterative so that long chains do
 * not overflow the C stack. */
static bool hk_dfs(Planner *P, Match *M, int s0, int *stack_s, int *stack_i) {
  int top = 0;
  stack_s[0] = s0; stack_i[0] = 0;
  while (top >= 0) {
    int s = stack_s[top];
    RelVars *rv = &P->g->rv[M->slots.data[s].rel];
    bool advanced = false;
    while (stack_i[top] < rv->n) {
      Occ *o = &rv->occ[stack_i[top]++];
      if (!slot_can_take(P, &M->slots.data[s], o)) continue;
      int t = M->var_slot[o->var];
      if (t < 0) {   /* free var: flip the path */
        for (int k = top; k >= 0; k--) {
          int sk = stack_s[k];
          RelVars *rk = &P->g->rv[M->slots.data[sk].rel];
          int v = rk->occ[stack_i[k] - 1].var;
          M->slot_var[sk] = v;
          M->var_slot[v] = sk;
        }
        return true;
      }
      if (M->dist[t] == M->dist[s] + 1) {
        stack_s[++top] = t; stack_i[top] = 0;
        advanced = true;
        break;
      }
    }
    if (!advanced) { M->dist[s] = -1; top--; }
  }
  return false;
}

static Match *match_rest(Planner *P) {
  Match *M = xalloc(sizeof *M);
  Model *m = P->m;
  for (int r = 0; r < P->g->nrels; r++) {
    if (P->fired[r] || P->excluded[r]) continue;
    FRel *rel = &m->rels.data[r];
    if (rel->kind == REL_METHOD) {
      for (int i = 0; i < rel->meth->nouts; i++) {
        int v = var_rep(m, rel->meth->outs[i]);
        if (!P->known[v]) vec_push(&M->slots, ((Slot){r, v}));
      }
    } else if (P->count[r] > 0) {
      vec_push(&M->slots, ((Slot){r, -1}));
    }
  }
  int n = M->slots.len, nv = P->g->nvars;
  M->slot_var = xalloc(sizeof(int) * (size_t)(n + 1));
  M->var_slot = xalloc(sizeof(int) * (size_t)(nv + 1));
  M->dist = xalloc(sizeof(int) * (size_t)(n + 1));
  for (int s = 0; s < n; s++) M->slot_var[s] = -1;
  for (int v = 0; v < nv; v++) M->var_slot[v] = -1;
  int *q = xalloc(sizeof(int) * (size_t)(n + 1));
  int *ss = xalloc(sizeof(int) * (size_t)(n + 1)), *si = xalloc(sizeof(int) * (size_t)(n + 1));
  while (hk_bfs(P, M, q))
    for (int s = 0; s < n; s++)
      if (M->slot_var[s] < 0) hk_dfs(P, M, s, ss, si);
  xfree(q); xfree(ss); xfree(si);
  return M;
}

/* Scratch of planning, given back when a plan is made (xfree: the big
 * arrays of a big model; the small ones stay in the arena). */
static void match_free(Match *M) {
  if (!M) return;
  xfree(M->slots.data); xfree(M->slot_var); xfree(M->var_slot); xfree(M->dist);
}

/* ---- blocks (Tarjan, iterative) ---------------------------------------------------------- */
typedef struct Blocks {
  int *order;       /* slots, block by block, dependencies first */
  int *start;       /* block b = order[start[b] .. start[b+1]) */
  int nblocks;
} Blocks;

/* The k-th successor of slot s: the slot matched to a var the relation
 * needs; method slots of one relation also point at each other. */
static int slot_succ(Planner *P, Match *M, int s, int k, int *method_next) {
  Slot *sl = &M->slots.data[s];
  RelVars *rv = &P->g->rv[sl->rel];
  if (k < rv->n) {
    Occ *o = &rv->occ[k];
    if (P->known[o->var] || o->var == M->slot_var[s]) return -1;
    if (o->is_out) return -1;
    return M->var_slot[o->var];
  }
  if (k == rv->n && method_next[s] >= 0) return method_next[s];
  return -2;   /* no more */
}

static Blocks *tarjan(Planner *P, Match *M) {
  int n = M->slots.len;
  Blocks *B = xalloc(sizeof *B);
  B->order = xalloc(sizeof(int) * (size_t)(n + 1));
  B->start = xalloc(sizeof(int) * (size_t)(n + 2));
  int *index = xalloc(sizeof(int) * (size_t)(n + 1)), *low = xalloc(sizeof(int) * (size_t)(n + 1));
  bool *on = xalloc((size_t)(n + 1));
  int *stack = xalloc(sizeof(int) * (size_t)(n + 1)), sp = 0;
  int *cs = xalloc(sizeof(int) * (size_t)(n + 1)), *ck = xalloc(sizeof(int) * (size_t)(n + 1));
  int *method_next = xalloc(sizeof(int) * (size_t)(n + 1));
  for (int s = 0; s < n; s++) { index[s] = -1; method_next[s] = -1; }
  /* ring of the slots of each method */
  for (int s = 0; s < n; s++) {
    if (M->slots.data[s].var < 0 || method_next[s] >= 0) continue;
    int first = s, prev = s;
    for (int t = s + 1; t < n && M->slots.data[t].rel == M->slots.data[s].rel; t++) { method_next[prev] = t; prev = t; }
    if (prev != first) method_next[prev] = first;
  }
  int counter = 0, out = 0;
  for (int root = 0; root < n; root++) {
    if (index[root] >= 0 || M->slot_var[root] < 0) continue;
    int top = 0;
    cs[0] = root; ck[0] = 0;
    index[root] = low[root] = counter++;
    stack[sp++] = root; on[root] = true;
    while (top >= 0) {
      int s = cs[top];
      int t = slot_succ(P, M, s, ck[top]++, method_next);
      if (t == -2) {   /* s finished */
        if (low[s] == index[s]) {
          B->start[B->nblocks++] = out;
          int w;
          do { w = stack[--sp]; on[w] = false; B->order[out++] = w; } while (w != s);
        }
        top--;
        if (top >= 0) { int u = cs[top]; if (low[s] < low[u]) low[u] = low[s]; }
        continue;
      }
      if (t < 0 || M->slot_var[t] < 0) continue;
      if (index[t] < 0) {
        index[t] = low[t] = counter++;
        stack[sp++] = t; on[t] = true;
        cs[++top] = t; ck[top] = 0;
      } else if (on[t] && index[t] < low[s]) {
        low[s] = index[t];
      }
    }
  }
  B->start[B->nblocks] = out;
  xfree(index); xfree(low); xfree(on); xfree(stack); xfree(cs); xfree(ck); xfree(method_next);
  return B;
}

/* ---- loops: greedy tearing inside a block ------------------------------------------------- */
static int tear_score(Planner *P, int v) {
  Graph *g = P->g;
  int occ = g->vr_start[v + 1] - g->vr_start[v];
  return (P->m->vars.data[v].start ? 1 << 20 : 0) + occ;
}

static int cmp_score_desc(const void *a, const void *b) {
  const int *x = a, *y = b;
  return y[1] != x[1] ? y[1] - x[1] : x[0] - y[0];
}

/* A variable of the block being torn became known: wake the block's
 * relations that hold it (worklist, so that a long chain is linear). */
typedef struct Tearing {
  int *rels, nrels;
  int *nunk;          /* per local relation: unknowns (a method: unknown inputs) */
  int *work, head, tail;
  bool *queued, *used;
} Tearing;

static void tear_push(Tearing *T, int i) {
  if (T->queued[i] || T->used[i]) return;
  T->queued[i] = true;
  T->work[T->tail++ % (T->nrels + 1)] = i;
}

static void tear_known(Planner *P, Tearing *T, int v) {
  Graph *g = P->g;
  for (int k = g->vr_start[v]; k < g->vr_start[v + 1]; k++) {
    int r = g->vr[k], i = P->rel_local[r];
    if (i < 0 || T->used[i]) continue;
    if (P->m->rels.data[r].kind == REL_METHOD) {
      RelVars *rv = &g->rv[r];
      bool input = false;
      for (int j = 0; j < rv->n; j++) input |= rv->occ[j].var == v && !rv->occ[j].is_out;
      if (input && --T->nunk[i] == 0) tear_push(T, i);
    } else if (--T->nunk[i] <= 1) {
      tear_push(T, i);
    }
  }
}

/* Wegstein iterates x = G(x): each residual relation must be solvable
 * (symbolically) for a tear of its own, or be a method's torn output. */
static bool pair_for_wegstein(Model *m, Loop *L) {
  bool *taken = xalloc((size_t)L->ntears + 1);
  L->wtear = xalloc(sizeof(int) * (size_t)(L->nresid + 1));
  L->wexpr = xalloc(sizeof(FExpr *) * (size_t)(L->nresid + 1));
  for (int i = 0; i < L->nresid; i++) {
    L->wtear[i] = -1;
    FRel *rel = &m->rels.data[L->resid[i]];
    for (int j = 0; j < L->ntears && L->wtear[i] < 0; j++) {
      if (taken[j]) continue;
      if (L->resid_var[i] >= 0) {
        if (L->tears[j] == L->resid_var[i]) L->wtear[i] = j;
        continue;
      }
      FExpr *x = fx_solve_for(m, rel->lhs, rel->rhs, L->tears[j]);
      if (x) { L->wtear[i] = j; L->wexpr[i] = x; }
    }
    if (L->wtear[i] < 0) { L->wtear = NULL; L->wexpr = NULL; return false; }
    taken[L->wtear[i]] = true;
  }
  return true;
}

/* A big block is solved whole, by sparse Newton (or KINSOL with KLU, when
 * the task says `loops = kinsol`) on all its unknowns (with the structure of
 * its Jacobian): tearing it greedily computes the block's
 * variables one from another along chains, and rounding errors grow along a
 * chain (a tridiagonal block of n unknowns torn to one amplifies them like
 * 3^n).  NULL when the block does not have that form (a method with an output
 * outside the block). */
#define WHOLE_BLOCK 64

static Step *whole_loop(Planner *P, Loop *L, int *rels, int nrels, int *vars, int nvars, bool kinsol) {
  Model *m = P->m;
  if (!P->var_mark) P->var_mark = xalloc(sizeof(int) * (size_t)(P->g->nvars + 1));
  for (int i = 0; i < nvars; i++) P->var_mark[vars[i]] = L->id;
  VEC(Step *) inner = {0};
  VEC(int) resid = {0}, resid_var = {0};
  for (int i = 0; i < nrels; i++) {
    FRel *rel = &m->rels.data[rels[i]];
    if (rel->kind != REL_METHOD) { vec_push(&resid, rels[i]); vec_push(&resid_var, -1); continue; }
    if (rel->meth->nsubs) return NULL;
    for (int k = 0; k < rel->meth->nouts; k++) {
      int v = var_rep(m, rel->meth->outs[k]);
      if (P->var_mark[v] != L->id) return NULL;
      vec_push(&resid, rels[i]); vec_push(&resid_var, v);   /* residual: V[v] - the method's value */
    }
    Step *s = new_step(ST_METHOD, rels[i], -1);
    s->how = "method";
    vec_push(&inner, s);
  }
  if (resid.len != nvars) return NULL;
  L->tears = xalloc(sizeof(int) * (size_t)nvars);
  memcpy(L->tears, vars, sizeof(int) * (size_t)nvars);
  L->ntears = nvars;
  L->inner = inner.data; L->ninner = inner.len;
  L->resid = resid.data; L->resid_var = resid_var.data; L->nresid = resid.len;
  L->solver = kinsol ? "kinsol (sparse, KLU)" : "sparse";
  L->whole = true;
  for (int i = 0; i < nvars; i++) { P->known[vars[i]] = true; P->computed_by[vars[i]] = -2; }
  Step *s = new_step(ST_LOOP, -1, -1);
  s->loop = L;
  s->how = L->solver;
  return s;
}

/* An expression holding a root (sqrt, a non-integer power): a function
 * whose domain ends at 0. */
static bool holds_root(const FExpr *e) {
  if (!e) return false;
  if (e->kind == FX_CALL && e->id == FN_SQRT) return true;
  if (e->kind == FX_BINARY && e->op == OP_POW && !(e->b->kind == FX_NUM && e->b->num == floor(e->b->num))) return true;
  if (holds_root(e->a) || holds_root(e->b) || holds_root(fx_cond(e))) return true;
  for (int i = 0; i < e->nargs; i++)
    if (holds_root(e->args[i])) return true;
  return false;
}

/* A static or steady loop of several tears with roots along its chains (a
 * network of orifices torn) is solved whole instead: the torn residual
 * composes squares and roots node after node, and its Jacobian is
 * ill-conditioned far from the answer (random networks: a torn 13-node
 * mesh solved 13 of 20 draws, whole 20 of 20).  A transient's loops stay
 * torn: they are solved at every step, from the last solution. */
static bool rooted_chains(Planner *P, Loop *L) {
  if (P->m->kind == TASK_TRANSIENT || L->ntears < 2) return false;
  for (int i = 0; i < L->ninner; i++)
    if (L->inner[i]->kind == ST_ASSIGN && holds_root(L->inner[i]->expr)) return true;
  return false;
}

static Step *make_loop(Planner *P, int *rels, int nrels, int *vars, int nvars) {
  Model *m = P->m;
  Loop *L = xalloc(sizeof *L);
  L->id = ++P->p->nloops;
  L->vars = vars; L->nvars = nvars;
  const char *want = m->loop_solver;
  bool kinsol = want && strcmp(want, "kinsol") == 0;
  if (want && strcmp(want, "sparse") == 0) want = NULL;   /* sparse when the block allows it */
  if ((!want && (m->loop_solver || nvars >= WHOLE_BLOCK)) || (kinsol && nvars >= WHOLE_BLOCK)) {
    Step *whole = whole_loop(P, L, rels, nrels, vars, nvars, kinsol);
    if (whole) return whole;
  }
  VEC(Step *) inner = {0};
  VEC(int) tears = {0}, resid = {0}, resid_var = {0};
  bool *used = xalloc((size_t)nrels);
  /* candidates for tearing, best first */
  int *cand = xalloc(sizeof(int) * 2 * (size_t)nvars);
  for (int i = 0; i < nvars; i++) { cand[2 * i] = vars[i]; cand[2 * i + 1] = tear_score(P, vars[i]); }
  qsort(cand, (size_t)nvars, 2 * sizeof(int), cmp_score_desc);
  int next_cand = 0, nknown = 0;
  if (!P->rel_local) {
    P->rel_local = xalloc(sizeof(int) * (size_t)(P->g->nrels + 1));
    for (int r = 0; r < P->g->nrels; r++) P->rel_local[r] = -1;
  }
  Tearing T = {rels, nrels, xalloc(sizeof(int) * (size_t)nrels), xalloc(sizeof(int) * (size_t)(nrels + 1)),
               0, 0, xalloc((size_t)nrels), used};
  for (int i = 0; i < nrels; i++) {
    P->rel_local[rels[i]] = i;
    RelVars *rv = &P->g->rv[rels[i]];
    bool method = m->rels.data[rels[i]].kind == REL_METHOD;
    for (int k = 0; k < rv->n; k++)
      if (!P->known[rv->occ[k].var] && !(method && rv->occ[k].is_out)) T.nunk[i]++;
    if (method ? T.nunk[i] == 0 : T.nunk[i] <= 1) tear_push(&T, i);
  }
  for (;;) {
    while (T.head < T.tail) {   /* propagate inside the block */
      int i = T.work[T.head++ % (nrels + 1)];
      T.queued[i] = false;
      if (used[i]) continue;
      int r = rels[i];
      FRel *rel = &m->rels.data[r];
      RelVars *rv = &P->g->rv[r];
      if (rel->kind == REL_METHOD) {
        if (T.nunk[i] != 0) continue;
        Step *s = new_step(ST_METHOD, r, -1);
        s->how = "method";
        vec_push(&inner, s);
        used[i] = true;
        for (int k = 0; k < rel->meth->nouts; k++) {
          int v = var_rep(m, rel->meth->outs[k]);
          if (P->known[v]) { vec_push(&resid, r); vec_push(&resid_var, v); }
          else { P->known[v] = true; P->computed_by[v] = r; nknown++; tear_known(P, &T, v); }
        }
        continue;
      }
      if (T.nunk[i] != 1) continue;
      int unknown = -1;
      for (int k = 0; k < rv->n; k++)
        if (!P->known[rv->occ[k].var]) unknown = rv->occ[k].var;
      FExpr *x = unknown >= 0 ? fx_solve_for(m, rel->lhs, rel->rhs, unknown) : NULL;
      if (!x) continue;
      Step *s = new_step(ST_ASSIGN, r, unknown);
      s->expr = x; s->how = "symbolic";
      vec_push(&inner, s);
      used[i] = true;
      P->known[unknown] = true; P->computed_by[unknown] = r; nknown++;
      tear_known(P, &T, unknown);
    }
    if (nknown == nvars) break;
    while (P->known[cand[2 * next_cand]]) next_cand++;
    int t = cand[2 * next_cand];
    vec_push(&tears, t);
    P->known[t] = true; P->computed_by[t] = -2; nknown++;
    tear_known(P, &T, t);
  }
  for (int i = 0; i < nrels; i++) P->rel_local[rels[i]] = -1;
  for (int i = 0; i < nrels; i++)
    if (!used[i]) { vec_push(&resid, rels[i]); vec_push(&resid_var, -1); }
  if (resid.len != tears.len)
    error_at(m->rels.data[rels[0]].pos, "internal error: loop %d has %d tear variables but %d residuals",
             L->id, tears.len, resid.len);
  L->tears = tears.data; L->ntears = tears.len;
  L->inner = inner.data; L->ninner = inner.len;
  L->resid = resid.data; L->resid_var = resid_var.data; L->nresid = resid.len;
  if (!want && rooted_chains(P, L)) {
    Step *whole = whole_loop(P, L, rels, nrels, vars, nvars, false);
    if (whole) return whole;
  }
  L->solver = want ? want : L->ntears > 40 ? "kinsol" : "newton";
  if (want && strcmp(want, "wegstein") == 0 && !pair_for_wegstein(m, L))
    L->solver = "newton";   /* no fixed-point form: explain.c says so */
  Step *s = new_step(ST_LOOP, -1, -1);
  s->loop = L;
  s->how = L->solver;
  return s;
}

/* Solve the blocks in order; a block that needs an undetermined variable is
 * skipped (the diagnosis reports it if a goal needs it). */
static void solve_blocks(Planner *P, Match *M, Blocks *B) {
  Model *m = P->m;
  int *block_of = xalloc(sizeof(int) * (size_t)(M->slots.len + 1));
  for (int b = 0; b < B->nblocks; b++)
    for (int k = B->start[b]; k < B->start[b + 1]; k++) block_of[B->order[k]] = b;
  VEC(int) rels = {0};   /* of one block; make_loop gets copies */
  VEC(int) vars = {0};
  for (int b = 0; b < B->nblocks; b++) {
    int lo = B->start[b], hi = B->start[b + 1];
    rels.len = vars.len = 0;
    bool ready = true;
    for (int k = lo; k < hi; k++) {
      int s = B->order[k];
      vec_push(&vars, M->slot_var[s]);
      int r = M->slots.data[s].rel;
      if (rels.len == 0 || rels.data[rels.len - 1] != r) vec_push(&rels, r);
    }
    /* every other variable of the block's relations must be known now */
    for (int i = 0; i < rels.len && ready; i++) {
      RelVars *rv = &P->g->rv[rels.data[i]];
      for (int k = 0; k < rv->n && ready; k++) {
        int v = rv->occ[k].var;
        if (P->known[v]) continue;
        int s = M->var_slot[v];
        if (s < 0 || block_of[s] != b) ready = false;
      }
    }
    if (!ready) continue;
    int r0 = rels.data[0];
    if (rels.len == 1 && m->rels.data[r0].kind == REL_METHOD) {
      if (m->rels.data[r0].meth->nsubs) { vec_push(&P->pending_subs, r0); continue; }
      fire_method(P, r0, NULL, false);
    } else if (rels.len == 1 && vars.len == 1) {
      fire_eq(P, r0, vars.data[0], false);
    } else {
      int *lr = xalloc(sizeof(int) * (size_t)rels.len), *lv = xalloc(sizeof(int) * (size_t)vars.len);
      memcpy(lr, rels.data, sizeof(int) * (size_t)rels.len);
      memcpy(lv, vars.data, sizeof(int) * (size_t)vars.len);
      Step *s = make_loop(P, lr, rels.len, lv, vars.len);
      for (int i = 0; i < rels.len; i++) P->fired[rels.data[i]] = true;
      vec_push(P->steps, s);
      /* make_loop marked the vars known without waking relations */
      for (int i = 0; i < vars.len; i++) { P->known[vars.data[i]] = false; set_known(P, vars.data[i], false); }
    }
  }
  xfree(block_of); xfree(rels.data); xfree(vars.data);
}

/* ---- pruning -------------------------------------------------------------------------------- */
static void mark_rel_inputs(Planner *P, int r, bool *needed) {
  RelVars *rv = &P->g->rv[r];
  for (int k = 0; k < rv->n; k++)
    if (!rv->occ[k].is_out) needed[rv->occ[k].var] = true;
}

static bool step_needed(Planner *P, Step *s, bool *needed) {
  Model *m = P->m;
  switch (s->kind) {
  case ST_ASSIGN: case ST_SOLVE1: return needed[s->var];
  case ST_METHOD: {
    FRel *rel = &m->rels.data[s->rel];
    for (int i = 0; i < rel->meth->nouts; i++)
      if (needed[var_rep(m, rel->meth->outs[i])]) return true;
    return false;
  }
  case ST_LOOP:
    for (int i = 0; i < s->loop->nvars; i++)
      if (needed[s->loop->vars[i]]) return true;
    return false;
  }
  return false;
}

static void prune(Planner *P, const int *goals, int ngoals) {
  StepVec *steps = P->steps;
  bool *needed = xalloc((size_t)P->g->nvars + 1);
  for (int i = 0; i < ngoals; i++) needed[goals[i]] = true;
  int keep = 0;
  bool *kept = xalloc((size_t)steps->len + 1);
  for (int i = steps->len - 1; i >= 0; i--) {
    Step *s = steps->data[i];
    if (!step_needed(P, s, needed)) continue;
    kept[i] = true; keep++;
    if (s->kind == ST_LOOP) {
      for (int k = 0; k < s->loop->ninner; k++) mark_rel_inputs(P, s->loop->inner[k]->rel, needed);
      for (int k = 0; k < s->loop->nresid; k++) mark_rel_inputs(P, s->loop->resid[k], needed);
    } else if (s->rel >= 0) {
      mark_rel_inputs(P, s->rel, needed);
      /* a subtask reads what was known when its method fired */
      for (int k = 0; k < s->nsubplans; k++) {
        Plan *sp = P->p->subplans.data[s->subplans[k]];
        for (int j = 0; j < sp->steps.len; j++)
          if (sp->steps.data[j]->rel >= 0) mark_rel_inputs(P, sp->steps.data[j]->rel, needed);
      }
    } else if (s->expr) {
      /* a given or held value: its expression holds no variables */
    }
  }
  int j = 0;
  for (int i = 0; i < steps->len; i++)
    if (kept[i]) steps->data[j++] = steps->data[i];
  P->p->nrels_pruned = steps->len - j;
  steps->len = j;
  (void)keep;
}

/* ---- diagnosis ---------------------------------------------------------------------------------- */
/* The report itself is diagnose.c's: hand it what the planner knows, with a
 * fresh matching of what is left (propagation may have moved on since the
 * last one), and the equation that cannot hold as well (or -1). */
static void diagnose_with(Planner *P, const int *goals, int ngoals, int unused_rel) {
  Match *M = match_rest(P);
  int n = M->slots.len;
  int *rel = xalloc(sizeof(int) * (size_t)(n + 1)), *fix = xalloc(sizeof(int) * (size_t)(n + 1));
  for (int s = 0; s < n; s++) { rel[s] = M->slots.data[s].rel; fix[s] = M->slots.data[s].var; }
  DiagInput d = {P->m, P->g, P->p, P->known, P->fired, P->excluded, P->computed_by, goals, ngoals,
                 n, rel, fix, M->slot_var, M->var_slot, unused_rel};
  diagnose_report(&d);
}

static void diagnose(Planner *P, Match *M, const int *goals, int ngoals) {
  (void)M;
  diagnose_with(P, goals, ngoals, -1);
}

/* An equation whose variables are all known but that the plan never used
 * would be silently violated: an over-determined task. */
static int unused_rel(Planner *P) {
  Model *m = P->m;
  for (int r = 0; r < P->g->nrels; r++) {
    if (P->fired[r] || P->excluded[r]) continue;
    /* a method whose outputs all come from elsewhere would be left out unseen */
    if (m->rels.data[r].kind == REL_METHOD && !method_has_unknown_out(P, r) && m->rels.data[r].meth->nouts > 0) return r;
    /* implied: der(x) = y with x given made y a given too (derive_givens) */
    if (m->rels.data[r].kind != REL_EQ || m->rels.data[r].implied) continue;
    RelVars *rv = &P->g->rv[r];
    bool all_known = rv->n > 0;
    for (int k = 0; k < rv->n; k++) all_known &= P->known[rv->occ[k].var];
    if (all_known) return r;
  }
  return -1;
}

static void check_unused(Planner *P, const int *goals, int ngoals) {
  int r = unused_rel(P);
  if (r >= 0) diagnose_with(P, goals, ngoals, r);
}

/* ---- driver ------------------------------------------------------------------------------------- */
static Planner *new_planner(Model *m, Graph *g, Plan *p, const bool *known, int exclude_rel) {
  Planner *P = xalloc(sizeof *P);
  int nv = g->nvars, nr = g->nrels;
  P->m = m; P->g = g; P->p = p;
  P->known = xalloc((size_t)nv + 1);
  P->fired = xalloc((size_t)nr + 1);
  P->excluded = xalloc((size_t)nr + 1);
  P->queued = xalloc((size_t)nr + 1);
  P->count = xalloc(sizeof(int) * (size_t)(nr + 1));
  P->queue = xalloc(sizeof(int) * (size_t)(nr + 1));
  P->computed_by = xalloc(sizeof(int) * (size_t)(nv + 1));
  P->steps = &p->steps;
  for (int v = 0; v < nv; v++) P->computed_by[v] = -1;
  if (exclude_rel >= 0) P->excluded[exclude_rel] = true;
  for (int r = 0; r < nr; r++) {
    RelVars *rv = &g->rv[r];
    bool method = m->rels.data[r].kind == REL_METHOD;
    for (int k = 0; k < rv->n; k++)
      if (!(method && rv->occ[k].is_out)) P->count[r]++;
  }
  for (int v = 0; v < nv; v++)
    if (known[v]) set_known(P, v, false);
  for (int r = 0; r < nr; r++) {
    bool method = m->rels.data[r].kind == REL_METHOD;
    if (method ? P->count[r] == 0 : P->count[r] <= 1) enqueue(P, r);
  }
  return P;
}

/* P's arrays but known (the plan keeps it) */
static void planner_free(Planner *P) {
  xfree(P->fired); xfree(P->excluded); xfree(P->queued); xfree(P->count); xfree(P->queue);
  xfree(P->computed_by); xfree(P->rel_local); xfree(P->var_mark); xfree(P->pending_subs.data);
}

static bool all_known(Planner *P, const int *goals, int ngoals) {
  for (int i = 0; i < ngoals; i++)
    if (!P->known[goals[i]]) return false;
  return true;
}

static Plan *plan_with(Model *m, Graph *g, const bool *known, int exclude_rel, const int *goals,
                       int ngoals, int mode) {
  bool report = mode == PLAN_REPORT;
  Plan *p = xalloc(sizeof *p);
  p->m = m;
  p->is_input = xalloc((size_t)g->nvars + 1);
  memcpy(p->is_input, known, (size_t)g->nvars);
  Planner *P = new_planner(m, g, p, known, exclude_rel);
  Match *M = NULL;
  for (int round = 0; round < 4 && !all_known(P, goals, ngoals); round++) {
    propagate(P);
    while (try_subtasks(P)) propagate(P);
    if (all_known(P, goals, ngoals)) break;
    match_free(M);
    M = match_rest(P);
    Blocks *B = tarjan(P, M);
    int before = p->steps.len;
    solve_blocks(P, M, B);
    xfree(B->order); xfree(B->start);
    propagate(P);
    while (try_subtasks(P)) propagate(P);
    if (p->steps.len == before) break;
  }
  if (!all_known(P, goals, ngoals) || (mode == PLAN_TRY && unused_rel(P) >= 0)) {
    if (!report) { match_free(M); planner_free(P); xfree(P->known); return NULL; }
    if (!M) M = match_rest(P);
    diagnose(P, M, goals, ngoals);
  }
  if (report) check_unused(P, goals, ngoals);
  int before = p->steps.len;
  prune(P, goals, ngoals);
  p->nrels_used = before - p->nrels_pruned;
  p->known = P->known;
  match_free(M);
  planner_free(P);
  return p;
}

/* ---- the task's knowns and goals ----------------------------------------------------------------- */
static bool is_state(Model *m, int v) { return var_rep(m, v) == v && m->vars.data[v].der >= 0; }

/* steady: a state moves when its derivative follows from the given
 * velocities (directly or through kinematic relations); it is held at its
 * start value and its derivative is computed.  Every other der is 0. */
static bool *steady_moving(Model *m, Graph *g, const bool *given) {
  bool *moving = xalloc((size_t)g->nvars + 1);
  bool *known = xalloc((size_t)g->nvars + 1);
  memcpy(known, given, (size_t)g->nvars);
  for (bool changed = true; changed;) {
    changed = false;
    Plan scratch = {0};
    scratch.m = m;
    Planner *P = new_planner(m, g, &scratch, known, -1);
    propagate(P);
    for (int v = 0; v < g->nvars; v++) {
      if (!is_state(m, v) || moving[v]) continue;
      int d = var_rep(m, m->vars.data[v].der);
      if (P->known[d]) { moving[v] = true; known[v] = true; changed = true; }
    }
    planner_free(P); xfree(P->known); xfree(scratch.steps.data);
  }
  return moving;
}

static Step *value_step(int var, FExpr *e, const char *how) {
  Step *s = new_step(ST_ASSIGN, -1, var);
  s->expr = e; s->how = how;
  return s;
}

/* x given as a signal and der(x) = y: y is the signal's derivative, given
 * too (and so on: der(y) = z ...), so that a task may give an angle and
 * still find what depends on its velocity and acceleration. */
static void derive_givens(Model *m) {
  for (bool changed = true; changed;) {
    changed = false;
    for (int r = 0; r < m->rels.len; r++) {
      FRel *rel = &m->rels.data[r];
      if (rel->kind != REL_EQ || rel->implied || rel->lhs->kind != FX_VAR || rel->rhs->kind != FX_VAR) continue;
      int a = var_rep(m, rel->lhs->id), b = var_rep(m, rel->rhs->id);
      int d = m->vars.data[a].der_of >= 0 ? a : m->vars.data[b].der_of >= 0 ? b : -1;
      if (d < 0) continue;
      int x = var_rep(m, m->vars.data[d].der_of), y = d == a ? b : a;
      if (!m->vars.data[x].given || m->vars.data[y].given || m->vars.data[y].der_of >= 0) continue;
      FExpr *dx = fx_time_derivative(m, m->vars.data[x].given);
      if (!dx) continue;
      m->vars.data[y].given = dx;
      rel->implied = true;
      changed = true;
    }
  }
}

static Plan *plan_task_as(Model *m, int mode) {
  bool transient = m->kind == TASK_TRANSIENT;
  if (transient) derive_givens(m);
  Graph *g = graph_build(m, !transient);
  int nv = g->nvars;
  bool *known = xalloc((size_t)nv + 1);
  VEC(Step *) pre_steps = {0};
  VEC(int) goals = {0};
  VEC(int) states = {0};
  for (int v = 0; v < nv; v++)
    if (var_rep(m, v) == v && m->vars.data[v].given) {
      known[v] = true;
      vec_push(&pre_steps, value_step(v, m->vars.data[v].given, "given"));
    }
  bool *moving = m->kind == TASK_STEADY ? steady_moving(m, g, known) : NULL;
  for (int v = 0; v < nv; v++) {
    if (!is_state(m, v)) continue;
    int d = var_rep(m, m->vars.data[v].der);
    if (moving && moving[v] && m->vars.data[v].given) continue;   /* steady: held at its given value, moving */
    if (m->vars.data[v].given) {   /* a given coordinate: its derivative is the signal's */
      FExpr *dd = fx_time_derivative(m, m->vars.data[v].given);
      if (!dd) error_at(m->vars.data[v].pos, "der(%s) is needed, but its given value cannot be differentiated in time", m->vars.data[v].name);
      known[d] = true;
      vec_push(&pre_steps, value_step(d, dd, "derivative of the given signal"));
      continue;
    }
    if (transient) {
      known[v] = true;
      vec_push(&states, v);
      vec_push(&goals, d);
    } else if (moving && moving[v]) {
      known[v] = true;
      FExpr *start = m->vars.data[v].start ? m->vars.data[v].start : fx_num(0, m->vars.data[v].pos);
      vec_push(&pre_steps, value_step(v, start, "held at its start value (steady motion)"));
    } else {
      known[d] = true;
      vec_push(&pre_steps, value_step(d, fx_num(0, m->vars.data[v].pos), transient ? "" : m->kind == TASK_STEADY ? "steady: der = 0" : "static: der = 0"));
    }
  }
  for (int i = 0; i < m->nfinds; i++) vec_push(&goals, var_rep(m, m->finds[i]));
  for (int i = 0; i < m->nextra_goals; i++) vec_push(&goals, var_rep(m, m->extra_goals[i]));
  if (transient)   /* what sample() holds is computed at every evaluation (its memory reads it) */
    for (int i = 0; i < m->samples.len; i++) vec_push(&goals, var_rep(m, m->samples.data[i].var));
  Plan *p = plan_with(m, g, known, -1, goals.data, goals.len, mode);
  if (!p) { graph_free(g); return NULL; }
  /* the values known from the start come first */
  VEC(Step *) all = {0};
  for (int i = 0; i < pre_steps.len; i++) vec_push(&all, pre_steps.data[i]);
  for (int i = 0; i < p->steps.len; i++) vec_push(&all, p->steps.data[i]);
  xfree(p->steps.data);
  xfree(pre_steps.data); xfree(goals.data);
  p->steps.data = all.data; p->steps.len = all.len; p->steps.cap = all.cap;
  p->states = states.data; p->nstates = states.len;
  VEC(int) pre = {0};
  for (int v = 0; v < nv; v++)
    if (m->vars.data[v].uses_pre && transient) {
      int r = var_rep(m, v);
      bool dup = false;
      for (int k = 0; k < pre.len; k++) dup |= pre.data[k] == r;
      if (!dup) vec_push(&pre, r);
    }
  p->pre_vars = pre.data; p->npre = pre.len;
  graph_free(g);
  return p;
}


/* A transient task with constraints between states plans after index
 * reduction (index.c), which only runs when the task as written would be
 * diagnosed. */
Plan *plan_task(Model *m) {
  if (m->kind == TASK_TRANSIENT && !m->index) {
    Plan *p = plan_task_as(m, PLAN_TRY);
    if (p) return p;
    index_reduce(m);
  }
  return plan_task_as(m, PLAN_REPORT);
}
