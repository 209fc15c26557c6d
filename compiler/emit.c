/*
 * emit.c — the plan as readable C.
 *
 * The generated file holds the model's tables (parameters, outputs), one
 * function running the planned steps in order, a residual function per
 * algebraic loop, and an nrt_model handed to nrt_main().  Every step carries
 * the file:line and the text of the relation it came from.
 */
#include "graph.h"
#include "runs.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef struct Emit {
  Plan *p;
  Model *m;
  FILE *out;
  int *pre_index;     /* var → index into in->pre, or -1 */
  char *structure;    /* the model's fields that say CVODE's linear solver */
  Buf startup;        /* code filling big tables when the simulator starts */
  bool have_put_text; /* put_text_ written */
  bool transient;
  int nfn;            /* helper functions made so far */
  Buf funcs;          /* loop / solve1 / subtask functions, emitted before their use */
  VEC(FExpr *) roots; /* comparisons located as events */
  int nroots;         /* event functions emitted: roots without repeats */
  /* the relations as diagnosis messages name them, each text once: a step
   * refers to its message by number (rel_where(17)), so that the steps of
   * scalar relations written out one per line are as regular as a for's */
  HashMap msg_index;  /* text -> number + 1 */
  VEC(char *) msgs;
  bool no_roots;      /* emitting a second copy of steps: events already known */
  /* values made of numbers and parameters only are computed once, in derive() */
  bool in_derive;     /* emitting derive() itself, or a cached value's text */
  /* a relation written once for many elements (a `for`, a component array)
   * divides by parameters through their reciprocals (computed in derive());
   * a relation of its own keeps its division, to the last bit */
  bool recip;         /* emitting a step of such a relation */
  unsigned char *copies;  /* per relation: how many come from its source text (up to 255) */
  HashMap cache_map;  /* C text → slot + 1 */
  Buf cache_code;     /* the assignments, for derive() */
  int ncache;
  /* the two-level partition (transient tasks) */
  int nsub;
  const char **sub_names;
  int *state_sub;     /* per state */
  VEC(int) coup;      /* coupling variables */
  VEC(int) coup_sub;  /* their producer */
  /* a transient plan of assignments only: steps() reads the states from y
   * and writes the derivatives to ydot, without copies (y_of, ydot_of:
   * var → index, or -1) */
  bool direct;        /* printing steps() so */
  bool rhs_direct;    /* steps() was printed so */
  int *y_of, *ydot_of;
  Buf *sub_bodies;
  /* loop residuals: sqrt, powers, asin/acos with their domain extended when
   * the runtime asks (in->relax, runtime/loop.c) */
  bool relaxing;      /* emitting a loop's residual function */
  bool relax_used;    /* it has such a function */
} Emit;

/* Up to this many states, the simulator names them (start values, start = static). */
enum { STATE_NAMED = 512 };

/* ---- C text helpers ----------------------------------------------------------------- */
/* "file:line" of a relation, in one of a few reused buffers (pos_str would
 * leave a string in the arena per call, and emit asks per statement) */
static const char *where(Model *m, int rel) {
  static char *ring[8];
  static size_t cap[8];
  static int next;
  if (rel < 0) return "task input";
  Pos p = m->rels.data[rel].pos;
  if (!p.file) return "<builtin>";
  int i = next++ & 7;
  size_t n = strlen(pos_file(p)->path) + 16;
  if (cap[i] < n) {
    free(ring[i]);
    if (!(ring[i] = malloc(n))) error_plain("out of memory");
    cap[i] = n;
  }
  snprintf(ring[i], n, "%s:%d", pos_file(p)->path, p.line);
  return ring[i];
}

/* s made safe inside a C comment (a file name may hold a star and a slash);
 * s itself in the common case */
const char *emit_comment_safe(const char *s) {
  const char *q = s;
  while (*q && (unsigned char)*q >= 32 && !(q[0] == '*' && q[1] == '/') && !(q[0] == '/' && q[1] == '*')) q++;
  if (!*q) return s;
  Buf b = {0};
  c_comment_text(&b, s);
  const char *r = xstrdup(b.data ? b.data : "");
  free(b.data);
  return r;
}

/* where() for a comment */
static const char *cwhere(Model *m, int rel) { return emit_comment_safe(where(m, rel)); }

/* ---- expressions ----------------------------------------------------------------------- */
static void expr(Emit *E, Buf *b, const FExpr *e);

/* "V[12]" without printf (the commonest text of big models) */
static void buf_index(Buf *b, const char *array, int i) {   /* array[i], without printf */
  char s[16], *p = s + sizeof s;
  *--p = 0; *--p = ']';
  unsigned u = (unsigned)i;
  do *--p = (char)('0' + u % 10); while (u /= 10);
  *--p = '[';
  buf_puts(b, array);
  buf_puts(b, p);
}

/* The slot in P[] (after the parameters) holding the value of e (with
 * recip, of 1/e). */
static int cache_slot(Emit *E, const FExpr *e, bool recip) {
  Buf text = {0};
  E->in_derive = true;
  if (recip) buf_puts(&text, "(1.0 / ");
  expr(E, &text, e);
  if (recip) buf_putc(&text, ')');
  E->in_derive = false;
  intptr_t slot = (intptr_t)hashmap_get(&E->cache_map, text.data);
  if (!slot) {
    slot = ++E->ncache;
    hashmap_put(&E->cache_map, xstrdup(text.data), (void *)slot);
    buf_printf(&E->cache_code, "  P[%d] = %s;\n", E->m->params.len + (int)slot - 1, text.data);
  }
  free(text.data);
  return E->m->params.len + (int)slot - 1;
}

/* Inside a loop's residual (not a cached value): the domain may be extended. */
static bool relaxable(Emit *E) {
  if (!E->relaxing || E->in_derive) return false;
  E->relax_used = true;
  return true;
}

/* r*sqrt(r)^2 with the one r: sqrt(u) = r solved for u (expr.c), r^2 where
 * r >= 0 and not a number below; nrt_xsqinv also inverts the continued and
 * smoothed sqrt of a loop's residual exactly. */
static bool sqrt_inverse(const FExpr *e) {
  const FExpr *sq = e->op == OP_MUL ? e->b : NULL;
  return sq && sq->kind == FX_BINARY && sq->op == OP_POW && sq->b->kind == FX_NUM && sq->b->num == 2 &&
         sq->a->kind == FX_CALL && sq->a->id == FN_SQRT && sq->a->nargs == 1 && sq->a->args[0] == e->a;
}

/* x^n for a number n: multiplications for small whole n (pow is slow). */
static bool power(Emit *E, Buf *b, const FExpr *e) {
  if (e->b->kind != FX_NUM) return false;
  double n = e->b->num;
  /* the regularised orifice's (dp^2 + pcr^2)^(1/4) is common: two square roots */
  const char *fn = n == 2 ? "sq_(" : n == 3 ? "cube_(" : n == 0.5 ? "sqrt(" : n == 0.25 ? "sqrt(sqrt(" :
                   n == -0.5 ? "(1.0 / sqrt(" : n == -0.25 ? "(1.0 / sqrt(sqrt(" : NULL;
  const char *close = n == 0.25 || n == -0.5 ? "))" : n == -0.25 ? ")))" : ")";
  if (fn && (n == 0.5 || n == 0.25 || n == -0.5 || n == -0.25) && relaxable(E)) {
    bool quarter = n == 0.25 || n == -0.25;
    buf_puts(b, n < 0 ? "(1.0 / " : "(");
    buf_puts(b, quarter ? "nrt_xsqrt(in->relax, nrt_xsqrt(in->relax, " : "nrt_xsqrt(in->relax, ");
    expr(E, b, e->a);
    buf_puts(b, quarter ? ")))" : "))");
    return true;
  }
  if (fn) { buf_puts(b, fn); expr(E, b, e->a); buf_puts(b, close); return true; }
  if (fabs(n) <= 16 && n == (int)n) {   /* the bound first: (int)n of a huge n is undefined */
    buf_puts(b, "powi_(");
    expr(E, b, e->a);
    buf_printf(b, ", %d)", (int)n);
    return true;
  }
  return false;
}

static void call_args(Emit *E, Buf *b, const FExpr *e, int from) {
  for (int i = from; i < e->nargs; i++) {
    if (i > from) buf_puts(b, ", ");
    expr(E, b, e->args[i]);
  }
}

static void call(Emit *E, Buf *b, const FExpr *e) {
  static const char *const c_name[FN_COUNT] = {
    [FN_SIN] = "sin", [FN_COS] = "cos", [FN_TAN] = "tan", [FN_ASIN] = "asin", [FN_ACOS] = "acos",
    [FN_ATAN] = "atan", [FN_ATAN2] = "atan2", [FN_EXP] = "exp", [FN_LOG] = "log", [FN_LOG10] = "log10",
    [FN_SQRT] = "sqrt", [FN_ABS] = "fabs", [FN_SIGN] = "sign_", [FN_TANH] = "tanh", [FN_SINH] = "sinh",
    [FN_COSH] = "cosh", [FN_POW] = "pow", [FN_HYPOT] = "hypot", [FN_FLOOR] = "floor",
    [FN_ASINH] = "asinh", [FN_ACOSH] = "acosh", [FN_ATANH] = "atanh",
  };
  switch (e->id) {
  case FN_MIN: case FN_MAX: {   /* fmin(fmin(a, b), c) */
    const char *f = e->id == FN_MIN ? "min_(" : "max_(";
    for (int i = 1; i < e->nargs; i++) buf_puts(b, f);
    expr(E, b, e->args[0]);
    for (int i = 1; i < e->nargs; i++) { buf_puts(b, ", "); expr(E, b, e->args[i]); buf_putc(b, ')'); }
    return;
  }
  case FN_SQRT: case FN_ASIN: case FN_ACOS: case FN_POW:
    if (!relaxable(E)) break;
    if (e->id == FN_SQRT) buf_puts(b, "nrt_xsqrt(in->relax, ");
    else if (e->id == FN_POW) buf_puts(b, "nrt_xpow(in->relax, ");
    else buf_printf(b, "%s(nrt_xclamp1(in->relax, ", c_name[e->id]);
    call_args(E, b, e, 0);
    buf_puts(b, e->id == FN_ASIN || e->id == FN_ACOS ? "))" : ")");
    return;
  default: break;
  }
  switch (e->id) {
  case FN_STEP: buf_puts(b, "nrt_sig_step(t, "); call_args(E, b, e, 0); buf_putc(b, ')'); return;
  case FN_RAMP: buf_puts(b, "nrt_sig_ramp(t, "); call_args(E, b, e, 0); buf_putc(b, ')'); return;
  case FN_SINE:
    buf_puts(b, "nrt_sig_sine(t, ");
    call_args(E, b, e, 0);
    for (int i = e->nargs; i < 4; i++) buf_puts(b, ", 0.0");
    buf_putc(b, ')');
    return;
  case FN_PULSE:
    buf_puts(b, "nrt_sig_pulse(t, ");
    call_args(E, b, e, 0);
    if (e->nargs < 5) buf_puts(b, ", 0.0");
    buf_putc(b, ')');
    return;
  default:
    buf_printf(b, "%s(", c_name[e->id]);
    call_args(E, b, e, 0);
    buf_putc(b, ')');
  }
}

static const char *c_op(OpKind op) {
  switch (op) {
  case OP_ADD: return "+";  case OP_SUB: return "-";  case OP_MUL: return "*";
  case OP_DIV: return "/";  case OP_LT: return "<";   case OP_LE: return "<=";
  case OP_GT: return ">";   case OP_GE: return ">=";  case OP_EQ: return "==";
  case OP_NE: return "!=";  case OP_AND: return "&&"; case OP_OR: return "||";
  default: return "?";
  }
}

static void expr(Emit *E, Buf *b, const FExpr *e) {
  Model *m = E->m;
  if (!E->in_derive && e->kind != FX_NUM && e->kind != FX_PARAM && fx_param_only((FExpr *)e)) {
    buf_index(b, "P", cache_slot(E, e, false));
    return;
  }
  switch (e->kind) {
  case FX_NUM: buf_c_number(b, e->num); return;
  case FX_VAR: {
    int v = var_rep(m, e->id);
    if (E->direct && E->y_of[v] >= 0) buf_index(b, "y", E->y_of[v]);
    else if (E->direct && E->ydot_of[v] >= 0) buf_index(b, "ydot", E->ydot_of[v]);
    else buf_index(b, "V", v);
    return;
  }
  case FX_PARAM: buf_index(b, "P", e->id); return;
  case FX_TIME: buf_puts(b, "t"); return;
  case FX_PRE: {
    int v = var_rep(m, e->id);
    if (E->transient && E->pre_index[v] >= 0) buf_printf(b, "in->pre[%d]", E->pre_index[v]);
    else buf_index(b, "V", v);
    return;
  }
  case FX_TABLE: buf_printf(b, "nrt_table_eval(TABLES[%d], t)", e->id); return;
  case FX_CALL: call(E, b, e); return;
  case FX_UNARY:
    buf_puts(b, e->op == OP_NEG ? "(-" : "(!");
    expr(E, b, e->a);
    buf_putc(b, ')');
    return;
  case FX_BINARY:
    if (sqrt_inverse(e)) {   /* sqrt solved backwards (expr.c): its own runtime function */
      buf_puts(b, relaxable(E) ? "nrt_xsqinv(in->relax, " : "nrt_xsqinv(0, ");
      expr(E, b, e->a);
      buf_putc(b, ')');
      return;
    }
    if (e->op == OP_POW) {
      if (power(E, b, e)) return;
      buf_puts(b, relaxable(E) ? "nrt_xpow(in->relax, " : "pow(");
      expr(E, b, e->a);
      buf_puts(b, ", ");
      expr(E, b, e->b);
      buf_putc(b, ')');
      return;
    }
    if (e->op == OP_DIV && E->recip && !E->in_derive && e->b->kind != FX_NUM && fx_param_only(e->b)) {
      /* a divisor of parameters in a relation of many copies: its reciprocal
       * computed once per parameter change (derive), a multiplication here */
      buf_putc(b, '(');
      expr(E, b, e->a);
      buf_puts(b, " * ");
      buf_index(b, "P", cache_slot(E, e->b, true));
      buf_putc(b, ')');
      return;
    }
    buf_putc(b, '(');
    expr(E, b, e->a);
    buf_printf(b, " %s ", c_op(e->op));
    expr(E, b, e->b);
    buf_putc(b, ')');
    return;
  case FX_IF:
    buf_putc(b, '(');
    expr(E, b, fx_cond(e));
    buf_puts(b, " ? ");
    expr(E, b, e->a);
    buf_puts(b, " : ");
    expr(E, b, e->b);
    buf_putc(b, ')');
    return;
  }
}

void emit_fx_c(Model *m, Buf *b, const FExpr *e) {
  Emit E = {0};
  E.m = m;
  E.in_derive = true;   /* parameter-only parts inline: this E's cache of P[] slots is never emitted */
  expr(&E, b, e);
}

/* Comparisons become event functions (a - b) so that a switch is located. */

static void collect_roots(Emit *E, const FExpr *e) {
  if (!e || E->roots.len >= 64 || E->no_roots) return;
  bool constant = fx_param_only((FExpr *)e->a) && fx_param_only((FExpr *)e->b);
  if (e->kind == FX_BINARY && e->op >= OP_LT && e->op <= OP_NE && !constant && !fx_time_switch(e))
    vec_push(&E->roots, (FExpr *)e);
  collect_roots(E, e->a);
  collect_roots(E, e->b);
  collect_roots(E, fx_cond(e));
  for (int i = 0; i < e->nargs; i++) collect_roots(E, e->args[i]);
}

/* ---- steps ------------------------------------------------------------------------------ */
static void step_comment(Emit *E, Buf *b, const char *indent, Step *s) {
  Model *m = E->m;
  buf_printf(b, "%s/* %s", indent, cwhere(m, s->rel));
  if (s->rel >= 0) { buf_puts(b, ": "); c_comment_text(b, m->rels.data[s->rel].text); }
  else if (s->how) { buf_puts(b, ": "); c_comment_text(b, s->how); }
  buf_puts(b, " */\n");
}

static void emit_steps(Emit *E, Buf *b, Step **steps, int n, const char *indent);

/* check_value's recent relation messages (reset by emit_c) */
enum { RECENT = 4 };   /* a ladder's steps alternate between two relations */
static struct { int msg; const char *text, *how; Pos pos; } recent[RECENT];
static int recent_next;


/* The number of message w in the messages' table (rel_where), added once. */
static int message(Emit *E, char *w) {
  intptr_t k = (intptr_t)hashmap_get(&E->msg_index, w);
  if (!k) {
    vec_push(&E->msgs, w);
    k = E->msgs.len;
    hashmap_put(&E->msg_index, w, (void *)k);
  }
  return (int)k - 1;
}

static void check_value(Emit *E, Buf *b, const char *indent, int v, Step *s) {
  Model *m = E->m;
  if (E->direct && E->ydot_of[v] >= 0)   /* the value into V too, for the message */
    buf_printf(b, "%sif (in->diagnose && !isfinite(V[%d] = ydot[%d])) return not_finite(in, t, %d, ", indent, v,
               E->ydot_of[v], v);
  else
    buf_printf(b, "%sif (in->diagnose && !isfinite(V[%d])) return not_finite(in, t, %d, ", indent, v, v);
  /* the relation's message: the same for a run of steps from one source line */
  const char *text = s->rel >= 0 ? m->rels.data[s->rel].text : NULL;
  Pos pos = s->rel >= 0 ? m->rels.data[s->rel].pos : (Pos){0};
  int k = 0;
  while (k < RECENT && !(recent[k].msg >= 0 && text == recent[k].text && s->how == recent[k].how &&
                         pos.file == recent[k].pos.file && pos.line == recent[k].pos.line && pos.col == recent[k].pos.col))
    k++;
  if (k == RECENT) {   /* not among the recent ones: its message (added once) */
    k = recent_next, recent_next = (recent_next + 1) % RECENT;
    recent[k].msg = message(E, xprintf("%s (%s)", where(m, s->rel), text ? text : s->how));
    recent[k].text = text, recent[k].how = s->how, recent[k].pos = pos;
  }
  buf_printf(b, "rel_where(%d));\n", recent[k].msg);
}

/* The messages' table, at the end of the file (rel_where is declared in the
 * header, before any step uses it). */
enum { BIG_TABLE = 512 };   /* more texts than this: filled by loops (below) */
static void emit_messages_lazy(Emit *E);

static void emit_messages(Emit *E) {
  if (E->msgs.len > BIG_TABLE) {
    emit_messages_lazy(E);
    xfree(E->msgs.data);
    E->msgs.data = NULL; E->msgs.len = E->msgs.cap = 0;
    return;
  }
  fprintf(E->out, "/* the relations as the messages name them */\nstatic const char *rel_where(int i) {\n"
                  "  static const char *const text[%d] = {\n", E->msgs.len ? E->msgs.len : 1);
  for (int i = 0; i < E->msgs.len; i++) {
    Buf b = {0};
    buf_puts(&b, "    ");
    buf_c_string(&b, E->msgs.data[i]);
    buf_puts(&b, ",\n");
    fputs(b.data, E->out);
    free(b.data);
  }
  if (!E->msgs.len) fputs("    \"\",\n", E->out);
  fputs("  };\n  return text[i];\n}\n\n", E->out);
  xfree(E->msgs.data);   /* the texts stay in the arena */
  E->msgs.data = NULL; E->msgs.len = E->msgs.cap = 0;
}

static void emit_assign(Emit *E, Buf *b, const char *indent, Step *s) {
  Model *m = E->m;
  step_comment(E, b, indent, s);
  buf_printf(b, "%sV[%d] = ", indent, s->var);
  expr(E, b, s->expr);
  buf_puts(b, ";  /* ");
  c_comment_text(b, m->vars.data[s->var].name);
  buf_puts(b, " */\n");
  if (E->transient) collect_roots(E, s->expr);
  check_value(E, b, indent, s->var, s);
}

/* r = lhs - rhs of relation rel */
static void residual(Emit *E, Buf *b, int rel) {
  FRel *r = &E->m->rels.data[rel];
  buf_putc(b, '(');
  expr(E, b, r->lhs);
  buf_puts(b, ") - (");
  expr(E, b, r->rhs);
  buf_putc(b, ')');
  if (E->transient) { collect_roots(E, r->lhs); collect_roots(E, r->rhs); }
}

static void emit_solve1(Emit *E, Buf *b, const char *indent, Step *s) {
  Model *m = E->m;
  int k = ++E->nfn;
  Buf *f = &E->funcs;
  buf_printf(f, "/* %s solved numerically for %s: ", cwhere(m, s->rel), m->vars.data[s->var].name);
  c_comment_text(f, m->rels.data[s->rel].text);
  buf_printf(f, " */\nstatic int solve%d(void *ctx, const double *x, double *r) {\n"
                "  nrt_inst *in = ctx;\n  double t = in->t;\n  (void)t;\n  V[%d] = x[0];\n  r[0] = ", k, s->var);
  E->relaxing = true;
  E->relax_used = false;
  residual(E, f, s->rel);
  E->relaxing = false;
  buf_puts(f, ";\n  return 0;\n}\n\n");
  step_comment(E, b, indent, s);
  buf_printf(f, "static const char *const solve%d_tear[1] = {", k);
  buf_c_string(f, m->vars.data[s->var].name);
  buf_printf(f, "};\nstatic const char *const solve%d_resid[1] = {", k);
  buf_c_string(f, xprintf("%s: %s", where(m, s->rel), m->rels.data[s->rel].text));
  buf_printf(f, "};\nstatic const nrt_loop solve%d_L = {1, NRT_LOOP_NEWTON, solve%d_tear, solve%d_resid, NULL, NULL, NULL, 0};\n\n", k, k, k);
  buf_printf(b, "%s{ double x = V[%d];  /* %s */\n", indent, s->var, m->vars.data[s->var].name);
  buf_printf(b, "%s  int s = nrt_solve_loop(&solve%d_L, solve%d, in, %s, in->v, &x, &in->solver, &in->newton, &in->err);\n", indent, k, k,
             E->relax_used ? "&in->relax" : "NULL");
  buf_printf(b, "%s  if (s) return failed(in, s, t, ", indent);
  Buf w = {0};
  buf_printf(&w, "solving %s (%s) for %s", m->rels.data[s->rel].text, where(m, s->rel), m->vars.data[s->var].name);
  buf_c_string(b, w.data);
  free(w.data);
  buf_printf(b, ");\n%s  V[%d] = x;\n%s}\n", indent, s->var, indent);
  check_value(E, b, indent, s->var, s);
}

static void emit_subplan(Emit *E, Plan *sp, int k) {
  Model *m = E->m;
  Buf body = {0};
  emit_steps(E, &body, sp->steps.data, sp->steps.len, "  ");
  Buf *f = &E->funcs;
  buf_printf(f, "/* subtask: [");
  for (int i = 0; i < sp->sub_nins; i++) buf_printf(f, "%s%s", i ? ", " : "", m->vars.data[var_rep(m, sp->sub_ins[i])].name);
  buf_puts(f, " -> ");
  for (int i = 0; i < sp->sub_nouts; i++) buf_printf(f, "%s%s", i ? ", " : "", m->vars.data[var_rep(m, sp->sub_outs[i])].name);
  buf_printf(f, "] */\nstatic int sub%d(void *ctx, const double *x, double *out) {\n  nrt_inst *in = ctx;\n  double t = in->t;\n  (void)t;\n", k);
  for (int i = 0; i < sp->sub_nins; i++) buf_printf(f, "  V[%d] = x[%d];\n", var_rep(m, sp->sub_ins[i]), i);
  buf_puts(f, body.data ? body.data : "");
  for (int i = 0; i < sp->sub_nouts; i++) buf_printf(f, "  out[%d] = V[%d];\n", i, var_rep(m, sp->sub_outs[i]));
  buf_puts(f, "  return 0;\n}\n\n");
  free(body.data);
}

static void emit_method(Emit *E, Buf *b, const char *indent, Step *s) {
  Model *m = E->m;
  FRel *rel = &m->rels.data[s->rel];
  step_comment(E, b, indent, s);
  int first = E->nfn + 1;
  for (int k = 0; k < s->nsubplans; k++) emit_subplan(E, E->p->subplans.data[s->subplans[k]], ++E->nfn);
  Buf w = {0};
  buf_printf(&w, "method %s (%s)", rel->meth->fn, where(m, s->rel));
  if (strcmp(rel->meth->fn, "wegstein") == 0) {
    int n = rel->meth->nouts;
    buf_printf(b, "%s{ double x[%d];\n", indent, n);
    for (int i = 0; i < n; i++) { buf_printf(b, "%s  x[%d] = ", indent, i); expr(E, b, rel->meth->ins[i]); buf_puts(b, ";\n"); }
    /* q up to 0.9: Wegstein may damp an oscillating iteration, not only speed up a creeping one */
    buf_printf(b, "%s  nrt_solver_opts wo = in->solver;\n%s  wo.maxit = 200; wo.qmin = -5; wo.qmax = 0.9;\n", indent, indent);
    buf_printf(b, "%s  int s = nrt_wegstein(sub%d, in, %d, x, &wo, &in->newton, &in->err);\n", indent, first, n);
    buf_printf(b, "%s  if (s) return failed(in, s, t, ", indent);
    buf_c_string(b, w.data);
    buf_puts(b, ");\n");
    for (int i = 0; i < n; i++) buf_printf(b, "%s  V[%d] = x[%d];\n", indent, var_rep(m, rel->meth->outs[i]), i);
    buf_printf(b, "%s}\n", indent);
    free(w.data);
    return;
  }
  buf_printf(b, "%s{ double o[%d];\n", indent, rel->meth->nouts);
  for (int k = 0; k < s->nsubplans; k++) {
    Plan *sp = E->p->subplans.data[s->subplans[k]];
    buf_printf(b, "%s  nrt_subtask st%d = {sub%d, in, %d, %d};\n", indent, k, first + k, sp->sub_nins, sp->sub_nouts);
  }
  buf_printf(b, "%s  int s = method_%s(", indent, rel->meth->fn);
  int narg = 0;
  for (int k = 0; k < s->nsubplans; k++) buf_printf(b, "%s&st%d", narg++ ? ", " : "", k);
  for (int i = 0; i < rel->meth->nins; i++) { if (narg++) buf_puts(b, ", "); expr(E, b, rel->meth->ins[i]); }
  for (int i = 0; i < rel->meth->nouts; i++) buf_printf(b, "%s&o[%d]", narg++ ? ", " : "", i);
  buf_puts(b, ");\n");
  buf_printf(b, "%s  if (s) return nrt_fail(&in->err, NRT_EUSER, WHEN(t), \"%%s returned status %%d\", ", indent);
  buf_c_string(b, w.data);
  buf_puts(b, ", s);\n");
  for (int i = 0; i < rel->meth->nouts; i++) {
    int v = var_rep(m, rel->meth->outs[i]);
    buf_printf(b, "%s  V[%d] = o[%d];  /* %s */\n", indent, v, i, m->vars.data[v].name);
  }
  buf_printf(b, "%s}\n", indent);
  free(w.data);
}

/* Methods inside a loop write torn outputs to residuals instead of V. */
/* A method inside a loop: torn outputs give residuals, or for Wegstein the
 * next iterate of their tear (gx). */
static void emit_loop_method(Emit *E, Buf *b, Loop *L, Step *s, int *nres) {
  Model *m = E->m;
  FRel *rel = &m->rels.data[s->rel];
  step_comment(E, b, "  ", s);
  buf_printf(b, "  { double o[%d];\n    int s = method_%s(", rel->meth->nouts, rel->meth->fn);
  int narg = 0;
  for (int i = 0; i < rel->meth->nins; i++) { if (narg++) buf_puts(b, ", "); expr(E, b, rel->meth->ins[i]); }
  for (int i = 0; i < rel->meth->nouts; i++) buf_printf(b, "%s&o[%d]", narg++ ? ", " : "", i);
  /* the place as an argument, escaped: a file name is no format, nor C */
  buf_printf(b, ");\n    if (s) return nrt_fail(&in->err, NRT_EUSER, WHEN(t), \"method %s (%%s) returned status %%d\", ", rel->meth->fn);
  buf_c_string(b, where(m, s->rel));
  buf_puts(b, ", s);\n");
  for (int i = 0; i < rel->meth->nouts; i++) {
    int v = var_rep(m, rel->meth->outs[i]);
    int res = -1;
    for (int k = 0; k < L->nresid; k++)
      if (L->resid[k] == s->rel && L->resid_var[k] == v) res = k;
    if (res >= 0 && L->wtear) { buf_printf(b, "    r[%d] = o[%d];  /* next %s */\n", L->wtear[res], i, m->vars.data[v].name); (*nres)++; }
    else if (res >= 0) { buf_printf(b, "    r[%d] = V[%d] - o[%d];\n", res, v, i); (*nres)++; }
    else buf_printf(b, "    V[%d] = o[%d];\n", v, i);
  }
  buf_puts(b, "  }\n");
}

static void loop_title(Emit *E, Buf *b, Loop *L) {
  Model *m = E->m;
  buf_printf(b, "loop %d over ", L->id);
  for (int i = 0; i < L->ntears && i < 6; i++) buf_printf(b, "%s%s", i ? ", " : "", m->vars.data[L->tears[i]].name);
  if (L->ntears > 6) buf_printf(b, " and %d more", L->ntears - 6);
  buf_puts(b, " (");
  for (int i = 0; i < L->nresid && i < 4; i++) buf_printf(b, "%s%s", i ? ", " : "", where(m, L->resid[i]));
  if (L->nresid > 4) buf_puts(b, ", ...");
  buf_putc(b, ')');
}

typedef VEC(int) PatVec;
static void emit_stmts(Emit *E, Buf *b, const char *indent, Stmt *st, int n);
static void push_line(StmtVec *v, const char *note, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void push_code(StmtVec *v, const char *note, Buf *code);
static char *expr_text(Emit *E, const FExpr *e);

/* The columns (unknowns) of a residual's row, into cols (deduplicated). */
static void pattern_vars(Emit *E, const FExpr *e, const int *col_of, int *stamp, int row, PatVec *cols) {
  if (!e) return;
  Model *m = E->m;
  if (e->kind == FX_VAR || (e->kind == FX_PRE && !(E->transient && E->pre_index[var_rep(m, e->id)] >= 0))) {
    int c = col_of[var_rep(m, e->id)];
    if (c >= 0 && stamp[c] != row + 1) { stamp[c] = row + 1; vec_push(cols, c); }
    return;
  }
  pattern_vars(E, e->a, col_of, stamp, row, cols);
  pattern_vars(E, e->b, col_of, stamp, row, cols);
  pattern_vars(E, fx_cond(e), col_of, stamp, row, cols);
  for (int i = 0; i < e->nargs; i++) pattern_vars(E, e->args[i], col_of, stamp, row, cols);
}

static int cmp_int(const void *a, const void *b) { return (*(const int *)a > *(const int *)b) - (*(const int *)a < *(const int *)b); }

/* ---- big tables, filled when the simulator starts ---------------------------
 * A big model's tables (the 2*10^5 parameter names of a component array,
 * the sparse structure of a ring, a message per relation) are not written as
 * initialisers, megabytes for cc to read, but as statements that become C
 * loops where consecutive entries differ only in numbers; texts as printf
 * formats with their numbers apart (put_text_(..., "seg[%d].R", 1 + k)).
 * The statements go a chunk at a time, as all of them at once would be a
 * peak of their own (a run across a chunk's end becomes two loops). */
enum { BIG_INT_TABLE = 4096, STMT_CHUNK = 16384 };

static void flush_stmts(Emit *E, StmtVec *st, Buf *to, bool last) {
  if (st->len < STMT_CHUNK && !(last && st->len)) return;
  emit_stmts(E, to, "  ", st->data, st->len);
  st->len = 0;
}

/* text as a format: each number after the file's name (up to 9 digits, no
 * leading zero: it prints back as written) a %d into ints, % doubled */
static void text_format(const char *text, Buf *fmt, IntVec *ints) {
  const char *line = text;   /* "path:line (...)": numbers from the line on */
  while (*line && !(line[0] == ':' && line[1] >= '0' && line[1] <= '9')) line++;
  if (!*line) line = text;
  for (const char *c = text; *c;) {
    if (*c >= '0' && *c <= '9' && c > line) {
      const char *e = c;
      while (*e >= '0' && *e <= '9') e++;
      if (e - c <= 9 && (*c != '0' || e - c == 1)) {
        vec_push(ints, atoi(c));
        buf_puts(fmt, "%d");
        c = e;
        continue;
      }
      while (c < e) buf_putc(fmt, *c++);
      continue;
    }
    if (*c == '%') buf_putc(fmt, '%');
    buf_putc(fmt, *c++);
  }
}

/* scratch of push_text */
typedef struct TextPush { Buf code, fmt; IntVec ints; } TextPush;

static void push_text(StmtVec *st, TextPush *tp, const char *table, int i, const char *text) {
  tp->fmt.len = 0;
  if (tp->fmt.data) tp->fmt.data[0] = 0;
  tp->ints.len = 0;
  text_format(text, &tp->fmt, &tp->ints);
  tp->code.len = 0;
  buf_printf(&tp->code, "put_text_(%s, %s_text_, &%s_used_, %d, ", table, table, table, i);
  buf_c_string(&tp->code, tp->fmt.data ? tp->fmt.data : "");
  for (int k = 0; k < tp->ints.len; k++) buf_printf(&tp->code, ", %d", tp->ints.data[k]);
  buf_puts(&tp->code, ");");
  push_code(st, NULL, &tp->code);
}

static void text_push_free(TextPush *tp) { free(tp->code.data); free(tp->fmt.data); }

/* A table of n texts of bytes in all, and put_text_ once per file. */
static void text_table_decl(Emit *E, FILE *out, const char *table, int n, size_t bytes) {
  if (!E->have_put_text) {
    fputs("#include <stdarg.h>\n/* text i of a table: fmt with its numbers, into the table's buffer */\n"
          "static void put_text_(const char **tab, char *buf, size_t *used, int i, const char *fmt, ...) {\n"
          "  va_list ap;\n  va_start(ap, fmt);\n  tab[i] = buf + *used;\n"
          "  *used += (size_t)vsprintf(buf + *used, fmt, ap) + 1;\n  va_end(ap);\n}\n\n", out);
    E->have_put_text = true;
  }
  fprintf(out, "static const char *%s[%d];\nstatic char %s_text_[%zu];\nstatic size_t %s_used_;\n",
          table, n, table, bytes + 1, table);
}

/* A big model's messages, written when one is first asked for. */
static void emit_messages_lazy(Emit *E) {
  FILE *out = E->out;
  int n = E->msgs.len;
  size_t bytes = 0;
  for (int i = 0; i < n; i++) bytes += strlen(E->msgs.data[i]) + 1;
  fputs("/* the relations as the messages name them, written when one is first asked for */\n", out);
  text_table_decl(E, out, "rel_msgs", n, bytes);
  StmtVec st = {0};
  TextPush tp = {0};
  Buf fill = {0};
  for (int i = 0; i < n; i++) {
    push_text(&st, &tp, "rel_msgs", i, E->msgs.data[i]);
    flush_stmts(E, &st, &fill, i == n - 1);
  }
  stmts_free(&st);
  text_push_free(&tp);
  fprintf(out, "\nstatic void rel_msgs_fill_(void) {\n%s}\n\n"
               "static const char *rel_where(int i) {\n  if (!rel_msgs_used_) rel_msgs_fill_();\n  return rel_msgs[i];\n}\n\n",
          fill.data ? fill.data : "");
  free(fill.data);
}

/* A big model's parameter names and defaults, filled by tables_init_(). */
static void emit_param_fill(Emit *E) {
  Model *m = E->m;
  FILE *out = E->out;
  int np = m->params.len;
  size_t bytes = 0;
  for (int i = 0; i < np; i++) bytes += strlen(m->params.data[i].name) + 1;
  fputs("/* the parameters' names and defaults, filled by tables_init_() */\n", out);
  text_table_decl(E, out, "param_names", np, bytes);
  fprintf(out, "static double param_defaults[%d];\n\n", np);
  StmtVec st = {0};
  TextPush tp = {0};
  buf_puts(&E->startup, "  /* param_names */\n");
  for (int i = 0; i < np; i++) {
    push_text(&st, &tp, "param_names", i, m->params.data[i].name);
    flush_stmts(E, &st, &E->startup, i == np - 1);
  }
  buf_puts(&E->startup, "  /* param_defaults */\n");
  for (int i = 0; i < np; i++) {
    const FParam *p = &m->params.data[i];
    tp.code.len = 0;
    buf_printf(&tp.code, "param_defaults[%d] = ", i);
    buf_c_number(&tp.code, p->is_num ? p->num : 0);
    buf_puts(&tp.code, p->is_num ? ";" : ";  /* derived */");
    push_code(&st, NULL, &tp.code);
    flush_stmts(E, &st, &E->startup, i == np - 1);
  }
  stmts_free(&st);
  text_push_free(&tp);
}

/* An int table: an initialiser when small, filled by tables_init_() when big. */
static void int_table(Emit *E, Buf *f, const char *name, const int *v, int n) {
  if (n > BIG_INT_TABLE) {
    buf_printf(f, "static int %s[%d];  /* filled by tables_init_() */\n", name, n);
    buf_printf(&E->startup, "  /* %s */\n", name);
    StmtVec st = {0};
    for (int i = 0; i < n; i++) {
      push_line(&st, NULL, "%s[%d] = %d;", name, i, v[i]);
      flush_stmts(E, &st, &E->startup, i == n - 1);
    }
    stmts_free(&st);
    return;
  }
  buf_printf(f, "static const int %s[%d] = {", name, n ? n : 1);
  for (int i = 0; i < n; i++) buf_printf(f, "%s%d", i % 16 ? ", " : i ? ",\n  " : "\n  ", v[i]);
  buf_puts(f, n ? "\n};\n" : "0};\n");
}

/* A loop solved whole by sparse Newton (plan.c's whole_loop): which
 * unknowns each residual holds, as compressed columns, rows sorted. */
static void emit_sparsity(Emit *E, Loop *L, int k) {
  Model *m = E->m;
  int n = L->ntears;
  int *col_of = xalloc(sizeof(int) * (size_t)(m->vars.len + 1));
  for (int v = 0; v < m->vars.len; v++) col_of[v] = -1;
  for (int j = 0; j < n; j++) col_of[L->tears[j]] = j;
  int *stamp = xalloc(sizeof(int) * (size_t)(n + 1));
  PatVec rows = {0}, cols = {0}, one = {0};   /* entries (row, col) by row */
  for (int i = 0; i < L->nresid; i++) {
    FRel *rel = &m->rels.data[L->resid[i]];
    one.len = 0;
    if (L->resid_var[i] < 0) {
      pattern_vars(E, rel->lhs, col_of, stamp, i, &one);
      pattern_vars(E, rel->rhs, col_of, stamp, i, &one);
    } else {   /* V[out] - the method's value: the output and the inputs */
      int c = col_of[L->resid_var[i]];
      if (c >= 0 && stamp[c] != i + 1) { stamp[c] = i + 1; vec_push(&one, c); }
      for (int a = 0; a < rel->meth->nins; a++) pattern_vars(E, rel->meth->ins[a], col_of, stamp, i, &one);
    }
    for (int q = 0; q < one.len; q++) { vec_push(&rows, i); vec_push(&cols, one.data[q]); }
  }
  int nnz = rows.len;
  int *colptr = xalloc(sizeof(int) * (size_t)(n + 1)), *rowind = xalloc(sizeof(int) * (size_t)(nnz + 1));
  int *fill = xalloc(sizeof(int) * (size_t)(n + 1));
  for (int q = 0; q < nnz; q++) colptr[cols.data[q] + 1]++;
  for (int j = 0; j < n; j++) colptr[j + 1] += colptr[j];
  for (int q = 0; q < nnz; q++) rowind[colptr[cols.data[q]] + fill[cols.data[q]]++] = rows.data[q];   /* rows ascending */
  for (int j = 0; j < n; j++) qsort(rowind + colptr[j], (size_t)(colptr[j + 1] - colptr[j]), sizeof(int), cmp_int);
  Buf *f = &E->funcs;
  buf_printf(f, "/* loop %d: the structure of its Jacobian (%d unknowns, %d entries) */\n", L->id, n, nnz);
  int_table(E, f, xprintf("loop%d_colptr", k), colptr, n + 1);
  int_table(E, f, xprintf("loop%d_rowind", k), rowind, nnz);
  buf_printf(f, "static const nrt_sparsity loop%d_S = {%d, %d, loop%d_colptr, loop%d_rowind};\n\n", k, n, nnz, k, k);
}

/* The loop as nrt_solve_loop sees it: its solver and, up to LOOP_NAMED
 * unknowns, the names its failures are told in. */
enum { LOOP_NAMED = 512, LOOP_INPUTS = 64 };

/* The known variables an expression reads (not the loop's own), once each. */
static void loop_inputs(Emit *E, const FExpr *e, const bool *own, IntVec *in) {
  if (!e || in->len >= LOOP_INPUTS) return;
  if (e->kind == FX_VAR) {
    int v = var_rep(E->m, e->id);
    for (int i = 0; i < in->len; i++) if (in->data[i] == v) return;
    if (!own[v]) vec_push(in, v);
    return;
  }
  loop_inputs(E, e->a, own, in);
  loop_inputs(E, e->b, own, in);
  loop_inputs(E, fx_cond(e), own, in);
  for (int i = 0; i < e->nargs; i++) loop_inputs(E, e->args[i], own, in);
}

/* Their indices: the runtime spreads failed starts over their range. */
static int emit_loop_inputs(Emit *E, Loop *L, int k) {
  Model *m = E->m;
  bool *own = xalloc(sizeof(bool) * (size_t)(m->vars.len + 1));
  for (int i = 0; i < L->nvars; i++) own[var_rep(m, L->vars[i])] = true;
  for (int i = 0; i < L->ntears; i++) own[var_rep(m, L->tears[i])] = true;
  IntVec in = {0};
  for (int i = 0; i < L->ninner; i++) {
    Step *st = L->inner[i];
    if (st->kind == ST_METHOD) {
      for (int a = 0; a < m->rels.data[st->rel].meth->nins; a++) loop_inputs(E, m->rels.data[st->rel].meth->ins[a], own, &in);
    } else loop_inputs(E, st->expr, own, &in);
  }
  for (int i = 0; i < L->nresid; i++) {
    if (L->resid_var[i] >= 0) continue;
    loop_inputs(E, m->rels.data[L->resid[i]].lhs, own, &in);
    loop_inputs(E, m->rels.data[L->resid[i]].rhs, own, &in);
  }
  if (in.len) {
    buf_printf(&E->funcs, "static const int loop%d_in[%d] = {", k, in.len);
    for (int i = 0; i < in.len; i++) buf_printf(&E->funcs, "%s%d", i ? ", " : "", in.data[i]);
    buf_puts(&E->funcs, "};\n");
  }
  return in.len;
}

static void emit_loop_desc(Emit *E, Loop *L, int k, const char *solver, bool sparse) {
  Model *m = E->m;
  Buf *f = &E->funcs;
  int nin = emit_loop_inputs(E, L, k);
  bool named = L->ntears <= LOOP_NAMED;
  if (named) {
    buf_printf(f, "static const char *const loop%d_tear[%d] = {", k, L->ntears);
    for (int i = 0; i < L->ntears; i++) { buf_puts(f, i ? ", " : ""); buf_c_string(f, m->vars.data[L->tears[i]].name); }
    buf_printf(f, "};\nstatic const char *const loop%d_resid[%d] = {", k, L->nresid);
    for (int i = 0; i < L->nresid; i++) {
      buf_puts(f, i ? ",\n  " : "\n  ");
      buf_c_string(f, xprintf("%s: %s", where(m, L->resid[i]), m->rels.data[L->resid[i]].text));
    }
    buf_puts(f, "};\n");
  }
  buf_printf(f, "static const nrt_loop loop%d_L = {%d, %s, ", k, L->ntears, solver);
  if (named) buf_printf(f, "loop%d_tear, loop%d_resid, ", k, k);
  else buf_puts(f, "NULL, NULL, ");
  if (sparse) buf_printf(f, "&loop%d_S, NULL, ", k);   /* the workspace: the instance's own */
  else buf_puts(f, "NULL, NULL, ");
  if (nin) buf_printf(f, "loop%d_in, %d};\n\n", k, nin);
  else buf_puts(f, "NULL, 0};\n\n");
}

static void emit_loop(Emit *E, Buf *b, const char *indent, Step *s) {
  Model *m = E->m;
  Loop *L = s->loop;
  int k = ++E->nfn;
  Buf body = {0};
  StmtVec st = {0};
  for (int i = 0; i < L->ntears; i++)
    push_line(&st, xprintf("tear: %s", m->vars.data[L->tears[i]].name), "V[%d] = x[%d];", L->tears[i], i);
  int nres = 0;
  E->relaxing = !L->wtear;
  E->relax_used = false;
  for (int i = 0; i < L->ninner; i++) {
    Step *in = L->inner[i];
    if (in->kind == ST_METHOD) {
      emit_stmts(E, &body, "  ", st.data, st.len);
      st.len = 0;
      emit_loop_method(E, &body, L, in, &nres);
    } else {
      Buf c = {0};
      buf_index(&c, "V", in->var);
      buf_puts(&c, " = ");
      expr(E, &c, in->expr);
      buf_putc(&c, ';');
      push_code(&st, m->vars.data[in->var].name, &c);
      st.data[st.len - 1].step = in;
      if (E->transient) collect_roots(E, in->expr);
    }
  }
  for (int i = 0; i < L->nresid; i++) {
    if (L->resid_var[i] >= 0 || L->wtear) continue;
    Buf c = {0}, cm = {0};
    buf_printf(&cm, "residual: %s: ", cwhere(m, L->resid[i]));
    c_comment_text(&cm, m->rels.data[L->resid[i]].text);
    buf_index(&c, "r", i);
    buf_puts(&c, " = ");
    residual(E, &c, L->resid[i]);
    buf_putc(&c, ';');
    push_code(&st, NULL, &c);
    st.data[st.len - 1].comment = cm.data;
  }
  emit_stmts(E, &body, "  ", st.data, st.len);
  E->relaxing = false;
  st.len = 0;
  for (int i = 0; i < L->nresid; i++) {
    if (L->resid_var[i] >= 0 || !L->wtear) continue;
    {   /* Wegstein: the relation solved for its tear is the next iterate */
      int j = L->wtear[i];
      buf_printf(&body, "  /* next %s from %s: ", m->vars.data[L->tears[j]].name, cwhere(m, L->resid[i]));
      c_comment_text(&body, m->rels.data[L->resid[i]].text);
      buf_printf(&body, " */\n  r[%d] = ", j);
      expr(E, &body, L->wexpr[i]);
      buf_puts(&body, ";\n");
      continue;
    }
  }
  Buf title = {0};
  loop_title(E, &title, L);
  Buf *f = &E->funcs;
  buf_puts(f, "/* ");
  c_comment_text(f, title.data);
  buf_printf(f, L->wtear ? ": the tears' next iterate, x = G(x) */\n" : ": residuals of the torn relations */\n");
  buf_printf(f, "static int loop%d(void *ctx, const double *x, double *r) {\n"
                "  nrt_inst *in = ctx;\n  double t = in->t;\n  (void)t;\n%s  return 0;\n}\n\n", k, body.data);
  free(body.data);
  int n = L->ntears;
  bool sparse = !L->wtear && L->whole, kinsol = strncmp(L->solver, "kinsol", 6) == 0;
  const char *solver = L->wtear ? "nrt_wegstein" : sparse ? (kinsol ? "nrt_kinsol_klu" : "nrt_sparse_newton") :
                       kinsol ? "nrt_kinsol" : "nrt_newton";
  if (sparse) emit_sparsity(E, L, k);
  buf_printf(b, "%s/* ", indent);
  c_comment_text(b, title.data);
  buf_printf(b, ", solved by %s */\n", solver + 4);
  if (n > 64) {   /* big: not on the stack, and the instance's own (instances run on threads) */
    buf_printf(b, "%s{ double *x = nrt_loop_buf(in, %d, %d), *r = x ? x + %d : NULL;\n", indent, k, n, n);
    buf_printf(b, "%s  if (!x) return failed(in, NRT_ENOMEM, t, \"out of memory\");\n", indent);
  } else buf_printf(b, "%s{ double x[%d], r[%d];\n", indent, n, n);
  char ind2[64];
  snprintf(ind2, sizeof ind2, "%s  ", indent);
  for (int i = 0; i < n; i++) push_line(&st, NULL, "x[%d] = V[%d];", i, L->tears[i]);
  emit_stmts(E, b, ind2, st.data, st.len);
  st.len = 0;
  if (L->wtear) {
    emit_loop_desc(E, L, k, "NRT_LOOP_NEWTON", false);   /* its names, for Wegstein's messages */
    buf_printf(b, "%s  nrt_solver_opts wo = in->solver;\n%s  wo.maxit = 200; wo.qmin = -5; wo.qmax = 0.9;\n", indent, indent);
    buf_printf(b, "%s  wo.name = nrt_loop_name; wo.name_ctx = (void *)&loop%d_L;\n", indent, k);
    buf_printf(b, "%s  int s = nrt_wegstein(loop%d, in, %d, x, &wo, &in->newton, &in->err);\n", indent, k, n);
  } else {
    emit_loop_desc(E, L, k, sparse ? (kinsol ? "NRT_LOOP_KINSOL_KLU" : "NRT_LOOP_SPARSE") : kinsol ? "NRT_LOOP_KINSOL" : "NRT_LOOP_NEWTON", sparse);
    if (sparse) {
      buf_printf(b, "%s  nrt_loop L = loop%d_L;\n%s  L.ws = nrt_loop_ws(in, %d, %s);\n", indent, k, indent, k,
                 kinsol ? "NRT_LOOP_KINSOL_KLU" : "NRT_LOOP_SPARSE");
      buf_printf(b, "%s  int s = nrt_solve_loop(&L, loop%d, in, %s, in->v, x, &in->solver, &in->newton, &in->err);\n", indent, k,
                 E->relax_used ? "&in->relax" : "NULL");
    } else
      buf_printf(b, "%s  int s = nrt_solve_loop(&loop%d_L, loop%d, in, %s, in->v, x, &in->solver, &in->newton, &in->err);\n", indent, k, k,
                 E->relax_used ? "&in->relax" : "NULL");
  }
  buf_printf(b, "%s  if (s) return failed(in, s, t, ", indent);
  buf_c_string(b, title.data);
  buf_printf(b, ");\n%s  loop%d(in, x, r);  /* leave the block's variables at the solution */\n%s}\n", indent, k, indent);
  for (int i = 0; i < L->nvars; i++) {
    Buf c = {0};
    check_value(E, &c, "", L->vars[i], s);
    push_code(&st, NULL, &c);
  }
  emit_stmts(E, b, indent, st.data, st.len);
  stmts_free(&st);
  free(title.data);
}

/* ---- regular runs as C loops (runs.c finds them) --------------------------------------- */
static void emit_one_step(Emit *E, Buf *b, const char *indent, Step *s);

static void emit_stmts(Emit *E, Buf *b, const char *indent, Stmt *st, int n) {
  char inner[64];
  snprintf(inner, sizeof inner, "%s  ", indent);
  for (int i = 0; i < n;) {
    if (!st[i].key) { emit_one_step(E, b, indent, st[i].step); i++; continue; }
    int best = 0, period = 1;
    for (int p = 1; p <= RUN_PERIOD; p++) {
      int k = run_count(st, i, n, p);
      if (k >= RUN_MIN && k * p > best * period) { best = k; period = p; }
    }
    for (int j = i; j < i + (best ? best * period : 1); j++)   /* events, in step order */
      if (E->transient && st[j].step && st[j].step->expr) collect_roots(E, st[j].step->expr);
    if (!best) {
      if (st[i].step) step_comment(E, b, indent, st[i].step);
      else if (st[i].comment) buf_printf(b, "%s/* %s */\n", indent, st[i].comment);
      stmt_code(b, indent, &st[i], NULL, st[i].note);
      i++;
      continue;
    }
    if (period == 1 && copy_run(b, indent, &st[i], &st[i + 1], best)) { i += best; continue; }
    /* the first line of each statement in the loop; the others (the checks
     * of diagnosis mode) in a second loop, so that the first has no branch */
    Buf checks = {0};
    RunForm forms[RUN_PERIOD];
    for (int q = 0; q < period; q++) forms[q] = run_form(st, i, period, q, best);
    buf_printf(b, "%s/* %d times: */\n", indent, best);
    RunCarries carried = run_carries(b, indent, E->m, &st[i], period, best, forms);
    buf_printf(b, "%sfor (int k = 0; k < %d; k++) {\n", indent, best);
    run_carries_begin(b, inner, &carried);
    for (int q = 0; q < period; q++) {
      Stmt *a = &st[i + q], *z = &st[i + (best - 1) * period + q];
      RunForm form = forms[q];
      if (a->step) step_comment(E, b, inner, a->step);
      else if (a->comment) buf_printf(b, "%s/* %s */\n", inner, a->comment);
      const char *note = a->note && z->note ? xprintf("%s .. %s", a->note, z->note) : NULL;
      Buf code = {0};
      stmt_code(&code, inner, a, &form, note);
      char *nl = strchr(code.data, '\n');
      if (nl && nl[1]) { buf_puts(&checks, nl + 1); nl[1] = 0; }
      buf_puts(b, code.data);
      free(code.data);
    }
    run_carries_end(b, inner, &carried);
    for (int q = 0; q < period; q++) run_form_free(&forms[q]);
    buf_printf(b, "%s}\n", indent);
    if (checks.data) {
      buf_printf(b, "%sif (in->diagnose)\n%s  for (int k = 0; k < %d; k++) {\n", indent, indent, best);
      for (char *line = checks.data; *line;) {   /* one level deeper */
        char *e = strchr(line, '\n');
        buf_printf(b, "  %.*s\n", (int)(e - line), line);
        line = e + 1;
      }
      buf_printf(b, "%s  }\n", indent);
      free(checks.data);
    }
    i += best * period;
  }
  for (int i = 0; i < n; i++) stmt_clear(&st[i]);
}

/* An assignment step as a statement: the value, then its check. */
static Stmt assign_stmt(Emit *E, Step *s) {
  Model *m = E->m;
  Buf code = {0};
  E->recip = s->rel >= 0 && E->copies && E->copies[s->rel] >= RUN_MIN;
  if (E->direct && E->ydot_of[s->var] >= 0) {
    /* a derivative: rhs() tests them all after the steps, unless the
     * integrator tests the new state instead (in->unchecked) */
    buf_printf(&code, "ydot[%d] = ", E->ydot_of[s->var]);
    expr(E, &code, s->expr);
    buf_puts(&code, ";\n");
  } else {
    buf_printf(&code, "V[%d] = ", s->var);
    expr(E, &code, s->expr);
    buf_puts(&code, ";\n");
  }
  E->recip = false;
  check_value(E, &code, "", s->var, s);
  Stmt st = stmt_of(code.data, s, m->vars.data[s->var].name);
  free(code.data);
  return st;
}

static void emit_one_step(Emit *E, Buf *b, const char *indent, Step *s) {
  switch (s->kind) {
  case ST_ASSIGN: emit_assign(E, b, indent, s); break;
  case ST_SOLVE1: emit_solve1(E, b, indent, s); break;
  case ST_METHOD: emit_method(E, b, indent, s); break;
  case ST_LOOP: emit_loop(E, b, indent, s); break;
  }
}

/* Statements one per variable, parameter or step of a big model (start
 * values, derived parameters, the steps) go a chunk at a time, not all at
 * once: 10^6 of them held 280 MB, about 150 bytes each.  A run longer than
 * a chunk (2^17 statements) becomes loops of the chunk's length: the
 * chunks are big, so that this is rare and the C grows little with N. */
enum { BIG_CHUNK = 1 << 17 };
static void big_chunk(Emit *E, StmtVec *st, Buf *b, const char *indent) {
  if (st->len < BIG_CHUNK) return;
  emit_stmts(E, b, indent, st->data, st->len);
  st->len = 0;
}

static void emit_steps(Emit *E, Buf *b, Step **plan_order, int n, const char *indent) {
  StmtVec st = {0};
  Step **steps = malloc(sizeof *steps * (size_t)(n + 1));
  if (!steps) error_plain("out of memory");
  runs_schedule(E->m, plan_order, n, steps);   /* consumers after their producers: runs fuse */
  for (int i = 0; i < n; i++) {
    Step *s = steps[i];
    if (s->kind == ST_ASSIGN && s->expr) stmt_push(&st, assign_stmt(E, s));
    else stmt_push(&st, ((Stmt){.step = s}));
    big_chunk(E, &st, b, indent);
  }
  emit_stmts(E, b, indent, st.data, st.len);
  stmts_free(&st);
  free(steps);
}

/* One line of code (with a trailing note, or NULL) as a statement. */
static void push_line(StmtVec *v, const char *note, const char *fmt, ...) {
  char tmp[512], *code = tmp;   /* a line nearly always fits: one vsnprintf, no malloc */
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(tmp, sizeof tmp - 1, fmt, ap);
  va_end(ap);
  if (n < 0) n = 0;
  if ((size_t)n >= sizeof tmp - 1) {
    if (!(code = malloc((size_t)n + 2))) error_plain("out of memory");
    va_start(ap, fmt);
    vsnprintf(code, (size_t)n + 1, fmt, ap);
    va_end(ap);
  }
  code[n] = '\n';
  code[n + 1] = 0;
  stmt_push(v, stmt_of(code, NULL, note));
  if (code != tmp) free(code);
}

/* The code in c (its newline added if missing) as a statement; c is freed. */
static void push_code(StmtVec *v, const char *note, Buf *c) {
  if (!c->len || c->data[c->len - 1] != '\n') buf_putc(c, '\n');
  stmt_push(v, stmt_of(c->data, NULL, note));
  free(c->data);
  *c = (Buf){0};
}

/* The C text of an expression (malloc'ed; free it). */
static char *expr_text(Emit *E, const FExpr *e) {
  Buf b = {0};
  expr(E, &b, e);
  return b.data;
}

/* ---- parameters ---------------------------------------------------------------------------- */
static void param_deps(Model *m, const FExpr *e, int *order, int *state, int *n, int id);

static void visit_param(Model *m, int id, int *order, int *state, int *n) {
  if (state[id] == 2) return;
  if (state[id] == 1) error_at(m->params.data[id].pos, "parameter '%s' depends on itself", m->params.data[id].name);
  state[id] = 1;
  if (m->params.data[id].value) param_deps(m, m->params.data[id].value, order, state, n, id);
  state[id] = 2;
  order[(*n)++] = id;
}

static void param_deps(Model *m, const FExpr *e, int *order, int *state, int *n, int id) {
  if (!e) return;
  if (e->kind == FX_VAR || e->kind == FX_PRE || e->kind == FX_TIME || e->kind == FX_TABLE)
    error_at(e->pos, "parameter '%s' must be computed from numbers and parameters only", m->params.data[id].name);
  if (e->kind == FX_PARAM) visit_param(m, e->id, order, state, n);
  param_deps(m, e->a, order, state, n, id);
  param_deps(m, e->b, order, state, n, id);
  param_deps(m, fx_cond(e), order, state, n, id);
  for (int i = 0; i < e->nargs; i++) param_deps(m, e->args[i], order, state, n, id);
}

/* What emit_params would find wrong with the parameters (a cycle, a value
 * of variables or time), for nutc check. */
void emit_check_params(Model *m) {
  int np = m->params.len, n = 0;
  int *order = xalloc(sizeof(int) * (size_t)(np + 1)), *state = xalloc(sizeof(int) * (size_t)(np + 1));
  for (int i = 0; i < np; i++) visit_param(m, i, order, state, &n);
}

static void emit_params(Emit *E) {
  Model *m = E->m;
  FILE *out = E->out;
  int np = m->params.len;
  /* the two tables a line at a time, straight to the file: a component
   * array of 10^6 elements has 2*10^6 parameters */
  Buf b = {0};
  if (np > BIG_TABLE) emit_param_fill(E);
  else {
  fprintf(out, "static const char *const param_names[%d] = {\n", np ? np : 1);
  for (int i = 0; i < np; i++) {
    b.len = 0;
    buf_puts(&b, "  ");
    buf_c_string(&b, m->params.data[i].name);
    buf_puts(&b, ",\n");
    fputs(b.data, out);
  }
  if (!np) fputs("  \"\"\n", out);
  fprintf(out, "};\nstatic const double param_defaults[%d] = {\n", np ? np : 1);
  for (int i = 0; i < np; i++) {
    b.len = 0;
    buf_puts(&b, "  ");
    buf_c_number(&b, m->params.data[i].is_num ? m->params.data[i].num : 0);
    buf_puts(&b, m->params.data[i].is_num ? ",\n" : ",  /* derived */\n");
    fputs(b.data, out);
  }
  if (!np) fputs("  0\n", out);
  fputs("};\n\n", out);
  }
  b.len = 0;
  buf_puts(&b, "/* parameters given by expressions, in dependency order (-p overrides) */\n"
               "static int derive(nrt_inst *in) {\n");
  E->in_derive = true;
  int *order = xalloc(sizeof(int) * (size_t)(np + 1)), *state = xalloc(sizeof(int) * (size_t)(np + 1)), n = 0;
  for (int i = 0; i < np; i++) visit_param(m, i, order, state, &n);
  StmtVec st = {0};
  for (int k = 0; k < n; k++) {
    FParam *p = &m->params.data[order[k]];
    if (p->is_num || !p->value) continue;
    char *x = expr_text(E, p->value);
    push_line(&st, p->name, "if (!in->pset[%d]) P[%d] = %s;", order[k], order[k], x);
    free(x);
    big_chunk(E, &st, &b, "  ");
  }
  emit_stmts(E, &b, "  ", st.data, st.len);
  E->in_derive = false;
  if (E->ncache) {
    buf_printf(&b, "  /* %d values made of parameters only, used by the steps */\n", E->ncache);
    st.len = 0;
    for (char *line = E->cache_code.data; *line;) {   /* "  P[k] = ...;\n" each */
      char *nl = strchr(line, '\n');
      *nl = 0;
      push_line(&st, NULL, "%s", line + 2);
      line = nl + 1;
    }
    emit_stmts(E, &b, "  ", st.data, st.len);
  }
  stmts_free(&st);
  buf_puts(&b, "  (void)in;\n  return 0;\n}\n\n");
  fputs(b.data, out);
  free(b.data);
  free(E->cache_code.data);
}

/* ---- the whole file ------------------------------------------------------------------------ */
static void emit_prototypes(Emit *E) {
  Model *m = E->m;
  HashMap seen = {0};
  for (int r = 0; r < m->rels.len; r++) {
    FRel *rel = &m->rels.data[r];
    if (rel->kind != REL_METHOD || strcmp(rel->meth->fn, "wegstein") == 0 || hashmap_get(&seen, rel->meth->fn)) continue;
    hashmap_put(&seen, rel->meth->fn, rel);
    /* method_f is the C symbol f: the name cannot clash with a header's or this file's */
    fprintf(E->out, "int method_%s(", rel->meth->fn);
    int n = 0;
    for (int i = 0; i < rel->meth->nsubs; i++) fprintf(E->out, "%sconst nrt_subtask *", n++ ? ", " : "");
    for (int i = 0; i < rel->meth->nins; i++) fprintf(E->out, "%sdouble", n++ ? ", " : "");
    for (int i = 0; i < rel->meth->nouts; i++) fprintf(E->out, "%sdouble *", n++ ? ", " : "");
    fprintf(E->out, ") __asm__(\"%s\");  /* %s */\n", rel->meth->fn, emit_comment_safe(pos_str(rel->pos)));
  }
}

static void emit_header(Emit *E) {
  Model *m = E->m;
  Task *task = m->task;
  Buf b = {0};
  buf_puts(&b, "/* Generated by nutc " NUTC_VERSION " from ");
  c_comment_text(&b, pos_file(task->pos)->path);
  buf_printf(&b, ", task %s (%s).\n", task->name, emit_comment_safe(pos_str(task->pos)));
  buf_printf(&b, " * %s task: %d variables, %d parameters, %d relations; the plan has %d steps and %d loops.\n",
             m->kind == TASK_STATIC ? "static" : m->kind == TASK_STEADY ? "steady" : "transient",
             m->vars.len, m->params.len, m->rels.len, E->p->steps.len, E->p->nloops);
  buf_puts(&b, " * Each step names the relation it came from; `nutc plan` tells why. Do not edit:\n"
               " * change the class files and generate again. */\n"
               "#include <math.h>\n#include <stdio.h>\n#include <stdlib.h>\n#include <string.h>\n#include \"nutrt.h\"\n\n"
               "#define P (in->p)\n#define V (in->v)\n");
  if (m->tables.len) buf_puts(&b, "#define TABLES ((nrt_table **)in->user)\n");
  /* failures of a static or steady task have no time */
  buf_puts(&b, m->kind == TASK_TRANSIENT ? "#define WHEN(t) (t)\n" : "#define WHEN(t) ((void)(t), NAN)\n");
  buf_puts(&b, "\nstatic inline double sign_(double x) { return (x > 0) - (x < 0); }\n"
               "static inline double sq_(double x) { return x * x; }\n"
               "/* fmin/fmax inline, with their rule for NaN (the other argument) */\n"
               "static inline double min_(double a, double b) { return (a < b || b != b) ? a : b; }\n"
               "static inline double max_(double a, double b) { return (a > b || b != b) ? a : b; }\n"
               "static inline double cube_(double x) { return x * x * x; }\n"
               "static inline double powi_(double x, int n) {  /* x^n by squaring */\n"
               "  double r = 1, b = n < 0 ? 1 / x : x;\n"
               "  for (unsigned k = (unsigned)(n < 0 ? -n : n); k; k >>= 1, b *= b)\n"
               "    if (k & 1) r *= b;\n"
               "  return r;\n}\n\n");
  fputs(b.data, E->out);
  free(b.data);
  emit_prototypes(E);
  if (m->vars.len <= 5000) {   /* a run of names, "V[0] w[1] .. V[999] w[1000]": one line */
    fputs("\n/* variables:\n", E->out);
    StmtVec st = {0};
    for (int v = 0; v < m->vars.len; v++)
      if (var_rep(m, v) == v) {
        Buf n = {0};
        buf_printf(&n, "V[%d] ", v);
        c_comment_text(&n, m->vars.data[v].name);
        push_code(&st, NULL, &n);
      }
    for (int i = 0; i < st.len;) {   /* period p, k times: "first p; .. last p" */
      int best = 1, period = 1;
      for (int p = 1; p <= RUN_PERIOD; p++) {
        int k = run_count(st.data, i, st.len, p);
        if (k >= RUN_MIN && k * p > best * period) { best = k; period = p; }
      }
      Buf line = {0};
      for (int r = 0; r < (best > 1 ? 2 : 1); r++)
        for (int q = 0; q < period; q++) {
          stmt_code(&line, r ? (q ? "; " : " .. ") : q ? "; " : " *   ", &st.data[i + r * (best - 1) * period + q], NULL, NULL);
          line.data[--line.len] = 0;
        }
      buf_putc(&line, '\n');
      fputs(line.data, E->out);
      free(line.data);
      for (int j = i; j < i + best * period; j++) stmt_clear(&st.data[j]);
      i += best * period;
    }
    stmts_free(&st);
    fputs(" */\n", E->out);
  }
  fputs("\n/* A value that is not finite: name the relation that made it. */\n"
        "static const char *rel_where(int i);\n"
        "static void nan_operands(const nrt_inst *in, int v, char *buf, size_t size);\n"
        "static int not_finite(nrt_inst *in, double t, int v, const char *rel) {\n"
        "  char read[640];\n  nan_operands(in, v, read, sizeof read);\n"
        "  return nrt_fail(&in->err, NRT_ENAN, WHEN(t), \"%s gave a value that is not a number (%g)%s\", rel, in->v[v], read);\n}\n\n"
        "/* A solver failed: say which loop or relation, then why. */\n"
        "static int failed(nrt_inst *in, int s, double t, const char *what) {\n"
        "  char why[sizeof in->err.msg];\n"
        "  snprintf(why, sizeof why, \"%s\", in->err.msg);\n"
        "  return nrt_fail(&in->err, s, WHEN(t), \"%s: %s\", what, why);\n}\n\n", E->out);
}

/* ---- sample(e, T): the memory of a pre() slot written only at t0 + k*T ----
 * Slot npre + s counts the instants of sample s taken so far; instant k is
 * at t0 + k*T, computed as the tstops are (emit_model), so that the step
 * the integrator ends there compares equal.  The first instant is t0: the
 * start evaluates the model once, with the start values held. */
static int sample_of(Model *m, int var) {
  for (int i = 0; i < m->samples.len; i++)
    if (var_rep(m, m->samples.data[i].var) == var) return i;
  return -1;
}

static void sample_start(Emit *E, Buf *b) {
  Model *m = E->m;
  buf_puts(b, "  {  /* sample(): the instant t0, from the model with the start values */\n"
              "    double ydot_[NSTATES > 0 ? NSTATES : 1];\n    int s_ = rhs(in, t, y, ydot_);\n    if (s_) return s_;\n");
  for (int i = 0; i < E->p->npre; i++) {
    int s = sample_of(m, E->p->pre_vars[i]);
    if (s >= 0) buf_printf(b, "    in->pre[%d] = V[%d];\n    in->pre[%d] = 1;\n", i, E->p->pre_vars[i], E->p->npre + s);
  }
  buf_puts(b, "  }\n");
}

/* In step_done: a sampled slot takes its value only when t has reached its
 * next instant (all values were computed before any slot is written). */
static void sample_update(Emit *E, StmtVec *st, int slot, int var, int s) {
  Model *m = E->m;
  Buf c = {0}, T = {0};
  buf_c_number(&c, m->t0);
  buf_c_number(&T, m->samples.data[s].period);
  int k = E->p->npre + s;
  push_line(st, NULL, "if (t >= %s + in->pre[%d]*%s - 1e-9*%s) { in->pre[%d] = V[%d]; in->pre[%d] += 1; taken++; }",
            c.data, k, T.data, T.data, slot, var, k);
  free(c.data); free(T.data);
}

/* The relation of the step that computes v (a loop's first residual), or -1. */
static int der_relation(Plan *p, int v) {
  Model *m = p->m;
  for (int i = 0; i < p->steps.len; i++) {
    Step *s = p->steps.data[i];
    if (s->kind == ST_METHOD)
      for (int k = 0; k < m->rels.data[s->rel].meth->nouts; k++)
        if (var_rep(m, m->rels.data[s->rel].meth->outs[k]) == v) return s->rel;
    if (s->kind != ST_LOOP && s->kind != ST_METHOD && s->var == v) return s->rel;
    if (s->kind != ST_LOOP) continue;
    for (int k = 0; k < s->loop->nvars; k++)
      if (s->loop->vars[k] == v) return s->loop->nresid ? s->loop->resid[0] : s->loop->inner[0]->rel;
  }
  return -1;
}

static void emit_start(Emit *E) {
  Model *m = E->m;
  Buf b = {0};
  if (E->transient && consistent_checks_start(m)) buf_puts(&b, "static int consistent_(nrt_inst *in, double t, const double *y);\n");
  if (E->transient && m->samples.len)   /* the start samples the model once */
    buf_puts(&b, "static int rhs(nrt_inst *in, double t, const double *y, double *ydot);\n");
  if (E->transient && E->p->nstates && E->p->nstates <= STATE_NAMED) {
    buf_printf(&b, "/* the states, as messages name them, and where their start values are */\nstatic const char *const start_names[%d] = {", E->p->nstates);
    for (int i = 0; i < E->p->nstates; i++) { buf_puts(&b, i ? ",\n  " : "\n  "); buf_c_string(&b, m->vars.data[E->p->states[i]].name); }
    buf_printf(&b, "};\nstatic const char *const start_where[%d] = {", E->p->nstates);
    for (int i = 0; i < E->p->nstates; i++) {
      const FVar *fv = &m->vars.data[E->p->states[i]];
      buf_puts(&b, i ? ",\n  " : "\n  ");
      Pos at = fv->start && fv->start->pos.file ? fv->start->pos : fv->pos;
      buf_c_string(&b, at.file ? xprintf("%s:%d", pos_file(at)->path, at.line) : "no start value: 0");
    }
    buf_printf(&b, "};\n/* the relations that give the states' derivatives, by their messages (a runaway names them) */\n"
                   "static const int der_msg[%d] = {", E->p->nstates);
    for (int i = 0; i < E->p->nstates; i++) {
      int r = der_relation(E->p, var_rep(m, m->vars.data[E->p->states[i]].der));
      buf_printf(&b, "%s%d", i ? (i % 16 ? ", " : ",\n  ") : "\n  ",
                 message(E, xprintf("%s (%s)", where(m, r), r < 0 ? "a given signal" : m->rels.data[r].text)));
    }
    buf_puts(&b, "};\nstatic const char *der_where(int i) { return rel_where(der_msg[i]); }\n\n");
  }
  buf_puts(&b, "/* start values: initial states and first guesses of the iterations */\n"
               "static int start(nrt_inst *in, double *y) {\n  double t = ");
  buf_c_number(&b, m->t0);
  buf_puts(&b, ";\n  (void)t; (void)y;\n");
  if (m->tables.len) {
    buf_printf(&b, "  if (!in->user) {\n    nrt_table **tab = calloc(%d, sizeof *tab);\n    in->user = tab;\n", m->tables.len);
    for (int i = 0; i < m->tables.len; i++) {
      buf_printf(&b, "    tab[%d] = nrt_table_load(", i);
      buf_c_string(&b, m->tables.data[i]);
      buf_printf(&b, ", NULL, &in->err);\n    if (!tab[%d]) return in->err.status ? in->err.status : NRT_EIO;\n", i);
    }
    buf_puts(&b, "  }\n");
  }
  StmtVec st = {0};
  for (int v = 0; v < m->vars.len; v++) {
    if (var_rep(m, v) != v || !m->vars.data[v].start) continue;
    char *x = expr_text(E, m->vars.data[v].start);
    push_line(&st, NULL, "V[%d] = %s;", v, x);
    free(x);
    big_chunk(E, &st, &b, "  ");
  }
  emit_stmts(E, &b, "  ", st.data, st.len);   /* no run goes on into the copies below: the same code */
  st.len = 0;
  for (int i = 0; i < E->p->nstates; i++) {
    push_line(&st, NULL, "y[%d] = V[%d];", i, E->p->states[i]);
    big_chunk(E, &st, &b, "  ");
  }
  if (E->transient && E->p->nstates && E->p->nstates <= STATE_NAMED) {   /* a start value that is no number, in words */
    emit_stmts(E, &b, "  ", st.data, st.len);
    st.len = 0;
    buf_printf(&b, "  for (int i = 0; i < %d; i++)\n    if (!isfinite(y[i]))\n"
                   "      return nrt_fail(&in->err, NRT_ENAN, t, \"start value of %%s is not a number (%%s)\", start_names[i], start_where[i]);\n",
               E->p->nstates);
  }
  for (int i = 0; i < E->p->npre; i++) push_line(&st, NULL, "in->pre[%d] = V[%d];", i, E->p->pre_vars[i]);
  emit_stmts(E, &b, "  ", st.data, st.len);
  stmts_free(&st);
  if (E->transient && m->samples.len) sample_start(E, &b);
  buf_puts(&b, E->transient && consistent_checks_start(m) ? "  return consistent_(in, t, y);\n}\n\n" : "  return 0;\n}\n\n");
  fputs(b.data, E->out);
  free(b.data);
}

static void mark_vars(Model *m, const FExpr *e, bool *read) {
  if (!e) return;
  if (e->kind == FX_VAR || e->kind == FX_PRE) read[var_rep(m, e->id)] = true;
  mark_vars(m, e->a, read);
  mark_vars(m, e->b, read);
  mark_vars(m, fx_cond(e), read);
  for (int i = 0; i < e->nargs; i++) mark_vars(m, e->args[i], read);
}

/* steps() of a transient plan made of assignments only (no loop, numeric
 * solve or method, which read V) reads y and writes ydot directly. */
static bool direct_rhs(Emit *E) {
  Plan *p = E->p;
  Model *m = E->m;
  /* (an optimisation's sample() reads V after each step: not direct) */
  if (!E->transient || !p->nstates || strcmp(m->method, "twolevel") == 0 || m->optim || consistent_checks_start(m)) return false;
  for (int i = 0; i < p->steps.len; i++)
    if (p->steps.data[i]->kind != ST_ASSIGN || !p->steps.data[i]->expr) return false;
  E->y_of = xalloc(sizeof(int) * (size_t)(m->vars.len + 1));
  E->ydot_of = xalloc(sizeof(int) * (size_t)(m->vars.len + 1));
  for (int v = 0; v < m->vars.len; v++) E->y_of[v] = E->ydot_of[v] = -1;
  for (int i = 0; i < p->nstates; i++) {
    E->y_of[p->states[i]] = i;
    E->ydot_of[var_rep(m, m->vars.data[p->states[i]].der)] = i;
  }
  return true;
}

static void emit_transient_parts(Emit *E) {
  Model *m = E->m;
  Plan *p = E->p;
  FILE *out = E->out;
  fputs("/* the right-hand side: states in, derivatives out */\n"
        "static int rhs(nrt_inst *in, double t, const double *y, double *ydot) {\n  in->t = t;\n", out);
  StmtVec st = {0};
  Buf b = {0};
  const char *call = E->rhs_direct ? "steps(in, t, y, ydot)" : "steps(in, t)";
  if (E->rhs_direct) {
    /* steps() read y and wrote ydot; V gets what is read after it: the
     * outputs, the event functions, the pre() memory */
    buf_printf(&b, "  int s = %s;\n  if (s > 0) return s;\n", call);
    bool *read = xalloc((size_t)m->vars.len + 1);
    for (int i = 0; i < m->nfinds; i++) read[var_rep(m, m->finds[i])] = true;
    for (int i = 0; i < p->npre; i++) read[p->pre_vars[i]] = true;
    for (int i = 0; i < E->roots.len; i++) mark_vars(m, E->roots.data[i], read);
    for (int i = 0; i < p->nstates; i++) {
      int v = p->states[i], d = var_rep(m, m->vars.data[v].der);
      if (read[v]) push_line(&st, NULL, "V[%d] = y[%d];", v, i);
      if (read[d]) push_line(&st, NULL, "V[%d] = ydot[%d];", d, i);
    }
    emit_stmts(E, &b, "  ", st.data, st.len);
  } else {
    for (int i = 0; i < p->nstates; i++) push_line(&st, NULL, "V[%d] = y[%d];", p->states[i], i);
    emit_stmts(E, &b, "  ", st.data, st.len);
    buf_puts(&b, "  int s = steps(in, t);\n  if (s) return s;\n");
    st.len = 0;
    for (int i = 0; i < p->nstates; i++)
      push_line(&st, m->vars.data[var_rep(m, m->vars.data[p->states[i]].der)].name, "ydot[%d] = V[%d];", i,
                var_rep(m, m->vars.data[p->states[i]].der));
    emit_stmts(E, &b, "  ", st.data, st.len);
  }
  stmts_free(&st);
  fputs(b.data, out);
  free(b.data);
  /* a test of every derivative, apart from the steps (in a loop of its own
   * it costs as much as the ladder's arithmetic: RK4 tests the new state
   * once a step instead, in->unchecked) */
  fprintf(out, "  int bad = 0;\n  if (!in->unchecked)\n"
               "    for (int i = 0; i < %d; i++) bad |= !(fabs(ydot[i]) <= 1.79769313486231571e308);\n",
          p->nstates);
  fprintf(out, "  if (bad) {  /* find the relation that made it */\n"
               "    in->diagnose = 1;\n    s = %s;\n    in->diagnose = 0;\n"
               "    return s > 0 ? s : nrt_fail(&in->err, NRT_ENAN, t, \"a derivative is not a number\");\n  }\n"
               "", call);
  fputs("  return 0;\n}\n\n", out);
  if (p->npre) {
    StmtVec pre = {0};
    Buf pb = {0};
    bool sampled = false;
    for (int i = 0; i < p->npre; i++) {
      if (E->transient && sample_of(m, p->pre_vars[i]) >= 0) sampled = true;
      else push_line(&pre, NULL, "in->pre[%d] = V[%d];", i, p->pre_vars[i]);
    }
    if (sampled) push_line(&pre, NULL, "sample_take(in, t);");
    emit_stmts(E, &pb, "  ", pre.data, pre.len);
    stmts_free(&pre);
    if (sampled) {   /* before step_done: the driver takes a due instant before it writes the row */
      StmtVec ss = {0};
      Buf sb = {0};
      for (int i = 0; i < p->npre; i++) {
        int smp = sample_of(m, p->pre_vars[i]);
        if (smp >= 0) sample_update(E, &ss, i, p->pre_vars[i], smp);
      }
      emit_stmts(E, &sb, "  ", ss.data, ss.len);
      stmts_free(&ss);
      fprintf(out, "/* sample(): the instants due at t, from the values computed at t (held ones\n"
                   " * unchanged); the number taken */\n"
                   "static int sample_take(nrt_inst *in, double t) {\n  int taken = 0;\n%s  return taken;\n}\n\n", sb.data);
      free(sb.data);
    }
    fputs("/* after each accepted step: the memory read by pre() */\n"
          "static int step_done(nrt_inst *in, double t, const double *y) {\n"
          "  double ydot[NSTATES > 0 ? NSTATES : 1];\n  int s = rhs(in, t, y, ydot);\n  if (s) return s;\n", out);
    fputs(pb.data ? pb.data : "", out);
    free(pb.data);
    fputs("  return 0;\n}\n\n", out);
  }
  if (E->roots.len) {
    Buf b = {0};
    buf_puts(&b, "/* event functions: the model switches where one of these changes sign */\n"
                 "static int roots(nrt_inst *in, double t, const double *y, double *g) {\n"
                 "  double ydot[NSTATES > 0 ? NSTATES : 1];\n  int s = rhs(in, t, y, ydot);\n  if (s) return s;\n");
    /* the same comparison in several relations (x < 1 in two equations) is
     * one event function: each costs a root search when it changes sign */
    char *text[64];
    int n = 0;
    Buf names = {0};
    for (int i = 0; i < E->roots.len; i++) {
      FExpr *c = E->roots.data[i];
      Buf g = {0};
      expr(E, &g, c->a);
      buf_puts(&g, " - (");
      expr(E, &g, c->b);
      buf_putc(&g, ')');
      int j = 0;
      while (j < n && strcmp(text[j], g.data) != 0) j++;
      if (j < n) { free(g.data); continue; }
      text[n] = g.data;
      buf_printf(&b, "  g[%d] = %s;  /* %s */\n", n++, g.data, emit_comment_safe(pos_str(c->pos)));
      Buf name = {0};   /* for messages: "file:line: a < b" in the model's terms */
      buf_printf(&name, "%s: ", pos_str(c->pos));
      fx_print(E->m, &name, c);
      buf_puts(&names, n > 1 ? ",\n  " : "  ");
      buf_c_string(&names, name.data);
      free(name.data);
    }
    for (int j = 0; j < n; j++) free(text[j]);
    E->nroots = n;
    buf_puts(&b, "  return 0;\n}\n\n");
    buf_puts(&b, "/* the event functions as the messages name them */\nstatic const char *const root_names[] = {\n");
    buf_puts(&b, names.data);
    buf_puts(&b, "\n};\n\n");
    free(names.data);
    fputs(b.data, out);
    free(b.data);
  }
}


/* CVODE's linear solver follows the Jacobian's structure: a narrow band is
 * factorised as a band; a structure that a band would fill poorly (a ring,
 * a mesh, a network) goes to KLU, as compressed columns written here; small
 * systems stay dense.  Returns the model's fields that say which. */
enum { SPARSE_MIN_STATES = 64, BAND_NARROW = 16 };

static char *emit_structure(Emit *E, FILE *out) {
  Plan *p = E->p;
  int ml, mu, n = p->nstates;
  bool band = plan_band(p, &ml, &mu);
  char *fields = band ? xprintf("  .band = 1, .band_ml = %d, .band_mu = %d,\n", ml, mu) : "";
  if (n < SPARSE_MIN_STATES || (band && ml + mu + 1 <= BAND_NARROW)) return fields;
  int *colptr, *rowind, nnz;
  if (!plan_jac_pattern(p, &colptr, &rowind, &nnz)) return fields;
  if (!band || (long)nnz * 4 <= (long)n * (ml + mu + 1)) {   /* else the band is mostly full */
    Buf b = {0};
    buf_printf(&b, "/* the structure of d(ydot)/dy: %d states, %d entries (CVODE: sparse, KLU) */\n", n, nnz);
    int_table(E, &b, "jac_colptr", colptr, n + 1);
    int_table(E, &b, "jac_rowind", rowind, nnz);
    buf_printf(&b, "static const nrt_sparsity jac_S = {%d, %d, jac_colptr, jac_rowind};\n\n", n, nnz);
    fputs(b.data, out);
    free(b.data);
    fields = xprintf("%s  .jac = &jac_S,\n", fields);
  }
  xfree(colptr);
  xfree(rowind);
  return fields;
}

static void emit_model(Emit *E) {
  Model *m = E->m;
  Plan *p = E->p;
  FILE *out = E->out;
  Buf b = {0};
  buf_printf(&b, "static const char *const out_names[%d] = {", m->nfinds);
  for (int i = 0; i < m->nfinds; i++) { if (i) buf_puts(&b, ", "); buf_c_string(&b, m->find_names[i]); }
  buf_puts(&b, "};\n");
  if (m->nplots) {
    buf_printf(&b, "static const int plot_out[%d] = {", m->nplots);
    for (int i = 0; i < m->nplots; i++) buf_printf(&b, "%s%d", i ? ", " : "", m->plots[i]);
    buf_puts(&b, "};\n");
  }
  DoubleVec stops = {0};
  if (E->transient) plan_stops(m, p->steps.data, p->steps.len, &stops);
  if (stops.len) {
    buf_printf(&b, "static const double tstops[%d] = {", stops.len);
    for (int i = 0; i < stops.len; i++) { if (i) buf_puts(&b, ", "); buf_c_number(&b, stops.data[i]); }
    buf_puts(&b, "};\n");
  }
  buf_puts(&b, "\nstatic void output(nrt_inst *in, double *row) {\n");
  for (int i = 0; i < m->nfinds; i++) units_emit_output(m, i, var_rep(m, m->finds[i]), &b);
  buf_puts(&b, "}\n\n");
  if (!E->transient) buf_puts(&b, "static int solve(nrt_inst *in) {\n  in->diagnose = 1;  /* one pass: check every value */\n  return steps(in, in->t);\n}\n\n");
  if (m->optim_c) buf_puts(&b, m->optim_c);
  if (m->analysis) linear_emit(p, &b);
  if (m->study) study_emit(m, &b);
  if (E->startup.len) {
    buf_puts(&b, "/* the big tables, filled when the simulator starts */\nstatic void tables_init_(void) {\n");
    buf_puts(&b, E->startup.data);
    buf_puts(&b, "}\n\n");
  }
  Buf unit_fields = {0};
  units_emit_tables(m, &b, &unit_fields);
  static const char *const kinds[] = {"NRT_STATIC", "NRT_STEADY", "NRT_TRANSIENT"};
  buf_puts(&b, "static const nrt_model model = {\n  .task = ");
  buf_c_string(&b, m->task->name);
  buf_puts(&b, ",\n  .where = ");
  buf_c_string(&b, pos_str(m->task->pos));
  buf_printf(&b, ",\n  .kind = %s,\n  .nparams = %d, .ncache = %d, .nvars = %d, .nstates = %d, .npre = %d,\n",
             kinds[m->kind], m->params.len, E->ncache, m->vars.len, p->nstates,
             p->npre + (E->transient ? m->samples.len : 0));
  if (m->tables.len) buf_printf(&b, "  .ntables = %d,\n", m->tables.len);   /* the driver frees them */
  buf_printf(&b, "  .param_names = param_names, .param_defaults = param_defaults,\n"
                 "  .nout = %d, .out_names = out_names,\n  .sweep_param = %d, .sweep_a = ", m->nfinds, m->sweep_param);
  buf_c_number(&b, m->sweep_a);
  buf_puts(&b, ", .sweep_b = ");
  buf_c_number(&b, m->sweep_b);
  buf_printf(&b, ", .sweep_n = %d,\n  .method = NRT_%s,\n  .t0 = ", m->sweep_n,
             strcmp(m->method, "rk4") == 0 ? "RK4" : strcmp(m->method, "dopri5") == 0 ? "DOPRI5" :
             strcmp(m->method, "cvode") == 0 ? "CVODE" : "TWOLEVEL");
  buf_c_number(&b, m->t0); buf_puts(&b, ", .t1 = ");
  buf_c_number(&b, m->t1); buf_puts(&b, ", .dt = ");
  buf_c_number(&b, m->dt); buf_puts(&b, ", .rtol = ");
  buf_c_number(&b, m->rtol); buf_puts(&b, ", .atol = ");
  buf_c_number(&b, m->atol);
  buf_puts(&b, ",\n");
  if (stops.len) buf_printf(&b, "  .tstops = tstops, .ntstops = %d,\n", stops.len);
  buf_printf(&b, "  .nroots = %d,%s\n", E->nroots, E->nroots ? " .root_names = root_names," : "");
  buf_puts(&b, E->structure);
  buf_puts(&b, "  .output_path = ");
  if (m->output) buf_c_string(&b, m->output); else buf_puts(&b, "NULL");
  buf_printf(&b, ",\n  .nplot = %d, .plot_out = %s,\n", m->nplots, m->nplots ? "plot_out" : "NULL");
  if (unit_fields.len) buf_puts(&b, unit_fields.data);
  free(unit_fields.data);
  if (E->nsub)
    buf_printf(&b, "  .nsubsys = %d, .subsys_names = subsys_names, .state_subsys = state_subsys,\n"
                   "  .ncoup = %d, .coup_vars = coup_vars, .coup_state = coup_state, .coup_subsys = coup_subsys,\n"
                   "  .coup_names = coup_names, .sub_rhs = sub_rhs,\n", E->nsub, E->coup.len);
  if (m->optim) buf_puts(&b, "  .optim = &optim,\n");
  if (m->analysis) buf_puts(&b, "  .linear = &linear,\n");
  if (m->study) buf_puts(&b, "  .study = &study,\n");
  if (E->transient && strcmp(m->start, "values") != 0)
    buf_printf(&b, "  .start_kind = %s,\n", strcmp(m->start, "static") == 0 ? "NRT_START_STATIC" : "NRT_START_STEADY");
  if (E->transient && p->nstates && p->nstates <= STATE_NAMED)
    buf_puts(&b, "  .state_names = start_names, .der_where = der_where,\n");
  buf_printf(&b, "  .derive = derive, .start = start,\n  .solve = %s, .rhs = %s,\n  .step_done = %s, .roots = %s,\n"
                 "  .output = output,%s\n};\n\nint main(int argc, char **argv) {%s return nrt_main(&model, argc, argv); }\n",
             E->transient ? "NULL" : "solve", E->transient ? "rhs" : "NULL",
             p->npre ? "step_done" : "NULL", E->roots.len ? "roots" : "NULL",
             E->transient && m->samples.len ? " .sample_take = sample_take," : "",
             E->startup.len ? " tables_init_();" : "");
  fputs(b.data, out);
  free(b.data);
}

/* ---- the two-level partition ---------------------------------------------------------------
 * A subsystem is a top-level component of the task's class (relations of
 * the class itself form one more, "(root)").  Each step belongs to the
 * subsystem that declared its relation; givens belong to all.  A coupling
 * variable is one a subsystem reads but another computes (or integrates). */
static const char *top_segment(const char *owner) {
  size_t n = strcspn(owner, ".[");
  return n ? xstrndup(owner, n) : "(root)";
}

static int step_rel(Step *s) {
  if (s->kind == ST_LOOP) return s->loop->nresid ? s->loop->resid[0] : s->loop->inner[0]->rel;
  return s->rel;
}

static int sub_index(Emit *E, const char *name, StrVec *names) {
  for (int i = 0; i < names->len; i++)
    if (strcmp(names->data[i], name) == 0) return i;
  vec_push(names, name);
  E->nsub = names->len;
  return names->len - 1;
}

/* The variables step s computes. */
static int step_outputs(Model *m, Step *s, int *out, int max) {
  int n = 0;
  if (s->kind == ST_ASSIGN || s->kind == ST_SOLVE1) out[n++] = s->var;
  else if (s->kind == ST_LOOP) for (int i = 0; i < s->loop->nvars && n < max; i++) out[n++] = s->loop->vars[i];
  else {
    FRel *r = &m->rels.data[s->rel];
    for (int i = 0; i < r->meth->nouts && n < max; i++) out[n++] = var_rep(m, r->meth->outs[i]);
  }
  return n;
}

static void mark_reads(Graph *g, int rel, int s, const int *var_sub, bool *is_coup, Emit *E) {
  RelVars *rv = &g->rv[rel];
  for (int k = 0; k < rv->n; k++) {
    int v = rv->occ[k].var, p = var_sub[v];
    if (p < 0 || p == s || is_coup[v]) continue;
    is_coup[v] = true;
    vec_push(&E->coup, v);
    vec_push(&E->coup_sub, p);
  }
}

static void partition(Emit *E) {
  Model *m = E->m;
  Plan *p = E->p;
  StrVec names = {0};
  int nv = m->vars.len;
  int *var_sub = xalloc(sizeof(int) * (size_t)(nv + 1));
  int *step_sub = xalloc(sizeof(int) * (size_t)(p->steps.len + 1));
  int *outs = xalloc(sizeof(int) * (size_t)(nv + 1));
  for (int v = 0; v < nv; v++) var_sub[v] = -1;
  for (int i = 0; i < p->steps.len; i++) {
    Step *s = p->steps.data[i];
    int r = step_rel(s);
    step_sub[i] = r < 0 ? -1 : sub_index(E, top_segment(m->rels.data[r].owner), &names);
    int n = step_outputs(m, s, outs, nv);
    for (int k = 0; k < n; k++) var_sub[outs[k]] = step_sub[i];
  }
  E->state_sub = xalloc(sizeof(int) * (size_t)(p->nstates + 1));
  for (int i = 0; i < p->nstates; i++) {
    int x = p->states[i], d = var_rep(m, m->vars.data[x].der);
    int sub = var_sub[d] >= 0 ? var_sub[d] : sub_index(E, top_segment(m->vars.data[x].name), &names);
    E->state_sub[i] = sub;
    var_sub[x] = sub;
  }
  Graph *g = graph_build(m, false);
  bool *is_coup = xalloc((size_t)nv + 1);
  for (int i = 0; i < p->steps.len; i++) {
    Step *s = p->steps.data[i];
    if (step_sub[i] < 0) continue;
    if (s->kind == ST_LOOP) {
      for (int k = 0; k < s->loop->ninner; k++) mark_reads(g, s->loop->inner[k]->rel, step_sub[i], var_sub, is_coup, E);
      for (int k = 0; k < s->loop->nresid; k++) mark_reads(g, s->loop->resid[k], step_sub[i], var_sub, is_coup, E);
    } else {
      mark_reads(g, s->rel, step_sub[i], var_sub, is_coup, E);
    }
  }
  graph_free(g);
  E->sub_names = names.data;
  /* each subsystem's steps, givens included, in plan order */
  E->sub_bodies = xalloc(sizeof(Buf) * (size_t)(E->nsub + 1));
  Step **list = xalloc(sizeof(Step *) * (size_t)(p->steps.len + 1));
  E->no_roots = true;
  for (int sub = 0; sub < E->nsub; sub++) {
    int n = 0;
    for (int i = 0; i < p->steps.len; i++)
      if (step_sub[i] < 0 || step_sub[i] == sub) list[n++] = p->steps.data[i];
    emit_steps(E, &E->sub_bodies[sub], list, n, "  ");
  }
  E->no_roots = false;
}

static void emit_int_table(Buf *b, const char *name, const int *v, int n) {
  buf_printf(b, "static const int %s[%d] = {", name, n ? n : 1);
  for (int i = 0; i < n; i++) buf_printf(b, "%s%d", i ? ", " : "", v[i]);
  buf_puts(b, n ? "};\n" : "0};\n");
}

static void emit_twolevel_parts(Emit *E) {
  Model *m = E->m;
  Plan *p = E->p;
  Buf b = {0};
  for (int sub = 0; sub < E->nsub; sub++) {
    buf_printf(&b, "/* subsystem %d: %s */\nstatic int steps_%d(nrt_inst *in, double t) {\n  in->t = t;\n%s  return 0;\n}\n\n",
               sub, E->sub_names[sub], sub, E->sub_bodies[sub].data ? E->sub_bodies[sub].data : "");
    free(E->sub_bodies[sub].data);
  }
  buf_puts(&b, "/* the derivatives of one subsystem's states; the others' variables it reads\n"
               " * (the coupling variables) are where the two-level method put them */\n"
               "static int sub_rhs(nrt_inst *in, int sub, double t, const double *y, double *ydot) {\n"
               "  int s;\n  switch (sub) {\n");
  for (int sub = 0; sub < E->nsub; sub++) {
    buf_printf(&b, "  case %d:\n", sub);
    StmtVec st = {0};   /* the copies as runs (loops, memcpy) */
    for (int i = 0; i < p->nstates; i++)
      if (E->state_sub[i] == sub) push_line(&st, NULL, "V[%d] = y[%d];", p->states[i], i);
    emit_stmts(E, &b, "    ", st.data, st.len);
    buf_printf(&b, "    if ((s = steps_%d(in, t))) return s;\n", sub);
    st.len = 0;
    for (int i = 0; i < p->nstates; i++)
      if (E->state_sub[i] == sub) push_line(&st, NULL, "ydot[%d] = V[%d];", i, var_rep(m, m->vars.data[p->states[i]].der));
    emit_stmts(E, &b, "    ", st.data, st.len);
    stmts_free(&st);
    buf_puts(&b, "    return 0;\n");
  }
  buf_puts(&b, "  }\n  return NRT_EARG;\n}\n\n");
  buf_printf(&b, "static const char *const subsys_names[%d] = {", E->nsub);
  for (int i = 0; i < E->nsub; i++) { if (i) buf_puts(&b, ", "); buf_c_string(&b, E->sub_names[i]); }
  buf_puts(&b, "};\n");
  emit_int_table(&b, "state_subsys", E->state_sub, p->nstates);
  emit_int_table(&b, "coup_vars", E->coup.data, E->coup.len);
  emit_int_table(&b, "coup_subsys", E->coup_sub.data, E->coup.len);
  int *coup_state = xalloc(sizeof(int) * (size_t)(E->coup.len + 1));
  for (int j = 0; j < E->coup.len; j++) {
    coup_state[j] = -1;
    for (int i = 0; i < p->nstates; i++)
      if (p->states[i] == E->coup.data[j]) coup_state[j] = i;
  }
  emit_int_table(&b, "coup_state", coup_state, E->coup.len);
  buf_printf(&b, "static const char *const coup_names[%d] = {", E->coup.len ? E->coup.len : 1);
  for (int j = 0; j < E->coup.len; j++) { if (j) buf_puts(&b, ", "); buf_c_string(&b, m->vars.data[E->coup.data[j]].name); }
  buf_puts(&b, E->coup.len ? "};\n\n" : "\"\"};\n\n");
  fputs(b.data, E->out);
  free(b.data);
}

/* Per relation, how many relations share its source text (the copies of a
 * `for`'s or a component array's relation), up to 255. */
static int cmp_ptr(const void *a, const void *b) {
  uintptr_t x = (uintptr_t)*(const char *const *)a, y = (uintptr_t)*(const char *const *)b;
  return (x > y) - (x < y);
}
static unsigned char *rel_copies(Model *m) {
  int n = m->rels.len;
  const char **text = malloc(sizeof *text * (size_t)(n + 1));
  unsigned char *copies = malloc((size_t)n + 1);
  if (!text || !copies) error_plain("out of memory");
  for (int i = 0; i < n; i++) text[i] = m->rels.data[i].text;
  qsort(text, (size_t)n, sizeof *text, cmp_ptr);
  for (int i = 0; i < n; i++) {
    const char *t = m->rels.data[i].text, **lo = text, **hi = text + n;   /* its run in the sorted texts */
    while (lo < hi) { const char **mid = lo + (hi - lo) / 2; if ((uintptr_t)*mid < (uintptr_t)t) lo = mid + 1; else hi = mid; }
    int c = 0;
    while (lo + c < text + n && lo[c] == t && c < 255) c++;
    copies[i] = (unsigned char)c;
  }
  free(text);
  return copies;
}

/* Two-level code doubles the steps: only when asked for, or small. */
static bool wants_twolevel(Emit *E) {
  return E->transient && (strcmp(E->m->method, "twolevel") == 0 || E->p->steps.len <= 2000);
}

void emit_c(Plan *p, FILE *out) {
  Emit E = {0};
  E.p = p; E.m = p->m; E.out = out;
  runs_reset();
  for (int k = 0; k < RECENT; k++) recent[k].msg = -1;
  recent_next = 0;
  E.transient = p->m->kind == TASK_TRANSIENT;
  Model *m = p->m;
  E.copies = rel_copies(m);
  E.pre_index = xalloc(sizeof(int) * (size_t)(m->vars.len + 1));
  for (int v = 0; v < m->vars.len; v++) E.pre_index[v] = -1;
  for (int i = 0; i < p->npre; i++) E.pre_index[p->pre_vars[i]] = i;
  emit_header(&E);
  fprintf(out, "#define NSTATES %d\n\n", p->nstates);
  /* before the rest, while little memory is held: a sparse structure's
   * gathering is a transient of its own */
  E.structure = emit_structure(&E, out);
  /* everything that emits expressions goes to memory first: derive(), which
   * computes the cached parameter values they found, comes before it */
  /* in a temporary file, not in memory: a big model's C is tens of MB */
  char *mid = NULL;
  size_t midlen = 0;
  FILE *tmp = tmpfile();
  E.out = tmp ? tmp : open_memstream(&mid, &midlen);
  if (!E.out) error_plain("out of memory");
  emit_start(&E);
  Buf body = {0};
  E.rhs_direct = E.direct = direct_rhs(&E);
  emit_steps(&E, &body, p->steps.data, p->steps.len, "  ");
  E.direct = false;
  bool twolevel = wants_twolevel(&E);
  if (twolevel) partition(&E);
  fputs(E.funcs.data ? E.funcs.data : "", E.out);
  /* no step writes a parameter: P through a restrict pointer lets the
   * compiler keep parameters in registers across stores to V (and vectorise) */
  /* direct: -1 when a derivative is not finite (rhs then diagnoses) */
  if (E.rhs_direct) fputs("static void nan_states(nrt_inst *in, const double *y);\n", E.out);
  fprintf(E.out, "/* the plan: %d steps */\nstatic int steps(nrt_inst *in, double t%s) {\n"
                 "  const double *restrict const P_ = in->p;\n#undef P\n#define P P_\n  in->t = t;\n%s",
          p->steps.len, E.rhs_direct ? ", const double *y, double *ydot" : "",
          E.rhs_direct ? "  if (in->diagnose) nan_states(in, y);   /* a message names the states' values */\n" : "");
  if (body.data) fwrite(body.data, 1, body.len, E.out);
  fputs("  return 0;\n}\n#undef P\n#define P (in->p)\n\n", E.out);
  free(body.data);
  free(E.funcs.data);
  if (E.transient) emit_transient_parts(&E);
  if (E.transient && consistent_checks_start(m)) consistent_emit(m, E.out);
  if (twolevel) emit_twolevel_parts(&E);
  E.nsub = twolevel ? E.nsub : 0;
  if (tmp) {
    fflush(tmp);
    rewind(tmp);
  } else {
    fclose(E.out);
  }
  E.out = out;
  emit_params(&E);
  if (tmp) {
    char chunk[1 << 16];
    size_t n;
    while ((n = fread(chunk, 1, sizeof chunk, tmp)) > 0) fwrite(chunk, 1, n, out);
    if (ferror(tmp)) error_plain("cannot read back the generated C from a temporary file");
    fclose(tmp);
  } else {
    fwrite(mid, 1, midlen, out);
    free(mid);
  }
  emit_messages(&E);
  emit_operands(p, out, E.rhs_direct);
  emit_model(&E);
  free(E.startup.data);
  free(E.copies);
}
