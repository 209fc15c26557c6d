/*
 * lindiff.c — exact derivatives of a linear or frequency task's right-hand
 * side, as C (the runtime's nrt_tangent, runtime/linear.c).
 *
 * Forward mode over the plan's straight-line steps: beside every variable v
 * (V[v]) the generated code keeps its derivative along one direction
 * (V[nv + v]), and beside every input k its seed (V[2 nv + k]).  Seeded
 * with a unit vector in the states or the inputs, one pass gives one column
 * of [A B; C D] exactly, at the cost of about one right-hand side:
 *
 *   v := f(args)          dv = sum df/darg * darg   (fx_tangent, symbolic)
 *   solve F(v, args) = 0  dv = -(dF/dargs * dargs) / (dF/dv)
 *   a loop r(z, x) = 0    dz = -J_z^-1 (dr/dx * dx)  (the implicit-function
 *                         theorem), J_z formed by forward mode too, with the
 *                         outside held still, and LU-factored once at the
 *                         operating point for every column
 *
 * What cannot be differentiated here gives NaN (not a number): a C method
 * whose inputs move, a signal whose arguments move, pre(), a loop with a
 * method in it or more than LOOP_MAX tears.  The runtime takes such a column
 * by differences instead, and lin_note says which relations caused it.
 *
 * The derivative expressions are written by emit.c's emit_fx_c over V, with
 * V standing for the derivative's array; their variables nv.. are given a
 * representative of their own (m->rep), since emit_fx_c asks for it.
 */
#include "model.h"
#include "runs.h"
#include "units.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { LOOP_MAX = 200,      /* tears of a loop differentiated exactly (dense LU of J_z) */
       ORDER_MAX = 4,       /* the highest derivative of a given input followed */
       CHUNK = 4000 };      /* steps per generated function (regular runs become loops first) */

typedef struct Lin {
  Plan *p;
  Model *m;
  int nv;               /* variables: V[nv + v] is d v, V[2 nv + k] is input k's seed */
  int *input_of;        /* per parameter: the input it is, or -1 */
  int nparams;          /* ... of so many (the sine's derivative parameters come after) */
  bool *in_block;       /* writing a loop's own Jacobian: the block's variables */
  bool own;             /* ... and what lies outside the block stands still */
  int skip;             /* a SOLVE1's unknown: d of it is left out (-1: none) */
  int unit;             /* a SOLVE1's partial: d of this variable is 1, all else 0 (-1: off) */
  int *order;           /* per variable: the r-th time derivative of an input (its signal's), or -1 */
  int *order_of;        /* ... of which input */
  int nord;             /* 1 + the highest order that a step computes */
  Buf orders;           /* those variables, in words */
  Buf funcs;            /* the loops' functions */
  StmtVec pend;         /* the main functions' statements, for runs.c (regular runs as C loops) */
  bool to_pend;         /* writing those (not a loop's function) */
  int rel;              /* the step being written (its comment) */
  Buf note;             /* what falls back to differences, in words */
  int nfall, nloops, nlu, npiv;
} Lin;

static FExpr *dvar(void *ctx, int v, Pos pos) {
  Lin *L = ctx;
  if (L->unit >= 0) return fx_num(v == L->unit ? 1 : 0, pos);
  if (v == L->skip || (L->own && !L->in_block[v])) return fx_num(0, pos);
  return fx_var(L->nv + v, pos);
}

/* An input's seed; a parameter computed from an input follows it (its value
 * differentiated).  (A derived parameter set with -p no longer follows its
 * input: the differences would say the same, derive() keeps what -p set.) */
static FExpr *dparam(void *ctx, int id, Pos pos) {
  Lin *L = ctx;
  if (L->unit >= 0 || L->own || id >= L->nparams) return fx_num(0, pos);
  if (L->input_of[id] >= 0) return fx_var(2 * L->nv + L->input_of[id], pos);
  FParam *fp = &L->m->params.data[id];
  if (fp->is_num || !fp->value) return fx_num(0, pos);
  FExpr *d = fx_tangent(L->m, fp->value, dvar, dparam, L);
  return d ? d : fx_num(NAN, pos);
}

static FExpr *tangent(Lin *L, const FExpr *e) { return fx_tangent(L->m, e, dvar, dparam, L); }

static const char *where(Model *m, int rel) {
  return rel < 0 ? "task input" : pos_str(m->rels.data[rel].pos);
}

/* each relation once (a `for` gives many instances of one) */
static void fall_back(Lin *L, int rel, const char *why) {
  char *entry = xprintf("%s (%s)", why, where(L->m, rel));
  if (!L->note.data || !strstr(L->note.data, entry))
    if (L->nfall++ < 6) buf_printf(&L->note, "%s%s", L->nfall > 1 ? "; " : "", entry);
  xfree(entry);
}

/* One statement "code" with a trailing note: into the pending run when
 * writing the main functions, else straight into b. */
static void line(Lin *L, Buf *b, const char *code, const char *note) {
  if (L->to_pend) {
    Stmt st = stmt_of(code, NULL, note);
    if (!(st.comment = strdup(where(L->m, L->rel)))) error_plain("out of memory");   /* stmt_clear frees it */
    stmt_push(&L->pend, st);
    return;
  }
  buf_puts(b, "  ");
  for (const char *c = code; *c && *c != '\n'; c++) buf_putc(b, *c);
  buf_puts(b, "  /* ");
  c_comment_text(b, note);
  buf_puts(b, " */\n");
}

/* V[nv + v] = e;  NaN where e is NULL */
static void put(Lin *L, Buf *b, int v, const FExpr *e) {
  Buf code = {0};
  buf_printf(&code, "V[%d] = ", L->nv + v);
  if (e) emit_fx_c(L->m, &code, e); else buf_puts(&code, "NAN");
  buf_puts(&code, ";\n");
  line(L, b, code.data, xprintf("d %s", L->m->vars.data[v].name));
  free(code.data);
}

/* The pending statements into b, regular runs as loops (as emit.c's steps). */
static void flush(Lin *L, Buf *b) {
  Stmt *st = L->pend.data;
  int n = L->pend.len;
  for (int i = 0; i < n;) {
    int best = 0, period = 1;
    for (int p = 1; p <= RUN_PERIOD; p++) {
      int k = run_count(st, i, n, p);
      if (k >= RUN_MIN && k * p > best * period) { best = k; period = p; }
    }
    if (!best) {
      buf_printf(b, "  /* %s */\n", emit_comment_safe(st[i].comment));
      stmt_code(b, "  ", &st[i], NULL, st[i].note);
      i++;
      continue;
    }
    buf_printf(b, "  /* %d times: */\n  for (int k = 0; k < %d; k++) {\n", best, best);
    for (int q = 0; q < period; q++) {
      Stmt *a = &st[i + q], *z = &st[i + (best - 1) * period + q];
      RunForm form = run_form(st, i, period, q, best);
      buf_printf(b, "    /* %s */\n", emit_comment_safe(a->comment));
      stmt_code(b, "    ", a, &form, xprintf("%s .. %s", a->note, z->note));
      run_form_free(&form);
    }
    buf_puts(b, "  }\n");
    i += best * period;
  }
  for (int i = 0; i < n; i++) stmt_clear(&st[i]);
  L->pend.len = 0;
}

static FExpr *residual(Model *m, int rel) {
  FRel *r = &m->rels.data[rel];
  return fx_bin(OP_SUB, r->lhs, r->rhs, r->pos);
}

/* A method's outputs move when an input does: NaN then, 0 when none does. */
static void method_tangent(Lin *L, Buf *b, Step *s) {
  Model *m = L->m;
  FMethod *f = m->rels.data[s->rel].meth;
  Buf moves = {0};
  bool unknown = false;
  for (int i = 0; i < f->nins; i++) {
    FExpr *d = tangent(L, f->ins[i]);
    if (!d) { unknown = true; break; }
    if (d->kind == FX_NUM && d->num == 0) continue;
    buf_puts(&moves, moves.len ? " || " : "");
    buf_puts(&moves, "(");
    emit_fx_c(m, &moves, d);
    buf_puts(&moves, ") != 0");
  }
  if (unknown || moves.len) fall_back(L, s->rel, xprintf("the C method %s", f->fn));
  for (int k = 0; k < f->nouts; k++) {
    int v = var_rep(m, f->outs[k]);
    const char *value = unknown ? "NAN" : moves.len ? xprintf("(%s) ? NAN : 0.0", moves.data) : "0.0";
    line(L, b, xprintf("V[%d] = %s;\n", L->nv + v, value), xprintf("d %s: the C method %s", m->vars.data[v].name, f->fn));
  }
  free(moves.data);
}

static void step_tangent(Lin *L, Buf *b, Step *s);

/* The implicit function through loop s: two functions per loop (the block's
 * own Jacobian, and the whole derivative), and the solve in b. */
static void loop_tangent(Lin *L, Buf *b, Step *s) {
  Model *m = L->m;
  Loop *lp = s->loop;
  int nt = lp->ntears, rel0 = lp->nresid ? lp->resid[0] : -1;
  bool ok = nt > 0 && nt <= LOOP_MAX && lp->nresid == nt;
  for (int i = 0; i < lp->ninner && ok; i++) ok = lp->inner[i]->kind == ST_ASSIGN;
  for (int i = 0; i < lp->nresid && ok; i++) ok = lp->resid_var[i] < 0;
  if (!ok) {
    fall_back(L, rel0, xprintf("loop %d: %s", lp->id, nt > LOOP_MAX ? "too many tears" : "a C method in it"));
    for (int i = 0; i < lp->nvars; i++) put(L, b, lp->vars[i], NULL);
    return;
  }
  int k = ++L->nloops;
  for (int i = 0; i < lp->nvars; i++) L->in_block[lp->vars[i]] = true;
  for (int own = 1; own >= 0; own--) {
    L->own = own;
    Buf *f = &L->funcs;
    buf_printf(f, "/* loop %d (%s), %s: dr for the tears' derivatives dz */\n"
                  "static void tloop%d%s(nrt_inst *in, double *T_, const double *dz, double *dr) {\n"
                  "  double t = in->t;\n  (void)t;\n",
               lp->id, emit_comment_safe(where(m, rel0)), own ? "its own Jacobian (the outside stands still)" : "the whole derivative",
               k, own ? "_own" : "");
    for (int i = 0; i < nt; i++) buf_printf(f, "  V[%d] = dz[%d];  /* d %s */\n", L->nv + lp->tears[i], i,
                                            emit_comment_safe(m->vars.data[lp->tears[i]].name));
    for (int i = 0; i < lp->ninner; i++) step_tangent(L, f, lp->inner[i]);
    for (int i = 0; i < nt; i++) {
      FExpr *d = tangent(L, residual(m, lp->resid[i]));
      buf_printf(f, "  dr[%d] = ", i);
      if (d) emit_fx_c(m, f, d); else buf_puts(f, "NAN");
      buf_printf(f, ";  /* %s */\n", emit_comment_safe(where(m, lp->resid[i])));
    }
    buf_puts(f, "}\n\n");
  }
  L->own = false;
  for (int i = 0; i < lp->nvars; i++) L->in_block[lp->vars[i]] = false;
  const char *w0 = emit_comment_safe(where(m, rel0));
  Buf msg = {0};
  buf_c_string(&msg, xprintf("loop %d (%s): its Jacobian is singular at the operating point", lp->id, where(m, rel0)));
  buf_printf(b, "  { /* loop %d (%s): dz = -J^-1 dr, J the tears' Jacobian at the operating point */\n"
                "    double dz[%d], dr[%d], *J = w->lu + %d;\n    int *piv = w->piv + %d;\n"
                "    if (!w->ready) {\n      for (int j = 0; j < %d; j++) {\n"
                "        memset(dz, 0, sizeof dz);\n        dz[j] = 1;\n        tloop%d_own(in, T_, dz, dr);\n"
                "        for (int i = 0; i < %d; i++) J[i * %d + j] = dr[i];\n      }\n"
                "      if (nrt_lu_factor(%d, J, piv)) return nrt_fail(&in->err, NRT_ESINGULAR, in->t, %s);\n    }\n"
                "    memset(dz, 0, sizeof dz);\n    tloop%d(in, T_, dz, dr);\n"
                "    for (int i = 0; i < %d; i++) dz[i] = -dr[i];\n    nrt_lu_solve(%d, J, piv, dz);\n"
                "    tloop%d(in, T_, dz, dr);  /* the block's derivatives at dz */\n  }\n",
             lp->id, w0, nt, nt, L->nlu, L->npiv, nt, k, nt, nt, nt, msg.data, k, nt, nt, k);
  free(msg.data);
  L->nlu += nt * nt;
  L->npiv += nt;
}

static void step_tangent(Lin *L, Buf *b, Step *s) {
  Model *m = L->m;
  L->rel = s->rel;
  if (!L->to_pend) buf_printf(b, "  /* %s */\n", emit_comment_safe(where(m, s->rel)));
  switch (s->kind) {
  case ST_ASSIGN: {
    int r = L->order[s->var];
    if (s->rel < 0 && r >= 1) {   /* d^r u/dt^r: (jw)^r du in the frequency domain, its own seed */
      put(L, b, s->var, fx_var(2 * L->nv + r * m->ninputs + L->order_of[s->var], m->vars.data[s->var].pos));
      return;
    }
    FExpr *d = tangent(L, s->expr);
    if (!d) fall_back(L, s->rel, xprintf("%s not differentiable", m->vars.data[s->var].name));
    put(L, b, s->var, d);
    return;
  }
  case ST_SOLVE1: {   /* F(v, args) = 0: dv = -(dF/dargs dargs)/(dF/dv) */
    FExpr *F = residual(m, s->rel);
    L->skip = s->var;
    FExpr *dargs = tangent(L, F);
    L->skip = -1;
    L->unit = s->var;
    FExpr *dv = tangent(L, F);
    L->unit = -1;
    FExpr *d = dargs && dv ? fx_un(OP_NEG, fx_bin(OP_DIV, dargs, dv, F->pos), F->pos) : NULL;
    if (!d) fall_back(L, s->rel, xprintf("%s not differentiable", m->vars.data[s->var].name));
    put(L, b, s->var, d);
    return;
  }
  case ST_METHOD: method_tangent(L, b, s); return;
  case ST_LOOP: {   /* its functions and its solve written out, not in a run */
    bool pend = L->to_pend;
    if (pend) flush(L, b);
    L->to_pend = false;
    loop_tangent(L, b, s);
    L->to_pend = pend;
    return;
  }
  }
}

/* The time derivatives of the inputs.  A given coordinate's der() (and
 * what equals it, plan.c: derive_givens) is known to the plan as the time
 * derivative of the given number: 0, a constant input.  In the frequency
 * domain the r-th derivative of an input u is (jw)^r u: each gets a seed
 * of its own, V[2 nv + r nu + k], so that the runtime forms B_r and D_r
 * and H = C (jwI - A)^-1 sum (jw)^r B_r + sum (jw)^r D_r.  (The sine
 * method drives them in time instead: sine_derivatives below.) */
static void input_orders(Lin *L) {
  Model *m = L->m;
  int nv = L->nv;
  L->order = xalloc(sizeof(int) * (size_t)(nv + 1));
  L->order_of = xalloc(sizeof(int) * (size_t)(nv + 1));
  for (int v = 0; v < nv; v++) {
    L->order[v] = -1;
    FExpr *g = var_rep(m, v) == v ? m->vars.data[v].given : NULL;
    if (g && g->kind == FX_PARAM && L->input_of[g->id] >= 0) { L->order[v] = 0; L->order_of[v] = L->input_of[g->id]; }
  }
  for (int r = 1; r <= ORDER_MAX + 1; r++) {   /* one beyond, to say so when the plan needs it */
    for (int v = 0; v < nv; v++) {
      if (L->order[v] != r - 1 || m->vars.data[v].der < 0) continue;
      int d = var_rep(m, m->vars.data[v].der);
      if (L->order[d] < 0) { L->order[d] = r; L->order_of[d] = L->order_of[v]; }
    }
    for (int i = 0; i < m->rels.len; i++) {   /* der(x) = y, implied by x given */
      FRel *rel = &m->rels.data[i];
      if (!rel->implied || rel->lhs->kind != FX_VAR || rel->rhs->kind != FX_VAR) continue;
      int a = var_rep(m, rel->lhs->id), b = var_rep(m, rel->rhs->id);
      int d = m->vars.data[a].der_of >= 0 ? a : b, y = d == a ? b : a, x = var_rep(m, m->vars.data[d].der_of);
      if (L->order[x] == r - 1 && L->order[y] < 0) { L->order[y] = r; L->order_of[y] = L->order_of[x]; }
    }
  }
  for (int i = 0; i < L->p->steps.len; i++) {   /* the orders the plan computes */
    Step *s = L->p->steps.data[i];
    if (s->kind != ST_ASSIGN || s->rel >= 0 || L->order[s->var] < 1) continue;
    if (L->order[s->var] > ORDER_MAX)
      error_at(m->vars.data[s->var].pos, "%s is the time derivative of order %d of the input %s, and a linear or "
               "frequency task follows an input's derivatives up to order %d", m->vars.data[s->var].name,
               L->order[s->var], m->input_names[L->order_of[s->var]], ORDER_MAX);
    if (L->order[s->var] + 1 > L->nord) L->nord = L->order[s->var] + 1;
    buf_printf(&L->orders, "%s%s (d^%d %s/dt^%d)", L->orders.len ? ", " : "", m->vars.data[s->var].name,
               L->order[s->var], m->input_names[L->order_of[s->var]], L->order[s->var]);
  }
}

/* method = sine drives input k as u0 + a sin(wt): its r-th time derivative
 * is a w^r sin^(r)(wt), not the 0 of a given number.  Each step that
 * computes one reads a parameter of its own instead, named d^r(u)/dt^r
 * (0, the operating point's value), which the runtime sets at every
 * evaluation of the sine's right-hand side (runtime/freq.c, sine_rhs;
 * nrt_linear.der_param).  Without method = sine the steps keep their 0. */
static void sine_derivatives(Lin *L) {
  Model *m = L->m;
  int nu = m->ninputs, nd = (L->nord - 1) * nu;
  int *param = xalloc(sizeof(int) * (size_t)(nd + 1));
  for (int c = 0; c < nd; c++) param[c] = -1;
  for (int i = 0; i < L->p->steps.len; i++) {
    Step *s = L->p->steps.data[i];
    if (s->kind != ST_ASSIGN || s->rel >= 0 || L->order[s->var] < 1) continue;
    int r = L->order[s->var], k = L->order_of[s->var], c = (r - 1) * nu + k;
    if (param[c] < 0) {
      FParam fp = {0};
      fp.name = xprintf("d^%d(%s)/dt^%d", r, m->input_names[k], r);
      fp.pos = m->params.data[m->input_params[k]].pos;
      fp.is_num = fp.given = true;
      fp.value = fx_num(0, fp.pos);
      vec_push(&m->params, fp);
      param[c] = m->params.len - 1;
    }
    FExpr *e = fx_num(0, s->expr ? s->expr->pos : m->vars.data[s->var].pos);
    e->kind = FX_PARAM;
    e->id = param[c];
    s->expr = e;
  }
  m->sine_der_params = param;
}

static void int_table(Buf *b, const char *name, const int *v, int n);

/* ---- which states each output depends on (the runtime's column groups) ---- */
enum { ODEP_MAX = 1000000, ODEP_OUTPUTS = 64 };
typedef VEC(int) Ints;



/* Per output, the states (y indices) it reads through the plan, as
 * tan_odep_start / tan_odep; false when too many to pay. */
static bool output_deps(Lin *L, Buf *b) {
  Plan *p = L->p;
  Model *m = L->m;
  int nv = L->nv, ny = m->nfinds;
  if (ny > ODEP_OUTPUTS) return false;
  int *writer = xalloc(sizeof(int) * (size_t)(nv + 1)), *ystate = xalloc(sizeof(int) * (size_t)(nv + 1));
  int *seen = xalloc(sizeof(int) * (size_t)(nv + 1));
  for (int v = 0; v < nv; v++) writer[v] = ystate[v] = -1;
  for (int i = 0; i < p->nstates; i++) ystate[p->states[i]] = i;
  for (int k = 0; k < p->steps.len; k++) step_writes(m, p->steps.data[k], k, writer);
  Ints dep = {0}, start = {0}, stack = {0};
  IntVec reads = {0};
  bool ok = true;
  for (int o = 0; o < ny && ok; o++) {
    vec_push(&start, dep.len);
    stack.len = 0;
    vec_push(&stack, var_rep(m, m->finds[o]));
    while (stack.len && ok) {
      int v = stack.data[--stack.len];
      if (seen[v] == o + 1) continue;
      seen[v] = o + 1;
      if (ystate[v] >= 0) { vec_push(&dep, ystate[v]); ok = dep.len <= ODEP_MAX; continue; }
      if (writer[v] < 0) continue;
      reads.len = 0;
      step_reads(m, p->steps.data[writer[v]], false, &reads, NULL);
      for (int i = 0; i < reads.len; i++) if (seen[reads.data[i]] != o + 1) vec_push(&stack, reads.data[i]);
    }
  }
  vec_push(&start, dep.len);
  if (ok) {
    int_table(b, "tan_odep_start", start.data, start.len);
    int_table(b, "tan_odep", dep.data, dep.len);
  }
  return ok;
}

static void int_table(Buf *b, const char *name, const int *v, int n) {
  buf_printf(b, "static const int %s[%d] = {", name, n > 0 ? n : 1);
  for (int i = 0; i < n; i++) buf_printf(b, "%s%d", i ? (i % 16 ? ", " : ",\n  ") : "", v[i]);
  buf_puts(b, n > 0 ? "};\n" : "0};\n");
}

void lindiff_emit(Plan *p) {
  Model *m = p->m;
  if (!m->analysis && !m->fmu) return;   /* an FMU's transient too (fmu.c) */
  Lin L = {.p = p, .m = m, .nv = m->vars.len, .nparams = m->params.len, .skip = -1, .unit = -1};
  L.input_of = xalloc(sizeof(int) * (size_t)(m->params.len + 1));
  for (int i = 0; i < m->params.len; i++) L.input_of[i] = -1;
  for (int k = 0; k < m->ninputs; k++) L.input_of[m->input_params[k]] = k;
  L.in_block = xalloc((size_t)L.nv + 1);
  L.nord = 1;
  input_orders(&L);
  if (L.nord > 1 && m->sine) sine_derivatives(&L);
  int nseed = m->ninputs * L.nord;
  for (int v = L.nv; v < 2 * L.nv + nseed; v++) vec_push(&m->rep, v);   /* the derivatives' own */
  Buf body = {0}, b = {0};
  int nchunks = 0;
  L.to_pend = true;
  for (int i = 0; i < p->steps.len; i++) {
    if (i % CHUNK == 0) {
      flush(&L, &body);
      if (i) buf_puts(&body, "  return 0;\n}\n\n");
      buf_printf(&body, "static int tsteps%d(nrt_inst *in, nrt_tangent_ws *w, double *T_) {\n"
                        "  double t = in->t;\n  (void)t; (void)w;\n", nchunks++);
    }
    step_tangent(&L, &body, p->steps.data[i]);
  }
  flush(&L, &body);
  free(L.pend.data);
  L.to_pend = false;
  if (nchunks) buf_puts(&body, "  return 0;\n}\n\n");
  int *der = xalloc(sizeof(int) * (size_t)(p->nstates + 1)), *out = xalloc(sizeof(int) * (size_t)(m->nfinds + 1));
  for (int i = 0; i < p->nstates; i++) der[i] = var_rep(m, m->vars.data[p->states[i]].der);
  for (int i = 0; i < m->nfinds; i++) out[i] = var_rep(m, m->finds[i]);
  buf_printf(&b, "/* ---- exact derivatives (forward mode, compiler/lindiff.c): V[%d + v] is d V[v] along the\n"
                 " * direction (dy, du), V[%d + r nu + k] the seed of input k's r-th time derivative; NaN where only\n"
                 " * differences can tell */\n"
                 "#undef V\n#define V T_\n", L.nv, 2 * L.nv);
  buf_puts(&b, L.funcs.data ? L.funcs.data : "");
  buf_puts(&b, body.data ? body.data : "");
  int_table(&b, "tan_state", p->states, p->nstates);
  int_table(&b, "tan_der", der, p->nstates);
  int_table(&b, "tan_out", out, m->nfinds);
  buf_printf(&b, "static const double tan_scale[%d] = {", m->nfinds > 0 ? m->nfinds : 1);
  for (int i = 0; i < m->nfinds; i++) {
    const Unit *u = m->find_units ? m->find_units[i] : NULL;
    buf_puts(&b, i ? ", " : "");
    buf_c_number(&b, u ? u->scale : 1);
  }
  buf_puts(&b, m->nfinds ? "};\n\n" : "1};\n\n");
  buf_printf(&b, "static int tangent_(nrt_inst *in, nrt_tangent_ws *w, const double *y, const double *ydot,\n"
                 "                    const double *dy, const double *du, double *dydot, double *dout) {\n"
                 "  double *T_ = w->T;\n  int s;\n"
                 "  if (!w->ready) {   /* the operating point's values */\n"
                 "    memcpy(T_, in->v, sizeof(double) * %d);\n"
                 "    for (int i = 0; i < %d; i++) { T_[tan_state[i]] = y[i]; T_[tan_der[i]] = ydot[i]; }\n  }\n"
                 "  memset(T_ + %d, 0, sizeof(double) * %d);\n"
                 "  for (int i = 0; i < %d; i++) T_[%d + tan_state[i]] = dy[i];\n"
                 "  for (int k = 0; k < %d; k++) T_[%d + k] = du[k];\n",
             L.nv, p->nstates, L.nv, L.nv, p->nstates, L.nv, nseed, 2 * L.nv);
  for (int c = 0; c < nchunks; c++) buf_printf(&b, "  if ((s = tsteps%d(in, w, T_))) return s;\n", c);
  buf_printf(&b, "  for (int i = 0; i < %d; i++) dydot[i] = T_[%d + tan_der[i]];\n"
                 "  for (int i = 0; i < %d; i++) dout[i] = T_[%d + tan_out[i]] / tan_scale[i];\n"
                 "  w->ready = 1;\n  (void)s;\n  return 0;\n}\n#undef V\n#define V (in->v)\n\n",
             p->nstates, L.nv, m->nfinds, L.nv);
  if (m->sine_der_params) int_table(&b, "tan_der_param", m->sine_der_params, (L.nord - 1) * m->ninputs);
  bool odeps = m->lin_odeps = output_deps(&L, &b);
  buf_printf(&b, "static const nrt_tangent tangent = {tangent_, %d, %d, %d, %d, ", 2 * L.nv + nseed, L.nlu, L.npiv, L.nord);
  if (L.orders.len) buf_c_string(&b, L.orders.data); else buf_puts(&b, "NULL");
  buf_puts(&b, ", ");

  if (L.nfall) {
    if (L.nfall > 6) buf_printf(&L.note, "; %d more", L.nfall - 6);
    buf_c_string(&b, L.note.data);
    m->lin_note = xstrdup(L.note.data);
  } else {
    buf_puts(&b, "NULL");
  }
  buf_puts(&b, odeps ? ", tan_odep_start, tan_odep};\n\n" : ", NULL, NULL};\n\n");

  m->lin_c = xstrdup(b.data);
  if (L.orders.len) m->lin_orders = xstrdup(L.orders.data);
  free(b.data); free(body.data); free(L.funcs.data); free(L.note.data); free(L.orders.data);
}

void lindiff_print(Plan *p, FILE *out) {
  Model *m = p->m;
  if (!m->analysis || !m->lin_c) return;
  fprintf(out, "\nlinear model: A, B, C, D exact (forward mode through the steps, the implicit-function theorem "
               "through loops)%s%s\n", m->lin_note ? "; by differences: " : "", m->lin_note ? m->lin_note : "");
  if (m->lin_note) fprintf(out, "  (a column is taken by differences when the relations named move in it)\n");
  /* the runtime's column groups (runtime/linear.c): the structure of A and the outputs' states */
  int ml, mu;
  if (!m->lin_odeps) fprintf(out, "  differences (and --differences) go column by column: the outputs' states are not known\n");
  else if (plan_band(p, &ml, &mu) && ml + mu + 1 < p->nstates)
    fprintf(out, "  differences (and --differences) go in column groups that share no row of A and C: the band (%d below, "
                 "%d above the diagonal) and the outputs' states; --stats says how many\n", ml, mu);
  else if (p->nstates < 64)   /* emit.c's SPARSE_MIN_STATES: no sparse structure below */
    fprintf(out, "  differences (and --differences) go column by column: A has no band narrower than itself\n");
  else
    fprintf(out, "  differences (and --differences) go in column groups that share no row of A and C when the simulator "
                 "has A's sparse structure (a structure a band would fill poorly), else column by column; --stats says "
                 "how many\n");
  if (m->lin_orders) fprintf(out, "  the inputs' time derivatives enter (their own columns, times (jw)^r): %s\n", m->lin_orders);
}
