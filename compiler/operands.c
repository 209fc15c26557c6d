/*
 * operands.c — what a step read, for the message of a value that is not a
 * number.  "servo.nut:8 (Q1 = Kv*u*sqrt(ps - p1)) gave a value that is not
 * a number" names the relation and the time; the modeller then needs the
 * values it was computed from to see which argument left its domain:
 * "...; it read u = -10.2, ps = 1e+07, p1 = 1.0032e+07 (sqrt of a negative
 * number?)".
 *
 * The simulator gets, per computed variable, the variables and parameters
 * its step reads (nan_at, nan_op) and a hint from the functions the step
 * applies, and nan_operands() writes them at the failure.  Only for plans
 * of up to OPERANDS_MAX variables: beyond that the tables would outweigh
 * the code of a model written in loops, and the message stays without them.
 */
#include "model.h"

#include <stdlib.h>

enum { OPERANDS_MAX = 1000, OPERANDS_SHOWN = 12 };

/* The variables (>= 0) and, with params, the parameters (-1 - id) an
 * expression reads, and which partial functions it applies (bits of H_*). */
enum { H_SQRT = 1, H_LOG = 2, H_DIV = 4, H_POW = 8, H_ARC = 16 };

static void expr_reads(Model *m, const FExpr *e, bool params, IntVec *out, int *hints) {
  if (!e) return;
  if (e->kind == FX_VAR || e->kind == FX_PRE) vec_push(out, var_rep(m, e->id));
  if (e->kind == FX_PARAM && params) vec_push(out, -1 - e->id);
  if (e->kind == FX_BINARY && e->op == OP_DIV) *hints |= H_DIV;
  if (e->kind == FX_BINARY && e->op == OP_POW) *hints |= H_POW;
  if (e->kind == FX_CALL) {
    int fn = e->id;
    if (fn == FN_SQRT) *hints |= H_SQRT;
    if (fn == FN_LOG || fn == FN_LOG10) *hints |= H_LOG;
    if (fn == FN_POW) *hints |= H_POW;
    if (fn == FN_ASIN || fn == FN_ACOS || fn == FN_ACOSH || fn == FN_ATANH) *hints |= H_ARC;
    for (int i = 0; i < e->nargs; i++) expr_reads(m, e->args[i], params, out, hints);
  }
  expr_reads(m, e->a, params, out, hints);
  expr_reads(m, e->b, params, out, hints);
  expr_reads(m, fx_cond(e), params, out, hints);
}

static void reads_of(Model *m, const Step *s, bool params, IntVec *out, int *hints) {
  switch (s->kind) {
  case ST_ASSIGN: expr_reads(m, s->expr, params, out, hints); return;
  case ST_SOLVE1:
    expr_reads(m, m->rels.data[s->rel].lhs, params, out, hints);
    expr_reads(m, m->rels.data[s->rel].rhs, params, out, hints);
    return;
  case ST_METHOD:
    for (int i = 0; i < m->rels.data[s->rel].meth->nins; i++)
      expr_reads(m, m->rels.data[s->rel].meth->ins[i], params, out, hints);
    return;
  case ST_LOOP:
    for (int i = 0; i < s->loop->nresid; i++) {
      FRel *r = &m->rels.data[s->loop->resid[i]];
      if (r->kind == REL_METHOD) for (int k = 0; k < r->meth->nins; k++) expr_reads(m, r->meth->ins[k], params, out, hints);
      else { expr_reads(m, r->lhs, params, out, hints); expr_reads(m, r->rhs, params, out, hints); }
    }
    for (int i = 0; i < s->loop->ninner; i++) reads_of(m, s->loop->inner[i], params, out, hints);
    return;
  }
}

void step_reads(Model *m, const Step *s, bool params, IntVec *out, int *hints) {
  int ignored = 0;
  reads_of(m, s, params, out, hints ? hints : &ignored);
}

void step_writes(Model *m, const Step *s, int k, int *writer) {
  if (s->kind == ST_ASSIGN || s->kind == ST_SOLVE1) writer[var_rep(m, s->var)] = k;
  else if (s->kind == ST_METHOD)
    for (int i = 0; i < m->rels.data[s->rel].meth->nouts; i++) writer[var_rep(m, m->rels.data[s->rel].meth->outs[i])] = k;
  else for (int i = 0; i < s->loop->nvars; i++) writer[var_rep(m, s->loop->vars[i])] = k;
}

static const char *hint_text(int h) {
  return h & H_SQRT ? " (a square root of a negative number?)"
       : h & H_LOG ? " (a logarithm of a number <= 0?)"
       : h & H_ARC ? " (asin, acos, acosh or atanh outside its domain?)"
       : h & H_POW ? " (a negative number to a fractional power?)"
       : h & H_DIV ? " (0/0 or infinity over infinity?)" : "";
}

/* The states into V (the steps of a direct right-hand side read them from y). */
static void emit_states(Plan *p, FILE *out) {
  Buf b = {0};
  for (int i = 0; i < p->nstates; i++) buf_printf(&b, "%s%d", i ? (i % 16 ? ", " : ",\n  ") : "", var_rep(p->m, p->states[i]));
  fprintf(out, "static void nan_states(nrt_inst *in, const double *y) {\n"
               "  static const int var[%d] = {%s};\n"
               "  for (int i = 0; i < %d; i++) in->v[var[i]] = y[i];\n}\n\n",
          p->nstates ? p->nstates : 1, p->nstates ? b.data : "0", p->nstates);
  free(b.data);
}

void emit_operands(Plan *p, FILE *out, bool direct) {
  Model *m = p->m;
  int nv = m->vars.len;
  if (nv > OPERANDS_MAX) {
    if (direct) fputs("static void nan_states(nrt_inst *in, const double *y) { (void)in; (void)y; }\n", out);
    fputs("static void nan_operands(const nrt_inst *in, int v, char *buf, size_t size) {\n"
          "  (void)in; (void)v; if (size) buf[0] = 0;   /* a big model: not tabled (compiler/operands.c) */\n}\n\n", out);
    return;
  }
  if (direct) emit_states(p, out);
  int *writer = malloc(sizeof *writer * ((size_t)nv + 1));
  if (!writer) error_plain("out of memory");
  for (int v = 0; v < nv; v++) writer[v] = -1;
  for (int k = 0; k < p->steps.len; k++) step_writes(m, p->steps.data[k], k, writer);
  Buf at = {0}, op = {0}, hint = {0};
  IntVec reads = {0};
  int nop = 0;
  for (int v = 0; v < nv; v++) {
    buf_printf(&at, "%s%d", v ? (v % 16 ? ", " : ",\n  ") : "", nop);
    int hints = 0;
    reads.len = 0;
    if (writer[v] >= 0) step_reads(m, p->steps.data[writer[v]], true, &reads, &hints);
    buf_printf(&hint, "%s%d", v ? (v % 32 ? "," : ",\n  ") : "", hints);
    for (int i = 0; i < reads.len; i++) {
      int k = reads.data[i], seen = 0;
      for (int j = 0; j < i && !seen; j++) seen = reads.data[j] == k;
      if (seen || k == v) continue;
      buf_printf(&op, "  {%d, ", k);
      buf_c_string(&op, k >= 0 ? m->vars.data[k].name : m->params.data[-1 - k].name);
      buf_puts(&op, "},\n");
      nop++;
    }
  }
  buf_printf(&at, ", %d", nop);
  fprintf(out, "/* what the step of each variable read, for a value that is not a number (compiler/operands.c):\n"
               " * variable v's operands are nan_op[nan_at[v] .. nan_at[v + 1]), k >= 0 V[k], k < 0 P[-1 - k] */\n"
               "static const int nan_at[%d] = {\n  %s};\n"
               "static const struct { int k; const char *name; } nan_op[%d] = {\n%s};\n"
               "static const unsigned char nan_hint[%d] = {\n  %s};\n",
          nv + 1, at.data, nop ? nop : 1, nop ? op.data : "  {0, \"\"},\n", nv ? nv : 1, nv ? hint.data : "0");
  fprintf(out, "static void nan_operands(const nrt_inst *in, int v, char *buf, size_t size) {\n"
               "  static const char *const hints[] = {\"%s\", \"%s\", \"%s\", \"%s\", \"%s\"};\n"
               "  size_t used = 0;\n"
               "  buf[0] = 0;\n"
               "  for (int i = nan_at[v]; i < nan_at[v + 1] && used < size; i++) {\n"
               "    if (i - nan_at[v] == %d) { used += (size_t)snprintf(buf + used, size - used, \", ...\"); break; }\n"
               "    int k = nan_op[i].k;\n"
               "    used += (size_t)snprintf(buf + used, size - used, \"%%s%%s = %%.12g\", i == nan_at[v] ? \"; it read \" : \", \",\n"
               "                             nan_op[i].name, k >= 0 ? in->v[k] : in->p[-1 - k]);\n"
               "  }\n"
               "  int h = nan_hint[v];\n"
               "  for (int b = 0; b < 5 && used < size; b++)\n"
               "    if (h & (1 << b)) { snprintf(buf + used, size - used, \"%%s\", hints[b]); break; }\n"
               "}\n\n",
          hint_text(H_SQRT), hint_text(H_LOG), hint_text(H_DIV), hint_text(H_POW), hint_text(H_ARC), OPERANDS_SHOWN);
  free(at.data); free(op.data); free(hint.data); xfree(reads.data); free(writer);
}
