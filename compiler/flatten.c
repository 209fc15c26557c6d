/*
 * flatten.c — from classes to the flat model of one task.
 *
 * 1. instantiate: build the instance tree of the task's class.  Members of
 *    supers are merged first (a subclass may redefine a param's default);
 *    modifications flow down from the task and from declarations, the
 *    outermost winning; components are created on first use so that a
 *    binding `Elastance(oil = oil)` may name a sibling declared later.
 * 2. relations: every instance's equations, methods and `for` loops are
 *    resolved to flat expressions; `alias = alias` becomes element-wise
 *    equalities; `a = b` between two variables is merged by union-find.
 * 3. task: givens, finds and settings.
 */
#include "optimize.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define MAX_INST_DEPTH 200
#define MAX_FUN_DEPTH 100
#define MAX_FX_HEIGHT 10000      /* a fun call, once inlined: its levels */
#define MAX_FX_TERMS 1000000     /* its terms, before folding and after */
#define MAX_ARRAY 100000000

NutcLimits nutc_limits = {10000000, 30000000, 100000000};

typedef struct Inst Inst;

typedef enum { SYM_PARAM, SYM_VAR, SYM_COMP, SYM_ALIAS, SYM_FUN } SymKind;

/* A modification on its way down: mod->target.segs[depth..] is still to go;
 * its value is resolved in scope (NULL: task level, constants only). */
typedef struct ModApp { Mod *mod; Inst *scope; int depth; } ModApp;
typedef VEC(ModApp) ModList;

/* What only some symbols need, per instance: values that a modification
 * gives, and components' (allocated when needed, in the scratch pool; a
 * param's or var's is only the first two fields: read the rest only of a
 * SYM_COMP). */
typedef struct SymMore {
  Expr *value; Inst *value_scope;   /* PARAM, VAR: the modification's value; COMP: a binding */
  Inst **comps;        /* COMP: one per element (size or 1) */
  ModList mods;        /* COMP: modifications aimed at it */
  TypeRef *type;       /* COMP: class (after class choice) */
} SymMore;

typedef struct Sym {   /* 40 bytes: a model has one per member per instance */
  SymKind kind : 8;
  signed char state;   /* COMP: 0 pending, 1 being built, 2 done */
  bool value_const;    /* value from the task: numbers only */
  bool created;        /* PARAM: has its FParam */
  int size;            /* arrays: element count; 0 for scalars */
  int id;              /* PARAM: param id; VAR: first var id */
  Member *decl;
  Inst *owner;
  SymMore *more;       /* NULL: an unmodified param or var, an alias, a function */
} Sym;
_Static_assert(sizeof(Sym) <= 40, "Sym grew");

static SymMore *sym_more(Sym *s) {   /* a component array of 10^6 elements has 2*10^6 modified params */
  if (!s->more) s->more = scratch_alloc(s->kind == SYM_COMP ? sizeof *s->more : offsetof(SymMore, comps));
  return s->more;
}

/* The value to resolve: a modification's, else the declaration's (a
 * param's default, a var's start value); and the instance it is in. */
static Expr *sym_value(const Sym *s) {
  if (s->more) return s->more->value;
  return s->kind == SYM_PARAM || s->kind == SYM_VAR ? s->decl->value : NULL;
}
static Inst *sym_scope(const Sym *s) {
  if (s->value_const) return NULL;
  return s->more && s->more->value_scope ? s->more->value_scope : s->owner;
}

/* The names a class declares (with its supers'), once per class: name →
 * index + 1 into each instance's array of symbols, and the symbols as
 * declared, which every instance starts from. */
typedef struct ClassSyms { HashMap index; Sym *init; int n; bool taken; } ClassSyms;

struct Inst {
  const char *path;
  Class *cls;
  Inst *parent;
  int depth;
  ClassSyms *cs;       /* its class's names */
  Sym *syms;           /* by cs->index */
  VEC(Member *) members;
  bool alone;          /* the only instance of its class, which has no supers and is none:
                          its equations are read once (eq_sides for now) */
  TypeRef *chosen;     /* the class choice that made its class, or NULL (as declared) */
};

/* Loop variables and function arguments while resolving an expression. */
typedef struct Env {
  struct Env *up;
  const char *name;
  bool is_int; long ival;
  FExpr *arg;
} Env;

typedef VEC(int) IdList;

typedef struct Flat {
  Model *m;
  long elems, iterations;  /* against nutc_limits */
  VEC(Inst *) insts;
  VEC(Sym *) param_syms;   /* by param id */
  VEC(struct VarStart { int var; Sym *sym; }) var_starts;   /* the vars with a start value to resolve
                              (their values are final when the var is made: mods come first) */
  VEC(int) param_state;    /* 0 unresolved, 1 resolving, 2 done */
  int fun_depth;
  long fun_work;            /* nodes resolved inside the outermost call being inlined */
  int biggest_array;        /* of components, so far: memory_blame's */
  Expr *fun_call;           /* the outermost call being inlined, for fun_work's error */
  const char *fun_name;     /* and the function it calls */
  Optim *optim;             /* while the objective and constraints resolve: their aggregates */
  HashMap class_members;   /* class name → its members with inheritance (MemberList), once per class */
  HashMap class_syms;      /* class name → ClassSyms */
  /* Leaves that do not depend on the instance's variables (numbers,
   * parameters, time) by the syntax node they come from: a `for` or a
   * component array resolves the same node many times, and one FExpr serves
   * them all (nothing changes a leaf once made) */
  struct { const Expr *key; FExpr *val; } leaves[1 << 14];
  /* Values of params and start values by syntax node and scope: the
   * elements of a component array share their modifications' values */
  struct { const Expr *key; const Inst *scope; FExpr *val; } values[1 << 12];
  bool leaf_once; FExpr *no_leaf;   /* an equation read for now: its leaves are not kept */
  VEC(int) conn_l, conn_r; bool conn_busy;   /* flatten_eq's scratch */
  IdList port_ids;          /* record_ports' scratch */
} Flat;

static FExpr **leaf_slot(Flat *F, const Expr *e) {
  if (F->leaf_once) { F->no_leaf = NULL; return &F->no_leaf; }   /* e goes with its equation */
  size_t h = (size_t)(((uintptr_t)e * 0x9E3779B97F4A7C15ull) >> 50) & ((1u << 14) - 1);
  if (F->leaves[h].key != e) { F->leaves[h].key = e; F->leaves[h].val = NULL; }
  return &F->leaves[h].val;
}

typedef struct MemberList { Member **data; int len; } MemberList;

static Sym *inst_sym(Inst *in, const char *name) {
  intptr_t k = (intptr_t)hashmap_get(&in->cs->index, name);
  return k ? &in->syms[k - 1] : NULL;
}

static Inst *force_comp(Flat *F, Sym *s, int elem, Pos use);
static FExpr *resolve_expr(Flat *F, Expr *e, Inst *scope, Env *env);
static double const_eval(Flat *F, FExpr *e, Pos pos);

/* A param's value or a var's start value, resolved once per syntax node and
 * scope: `var seg[N]: RCSegment(R = Rtot/N)` gives every element the same
 * FExpr (nothing changes an FExpr once made; see leaves above). */
static FExpr *resolve_value(Flat *F, Expr *e, Inst *scope) {
  size_t h = (size_t)((((uintptr_t)e ^ ((uintptr_t)scope << 7)) * 0x9E3779B97F4A7C15ull) >> 52) & ((1u << 12) - 1);
  if (F->values[h].key == e && F->values[h].scope == scope) return F->values[h].val;
  FExpr *v = resolve_expr(F, e, scope, NULL);
  F->values[h].key = e; F->values[h].scope = scope; F->values[h].val = v;
  return v;
}

/* ---- names ----------------------------------------------------------------------- */
static const char *child_path(const char *base, const char *name, int index) {
  if (index > 0) return *base ? xprintf("%s.%s[%d]", base, name, index) : xprintf("%s[%d]", name, index);
  return *base ? xprintf("%s.%s", base, name) : name;
}

static const char *class_of(Inst *in) { return in->cls->name; }

/* "; did you mean 'X'?" among the program's classes. */
static const char *class_hint(Program *prog, const char *name) {
  const char **names = xalloc(sizeof *names * (size_t)(prog->classes.len + 1));
  for (int i = 0; i < prog->classes.len; i++) names[i] = prog->classes.data[i]->name;
  return did_you_mean(name, names, prog->classes.len);
}

/* ... among the members of an instance and, for a name that starts a
 * reference (scope), the names in scope too (for variables, a fun's
 * arguments) and `time`. */
static const char *member_hint(Inst *in, bool scope, Env *env, const char *name) {
  int n = 0;
  for (Env *e = env; scope && e; e = e->up) n++;
  const char **names = xalloc(sizeof *names * (size_t)(in->members.len + n + 1));
  n = 0;
  for (int i = 0; i < in->members.len; i++)
    if (in->members.data[i]->kind <= M_ALIAS || in->members.data[i]->kind == M_FUN) names[n++] = in->members.data[i]->name;
  for (Env *e = env; scope && e; e = e->up) names[n++] = e->name;
  if (scope) names[n++] = "time";
  return did_you_mean(name, names, n);
}

static Class *lookup_class(Flat *F, TypeRef *t) {
  Class *c = hashmap_get(&F->m->prog->class_by_name, t->name);
  if (!c) error_at(t->pos, "unknown class '%s'%s", t->name, class_hint(F->m->prog, t->name));
  return c;
}

/* c and all its bases, each once (a lattice of diamonds has exponentially
 * many paths), into *seen; true as soon as `stop` is among them. */
static bool ancestors(Flat *F, Class *c, HashMap *seen, Class *stop, int depth) {
  if (c == stop) return true;
  if (depth > MAX_INST_DEPTH || hashmap_get(seen, c->name)) return false;
  hashmap_put(seen, c->name, c);
  for (int i = 0; i < c->nsupers; i++) {
    Class *s = hashmap_get(&F->m->prog->class_by_name, c->supers[i].name);
    if (s && ancestors(F, s, seen, stop, depth + 1)) return true;
  }
  return false;
}

static bool is_subclass(Flat *F, Class *c, Class *base) {
  HashMap seen = {0};
  return ancestors(F, c, &seen, base, 0);
}

/* got's bases and want's (inheritance is acyclic: cycles are reported
 * when members are collected) meet somewhere. */
static bool share_base(Flat *F, Class *got, HashMap *want_bases, HashMap *seen, int depth) {
  if (hashmap_get(want_bases, got->name)) return true;
  if (depth > MAX_INST_DEPTH || hashmap_get(seen, got->name)) return false;
  hashmap_put(seen, got->name, got);
  for (int i = 0; i < got->nsupers; i++) {
    Class *s = hashmap_get(&F->m->prog->class_by_name, got->supers[i].name);
    if (s && share_base(F, s, want_bases, seen, depth + 1)) return true;
  }
  return false;
}

/* A class choice may put a subclass of the declared class, or of one of its
 * bases, in its place: `var oil: HLP22` may become MIL5606 when both are
 * Liquids (DESIGN.md's `task cold on Drive(oil: MIL5606(T = -20))`). */
static bool may_replace(Flat *F, Class *got, Class *want) {
  HashMap want_bases = {0}, seen = {0};
  ancestors(F, want, &want_bases, NULL, 0);
  return share_base(F, got, &want_bases, &seen, 0);
}

/* ---- members with inheritance ---------------------------------------------------- */
typedef VEC(Class *) ClassStack;

static void collect_members(Flat *F, Inst *in, Class *c, ClassStack *stack, HashMap *seen) {
  if (stack->len > MAX_INST_DEPTH)   /* before the scan below, linear in the depth */
    error_at(c->pos, "inheritance nested deeper than %d (does class '%s' inherit from itself?)", MAX_INST_DEPTH, c->name);
  for (int i = 0; i < stack->len; i++)
    if (stack->data[i] == c) {
      if (i == stack->len - 1) error_at(c->pos, "inheritance cycle: class '%s' is its own super", c->name);
      const char *chain = "";   /* in the arena: error_at unwinds, a Buf would leak */
      for (int j = i; j < stack->len; j++) chain = xprintf("%s%s -> ", chain, stack->data[j]->name);
      error_at(c->pos, "inheritance cycle: %s%s", chain, c->name);
    }
  if (hashmap_get(seen, c->name)) return;   /* diamond: each base once */
  hashmap_put(seen, c->name, c);
  vec_push(stack, c);
  for (int i = 0; i < c->nsupers; i++)
    collect_members(F, in, lookup_class(F, &c->supers[i]), stack, seen);
  stack->len--;
  for (int i = 0; i < c->nmembers; i++) vec_push(&in->members, c->members[i]);
}

/* ---- symbols ------------------------------------------------------------------------- */
static bool declares_name(Member *mb) {
  return mb->kind == M_PARAM || mb->kind == M_VAR || mb->kind == M_ALIAS || mb->kind == M_FUN;
}

/* While a class's names are collected (its first instance): the symbols
 * as declared, by value, and their index by name, which become the
 * ClassSyms (one copy of each symbol, not a second map). */
typedef struct SymBuild { HashMap index; VEC(Sym) list; Inst *in; } SymBuild;

static Sym *add_sym(SymBuild *sb, Member *mb, SymKind kind) {
  intptr_t k = (intptr_t)hashmap_get(&sb->index, mb->name);
  if (k) {
    Sym *old = &sb->list.data[k - 1];
    /* a subclass may give an inherited parameter a new default */
    if (old->kind == SYM_PARAM && kind == SYM_PARAM && old->decl != mb) {
      old->decl = mb;   /* and so its value */
      return NULL;
    }
    report_at(mb->pos, "error", "duplicate declaration of '%s' in class '%s'", mb->name, class_of(sb->in));
    if (old->kind == SYM_COMP && kind == SYM_COMP)   /* a subclass refining an inherited component */
      note_at(old->decl->pos, "previous declaration of '%s' is here; a component keeps its declared class, and a "
              "subclass of it is chosen where the class is used: '%s(%s: %s)'", mb->name, class_of(sb->in), mb->name,
              mb->type->name);
    else
      note_at(old->decl->pos, "previous declaration of '%s' is here", mb->name);
    nutc_unwind();
  }
  vec_push(&sb->list, ((Sym){.kind = kind, .decl = mb}));
  hashmap_put(&sb->index, mb->name, (void *)(intptr_t)sb->list.len);
  return &sb->list.data[sb->list.len - 1];
}

static int new_param(Flat *F, Inst *in, Sym *s) {
  FParam p = {0};
  p.name = child_path(in->path, s->decl->name, 0);
  p.pos = s->decl->pos;
  if (s->decl->kind == M_PARAM) p.unit = s->decl->unit.unit;
  vec_push(&F->m->params, p);
  vec_push(&F->param_syms, s);
  vec_push(&F->param_state, 0);
  return F->m->params.len - 1;
}

/* One more variable, relation or instance: the model stays within nutc_limits. */
static void count_elem(Flat *F, Pos pos) {
  if (++F->elems > nutc_limits.elems)
    error_at(pos, "model too large: more than %ld variables, relations and instances (the limit)",
             nutc_limits.elems);
}

static int new_var(Flat *F, const char *name, Pos pos, Sym *s) {
  count_elem(F, pos);
  FVar v = {0};
  v.name = name; v.pos = pos;
  v.der_of = -1; v.der = -1;
  vec_push(&F->m->rep, F->m->vars.len);
  vec_push(&F->m->vars, v);
  if (s && sym_value(s)) vec_push(&F->var_starts, ((struct VarStart){F->m->vars.len - 1, s}));
  return F->m->vars.len - 1;
}

/* ---- parameters: resolved lazily, evaluated when a size needs them --------------- */
static void resolve_param(Flat *F, int id) {
  if (F->param_state.data[id] == 2) return;
  Sym *s = F->param_syms.data[id];
  FParam *p = &F->m->params.data[id];
  if (F->param_state.data[id] == 1) error_at(p->pos, "parameter '%s' is defined in terms of itself", p->name);
  F->param_state.data[id] = 1;
  if (sym_value(s)) {
    FExpr *v = resolve_value(F, sym_value(s), sym_scope(s));
    p = &F->m->params.data[id];
    p->value = v;
    p->is_num = v->kind == FX_NUM;
    p->num = v->kind == FX_NUM ? v->num : 0;
  }
  F->param_state.data[id] = 2;
}

static double param_value(Flat *F, int id, Pos use) {
  resolve_param(F, id);
  FParam *p = &F->m->params.data[id];
  p->structural = true;
  if (!p->value) error_at(use, "parameter '%s' has no value", p->name);
  return const_eval(F, p->value, use);
}

static double call_value(BuiltinFn fn, double *a, int n) {
  switch (fn) {
  case FN_SIN: return sin(a[0]);     case FN_COS: return cos(a[0]);
  case FN_TAN: return tan(a[0]);     case FN_ASIN: return asin(a[0]);
  case FN_ACOS: return acos(a[0]);   case FN_ATAN: return atan(a[0]);
  case FN_ATAN2: return atan2(a[0], a[1]);
  case FN_EXP: return exp(a[0]);     case FN_LOG: return log(a[0]);
  case FN_LOG10: return log10(a[0]); case FN_SQRT: return sqrt(a[0]);
  case FN_ABS: return fabs(a[0]);    case FN_SIGN: return (a[0] > 0) - (a[0] < 0);
  case FN_TANH: return tanh(a[0]);   case FN_SINH: return sinh(a[0]);
  case FN_COSH: return cosh(a[0]);   case FN_POW: return pow(a[0], a[1]);
  case FN_HYPOT: return hypot(a[0], a[1]);  case FN_FLOOR: return floor(a[0]);
  case FN_ASINH: return asinh(a[0]); case FN_ACOSH: return acosh(a[0]);
  case FN_ATANH: return atanh(a[0]);
  case FN_MIN: case FN_MAX: {
    double r = a[0];
    for (int i = 1; i < n; i++) r = fn == FN_MIN ? fmin(r, a[i]) : fmax(r, a[i]);
    return r;
  }
  default: return NAN;
  }
}

/* Value of an expression made of numbers and parameters (sizes, indices,
 * bounds, sweep limits, task settings). */
static double const_eval(Flat *F, FExpr *e, Pos pos) {
  switch (e->kind) {
  case FX_NUM: return e->num;
  case FX_PARAM: return param_value(F, e->id, pos);
  case FX_UNARY: {
    double a = const_eval(F, e->a, pos);
    return e->op == OP_NEG ? -a : !a;
  }
  case FX_BINARY: {
    double a = const_eval(F, e->a, pos), b = const_eval(F, e->b, pos);
    switch (e->op) {
    case OP_ADD: return a + b;  case OP_SUB: return a - b;
    case OP_MUL: return a * b;  case OP_DIV: return a / b;
    case OP_POW: return pow(a, b);
    case OP_LT: return a < b;   case OP_LE: return a <= b;
    case OP_GT: return a > b;   case OP_GE: return a >= b;
    case OP_EQ: return a == b;  case OP_NE: return a != b;
    case OP_AND: return a && b; case OP_OR: return a || b;
    default: return NAN;
    }
  }
  case FX_IF: return const_eval(F, fx_cond(e), pos) ? const_eval(F, e->a, pos) : const_eval(F, e->b, pos);
  case FX_CALL:
    if (e->id < FN_STEP && e->nargs <= 8) {
      double a[8];
      for (int i = 0; i < e->nargs; i++) a[i] = const_eval(F, e->args[i], pos);
      return call_value(e->id, a, e->nargs);
    }
    break;
  default: break;
  }
  error_at(e->pos.file ? e->pos : pos, "expected a constant expression (numbers and parameters only)");
}

static Env *env_find(Env *env, const char *name);

/* Indices and bounds are mostly numbers, loop variables and sums of them:
 * those are evaluated here, without building flat expressions. */
static bool quick_int(Expr *e, Env *env, double *v) {
  double a, b;
  switch (e->kind) {
  case EX_NUM: *v = e->num; return true;
  case EX_REF: {
    if (e->ref.nsegs != 1 || e->ref.segs[0].index) return false;
    Env *bound = env_find(env, e->ref.segs[0].name);
    if (!bound || !bound->is_int) return false;
    *v = (double)bound->ival;
    return true;
  }
  case EX_UNARY:
    if (e->op != OP_NEG || !quick_int(e->lhs, env, &a)) return false;
    *v = -a;
    return true;
  case EX_BINARY:
    if ((e->op != OP_ADD && e->op != OP_SUB && e->op != OP_MUL) || !quick_int(e->lhs, env, &a) ||
        !quick_int(e->rhs, env, &b))
      return false;
    *v = e->op == OP_ADD ? a + b : e->op == OP_SUB ? a - b : a * b;
    return true;
  default: return false;
  }
}

/* A whole number of magnitude at most limit (what names it in the errors). */
static long int_value_max(Flat *F, Expr *e, Inst *scope, Env *env, const char *what, long limit) {
  double v;
  if (!quick_int(e, env, &v)) v = const_eval(F, resolve_expr(F, e, scope, env), e->pos);
  if (!isfinite(v) || v != floor(v)) error_at(e->pos, "%s must be a whole number, not %.17g", what, v);
  if (fabs(v) > (double)limit) error_at(e->pos, "%s is %.17g; the limit is %ld", what, v, limit);
  return (long)v;
}

static long int_value(Flat *F, Expr *e, Inst *scope, Env *env, const char *what) {
  return int_value_max(F, e, scope, env, what, MAX_ARRAY);
}

/* ---- modifications ------------------------------------------------------------------- */
/* The class choice on the way from where ma was written down to in (an
 * instance whose class was chosen, by a choice that does not carry ma in
 * its own parentheses): the choice, not the modification, left it without
 * its target. */
static Inst *choice_between(Inst *in, ModApp *ma) {
  for (Inst *up = in; up && up != ma->scope; up = up->parent) {
    TypeRef *c = up->chosen;
    if (c && !(ma->mod >= c->mods && ma->mod < c->mods + c->nmods)) return up;
  }
  return NULL;
}

static void check_mod_targets(Inst *in, ModList *mods) {
  for (int i = 0; i < mods->len; i++) {
    ModApp *ma = &mods->data[i];
    RefSeg *seg = &ma->mod->target.segs[ma->depth];
    Inst *chosen = inst_sym(in, seg->name) ? NULL : choice_between(in, ma);
    if (chosen) {
      if (chosen == in)
        report_at(chosen->chosen->pos, "error", "class '%s' chosen for '%s' has no member '%s', which a modification "
                  "of '%s' sets", class_of(in), in->path, seg->name, in->path);
      else
        report_at(chosen->chosen->pos, "error", "class '%s' chosen for '%s' makes '%s' of class '%s', which has no "
                  "member '%s' that a modification sets", class_of(chosen), chosen->path, in->path, class_of(in),
                  seg->name);
      note_at(seg->pos, "'%s' is modified here: choose a class that has it, or change the modification", seg->name);
      nutc_unwind();
    }
    if (!inst_sym(in, seg->name))
      error_at(seg->pos, "class '%s' has no member '%s' to modify%s", class_of(in), seg->name,
               member_hint(in, false, NULL, seg->name));
    if (seg->index) error_at(seg->pos, "an array element cannot be modified on its own; modify the whole array");
  }
}

static void apply_value_mods(Flat *F, Inst *in, ModList *mods) {
  (void)F;
  for (int i = 0; i < mods->len; i++) {
    ModApp *ma = &mods->data[i];
    if (ma->depth != ma->mod->target.nsegs - 1) continue;
    Sym *s = inst_sym(in, ma->mod->target.segs[ma->depth].name);
    Mod *mod = ma->mod;
    if (s->kind == SYM_PARAM || (s->kind == SYM_VAR)) {
      if (mod->type) error_at(mod->pos, "'%s' is not a component; only a component's class can be chosen", s->decl->name);
      sym_more(s)->value = mod->value;
      s->more->value_scope = ma->scope;
      s->value_const = ma->scope == NULL;
    } else if (s->kind == SYM_ALIAS || s->kind == SYM_FUN) {
      error_at(mod->pos, "'%s' cannot be modified", s->decl->name);
    }
  }
}

/* ---- instantiation ---------------------------------------------------------------------- */
static ClassSyms *class_syms(Inst *in) {
  SymBuild sb = {.in = in};
  for (int i = 0; i < in->members.len; i++) {
    Member *mb = in->members.data[i];
    if (!declares_name(mb)) continue;
    switch (mb->kind) {
    case M_PARAM: add_sym(&sb, mb, SYM_PARAM); break;
    case M_VAR:
      add_sym(&sb, mb, mb->type ? SYM_COMP : SYM_VAR);
      if (mb->type && mb->value) error_at(mb->value->pos, "a component has no start value; modify its variables instead");
      break;
    case M_ALIAS: add_sym(&sb, mb, SYM_ALIAS); break;
    case M_FUN: add_sym(&sb, mb, SYM_FUN); break;
    default: break;
    }
  }
  ClassSyms *cs = scratch_alloc(sizeof *cs);   /* the pass's only: release_flat gives its tables back */
  cs->index = sb.index;
  cs->n = sb.list.len;
  vec_push(&sb.list, ((Sym){0}));   /* init[n]: room for the copy's +1 below */
  cs->init = sb.list.data;
  return cs;
}

/* The instance's symbols: its class's, as declared. */
static void declare_members(Flat *F, Inst *in) {
  ClassSyms *cs = hashmap_get(&F->class_syms, in->cls->name);
  if (!cs) {
    cs = class_syms(in);
    hashmap_put(&F->class_syms, in->cls->name, cs);
  }
  in->cs = cs;
  if (!cs->taken) {   /* the first instance takes the symbols as declared (a class of 10^6 vars: 40 MB) */
    in->syms = cs->init;
    cs->taken = true;
  } else {            /* the others copy what the first leaves as declared: kind and declaration */
    in->syms = scratch_alloc(sizeof(Sym) * (size_t)(cs->n + 1));
    for (int i = 0; i < cs->n; i++) in->syms[i] = (Sym){.kind = cs->init[i].kind, .decl = cs->init[i].decl};
  }
  for (int i = 0; i < cs->n; i++) {
    Sym *s = &in->syms[i];
    s->owner = in;
    if (s->kind == SYM_COMP) sym_more(s)->type = s->decl->type;
  }
}

static void create_params(Flat *F, Inst *in) {
  for (int i = 0; i < in->members.len; i++) {
    Member *mb = in->members.data[i];
    if (mb->kind != M_PARAM) continue;
    Sym *s = inst_sym(in, mb->name);
    if (s->decl == mb && !s->created) { s->id = new_param(F, in, s); s->created = true; }
  }
}

static int array_size(Flat *F, Member *mb, Inst *in) {
  if (!mb->dim) return 0;
  long n = int_value_max(F, mb->dim, in, NULL, "an array size", nutc_limits.array);
  if (n < 1) error_at(mb->dim->pos, "array size of '%s' must be at least 1, not %ld", mb->name, n);
  if (n > nutc_limits.array)
    error_at(mb->dim->pos, "array size of '%s' is %ld; the limit is %ld", mb->name, n, nutc_limits.array);
  return (int)n;
}

static void create_vars(Flat *F, Inst *in) {
  for (int i = 0; i < in->members.len; i++) {
    Member *mb = in->members.data[i];
    if (mb->kind != M_VAR || mb->type) continue;
    Sym *s = inst_sym(in, mb->name);
    s->size = array_size(F, mb, in);
    int n = s->size ? s->size : 1;
    for (int k = 0; k < n; k++) {
      int id = new_var(F, child_path(in->path, mb->name, s->size ? k + 1 : 0), mb->pos, s);
      if (k == 0) s->id = id;
    }
  }
}

/* Hand each component the modifications aimed below it, and note class
 * choices and bindings. */
static void route_comp_mods(Flat *F, Inst *in, ModList *mods) {
  for (int i = 0; i < in->members.len; i++) {
    Member *mb = in->members.data[i];
    if (mb->kind != M_VAR || !mb->type) continue;
    Sym *s = inst_sym(in, mb->name);
    if (s->decl != mb) continue;
    for (int k = 0; k < mb->type->nmods; k++) {
      ModApp ma = {&mb->type->mods[k], in, 0};
      vec_push(&s->more->mods, ma);
    }
  }
  for (int i = 0; i < mods->len; i++) {
    ModApp *ma = &mods->data[i];
    Ref *t = &ma->mod->target;
    Sym *s = inst_sym(in, t->segs[ma->depth].name);
    if (s->kind != SYM_COMP) {
      if (ma->depth < t->nsegs - 1)
        error_at(t->segs[ma->depth + 1].pos, "'%s' is not a component", s->decl->name);
      continue;
    }
    if (ma->depth < t->nsegs - 1) {
      ModApp down = {ma->mod, ma->scope, ma->depth + 1};
      vec_push(&s->more->mods, down);
    } else if (ma->mod->type) {
      Class *want = lookup_class(F, s->decl->type), *got = lookup_class(F, ma->mod->type);
      if (!may_replace(F, got, want))
        error_at(ma->mod->type->pos, "class '%s' cannot replace '%s', the class of '%s': it is not a subclass "
                 "of '%s' or of one of its bases", got->name, want->name, s->decl->name, want->name);
      s->more->type = ma->mod->type;
      for (int k = 0; k < ma->mod->type->nmods; k++) {
        ModApp inner = {&ma->mod->type->mods[k], ma->scope, 0};
        vec_push(&s->more->mods, inner);
      }
    } else {
      s->more->value = ma->mod->value;    /* binding: resolved when forced */
      s->more->value_scope = ma->scope;
      if (!ma->scope)   /* a task: a class choice keeps the declaration's bindings */
        error_at(ma->mod->pos, "a component can only be bound inside a class (a task's class choice keeps the bindings of the declaration: choose the class alone, or change the binding in the class)");
    }
  }
}

static Inst *instantiate(Flat *F, Class *cls, const char *path, Inst *parent, ModList *mods, TypeRef *chosen) {
  count_elem(F, cls->pos);
  Inst *in = scratch_alloc(sizeof *in);
  in->path = path; in->cls = cls; in->parent = parent; in->chosen = chosen;
  in->depth = parent ? parent->depth + 1 : 0;
  if (in->depth > MAX_INST_DEPTH)
    error_at(cls->pos, "component cycle: instances nested deeper than %d (does class '%s' contain itself?)",
             MAX_INST_DEPTH, cls->name);
  for (Inst *up = parent; up; up = up->parent)
    if (up->cls == cls) error_at(cls->pos, "component cycle: class '%s' contains itself (at '%s')", cls->name, path);
  vec_push(&F->insts, in);
  MemberList *ml = hashmap_get(&F->class_members, cls->name);
  if (ml) {   /* every instance of a class has the same members: shared */
    in->members.data = ml->data;
    in->members.len = in->members.cap = ml->len;
  } else {
    ClassStack stack = {0};
    HashMap seen = {0};
    collect_members(F, in, cls, &stack, &seen);
    ml = xalloc(sizeof *ml);
    ml->data = in->members.data;
    ml->len = in->members.len;
    hashmap_put(&F->class_members, cls->name, ml);
  }
  declare_members(F, in);
  check_mod_targets(in, mods);
  apply_value_mods(F, in, mods);
  create_params(F, in);
  route_comp_mods(F, in, mods);
  create_vars(F, in);
  return in;
}

/* At least how many variables, relations and instances one instance of cls
 * makes: its members as far as they are known (a class's members are known
 * once it has an instance; one not yet built counts as 1), arrays by their
 * sizes when written as numbers, `for`s as nothing. */
static double class_min_elems(Flat *F, Class *cls, int depth) {
  MemberList *ml = hashmap_get(&F->class_members, cls->name);
  if (!ml || depth > 8) return 1;
  double n = 1;
  for (int i = 0; i < ml->len; i++) {
    Member *mb = ml->data[i];
    if (mb->kind == M_EQ || mb->kind == M_METHOD) { n += 1; continue; }
    if (mb->kind != M_VAR) continue;
    double size = mb->dim && mb->dim->kind == EX_NUM && mb->dim->num >= 1 ? mb->dim->num : 1;
    Class *sub = mb->type ? hashmap_get(&F->m->prog->class_by_name, mb->type->name) : NULL;
    n += size * (sub ? class_min_elems(F, sub, depth + 1) : 1);
  }
  return n;
}

/* An array of n components is refused before it is built when its
 * elements alone would pass the model's limit: `var e[9e6]: E` ran out of
 * memory without a location. */
static void check_array_elems(Flat *F, Member *decl, Class *cls, int n) {
  double each = class_min_elems(F, cls, 0), total = (double)F->elems + (double)(n - 1) * each;
  if (total > (double)nutc_limits.elems)
    error_at(decl->dim->pos, "the array '%s' of %d components of class '%s' makes at least %.0f variables, relations "
             "and instances (%.0f each); the limit of a model is %ld", decl->name, n, cls->name, total, each, nutc_limits.elems);
  if (n > F->biggest_array) {   /* what to blame when memory runs out (nothing is allocated then) */
    F->biggest_array = n;
    memory_blame(decl->dim->pos, xprintf("the array '%s' of %d components of class '%s' makes at least %.0f "
                                         "variables, relations and instances; make it smaller", decl->name, n, cls->name, total));
  }
}

/* Builds (or binds) component s; components are built on first use. */
static Inst *force_comp(Flat *F, Sym *s, int elem, Pos use) {
  SymMore *c = s->more;   /* every component has one */
  if (s->state == 2) return c->comps[elem];
  if (s->state == 1) error_at(use, "component '%s' is used in its own modifications", s->decl->name);
  s->state = 1;
  Inst *in = s->owner;
  if (c->value) {   /* bound to an existing instance */
    Expr *e = c->value;
    if (e->kind != EX_REF) error_at(e->pos, "a component must be bound to a component");
    Sym *target = NULL;
    Inst *scope = c->value_scope, *bound = NULL;
    /* resolve a dotted component reference */
    for (int i = 0; i < e->ref.nsegs; i++) {
      RefSeg *seg = &e->ref.segs[i];
      target = inst_sym(scope, seg->name);
      if (!target || target->kind != SYM_COMP)
        error_at(seg->pos, "'%s' is not a component of class '%s'", seg->name, class_of(scope));
      int k = 0;
      if (seg->index) k = (int)int_value(F, seg->index, scope, NULL, "an index") - 1;
      bound = force_comp(F, target, k < 0 ? 0 : k, seg->pos);
      scope = bound;
    }
    Class *want = lookup_class(F, c->type);
    if (!is_subclass(F, bound->cls, want))
      error_at(e->pos, "'%s' is of class '%s', not of '%s' as '%s' needs", bound->path,
               bound->cls->name, want->name, s->decl->name);
    c->comps = xalloc(sizeof(Inst *));
    c->comps[0] = bound;
    s->size = 0;
  } else {
    Class *cls = lookup_class(F, c->type);
    s->size = array_size(F, s->decl, in);
    int n = s->size ? s->size : 1;
    c->comps = scratch_alloc(sizeof(Inst *) * (size_t)n);
    for (int k = 0; k < n; k++) {
      c->comps[k] = instantiate(F, cls, child_path(in->path, s->decl->name, s->size ? k + 1 : 0), in, &c->mods,
                                c->type != s->decl->type ? c->type : NULL);
      if (k == 0 && n > 1) check_array_elems(F, s->decl, cls, n);
    }
  }
  s->state = 2;
  return c->comps[elem];
}

static void force_all(Flat *F) {
  for (int i = 0; i < F->insts.len; i++) {
    Inst *in = F->insts.data[i];
    for (int k = 0; k < in->members.len; k++) {
      Member *mb = in->members.data[k];
      if (mb->kind != M_VAR || !mb->type) continue;
      Sym *s = inst_sym(in, mb->name);
      if (s->decl == mb) force_comp(F, s, 0, mb->pos);
    }
  }
}

/* ---- references ------------------------------------------------------------------------ */
typedef enum { T_VAR, T_PARAM, T_COMP, T_ALIAS, T_FUN, T_TIME, T_LOOP, T_ARG, T_ARRAY } TargetKind;

typedef struct Target {
  TargetKind kind;
  int id;             /* VAR, PARAM */
  long ival;          /* LOOP */
  FExpr *arg;         /* ARG */
  Sym *sym;           /* ALIAS, FUN, ARRAY */
  Inst *inst;         /* COMP, and the owner of ALIAS/FUN */
} Target;

static Env *env_find(Env *env, const char *name) {
  for (; env; env = env->up)
    if (env->name == name) return env;
  return NULL;
}

static int elem_index(Flat *F, Sym *s, RefSeg *seg, Inst *scope, Env *env) {
  if (!seg->index) return -1;
  if (!s->size) error_at(seg->pos, "'%s' is not an array", seg->name);
  long k = int_value(F, seg->index, scope, env, "an index");
  if (k < 1 || k > s->size) error_at(seg->index->pos, "index %ld out of range 1..%d of '%s'", k, s->size, seg->name);
  return (int)k - 1;
}

static Target resolve_ref(Flat *F, Ref *ref, Inst *scope, Env *env) {
  Target t = {0};
  RefSeg *seg0 = &ref->segs[0];
  Env *bound = env_find(env, seg0->name);
  if (bound) {
    if (ref->nsegs > 1 || seg0->index) error_at(seg0->pos, "'%s' is a number here, not a component", seg0->name);
    if (bound->is_int) { t.kind = T_LOOP; t.ival = bound->ival; }
    else { t.kind = T_ARG; t.arg = bound->arg; }
    return t;
  }
  if (!scope) error_at(seg0->pos, "'%s': a task-level modification must be a constant", seg0->name);
  Inst *in = scope;
  for (int i = 0; i < ref->nsegs; i++) {
    RefSeg *seg = &ref->segs[i];
    Sym *s = inst_sym(in, seg->name);
    if (!s) {
      if (i == 0 && ref->nsegs == 1 && strcmp(seg->name, "time") == 0) { t.kind = T_TIME; return t; }
      if (i == 0) error_at(seg->pos, "unknown name '%s' in class '%s'%s", seg->name, class_of(in), member_hint(in, true, env, seg->name));
      error_at(seg->pos, "'%s' (class '%s') has no member '%s'%s", in->path, class_of(in), seg->name,
               member_hint(in, false, NULL, seg->name));
    }
    bool last = i == ref->nsegs - 1;
    if (s->kind == SYM_COMP) {
      if (s->state != 2) force_comp(F, s, 0, seg->pos);
      int k = elem_index(F, s, seg, scope, env);
      if (s->size && k < 0 && !last) error_at(seg->pos, "'%s' is an array: give an index", seg->name);
      in = s->more->comps[k < 0 ? 0 : k];
      if (last) { t.kind = T_COMP; t.inst = in; t.sym = s; return t; }
      continue;
    }
    if (!last) error_at(ref->segs[i + 1].pos, "'%s' is not a component", seg->name);
    int k = s->kind == SYM_VAR ? elem_index(F, s, seg, scope, env) : -1;
    if (s->kind != SYM_VAR && seg->index) error_at(seg->pos, "'%s' is not an array", seg->name);
    switch (s->kind) {
    case SYM_PARAM: t.kind = T_PARAM; t.id = s->id; break;
    case SYM_VAR:
      if (s->size && k < 0) { t.kind = T_ARRAY; t.sym = s; break; }
      t.kind = T_VAR; t.id = s->id + (k < 0 ? 0 : k);
      break;
    case SYM_ALIAS: t.kind = T_ALIAS; break;
    case SYM_FUN: t.kind = T_FUN; break;
    default: break;
    }
    t.sym = s; t.inst = in;
    return t;
  }
  return t;
}

/* ---- expressions ------------------------------------------------------------------------- */
static int der_var(Flat *F, int x, Pos pos) {
  Model *m = F->m;
  if (m->vars.data[x].der_of >= 0) error_at(pos, "der() of a derivative: write the second derivative with a velocity variable");
  if (m->vars.data[x].der >= 0) return m->vars.data[x].der;
  int d = new_var(F, xprintf("der(%s)", m->vars.data[x].name), pos, NULL);
  m->vars.data[d].der_of = x;
  m->vars.data[x].der = d;
  return d;
}

static FExpr *resolve_call(Flat *F, Expr *e, Inst *scope, Env *env);

static FExpr *ref_value(Flat *F, Expr *e, Inst *scope, Env *env) {
  Target t = resolve_ref(F, &e->ref, scope, env);
  switch (t.kind) {
  case T_VAR: return fx_var(t.id, e->pos);
  case T_PARAM: {
    FExpr **slot = leaf_slot(F, e);
    if (*slot && (*slot)->kind == FX_PARAM && (*slot)->id == t.id) return *slot;
    FExpr *p = fx_num(0, e->pos); p->kind = FX_PARAM; p->id = t.id;
    return *slot = p;
  }
  case T_TIME: {
    FExpr **slot = leaf_slot(F, e);
    if (*slot && (*slot)->kind == FX_TIME) return *slot;
    FExpr *p = fx_num(0, e->pos); p->kind = FX_TIME;
    return *slot = p;
  }
  case T_LOOP: return fx_num((double)t.ival, e->pos);
  case T_ARG: return t.arg;
  case T_COMP: error_at(e->pos, "'%s' is a component, not a number", e->ref.segs[e->ref.nsegs - 1].name);
  case T_ALIAS: error_at(e->pos, "'%s' is an alias (a port); it can only be connected to another alias", t.sym->decl->name);
  case T_FUN: error_at(e->pos, "'%s' is a function: call it with arguments", t.sym->decl->name);
  case T_ARRAY: error_at(e->pos, "'%s' is an array: give an index", t.sym->decl->name);
  }
  return NULL;
}

static void fun_work_exceeded(Flat *F);

static FExpr *resolve_expr(Flat *F, Expr *e, Inst *scope, Env *env) {
  if (F->fun_depth && ++F->fun_work > MAX_FX_TERMS) fun_work_exceeded(F);
  switch (e->kind) {
  case EX_NUM: {
    FExpr **slot = leaf_slot(F, e);
    if (!*slot || (*slot)->kind != FX_NUM) *slot = fx_num(e->num, e->pos);
    return *slot;
  }
  case EX_STR: error_at(e->pos, "a string is not a number");
  case EX_REF: return ref_value(F, e, scope, env);
  case EX_CALL: return resolve_call(F, e, scope, env);
  case EX_UNARY: return fx_un(e->op, resolve_expr(F, e->lhs, scope, env), e->pos);
  case EX_BINARY: {
    FExpr *a = resolve_expr(F, e->lhs, scope, env), *b = resolve_expr(F, e->rhs, scope, env);
    FExpr *r = fx_bin(e->op, a, b, e->pos);
    return r;
  }
  case EX_IF: {
    FExpr *r = fx_num(0, e->pos);
    r->kind = FX_IF;
    r->cond_ = resolve_expr(F, e->cond, scope, env);
    r->a = resolve_expr(F, e->lhs, scope, env);
    r->b = resolve_expr(F, e->rhs, scope, env);
    return r;
  }
  case EX_TUPLE: error_at(e->pos, "a tuple is only allowed in an alias declaration");
  }
  return NULL;
}

/* The tree a call stands for once inlined (an argument counts as often as
 * the body names it, so f(u) = u + u nested 60 deep is 2^60 terms) stays
 * within what the recursive passes after flattening can take: at most
 * MAX_FX_HEIGHT levels and MAX_FX_TERMS nodes.  Walked with a stack of its
 * own, and given up on at the limit, so linear in the smaller of the two. */
static void check_inlined(const FExpr *e, Expr *call, const char *fn) {
  typedef struct { const FExpr *e; int h; } Item;
  static Item *st;   /* kept from call to call (reachable: no leak) */
  static size_t cap;
  size_t n = 0;
  long terms = 0;
  if (!e) return;
  if (!cap) { cap = 256; st = malloc(cap * sizeof *st); if (!st) error_at(call->pos, "out of memory"); }
  st[n++] = (Item){e, 1};
  while (n) {
    Item it = st[--n];
    if (++terms > MAX_FX_TERMS)
      error_at(call->pos, "calling '%s' here makes an expression of more than %d terms (the limit): "
               "functions are inlined, and an argument counts as often as it is used", fn, MAX_FX_TERMS);
    if (it.h > MAX_FX_HEIGHT)
      error_at(call->pos, "calling '%s' here makes an expression more than %d levels deep (the limit): "
               "functions are inlined", fn, MAX_FX_HEIGHT);
    const FExpr *kids[3] = {it.e->a, it.e->b, fx_cond(it.e)};
    int nk = it.e->kind == FX_CALL ? it.e->nargs : 0;
    if (n + 3 + (size_t)nk > cap) {
      size_t nc = 2 * (n + 3 + (size_t)nk);
      Item *ns = realloc(st, nc * sizeof *st);
      if (!ns) error_at(call->pos, "out of memory");
      st = ns; cap = nc;
    }
    for (int i = 0; i < 3; i++) if (kids[i]) st[n++] = (Item){kids[i], it.h + 1};
    for (int i = 0; i < nk; i++) if (it.e->args[i]) st[n++] = (Item){it.e->args[i], it.h + 1};
  }
}

static FExpr *inline_fun(Flat *F, Expr *call, Target t, Inst *scope, Env *env) {
  Member *fn = t.sym->decl;
  if (call->nargs != fn->nfparams)
    error_at(call->pos, "function '%s' takes %d argument%s, not %d", fn->name, fn->nfparams,
             fn->nfparams == 1 ? "" : "s", call->nargs);
  if (++F->fun_depth > MAX_FUN_DEPTH) error_at(call->pos, "function '%s' calls itself too deeply (limit %d)", fn->name, MAX_FUN_DEPTH);
  if (F->fun_depth == 1) { F->fun_work = 0; F->fun_call = call; F->fun_name = fn->name; }
  Env *args = NULL;
  for (int i = 0; i < fn->nfparams; i++) {
    Env *a = xalloc(sizeof *a);
    a->name = fn->fparams[i];
    a->arg = resolve_expr(F, call->args[i], scope, env);
    a->up = args;
    args = a;
  }
  FExpr *r = resolve_expr(F, fn->value, t.inst, args);
  check_inlined(r, call, fn->name);
  F->fun_depth--;
  return r;
}

/* The work of inlining is bounded too, not only its result: 40 nested funs
 * called with a constant fold to one number at every level, but resolving
 * them builds 2^40 nodes (it ran out of memory after 19 s). */
static void fun_work_exceeded(Flat *F) {
  Expr *call = F->fun_call;
  error_at(call->pos, "calling '%s' here makes an expression of more than %d terms before folding (the limit): "
           "functions are inlined, and an argument counts as often as it is used", F->fun_name, MAX_FX_TERMS);
}

static Pos call_pos(Expr *e) { return e->ref.segs[0].pos; }

static FExpr *resolve_aggregate(Flat *F, Expr *call, const char *name);

/* sample(e, T[, init]) (language.md, "Sampled relations"): a hidden variable
 * h with the relation h = e, read as pre(h).  Its memory is pre()'s, but a
 * transient writes it only at the sample instants t0 + k*T (emit.c), so that
 * between them it holds e as it was at the last instant; everything e reads
 * that is itself sampled is still the value held before the instant (a unit
 * delay).  In a static or steady task pre(h) is h: sample(e, T) is e. */
static FExpr *resolve_sample(Flat *F, Expr *e, Inst *scope, Env *env) {
  if (e->nargs != 2 && e->nargs != 3)
    error_at(call_pos(e), "sample() takes a value, a period and optionally a start value: sample(e, T[, init])");
  double T = const_eval(F, resolve_expr(F, e->args[1], scope, env), e->args[1]->pos);
  if (!(T > 0) || !isfinite(T)) error_at(e->args[1]->pos, "the sample period must be a positive constant, not %g", T);
  FExpr *init = e->nargs == 3 ? fx_num(const_eval(F, resolve_expr(F, e->args[2], scope, env), e->args[2]->pos), e->pos)
                              : fx_num(0, e->pos);
  FExpr *value = resolve_expr(F, e->args[0], scope, env);
  Model *m = F->m;
  const char *name = xprintf("%s%ssample%d", scope && scope->path[0] ? scope->path : "",
                             scope && scope->path[0] ? "." : "", m->samples.len + 1);
  int h = new_var(F, name, e->pos, NULL);
  m->vars.data[h].start = init;
  m->vars.data[h].uses_pre = true;
  FRel r = {0};
  r.kind = REL_EQ; r.pos = e->pos; r.text = xprintf("%s = the value sample() holds", name);
  r.owner = scope ? scope->path : "";
  r.lhs = fx_var(h, e->pos); r.rhs = value; r.meth = &fmethod_none;
  count_elem(F, e->pos);
  vec_push(&m->rels, r);
  vec_push(&m->samples, ((struct Sample){h, T}));
  FExpr *p = fx_var(h, e->pos);
  p->kind = FX_PRE;
  return p;
}

/* A table file that is there must be one the simulator can read whole: a
 * regular file within the runtime's limit (table.c), not a device or a pipe
 * (table("/dev/zero") grew without bound).  One not there yet is the
 * simulator's to report. */
static void check_table_file(Pos pos, const char *path) {
  struct stat st;
  if (stat(path, &st) != 0) return;
  if (!S_ISREG(st.st_mode)) error_at(pos, "table file '%s' is not a regular file (a table is read from a file, not a device or pipe)", path);
  if (st.st_size > (1L << 30))
    error_at(pos, "table file '%s' has %lld bytes, more than a table may have (%ld)", path, (long long)st.st_size, 1L << 30);
}

static FExpr *resolve_call(Flat *F, Expr *e, Inst *scope, Env *env) {
  const char *name = e->ref.segs[e->ref.nsegs - 1].name;
  bool local = false;
  if (scope && !env_find(env, e->ref.segs[0].name)) {
    if (e->ref.nsegs > 1 || inst_sym(scope, name)) local = true;
  }
  if (local) {
    Target t = resolve_ref(F, &e->ref, scope, env);
    if (t.kind != T_FUN) error_at(e->pos, "'%s' is not a function", name);
    return inline_fun(F, e, t, scope, env);
  }
  if (F->optim && e->nargs == 1) {
    FExpr *a = resolve_aggregate(F, e, name);
    if (a) return a;
  }
  if (strcmp(name, "sample") == 0) return resolve_sample(F, e, scope, env);
  if (strcmp(name, "der") == 0 || strcmp(name, "pre") == 0) {
    if (e->nargs != 1 || e->args[0]->kind != EX_REF)
      error_at(call_pos(e), "%s() takes one variable", name);
    Target t = resolve_ref(F, &e->args[0]->ref, scope, env);
    if (t.kind == T_PARAM) error_at(e->args[0]->pos, "%s() of a parameter: '%s' is constant", name, e->args[0]->ref.segs[e->args[0]->ref.nsegs - 1].name);
    if (t.kind != T_VAR) error_at(e->args[0]->pos, "%s() takes a variable", name);
    if (name[0] == 'd') return fx_var(der_var(F, t.id, e->pos), e->pos);
    FExpr *p = fx_var(t.id, e->pos);
    p->kind = FX_PRE;
    F->m->vars.data[t.id].uses_pre = true;
    return p;
  }
  if (strcmp(name, "table") == 0) {
    if (e->nargs != 1 || e->args[0]->kind != EX_STR) error_at(call_pos(e), "table() takes a file name: table(\"f.csv\")");
    const char *path = e->args[0]->str;
    if (path[0] != '/' && e->pos.file) path = xprintf("%s/%s", pos_file(e->pos)->dir, path);
    check_table_file(e->args[0]->pos, path);
    vec_push(&F->m->tables, path);
    FExpr *r = fx_num(0, e->pos);
    r->kind = FX_TABLE;
    r->id = F->m->tables.len - 1;
    return r;
  }
  if (strcmp(name, "sweep") == 0) error_at(call_pos(e), "sweep() is only allowed as a task's given value");
  int fn = builtin_lookup(name);
  if (fn < 0) {
    const char *names[FN_COUNT + 8];
    int n = 0;
    for (int i = 0; i < FN_COUNT; i++) names[n++] = builtin_name((BuiltinFn)i);
    const char *more[] = {"der", "pre", "table", "sample", "sweep"};
    for (size_t i = 0; i < sizeof more / sizeof *more; i++) names[n++] = more[i];
    const char *hint = did_you_mean(name, names, n);
    if (!*hint && scope) hint = member_hint(scope, false, NULL, name);   /* a fun of the class */
    error_at(call_pos(e), "unknown function '%s'%s", name, hint);
  }
  int arity = builtin_arity(fn);
  int lo = arity, hi = arity;
  if (fn == FN_MIN || fn == FN_MAX) { lo = 2; hi = 64; }
  if (fn == FN_SINE) { lo = 2; hi = 4; }
  if (fn == FN_PULSE) { lo = 4; hi = 5; }
  if (e->nargs < lo || e->nargs > hi) {
    if (lo == hi) error_at(call_pos(e), "%s() takes %d argument%s, not %d", name, lo, lo == 1 ? "" : "s", e->nargs);
    error_at(call_pos(e), "%s() takes %d to %d arguments, not %d", name, lo, hi, e->nargs);
  }
  FExpr **args = xalloc(sizeof *args * (size_t)(e->nargs ? e->nargs : 1));
  for (int i = 0; i < e->nargs; i++) args[i] = resolve_expr(F, e->args[i], scope, env);
  return fx_call(fn, args, e->nargs, e->pos);
}

/* ---- aliases and connections --------------------------------------------------------------- */
typedef VEC(FExpr *) ExprList;


/* The variables of an alias, by id (no expression nodes: connections of
 * ports are merged by id, and big models have many). */
static void alias_ids(Flat *F, Sym *s, Inst *owner, IdList *out, int depth) {
  if (depth > 64) error_at(s->decl->pos, "alias '%s' refers to itself", s->decl->name);
  Member *mb = s->decl;
  for (int i = 0; i < mb->nrefs; i++) {
    Target t = resolve_ref(F, &mb->refs[i], owner, NULL);
    if (t.kind == T_ALIAS) { alias_ids(F, t.sym, t.inst, out, depth + 1); continue; }
    if (t.kind == T_ARRAY) {
      for (int k = 0; k < t.sym->size; k++) vec_push(out, t.sym->id + k);
      continue;
    }
    if (t.kind != T_VAR) error_at(ref_pos(&mb->refs[i]), "an alias holds variables; '%s' is not one", mb->refs[i].segs[mb->refs[i].nsegs - 1].name);
    vec_push(out, t.id);
  }
}

static void expand_alias(Flat *F, Sym *s, Inst *owner, ExprList *out, int depth) {
  IdList ids = {0};
  alias_ids(F, s, owner, &ids, depth);
  for (int i = 0; i < ids.len; i++) vec_push(out, fx_var(ids.data[i], s->decl->pos));
}

/* A reference to an alias or a whole variable array: its variables into
 * ids; false when e is something else. */
static bool ref_ids(Flat *F, Expr *e, Inst *scope, Env *env, IdList *ids) {
  if (e->kind != EX_REF) return false;
  Target t = resolve_ref(F, &e->ref, scope, env);
  if (t.kind == T_ALIAS) alias_ids(F, t.sym, t.inst, ids, 0);
  else if (t.kind == T_ARRAY) for (int k = 0; k < t.sym->size; k++) vec_push(ids, t.sym->id + k);
  else return false;
  return true;
}

/* An alias, or a whole variable array, as a list of variables; NULL when e is neither. */
static ExprList *as_tuple(Flat *F, Expr *e, Inst *scope, Env *env) {
  if (e->kind == EX_TUPLE) {   /* (p, Q): each element an alias, an array or an expression */
    ExprList *l = xalloc(sizeof *l);
    for (int i = 0; i < e->nargs; i++) {
      ExprList *inner = as_tuple(F, e->args[i], scope, env);
      if (inner) for (int k = 0; k < inner->len; k++) vec_push(l, inner->data[k]);
      else vec_push(l, resolve_expr(F, e->args[i], scope, env));
    }
    return l;
  }
  if (e->kind != EX_REF) return NULL;
  Target t = resolve_ref(F, &e->ref, scope, env);
  if (t.kind != T_ALIAS && t.kind != T_ARRAY) return NULL;
  ExprList *l = xalloc(sizeof *l);
  if (t.kind == T_ALIAS) expand_alias(F, t.sym, t.inst, l, 0);
  else for (int k = 0; k < t.sym->size; k++) vec_push(l, fx_var(t.sym->id + k, e->pos));
  return l;
}

static int name_depth(const char *name) {
  int n = 0;
  for (; *name; name++) n += *name == '.';
  return n;
}

/* Merges a and b.  The one declared nearest the task's class names the
 * merged variable (`pm` rather than `a.p2`), then the first declared. */
static void unite(Model *m, int a, int b) {
  a = var_rep(m, a); b = var_rep(m, b);
  if (a == b) return;
  int da = name_depth(m->vars.data[a].name), db = name_depth(m->vars.data[b].name);
  if (db < da || (db == da && b < a)) { int t = a; a = b; b = t; }
  m->rep.data[b] = a;
  if (!m->vars.data[a].start) m->vars.data[a].start = m->vars.data[b].start;
}

static void add_equation(Flat *F, Member *mb, Inst *in, FExpr *lhs, FExpr *rhs) {
  /* a = b between two plain variables: one variable, no relation */
  if (lhs->kind == FX_VAR && rhs->kind == FX_VAR && F->m->vars.data[lhs->id].der_of < 0 &&
      F->m->vars.data[rhs->id].der_of < 0) {
    unite(F->m, lhs->id, rhs->id);
    return;
  }
  FRel r = {0};
  r.kind = REL_EQ; r.pos = mb->pos; r.text = mb->text; r.owner = in->path;
  r.lhs = lhs; r.rhs = rhs; r.meth = &fmethod_none;
  count_elem(F, mb->pos);
  vec_push(&F->m->rels, r);
}

static const char *port_text(Expr *e) {
  if (e->kind == EX_REF) return e->ref.segs[e->ref.nsegs - 1].name;
  return e->kind == EX_TUPLE ? "(...)" : "an expression";
}

static void flatten_eq(Flat *F, Member *mb, Inst *in, Env *env) {
  IdList li = {0}, ri = {0};
  bool scratch = !F->conn_busy;   /* F's lists, reused (not when this nests) */
  if (scratch) {
    F->conn_busy = true;
    li.data = F->conn_l.data; li.cap = F->conn_l.cap;
    ri.data = F->conn_r.data; ri.cap = F->conn_r.cap;
  }
  bool ports = mb->lhs->kind == EX_REF && mb->rhs->kind == EX_REF && ref_ids(F, mb->lhs, in, env, &li) &&
               ref_ids(F, mb->rhs, in, env, &ri) && li.len == ri.len;
  if (ports)   /* port = port: merged by id */
    for (int i = 0; i < li.len; i++) unite(F->m, li.data[i], ri.data[i]);
  if (scratch) {
    F->conn_l.data = li.data; F->conn_l.cap = li.cap;
    F->conn_r.data = ri.data; F->conn_r.cap = ri.cap;
    F->conn_busy = false;
  }
  if (ports) return;
  ExprList *l = as_tuple(F, mb->lhs, in, env), *r = as_tuple(F, mb->rhs, in, env);
  if (l || r) {
    if (!l || !r)
      error_at(mb->pos, "'%s' is a port: it can only be connected to another port (an alias or a tuple)",
               port_text(l ? mb->lhs : mb->rhs));
    if (l->len != r->len)
      error_at(mb->pos, "cannot connect '%s' (%d variables) to '%s' (%d variables)", port_text(mb->lhs), l->len,
               port_text(mb->rhs), r->len);
    for (int i = 0; i < l->len; i++) add_equation(F, mb, in, l->data[i], r->data[i]);
    return;
  }
  add_equation(F, mb, in, resolve_expr(F, mb->lhs, in, env), resolve_expr(F, mb->rhs, in, env));
}

static int *var_list(Flat *F, Ref *refs, int n, Inst *in, Env *env, const char *what) {
  int *ids = xalloc(sizeof(int) * (size_t)(n ? n : 1));
  for (int i = 0; i < n; i++) {
    Target t = resolve_ref(F, &refs[i], in, env);
    if (t.kind != T_VAR) error_at(ref_pos(&refs[i]), "%s must be a variable", what);
    ids[i] = t.id;
  }
  return ids;
}

static bool is_c_identifier(const char *s) {
  if (!(*s == '_' || (*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z'))) return false;
  for (; *s; s++)
    if (!(*s == '_' || (*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9'))) return false;
  return true;
}

static void flatten_method(Flat *F, Member *mb, Inst *in, Env *env) {
  MethodDecl *md = mb->meth;
  FRel r = {0};
  r.kind = REL_METHOD; r.pos = mb->pos; r.text = mb->text; r.owner = in->path;
  r.meth = xalloc(sizeof *r.meth);
  r.meth->fn = md->fn; r.meth->fn_pos = md->fn_pos;
  if (!is_c_identifier(md->fn)) error_at(md->fn_pos, "'%s' is not a C function name", md->fn);
  r.meth->nins = md->nins;
  r.meth->ins = xalloc(sizeof(FExpr *) * (size_t)(md->nins ? md->nins : 1));
  for (int i = 0; i < md->nins; i++) {
    Target t = resolve_ref(F, &md->ins[i], in, env);
    if (t.kind != T_VAR && t.kind != T_PARAM) error_at(ref_pos(&md->ins[i]), "a method's input must be a variable or a parameter");
    Expr tmp = {.kind = EX_REF, .ref = md->ins[i], .pos = ref_pos(&md->ins[i])};
    r.meth->ins[i] = resolve_expr(F, &tmp, in, env);
  }
  r.meth->nouts = md->nouts;
  r.meth->outs = var_list(F, md->outs, md->nouts, in, env, "a method's output");
  r.meth->nsubs = md->nsubs;
  r.meth->subs = xalloc(sizeof(FSub) * (size_t)(md->nsubs ? md->nsubs : 1));
  for (int i = 0; i < md->nsubs; i++) {
    Subtask *st = &md->subs[i];
    r.meth->subs[i].nins = st->nins;
    r.meth->subs[i].ins = var_list(F, st->ins, st->nins, in, env, "a subtask's input");
    r.meth->subs[i].nouts = st->nouts;
    r.meth->subs[i].outs = var_list(F, st->outs, st->nouts, in, env, "a subtask's output");
  }
  if (strcmp(md->fn, "wegstein") == 0) {
    if (md->nsubs != 1 || r.meth->subs[0].nins != r.meth->subs[0].nouts || md->nins != r.meth->subs[0].nins || md->nouts != md->nins)
      error_at(md->fn_pos, "wegstein needs one subtask [x -> g] with as many outputs as inputs, "
                           "start values x0 of the same length, and as many results: rel [x -> g], x0 -> xs { wegstein };");
  }
  count_elem(F, mb->pos);
  vec_push(&F->m->rels, r);
}

static void flatten_members(Flat *F, Member **mbs, int n, Inst *in, Env *env);

static void flatten_for(Flat *F, Member *mb, Inst *in, Env *env) {
  long lo = int_value(F, mb->lhs, in, env, "a loop bound");
  long hi = int_value(F, mb->rhs, in, env, "a loop bound");
  for (int i = 0; i < mb->nbody; i++) {
    MemberKind k = mb->body[i]->kind;
    if (k != M_EQ && k != M_METHOD && k != M_FOR)
      error_at(mb->body[i]->pos, "only relations and loops may appear inside 'for'");
  }
  if (hi >= lo && (F->iterations += hi - lo + 1) > nutc_limits.iterations)
    error_at(mb->pos, "'for' loops would run more than %ld times in all (the limit)", nutc_limits.iterations);
  Env loop = {.up = env, .name = mb->name, .is_int = true};
  for (long i = lo; i <= hi; i++) {
    loop.ival = i;
    flatten_members(F, mb->body, mb->nbody, in, &loop);
  }
}

static void flatten_members(Flat *F, Member **mbs, int n, Inst *in, Env *env) {
  for (int i = 0; i < n; i++) {
    Member *mb = mbs[i];
    if (mb->kind == M_EQ) {
      bool once = eq_sides(mb, !env && in->alone), was = F->leaf_once;
      F->leaf_once = was || once;
      flatten_eq(F, mb, in, env);
      F->leaf_once = was;
      if (once) eq_done(mb);
    } else if (mb->kind == M_METHOD) flatten_method(F, mb, in, env);
    else if (mb->kind == M_FOR) flatten_for(F, mb, in, env);
  }
}

/* ---- after the tree: values, relations, ports ------------------------------------------ */
static void resolve_values(Flat *F) {
  for (int i = 0; i < F->m->params.len; i++) resolve_param(F, i);
  for (int i = 0; i < F->var_starts.len; i++) {
    Sym *s = F->var_starts.data[i].sym;
    F->m->vars.data[F->var_starts.data[i].var].start = resolve_value(F, sym_value(s), sym_scope(s));
  }
}

static void record_ports(Flat *F, Inst *in) {
  ElemPort ports[8];
  int n = 0;
  for (int i = 0; i < in->members.len && n < 8; i++) {
    Member *mb = in->members.data[i];
    if (mb->kind != M_ALIAS || mb->nrefs != 2) continue;
    IdList *l = &F->port_ids;   /* one buffer for all: a component array has 10^6 elements */
    l->len = 0;
    alias_ids(F, inst_sym(in, mb->name), in, l, 0);
    if (l->len != 2) continue;
    ports[n++] = (ElemPort){mb->name, {l->data[0], l->data[1]}};
  }
  if (!n) return;
  Elem el = {in->path, in->cls->name, xalloc(sizeof ports[0] * (size_t)n), n};
  memcpy(el.ports, ports, sizeof ports[0] * (size_t)n);
  vec_push(&F->m->elems, el);
}

/* If x and y were merged and both are states, their derivatives are one too. */
static void unite_derivatives(Model *m) {
  for (int i = 0; i < m->vars.len; i++) {
    int d = m->vars.data[i].der;
    if (d < 0) continue;
    int r = var_rep(m, i);
    if (m->vars.data[r].der < 0) m->vars.data[r].der = d;
    else unite(m, m->vars.data[r].der, d);
  }
}

static void mark_supers(Flat *F, Class *c, HashMap *uses, int depth) {
  for (int i = 0; i < c->nsupers && depth < MAX_INST_DEPTH; i++) {
    Class *s = lookup_class(F, &c->supers[i]);
    if ((intptr_t)hashmap_get(uses, s->name) == 2) continue;   /* marked, with its own supers (diamonds: once) */
    hashmap_put(uses, s->name, (void *)(intptr_t)2);   /* a super: read for each subclass */
    mark_supers(F, s, uses, depth + 1);
  }
}

/* Which instances are alone (Inst.alone): counted by class, consecutive
 * instances (an array's elements) at once. */
static void mark_alone(Flat *F) {
  HashMap uses = {0}, seen = {0};
  for (int i = 0, run = 0; i < F->insts.len; i++) {
    Class *c = F->insts.data[i]->cls;
    run++;
    if (i + 1 < F->insts.len && F->insts.data[i + 1]->cls == c) continue;
    hashmap_put(&uses, c->name, (void *)((intptr_t)hashmap_get(&uses, c->name) + run));
    run = 0;
  }
  for (int i = 0; i < F->insts.len; i++) {
    Class *c = F->insts.data[i]->cls;
    if (!c->nsupers || hashmap_get(&seen, c->name)) continue;
    hashmap_put(&seen, c->name, c);
    mark_supers(F, c, &uses, 0);
  }
  for (int i = 0; i < F->insts.len; i++) {
    Inst *in = F->insts.data[i];
    in->alone = !in->cls->nsupers && (intptr_t)hashmap_get(&uses, in->cls->name) == 1;
  }
}

static void flatten_tree(Flat *F) {
  force_all(F);
  resolve_values(F);
  mark_alone(F);
  for (int i = 0; i < F->insts.len; i++) {
    Inst *in = F->insts.data[i];
    flatten_members(F, in->members.data, in->members.len, in, NULL);
  }
  for (int i = 0; i < F->insts.len; i++) record_ports(F, F->insts.data[i]);
  unite_derivatives(F->m);
}

/* ---- task --------------------------------------------------------------------------------- */
/* The instance tree and its symbols live in the scratch pool: the model
 * keeps none of them (names are copied), and a component array of 10^6
 * segments has 10^7 symbols. */
static Flat *new_flat(Program *prog, Task *task) {
  Flat *F = scratch_alloc(sizeof *F);
  memory_blame((Pos){0}, NULL);   /* a task before this one is not to blame */
  F->m = xalloc(sizeof *F->m);
  F->m->prog = prog;
  F->m->task = task;
  F->m->sweep_param = -1;
  for (int i = 0; i < prog->cfiles.len; i++) vec_push(&F->m->cfiles, prog->cfiles.data[i]);
  return F;
}

static void release_flat(Flat *F) {
  for (int i = 0; i < F->class_syms.cap; i++) {   /* the big tables' pages go back (xfree) */
    ClassSyms *cs = F->class_syms.buckets[i].val;
    if (cs) { xfree(cs->index.buckets); xfree(cs->init); }
  }
  xfree(F->class_syms.buckets);
  for (int i = 0; i < F->insts.len; i++) {
    Inst *in = F->insts.data[i];
    if (in->members.cap * sizeof *in->members.data >= (1 << 16)) xfree(in->members.data);   /* small ones stay: xfree scans */
  }
  xfree(F->insts.data); xfree(F->param_syms.data); xfree(F->var_starts.data);
  xfree(F->param_state.data); xfree(F->conn_l.data); xfree(F->conn_r.data); xfree(F->port_ids.data);
  scratch_release();
}

static ModList task_mods(TypeRef *on) {
  ModList mods = {0};
  for (int i = 0; i < on->nmods; i++) {
    ModApp ma = {&on->mods[i], NULL, 0};
    vec_push(&mods, ma);
  }
  return mods;
}

static int add_given_param(Flat *F, const char *name, Pos pos, double value) {
  FParam p = {0};
  p.name = name; p.pos = pos; p.is_num = true; p.num = value; p.given = true;
  p.value = fx_num(value, pos);
  vec_push(&F->m->params, p);
  vec_push(&F->param_syms, NULL);
  vec_push(&F->param_state, 2);
  return F->m->params.len - 1;
}

static FExpr *param_ref(int id, Pos pos) {
  FExpr *e = fx_num(0, pos);
  e->kind = FX_PARAM; e->id = id;
  return e;
}

static const char *ref_name(Flat *F, Ref *r, Inst *root) {
  Buf b = {0};
  for (int i = 0; i < r->nsegs; i++) {
    if (i) buf_putc(&b, '.');
    buf_puts(&b, r->segs[i].name);
    if (r->segs[i].index)
      buf_printf(&b, "[%ld]", int_value(F, r->segs[i].index, root, NULL, "an index"));
  }
  const char *s = xstrdup(b.data ? b.data : "");
  free(b.data);
  return s;
}

/* ---- studies: sweep(), normal(), uniform(), lognormal() as given values ---------------------- */
static const char *const dim_fns[] = {"sweep", "normal", "uniform", "lognormal"};
static const char *const dim_args[] = {"sweep(from, to, points)", "normal(mean, sd)", "uniform(low, high)",
                                       "lognormal(mu, sigma), those of log x"};

static int dim_kind(const Expr *e) {
  if (e->kind != EX_CALL || e->ref.nsegs != 1) return -1;
  for (int k = 0; k < 4; k++)
    if (strcmp(e->ref.segs[0].name, dim_fns[k]) == 0) return k;
  return -1;
}

bool study_setting(const char *name) {
  return strcmp(name, "samples") == 0 || strcmp(name, "seed") == 0 || strcmp(name, "quantiles") == 0;
}

static void apply_study_given(Flat *F, Given *g, Inst *root, int var, int param, DimKind kind) {
  Model *m = F->m;
  Expr *e = g->value;
  if (e->nargs != (kind == DIM_SWEEP ? 3 : 2))
    error_at(e->pos, "%s() takes %d arguments: %s", dim_fns[kind], kind == DIM_SWEEP ? 3 : 2, dim_args[kind]);
  double a = const_eval(F, resolve_expr(F, e->args[0], root, NULL), e->args[0]->pos);
  double b = const_eval(F, resolve_expr(F, e->args[1], root, NULL), e->args[1]->pos);
  if (!isfinite(a) || !isfinite(b)) error_at(e->pos, "the arguments of %s() must be finite numbers", dim_fns[kind]);
  long n = 0;
  if (kind == DIM_SWEEP) {
    n = int_value(F, e->args[2], root, NULL, "the number of sweep points");
    if (n < 2 || n > 10000000) error_at(e->args[2]->pos, "a sweep needs 2 to 10000000 points, not %ld", n);
  }
  if ((kind == DIM_NORMAL || kind == DIM_LOGNORMAL) && !(b > 0))
    error_at(e->args[1]->pos, "the %s of %s() must be positive, not %g", kind == DIM_NORMAL ? "standard deviation" : "sigma",
             dim_fns[kind], b);
  if (kind == DIM_UNIFORM && !(a < b)) error_at(e->args[1]->pos, "uniform(low, high) needs low < high, not %g and %g", a, b);
  /* the parameter's value outside the study's runs (--params): the first
   * point, the mean, the middle, the median */
  double v = kind == DIM_SWEEP || kind == DIM_NORMAL ? a : kind == DIM_UNIFORM ? (a + b) / 2 : exp(a);
  if (var >= 0) param = add_given_param(F, m->vars.data[var].name, g->pos, v);
  if (g->unit.unit) m->params.data[param].unit = g->unit.unit;   /* the column is in it */
  else { m->params.data[param].value = fx_num(v, g->pos); m->params.data[param].is_num = true; m->params.data[param].num = v; }
  if (var >= 0) m->vars.data[var].given = param_ref(param, g->pos);
  if (!m->study) m->study = xalloc(sizeof *m->study);
  for (int i = 0; i < m->study->dims.len; i++)
    if (m->study->dims.data[i].param == param) error_at(g->pos, "'%s' is given twice", m->params.data[param].name);
  StudyDim d = {param, kind, a, b, n, g->pos};
  vec_push(&m->study->dims, d);
}

static void study_settings(Flat *F, Inst *root, Study *S, Pos *samples_pos) {
  Task *t = F->m->task;
  S->seed = 1;
  for (int i = 0; i < t->nopt_settings; i++) {
    Setting *s = &t->opt_settings[i];
    if (!study_setting(s->name)) continue;
    if (strcmp(s->name, "quantiles") == 0) {
      Expr *e = s->value;
      int n = e->kind == EX_TUPLE ? e->nargs : 1;
      S->quantiles = xalloc(sizeof *S->quantiles * (size_t)n);
      S->nquantiles = n;
      for (int k = 0; k < n; k++) {
        Expr *q = e->kind == EX_TUPLE ? e->args[k] : e;
        S->quantiles[k] = const_eval(F, resolve_expr(F, q, root, NULL), q->pos);
        if (!(S->quantiles[k] >= 0 && S->quantiles[k] <= 1)) error_at(q->pos, "a quantile is a number from 0 to 1, not %g", S->quantiles[k]);
      }
      continue;
    }
    double v = const_eval(F, resolve_expr(F, s->value, root, NULL), s->value->pos);
    bool samples = strcmp(s->name, "samples") == 0;
    double hi = samples ? 1e7 : 9007199254740991.0;
    if (!(v >= (samples ? 1 : 0) && v <= hi && v == floor(v)))
      error_at(s->value->pos, "'%s' is a whole number from %d to %.0f, not %g", s->name, samples ? 1 : 0, hi, v);
    if (samples) { S->samples = (long)v; *samples_pos = s->pos; }
    else S->seed = v;
  }
  if (!S->nquantiles) {
    static const double q[] = {0.05, 0.5, 0.95};
    S->quantiles = xalloc(sizeof q);
    memcpy(S->quantiles, q, sizeof q);
    S->nquantiles = 3;
  }
}

/* After the givens: a plain sweep, a grid or a Monte Carlo study. */
static void finish_study(Flat *F, Inst *root) {
  Model *m = F->m;
  Task *t = m->task;
  Study *S = m->study;
  Pos samples_pos = t->pos;
  for (int i = 0; i < t->nopt_settings; i++)
    if (study_setting(t->opt_settings[i].name) && !S)
      error_at(t->opt_settings[i].pos, "'%s' is a setting of Monte Carlo studies: give a parameter a distribution "
               "(normal, uniform, lognormal)", t->opt_settings[i].name);
  if (!S) return;
  study_settings(F, root, S, &samples_pos);
  int sweeps = 0, randoms = 0;
  StudyDim *first_sweep = NULL, *first_random = NULL;
  for (int i = 0; i < S->dims.len; i++) {
    StudyDim *d = &S->dims.data[i];
    if (d->kind == DIM_SWEEP) { if (!sweeps++) first_sweep = d; }
    else if (!randoms++) first_random = d;
  }
  if (sweeps && randoms)
    error_at(first_sweep->pos, "a task is a grid of sweeps or a Monte Carlo study, not both: the random given is at %s",
             pos_str(first_random->pos));
  if (randoms && !S->samples) error_at(first_random->pos, "a Monte Carlo study needs 'samples = N;' (how many points)");
  if (!randoms && S->samples) error_at(samples_pos, "'samples' is a setting of Monte Carlo studies; this task is a grid of sweeps");
  if (t->analysis && t->analysis != AN_LINEAR)
    error_at(S->dims.data[0].pos, "a frequency task cannot be a study (a linear task can: its rows are each point's "
             "poles, the rightmost and the least damped)");
  double points = 1;
  for (int i = 0; i < S->dims.len; i++) points *= S->dims.data[i].kind == DIM_SWEEP ? (double)S->dims.data[i].n : 1;
  if (points > 1e7) error_at(first_sweep->pos, "the grid has %.0f points; the limit is 10000000", points);
  if (sweeps == 1 && m->kind != TASK_TRANSIENT) {   /* one characteristic curve: the plain sweep */
    StudyDim *d = first_sweep;
    m->sweep_param = d->param; m->sweep_a = d->a; m->sweep_b = d->b; m->sweep_n = (int)d->n;
    m->study = NULL;
  }
}

static void apply_givens(Flat *F, Inst *root) {
  Model *m = F->m;
  Task *task = m->task;
  int *given_as = NULL;   /* per representative: the variable its given named */
  int *given_at = NULL;   /* per representative: 1 + the index of its given */
  int nparams = m->params.len;   /* the model's own; the givens add theirs */
  int *param_at = xalloc(sizeof *param_at * (size_t)(nparams + 1));   /* per parameter: 1 + its given's index */
  for (int i = 0; i < task->ngivens; i++) {
    Given *g = &task->givens[i];
    Target t = resolve_ref(F, &g->target, root, NULL);
    if (t.kind != T_VAR && t.kind != T_PARAM)
      error_at(ref_pos(&g->target), "'%s' is not a variable or parameter and cannot be given", ref_name(F, &g->target, root));
    if (t.kind == T_PARAM && t.id < nparams) {   /* the last value would silently win */
      if (param_at[t.id]) {
        Pos first = task->givens[param_at[t.id] - 1].pos;
        error_at(g->pos, "'%s' is given twice (first at line %d, col %d)", ref_name(F, &g->target, root), first.line,
                 first.col);
      }
      param_at[t.id] = i + 1;
    }
    int dim = dim_kind(g->value);
    int var = t.kind == T_VAR ? t.id : -1;
    if (var >= 0 && m->vars.data[var].der_of >= 0) error_at(ref_pos(&g->target), "give the variable, not its derivative");
    if (dim >= 0) { apply_study_given(F, g, root, var, t.id, (DimKind)dim); continue; }
    FExpr *v = resolve_expr(F, g->value, root, NULL);
    if (t.kind == T_PARAM) {
      FParam *p = &m->params.data[t.id];
      if (fx_has_time(v)) error_at(g->value->pos, "parameter '%s' is constant: it cannot follow a signal", p->name);
      p->value = v; p->is_num = v->kind == FX_NUM; p->num = v->kind == FX_NUM ? v->num : 0;
      if (g->unit.unit) p->unit = g->unit.unit;
      continue;
    }
    int r = var_rep(m, var);
    if (!given_as) {
      given_as = xalloc(sizeof *given_as * (size_t)m->vars.len);
      given_at = xalloc(sizeof *given_at * (size_t)m->vars.len);
    }
    if (m->vars.data[r].given) {
      Pos first = task->givens[given_at[r] - 1].pos;
      if (given_as[r] == var)
        error_at(g->pos, "'%s' is given twice (first at line %d, col %d)", ref_name(F, &g->target, root), first.line,
                 first.col);
      error_at(g->pos, "'%s' is given, but it is connected to '%s', given already (at line %d, col %d)",
               ref_name(F, &g->target, root), m->vars.data[given_as[r]].name, first.line, first.col);
    }
    given_as[r] = var;
    given_at[r] = i + 1;
    if (v->kind == FX_NUM) {
      int id = add_given_param(F, m->vars.data[var].name, g->pos, v->num);
      m->params.data[id].unit = g->unit.unit;
      v = param_ref(id, g->pos);
    }
    m->vars.data[r].given = v;
  }
}

static const char *setting_ident(Setting *s) {
  if (s->value->kind != EX_REF || s->value->ref.nsegs != 1) error_at(s->value->pos, "'%s' takes a name", s->name);
  return s->value->ref.segs[0].name;
}

/* A setting that names one of `choices` ("a, b, c"); anything else is an
 * error listing them, as "unknown WHAT 'x' (a, b, c)". */
static const char *setting_choice(Setting *s, const char *what, const char *choices) {
  const char *v = setting_ident(s);
  size_t n = strlen(v);
  for (const char *c = choices; *c; c += strspn(c, ", ")) {
    size_t len = strcspn(c, ",");
    if (len == n && strncmp(c, v, n) == 0) return v;
    c += len;
  }
  error_at(s->value->pos, "unknown %s '%s' (%s)", what, v, choices);
}

/* An input of a linear or frequency task: a variable the task gives a
 * number, or a parameter; its index into the parameters. */
static int input_param(Flat *F, Inst *root, Ref *r) {
  Model *m = F->m;
  Target t = resolve_ref(F, r, root, NULL);
  const char *name = ref_name(F, r, root);
  if (t.kind == T_PARAM) {
    if (!m->params.data[t.id].is_num) error_at(ref_pos(r), "input '%s' is a parameter computed from others; give it a number", name);
    return t.id;
  }
  if (t.kind != T_VAR) error_at(ref_pos(r), "input '%s' is not a variable or parameter", name);
  FExpr *g = m->vars.data[var_rep(m, t.id)].given;
  if (!g) error_at(ref_pos(r), "input '%s' is not given: an input is a given variable (given %s = ...)", name, name);
  if (g->kind != FX_PARAM || !m->params.data[g->id].is_num)
    error_at(ref_pos(r), "input '%s' must be given a number (its value at the operating point), not a signal", name);
  return g->id;
}

/* linear(inputs = (...), at = static | steady) and frequency(f1, f2, n,
 * method = linear | sine, amplitude, inputs, at) */
static void apply_analysis(Flat *F, Inst *root) {
  Model *m = F->m;
  Task *task = m->task;
  bool freq = task->analysis == AN_FREQUENCY;
  m->analysis = task->analysis;
  m->f1 = 1; m->f2 = 1000; m->nfreq = 50; m->amplitude = 0;
  bool have_amplitude = false;
  for (int i = 0; i < task->nsettings; i++) {
    Setting *s = &task->settings[i];
    if (strcmp(s->name, "at") == 0) {
      const char *v = setting_ident(s);
      if (strcmp(v, "static") && strcmp(v, "steady")) error_at(s->value->pos, "'at' is static or steady, not '%s'", v);
      m->at_steady = v[1] == 't' && v[2] == 'e';
      continue;
    }
    if (freq && strcmp(s->name, "method") == 0) {
      const char *v = setting_choice(s, "frequency method", "linear, sine");
      m->sine = v[0] == 's';
      continue;
    }
    if (strcmp(s->name, "loops") == 0) {
      m->loop_solver = setting_choice(s, "loop solver", "newton, wegstein, kinsol, sparse");
      continue;
    }
    bool known = freq && (strcmp(s->name, "f1") == 0 || strcmp(s->name, "f2") == 0 || strcmp(s->name, "n") == 0 ||
                          strcmp(s->name, "amplitude") == 0);
    if (!known)
      error_at(s->pos, freq ? "unknown frequency setting '%s' (f1, f2, n, method, amplitude, inputs, at, loops)"
                            : "unknown linear setting '%s' (inputs, at, loops)", s->name);
    double v = const_eval(F, resolve_expr(F, s->value, root, NULL), s->value->pos);
    if (!isfinite(v) || v <= 0) error_at(s->value->pos, "'%s' must be a positive number, not %g", s->name, v);
    if (s->name[0] == 'f' && s->name[1] == '1') m->f1 = v;
    else if (s->name[0] == 'f') m->f2 = v;
    else if (s->name[0] == 'a') { m->amplitude = v; have_amplitude = true; }
    else if (v != floor(v) || v > 1e6) error_at(s->value->pos, "'n' is a whole number of frequencies up to 10^6, not %g", v);
    else m->nfreq = (int)v;
  }
  if (freq && m->f2 < m->f1) error_at(task->kind_pos, "f2 (%g Hz) must not be below f1 (%g Hz)", m->f2, m->f1);
  if (m->sine && !have_amplitude) error_at(task->kind_pos, "method = sine needs the input's amplitude (amplitude = ...)");
  VEC(int) ids = {0};
  VEC(const char *) names = {0};
  for (int i = 0; i < task->ninputs; i++) {
    int id = input_param(F, root, &task->inputs[i]);
    for (int j = 0; j < i; j++)
      if (ids.data[j] == id) {
        Pos first = ref_pos(&task->inputs[j]);
        error_at(ref_pos(&task->inputs[i]), "'%s' is listed twice in 'inputs' (first at line %d, col %d)",
                 ref_name(F, &task->inputs[i], root), first.line, first.col);
      }
    vec_push(&ids, id);
    vec_push(&names, ref_name(F, &task->inputs[i], root));
  }
  for (int i = 0; !task->inputs && i < task->ngivens; i++) {   /* default: every given variable */
    Target t = resolve_ref(F, &task->givens[i].target, root, NULL);
    if (t.kind != T_VAR) continue;
    vec_push(&ids, input_param(F, root, &task->givens[i].target));
    vec_push(&names, ref_name(F, &task->givens[i].target, root));
  }
  if (!ids.len) error_at(task->kind_pos, "a %s task needs an input: give a variable a number (given u = 0) or list inputs = (...)",
                         freq ? "frequency" : "linear");
  m->input_params = ids.data; m->input_names = names.data; m->ninputs = ids.len;
  m->output = task->output;
}

/* A setting written twice would silently take the last value. */
static void settings_once(const Task *task) {
  for (int i = 1; i < task->nsettings; i++)
    for (int j = 0; j < i; j++)
      if (strcmp(task->settings[i].name, task->settings[j].name) == 0)
        error_at(task->settings[i].pos, "'%s' is set twice (first at line %d, col %d)",
                 task->settings[i].name, task->settings[j].pos.line, task->settings[j].pos.col);
}

/* The settings of transient(...); a name not among them is refused before
 * its value is read (`methd = rk4` was "unknown name 'rk4'"). */
static const char *const transient_settings[] = {"t0", "t1", "dt", "method", "rtol", "atol", "start", "loops"};
enum { NTRANSIENT_SETTINGS = sizeof transient_settings / sizeof *transient_settings };

static bool transient_setting(const char *name) {
  for (int k = 0; k < NTRANSIENT_SETTINGS; k++)
    if (strcmp(name, transient_settings[k]) == 0) return true;
  return false;
}

static void apply_settings(Flat *F, Inst *root) {
  Model *m = F->m;
  Task *task = m->task;
  settings_once(task);
  m->kind = task->kind;
  m->method = "rk4"; m->start = "values"; m->t0 = 0; m->t1 = 1; m->dt = 0; m->rtol = 1e-6; m->atol = 1e-9;
  if (task->analysis) { m->dt = 0.01; return; }   /* apply_analysis, after the givens */
  for (int i = 0; task->kind != TASK_TRANSIENT && i < task->nsettings; i++)
    if (strcmp(task->settings[i].name, "loops") != 0) {
      const char *kind = task->kind == TASK_STATIC ? "static" : "steady";
      if (!transient_setting(task->settings[i].name))
        error_at(task->settings[i].pos, "unknown %s setting '%s' (loops)%s", kind, task->settings[i].name,
                 did_you_mean(task->settings[i].name, (const char *const[]){"loops"}, 1));
      error_at(task->settings[i].pos, "'%s' is a setting of transient tasks; a %s task takes only 'loops'",
               task->settings[i].name, kind);
    }
  Pos span_pos = task->kind_pos;   /* where t1 <= t0 is reported: t1's value, else t0's */
  bool have_t1 = false;
  for (int i = 0; i < task->nsettings; i++) {
    Setting *s = &task->settings[i];
    if (!transient_setting(s->name))
      error_at(s->pos, "unknown transient setting '%s' (t0, t1, dt, method, rtol, atol, start, loops)%s", s->name,
               did_you_mean(s->name, transient_settings, NTRANSIENT_SETTINGS));
    if (strcmp(s->name, "method") == 0) {
      m->method = setting_choice(s, "method", "rk4, dopri5, cvode, twolevel");
      continue;
    }
    if (strcmp(s->name, "start") == 0) {
      m->start = setting_choice(s, "start", "values, static, steady");
      continue;
    }
    if (strcmp(s->name, "loops") == 0) {
      m->loop_solver = setting_choice(s, "loop solver", "newton, wegstein, kinsol, sparse");
      continue;
    }
    double v = const_eval(F, resolve_expr(F, s->value, root, NULL), s->value->pos);
    if (strcmp(s->name, "t0") == 0) { m->t0 = v; if (!have_t1) span_pos = s->value->pos; }
    else if (strcmp(s->name, "t1") == 0) { m->t1 = v; have_t1 = true; span_pos = s->value->pos; }
    else if (strcmp(s->name, "dt") == 0) m->dt = v;
    else if (strcmp(s->name, "rtol") == 0) m->rtol = v;
    else if (strcmp(s->name, "atol") == 0) m->atol = v;
    else error_at(s->pos, "unknown transient setting '%s' (t0, t1, dt, method, rtol, atol, start, loops)", s->name);
    if (!isfinite(v)) error_at(s->value->pos, "'%s' must be a finite number", s->name);
    if ((strcmp(s->name, "dt") == 0 || strcmp(s->name, "rtol") == 0 || strcmp(s->name, "atol") == 0) && v <= 0)
      error_at(s->value->pos, "'%s' must be positive, not %g", s->name, v);
  }
  if (task->kind == TASK_TRANSIENT && m->t1 <= m->t0)
    error_at(span_pos, "t1 (%g) must be greater than t0 (%g)", m->t1, m->t0);
  if (task->kind == TASK_TRANSIENT && !isfinite(m->t1 - m->t0))
    error_at(span_pos, "the time span t1 - t0 = %g - (%g) is not a finite number", m->t1, m->t0);
  Pos dt_pos = task->kind_pos;
  for (int i = 0; i < task->nsettings; i++)
    if (strcmp(task->settings[i].name, "dt") == 0) dt_pos = task->settings[i].value->pos;
  if (m->dt > 0 && (m->t1 - m->t0) / m->dt > 1e15)   /* the runtime's limit (integrate.c) */
    error_at(dt_pos, "dt = %g gives %g output rows; the limit is 1e15", m->dt, (m->t1 - m->t0) / m->dt);
  if (m->dt == 0) m->dt = (m->t1 - m->t0) / 100;
  m->output = task->output;
}

static void apply_finds(Flat *F, Inst *root) {
  Model *m = F->m;
  Task *task = m->task;
  if (!task->nfinds && !task->nvaries) error_at(task->pos, "task '%s' has no 'find': say which variables to compute", task->name);
  m->nfinds = task->nfinds;
  m->finds = xalloc(sizeof(int) * (size_t)task->nfinds);
  m->find_names = xalloc(sizeof(char *) * (size_t)task->nfinds);
  int *found_at = xalloc(sizeof *found_at * (size_t)(m->vars.len + 1));   /* per variable: 1 + its find's index */
  for (int i = 0; i < task->nfinds; i++) {
    Target t = resolve_ref(F, &task->finds[i], root, NULL);
    if (t.kind == T_PARAM)
      error_at(ref_pos(&task->finds[i]), "'%s' is a parameter, known before the run (the model's value, a given's or "
               "-p's): find takes variables", ref_name(F, &task->finds[i], root));
    if (t.kind != T_VAR) error_at(ref_pos(&task->finds[i]), "'%s' is not a variable; find takes variables", ref_name(F, &task->finds[i], root));
    if (found_at[t.id]) {   /* its column written twice */
      Pos first = ref_pos(&task->finds[found_at[t.id] - 1]);
      error_at(ref_pos(&task->finds[i]), "'%s' is in 'find' twice (first at line %d, col %d)",
               ref_name(F, &task->finds[i], root), first.line, first.col);
    }
    found_at[t.id] = i + 1;
    m->finds[i] = t.id;
    m->find_names[i] = ref_name(F, &task->finds[i], root);
  }
  m->find_units = xalloc(sizeof *m->find_units * (size_t)(task->nfinds ? task->nfinds : 1));
  for (int i = 0; i < task->nfinds; i++) m->find_units[i] = task->find_units ? task->find_units[i].unit : NULL;
  m->plot_units = xalloc(sizeof *m->plot_units * (size_t)(task->nplots ? task->nplots : 1));
  for (int i = 0; i < task->nplots; i++) m->plot_units[i] = task->plot_units ? task->plot_units[i].unit : NULL;
  m->nplots = task->nplots;
  m->plots = xalloc(sizeof(int) * (size_t)(task->nplots ? task->nplots : 1));
  for (int i = 0; i < task->nplots; i++) {
    Target t = resolve_ref(F, &task->plots[i], root, NULL);
    int k = -1;
    for (int j = 0; j < m->nfinds; j++)
      if (t.kind == T_VAR && var_rep(m, m->finds[j]) == var_rep(m, t.id)) k = j;
    if (k < 0) error_at(ref_pos(&task->plots[i]), "plot '%s': only variables in 'find' can be plotted", ref_name(F, &task->plots[i], root));
    for (int j = 0; j < i; j++)
      if (m->plots[j] == k) {   /* the same curve drawn twice */
        Pos first = ref_pos(&task->plots[j]);
        error_at(ref_pos(&task->plots[i]), "'%s' is plotted twice (first at line %d, col %d)",
                 ref_name(F, &task->plots[i], root), first.line, first.col);
      }
    m->plots[i] = k;
  }
}

struct TaskScope { Flat *F; Inst *root; };

/* In a static or steady task pre(x) is x itself (language.md): the
 * relations say so, so that x = pre(x) + 1 is no assignment. */
static void pre_as_var(FExpr *e) {
  if (!e) return;
  if (e->kind == FX_PRE) e->kind = FX_VAR;
  pre_as_var(e->a); pre_as_var(e->b); pre_as_var(fx_cond(e));
  if (e->kind == FX_CALL)
    for (int i = 0; i < e->nargs; i++) pre_as_var(e->args[i]);
}

/* ---- parameters without a value ------------------------------------------------------
 * `param a;` used by a relation, directly or through another parameter's
 * value, is an error at the use (it silently became 0).  want[i]: 0 not
 * seen, 1 seen and valued, 2 being visited (a cycle is emit.c's to report). */
typedef struct ParamUse { Pos pos; int param; } ParamUse;   /* where a relation reads a parameter, which one */
static int unvalued_in(Model *m, const FExpr *e, unsigned char *want, int depth, ParamUse *at);

static int unvalued_param(Model *m, int id, unsigned char *want, int depth) {
  FParam *p = &m->params.data[id];
  if (!p->value) return id;
  if (want[id] || depth > 200) return -1;
  want[id] = 2;
  int bad = unvalued_in(m, p->value, want, depth + 1, NULL);
  want[id] = 1;
  return bad;
}

/* The first parameter without a value e reads; *at (when not NULL) the
 * place in e that reads it. */
static int unvalued_in(Model *m, const FExpr *e, unsigned char *want, int depth, ParamUse *at) {
  for (; e; e = e->b) {   /* the second operand by the loop: long sums are deep only that way */
    int bad = e->kind == FX_PARAM ? unvalued_param(m, e->id, want, depth) : -1;
    if (bad >= 0 && at) *at = (ParamUse){e->pos, e->id};
    if (bad < 0 && e->a) bad = unvalued_in(m, e->a, want, depth + 1, at);
    if (bad < 0 && fx_cond(e)) bad = unvalued_in(m, fx_cond(e), want, depth + 1, at);
    for (int i = 0; bad < 0 && e->kind == FX_CALL && i < e->nargs; i++) bad = unvalued_in(m, e->args[i], want, depth + 1, at);
    if (bad >= 0) return bad;
    if (e->kind == FX_PARAM) return -1;
  }
  return -1;
}

static void check_param_values(Model *m) {
  int np = m->params.len, unvalued = 0;
  for (int i = 0; i < np; i++) unvalued += !m->params.data[i].value;
  if (!unvalued) return;   /* the usual case: no walk at all */
  unsigned char *want = xalloc((size_t)np + 1);
  for (int r = 0; r < m->rels.len; r++) {
    FRel *rel = &m->rels.data[r];
    ParamUse at = {rel->pos, -1};
    int bad = unvalued_in(m, rel->lhs, want, 0, &at);
    if (bad < 0) bad = unvalued_in(m, rel->rhs, want, 0, &at);
    for (int j = 0; bad < 0 && j < rel->meth->nins; j++) bad = unvalued_in(m, rel->meth->ins[j], want, 0, &at);
    if (bad < 0) continue;
    FParam *p = &m->params.data[bad];
    if (!at.pos.file) at.pos = rel->pos;
    const char *via = at.param >= 0 && at.param != bad ? xprintf(" through '%s'", m->params.data[at.param].name) : "";
    error_at(at.pos, "parameter '%s' (%s:%d) has no value, and this relation uses it%s: give it one (param %s = ..., "
             "a modification, or the task's given)", p->name, p->pos.file ? pos_file(p->pos)->path : "?", p->pos.line,
             via, p->name);
  }
}

TaskScope *flatten_task_scope(Program *prog, Task *task) {
  Flat *F = new_flat(prog, task);
  Class *cls = hashmap_get(&prog->class_by_name, task->on.name);
  if (!cls) error_at(task->on.pos, "unknown class '%s'%s", task->on.name, class_hint(prog, task->on.name));
  F->m->root = cls;
  if (!task->kind_set) error_at(task->pos, "task '%s' needs a kind: static, steady or transient(...)", task->name);
  ModList mods = task_mods(&task->on);
  Inst *root = instantiate(F, cls, "", NULL, &mods, NULL);
  flatten_tree(F);
  apply_settings(F, root);
  if (F->m->kind != TASK_TRANSIENT)
    for (int i = 0; i < F->m->rels.len; i++) {
      FRel *r = &F->m->rels.data[i];
      pre_as_var(r->lhs); pre_as_var(r->rhs);
      for (int j = 0; j < r->meth->nins; j++) pre_as_var(r->meth->ins[j]);
    }
  apply_givens(F, root);
  finish_study(F, root);
  if (task->analysis) apply_analysis(F, root);
  apply_finds(F, root);
  check_param_values(F->m);
  TaskScope *scope = xalloc(sizeof *scope);
  scope->F = F;
  scope->root = root;
  return scope;
}

Model *scope_model(TaskScope *s) { return s->F->m; }

Model *scope_close(TaskScope *s) {
  Model *m = s->F->m;
  release_flat(s->F);
  return m;
}

/* ---- the task's scope, for optimize.c ------------------------------------------------------------ */

void scope_set_aggregates(TaskScope *s, Optim *o) { s->F->optim = o; }
FExpr *scope_expr(TaskScope *s, Expr *e) { return resolve_expr(s->F, e, s->root, NULL); }
const char *scope_ref_name(TaskScope *s, Ref *r) { return ref_name(s->F, r, s->root); }
int scope_new_var(TaskScope *s, const char *name, Pos pos) { return new_var(s->F, name, pos, NULL); }

double scope_const(TaskScope *s, Expr *e, const char *what) {
  double v = const_eval(s->F, resolve_expr(s->F, e, s->root, NULL), e->pos);
  if (!isfinite(v)) error_at(e->pos, "%s must be a finite number, not %g", what, v);
  return v;
}

int scope_target(TaskScope *s, Ref *r, int *id, const char **what) {
  Target t = resolve_ref(s->F, r, s->root, NULL);
  *id = t.id;
  switch (t.kind) {
  case T_VAR: return 1;
  case T_PARAM: return 2;
  case T_COMP: *what = "a component"; break;
  case T_ALIAS: *what = "an alias"; break;
  case T_FUN: *what = "a function"; break;
  case T_TIME: *what = "the time"; break;
  case T_ARRAY: *what = "an array (give an index)"; break;
  default: *what = "not a parameter"; break;
  }
  return 0;
}

/* ---- aggregates over the run in the objective and the constraints ------------------------------ */
/* The expression as written, without the outer parentheses of the printer. */
const char *expr_as_written(const Expr *e) {
  Buf b = {0};
  expr_print(&b, e);
  char *s = xstrdup(b.data ? b.data : "");
  free(b.data);
  size_t n = strlen(s);
  if (n >= 2 && s[0] == '(' && s[n - 1] == ')') {
    int depth = 0;
    size_t i = 0;
    for (; i < n; i++) {
      depth += s[i] == '(' ? 1 : s[i] == ')' ? -1 : 0;
      if (depth == 0) break;
    }
    if (i == n - 1) { s[n - 1] = '\0'; s++; }
  }
  return s;
}

static int agg_kind(const char *name) {
  static const char *const names[] = {"final", "initial", "max", "min", "integral", "mean"};
  for (int i = 0; i < 6; i++)
    if (strcmp(names[i], name) == 0) return i;
  return -1;
}

/* A hidden variable for an aggregate, named as written: "max(fi)". */
int scope_new_agg(Model *m, Optim *o, AggKind kind, FExpr *arg, const char *text, Pos pos) {
  static const char *const names[] = {"final", "initial", "max", "min", "integral", "mean", "rate"};
  Buf name = {0};
  buf_printf(&name, "%s(", names[kind]);
  if (text) buf_puts(&name, text);
  else fx_print(m, &name, arg);
  buf_putc(&name, ')');
  OptAgg a = {kind, arg, scope_new_var(o->scope, xstrdup(name.data), pos), pos};
  free(name.data);
  vec_push(&o->aggs, a);
  return a.var;
}

/* integral(e) of a transient task: a hidden state q, der(q) = e, q(t0) = 0. */
static int integral_state(Model *m, Optim *o, FExpr *e, const char *text, Pos pos) {
  const char *qname = xprintf("integral(%s)", text);
  int q = scope_new_var(o->scope, qname, pos);
  int d = scope_new_var(o->scope, xprintf("der(%s)", qname), pos);
  m->vars.data[q].der = d;
  m->vars.data[d].der_of = q;
  m->vars.data[q].start = fx_num(0, pos);
  FRel r = {0};
  r.kind = REL_EQ; r.pos = pos; r.owner = "";
  r.text = xprintf("der(%s) = %s  (the task's integral)", qname, text);
  r.lhs = fx_var(d, pos);
  r.rhs = e;
  r.meth = &fmethod_none;
  vec_push(&m->rels, r);
  return q;
}

/* A call of name with one argument in the objective or a constraint: the
 * expression standing for the aggregate, or NULL when name is not one (the
 * call is then resolved as usual). */
static FExpr *resolve_aggregate(Flat *F, Expr *call, const char *name) {
  Optim *o = F->optim;
  Model *m = F->m;
  int kind = agg_kind(name);
  if (kind < 0 || call->ref.nsegs != 1) return NULL;
  Pos pos = call->ref.segs[0].pos;
  if (o->depth) error_at(pos, "aggregates do not nest: %s() inside another aggregate", name);
  o->depth++;
  FExpr *arg = scope_expr(o->scope, call->args[0]);
  o->depth--;
  bool span = kind == AGG_INTEGRAL || kind == AGG_MEAN;
  if (span && o->static_point)
    error_at(pos, "%s() needs a run over time or a sweep; a static point has no span", name);
  if (o->static_point) return arg;   /* one point: final, initial, max, min are the value */
  const char *text = expr_as_written(call->args[0]);
  if (span && m->kind == TASK_TRANSIENT) {
    int q = integral_state(m, o, arg, text, pos);
    return fx_var(scope_new_agg(m, o, kind == AGG_INTEGRAL ? AGG_FINAL : AGG_RATE, fx_var(q, pos), NULL, pos), pos);
  }
  return fx_var(scope_new_agg(m, o, (AggKind)kind, arg, text, pos), pos);
}

void flatten_check_class(Program *prog, Class *cls) {
  Flat *F = new_flat(prog, NULL);
  F->m->root = cls;
  ModList mods = {0};
  instantiate(F, cls, "", NULL, &mods, NULL);
  flatten_tree(F);
  release_flat(F);
}

Task *find_task(Program *prog, const char *name, SrcFile *main_file) {
  Task *only = NULL;
  int in_main = 0;
  for (int i = 0; i < prog->tasks.len; i++) {
    Task *t = prog->tasks.data[i];
    if (name && strcmp(t->name, name) == 0) return t;
    if (pos_file(t->pos) == main_file) { only = t; in_main++; }
  }
  const char *names = "";   /* in the arena: error_plain unwinds */
  for (int i = 0; i < prog->tasks.len; i++)
    if (pos_file(prog->tasks.data[i]->pos) == main_file) names = xprintf("%s%s%s", names, *names ? ", " : "", prog->tasks.data[i]->name);
  if (name && in_main) {
    const char **tasks = xalloc(sizeof *tasks * (size_t)prog->tasks.len);
    for (int i = 0; i < prog->tasks.len; i++) tasks[i] = pos_file(prog->tasks.data[i]->pos) == main_file ? prog->tasks.data[i]->name : NULL;
    error_plain("no task '%s' in %s%s; its tasks: %s", name, main_file->path, did_you_mean(name, tasks, prog->tasks.len), names);
  }
  if (name) error_plain("no task '%s' in %s, which has no task", name, main_file->path);
  if (in_main == 1) return only;
  if (in_main == 0) error_plain("%s has no task", main_file->path);
  error_plain("%s has several tasks; choose one with -t: %s", main_file->path, names);
}
