/*
 * explain.c — the plan in words (`nutc plan`): counts, numbered steps with
 * the relation and file:line each came from, loops with their tear
 * variables, subtasks nested, and the multi-port form every element took.
 */
#include "graph.h"

#include <stdlib.h>
#include <string.h>

static const char *var_name(Model *m, int v) { return m->vars.data[var_rep(m, v)].name; }

static void print_expr(Model *m, FILE *out, const FExpr *e) {
  Buf b = {0};
  fx_print(m, &b, e);
  fputs(b.data ? b.data : "", out);
  free(b.data);
}

static void print_steps(Plan *p, FILE *out, Step **steps, int n, const char *prefix, int depth);

static void print_step(Plan *p, FILE *out, Step *s, const char *num, int depth) {
  Model *m = p->m;
  int ind = 2 + 4 * depth;
  FRel *rel = s->rel >= 0 ? &m->rels.data[s->rel] : NULL;
  switch (s->kind) {
  case ST_ASSIGN:
    fprintf(out, "%*s%s %s := ", ind, "", num, var_name(m, s->var));
    print_expr(m, out, s->expr);
    if (rel) fprintf(out, "\n%*s   [%s, solved symbolically] %s\n", ind, "", pos_str(rel->pos), rel->text);
    else fprintf(out, "   [%s]\n", s->how);
    break;
  case ST_SOLVE1:
    fprintf(out, "%*s%s %s: solve %s  [%s, numerically by Newton]\n", ind, "", num, var_name(m, s->var),
            rel->text, pos_str(rel->pos));
    break;
  case ST_METHOD:
    fprintf(out, "%*s%s ", ind, "", num);
    for (int i = 0; i < rel->nouts; i++) fprintf(out, "%s%s", i ? ", " : "", var_name(m, rel->outs[i]));
    fprintf(out, " := %s(", rel->fn);
    for (int i = 0; i < rel->nins; i++) { if (i) fputs(", ", out); print_expr(m, out, rel->ins[i]); }
    fprintf(out, ")  [%s, method]\n", pos_str(rel->pos));
    for (int k = 0; k < s->nsubplans; k++) {
      Plan *sp = p->subplans.data[s->subplans[k]];
      fprintf(out, "%*s    subtask [", ind, "");
      for (int i = 0; i < sp->sub_nins; i++) fprintf(out, "%s%s", i ? ", " : "", var_name(m, sp->sub_ins[i]));
      fputs(" -> ", out);
      for (int i = 0; i < sp->sub_nouts; i++) fprintf(out, "%s%s", i ? ", " : "", var_name(m, sp->sub_outs[i]));
      fputs("]:\n", out);
      print_steps(sp, out, sp->steps.data, sp->steps.len, num, depth + 2);
    }
    break;
  case ST_LOOP: {
    Loop *L = s->loop;
    fprintf(out, "%*s%s loop %d: %d unknowns, solved by %s on %d tear variable%s: ", ind, "", num, L->id,
            L->nvars, L->solver, L->ntears, L->ntears == 1 ? "" : "s");
    for (int i = 0; i < L->ntears; i++) fprintf(out, "%s%s", i ? ", " : "", var_name(m, L->tears[i]));
    fputc('\n', out);
    print_steps(p, out, L->inner, L->ninner, num, depth + 1);
    for (int i = 0; i < L->nresid; i++) {
      FRel *r = &m->rels.data[L->resid[i]];
      if (L->resid_var[i] >= 0)
        fprintf(out, "%*s    residual: %s - %s(...)  [%s]\n", ind, "", var_name(m, L->resid_var[i]), r->fn, pos_str(r->pos));
      else
        fprintf(out, "%*s    residual: %s  [%s]\n", ind, "", r->text, pos_str(r->pos));
    }
    break;
  }
  }
}

static void print_steps(Plan *p, FILE *out, Step **steps, int n, const char *prefix, int depth) {
  for (int i = 0; i < n; i++) {
    char num[64];
    if (*prefix) snprintf(num, sizeof num, "%s%d.", prefix, i + 1);
    else snprintf(num, sizeof num, "%d.", i + 1);
    print_step(p, out, steps[i], num, depth);
  }
}

/* ---- multi-port forms ----------------------------------------------------------------------- */
/* Is var v an output of the element at path (computed by one of its own
 * relations, or a descendant's)? */
static bool computed_inside(Model *m, const int *computed_by, int v, const char *path) {
  int r = computed_by[var_rep(m, v)];
  if (r < 0) return false;
  const char *owner = m->rels.data[r].owner;
  size_t n = strlen(path);
  return strncmp(owner, path, n) == 0 && (owner[n] == 0 || owner[n] == '.' || owner[n] == '[');
}

/* The paper's letters: a four-port (two ports of potential A and flow B)
 * is Y (A1, A2 in), Z (B1, B2 in), G (A1, B2 in) or H (B1, A2 in); an extra
 * port is C when its potential comes in (flow out), D when its flow comes in. */
static const char *form_of(Model *m, Elem *el, const int *computed_by, char *buf, size_t len) {
  bool out[8][2];
  for (int i = 0; i < el->nports; i++)
    for (int k = 0; k < 2; k++) out[i][k] = computed_inside(m, computed_by, el->port_vars[i][k], el->path);
  size_t n = 0;
  buf[0] = 0;
  int first = 0;
  if (el->nports >= 2) {
    bool a1 = !out[0][0], b1 = !out[0][1], a2 = !out[1][0], b2 = !out[1][1];
    const char *f = a1 && a2 && !b1 && !b2 ? "Y" : b1 && b2 && !a1 && !a2 ? "Z" :
                    a1 && b2 && !b1 && !a2 ? "G" : b1 && a2 && !a1 && !b2 ? "H" : "?";
    n += (size_t)snprintf(buf + n, len - n, "%s", f);
    first = 2;
  }
  if (el->nports > first) n += (size_t)snprintf(buf + n, len - n, "/");
  for (int i = first; i < el->nports && n < len - 2; i++) {
    bool a_in = !out[i][0], b_in = !out[i][1];
    buf[n++] = a_in && !b_in ? 'C' : b_in && !a_in ? 'D' : a_in ? 'I' : 'O';
    buf[n] = 0;
  }
  return buf;
}

static void print_forms(Plan *p, FILE *out) {
  Model *m = p->m;
  if (!m->elems.len) return;
  int *computed_by = xalloc(sizeof(int) * (size_t)(m->vars.len + 1));
  int *loop_of = xalloc(sizeof(int) * (size_t)(m->rels.len + 1));
  bool *used = xalloc((size_t)m->rels.len + 1);
  for (int v = 0; v < m->vars.len; v++) computed_by[v] = -1;
  plan_orientation(p, computed_by, loop_of, used);
  fputs("\nmulti-port forms:\n", out);
  for (int i = 0; i < m->elems.len; i++) {
    Elem *el = &m->elems.data[i];
    bool any = false;
    for (int k = 0; k < el->nports; k++)
      for (int j = 0; j < 2; j++) any |= p->known[var_rep(m, el->port_vars[k][j])];
    if (!any) continue;
    char form[32];
    fprintf(out, "  %s: %s   (%s; ports", *el->path ? el->path : "(root)", form_of(m, el, computed_by, form, sizeof form), el->cls);
    for (int k = 0; k < el->nports; k++) fprintf(out, " %s", el->port_names[k]);
    fputs(")\n", out);
  }
}

void plan_print(Plan *p, FILE *out) {
  Model *m = p->m;
  Task *t = m->task;
  static const char *const kinds[] = {"static", "steady", "transient"};
  fprintf(out, "task %s on %s (%s): %s\n", t->name, t->on.name, pos_str(t->pos), kinds[m->kind]);
  int nvars = 0;
  for (int v = 0; v < m->vars.len; v++) nvars += var_rep(m, v) == v;
  fprintf(out, "  %d variables (%d before merging connections), %d parameters, %d relations, %d states\n",
          nvars, m->vars.len, m->params.len, m->rels.len, p->nstates);
  int *computed_by = xalloc(sizeof(int) * (size_t)(m->vars.len + 1));
  int *loop_of = xalloc(sizeof(int) * (size_t)(m->rels.len + 1));
  bool *used = xalloc((size_t)m->rels.len + 1);
  plan_orientation(p, computed_by, loop_of, used);
  int nused = 0;
  for (int r = 0; r < m->rels.len; r++) nused += used[r];
  fprintf(out, "  plan: %d steps, %d loops; %d of %d relations used, the rest not needed for the goals\n",
          p->steps.len, p->nloops, nused, m->rels.len);
  if (m->kind == TASK_TRANSIENT) {
    fputs("  states:", out);
    for (int i = 0; i < p->nstates; i++) fprintf(out, " %s", var_name(m, p->states[i]));
    fprintf(out, "\n  method %s, t = %g .. %g, dt = %g\n", m->method, m->t0, m->t1, m->dt);
  }
  fputs("  find:", out);
  for (int i = 0; i < m->nfinds; i++) fprintf(out, " %s", m->find_names[i]);
  fputs("\n\nsteps:\n", out);
  print_steps(p, out, p->steps.data, p->steps.len, "", 0);
  print_forms(p, out);
}
