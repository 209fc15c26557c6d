/* expr.c — flat expressions: construction, printing, counting, symbolic
 * inversion (solving an equation for a variable that occurs once) and
 * differentiation with respect to time (for der() of given signals). */
#include "model.h"

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct { const char *name; int arity; } builtins[FN_COUNT] = {
  [FN_SIN] = {"sin", 1},     [FN_COS] = {"cos", 1},     [FN_TAN] = {"tan", 1},
  [FN_ASIN] = {"asin", 1},   [FN_ACOS] = {"acos", 1},   [FN_ATAN] = {"atan", 1},
  [FN_ATAN2] = {"atan2", 2}, [FN_EXP] = {"exp", 1},     [FN_LOG] = {"log", 1},
  [FN_LOG10] = {"log10", 1}, [FN_SQRT] = {"sqrt", 1},   [FN_ABS] = {"abs", 1},
  [FN_SIGN] = {"sign", 1},   [FN_MIN] = {"min", -1},    [FN_MAX] = {"max", -1},
  [FN_TANH] = {"tanh", 1},   [FN_SINH] = {"sinh", 1},   [FN_COSH] = {"cosh", 1},
  [FN_POW] = {"pow", 2},     [FN_HYPOT] = {"hypot", 2}, [FN_FLOOR] = {"floor", 1},
  [FN_ASINH] = {"asinh", 1}, [FN_ACOSH] = {"acosh", 1}, [FN_ATANH] = {"atanh", 1},
  [FN_STEP] = {"step", 3},   [FN_RAMP] = {"ramp", 4},   [FN_SINE] = {"sine", -1},
  [FN_PULSE] = {"pulse", -1},
};

const char *builtin_name(BuiltinFn fn) { return builtins[fn].name; }
int builtin_arity(BuiltinFn fn) { return builtins[fn].arity; }

int builtin_lookup(const char *name) {
  for (int i = 0; i < FN_COUNT; i++)
    if (strcmp(builtins[i].name, name) == 0) return i;
  return -1;
}

/* ---- construction ---------------------------------------------------------------- */
static FExpr *fx_new(FxKind kind, Pos pos) {
  FExpr *e = xalloc(sizeof *e);
  e->kind = kind;
  e->pos = pos;
  return e;
}

FMethod fmethod_none;   /* read only: every equation points here */

FExpr *fx_num(double v, Pos pos) { FExpr *e = fx_new(FX_NUM, pos); e->num = v; return e; }
FExpr *fx_var(int id, Pos pos) { FExpr *e = fx_new(FX_VAR, pos); e->id = id; return e; }

static bool is_num(const FExpr *e, double v) { return e->kind == FX_NUM && e->num == v; }

/* Folds the obvious cases so that solved forms and derivatives stay readable. */
FExpr *fx_bin(OpKind op, FExpr *a, FExpr *b, Pos pos) {
  if (a->kind == FX_NUM && b->kind == FX_NUM && op <= OP_DIV) {
    double x = a->num, y = b->num;
    double r = op == OP_ADD ? x + y : op == OP_SUB ? x - y : op == OP_MUL ? x * y : x / y;
    if (isfinite(r)) return fx_num(r, pos);
  }
  switch (op) {
  case OP_ADD: if (is_num(a, 0)) return b; if (is_num(b, 0)) return a; break;
  case OP_SUB: if (is_num(b, 0)) return a; if (is_num(a, 0)) return fx_un(OP_NEG, b, pos); break;
  case OP_MUL:
    if (is_num(a, 0) || is_num(b, 0)) return fx_num(0, pos);
    if (is_num(a, 1)) return b;
    if (is_num(b, 1)) return a;
    break;
  case OP_DIV: if (is_num(b, 1)) return a; break;
  case OP_POW: if (is_num(b, 1)) return a; break;
  default: break;
  }
  FExpr *e = fx_new(FX_BINARY, pos);
  e->op = op; e->a = a; e->b = b;
  return e;
}

FExpr *fx_un(OpKind op, FExpr *a, Pos pos) {
  if (op == OP_NEG && a->kind == FX_NUM) return fx_num(-a->num, pos);
  if (op == OP_NEG && a->kind == FX_UNARY && a->op == OP_NEG) return a->a;
  FExpr *e = fx_new(FX_UNARY, pos);
  e->op = op; e->a = a;
  return e;
}

FExpr *fx_call(BuiltinFn fn, FExpr **args, int nargs, Pos pos) {
  if (nargs < 0 || nargs > 255) error_at(pos, "%s() with %d arguments: at most 255", builtin_name(fn), nargs);
  FExpr *e = fx_new(FX_CALL, pos);
  e->id = fn; e->args = args; e->nargs = nargs;
  return e;
}

static FExpr *call1(BuiltinFn fn, FExpr *a, Pos pos) {
  FExpr **args = xalloc(sizeof *args);
  args[0] = a;
  return fx_call(fn, args, 1, pos);
}

/* ---- queries ------------------------------------------------------------------------ */
int var_rep(Model *m, int v) {
  int *rep = m->rep.data;
  while (rep[v] != v) {
    int up = rep[v];
    rep[v] = rep[up];   /* path halving */
    v = up;
  }
  return v;
}

static int count(Model *m, const FExpr *e, int var, bool cond, bool *in_cond) {
  if (!e) return 0;
  switch (e->kind) {
  case FX_VAR:
    if (var_rep(m, e->id) != var) return 0;
    if (cond && in_cond) *in_cond = true;
    return cond ? 0 : 1;
  case FX_IF:
    return count(m, fx_cond(e), var, true, in_cond) + count(m, e->a, var, cond, in_cond) +
           count(m, e->b, var, cond, in_cond);
  case FX_BINARY: {
    bool cmp = e->op >= OP_LT && e->op <= OP_OR;
    return count(m, e->a, var, cond || cmp, in_cond) + count(m, e->b, var, cond || cmp, in_cond);
  }
  case FX_UNARY: return count(m, e->a, var, cond || e->op == OP_NOT, in_cond);
  case FX_CALL: {
    /* sign and floor are flat almost everywhere: not a way to solve for x */
    bool flat = e->id == FN_SIGN || e->id == FN_FLOOR;
    int n = 0;
    for (int i = 0; i < e->nargs; i++) n += count(m, e->args[i], var, cond || flat, in_cond);
    return n;
  }
  default: return 0;
  }
}

int fx_count_var(Model *m, const FExpr *e, int var, bool *in_cond) {
  return count(m, e, var, false, in_cond);
}

bool fx_has_time(const FExpr *e) {
  if (!e) return false;
  if (e->kind == FX_TIME || e->kind == FX_TABLE) return true;
  if (e->kind == FX_CALL && e->id >= FN_STEP) return true;
  if (fx_has_time(e->a) || fx_has_time(e->b) || fx_has_time(fx_cond(e))) return true;
  for (int i = 0; i < e->nargs; i++)
    if (fx_has_time(e->args[i])) return true;
  return false;
}

/* ---- printing as nut source ------------------------------------------------------- */
/* Binding strength of an operator, as the parser reads them: or < and <
 * not < comparisons (not chained) < + - < * / < unary minus < ^ (right-
 * associative; -a^2 is -(a^2)). */
static int prec_of(int op) {
  switch (op) {
  case OP_OR: return 1;
  case OP_AND: return 2;
  case OP_NOT: return 3;
  case OP_LT: case OP_LE: case OP_GT: case OP_GE: case OP_EQ: case OP_NE: return 4;
  case OP_ADD: case OP_SUB: return 5;
  case OP_MUL: case OP_DIV: return 6;
  case OP_NEG: return 7;
  default: return 8;   /* OP_POW */
  }
}

/* e where an operand of binding strength `ctx` stands: parentheses only
 * where the reading would otherwise change (a - (b - c), (a + b)*c, (-a)^2,
 * a^(b^c) needs none, (a^b)^c does). */
static void print_in(Model *m, Buf *b, const FExpr *e, int ctx) {
  int own = e->kind == FX_BINARY ? prec_of(e->op) : e->kind == FX_UNARY ? prec_of(e->op)
          : e->kind == FX_IF ? 0 : 9;
  bool paren = own < ctx;
  if (paren) buf_putc(b, '(');
  switch (e->kind) {
  case FX_NUM: buf_number(b, e->num); break;
  case FX_VAR: buf_puts(b, m->vars.data[var_rep(m, e->id)].name); break;
  case FX_PARAM: buf_puts(b, m->params.data[e->id].name); break;
  case FX_TIME: buf_puts(b, "time"); break;
  case FX_PRE: buf_printf(b, "pre(%s)", m->vars.data[var_rep(m, e->id)].name); break;
  case FX_TABLE: buf_printf(b, "table(\"%s\")", m->tables.data[e->id]); break;
  case FX_CALL:
    buf_printf(b, "%s(", builtin_name(e->id));
    for (int i = 0; i < e->nargs; i++) {
      if (i) buf_puts(b, ", ");
      print_in(m, b, e->args[i], 0);
    }
    buf_putc(b, ')');
    break;
  case FX_UNARY:
    buf_puts(b, e->op == OP_NEG ? "-" : "not ");
    print_in(m, b, e->a, e->op == OP_NEG ? own + 1 : own);   /* -(-a), -(a*b); not not a */
    break;
  case FX_BINARY: {
    bool pow = e->op == OP_POW, cmp = own == 4;   /* ^ right-associative, comparisons not chained */
    print_in(m, b, e->a, pow || cmp ? own + 1 : own);
    buf_printf(b, pow ? "%s" : " %s ", op_text(e->op));
    print_in(m, b, e->b, pow ? own : own + 1);
    break;
  }
  case FX_IF:
    buf_puts(b, "if ");
    print_in(m, b, fx_cond(e), 0);
    buf_puts(b, " then ");
    print_in(m, b, e->a, 0);
    buf_puts(b, " else ");
    print_in(m, b, e->b, 0);
    break;
  }
  if (paren) buf_putc(b, ')');
}

void fx_print(Model *m, Buf *b, const FExpr *e) { print_in(m, b, e, 0); }

/* ---- symbolic inversion ------------------------------------------------------------
 * Peels the side that holds var, one operation at a time, applying the
 * inverse to the other side.  Branch choices (documented in language.md):
 * x^2 = r and sqrt: the non-negative root; x^n for odd integer n: the real
 * root with the sign of r; sin/cos/tan: the principal value (asin, acos,
 * atan); cosh: the non-negative acosh. */
/* sqrt(u) = r  →  u = r*sqrt(r)^2: r² where r >= 0, as r*r; not a number
 * where r < 0, for no u has a negative root (r*r there gave a spurious
 * root: a flow Q = K*sqrt(dp) solved backwards as dp = (Q/K)^2 took a
 * negative Q for a positive drop, and a loop "converged" to it); and with
 * the domain extended (sqrt continued as -sqrt(-u) in a loop's residual),
 * -r², the inverse of that continuation. */
static FExpr *sqrt_inverse(FExpr *r, Pos p) {
  return fx_bin(OP_MUL, r, fx_bin(OP_POW, call1(FN_SQRT, r, p), fx_num(2, p), p), p);
}

static FExpr *invert_call(const FExpr *e, FExpr *r, bool *branch) {
  Pos p = e->pos;
  if (e->id == FN_SIN || e->id == FN_COS || e->id == FN_TAN || e->id == FN_COSH) *branch = true;
  switch (e->id) {
  case FN_SQRT: return sqrt_inverse(r, p);
  case FN_EXP: return call1(FN_LOG, r, p);
  case FN_LOG: return call1(FN_EXP, r, p);
  case FN_LOG10: return fx_bin(OP_POW, fx_num(10, p), r, p);
  case FN_SIN: return call1(FN_ASIN, r, p);
  case FN_COS: return call1(FN_ACOS, r, p);
  case FN_TAN: return call1(FN_ATAN, r, p);
  case FN_ASIN: return call1(FN_SIN, r, p);
  case FN_ACOS: return call1(FN_COS, r, p);
  case FN_ATAN: return call1(FN_TAN, r, p);
  case FN_SINH: return call1(FN_ASINH, r, p);
  case FN_COSH: return call1(FN_ACOSH, r, p);
  case FN_TANH: return call1(FN_ATANH, r, p);
  case FN_ASINH: return call1(FN_SINH, r, p);
  case FN_ACOSH: return call1(FN_COSH, r, p);
  case FN_ATANH: return call1(FN_TANH, r, p);
  default: return NULL;
  }
}

/* r = x^n  →  x = root */
static FExpr *invert_power(FExpr *r, double n, Pos p, bool *branch) {
  if (n == floor(n) && fmod(n, 2) == 0) *branch = true;
  if (n == 2) return call1(FN_SQRT, r, p);
  if (n == -1) return fx_bin(OP_DIV, fx_num(1, p), r, p);
  double k = 1 / n;
  if (k == 2) return sqrt_inverse(r, p);   /* x^0.5 = r: as sqrt */
  bool odd_int = n == floor(n) && fmod(fabs(n), 2) == 1;
  if (!odd_int) return fx_bin(OP_POW, r, fx_num(k, p), p);
  /* real odd root keeps the sign: sign(r)*abs(r)^(1/n) */
  FExpr *mag = fx_bin(OP_POW, call1(FN_ABS, r, p), fx_num(k, p), p);
  return fx_bin(OP_MUL, call1(FN_SIGN, r, p), mag, p);
}

static FExpr *peel(Model *m, const FExpr *e, FExpr *r, int var, bool *branch) {
  for (;;) {
    Pos p = e->pos;
    if (e->kind == FX_VAR) return var_rep(m, e->id) == var ? r : NULL;
    if (e->kind == FX_UNARY && e->op == OP_NEG) { r = fx_un(OP_NEG, r, p); e = e->a; continue; }
    if (e->kind == FX_CALL) {
      if (e->nargs != 1) return NULL;
      r = invert_call(e, r, branch);
      if (!r) return NULL;
      e = e->args[0];
      continue;
    }
    if (e->kind != FX_BINARY) return NULL;
    bool in_a = fx_count_var(m, e->a, var, NULL) > 0;
    FExpr *a = e->a, *b = e->b;
    switch (e->op) {
    case OP_ADD: r = fx_bin(OP_SUB, r, in_a ? b : a, p); e = in_a ? a : b; break;
    case OP_SUB:
      r = in_a ? fx_bin(OP_ADD, r, b, p) : fx_bin(OP_SUB, a, r, p);
      e = in_a ? a : b;
      break;
    case OP_MUL: r = fx_bin(OP_DIV, r, in_a ? b : a, p); e = in_a ? a : b; break;
    case OP_DIV:
      r = in_a ? fx_bin(OP_MUL, r, b, p) : fx_bin(OP_DIV, a, r, p);
      e = in_a ? a : b;
      break;
    case OP_POW:
      if (in_a) {
        if (b->kind != FX_NUM || b->num == 0) return NULL;
        r = invert_power(r, b->num, p, branch);
        e = a;
      } else {   /* a^x = r → x = log(r)/log(a) */
        r = fx_bin(OP_DIV, call1(FN_LOG, r, p), call1(FN_LOG, a, p), p);
        e = b;
      }
      break;
    default: return NULL;
    }
  }
}

static FExpr *solve_for(Model *m, FExpr *lhs, FExpr *rhs, int var, bool *branch) {
  bool cond = false;
  int nl = fx_count_var(m, lhs, var, &cond), nr = fx_count_var(m, rhs, var, &cond);
  if (cond || nl + nr != 1) return NULL;
  return nl ? peel(m, lhs, rhs, var, branch) : peel(m, rhs, lhs, var, branch);
}

FExpr *fx_solve_for(Model *m, FExpr *lhs, FExpr *rhs, int var) {
  bool branch = false;
  return solve_for(m, lhs, rhs, var, &branch);
}

FExpr *fx_solve_unique(Model *m, FExpr *lhs, FExpr *rhs, int var) {
  bool branch = false;
  FExpr *x = solve_for(m, lhs, rhs, var, &branch);
  return branch ? NULL : x;
}

/* ---- d/dt of an expression of time and parameters ------------------------------ */
static FExpr *time_expr(Pos p) { FExpr *e = fx_new(FX_TIME, p); return e; }

/* sine(amp, f, phase, offset)' = amp*2*pi*f*cos(2*pi*f*t + phase);
 * ramp(t0, t1, v0, v1)' = (v1 - v0)/(t1 - t0) on [t0, t1), else 0.
 * Their arguments are parameters (flatten.c checks), so only t varies. */
static FExpr *dt_signal(const FExpr *e) {
  Pos p = e->pos;
  FExpr **a = e->args;
  if (e->id == FN_SINE) {
    FExpr *w = fx_bin(OP_MUL, fx_num(2 * M_PI, p), a[1], p);
    FExpr *arg = fx_bin(OP_MUL, w, time_expr(p), p);
    if (e->nargs > 2) arg = fx_bin(OP_ADD, arg, a[2], p);
    return fx_bin(OP_MUL, fx_bin(OP_MUL, a[0], w, p), call1(FN_COS, arg, p), p);
  }
  FExpr *slope = fx_bin(OP_DIV, fx_bin(OP_SUB, a[3], a[2], p), fx_bin(OP_SUB, a[1], a[0], p), p);
  FExpr *inside = fx_bin(OP_AND, fx_bin(OP_GE, time_expr(p), a[0], p),
                         fx_bin(OP_LT, time_expr(p), a[1], p), p);
  FExpr *r = fx_new(FX_IF, p);
  r->cond_ = inside; r->a = slope; r->b = fx_num(0, p);
  return r;
}

/* The differentiation at work: what d/dt of a variable is comes from the
 * caller (index.c: a state's der(), a given's signal derivative); without
 * one a variable cannot be differentiated. */
typedef struct Dt {
  Model *m; FxDerVar dvar; void *ctx;
  FxDerVar dparam;   /* fx_tangent: d of a parameter (NULL: parameters are constant) */
  bool frozen;       /* fx_tangent: the time does not move */
} Dt;
static FExpr *dt(Dt *D, const FExpr *e);

static FExpr *sq(FExpr *u, Pos p) { return fx_bin(OP_MUL, u, u, p); }

/* d/dt f(u) = f'(u) u' for the builtins of one argument */
static FExpr *dt_call1(int fn, FExpr *u, FExpr *du, Pos p) {
  FExpr *one = fx_num(1, p);
  switch (fn) {
  case FN_SIN: return fx_bin(OP_MUL, call1(FN_COS, u, p), du, p);
  case FN_COS: return fx_un(OP_NEG, fx_bin(OP_MUL, call1(FN_SIN, u, p), du, p), p);
  case FN_TAN: return fx_bin(OP_DIV, du, sq(call1(FN_COS, u, p), p), p);
  case FN_ASIN: return fx_bin(OP_DIV, du, call1(FN_SQRT, fx_bin(OP_SUB, one, sq(u, p), p), p), p);
  case FN_ACOS: return fx_un(OP_NEG, fx_bin(OP_DIV, du, call1(FN_SQRT, fx_bin(OP_SUB, one, sq(u, p), p), p), p), p);
  case FN_ATAN: return fx_bin(OP_DIV, du, fx_bin(OP_ADD, one, sq(u, p), p), p);
  case FN_EXP: return fx_bin(OP_MUL, call1(FN_EXP, u, p), du, p);
  case FN_LOG: return fx_bin(OP_DIV, du, u, p);
  case FN_LOG10: return fx_bin(OP_DIV, du, fx_bin(OP_MUL, u, fx_num(log(10.0), p), p), p);
  case FN_SQRT: return fx_bin(OP_DIV, du, fx_bin(OP_MUL, fx_num(2, p), call1(FN_SQRT, u, p), p), p);
  case FN_TANH: {
    FExpr *th = call1(FN_TANH, u, p);
    return fx_bin(OP_MUL, fx_bin(OP_SUB, one, sq(th, p), p), du, p);
  }
  case FN_SINH: return fx_bin(OP_MUL, call1(FN_COSH, u, p), du, p);
  case FN_COSH: return fx_bin(OP_MUL, call1(FN_SINH, u, p), du, p);
  case FN_ASINH: return fx_bin(OP_DIV, du, call1(FN_SQRT, fx_bin(OP_ADD, sq(u, p), one, p), p), p);
  case FN_ACOSH: return fx_bin(OP_DIV, du, call1(FN_SQRT, fx_bin(OP_SUB, sq(u, p), one, p), p), p);
  case FN_ATANH: return fx_bin(OP_DIV, du, fx_bin(OP_SUB, one, sq(u, p), p), p);
  case FN_ABS: return fx_bin(OP_MUL, call1(FN_SIGN, u, p), du, p);
  default: return NULL;
  }
}

/* min and max: the derivative of the argument that is the value (ties:
 * the first), as an if, so that it switches where the value does */
static FExpr *dt_minmax(Dt *D, const FExpr *e) {
  Pos p = e->pos;
  FExpr *best = e->args[0], *dbest = dt(D, best);
  if (!dbest) return NULL;
  for (int i = 1; i < e->nargs; i++) {
    FExpr *a = e->args[i], *da = dt(D, a);
    if (!da) return NULL;
    FExpr *take = fx_bin(e->id == FN_MIN ? OP_LT : OP_GT, a, best, p);
    FExpr *r = fx_new(FX_IF, p);
    r->cond_ = take; r->a = da; r->b = dbest;
    FExpr **args = xalloc(sizeof *args * 2);
    args[0] = best; args[1] = a;
    best = fx_call(e->id, args, 2, p);
    dbest = r;
  }
  return dbest;
}

/* At a frozen time a signal moves only with its arguments: not
 * differentiated there (NULL) unless none of them moves. */
static FExpr *dt_frozen_signal(Dt *D, const FExpr *e) {
  for (int i = 0; i < e->nargs; i++) {
    FExpr *d = dt(D, e->args[i]);
    if (!d || d->kind != FX_NUM || d->num != 0) return NULL;
  }
  return fx_num(0, e->pos);
}

static FExpr *dt_call(Dt *D, const FExpr *e) {
  Pos p = e->pos;
  if (D->frozen && e->id >= FN_STEP) return dt_frozen_signal(D, e);
  if (e->id == FN_SINE || e->id == FN_RAMP) return dt_signal(e);
  if (e->id == FN_SIGN || e->id == FN_FLOOR || e->id == FN_STEP || e->id == FN_PULSE)
    return fx_num(0, p);   /* piecewise constant: zero between its jumps */
  if (e->id == FN_MIN || e->id == FN_MAX) return e->nargs ? dt_minmax(D, e) : NULL;
  if (e->nargs == 2 && (e->id == FN_ATAN2 || e->id == FN_HYPOT || e->id == FN_POW)) {
    FExpr *a = e->args[0], *b = e->args[1], *da = dt(D, a), *db = dt(D, b);
    if (!da || !db) return NULL;
    if (e->id == FN_POW) return dt(D, fx_bin(OP_POW, a, b, p));
    if (e->id == FN_HYPOT)   /* (a a' + b b')/hypot(a, b) */
      return fx_bin(OP_DIV, fx_bin(OP_ADD, fx_bin(OP_MUL, a, da, p), fx_bin(OP_MUL, b, db, p), p),
                    (FExpr *)e, p);
    /* atan2(a, b)' = (b a' - a b')/(a^2 + b^2) */
    return fx_bin(OP_DIV, fx_bin(OP_SUB, fx_bin(OP_MUL, b, da, p), fx_bin(OP_MUL, a, db, p), p),
                  fx_bin(OP_ADD, sq(a, p), sq(b, p), p), p);
  }
  if (e->nargs != 1) return NULL;
  FExpr *u = e->args[0], *du = dt(D, u);
  if (!du) return NULL;
  if (du->kind == FX_NUM && du->num == 0 && e->id != FN_SINE) return fx_num(0, p);
  return dt_call1(e->id, u, du, p);
}

static FExpr *dt_binary(Dt *D, const FExpr *e) {
  Pos p = e->pos;
  if (e->op >= OP_LT) return fx_num(0, p);   /* comparisons and logic: piecewise constant */
  FExpr *a = e->a, *b = e->b;
  FExpr *da = dt(D, a), *db = dt(D, b);
  if (!da || !db) return NULL;
  switch (e->op) {
  case OP_ADD: return fx_bin(OP_ADD, da, db, p);
  case OP_SUB: return fx_bin(OP_SUB, da, db, p);
  case OP_MUL: return fx_bin(OP_ADD, fx_bin(OP_MUL, da, b, p), fx_bin(OP_MUL, a, db, p), p);
  case OP_DIV:
    if (db->kind == FX_NUM && db->num == 0)
      return da->kind == FX_NUM && da->num == 0 ? da : fx_bin(OP_DIV, da, b, p);
    return fx_bin(OP_DIV, fx_bin(OP_SUB, fx_bin(OP_MUL, da, b, p), fx_bin(OP_MUL, a, db, p), p),
                  fx_bin(OP_MUL, b, b, p), p);
  case OP_POW:
    if (db->kind == FX_NUM && db->num == 0) {   /* n a^(n-1) a' */
      FExpr *n1 = b->kind == FX_NUM ? fx_num(b->num - 1, p) : fx_bin(OP_SUB, b, fx_num(1, p), p);
      return fx_bin(OP_MUL, fx_bin(OP_MUL, b, fx_bin(OP_POW, a, n1, p), p), da, p);
    }
    /* a^b (b' log(a) + b a'/a) */
    return fx_bin(OP_MUL, (FExpr *)e, fx_bin(OP_ADD, fx_bin(OP_MUL, db, call1(FN_LOG, a, p), p),
                                                fx_bin(OP_DIV, fx_bin(OP_MUL, b, da, p), a, p), p), p);
  default: return NULL;
  }
}

static FExpr *dt(Dt *D, const FExpr *e) {
  Pos p = e->pos;
  switch (e->kind) {
  case FX_NUM: return fx_num(0, p);
  case FX_PARAM: return D->dparam ? D->dparam(D->ctx, e->id, p) : fx_num(0, p);
  case FX_TIME: return fx_num(D->frozen ? 0 : 1, p);
  case FX_VAR: return D->dvar ? D->dvar(D->ctx, var_rep(D->m, e->id), p) : NULL;
  case FX_TABLE: return D->frozen ? fx_num(0, p) : NULL;   /* a table of the time */
  case FX_PRE: return NULL;
  case FX_UNARY: {
    if (e->op != OP_NEG) return fx_num(0, p);
    FExpr *d = dt(D, e->a);
    return d ? fx_un(OP_NEG, d, p) : NULL;
  }
  case FX_IF: {
    FExpr *da = dt(D, e->a), *db = dt(D, e->b);
    if (!da || !db) return NULL;
    FExpr *r = xalloc(sizeof *r);
    *r = *e;
    r->a = da; r->b = db;
    return r;
  }
  case FX_CALL: return dt_call(D, e);
  case FX_BINARY: return dt_binary(D, e);
  }
  return NULL;
}

FExpr *fx_time_derivative(Model *m, const FExpr *e) {
  Dt D = {m, NULL, NULL, NULL, false};
  return dt(&D, e);
}

FExpr *fx_derivative(Model *m, const FExpr *e, FxDerVar dvar, void *ctx) {
  Dt D = {m, dvar, ctx, NULL, false};
  return dt(&D, e);
}

FExpr *fx_tangent(Model *m, const FExpr *e, FxDerVar dvar, FxDerVar dparam, void *ctx) {
  Dt D = {m, dvar, ctx, dparam, true};
  return dt(&D, e);
}

/* Numbers and parameters only (no variable, no time), memoised in the node. */
bool fx_param_only(FExpr *e) {
  if (!e) return true;
  if (e->konst) return e->konst > 0;
  bool k;
  switch (e->kind) {
  case FX_NUM: case FX_PARAM: k = true; break;
  case FX_VAR: case FX_PRE: case FX_TIME: case FX_TABLE: k = false; break;
  case FX_CALL:
    k = e->id < FN_STEP;   /* signals read the time */
    for (int i = 0; i < e->nargs && k; i++) k = fx_param_only(e->args[i]);
    break;
  default: k = fx_param_only(e->a) && fx_param_only(e->b) && fx_param_only(fx_cond(e)); break;
  }
  e->konst = k ? 1 : -1;
  return k;
}

/* time compared with numbers and parameters: a known switching time, a
 * stop of the integrator rather than an event to search for */
bool fx_time_switch(const FExpr *e) {
  if (e->kind != FX_BINARY || e->op < OP_LT || e->op > OP_NE) return false;
  return (e->a->kind == FX_TIME && fx_param_only(e->b)) || (e->b->kind == FX_TIME && fx_param_only(e->a));
}
