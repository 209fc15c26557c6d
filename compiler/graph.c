/*
 * graph.c — the bipartite graph of variables and relations for one task,
 * and its Graphviz rendering.
 *
 * Each relation lists the variables (union-find representatives) it holds:
 * an equation can compute a variable it may be solved for (`solvable`: the
 * variable occurs outside conditions); a method computes its outputs from
 * its inputs.  Which variables count depends on the task: in a static task
 * pre(x) is x itself, in a transient task it is a known memory.
 */
#include "graph.h"

#include <stdlib.h>
#include <string.h>

static void add_occ(Graph *g, RelVars *rv, int var, bool solvable, bool is_out) {
  for (int i = 0; i < rv->n; i++)
    if (rv->occ[i].var == var) {
      rv->occ[i].solvable |= solvable;
      rv->occ[i].is_out |= is_out;
      return;
    }
  if (rv->n == rv->cap) {
    int nc = rv->cap ? 2 * rv->cap : 4;
    rv->occ = xrealloc_arr(rv->occ, (size_t)rv->cap, (size_t)nc, sizeof *rv->occ);
    rv->cap = nc;
  }
  rv->occ[rv->n++] = (Occ){var, solvable, is_out};
  g->nocc++;
}

static void collect(Graph *g, RelVars *rv, const FExpr *e, bool cond) {
  if (!e) return;
  Model *m = g->m;
  switch (e->kind) {
  case FX_VAR: add_occ(g, rv, var_rep(m, e->id), !cond, false); return;
  case FX_PRE:
    if (g->pre_is_var) add_occ(g, rv, var_rep(m, e->id), !cond, false);
    return;
  case FX_IF:
    collect(g, rv, e->c, true);
    collect(g, rv, e->a, cond);
    collect(g, rv, e->b, cond);
    return;
  case FX_BINARY: {
    bool cmp = e->op >= OP_LT && e->op <= OP_OR;
    collect(g, rv, e->a, cond || cmp);
    collect(g, rv, e->b, cond || cmp);
    return;
  }
  case FX_UNARY: collect(g, rv, e->a, cond || e->op == OP_NOT); return;
  case FX_CALL: {
    bool flat = e->id == FN_SIGN || e->id == FN_FLOOR;
    for (int i = 0; i < e->nargs; i++) collect(g, rv, e->args[i], cond || flat);
    return;
  }
  default: return;
  }
}

Graph *graph_build(Model *m, bool pre_is_var) {
  Graph *g = xalloc(sizeof *g);
  g->m = m;
  g->pre_is_var = pre_is_var;
  g->nrels = m->rels.len;
  g->nvars = m->vars.len;
  g->rv = xalloc(sizeof(RelVars) * (size_t)(g->nrels ? g->nrels : 1));
  for (int r = 0; r < g->nrels; r++) {
    FRel *rel = &m->rels.data[r];
    RelVars *rv = &g->rv[r];
    if (rel->kind == REL_EQ) {
      collect(g, rv, rel->lhs, false);
      collect(g, rv, rel->rhs, false);
      continue;
    }
    for (int i = 0; i < rel->nins; i++) collect(g, rv, rel->ins[i], true);
    for (int i = 0; i < rel->nouts; i++) add_occ(g, rv, var_rep(m, rel->outs[i]), false, true);
    for (int s = 0; s < rel->nsubs; s++) {
      /* a subtask's own inputs and outputs are computed inside it */
    }
  }
  /* var → relations, in compressed rows */
  g->vr_start = xalloc(sizeof(int) * (size_t)(g->nvars + 1));
  for (int r = 0; r < g->nrels; r++)
    for (int i = 0; i < g->rv[r].n; i++) g->vr_start[g->rv[r].occ[i].var + 1]++;
  for (int v = 0; v < g->nvars; v++) g->vr_start[v + 1] += g->vr_start[v];
  g->vr = xalloc(sizeof(int) * (size_t)(g->nocc ? g->nocc : 1));
  int *fill = xalloc(sizeof(int) * (size_t)(g->nvars ? g->nvars : 1));
  for (int r = 0; r < g->nrels; r++)
    for (int i = 0; i < g->rv[r].n; i++) {
      int v = g->rv[r].occ[i].var;
      g->vr[g->vr_start[v] + fill[v]++] = r;
    }
  return g;
}

/* ---- Graphviz ------------------------------------------------------------------------ */
static void dot_escape(FILE *out, const char *s) {
  for (; *s; s++) {
    if (*s == '"' || *s == '\\') fputc('\\', out);
    fputc(*s, out);
  }
}

static const char *owner_of(const char *name) {
  const char *dot = strrchr(name, '.');
  return dot ? xstrndup(name, (size_t)(dot - name)) : "";
}

void graph_print_dot(Model *m, Plan *p, bool all, FILE *out) {
  Graph *g = graph_build(m, m->kind != TASK_TRANSIENT);
  bool *var_used = xalloc((size_t)(m->vars.len ? m->vars.len : 1));
  int *computed_by = xalloc(sizeof(int) * (size_t)(m->vars.len ? m->vars.len : 1));
  int *loop_of_rel = xalloc(sizeof(int) * (size_t)(m->rels.len ? m->rels.len : 1));
  bool *rel_used = xalloc((size_t)(m->rels.len ? m->rels.len : 1));
  for (int v = 0; v < m->vars.len; v++) computed_by[v] = -1;
  for (int r = 0; r < m->rels.len; r++) loop_of_rel[r] = 0;
  if (p && !all) plan_orientation(p, computed_by, loop_of_rel, rel_used);
  fprintf(out, "digraph \"%s\" {\n  rankdir=LR;\n  node [fontname=\"Helvetica\", fontsize=10];\n",
          m->task ? m->task->name : "model");
  /* relations, clustered by the instance that declared them */
  const char *cluster = NULL;
  int ncluster = 0;
  for (int r = 0; r < m->rels.len; r++) {
    if (p && !all && !rel_used[r]) continue;
    FRel *rel = &m->rels.data[r];
    if (!cluster || strcmp(cluster, rel->owner) != 0) {
      if (cluster) fputs("  }\n", out);
      cluster = rel->owner;
      fprintf(out, "  subgraph cluster_%d {\n    label=\"", ncluster++);
      dot_escape(out, *rel->owner ? rel->owner : (m->root ? m->root->name : ""));
      fputs("\"; style=rounded; color=gray70;\n", out);
    }
    fprintf(out, "    r%d [shape=box, style=filled, fillcolor=\"%s\", label=\"", r,
            loop_of_rel[r] ? "#ffd8d8" : rel->kind == REL_METHOD ? "#d8e8ff" : "#f4f4f4");
    dot_escape(out, rel->text ? rel->text : "");
    fprintf(out, "\\n%s\"];\n", pos_str(rel->pos));
    for (int i = 0; i < g->rv[r].n; i++) var_used[g->rv[r].occ[i].var] = true;
  }
  if (cluster) fputs("  }\n", out);
  for (int v = 0; v < m->vars.len; v++) {
    if (!var_used[v] || var_rep(m, v) != v) continue;
    bool input = p && p->is_input[v];
    bool goal = false;
    for (int i = 0; i < m->nfinds; i++) goal |= var_rep(m, m->finds[i]) == v;
    fprintf(out, "  v%d [shape=ellipse, label=\"", v);
    dot_escape(out, m->vars.data[v].name);
    fprintf(out, "\"%s%s];\n", input ? ", style=filled, fillcolor=\"#d8f4d8\"" : "",
            goal ? ", peripheries=2" : "");
  }
  for (int r = 0; r < m->rels.len; r++) {
    if (p && !all && !rel_used[r]) continue;
    for (int i = 0; i < g->rv[r].n; i++) {
      int v = g->rv[r].occ[i].var;
      if (all || !p) fprintf(out, "  v%d -> r%d [dir=none];\n", v, r);
      else if (computed_by[v] == r) fprintf(out, "  r%d -> v%d%s;\n", r, v, loop_of_rel[r] ? " [color=red]" : "");
      else fprintf(out, "  v%d -> r%d%s;\n", v, r, loop_of_rel[r] ? " [color=red]" : "");
    }
  }
  (void)owner_of;
  fputs("}\n", out);
}
