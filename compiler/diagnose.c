/*
 * diagnose.c — why a task cannot be planned, in the modeller's terms.
 *
 * The planner stops with some goals unknown, or with an equation whose
 * variables are all known but that it never used.  It hands over what it
 * knew (explain.h: DiagInput): the known variables, the relations it fired
 * and a maximum matching of the relations left to the unknown variables.
 * The Dulmage–Mendelsohn decomposition of that matching splits the rest:
 *
 *  - under-determined: the variables reachable from an unmatched variable
 *    along alternating paths (variable → a relation that could compute it →
 *    the variable that relation is matched to → ...).  Each of them can be
 *    the one left free, so giving any one of them removes one missing
 *    relation: "give one of: a, b, c";
 *  - over-determined: the relations reachable the same way from an
 *    unmatched relation: more equations than unknowns; removing any one of
 *    them removes one conflict.
 *
 * For each goal the report follows its chain backwards: which relation
 * would compute it and which unknown inputs that relation still needs, down
 * to the free variables.  For an equation that cannot hold as well, the
 * conflict is the equation and everything that fixed its variables: the
 * relations that computed them, back to the givens (or to the states that
 * the integrator moves, for a transient task).
 */
#include "explain.h"

#include <stdlib.h>
#include <string.h>

#define MAX_LINES 12

typedef struct D {
  const DiagInput *in;
  Model *m;
  Graph *g;
  int *eq_slot;         /* relation → its slot (equations), -1 */
  int *first_slot;      /* relation → first of its slots (methods), -1 */
  int *slot_var, *var_slot;
  bool *under_var, *under_slot, *over_var, *over_slot;
  bool *is_goal;
} D;

static const char *vname(Model *m, int v) { return m->vars.data[var_rep(m, v)].name; }

static const char *rel_line(Model *m, int r) {
  FRel *rel = &m->rels.data[r];
  return xprintf("%s%s%s: %s", pos_str(rel->pos), *rel->owner ? " in " : "", rel->owner,
                 rel->text ? rel->text : "");
}

static Occ *occ_of(D *d, int r, int v) {
  RelVars *rv = &d->g->rv[r];
  for (int i = 0; i < rv->n; i++)
    if (rv->occ[i].var == v) return &rv->occ[i];
  return NULL;
}

static bool can_take(D *d, int s, int v) {
  if (d->in->known[v]) return false;
  if (d->in->slot_fix[s] >= 0) return d->in->slot_fix[s] == v;
  Occ *o = occ_of(d, d->in->slot_rel[s], v);
  return o && o->solvable && !o->is_out;
}

/* The slots that could compute v. */
static int candidates(D *d, int v, int *out, int max) {
  Graph *g = d->g;
  int n = 0;
  for (int k = g->vr_start[v]; k < g->vr_start[v + 1] && n < max; k++) {
    int r = g->vr[k];
    if (d->in->fired[r] || (d->in->excluded && d->in->excluded[r])) continue;
    if (d->m->rels.data[r].kind == REL_EQ) {
      int s = d->eq_slot[r];
      if (s >= 0 && can_take(d, s, v)) out[n++] = s;
    } else {
      for (int s = d->first_slot[r]; s >= 0 && s < d->in->nslots && d->in->slot_rel[s] == r; s++)
        if (d->in->slot_fix[s] == v) out[n++] = s;
    }
  }
  return n;
}

/* The unknown variables relation r still needs before it can compute v. */
static int needs(D *d, int r, int v, int *out, int max) {
  RelVars *rv = &d->g->rv[r];
  bool method = d->m->rels.data[r].kind == REL_METHOD;
  int n = 0;
  for (int i = 0; i < rv->n && n < max; i++) {
    int w = rv->occ[i].var;
    if (w == v || d->in->known[w]) continue;
    if (method && rv->occ[i].is_out) continue;
    out[n++] = w;
  }
  return n;
}

static void setup(D *d, const DiagInput *in) {
  d->in = in;
  d->m = in->m;
  d->g = in->g;
  int nv = d->g->nvars, nr = d->g->nrels, ns = in->nslots;
  d->eq_slot = xalloc(sizeof(int) * (size_t)(nr + 1));
  d->first_slot = xalloc(sizeof(int) * (size_t)(nr + 1));
  for (int r = 0; r < nr; r++) d->eq_slot[r] = d->first_slot[r] = -1;
  for (int s = ns - 1; s >= 0; s--) {
    int r = in->slot_rel[s];
    if (in->slot_fix[s] < 0) d->eq_slot[r] = s;
    else d->first_slot[r] = s;
  }
  d->slot_var = xalloc(sizeof(int) * (size_t)(ns + 1));
  d->var_slot = xalloc(sizeof(int) * (size_t)(nv + 1));
  memcpy(d->slot_var, in->slot_var, sizeof(int) * (size_t)ns);
  memcpy(d->var_slot, in->var_slot, sizeof(int) * (size_t)nv);
  d->under_var = xalloc((size_t)nv + 1);
  d->over_var = xalloc((size_t)nv + 1);
  d->under_slot = xalloc((size_t)ns + 1);
  d->over_slot = xalloc((size_t)ns + 1);
  d->is_goal = xalloc((size_t)nv + 1);
  for (int i = 0; i < in->ngoals; i++) d->is_goal[in->goals[i]] = true;
}

/* A goal left free by the matching changes places with a neighbour, so
 * that the chain can say where the goal would come from. */
static void prefer_goals_matched(D *d) {
  int cand[64];
  for (int i = 0; i < d->in->ngoals; i++) {
    int x = d->in->goals[i];
    if (d->in->known[x] || d->var_slot[x] >= 0) continue;
    int n = candidates(d, x, cand, 64);
    for (int k = 0; k < n; k++) {
      int s = cand[k], w = d->slot_var[s];
      if (w >= 0 && d->is_goal[w]) continue;
      if (w >= 0) d->var_slot[w] = -1;
      d->slot_var[s] = x;
      d->var_slot[x] = s;
      break;
    }
  }
}

/* Dulmage–Mendelsohn: the under- and over-determined parts. */
static void decompose(D *d) {
  int nv = d->g->nvars, ns = d->in->nslots;
  Model *m = d->m;
  int *q = xalloc(sizeof(int) * (size_t)(nv + ns + 1)), head = 0, tail = 0;
  int *cand = xalloc(sizeof(int) * (size_t)(d->g->nrels + 64));
  for (int v = 0; v < nv; v++)
    if (var_rep(m, v) == v && !d->in->known[v] && d->var_slot[v] < 0) { d->under_var[v] = true; q[tail++] = v; }
  while (head < tail) {
    int v = q[head++];
    int deg = d->g->vr_start[v + 1] - d->g->vr_start[v];
    int n = candidates(d, v, cand, deg + 64);
    for (int k = 0; k < n; k++) {
      int s = cand[k];
      if (d->under_slot[s]) continue;
      d->under_slot[s] = true;
      int w = d->slot_var[s];
      if (w >= 0 && !d->under_var[w]) { d->under_var[w] = true; q[tail++] = w; }
    }
  }
  head = tail = 0;
  for (int s = 0; s < ns; s++) {
    if (d->slot_var[s] >= 0) continue;
    RelVars *rv = &d->g->rv[d->in->slot_rel[s]];
    bool takes = false;   /* a relation holding its unknowns only in conditions over-determines nothing */
    for (int i = 0; i < rv->n && !takes; i++) takes = can_take(d, s, rv->occ[i].var);
    if (takes) { d->over_slot[s] = true; q[tail++] = s; }
  }
  while (head < tail) {
    int s = q[head++];
    RelVars *rv = &d->g->rv[d->in->slot_rel[s]];
    for (int i = 0; i < rv->n; i++) {
      int v = rv->occ[i].var;
      if (!can_take(d, s, v)) continue;
      d->over_var[v] = true;
      int t = d->var_slot[v];
      if (t >= 0 && !d->over_slot[t]) { d->over_slot[t] = true; q[tail++] = t; }
    }
  }
}

static void print_vars(Model *m, const int *vars, int n) {
  for (int i = 0; i < n && i < 24; i++) fprintf(stderr, "%s%s", i ? ", " : "", vname(m, vars[i]));
  if (n > 24) fprintf(stderr, " and %d more", n - 24);
}

static int cmp_int(const void *a, const void *b) { return *(const int *)a - *(const int *)b; }

/* Equations whose variables are all known but that were not used: they
 * cannot hold as well.  Among states of a transient task this is a
 * constraint the integrator cannot keep (a higher-index problem). */
static bool report_known_unused(D *d) {
  const DiagInput *in = d->in;
  Model *m = d->m;
  int shown = 0;
  bool ties = false;
  for (int r = 0; r < d->g->nrels; r++) {
    if (in->fired[r] || (in->excluded && in->excluded[r]) || m->rels.data[r].kind != REL_EQ || m->rels.data[r].implied) continue;
    RelVars *rv = &d->g->rv[r];
    bool all = rv->n > 0;
    for (int i = 0; i < rv->n; i++) all &= in->known[rv->occ[i].var];
    if (!all) continue;
    if (!shown++) fputs("  over-determined: these relations cannot hold as well, their variables are known already:\n", stderr);
    fprintf(stderr, "    %s\n", rel_line(m, r));
    VEC(int) states = {0};
    for (int i = 0; i < rv->n; i++) {
      int v = rv->occ[i].var;
      if (m->kind == TASK_TRANSIENT && m->vars.data[v].der >= 0 && in->p->is_input[v]) vec_push(&states, v);
    }
    if (states.len) {
      ties = true;
      fputs("    it ties the state", stderr);
      fputs(states.len == 1 ? " " : "s ", stderr);
      print_vars(m, states.data, states.len);
      fputs(", which the integrator moves on its own; differentiated in time (index reduction) it fixes the derivative", stderr);
      fputs(states.len == 1 ? " " : "s ", stderr);
      for (int k = 0; k < states.len; k++)
        fprintf(stderr, "%sder(%s)", k ? ", " : "", vname(m, states.data[k]));
      fputs(", which other relations fix already\n", stderr);
    }
  }
  return ties;
}

/* ---- goals that cannot be computed ----------------------------------------------------------------- */
static void report_missing(D *d) {
  const DiagInput *in = d->in;
  Model *m = d->m;
  Task *t = m->task;
  int nv = d->g->nvars;
  Buf names = {0};
  int nmissing = 0;
  for (int i = 0; i < in->ngoals; i++)
    if (!in->known[in->goals[i]]) buf_printf(&names, "%s'%s'", nmissing++ ? ", " : "", vname(m, in->goals[i]));
  report_at(t ? t->pos : (Pos){0}, "error", "task '%s' cannot compute %s", t ? t->name : "?", names.data);
  free(names.data);
  VEC(int) states = {0};   /* the initial system of a transient task: states known, the rest solved */
  for (int v = 0; m->kind == TASK_TRANSIENT && v < nv; v++)
    if (var_rep(m, v) == v && m->vars.data[v].der >= 0 && in->p->is_input[v] && !m->vars.data[v].given)
      vec_push(&states, v);
  if (states.len) {
    fputs("  (at the start and at every step the states are known: ", stderr);
    print_vars(m, states.data, states.len);
    fputs("; the rest is solved from them)\n", stderr);
  }
  prefer_goals_matched(d);
  decompose(d);

  /* the chain, breadth first from the goals */
  bool *seen = xalloc((size_t)nv + 1);   /* the chain follows what the matched relations need */
  int *q = xalloc(sizeof(int) * (size_t)(nv + 1)), head = 0, tail = 0;
  int *buf = xalloc(sizeof(int) * (size_t)(d->g->nrels + nv + 64));
  for (int i = 0; i < in->ngoals; i++) {
    int x = in->goals[i];
    if (!in->known[x] && !seen[x]) { seen[x] = true; q[tail++] = x; }
  }
  int lines = 0;
  VEC(int) subtask_rels = {0};
  while (head < tail) {
    int v = q[head++];
    int deg = d->g->vr_start[v + 1] - d->g->vr_start[v];
    const char *lead = lines == 0 ? "  why: " : "       ";
    bool show = lines < MAX_LINES;
    int s = d->var_slot[v];
    if (s >= 0) {
      int r = in->slot_rel[s];
      int n = needs(d, r, v, buf, d->g->nrels + nv + 64);
      FRel *rel = &m->rels.data[r];
      if (show) {
        fprintf(stderr, "%s'%s' would come from %s", lead, vname(m, v), rel_line(m, r));
        if (n) { fputs(", which needs ", stderr); print_vars(m, buf, n); }
        else if (rel->kind == REL_METHOD && rel->meth->nsubs) fputs(", but its subtask cannot be planned", stderr);
        fputc('\n', stderr);
        lines++;
      }
      if (!n && rel->kind == REL_METHOD && rel->meth->nsubs) vec_push(&subtask_rels, r);
      for (int k = 0; k < n; k++)
        if (!seen[buf[k]]) { seen[buf[k]] = true; q[tail++] = buf[k]; }
    } else if (show) {
      int n = candidates(d, v, buf, deg + 64);
      if (deg == 0 && m->vars.data[v].der >= 0 && m->kind != TASK_TRANSIENT)   /* der(x) = u in a static task */
        fprintf(stderr, "%s'%s' occurs only as der(%s), which a %s task holds at 0: nothing fixes '%s' at rest "
                "(give it, or compute it over time with a transient task)\n", lead, vname(m, v), vname(m, v),
                m->kind == TASK_STATIC ? "static" : "steady", vname(m, v));
      else if (deg == 0) fprintf(stderr, "%s'%s' occurs in no relation\n", lead, vname(m, v));
      else if (n == 0) fprintf(stderr, "%s'%s' cannot be solved for where it occurs (in a condition, or as a method's input)\n", lead, vname(m, v));
      else {
        fprintf(stderr, "%snothing is left to compute '%s': ", lead, vname(m, v));
        for (int k = 0; k < n && k < 3; k++) {
          int w = d->slot_var[buf[k]];
          fprintf(stderr, "%s%s", k ? "; " : "", rel_line(m, in->slot_rel[buf[k]]));
          if (w >= 0) fprintf(stderr, " computes '%s'", vname(m, w));
        }
        fputc('\n', stderr);
      }
      lines++;
    }
  }
  if (lines >= MAX_LINES && tail > MAX_LINES) fprintf(stderr, "       ... (%d variables in this chain)\n", tail);

  /* the region the goals reach: everything the relations that could
   * compute them hold, and so on; its under-determined part */
  bool *in_region = xalloc((size_t)nv + 1);
  int *rq = xalloc(sizeof(int) * (size_t)(nv + 1)), rhead = 0, rtail = 0;
  for (int i = 0; i < in->ngoals; i++) {
    int x = in->goals[i];
    if (!in->known[x] && !in_region[x]) { in_region[x] = true; rq[rtail++] = x; }
  }
  while (rhead < rtail) {
    int v = rq[rhead++];
    int deg = d->g->vr_start[v + 1] - d->g->vr_start[v];
    int nc = candidates(d, v, buf, deg + 64);
    int *cs = xalloc(sizeof(int) * (size_t)(nc + 1));
    if (nc) memcpy(cs, buf, sizeof(int) * (size_t)nc);
    for (int k = 0; k < nc; k++) {
      int n = needs(d, in->slot_rel[cs[k]], v, buf, d->g->nrels + nv + 64);
      for (int j = 0; j < n; j++)
        if (!in_region[buf[j]]) { in_region[buf[j]] = true; rq[rtail++] = buf[j]; }
    }
  }
  VEC(int) uvars = {0};
  VEC(int) urels = {0};
  bool *rel_listed = xalloc((size_t)d->g->nrels + 1);
  int nfree = 0;
  for (int i = 0; i < rtail; i++) {
    int v = rq[i];
    if (!d->under_var[v]) continue;
    vec_push(&uvars, v);
    if (d->var_slot[v] < 0) nfree++;
    else {
      int r = in->slot_rel[d->var_slot[v]];
      if (!rel_listed[r]) { rel_listed[r] = true; vec_push(&urels, r); }
    }
  }
  if (uvars.len) {
    qsort(uvars.data, (size_t)uvars.len, sizeof(int), cmp_int);
    if (urels.len) qsort(urels.data, (size_t)urels.len, sizeof(int), cmp_int);   /* data is NULL when empty */
    fprintf(stderr, "  under-determined: %d unknown%s (", uvars.len, uvars.len == 1 ? "" : "s");
    print_vars(m, uvars.data, uvars.len);
    if (urels.len == 0) fprintf(stderr, ") and no relation to compute %s\n", uvars.len == 1 ? "it" : "them");
    else {
      fprintf(stderr, ") but only %d relation%s to compute them:\n", urels.len, urels.len == 1 ? "" : "s");
      for (int k = 0; k < urels.len && k < MAX_LINES; k++) fprintf(stderr, "    %s\n", rel_line(m, urels.data[k]));
      if (urels.len > MAX_LINES) fprintf(stderr, "    ... and %d more\n", urels.len - MAX_LINES);
    }
    /* what the user could give: not the goals themselves; a derivative through its state */
    VEC(int) give = {0};
    bool via_state = false, only_goals = true;
    for (int k = 0; k < uvars.len; k++) only_goals &= d->is_goal[uvars.data[k]];
    VEC(int) order = {0};   /* the free variables first, then the rest as the region reaches them */
    for (int i = 0; i < rtail; i++)
      if (d->under_var[rq[i]] && d->var_slot[rq[i]] < 0) vec_push(&order, rq[i]);
    for (int i = 0; i < rtail; i++)
      if (d->under_var[rq[i]] && d->var_slot[rq[i]] >= 0) vec_push(&order, rq[i]);
    for (int k = 0; k < order.len; k++) {
      int v = order.data[k];
      if (d->is_goal[v] && !only_goals) continue;   /* the goals are wanted, not given, unless nothing else will do */
      int x = m->vars.data[v].der_of;
      if (x >= 0) { v = var_rep(m, x); via_state = true; }
      bool dup = false;
      for (int j = 0; j < give.len; j++) dup |= give.data[j] == v;
      if (!dup) vec_push(&give, v);
    }
    if (give.len) {
      if (nfree <= 1) fputs("  give one of: ", stderr);
      else fprintf(stderr, "  give %d of: ", nfree);
      print_vars(m, give.data, give.len);
      fputc('\n', stderr);
      if (via_state)
        fputs("  (a state in that list is given as a signal; its derivative then follows from it)\n", stderr);
    } else {
      fputs("  give it, or add a relation that computes it\n", stderr);
    }
  }
  for (int k = 0; k < subtask_rels.len; k++) {
    FRel *rel = &m->rels.data[subtask_rels.data[k]];
    for (int j = 0; j < rel->meth->nsubs; j++) {
      fprintf(stderr, "  the subtask [");
      print_vars(m, rel->meth->subs[j].ins, rel->meth->subs[j].nins);
      fputs(" -> ", stderr);
      print_vars(m, rel->meth->subs[j].outs, rel->meth->subs[j].nouts);
      fprintf(stderr, "] of %s cannot be planned: its outputs must follow from its inputs and what is known\n",
              rel_line(m, subtask_rels.data[k]));
    }
  }
  /* conflicting relations among those left */
  VEC(int) orels = {0};
  for (int s = 0; s < in->nslots; s++) {
    if (!d->over_slot[s]) continue;
    int r = in->slot_rel[s];
    bool dup = false;
    for (int k = 0; k < orels.len; k++) dup |= orels.data[k] == r;
    if (!dup) vec_push(&orels, r);
  }
  if (report_known_unused(d) && uvars.len)
    fputs("  (written for the derivatives, such a relation is the one the under-determined part lacks)\n", stderr);
  if (orels.len) {
    VEC(int) ovars = {0};
    for (int v = 0; v < nv; v++)
      if (d->over_var[v]) vec_push(&ovars, v);
    fprintf(stderr, "  over-determined: %d relation%s for only %d unknown%s (", orels.len, orels.len == 1 ? "" : "s",
            ovars.len, ovars.len == 1 ? "" : "s");
    print_vars(m, ovars.data, ovars.len);
    fputs("); remove one of them:\n", stderr);
    for (int k = 0; k < orels.len && k < MAX_LINES; k++) fprintf(stderr, "    %s\n", rel_line(m, orels.data[k]));
    if (orels.len > MAX_LINES) fprintf(stderr, "    ... and %d more\n", orels.len - MAX_LINES);
  }
}

/* ---- an equation that cannot hold as well ---------------------------------------------------------- */
static Loop *loop_holding(Plan *p, int v) {
  for (int i = 0; i < p->steps.len; i++) {
    Step *s = p->steps.data[i];
    if (s->kind != ST_LOOP) continue;
    for (int k = 0; k < s->loop->nvars; k++)
      if (s->loop->vars[k] == v) return s->loop;
  }
  return NULL;
}

static void report_conflict(D *d) {
  const DiagInput *in = d->in;
  Model *m = d->m;
  Plan *p = in->p;
  int nv = d->g->nvars, nr = d->g->nrels;
  int r0 = in->unused_rel;
  FRel *rel0 = &m->rels.data[r0];
  Task *t = m->task;
  report_at(rel0->pos, "error", "task '%s' is over-determined: %s cannot hold as well", t ? t->name : "?",
            rel0->text ? rel0->text : "this relation");
  fputs("  its variables are already determined:\n", stderr);
  bool *rel_in = xalloc((size_t)nr + 1), *var_in = xalloc((size_t)nv + 1);
  int *rq = xalloc(sizeof(int) * (size_t)(nr + 1)), head = 0, tail = 0;
  VEC(int) givens = {0};
  VEC(int) states = {0};
  rq[tail++] = r0; rel_in[r0] = true;
  int lines = 0;
  while (head < tail) {
    int r = rq[head++];
    RelVars *rv = &d->g->rv[r];
    bool method = m->rels.data[r].kind == REL_METHOD;
    for (int i = 0; i < rv->n; i++) {
      int v = rv->occ[i].var;
      if (var_in[v]) continue;
      int by = in->computed_by[v];
      if (method && rv->occ[i].is_out && by == r) continue;   /* what this method computed itself */
      if (r != r0 && by == r) continue;                       /* the variable r computed */
      var_in[v] = true;
      bool show = lines < MAX_LINES;
      FVar *fv = &m->vars.data[v];
      if (fv->given) {
        vec_push(&givens, v);
        if (show) fprintf(stderr, "    %s: given at %s\n", fv->name, pos_str(fv->given->pos));
      } else if (p->is_input[v]) {
        bool state = fv->der >= 0 && m->kind == TASK_TRANSIENT;
        if (state) vec_push(&states, v);
        if (show) {
          if (state) fprintf(stderr, "    %s: a state, which the integrator moves from its start value\n", fv->name);
          else if (fv->der_of >= 0 && m->kind == TASK_STATIC) fprintf(stderr, "    %s = 0: a static task is at rest\n", fv->name);
          else if (fv->der_of >= 0) fprintf(stderr, "    %s: fixed by the steady motion\n", fv->name);
          else if (fv->der >= 0) fprintf(stderr, "    %s: held at its start value (steady motion)\n", fv->name);
          else fprintf(stderr, "    %s: known from the start\n", fv->name);
        }
      } else if (by >= 0) {
        if (show) fprintf(stderr, "    %s: computed by %s\n", fv->name, rel_line(m, by));
        if (!rel_in[by]) { rel_in[by] = true; rq[tail++] = by; }
      } else {
        Loop *L = loop_holding(p, v);
        if (show) fprintf(stderr, "    %s: solved in loop %d\n", fv->name, L ? L->id : 0);
        for (int k = 0; L && k < L->nresid; k++)
          if (!rel_in[L->resid[k]]) { rel_in[L->resid[k]] = true; rq[tail++] = L->resid[k]; }
        for (int k = 0; L && k < L->ninner; k++)
          if (L->inner[k]->rel >= 0 && !rel_in[L->inner[k]->rel]) { rel_in[L->inner[k]->rel] = true; rq[tail++] = L->inner[k]->rel; }
      }
      if (show) lines++;
    }
  }
  if (lines >= MAX_LINES) fputs("    ...\n", stderr);
  fprintf(stderr, "  these conflict (remove one of them%s):\n", givens.len ? ", or give fewer inputs" : "");
  for (int k = 0; k < tail && k < MAX_LINES; k++) fprintf(stderr, "    %s\n", rel_line(m, rq[k]));
  if (tail > MAX_LINES) fprintf(stderr, "    ... and %d more relations\n", tail - MAX_LINES);
  if (givens.len) {
    fputs("    given ", stderr);
    print_vars(m, givens.data, givens.len);
    fputc('\n', stderr);
  }
  if (states.len >= 2 || (states.len == 1 && !givens.len)) {
    fputs("  the states ", stderr);
    print_vars(m, states.data, states.len);
    fputs(states.len == 1 ? " is moved by the integrator, so the relations cannot also fix it:\n"
                          : " are moved by the integrator independently, so relations between them cannot hold:\n", stderr);
    if (rel0->kind == REL_METHOD)   /* index.c cannot take a C function's derivative */
      fprintf(stderr, "  nutc differentiates such a constraint in time (index reduction), but not through a C method (%s):\n"
                      "  write the tie as an equation, which nutc differentiates, or leave it out and relate the derivatives yourself\n",
              rel0->meth->fn);
    else
      fputs("  nutc differentiates such a constraint in time (index reduction), but here its derivative holds no unknown\n"
            "  that other relations leave free: the derivatives contradict it, or it is one relation too many\n", stderr);
  }
}

void diagnose_report(const DiagInput *in) {
  D d = {0};
  setup(&d, in);
  if (in->unused_rel >= 0) report_conflict(&d);
  else report_missing(&d);
  nutc_unwind();
}
