/*
 * dot.c — `nutc graph`: a task's graph in Graphviz's DOT, before planning
 * (graph.c's bipartite graph) or as planned (orient.c's orientation, with
 * the multi-port forms of forms.c).
 *
 * Variables are ellipses, relations boxes (methods 3-D boxes).  Oriented
 * (after planning): an edge from each input variable to the relation, and
 * from the relation to the variable it computes; loops in red, their tear
 * variables with a thick red border; givens green, goals with a double
 * border, states blue with a dashed "integrated" edge from their
 * derivative.  Subsystems are nested clusters by instance path, labelled
 * with their class and, once planned, their multi-port form.  `--all`
 * draws the same nodes before planning, edges without direction.
 */
#include "forms.h"

#include <stdlib.h>
#include <string.h>

static void dot_escape(FILE *out, const char *s) {
  for (; *s; s++) {
    if (*s == '"' || *s == '\\') fputc('\\', out);
    if (*s == '\n') { fputs("\\n", out); continue; }
    fputc(*s, out);
  }
}

/* Wraps text at blanks so that no line is much longer than width. */
static const char *wrap(const char *s, int width) {
  Buf b = {0};
  int col = 0;
  for (; *s; s++) {
    if (*s == ' ' && col >= width) { buf_putc(&b, '\n'); col = 0; continue; }
    buf_putc(&b, *s);
    col++;
  }
  const char *r = xstrdup(b.data ? b.data : "");
  free(b.data);
  return r;
}

/* The instance that holds a variable: its dotted name up to the last '.'
 * (der(a.x) is held by a). */
static const char *var_owner(const char *name) {
  size_t n = strlen(name);
  if (strncmp(name, "der(", 4) == 0 && n > 5) { name += 4; n -= 5; }
  const char *dot = NULL;
  for (size_t i = 0; i < n; i++)
    if (name[i] == '.') dot = name + i;
  return dot ? xstrndup(name, (size_t)(dot - name)) : "";
}

static const char *short_name(const char *name, const char *owner) {
  size_t n = strlen(owner);
  if (!n) return name;
  if (strncmp(name, "der(", 4) == 0 && strncmp(name + 4, owner, n) == 0 && name[4 + n] == '.')
    return xprintf("der(%s", name + 5 + n);
  if (strncmp(name, owner, n) == 0 && name[n] == '.') return name + n + 1;
  return name;
}

static const char *base_pos(Pos p) {
  if (!p.file) return "";
  const char *path = pos_file(p)->path, *slash = strrchr(path, '/');
  return xprintf("%s:%d", slash ? slash + 1 : path, p.line);
}

typedef struct Cluster {
  const char *path;
  int parent;
  VEC(int) kids;
  VEC(int) rels, vars;
} Cluster;

typedef struct DotCtx {
  Model *m;
  Orient *o;          /* NULL: --all */
  Graph *g;
  bool *show_rel, *show_var, *input, *goal;
  bool *zero, *held;   /* known from the start as 0 (der = 0), or held at the start value (steady) */
  VEC(Cluster) cl;
  HashMap by_path;
  HashMap elem_by_path;
} DotCtx;

static int cluster_of(DotCtx *c, const char *path) {
  intptr_t k = (intptr_t)hashmap_get(&c->by_path, path);
  if (k) return (int)k - 1;
  int parent = -1;
  if (*path) {
    const char *dot = strrchr(path, '.');
    parent = cluster_of(c, dot ? xstrndup(path, (size_t)(dot - path)) : "");
  }
  Cluster nc = {0};
  nc.path = xstrdup(path);
  nc.parent = parent;
  vec_push(&c->cl, nc);
  int id = c->cl.len - 1;
  hashmap_put(&c->by_path, c->cl.data[id].path, (void *)(intptr_t)(id + 1));
  if (parent >= 0) vec_push(&c->cl.data[parent].kids, id);   /* (no call inside: c->cl stays put) */
  return id;
}

static void dot_rel(DotCtx *c, FILE *out, int r, int ind) {
  Model *m = c->m;
  FRel *rel = &m->rels.data[r];
  Orient *o = c->o;
  bool loop = o && o->loop_of_rel[r], sub = o && o->rel_sub[r], numeric = o && o->rel_numeric[r];
  bool diff = m->index && r >= m->index->nrels0;   /* a derivative index reduction made: cut corners */
  const char *fill = loop ? "#ffd6d6" : rel->kind == REL_METHOD ? "#dde8ff" : "#f2f2f2";
  fprintf(out, "%*sr%d [shape=%s, style=\"filled%s%s\", fillcolor=\"%s\"%s, label=\"", ind, "", r,
          rel->kind == REL_METHOD ? "box3d" : "box", sub ? ",dashed" : "", diff ? ",diagonals" : "", fill,
          loop ? ", color=\"#c00000\"" : "");
  dot_escape(out, wrap(rel->text ? rel->text : "", 34));
  fputs("\\n", out);
  dot_escape(out, base_pos(rel->pos));
  if (loop) fprintf(out, "  loop %d", o->loop_of_rel[r]);
  if (numeric) fputs("  numeric", out);
  if (sub) fputs("  subtask", out);
  if (diff) fputs("  differentiated", out);
  fputs("\"];\n", out);
}

static void dot_var(DotCtx *c, FILE *out, int v, const char *owner, int ind) {
  Model *m = c->m;
  FVar *fv = &m->vars.data[v];
  Orient *o = c->o;
  bool state = fv->der >= 0 && m->kind == TASK_TRANSIENT;
  bool tear = o && o->tear[v], loop = o && o->loop_of_var[v];
  const char *fill = c->goal[v] ? "#fff2b3" : c->input[v] ? (state ? "#d6e6ff" : "#cdeccd") : NULL;
  if (c->zero[v]) fill = "#e8e8e8";
  fprintf(out, "%*sv%d [shape=ellipse", ind, "", v);
  if (fill) fprintf(out, ", style=filled, fillcolor=\"%s\"", fill);
  if (c->goal[v]) fputs(", peripheries=2", out);
  if (loop) fprintf(out, ", color=\"#c00000\"%s", tear ? ", penwidth=2.5" : "");
  fputs(", label=\"", out);
  dot_escape(out, short_name(fv->name, owner));
  if (c->zero[v]) fputs(" = 0", out);
  if (tear) fputs("\\n(tear)", out);
  else if (c->held[v]) fputs("\\n(held)", out);
  else if (state && c->input[v]) fputs("\\n(state)", out);
  else if (c->input[v] && fv->given) fputs("\\n(given)", out);
  fputs("\"];\n", out);
}

static void dot_cluster(DotCtx *c, FILE *out, int id, int ind) {
  Cluster *cl = &c->cl.data[id];
  bool top = !*cl->path;
  if (!top) {
    const char *dot = strrchr(cl->path, '.');
    const char *label = dot ? dot + 1 : cl->path;
    Elem *el = hashmap_get(&c->elem_by_path, cl->path);
    fprintf(out, "%*ssubgraph cluster_%d {\n%*s  label=\"", ind, "", id, ind, "");
    dot_escape(out, label);
    if (el) {
      fprintf(out, ": %s", el->cls);
      const char *form = c->o ? elem_form(c->o, el) : NULL;
      if (form) { fputs(" — ", out); dot_escape(out, form); }
    }
    fprintf(out, "\"; labelloc=t; style=rounded; color=\"#9a9a9a\"; fontsize=11;\n");
    ind += 2;
  }
  for (int i = 0; i < cl->rels.len; i++) dot_rel(c, out, cl->rels.data[i], ind);
  for (int i = 0; i < cl->vars.len; i++) dot_var(c, out, cl->vars.data[i], cl->path, ind);
  for (int i = 0; i < cl->kids.len; i++) dot_cluster(c, out, cl->kids.data[i], ind);
  if (!top) fprintf(out, "%*s}\n", ind - 2, "");
}

void graph_print_dot(Model *m, Plan *p, bool all, FILE *out) {
  DotCtx c = {0};
  c.m = m;
  c.o = p && !all ? plan_orient(p) : NULL;
  c.g = c.o ? c.o->g : graph_build(m, m->kind != TASK_TRANSIENT);
  Graph *g = c.g;
  int nv = m->vars.len, nr = m->rels.len;
  c.show_rel = xalloc((size_t)nr + 1);
  c.show_var = xalloc((size_t)nv + 1);
  c.input = xalloc((size_t)nv + 1);
  c.goal = xalloc((size_t)nv + 1);
  for (int i = 0; i < m->nfinds; i++) c.goal[var_rep(m, m->finds[i])] = true;
  c.zero = xalloc((size_t)nv + 1);
  c.held = xalloc((size_t)nv + 1);
  for (int i = 0; c.o && i < p->steps.len; i++) {
    Step *s = p->steps.data[i];
    if (s->kind != ST_ASSIGN || s->rel >= 0 || !s->expr || !s->how) continue;
    int v = var_rep(m, s->var);
    if (m->vars.data[v].der_of >= 0 && s->expr->kind == FX_NUM && s->expr->num == 0) c.zero[v] = true;
    if (strncmp(s->how, "held", 4) == 0) c.held[v] = true;
  }
  for (int v = 0; v < nv; v++) {
    if (var_rep(m, v) != v) continue;
    FVar *fv = &m->vars.data[v];
    if (c.o) c.input[v] = c.o->input[v];
    else c.input[v] = fv->given || (m->kind == TASK_TRANSIENT && fv->der >= 0 && !fv->given);
  }
  for (int r = 0; r < nr; r++) {
    c.show_rel[r] = c.o ? c.o->rel_used[r] : true;
    if (!c.show_rel[r]) continue;
    for (int i = 0; i < g->rv[r].n; i++) c.show_var[g->rv[r].occ[i].var] = true;
  }
  for (int v = 0; v < nv; v++)
    if (var_rep(m, v) == v && (c.goal[v] || (!c.o && m->vars.data[v].given))) c.show_var[v] = true;
  /* states and their derivatives go together */
  for (int v = 0; v < nv; v++) {
    FVar *fv = &m->vars.data[v];
    if (var_rep(m, v) != v || fv->der < 0 || m->kind != TASK_TRANSIENT) continue;
    int d = var_rep(m, fv->der);
    if (c.show_var[v] || c.show_var[d]) c.show_var[v] = c.show_var[d] = true;
  }
  for (int i = 0; i < m->elems.len; i++) hashmap_put(&c.elem_by_path, m->elems.data[i].path, &m->elems.data[i]);
  cluster_of(&c, "");
  for (int r = 0; r < nr; r++) {   /* cluster_of may grow c.cl: take the index first */
    if (!c.show_rel[r]) continue;
    int k = cluster_of(&c, m->rels.data[r].owner);
    vec_push(&c.cl.data[k].rels, r);
  }
  for (int v = 0; v < nv; v++) {
    if (!c.show_var[v] || var_rep(m, v) != v) continue;
    int k = cluster_of(&c, var_owner(m->vars.data[v].name));
    vec_push(&c.cl.data[k].vars, v);
  }

  static const char *const kinds[] = {"static", "steady", "transient"};
  fputs("digraph \"", out);
  dot_escape(out, m->task ? m->task->name : "model");
  fputs("\" {\n  rankdir=LR; newrank=true; nodesep=0.25; ranksep=0.45;\n"
        "  node [fontname=\"Helvetica\", fontsize=10, margin=\"0.06,0.03\"];\n"
        "  edge [color=\"#505050\", arrowsize=0.7, fontname=\"Helvetica\"];\n  graph [fontname=\"Helvetica\", fontsize=10, labelloc=b, label=\"", out);
  if (m->task) {
    dot_escape(out, xprintf("task %s on %s (%s)%s", m->task->name, m->task->on.name, kinds[m->kind],
                            c.o ? "" : ": all relations, before planning"));
    fputs(c.o ? "\\ngreen: given   yellow, double border: find   red: algebraic loop, thick: tear variable"
              : "\\ngreen: given   yellow, double border: find", out);
    if (m->kind == TASK_TRANSIENT) fputs("   blue: state", out);
  }
  fputs("\"];\n", out);
  dot_cluster(&c, out, 0, 2);
  for (int r = 0; r < nr; r++) {
    if (!c.show_rel[r]) continue;
    bool loop = c.o && c.o->loop_of_rel[r];
    const char *red = loop ? " [color=\"#c00000\"]" : "";
    RelVars *rv = &g->rv[r];
    for (int i = 0; i < rv->n; i++) {
      int v = rv->occ[i].var;
      if (!c.o) fprintf(out, "  v%d -> r%d [dir=none%s];\n", v, r, rv->occ[i].solvable ? "" : ", style=dotted");
      else if (c.o->by[v] == r) fprintf(out, "  r%d -> v%d [penwidth=1.6%s];\n", r, v, loop ? ", color=\"#c00000\"" : "");
      else fprintf(out, "  v%d -> r%d%s;\n", v, r, red);
    }
    /* a method with subtasks hands their inputs over and takes their outputs back */
    FRel *rel = &m->rels.data[r];
    for (int k = 0; c.o && k < rel->meth->nsubs; k++) {
      for (int j = 0; j < rel->meth->subs[k].nins; j++)
        fprintf(out, "  r%d -> v%d [style=dashed, label=\"subtask\", fontsize=8];\n", r, var_rep(m, rel->meth->subs[k].ins[j]));
      for (int j = 0; j < rel->meth->subs[k].nouts; j++)
        fprintf(out, "  v%d -> r%d [style=dashed];\n", var_rep(m, rel->meth->subs[k].outs[j]), r);
    }
  }
  for (int v = 0; v < nv; v++) {
    FVar *fv = &m->vars.data[v];
    if (var_rep(m, v) != v || fv->der < 0 || m->kind != TASK_TRANSIENT || !c.show_var[v] || !c.input[v]) continue;
    fprintf(out, "  v%d -> v%d [style=dashed, color=\"#3060c0\", label=\"integrated\", fontsize=8, constraint=false];\n",
            var_rep(m, fv->der), v);
  }
  fputs("}\n", out);
}
