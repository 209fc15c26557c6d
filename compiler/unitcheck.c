/*
 * unitcheck.c — the dimensional check (see unitcheck.h).
 *
 * It works on the syntax tree, a class at a time: a class's relations are
 * the same for each of its instances, so a component array of 10^6
 * elements costs one check.  Names are looked up in the class's scope (its
 * members and its supers'), dotted names through the components' declared
 * classes; the flattening before has resolved them all, so a name that is
 * not found here is one this pass does not follow (it stays unchecked).
 *
 * Each expression gets a quantity (Q): a dimension when everything in it
 * declares a unit, a bare number (dimensionless, but compatible with any
 * dimension in a sum or an equation: `p = 0`, `x + 1e-9`), or unknown (an
 * undeclared unit somewhere: unchecked, and compatible with anything).
 */
#include "unitcheck.h"
#include "units.h"
#include "model.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

bool units_strict, units_off;

typedef enum { Q_NUM, Q_UNKNOWN, Q_KNOWN } QKind;
typedef struct Q {
  QKind kind;
  Dim dim;
  const char *label;    /* the declared unit it comes from (Pa), or NULL */
} Q;

static Q q_num(void) { return (Q){Q_NUM, dim_none(), NULL}; }
static Q q_unknown(void) { return (Q){Q_UNKNOWN, dim_none(), NULL}; }
static Q q_known(Dim d, const char *label) { return (Q){Q_KNOWN, d, label}; }
static Q q_unit(const Unit *u) { return u ? q_known(u->dim, u->text) : q_unknown(); }

static Dim seconds(void) {
  Dim d = dim_none();
  d.e[DIM_S] = DIM_DEN;
  return d;
}

/* A class's names: its members and its supers', the class's own last. */
typedef struct Scope { Class *cls; HashMap names; } Scope;

/* Names bound to values: a fun's parameters, a for's loop variable. */
typedef struct Env { const char *name; Q q; struct Env *next; } Env;

typedef struct Checker {
  Program *prog;
  HashMap scopes;       /* class name → Scope * */
  HashMap checked;      /* class name → Class *: its relations checked */
  HashMap reported;     /* "file:line:col" → the message there, once */
  int errors;
  int depth;            /* fun calls being checked, nested */
} Checker;

typedef struct Ctx { Checker *C; Scope *scope; Env *env; } Ctx;

#define MAX_REPORTS 20

/* true when it was printed (notes may follow) */
static bool report(Checker *C, Pos pos, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static bool report(Checker *C, Pos pos, const char *fmt, ...) {
  const char *key = xprintf("%d:%d:%d", pos.file, pos.line, pos.col);
  if (hashmap_get(&C->reported, key)) return false;   /* a fun's body, called twice */
  hashmap_put(&C->reported, key, (void *)key);
  if (++C->errors > MAX_REPORTS) return false;
  char msg[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  report_at(pos, "error", "%s", msg);
  return true;
}

/* "Pa (kg·m⁻¹·s⁻²)", "kg·m⁻¹·s⁻²" when no unit was declared for it. */
/* The derived SI unit of dimension d, to show beside its base units
 * ("kg·m·s⁻² (N)": a newcomer reads a force, not a product), or NULL. */
static const char *si_name(Dim d) {
  static const char *const units[][2] = {{"N", "N"}, {"Pa", "Pa"}, {"J", "J = N·m"}, {"W", "W"}, {"V", "V"},
                                         {"ohm", "Ω"}, {"Pa*s", "Pa·s"}, {"N*s/m", "N·s/m"}};
  for (size_t i = 0; i < sizeof units / sizeof *units; i++) {
    const Unit *u = unit_parse(units[i][0], (Pos){0});
    if (u && memcmp(&u->dim, &d, sizeof d) == 0) return units[i][1];
  }
  return NULL;
}

static const char *show(Q q) {
  const char *base = dim_is_none(q.dim) ? "1" : dim_text(q.dim);
  if (q.kind != Q_KNOWN) return "a number";
  const char *si = !q.label && !dim_is_none(q.dim) ? si_name(q.dim) : NULL;
  if (si) return xprintf("%s (%s)", base, si);
  if (!q.label || strcmp(q.label, base) == 0) return dim_is_none(q.dim) ? "dimensionless" : base;
  return xprintf("%s (%s)", q.label, dim_is_none(q.dim) ? "dimensionless" : base);
}

/* ---- scopes ------------------------------------------------------------------ */

static Class *class_named(Checker *C, const char *name) {
  return name ? hashmap_get(&C->prog->class_by_name, name) : NULL;
}

static void declare(Scope *s, Member **mbs, int n) {
  for (int i = 0; i < n; i++) {
    Member *m = mbs[i];
    if (m->kind == M_PARAM || m->kind == M_VAR || m->kind == M_ALIAS || m->kind == M_FUN)
      hashmap_put(&s->names, m->name, m);
    else if (m->kind == M_FOR) declare(s, m->body, m->nbody);
  }
}

static void add_class(Checker *C, Scope *s, Class *c, HashMap *seen, int depth) {
  if (!c || depth > 200 || hashmap_get(seen, c->name)) return;
  hashmap_put(seen, c->name, c);
  for (int i = 0; i < c->nsupers; i++) add_class(C, s, class_named(C, c->supers[i].name), seen, depth + 1);
  declare(s, c->members, c->nmembers);
}

static Scope *scope_of(Checker *C, Class *c) {
  Scope *s = hashmap_get(&C->scopes, c->name);
  if (s) return s;
  s = xalloc(sizeof *s);
  s->cls = c;
  HashMap seen = {0};
  add_class(C, s, c, &seen, 0);
  hashmap_put(&C->scopes, c->name, s);
  return s;
}

/* ---- names ------------------------------------------------------------------- */

typedef struct Found { Member *m; Scope *scope; } Found;

static Env *env_find(Env *env, const char *name) {
  for (; env; env = env->next)
    if (env->name == name) return env;
  return NULL;
}

/* a.b.c: the member c, through the declared classes of a and b. */
static Found lookup_ref(Checker *C, Scope *s, const Ref *r) {
  Member *m = NULL;
  for (int i = 0; i < r->nsegs; i++) {
    if (i > 0) {
      Class *c = m && m->kind == M_VAR && m->type ? class_named(C, m->type->name) : NULL;
      if (!c) return (Found){0};
      s = scope_of(C, c);
    }
    m = hashmap_get(&s->names, r->segs[i].name);
    if (!m) return (Found){0};
  }
  return (Found){m, s};
}

/* A parameter's or variable's declared quantity; an alias of one name is
 * that name's. */
static Q member_q(Checker *C, Found f, int depth) {
  Member *m = f.m;
  if (m->kind == M_PARAM || (m->kind == M_VAR && !m->type)) return q_unit(m->unit.unit);
  if (m->kind == M_ALIAS && m->nrefs == 1 && depth < 50) {
    Found g = lookup_ref(C, f.scope, &m->refs[0]);
    if (g.m) return member_q(C, g, depth + 1);
  }
  return q_unknown();
}

static Q ref_q(Ctx *x, const Ref *r) {
  const char *first = r->segs[0].name;
  if (r->nsegs == 1) {
    Env *b = env_find(x->env, first);
    if (b) return b->q;
  }
  Found f = lookup_ref(x->C, x->scope, r);
  if (f.m) return member_q(x->C, f, 0);
  if (r->nsegs == 1 && strcmp(first, "time") == 0) return q_known(seconds(), "s");
  return q_unknown();
}

/* ---- expressions --------------------------------------------------------------- */

static Q expr_q(Ctx *x, Expr *e);

/* Two quantities that must agree (the terms of a sum, the branches of an
 * if, the arguments of min): what stands for both. */
static Q same(Ctx *x, Q a, Q b, Pos pos, const char *what) {
  if (a.kind == Q_KNOWN && b.kind == Q_KNOWN) {
    if (!dim_equal(a.dim, b.dim)) report(x->C, pos, "%s differ: %s and %s", what, show(a), show(b));
    return a;
  }
  if (a.kind == Q_KNOWN) return a;
  if (b.kind == Q_KNOWN) return b;
  return a.kind == Q_UNKNOWN || b.kind == Q_UNKNOWN ? q_unknown() : q_num();
}

static void need_none(Ctx *x, Q q, Pos pos, const char *what) {
  if (q.kind == Q_KNOWN && !dim_is_none(q.dim))
    report(x->C, pos, "%s must be dimensionless (or in radians), not %s", what, show(q));
}

static void need_dim(Ctx *x, Q q, Dim want, const char *want_text, Pos pos, const char *what) {
  if (q.kind == Q_KNOWN && !dim_equal(q.dim, want)) report(x->C, pos, "%s must be in %s, not %s", what, want_text, show(q));
}

/* The value of an exponent written with numbers only (2, -1, 1/4, 0.25). */
static bool const_number(const Expr *e, double *v) {
  double a, b;
  switch (e->kind) {
  case EX_NUM: *v = e->num; return true;
  case EX_UNARY:
    if (e->op != OP_NEG || !const_number(e->lhs, &a)) return false;
    *v = -a;
    return true;
  case EX_BINARY:
    if (!const_number(e->lhs, &a) || !const_number(e->rhs, &b)) return false;
    switch (e->op) {
    case OP_ADD: *v = a + b; return true;
    case OP_SUB: *v = a - b; return true;
    case OP_MUL: *v = a * b; return true;
    case OP_DIV: *v = a / b; return isfinite(*v);
    default: return false;
    }
  default: return false;
  }
}

/* base^exponent: the exponent dimensionless; a dimension raised to a
 * number written out, in whole twelfths (sqrt, ^(1/3), ^0.25). */
static Q power_q(Ctx *x, Q base, Expr *exponent, Pos pos) {
  need_none(x, expr_q(x, exponent), exponent->pos, "an exponent");
  if (base.kind != Q_KNOWN) return base;
  if (dim_is_none(base.dim)) return q_known(dim_none(), NULL);
  double v;
  if (!const_number(exponent, &v)) {
    if (units_strict) warn_at(pos, "%s raised to a power that is not a number: not checked", show(base));
    return q_unknown();
  }
  double twelfths = v * DIM_DEN;
  Dim d;
  if (fabs(twelfths - nearbyint(twelfths)) > 1e-9 || fabs(twelfths) > 1e4 ||
      !dim_pow(base.dim, (long)nearbyint(twelfths), DIM_DEN, &d)) {
    report(x->C, pos, "%s raised to %g has no dimension", show(base), v);
    return q_unknown();
  }
  return q_known(d, NULL);
}

static Q product_q(Q a, Q b, bool divide) {
  if (a.kind == Q_UNKNOWN || b.kind == Q_UNKNOWN) return q_unknown();
  if (a.kind == Q_NUM && b.kind == Q_NUM) return q_num();
  const char *label = b.kind == Q_NUM ? a.label : a.kind == Q_NUM && !divide ? b.label : NULL;   /* 2*Q is m3/s */
  return q_known(divide ? dim_div(a.dim, b.dim) : dim_mul(a.dim, b.dim), label);
}

static bool is_zero(const Expr *e) {
  while (e->kind == EX_UNARY && e->op == OP_NEG) e = e->lhs;
  return e->kind == EX_NUM && e->num == 0;
}

/* A sum: a bare number added to a dimension (1 + 3e-8*p) hides a unit
 * (1/Pa in the 3e-8, or Pa in the 1): unknown, unless it is 0. */
static Q sum_q(Ctx *x, Expr *e, Q a, Q b, const char *what) {
  Q s = same(x, a, b, e->pos, what);
  if (s.kind != Q_KNOWN || dim_is_none(s.dim)) return s;
  if ((a.kind == Q_NUM && !is_zero(e->lhs)) || (b.kind == Q_NUM && !is_zero(e->rhs))) return q_unknown();
  return s;
}

static Q binary_q(Ctx *x, Expr *e) {
  Q a = expr_q(x, e->lhs);
  if (e->op == OP_POW) return power_q(x, a, e->rhs, e->pos);
  Q b = expr_q(x, e->rhs);
  switch (e->op) {
  case OP_ADD: return sum_q(x, e, a, b, "the terms of '+'");
  case OP_SUB: return sum_q(x, e, a, b, "the terms of '-'");
  case OP_MUL: return product_q(a, b, false);
  case OP_DIV: return product_q(a, b, true);
  case OP_AND: case OP_OR: return q_num();
  default: same(x, a, b, e->pos, xprintf("the sides of '%s'", op_text(e->op))); return q_num();
  }
}

/* A fun: its body with its parameters bound to the arguments' quantities,
 * in the scope of the class that declares it. */
static Q fun_q(Ctx *x, Expr *call, Found f) {
  Member *fn = f.m;
  if (x->C->depth > 100) return q_unknown();
  Env *env = NULL;
  for (int i = 0; i < call->nargs && i < fn->nfparams; i++) {
    Env *b = xalloc(sizeof *b);
    *b = (Env){fn->fparams[i], expr_q(x, call->args[i]), env};
    env = b;
  }
  Ctx inner = {x->C, f.scope, env};
  x->C->depth++;
  Q r = expr_q(&inner, fn->value);
  x->C->depth--;
  return r;
}

static Q arg_q(Ctx *x, Expr *call, int i) { return i < call->nargs ? expr_q(x, call->args[i]) : q_unknown(); }
static Pos arg_pos(Expr *call, int i) { return i < call->nargs ? call->args[i]->pos : call->pos; }

static void need_time(Ctx *x, Expr *call, int i, const char *what) {
  need_dim(x, arg_q(x, call, i), seconds(), "s", arg_pos(call, i), what);
}

/* step(from, to, at), ramp(t0, t1, v0, v1), sine(amp, f, phase, offset),
 * pulse(low, high, t_on, width, period): times in s, levels alike. */
static Q signal_q(Ctx *x, Expr *e, int fn) {
  const char *name = builtin_name((BuiltinFn)fn);
  Pos p = e->pos;
  switch (fn) {
  case FN_STEP:
    need_time(x, e, 2, "the time of step()");
    return same(x, arg_q(x, e, 0), arg_q(x, e, 1), p, "the levels of step()");
  case FN_RAMP:
    need_time(x, e, 0, "the start of ramp()");
    need_time(x, e, 1, "the end of ramp()");
    return same(x, arg_q(x, e, 2), arg_q(x, e, 3), p, "the levels of ramp()");
  case FN_SINE: {
    Dim hz = dim_div(dim_none(), seconds());
    need_dim(x, arg_q(x, e, 1), hz, "Hz", arg_pos(e, 1), "the frequency of sine()");
    if (e->nargs > 2) need_none(x, arg_q(x, e, 2), arg_pos(e, 2), "the phase of sine()");
    Q amp = arg_q(x, e, 0);
    return e->nargs > 3 ? same(x, amp, arg_q(x, e, 3), p, "the amplitude and offset of sine()") : amp;
  }
  default:
    for (int i = 2; i < e->nargs; i++) need_time(x, e, i, xprintf("argument %d of %s()", i + 1, name));
    return same(x, arg_q(x, e, 0), arg_q(x, e, 1), p, "the levels of pulse()");
  }
}

static Q builtin_q(Ctx *x, Expr *e, int fn) {
  const char *name = builtin_name((BuiltinFn)fn);
  switch (fn) {
  case FN_SQRT: {
    Q a = arg_q(x, e, 0);
    if (a.kind != Q_KNOWN) return a;
    Dim d;
    if (!dim_pow(a.dim, 1, 2, &d)) { report(x->C, e->pos, "sqrt() of %s has no dimension", show(a)); return q_unknown(); }
    return q_known(d, NULL);
  }
  case FN_ABS: case FN_FLOOR: return arg_q(x, e, 0);
  case FN_SIGN: arg_q(x, e, 0); return q_num();
  case FN_ATAN2:
    same(x, arg_q(x, e, 0), arg_q(x, e, 1), e->pos, "the arguments of atan2()");
    return q_num();
  case FN_HYPOT: return same(x, arg_q(x, e, 0), arg_q(x, e, 1), e->pos, "the arguments of hypot()");
  case FN_MIN: case FN_MAX: {
    Q r = arg_q(x, e, 0);
    for (int i = 1; i < e->nargs; i++) r = same(x, r, arg_q(x, e, i), e->pos, xprintf("the arguments of %s()", name));
    return r;
  }
  case FN_POW: return e->nargs == 2 ? power_q(x, arg_q(x, e, 0), e->args[1], e->pos) : q_unknown();
  case FN_STEP: case FN_RAMP: case FN_SINE: case FN_PULSE: return signal_q(x, e, fn);
  default:   /* sin, exp, log, tanh, ...: a dimensionless argument, a number */
    for (int i = 0; i < e->nargs; i++) need_none(x, arg_q(x, e, i), arg_pos(e, i), xprintf("the argument of %s()", name));
    return q_num();
  }
}

static Q call_q(Ctx *x, Expr *e) {
  const Ref *callee = &e->ref;
  const char *name = callee->segs[callee->nsegs - 1].name;
  if (!env_find(x->env, callee->segs[0].name) && (callee->nsegs > 1 || hashmap_get(&x->scope->names, name))) {
    Found f = lookup_ref(x->C, x->scope, callee);
    if (f.m && f.m->kind == M_FUN) return fun_q(x, e, f);
    return q_unknown();
  }
  if (strcmp(name, "der") == 0) {
    Q a = arg_q(x, e, 0);
    if (a.kind != Q_KNOWN) return a;
    return q_known(dim_div(a.dim, seconds()), a.label ? xprintf("%s/s", a.label) : NULL);
  }
  if (strcmp(name, "pre") == 0) return arg_q(x, e, 0);
  int fn = builtin_lookup(name);
  if (fn < 0) return q_unknown();   /* table(), sweep() */
  return builtin_q(x, e, fn);
}

static Q expr_q(Ctx *x, Expr *e) {
  if (!e) return q_unknown();
  switch (e->kind) {
  case EX_NUM: case EX_STR: return q_num();
  case EX_REF: return ref_q(x, &e->ref);
  case EX_TUPLE: return q_unknown();
  case EX_UNARY: {
    Q a = expr_q(x, e->lhs);
    return e->op == OP_NOT ? q_num() : a;
  }
  case EX_IF:
    expr_q(x, e->cond);
    return same(x, expr_q(x, e->lhs), expr_q(x, e->rhs), e->pos, "the branches of 'if'");
  case EX_BINARY: return binary_q(x, e);
  case EX_CALL: return call_q(x, e);
  }
  return q_unknown();
}

/* ---- members ------------------------------------------------------------------- */

/* A port: a tuple, an alias of several names, a component. */
static bool is_port(Ctx *x, Expr *e) {
  if (e->kind == EX_TUPLE) return true;
  if (e->kind != EX_REF) return false;
  Found f = lookup_ref(x->C, x->scope, &e->ref);
  for (int depth = 0; f.m && depth < 50; depth++) {
    if (f.m->kind == M_VAR) return f.m->type != NULL;
    if (f.m->kind != M_ALIAS) return false;
    if (f.m->nrefs != 1) return true;
    f = lookup_ref(x->C, f.scope, &f.m->refs[0]);
  }
  return false;
}

/* ---- ports and their domains ------------------------------------------------------ */

/* A port's domain: declared (alias left = (p1, Q1) [hydraulic]) or deduced
 * from the units of its potential and its flow. */
static const char *const domain_what[] = {
  [DOM_NONE] = "", [DOM_HYDRAULIC] = "pressure, volumetric flow", [DOM_TRANSLATIONAL] = "force, velocity",
  [DOM_ROTATIONAL] = "torque, angular velocity", [DOM_ELECTRICAL] = "voltage, current",
  [DOM_THERMAL] = "temperature, heat flow", [DOM_SIGNAL] = "signals",
};

/* (potential, flow) of each domain; a mechanical port may carry a position
 * instead of a velocity. */
static const struct { PortDomain dom; const char *a, *b; } domain_units[] = {
  {DOM_HYDRAULIC, "Pa", "m3/s"}, {DOM_TRANSLATIONAL, "N", "m/s"}, {DOM_TRANSLATIONAL, "N", "m"},
  {DOM_ROTATIONAL, "N*m", "rad/s"}, {DOM_ROTATIONAL, "N*m", "rad"}, {DOM_ELECTRICAL, "V", "A"},
  {DOM_THERMAL, "K", "W"},
};

typedef struct Port {
  int n;                /* elements; -1: not a port this pass follows */
  Q q[8];
  PortDomain dom;       /* DOM_NONE: unknown */
  bool declared;        /* dom written on the alias */
  bool swapped;         /* its units are (flow, potential) of dom */
  Member *alias;        /* NULL for a tuple */
  const char *name;     /* as written in the relation */
} Port;

static bool unit_is(Q q, const char *text) {
  return q.kind == Q_KNOWN && dim_equal(q.dim, unit_parse(text, (Pos){0})->dim);
}

static void deduce_domain(Port *p) {
  if (p->n != 2) return;
  for (size_t i = 0; i < sizeof domain_units / sizeof *domain_units; i++) {
    bool straight = unit_is(p->q[0], domain_units[i].a) && unit_is(p->q[1], domain_units[i].b);
    bool crossed = unit_is(p->q[1], domain_units[i].a) && unit_is(p->q[0], domain_units[i].b);
    if (!straight && !crossed) continue;
    if (!p->declared) p->dom = domain_units[i].dom;
    p->swapped = crossed && !straight;
    return;
  }
}

static const char *ref_text(const Ref *r) {
  const char *s = "";
  for (int i = 0; i < r->nsegs; i++) s = xprintf("%s%s%s%s", s, i ? "." : "", r->segs[i].name, r->segs[i].index ? "[…]" : "");
  return s;
}

/* The port an expression of a connection stands for. */
static Port port_of(Ctx *x, Expr *e) {
  Port p = {.n = -1};
  if (e->kind == EX_TUPLE) {
    p.n = e->nargs < 8 ? e->nargs : 8;
    for (int i = 0; i < p.n; i++) p.q[i] = expr_q(x, e->args[i]);
    p.name = "the tuple";
    deduce_domain(&p);
    return p;
  }
  if (e->kind != EX_REF) return p;
  p.name = ref_text(&e->ref);
  Found f = lookup_ref(x->C, x->scope, &e->ref);
  for (int depth = 0; f.m && f.m->kind == M_ALIAS && f.m->nrefs == 1 && depth < 50; depth++)
    f = lookup_ref(x->C, f.scope, &f.m->refs[0]);
  if (!f.m || f.m->kind != M_ALIAS) return p;
  p.alias = f.m;
  p.n = f.m->nrefs < 8 ? f.m->nrefs : 8;
  for (int i = 0; i < p.n; i++) {
    Found g = lookup_ref(x->C, f.scope, &f.m->refs[i]);
    p.q[i] = g.m ? member_q(x->C, g, 0) : q_unknown();
  }
  p.dom = (PortDomain)f.m->domain;
  p.declared = p.dom != DOM_NONE;
  deduce_domain(&p);
  return p;
}

static const char *port_desc(const Port *p) {
  if (p->dom == DOM_NONE) return xprintf("'%s'", p->name);
  if (p->dom == DOM_SIGNAL) return xprintf("'%s', a signal port", p->name);
  return xprintf("'%s', a %s port (%s)", p->name, port_domain_name(p->dom), domain_what[p->dom]);
}

static void quote_port(const Port *p) {
  if (!p->alias) return;
  const char *elems = "";
  for (int i = 0; i < p->n; i++) elems = xprintf("%s%s%s", elems, i ? ", " : "", show(p->q[i]));
  note_at(p->alias->pos, "'%s' is declared here: (%s)", p->alias->name, elems);
}

/* rel a.right = b.left: the same domain, potential against potential. */
static void check_join(Ctx *x, Member *rel) {
  Port l = port_of(x, rel->lhs), r = port_of(x, rel->rhs);
  if (l.n < 0 || r.n < 0 || l.n != r.n) return;   /* components, or flatten's error */
  bool bad = false;
  if (l.dom != DOM_NONE && r.dom != DOM_NONE && l.dom != r.dom)
    bad = report(x->C, rel->pos, "joins %s to %s", port_desc(&l), port_desc(&r));
  else if (l.dom != DOM_NONE && l.dom == r.dom && l.swapped != r.swapped)
    bad = report(x->C, rel->pos, "joins %s to %s with potential and flow swapped", port_desc(&l), port_desc(&r));
  else
    for (int i = 0; i < l.n && !bad; i++)
      if (l.q[i].kind == Q_KNOWN && r.q[i].kind == Q_KNOWN && !dim_equal(l.q[i].dim, r.q[i].dim))
        bad = report(x->C, rel->pos, "joins %s to %s: element %d is %s on the left, %s on the right", port_desc(&l),
                     port_desc(&r), i + 1, show(l.q[i]), show(r.q[i]));
  if (bad) { quote_port(&l); quote_port(&r); }
}

/* An alias of two names: its declared domain against its variables, and
 * the potential first. */
static void check_alias(Ctx *x, Member *m) {
  if (m->nrefs != 2) return;
  Port p = {.n = 2, .alias = m, .name = m->name, .dom = (PortDomain)m->domain};
  p.declared = p.dom != DOM_NONE;
  for (int i = 0; i < 2; i++) {
    Found g = lookup_ref(x->C, x->scope, &m->refs[i]);
    p.q[i] = g.m ? member_q(x->C, g, 0) : q_unknown();
  }
  PortDomain declared = p.dom;
  p.dom = DOM_NONE;
  p.declared = false;
  deduce_domain(&p);
  if (p.swapped)
    report(x->C, m->pos, "port '%s' has its flow first: (%s, %s); a %s port is (%s)", m->name, show(p.q[0]),
           show(p.q[1]), port_domain_name(p.dom), domain_what[p.dom]);
  else if (declared != DOM_NONE && declared != DOM_SIGNAL && p.dom != DOM_NONE && p.dom != declared)
    report(x->C, m->domain_pos, "port '%s' is declared %s, but its variables are (%s, %s), a %s port", m->name,
           port_domain_name(declared), show(p.q[0]), show(p.q[1]), port_domain_name(p.dom));
}

static void check_equation(Ctx *x, Member *m) {
  if (is_port(x, m->lhs) || is_port(x, m->rhs)) { check_join(x, m); return; }   /* a connection */
  Q l = expr_q(x, m->lhs), r = expr_q(x, m->rhs);
  if (l.kind == Q_KNOWN && r.kind == Q_KNOWN && !dim_equal(l.dim, r.dim))
    report(x->C, m->pos, "left side is %s, right side %s", show(l), show(r));
}

/* A declaration's value against its declared unit. */
static void check_value(Ctx *x, Member *m) {
  Q v = expr_q(x, m->value);
  /* a dimensionless value is the number of the declared unit: (4 + 0.1*T)*1e-4 [1/K] */
  if (m->unit.unit && v.kind == Q_KNOWN && !dim_is_none(v.dim) && !dim_equal(v.dim, m->unit.unit->dim))
    report(x->C, m->value->pos, "'%s' is declared in %s, but its value is %s", m->name,
           show(q_unit(m->unit.unit)), show(v));
}

/* Modifications Class(p = value): each value against the parameter's unit
 * in that class; the values are read where the modification is written. */
static void check_mods(Ctx *x, TypeRef *t, int depth) {
  Class *c = t ? class_named(x->C, t->name) : NULL;
  if (!c || depth > 200) return;
  Scope *target = scope_of(x->C, c);
  for (int i = 0; i < t->nmods; i++) {
    Mod *mod = &t->mods[i];
    if (mod->type) { check_mods(x, mod->type, depth + 1); continue; }
    Found f = lookup_ref(x->C, target, &mod->target);
    if (!f.m || !mod->value) continue;
    Q want = member_q(x->C, f, 0);
    if (want.kind == Q_UNKNOWN && mod->unit.unit && !mod->unit.unit->identity)
      warn_at(mod->unit.pos, "'%s' declares no unit: the value in %s is converted to SI", 
              mod->target.segs[mod->target.nsegs - 1].name, mod->unit.unit->text);
    Q v = mod->unit.unit ? q_unit(mod->unit.unit) : expr_q(x, mod->value);
    if (want.kind == Q_KNOWN && v.kind == Q_KNOWN && !dim_equal(want.dim, v.dim))
      report(x->C, mod->pos, "'%s' is in %s, the value given it %s", mod->target.segs[mod->target.nsegs - 1].name,
             show(want), show(v));
  }
}

static void warn_undeclared(Member *m) {
  if (!units_strict || m->unit.unit) return;
  if (m->kind == M_PARAM || (m->kind == M_VAR && !m->type))
    warn_at(m->pos, "'%s' has no declared unit: the relations that use it are not checked", m->name);
}

static void check_members(Ctx *x, Member **mbs, int n) {
  for (int i = 0; i < n; i++) {
    Member *m = mbs[i];
    warn_undeclared(m);
    switch (m->kind) {
    case M_PARAM: if (m->value) check_value(x, m); break;
    case M_VAR:
      if (m->type) check_mods(x, m->type, 0);
      else if (m->value) check_value(x, m);
      break;
    case M_EQ: {   /* its sides read again, for now (a class is checked once) */
      bool once = eq_sides(m, true);
      check_equation(x, m);
      if (once) eq_done(m);
      break;
    }
    case M_ALIAS: check_alias(x, m); break;
    case M_FOR: {
      expr_q(x, m->lhs);
      expr_q(x, m->rhs);
      Env loop = {m->name, q_num(), x->env};
      Ctx in = {x->C, x->scope, &loop};
      check_members(&in, m->body, m->nbody);
      break;
    }
    case M_FUN: {   /* its body on its own, the parameters unknown (calls check it with theirs) */
      Env *env = NULL;
      for (int k = 0; k < m->nfparams; k++) {
        Env *b = xalloc(sizeof *b);
        *b = (Env){m->fparams[k], q_unknown(), env};
        env = b;
      }
      Ctx in = {x->C, x->scope, env};
      expr_q(&in, m->value);
      break;
    }
    default: break;
    }
  }
}

static void reach_type(Checker *C, TypeRef *t, int depth);
static void reach_members(Checker *C, Member **mbs, int n, int depth);

/* The class, then every class it reaches: supers, components, class choices. */
static void reach(Checker *C, Class *c, int depth) {
  if (!c || depth > 200 || hashmap_get(&C->checked, c->name)) return;
  hashmap_put(&C->checked, c->name, c);
  Ctx x = {C, scope_of(C, c), NULL};
  check_members(&x, c->members, c->nmembers);
  for (int i = 0; i < c->nsupers; i++) reach(C, class_named(C, c->supers[i].name), depth + 1);
  reach_members(C, c->members, c->nmembers, depth + 1);
}

static void reach_members(Checker *C, Member **mbs, int n, int depth) {
  for (int i = 0; i < n; i++) {
    if (mbs[i]->kind == M_VAR && mbs[i]->type) reach_type(C, mbs[i]->type, depth);
    if (mbs[i]->kind == M_FOR) reach_members(C, mbs[i]->body, mbs[i]->nbody, depth);
  }
}

static void reach_type(Checker *C, TypeRef *t, int depth) {
  reach(C, class_named(C, t->name), depth);
  for (int i = 0; i < t->nmods; i++)
    if (t->mods[i].type) reach_type(C, t->mods[i].type, depth + 1);
}

/* ---- tasks ------------------------------------------------------------------------- */

static void check_output_units(Ctx *x, Ref *refs, UnitSpec *units, int n, const char *what) {
  for (int i = 0; units && i < n; i++) {
    if (!units[i].unit) continue;
    Q q = ref_q(x, &refs[i]);
    if (q.kind == Q_KNOWN && !dim_equal(q.dim, units[i].unit->dim))
      report(x->C, units[i].pos, "'%s' is %s: it cannot be %s in %s", refs[i].segs[refs[i].nsegs - 1].name, show(q),
             what, show(q_unit(units[i].unit)));
  }
}

static void check_task(Checker *C, Task *t) {
  Class *root = class_named(C, t->on.name);
  if (!root) return;
  reach(C, root, 0);
  Ctx x = {C, scope_of(C, root), NULL};
  check_mods(&x, &t->on, 0);
  for (int i = 0; i < t->ngivens; i++) {
    Given *g = &t->givens[i];
    Q want = ref_q(&x, &g->target);
    Q v = g->unit.unit ? q_unit(g->unit.unit) : expr_q(&x, g->value);
    if (want.kind == Q_KNOWN && v.kind == Q_KNOWN && !dim_equal(want.dim, v.dim))
      report(C, g->unit.unit ? g->unit.pos : g->value->pos, "'%s' is in %s, the value given it %s",
             g->target.segs[g->target.nsegs - 1].name, show(want), show(v));
  }
  check_output_units(&x, t->finds, t->find_units, t->nfinds, "found");
  check_output_units(&x, t->plots, t->plot_units, t->nplots, "plotted");
}

static void finish(Checker *C) {
  if (C->errors > MAX_REPORTS) fprintf(stderr, "nutc: %d more unit errors\n", C->errors - MAX_REPORTS);
  if (C->errors) nutc_unwind();
}

void units_check_task(Program *prog, Task *task) {
  if (units_off || (!units_declared && !units_strict)) return;   /* nothing declares a unit */
  Checker C = {.prog = prog};
  check_task(&C, task);
  finish(&C);
}

void units_check_class(Program *prog, Class *cls) {
  if (units_off || (!units_declared && !units_strict)) return;
  Checker C = {.prog = prog};
  reach(&C, cls, 0);
  finish(&C);
}

void units_check_program(Program *prog) {
  if (units_off || (!units_declared && !units_strict)) return;
  Checker C = {.prog = prog};
  for (int i = 0; i < prog->classes.len; i++) reach(&C, prog->classes.data[i], 0);
  for (int i = 0; i < prog->tasks.len; i++) check_task(&C, prog->tasks.data[i]);
  finish(&C);
}
