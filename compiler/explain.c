/*
 * explain.c — the plan in words (`nutc plan`): the counts, the numbered
 * steps with the relation, owner and file:line each came from, the loops
 * with their unknowns, tears and solver, subtasks nested, and the
 * multi-port form every element took; `nutc plan --why X`.
 *
 * The orientation (plan_orient) is shared with the Graphviz output.
 *
 * Multi-port forms.  A port is an alias of two variables, (A, B): the
 * potential and the flow.  Ports are left or right: a port name ending in
 * a digit is left when the number is odd and right when it is even (the
 * paper's numbering); a name starting with "left" or "right" says so;
 * other ports alternate left, right, left, ... in declaration order.  The
 * first left and the first right port make the four-port; the others are
 * extra ports.
 *
 * At each port one variable comes in and one goes out.  A variable is
 * "out" of an element when one of the element's relations (or of its
 * components) computes it — a state counts as computed by the relation
 * that computes its derivative — and "in" when it is known otherwise.  A
 * variable shared by several ports of the element (the flow through an
 * orifice, the pressure of a tee) is out at every port when the element
 * computes it; when it comes in, it enters at one port and passes on at the
 * others, and each port's other variable decides.  So a port is of kind
 *   a: the potential comes in, the flow goes out, or
 *   b: the flow comes in, the potential goes out.
 * The four-port letter: Y = (a, a), Z = (b, b), G = (a, b), H = (b, a).
 * An extra port is C when its potential travels left to right (in on a
 * left port, out on a right port) and D when its flow does (the potential
 * then travels right to left); a G four-port is C at both its ports, H is D
 * at both.  Left extra ports are written before '/', right ones after it:
 * G/C, GD/, Y/DC, HCD/.  This reproduces the paper's Tables 4-6.  A port
 * whose variables both come in is I, both go out O; '-' is a port the plan
 * does not reach, '?' a four-port with such a port.
 *
 * Inside an algebraic loop the orientation is a complete matching of the
 * loop's relations to its unknowns (explain.h): the forms of elements in
 * a loop are those of the oriented graph that the loop closes.
 */
#include "explain.h"

#include <stdlib.h>
#include <string.h>

static const char *var_name(Model *m, int v) { return m->vars.data[var_rep(m, v)].name; }

/* ---- expressions with few parentheses ------------------------------------------------------ */
static void put_num(Buf *b, double v) { buf_number(b, v); }

static int prec_of(const FExpr *e) {
  switch (e->kind) {
  case FX_NUM: return e->num < 0 ? 8 : 10;
  case FX_IF: return 1;
  case FX_UNARY: return e->op == OP_NEG ? 8 : 4;
  case FX_BINARY:
    switch (e->op) {
    case OP_OR: return 2;
    case OP_AND: return 3;
    case OP_ADD: case OP_SUB: return 6;
    case OP_MUL: case OP_DIV: return 7;
    case OP_POW: return 9;
    default: return 5;   /* comparisons */
    }
  default: return 10;
  }
}

static void pp(Model *m, Buf *b, const FExpr *e, int need) {
  int pr = prec_of(e);
  bool paren = pr < need;
  if (paren) buf_putc(b, '(');
  switch (e->kind) {
  case FX_NUM: put_num(b, e->num); break;
  case FX_VAR: buf_puts(b, var_name(m, e->id)); break;
  case FX_PARAM: buf_puts(b, m->params.data[e->id].name); break;
  case FX_TIME: buf_puts(b, "time"); break;
  case FX_PRE: buf_printf(b, "pre(%s)", var_name(m, e->id)); break;
  case FX_TABLE: buf_printf(b, "table(\"%s\")", m->tables.data[e->id]); break;
  case FX_CALL:
    buf_printf(b, "%s(", builtin_name(e->id));
    for (int i = 0; i < e->nargs; i++) {
      if (i) buf_puts(b, ", ");
      pp(m, b, e->args[i], 0);
    }
    buf_putc(b, ')');
    break;
  case FX_UNARY:
    if (e->op == OP_NEG) { buf_putc(b, '-'); pp(m, b, e->a, 9); }
    else { buf_puts(b, "not "); pp(m, b, e->a, 4); }
    break;
  case FX_BINARY: {
    bool cmp = pr == 5, tight = e->op == OP_MUL || e->op == OP_DIV || e->op == OP_POW;
    int lneed = e->op == OP_POW ? 10 : cmp ? 6 : pr;
    int rneed = e->op == OP_POW ? 9 : cmp ? 6 : pr + 1;
    pp(m, b, e->a, lneed);
    buf_printf(b, tight ? "%s" : " %s ", op_text(e->op));
    if (e->op != OP_POW && prec_of(e->b) == 8) rneed = 9;   /* a - (-b), not a - -b */
    pp(m, b, e->b, rneed);
    break;
  }
  case FX_IF:
    buf_puts(b, "if ");
    pp(m, b, fx_cond(e), 2);
    buf_puts(b, " then ");
    pp(m, b, e->a, 2);
    buf_puts(b, " else ");
    pp(m, b, e->b, 1);
    break;
  }
  if (paren) buf_putc(b, ')');
}

void pp_expr(Model *m, Buf *b, const FExpr *e) { pp(m, b, e, 0); }

static void print_expr(Model *m, FILE *out, const FExpr *e) {
  Buf b = {0};
  pp_expr(m, &b, e);
  fputs(b.data ? b.data : "", out);
  free(b.data);
}

static int *derived_givens(Model *m);

/* ---- orientation ------------------------------------------------------------------------------ */
static bool path_inside(const char *owner, const char *path) {
  size_t n = strlen(path);
  if (n == 0) return true;
  return strncmp(owner, path, n) == 0 && (owner[n] == 0 || owner[n] == '.');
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

/* ---- multi-port forms ---------------------------------------------------------------------------- */
enum { D_NONE, D_IN, D_OUT };


static int direction(Orient *o, Elem *el, int v) {
  Plan *p = o->p;
  Model *m = p->m;
  v = var_rep(m, v);
  int r = o->by[v];
  if (o->state[v])
    r = o->by[var_rep(m, m->vars.data[v].der)];   /* integrated from the derivative */
  if (r >= 0 && path_inside(m->rels.data[r].owner, el->path)) return D_OUT;
  if (r >= 0 || o->input[v]) return D_IN;
  return D_NONE;
}

typedef struct PortInfo { int side; int kind; int dirA, dirB; } PortInfo;   /* side 0 left, 1 right */

static int port_side(const char *name, int *implicit) {
  size_t n = strlen(name);
  if (n && name[n - 1] >= '0' && name[n - 1] <= '9') return ((name[n - 1] - '0') % 2) ? 0 : 1;
  if (strncmp(name, "left", 4) == 0) return 0;
  if (strncmp(name, "right", 5) == 0) return 1;
  return (*implicit)++ % 2;
}

/* kind: 'a' potential in, 'b' flow in, 'I' both in, 'O' both out, '-' not reached */
static void port_kinds(Orient *o, Elem *el, PortInfo *pi) {
  Model *m = o->p->m;
  int implicit = 0;
  for (int k = 0; k < el->nports; k++) {
    int a = var_rep(m, el->ports[k].vars[0]), b = var_rep(m, el->ports[k].vars[1]);
    bool sa = false, sb = false;
    for (int j = 0; j < el->nports; j++) {
      if (j == k) continue;
      for (int t = 0; t < 2; t++) {
        int w = var_rep(m, el->ports[j].vars[t]);
        sa |= w == a; sb |= w == b;
      }
    }
    int da = direction(o, el, a), db = direction(o, el, b);
    pi[k].side = port_side(el->ports[k].name, &implicit);
    pi[k].dirA = da; pi[k].dirB = db;
    int kind = '-';
    if (da == D_NONE || db == D_NONE) kind = '-';
    else if (a == b) kind = da == D_OUT ? 'O' : 'I';
    else if (sb && !sa && db == D_IN) kind = da == D_IN ? 'a' : 'b';        /* B passes through */
    else if (sa && !sb && da == D_IN) kind = db == D_IN ? 'b' : 'a';        /* A passes through */
    else if (da == D_IN && db == D_OUT) kind = 'a';
    else if (da == D_OUT && db == D_IN) kind = 'b';
    else if (sa && sb && da == D_IN && db == D_IN) kind = '?';
    else kind = da == D_IN ? 'I' : 'O';
    pi[k].kind = kind;
  }
}

static char extra_letter(int kind, int side) {
  if (kind == 'a') return side == 0 ? 'C' : 'D';
  if (kind == 'b') return side == 0 ? 'D' : 'C';
  return (char)kind;
}

static bool *elem_used_flags(Orient *o) {
  if (o->elem_used) return o->elem_used;
  Model *m = o->p->m;
  HashMap idx = {0};
  for (int i = 0; i < m->elems.len; i++) hashmap_put(&idx, m->elems.data[i].path, (void *)(intptr_t)(i + 1));
  bool *used = xalloc((size_t)m->elems.len + 1);
  for (int r = 0; r < m->rels.len; r++) {
    if (!o->rel_used[r]) continue;
    char *path = xstrdup(m->rels.data[r].owner);
    for (;;) {   /* the owner and every instance above it */
      intptr_t k = (intptr_t)hashmap_get(&idx, path);
      if (k) used[k - 1] = true;
      if (!*path) break;
      char *dot = strrchr(path, '.');
      if (dot) *dot = 0; else path[0] = 0;
    }
  }
  o->elem_used = used;
  return used;
}

static const char *form_string(PortInfo *pi, int n) {
  if (n == 1) {
    char one[2] = {extra_letter(pi[0].kind, pi[0].side), 0};
    return xstrdup(one);
  }
  int left = -1, right = -1;
  for (int k = 0; k < n; k++) {
    if (pi[k].side == 0 && left < 0) left = k;
    if (pi[k].side == 1 && right < 0) right = k;
  }
  bool four = left >= 0 && right >= 0;
  char s[32];
  int len = 0;
  if (four) {
    int kl = pi[left].kind, kr = pi[right].kind;
    s[len++] = kl == 'a' && kr == 'a' ? 'Y' : kl == 'b' && kr == 'b' ? 'Z' :
               kl == 'a' && kr == 'b' ? 'G' : kl == 'b' && kr == 'a' ? 'H' : '?';
  } else {
    left = right = -1;   /* every port is an extra one */
  }
  bool extras = !four;
  for (int k = 0; k < n; k++)
    if (pi[k].side == 0 && k != left) { s[len++] = extra_letter(pi[k].kind, 0); extras = true; }
  for (int k = 0; k < n; k++) extras |= pi[k].side == 1 && k != right;
  if (extras) s[len++] = '/';
  for (int k = 0; k < n; k++)
    if (pi[k].side == 1 && k != right) s[len++] = extra_letter(pi[k].kind, 1);
  s[len] = 0;
  return xstrdup(s);
}

const char *elem_form(Orient *o, Elem *el) {
  Model *m = o->p->m;
  int idx = (int)(el - m->elems.data);
  if (idx < 0 || idx >= m->elems.len || !elem_used_flags(o)[idx]) return NULL;
  PortInfo pi[8];
  port_kinds(o, el, pi);
  return form_string(pi, el->nports);
}

static const char *dir_word(int d) { return d == D_IN ? "in" : d == D_OUT ? "out" : "-"; }

static void print_forms(Orient *o, FILE *out) {
  Model *m = o->p->m;
  int shown = 0;
  for (int i = 0; i < m->elems.len; i++) {
    Elem *el = &m->elems.data[i];
    const char *form = elem_form(o, el);
    if (!form) continue;
    if (!shown++) fputs("\nmulti-port forms (port: potential, flow; in = known to the element, out = computed by it):\n", out);
    PortInfo pi[8];
    port_kinds(o, el, pi);
    fprintf(out, "  %s: %-6s %s;", *el->path ? el->path : "(root)", form, el->cls);
    for (int k = 0; k < el->nports; k++) {
      int a = el->ports[k].vars[0], b = el->ports[k].vars[1];
      int da = pi[k].dirA, db = pi[k].dirB;
      if (pi[k].kind == 'a') { da = D_IN; db = D_OUT; }
      if (pi[k].kind == 'b') { da = D_OUT; db = D_IN; }
      fprintf(out, "%s %s %s %s, %s %s", k ? ";" : "", el->ports[k].name, var_name(m, a), dir_word(da),
              var_name(m, b), dir_word(db));
    }
    fputc('\n', out);
  }
}

/* ---- steps ------------------------------------------------------------------------------------------ */
static void print_steps(Plan *p, Orient *o, FILE *out, Step **steps, int n, const char *prefix, int ind);

static void print_origin(Model *m, FILE *out, int r, const char *how, int ind) {
  FRel *rel = &m->rels.data[r];
  fprintf(out, "%*s%s%sfrom %s%s%s: %s\n", ind, "", how, *how ? ", " : "", *rel->owner ? rel->owner : "",
          *rel->owner ? " at " : "", pos_str(rel->pos), rel->text ? rel->text : "");
}

static void print_list(Model *m, FILE *out, const int *vars, int n, int limit) {
  for (int i = 0; i < n && i < limit; i++) fprintf(out, "%s%s", i ? ", " : "", var_name(m, vars[i]));
  if (n > limit) fprintf(out, " and %d more", n - limit);
}

/* A given or fixed value as the task wrote it: the number, the sweep, the signal. */
static void value_text(Model *m, Buf *b, int var, const FExpr *e) {
  if (e && e->kind == FX_PARAM && m->sweep_param == e->id) {
    buf_printf(b, "sweep(");
    put_num(b, m->sweep_a); buf_puts(b, ", "); put_num(b, m->sweep_b);
    buf_printf(b, ", %d)", m->sweep_n);
  } else if (e && e->kind == FX_PARAM && m->params.data[e->id].is_num &&
             strcmp(m->params.data[e->id].name, var_name(m, var)) == 0) {
    put_num(b, m->params.data[e->id].num);
  } else if (e) {
    pp_expr(m, b, e);
  }
}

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

static void print_value_step(Plan *p, Orient *o, FILE *out, Step *s, const char *num, int ind) {
  Model *m = p->m;
  Buf b = {0};
  const FExpr *e = s->expr;
  value_text(m, &b, s->var, e);
  const char *how = s->how && *s->how ? s->how : "known";
  int x = strcmp(how, "given") == 0 ? o->derived[var_rep(m, s->var)] : -1;
  if (x >= 0) how = xprintf("der(%s), from the given signal", var_name(m, x));
  if (strcmp(how, "static: der = 0") == 0) how = "static: at rest";
  if (strncmp(how, "held at its start value", 23) == 0) how = "held at its start value: steady motion";
  fprintf(out, "%*s%s %s = %s   (%s)\n", ind, "", num, var_name(m, s->var), b.data ? b.data : "?", how);
  free(b.data);
}

static void print_step(Plan *p, Orient *o, FILE *out, Step *s, const char *num, int ind) {
  Model *m = p->m;
  int sub = ind + (int)strlen(num) + 1;   /* continuation lines line up after the number */
  switch (s->kind) {
  case ST_ASSIGN:
    if (s->rel < 0) { print_value_step(p, o, out, s, num, ind); break; }
    fprintf(out, "%*s%s %s := ", ind, "", num, var_name(m, s->var));
    print_expr(m, out, s->expr);
    fputc('\n', out);
    print_origin(m, out, s->rel, "symbolic", sub);
    break;
  case ST_SOLVE1:
    fprintf(out, "%*s%s %s: solved numerically (Newton, one unknown)\n", ind, "", num, var_name(m, s->var));
    print_origin(m, out, s->rel, "", sub);
    break;
  case ST_METHOD: {
    FRel *rel = &m->rels.data[s->rel];
    fprintf(out, "%*s%s ", ind, "", num);
    for (int i = 0; i < rel->meth->nouts; i++) fprintf(out, "%s%s", i ? ", " : "", var_name(m, rel->meth->outs[i]));
    fprintf(out, " := %s(", rel->meth->fn);
    for (int i = 0; i < rel->meth->nins; i++) { if (i) fputs(", ", out); print_expr(m, out, rel->meth->ins[i]); }
    fputs(")\n", out);
    print_origin(m, out, s->rel, "method", sub);
    for (int k = 0; k < s->nsubplans; k++) {
      Plan *sp = p->subplans.data[s->subplans[k]];
      fprintf(out, "%*ssubtask %d [", sub, "", k + 1);
      print_list(m, out, sp->sub_ins, sp->sub_nins, 1000);
      fputs(" -> ", out);
      print_list(m, out, sp->sub_outs, sp->sub_nouts, 1000);
      fprintf(out, "]: %d step%s\n", sp->steps.len, sp->steps.len == 1 ? "" : "s");
      print_steps(sp, o, out, sp->steps.data, sp->steps.len, num, sub + 2);
    }
    break;
  }
  case ST_LOOP: {
    Loop *L = s->loop;
    fprintf(out, "%*s%s loop %d over %d unknown%s (", ind, "", num, L->id, L->nvars, L->nvars == 1 ? "" : "s");
    print_list(m, out, L->vars, L->nvars, 12);
    fprintf(out, "): %s on %d tear variable%s: ", L->solver, L->ntears, L->ntears == 1 ? "" : "s");
    print_list(m, out, L->tears, L->ntears, 12);
    fputc('\n', out);
    print_steps(p, o, out, L->inner, L->ninner, num, sub);
    for (int i = 0; i < L->nresid; i++) {
      char rn[128];   /* num (< 80) and a number */
      snprintf(rn, sizeof rn, "%s%d.", num, L->ninner + i + 1);
      FRel *r = &m->rels.data[L->resid[i]];
      if (L->resid_var[i] >= 0)
        fprintf(out, "%*s%s residual: %s - %s(...), the torn output of the method\n", sub, "", rn,
                var_name(m, L->resid_var[i]), r->meth->fn);
      else
        fprintf(out, "%*s%s residual, iterated to zero:\n", sub, "", rn);
      print_origin(m, out, L->resid[i], "", sub + (int)strlen(rn) + 1);
    }
    break;
  }
  }
}

static void print_steps(Plan *p, Orient *o, FILE *out, Step **steps, int n, const char *prefix, int ind) {
  for (int i = 0; i < n; i++) {
    char num[80];
    snprintf(num, sizeof num, "%s%d.", prefix, i + 1);
    print_step(p, o, out, steps[i], num, ind);
  }
}

/* ---- the whole plan ----------------------------------------------------------------------------------- */
static void print_start(Model *m, Buf *out, int v) {
  Buf b = {0};
  if (m->vars.data[v].start) pp_expr(m, &b, m->vars.data[v].start);
  buf_printf(out, "%s = %s", var_name(m, v), b.data ? b.data : "0");
  free(b.data);
}

static void print_index(Model *m, FILE *out);
static void why_index(Model *m, int v, FILE *out);

void plan_print(Plan *p, FILE *out) {
  Model *m = p->m;
  Task *t = m->task;
  Orient *o = plan_orient(p);
  static const char *const kinds[] = {"static", "steady", "transient"};
  fprintf(out, "task %s on %s (%s): %s\n", t->name, t->on.name, pos_str(t->pos), kinds[m->kind]);
  int nvars = 0, ngiven = 0, nstates_model = 0;
  for (int v = 0; v < m->vars.len; v++) {
    if (var_rep(m, v) != v) continue;
    nvars++;
    if (m->vars.data[v].given) ngiven++;
    if (m->vars.data[v].der >= 0) nstates_model++;
  }
  fputs("  given:     ", out);
  int k = 0;
  for (int v = 0; v < m->vars.len; v++)   /* as the task gave them, not the derivatives that follow */
    if (var_rep(m, v) == v && m->vars.data[v].given && o->derived[v] < 0)
      fprintf(out, "%s%s", k++ ? ", " : "", m->vars.data[v].name);
  if (!ngiven) fputs("nothing", out);
  fputs("\n  find:      ", out);
  for (int i = 0; i < m->nfinds; i++) fprintf(out, "%s%s", i ? ", " : "", m->find_names[i]);
  fprintf(out, "\n  variables: %d (%d before merging connections), %d parameter%s\n", nvars, m->vars.len,
          m->params.len, m->params.len == 1 ? "" : "s");
  int nused = 0;
  for (int r = 0; r < m->rels.len; r++) nused += o->rel_used[r];
  fprintf(out, "  relations: %d: %d used, %d pruned (not needed for the goals)\n", m->rels.len, nused,
          m->rels.len - nused);
  if (m->kind == TASK_TRANSIENT) {
    fprintf(out, "  states:    %d%s", p->nstates, p->nstates ? ", starting at" : "");
    int col = 28;
    for (int i = 0; i < p->nstates; i++) {
      Buf b = {0};
      print_start(m, &b, p->states[i]);
      if (col + (int)b.len > 100) { fputs("\n            ", out); col = 12; }
      fprintf(out, " %s%s", b.data, i + 1 < p->nstates ? "," : "");
      col += (int)b.len + 2;
      free(b.data);
    }
    fprintf(out, "\n  method:    %s, t = %g .. %g, dt = %g\n", m->method, m->t0, m->t1, m->dt);
  } else if (nstates_model) {
    fprintf(out, "  states:    %d, %s\n", nstates_model,
            m->kind == TASK_STATIC ? "at rest (every der = 0)" : "steady motion: der = 0 unless the velocity is given");
  } else {
    fputs("  states:    none\n", out);
  }
  fprintf(out, "  plan:      %d step%s, %d algebraic loop%s\n", p->steps.len, p->steps.len == 1 ? "" : "s",
          p->nloops, p->nloops == 1 ? "" : "s");
  print_index(m, out);
  fputs("\nsteps:\n", out);
  print_steps(p, o, out, p->steps.data, p->steps.len, "", 2);
  print_forms(o, out);
}

/* ---- nutc plan --why ------------------------------------------------------------------------------------ */
static int find_var(Model *m, const char *name) {
  for (int v = 0; v < m->vars.len; v++)
    if (strcmp(m->vars.data[v].name, name) == 0) return v;
  return -1;
}

void plan_why(Model *m, const char *name, FILE *out) {
  int v = find_var(m, name);
  if (v < 0 && m->kind == TASK_TRANSIENT && !m->index) {   /* a derivative index reduction makes */
    plan_task(m);
    v = find_var(m, name);
  }
  if (v < 0) {
    Task *t = m->task;
    error_plain("task '%s' (class %s) has no variable '%s'", t ? t->name : "?", m->root ? m->root->name : "?", name);
  }
  int r = var_rep(m, v);
  if (m->vars.data[r].given) {
    Buf b = {0};
    value_text(m, &b, r, m->vars.data[r].given);
    fprintf(out, "'%s' is given: %s = %s (%s)\n", name, m->vars.data[r].name, b.data ? b.data : "",
            pos_str(m->vars.data[r].given->pos));
    free(b.data);
    return;
  }
  /* plan for this one goal: a diagnosis if it cannot be computed */
  m->finds = xalloc(sizeof(int));
  m->finds[0] = v;
  m->nfinds = 1;
  m->find_names = xalloc(sizeof(char *));
  m->find_names[0] = name;
  m->nplots = 0;
  m->nextra_goals = 0;
  Plan *p = plan_task(m);
  Orient *o = plan_orient(p);
  fprintf(out, "'%s' can be computed: %d step%s from the inputs\n", name, p->steps.len, p->steps.len == 1 ? "" : "s");
  print_steps(p, o, out, p->steps.data, p->steps.len, "", 2);
  why_index(m, var_rep(m, v), out);
}

/* ---- index reduction (index.c) in words ------------------------------------------------------------ */
static const char *times_word(int k) {
  static const char *const w[] = {"", "once", "twice"};
  return k < 3 ? w[k] : xprintf("%d times", k);
}

static const char *rel_ref(Model *m, int r) {
  FRel *rel = &m->rels.data[r];
  return xprintf("%s%s%s", rel->owner, *rel->owner ? " at " : "", pos_str(rel->pos));
}

/* The constraints differentiated and the states they made dependent. */
static void print_index(Model *m, FILE *out) {
  IndexInfo *I = m->index;
  if (!I) return;
  fputs("  index:     constraints between states, differentiated in time (index reduction):\n", out);
  int nnew = m->rels.len - I->nrels0;
  for (int r = 0; r < I->nrels0; r++) {
    int most = 0;
    for (int k = 0; k < nnew; k++)
      if (I->base[k] == r && I->order[k] > most) most = I->order[k];
    if (most) fprintf(out, "             %s: %s, %s\n", rel_ref(m, r), m->rels.data[r].text, times_word(most));
  }
  fputs("             dependent states (from the constraints, not integrated):", out);
  for (int i = 0; i < I->ndep; i++)
    fprintf(out, "%s %s by %s", i ? "," : "", m->vars.data[I->dep[i]].name, pos_str(m->rels.data[I->dep_rel[i]].pos));
  fputs(I->ndep ? "\n" : " none\n", out);
}

/* --why of a dependent state, of its derivative, or of a derivative index
 * reduction made: where it comes from. */
static void why_index(Model *m, int v, FILE *out) {
  IndexInfo *I = m->index;
  if (!I) return;
  for (int i = 0; i < I->ndep; i++) {
    int x = I->dep[i], r = I->dep_rel[i];
    const char *what = x == v ? "a dependent state" : I->dep_der[i] == v ? "a dummy derivative" : NULL;
    if (!what) continue;
    fprintf(out, "'%s' is %s: index reduction computes %s from %s: %s instead of integrating %s", m->vars.data[v].name,
            what, m->vars.data[x].name, rel_ref(m, r), m->rels.data[r].text, m->vars.data[x].name);
    if (I->dep_der[i] == v)
      fprintf(out, ", so its derivative %s is an unknown like any other, computed from the constraint's derivative",
              m->vars.data[v].name);
    fputs("\n", out);
    return;
  }
  if (v >= I->nvars0 && m->vars.data[v].der_of < 0)
    fprintf(out, "'%s' is a derivative index reduction introduced: the differentiated relations hold it\n",
            m->vars.data[v].name);
}
