/*
 * view.c — `nutc view`: one self-contained HTML page of every task of a
 * file (view.h).  The page's script (compiler/view/page.js) draws what this
 * file hands it as JSON:
 *
 *   schemes   one per class the tasks are on: its variables, its relations
 *             (owner, text, file:line and the source line), its instances
 *             (class, ports with their sides), and its levels: the block
 *             scheme of every subsystem (its components as blocks, its own
 *             relations, the variables passed between them) and the
 *             oriented graph of every element (its relations and
 *             variables), each laid out by Graphviz;
 *   tasks     per task: which relation computes each variable (the plan's
 *             orientation, orient.c), the relations used, the loops and
 *             tears, the multi-port forms (forms.c), the steps in order
 *             with what each reads and computes (the page follows them back
 *             for "why"), the results when run.
 *
 * One layout serves every task of a class: a level is laid out once, its
 * edges without direction, and the page puts the arrowheads where the
 * task's plan computes each variable.  So switching tasks keeps the
 * picture and shows what turned.  A level with more than FOLD members is
 * folded into groups of consecutive members (a 10^4-component ladder:
 * 100 groups of 100), each a level of its own; levels of the same shape
 * (the groups of a ladder, the 10^4 segments' oriented graphs) are laid out
 * once; the layout has no text in it, only sizes, so that shapes compare
 * equal.  All layouts go to one `dot -Tplain` run, within a budget of
 * nodes: levels beyond it are listed, not drawn.
 */
#include "view.h"

#include "build.h"
#include "explain.h"
#include "unitcheck.h"
#include "units.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

enum { FOLD = 100, FOLD_OVER = 150, LAYOUT_BUDGET = 12000, GZIP_OVER = 2000000 };   /* groups of a folded level, members that fold it; nodes
                                                                 laid out in all; data bytes that the page holds gzipped */

/* ---- JSON --------------------------------------------------------------------------------- */
static void jstr(Buf *b, const char *s) {
  buf_putc(b, '"');
  for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; p++) {
    if (*p == '"' || *p == '\\') { buf_putc(b, '\\'); buf_putc(b, (char)*p); }
    else if (*p == '\n') buf_puts(b, "\\n");
    else if (*p == '\t') buf_puts(b, "\\t");
    else if (*p < 0x20 || *p == '<' || *p == '>' || *p == '&') buf_printf(b, "\\u%04x", *p);   /* safe inside <script> */
    else buf_putc(b, (char)*p);
  }
  buf_putc(b, '"');
}

static void jints(Buf *b, const int *v, int n) {
  buf_putc(b, '[');
  for (int i = 0; i < n; i++) buf_printf(b, "%s%d", i ? "," : "", v[i]);
  buf_putc(b, ']');
}

/* ---- the scheme of one class: variables, relations, instances ---------------------------------- */
typedef struct VRel {
  const char *key, *owner, *text, *where, *src;
  IntVec vars;      /* scheme variables */
  int kind;         /* 0 equation, 1 method */
} VRel;

typedef struct VPort { const char *name; int side; int a, b; } VPort;

typedef struct VInst {
  const char *path, *name, *cls;
  int parent;
  IntVec kids, rels;        /* child instances, own relations */
  VPort *ports; int nports; /* an element's ports, or none */
} VInst;

typedef struct VUnit { char type; int ref; } VUnit;   /* b instance, r relation, g group level, v variable */
typedef struct VEdge { int a, b, var, pa, pb; } VEdge; /* units, variable, ports (-1: none) */

typedef struct Level {
  const char *title;
  int inst, parent;         /* the instance it shows; the level above (-1: the top) */
  bool leaf;                /* only relations: variables are nodes (an oriented graph) */
  VEC(VUnit) units;
  VEC(VEdge) edges;
  IntVec unit_of;           /* pairs: relation, unit */
  int layout;               /* index into Scheme.layouts, -1: not laid out */
} Level;

typedef struct Scheme {
  const char *root;
  Class *cls;
  VEC(VRel) rels; HashMap rel_by_key;
  VEC(const char *) vars; HashMap var_by_name;
  VEC(const char *) units;  /* declared unit of each variable, or NULL */
  IntVec prod_first;        /* per variable: the relation computing it in the first task, -1 */
  VEC(bool) external;       /* given or found in some task */
  VEC(VInst) insts; HashMap inst_by_path;
  VEC(Level) levels;
  VEC(const char *) layouts;   /* the JSON of each layout */
  VEC(const char *) strs; HashMap str_index;   /* the page's table of repeated strings */
} Scheme;

/* The index of s in the scheme's string table (source lines, file:line and
 * class names repeat once per instance of a class). */
static int str_id(Scheme *sc, const char *s) {
  if (!s) return -1;
  intptr_t k = (intptr_t)hashmap_get(&sc->str_index, s);
  if (k) return (int)k - 1;
  vec_push(&sc->strs, s);
  hashmap_put(&sc->str_index, s, (void *)(intptr_t)sc->strs.len);
  return sc->strs.len - 1;
}

static int scheme_var(Scheme *s, const char *name) {
  intptr_t k = (intptr_t)hashmap_get(&s->var_by_name, name);
  if (k) return (int)k - 1;
  vec_push(&s->vars, name);
  vec_push(&s->units, NULL);
  vec_push(&s->prod_first, -1);
  vec_push(&s->external, false);
  hashmap_put(&s->var_by_name, name, (void *)(intptr_t)s->vars.len);
  return s->vars.len - 1;
}

/* The text of a source line (for the plan beside its steps). */
typedef struct LineIndex { const char **start; int n; } LineIndex;
static HashMap lines_of_file;   /* path → LineIndex: a file of 10^4 relations is scanned once */

static const char *line_text(Pos p) {
  if (!p.file || p.line < 1) return "";
  LineIndex *ix = hashmap_get(&lines_of_file, pos_file(p)->path);
  if (!ix) {
    ix = xalloc(sizeof *ix);
    int n = 1;
    for (const char *q = pos_file(p)->text; *q; q++) n += *q == '\n';
    ix->start = xalloc(sizeof(char *) * (size_t)(n + 1));
    ix->start[ix->n++] = pos_file(p)->text;
    for (const char *q = pos_file(p)->text; *q; q++)
      if (*q == '\n') ix->start[ix->n++] = q + 1;
    hashmap_put(&lines_of_file, pos_file(p)->path, ix);
  }
  if (p.line > ix->n) return "";
  const char *t = ix->start[p.line - 1];
  const char *e = strchr(t, '\n');
  while (*t == ' ' || *t == '\t') t++;
  return xstrndup(t, e ? (size_t)(e - t) : strlen(t));
}

static const char *short_where(Pos p) {
  if (!p.file) return "";
  const char *slash = strrchr(pos_file(p)->path, '/');
  return xprintf("%s:%d", slash ? slash + 1 : pos_file(p)->path, p.line);
}

static int inst_of(Scheme *s, const char *path);

static int inst_new(Scheme *s, const char *path, int parent) {
  VInst in = {0};
  in.path = xstrdup(path);
  const char *dot = strrchr(path, '.');
  in.name = dot ? dot + 1 : in.path;
  in.parent = parent;
  vec_push(&s->insts, in);
  int id = s->insts.len - 1;
  hashmap_put(&s->inst_by_path, s->insts.data[id].path, (void *)(intptr_t)(id + 1));
  if (parent >= 0) vec_push(&s->insts.data[parent].kids, id);
  return id;
}

static int inst_of(Scheme *s, const char *path) {
  intptr_t k = (intptr_t)hashmap_get(&s->inst_by_path, path);
  if (k) return (int)k - 1;
  int parent = -1;
  if (*path) {
    const char *dot = strrchr(path, '.');
    parent = inst_of(s, dot ? xstrndup(path, (size_t)(dot - path)) : "");
  }
  return inst_new(s, path, parent);
}

/* A relation of a task's model as one of the scheme's: by its instance, place
 * and text, and which of the relations of that place it is (a `for` makes
 * many of one line), so that the tasks of a class share their relations. */
static int scheme_rel(Scheme *s, Model *m, Graph *g, int r, HashMap *seen) {
  FRel *rel = &m->rels.data[r];
  const char *base = xprintf("%s|%s:%d:%d|%s", rel->owner, rel->pos.file ? pos_file(rel->pos)->path : "", rel->pos.line,
                             rel->pos.col, rel->text ? rel->text : "");
  intptr_t nth = (intptr_t)hashmap_get(seen, base);
  hashmap_put(seen, base, (void *)(nth + 1));
  const char *key = nth ? xprintf("%s|%ld", base, (long)nth) : base;
  intptr_t k = (intptr_t)hashmap_get(&s->rel_by_key, key);
  if (k) return (int)k - 1;
  VRel vr = {0};
  vr.key = key;
  vr.owner = rel->owner;
  vr.text = rel->text ? rel->text : "";
  vr.where = short_where(rel->pos);
  vr.src = line_text(rel->pos);
  vr.kind = rel->kind == REL_METHOD;
  for (int i = 0; i < g->rv[r].n; i++) vec_push(&vr.vars, scheme_var(s, m->vars.data[g->rv[r].occ[i].var].name));
  vec_push(&s->rels, vr);
  int id = s->rels.len - 1;
  hashmap_put(&s->rel_by_key, key, (void *)(intptr_t)(id + 1));
  int in = inst_of(s, rel->owner);
  vec_push(&s->insts.data[in].rels, id);
  return id;
}

/* The class of an instance path, by the declarations from the root class
 * (components and their supers); NULL when it cannot be followed. */
static HashMap vars_of_class;   /* class name → HashMap of its own var members (a class may have 10^4) */

static const Member *member_in(Program *prog, Class *c, const char *name, int depth) {
  if (!c || depth > 32) return NULL;
  HashMap *own = hashmap_get(&vars_of_class, c->name);
  if (!own) {
    own = xalloc(sizeof *own);
    for (int i = 0; i < c->nmembers; i++)
      if (c->members[i]->kind == M_VAR && !hashmap_get(own, c->members[i]->name)) hashmap_put(own, c->members[i]->name, c->members[i]);
    hashmap_put(&vars_of_class, c->name, own);
  }
  const Member *mine = hashmap_get(own, name);
  if (mine) return mine;
  for (int i = 0; i < c->nsupers; i++) {
    const Member *mb = member_in(prog, hashmap_get(&prog->class_by_name, c->supers[i].name), name, depth + 1);
    if (mb) return mb;
  }
  return NULL;
}

/* The member a dotted name declares (x, a.b[3].c), following components from cls. */
static const Member *member_of_path(Program *prog, Class *cls, const char *path) {
  const Member *mb = NULL;
  const char *p = path;
  while (cls && *p) {
    size_t n = strcspn(p, ".[");
    mb = member_in(prog, cls, xstrndup(p, n), 0);
    if (!mb) return NULL;
    p += n;
    if (*p == '[') p += strcspn(p, "]") + (p[strcspn(p, "]")] ? 1 : 0);
    if (*p == '.') p++;
    cls = mb->type ? hashmap_get(&prog->class_by_name, mb->type->name) : NULL;
    if (*p && !cls) return NULL;
  }
  return *p ? NULL : mb;
}

/* ---- the tasks ------------------------------------------------------------------------------------ */
typedef struct VTask {
  Task *t;
  Model *m;                 /* its flat model (NULL when it could not be planned) */
  int scheme;
  const char *diag;         /* the error or diagnosis when it could not be planned */
  Buf json;                 /* its data for the page (an object without its closing brace) */
  Buf steps;                /* its steps (a JSON array) */
} VTask;

struct View {
  Program *prog;
  const ViewOpts *o;
  VEC(Scheme *) schemes;
  VEC(VTask) tasks;
};

static Scheme *scheme_for(View *v, Task *t, int *index) {
  for (int i = 0; i < v->schemes.len; i++)
    if (v->schemes.data[i]->root == t->on.name) { *index = i; return v->schemes.data[i]; }
  Scheme *s = xalloc(sizeof *s);
  s->root = t->on.name;
  s->cls = hashmap_get(&v->prog->class_by_name, t->on.name);
  inst_of(s, "");
  vec_push(&v->schemes, s);
  *index = v->schemes.len - 1;
  return s;
}

/* stderr into a temporary file while fn runs, so that a diagnosis can be shown on the page */
typedef struct Captured { int status; const char *text; } Captured;

static Captured capture_stderr(void (*fn)(void *), void *arg) {
  Captured c = {0, ""};
  fflush(stderr);
  FILE *tmp = tmpfile();
  int saved = dup(2);
  if (!tmp || saved < 0) { c.status = nutc_catch(fn, arg); if (saved >= 0) close(saved); if (tmp) fclose(tmp); return c; }
  dup2(fileno(tmp), 2);
  c.status = nutc_catch(fn, arg);
  fflush(stderr);
  dup2(saved, 2);
  close(saved);
  long n = ftell(tmp);
  if (n > 0) {
    char *text = xalloc((size_t)n + 1);
    rewind(tmp);
    size_t got = fread(text, 1, (size_t)n, tmp);
    text[got] = 0;
    c.text = text;
  }
  fclose(tmp);
  return c;
}

typedef struct PlanJob { Program *prog; Task *t; Model *m; Plan *p; } PlanJob;

static void plan_job(void *arg) {
  PlanJob *j = arg;
  j->m = flatten_task(j->prog, j->t);
  units_check_task(j->prog, j->t);
  j->p = plan_task(j->m);
  lindiff_emit(j->p);   /* a linear or frequency task's exact derivatives, as nutc run has them */
}

/* ---- one task's data -------------------------------------------------------------------------------- */
typedef struct TaskCtx {
  Scheme *s;
  Model *m;
  Plan *p;
  Orient *o;
  Buf *b;
  int *svar;                /* model variable → scheme variable */
  int *srel;
  int nsteps;
} TaskCtx;

static int sv(TaskCtx *c, int v) { return c->svar[var_rep(c->m, v)]; }

static void step_vars(TaskCtx *c, Buf *b, int r, int out1, const int *outs, int nouts) {
  /* what a step reads: its relation's variables but those it computes */
  Graph *g = c->o->g;
  buf_puts(b, ",[");
  int k = 0;
  for (int i = 0; r >= 0 && i < g->rv[r].n; i++) {
    int v = g->rv[r].occ[i].var;
    bool out = v == out1;
    for (int j = 0; j < nouts; j++) out |= var_rep(c->m, outs[j]) == v;
    if (!out) buf_printf(b, "%s%d", k++ ? "," : "", sv(c, v));
  }
  buf_putc(b, ']');
}

static void emit_steps(TaskCtx *c, Plan *p, Step **steps, int n, const char *prefix, int depth, int loop);
static const char *given_text(Model *m, int v);

static void emit_step_head(TaskCtx *c, const char *num, int depth, const char *text, const char *how, int rel, int loop) {
  Buf *b = c->b;
  if (c->nsteps++) buf_putc(b, ',');
  buf_putc(b, '[');   /* n, d(epth), L(oop), r(elation), t(ext), h(ow), o(uts), i(ns), tears */
  jstr(b, num);
  buf_printf(b, ",%d,%d,%d,", depth, loop, rel >= 0 ? c->srel[rel] : -1);
  jstr(b, text);
  buf_putc(b, ',');
  jstr(b, how);
}

static void emit_step(TaskCtx *c, Plan *p, Step *s, const char *num, int depth, int loop) {
  Model *m = c->m;
  Buf *b = c->b, e = {0};
  switch (s->kind) {
  case ST_ASSIGN:
    if (s->rel < 0 && m->vars.data[var_rep(m, s->var)].given && s->how && strcmp(s->how, "given") == 0)
      buf_puts(&e, given_text(m, var_rep(m, s->var)));
    else if (s->expr) pp_expr(m, &e, s->expr);
    emit_step_head(c, num, depth, xprintf("%s %s %s", m->vars.data[var_rep(m, s->var)].name, s->rel < 0 ? "=" : ":=", e.data ? e.data : "?"),
                   s->how ? s->how : s->rel < 0 ? "known" : "symbolic", s->rel, loop);
    buf_printf(b, ",[%d]", sv(c, s->var));
    step_vars(c, b, s->rel, var_rep(m, s->var), NULL, 0);
    buf_putc(b, ']');
    break;
  case ST_SOLVE1:
    emit_step_head(c, num, depth, xprintf("%s: solved numerically (Newton, one unknown)", m->vars.data[var_rep(m, s->var)].name),
                   "numeric", s->rel, loop);
    buf_printf(b, ",[%d]", sv(c, s->var));
    step_vars(c, b, s->rel, var_rep(m, s->var), NULL, 0);
    buf_putc(b, ']');
    break;
  case ST_METHOD: {
    FMethod *mt = m->rels.data[s->rel].meth;
    Buf t = {0};
    for (int i = 0; i < mt->nouts; i++) buf_printf(&t, "%s%s", i ? ", " : "", m->vars.data[var_rep(m, mt->outs[i])].name);
    buf_printf(&t, " := %s(", mt->fn);
    for (int i = 0; i < mt->nins; i++) { if (i) buf_puts(&t, ", "); pp_expr(m, &t, mt->ins[i]); }
    buf_putc(&t, ')');
    emit_step_head(c, num, depth, t.data, "method", s->rel, loop);
    free(t.data);
    buf_puts(b, ",[");
    for (int i = 0; i < mt->nouts; i++) buf_printf(b, "%s%d", i ? "," : "", sv(c, mt->outs[i]));
    buf_putc(b, ']');
    step_vars(c, b, s->rel, -1, mt->outs, mt->nouts);
    buf_putc(b, ']');
    for (int k = 0; k < s->nsubplans; k++) {
      Plan *sp = p->subplans.data[s->subplans[k]];
      emit_steps(c, sp, sp->steps.data, sp->steps.len, xprintf("%ss%d.", num, k + 1), depth + 1, loop);
    }
    break;
  }
  case ST_LOOP: {
    Loop *L = s->loop;
    Buf t = {0};
    buf_printf(&t, "loop %d over %d unknown%s: %s on %d tear%s (", L->id, L->nvars, L->nvars == 1 ? "" : "s", L->solver,
               L->ntears, L->ntears == 1 ? "" : "s");
    for (int i = 0; i < L->ntears && i < 12; i++) buf_printf(&t, "%s%s", i ? ", " : "", m->vars.data[var_rep(m, L->tears[i])].name);
    buf_puts(&t, L->ntears > 12 ? ", ...)" : ")");
    emit_step_head(c, num, depth, t.data, "loop", -1, L->id);
    free(t.data);
    buf_puts(b, ",[");
    for (int i = 0; i < L->nvars; i++) buf_printf(b, "%s%d", i ? "," : "", sv(c, L->vars[i]));
    buf_puts(b, "],[");   /* what the loop reads from outside it */
    int k = 0;
    Graph *g = c->o->g;
    for (int i = 0; i < L->nresid; i++)
      for (int j = 0; j < g->rv[L->resid[i]].n; j++) {
        int v = g->rv[L->resid[i]].occ[j].var;
        if (!c->o->loop_of_var[v]) buf_printf(b, "%s%d", k++ ? "," : "", sv(c, v));
      }
    buf_printf(b, "],");
    int tears[64], nt = 0;
    for (int i = 0; i < L->ntears && nt < 64; i++) tears[nt++] = sv(c, L->tears[i]);
    jints(b, tears, nt);
    buf_putc(b, ']');
    emit_steps(c, p, L->inner, L->ninner, num, depth + 1, L->id);
    for (int i = 0; i < L->nresid; i++) {
      emit_step_head(c, xprintf("%s%d.", num, L->ninner + i + 1), depth + 1,
                     L->resid_var[i] >= 0 ? xprintf("residual: %s - %s(...)", m->vars.data[var_rep(m, L->resid_var[i])].name,
                                                    m->rels.data[L->resid[i]].meth->fn)
                                          : "residual, iterated to zero",
                     "residual", L->resid[i], L->id);
      buf_puts(b, ",[],[]]");
    }
    break;
  }
  }
  free(e.data);
}

static void emit_steps(TaskCtx *c, Plan *p, Step **steps, int n, const char *prefix, int depth, int loop) {
  for (int i = 0; i < n; i++) emit_step(c, p, steps[i], xprintf("%s%d.", prefix, i + 1), depth, loop);
}

static const char *kind_name(Model *m) {
  static const char *const kinds[] = {"static", "steady", "transient"};
  if (m->analysis == AN_LINEAR) return "linear";
  if (m->analysis == AN_FREQUENCY) return "frequency";
  return kinds[m->kind];
}

/* The value a given has, as the task wrote it. */
static const char *given_text(Model *m, int v) {
  const FExpr *e = m->vars.data[v].given;
  if (!e) return "";
  Buf b = {0};
  if (e->kind == FX_PARAM && m->sweep_param == e->id) {
    buf_puts(&b, "sweep(");
    buf_number(&b, m->sweep_a); buf_puts(&b, ", "); buf_number(&b, m->sweep_b);
    buf_printf(&b, ", %d)", m->sweep_n);
  } else if (e->kind == FX_PARAM && m->params.data[e->id].is_num) {
    buf_number(&b, m->params.data[e->id].num);
  } else {
    pp_expr(m, &b, e);
  }
  const char *s = xstrdup(b.data ? b.data : "");
  free(b.data);
  return s;
}

static void task_json(View *v, VTask *vt, Scheme *s, Model *m, Plan *p, Buf *b) {
  Orient *o = plan_orient(p);
  Graph *g = o->g;
  TaskCtx c = {s, m, p, o, b, NULL, NULL, 0};
  c.svar = xalloc(sizeof(int) * (size_t)(m->vars.len + 1));
  for (int x = 0; x < m->vars.len; x++)
    c.svar[x] = var_rep(m, x) == x ? scheme_var(s, m->vars.data[x].name) : -1;
  for (int x = 0; x < m->vars.len; x++)
    if (c.svar[x] < 0) c.svar[x] = c.svar[var_rep(m, x)];
  c.srel = xalloc(sizeof(int) * (size_t)(m->rels.len + 1));
  HashMap seen = {0};
  for (int r = 0; r < m->rels.len; r++) c.srel[r] = scheme_rel(s, m, g, r, &seen);
  for (int x = 0; x < m->vars.len; x++) {   /* declared units, for the plots' axes */
    int k = c.svar[x];
    if (var_rep(m, x) != x || s->units.data[k]) continue;
    const Member *mb = member_of_path(v->prog, s->cls, m->vars.data[x].name);
    if (mb && mb->unit.unit) s->units.data[k] = mb->unit.unit->text;
  }
  int nv = s->vars.len;
  int *prod = xalloc(sizeof(int) * (size_t)(nv + 1));
  for (int k = 0; k < nv; k++) prod[k] = -1;
  buf_puts(b, "{\"name\":");
  jstr(b, vt->t->name);
  buf_printf(b, ",\"scheme\":%d,\"kind\":", vt->scheme);
  jstr(b, kind_name(m));
  buf_puts(b, ",\"doc\":");
  jstr(b, vt->t->doc);
  buf_puts(b, ",\"where\":");
  jstr(b, short_where(vt->t->pos));
  /* the orientation: per scheme variable the relation computing it (a state: its derivative's) */
  buf_puts(b, ",\"given\":[");
  int k = 0;
  for (int x = 0; x < m->vars.len; x++) {
    if (var_rep(m, x) != x) continue;
    int r = o->by[x];
    if (o->state[x] && m->vars.data[x].der >= 0) r = o->by[var_rep(m, m->vars.data[x].der)];
    if (r >= 0) prod[c.svar[x]] = c.srel[r];
    if (r >= 0 && s->prod_first.data[c.svar[x]] < 0) s->prod_first.data[c.svar[x]] = c.srel[r];
    if (!m->vars.data[x].given || !o->input[x]) continue;
    s->external.data[c.svar[x]] = true;
    buf_printf(b, "%s[%d,", k++ ? "," : "", c.svar[x]);
    jstr(b, given_text(m, x));
    buf_putc(b, ']');
  }
  buf_puts(b, "],\"find\":[");
  for (int i = 0; i < m->nfinds; i++) {
    s->external.data[sv(&c, m->finds[i])] = true;
    buf_printf(b, "%s%d", i ? "," : "", sv(&c, m->finds[i]));
  }
  buf_puts(b, "],\"prod\":");
  jints(b, prod, nv);
  buf_puts(b, ",\"states\":[");
  for (int i = 0; i < p->nstates; i++) buf_printf(b, "%s%d", i ? "," : "", sv(&c, p->states[i]));
  buf_puts(b, "],\"inputs\":[");
  k = 0;
  for (int x = 0; x < m->vars.len; x++)
    if (var_rep(m, x) == x && o->input[x]) buf_printf(b, "%s%d", k++ ? "," : "", c.svar[x]);
  buf_puts(b, "],\"used\":[");
  k = 0;
  for (int r = 0; r < m->rels.len; r++)
    if (o->rel_used[r]) buf_printf(b, "%s%d", k++ ? "," : "", c.srel[r]);
  buf_puts(b, "],\"loops\":[");   /* pairs: relation, loop */
  k = 0;
  for (int r = 0; r < m->rels.len; r++)
    if (o->loop_of_rel[r]) buf_printf(b, "%s%d,%d", k++ ? "," : "", c.srel[r], o->loop_of_rel[r]);
  buf_puts(b, "],\"tears\":[");
  k = 0;
  for (int x = 0; x < m->vars.len; x++)
    if (var_rep(m, x) == x && o->tear[x]) buf_printf(b, "%s%d", k++ ? "," : "", c.svar[x]);
  buf_puts(b, "],\"forms\":{");
  k = 0;
  for (int i = 0; i < m->elems.len; i++) {
    Elem *el = &m->elems.data[i];
    const char *form = elem_form(o, el);
    int in = inst_of(s, el->path);
    VInst *vi = &s->insts.data[in];
    vi->cls = el->cls;
    if (!vi->ports) {   /* the ports and their sides, from the first task */
      PortInfo pi[8];
      elem_port_kinds(o, el, pi);
      vi->ports = xalloc(sizeof(VPort) * (size_t)el->nports);
      vi->nports = el->nports;
      for (int j = 0; j < el->nports; j++)
        vi->ports[j] = (VPort){el->ports[j].name, pi[j].side, sv(&c, el->ports[j].vars[0]), sv(&c, el->ports[j].vars[1])};
    }
    if (!form) continue;
    if (k++) buf_putc(b, ',');
    jstr(b, el->path);
    buf_putc(b, ':');
    jstr(b, form);
  }
  buf_puts(b, "},\"plots\":[");
  for (int i = 0; i < m->nplots; i++) buf_printf(b, "%s%d", i ? "," : "", sv(&c, m->finds[m->plots[i]]));
  buf_printf(b, "],\"t0\":%.17g,\"t1\":%.17g", m->t0, m->t1);
  c.b = &vt->steps;   /* apart: a big model's page reads them after drawing its top level */
  buf_putc(c.b, '[');
  emit_steps(&c, p, p->steps.data, p->steps.len, "", 0, 0);
  buf_putc(c.b, ']');
}

/* ---- results: a CSV into the page, at most MAXROWS rows ------------------------------------------------ */
enum { MAXROWS = 4000 };

/* A file's text (arena memory), or NULL when it cannot be read. */
static const char *read_text(const char *path) {
  SrcFile *f = srcfile_read(path);
  return f ? f->text : NULL;
}

/* The CSV as {"cols": [...], "units": [...], "data": [[column]...]}; every
 * row a number in every column, else an error at the file's line and column. */
/* The variable of m a column of its results names (a find as written, or an
 * alias of it), as its representative; -1 when none. */
static int column_var(Model *m, HashMap *names, const char *col) {
  if (!names->cap)
    for (int v = 0; v < m->vars.len; v++) hashmap_put(names, m->vars.data[v].name, (void *)(intptr_t)(v + 1));
  intptr_t k = (intptr_t)hashmap_get(names, col);
  return k ? var_rep(m, (int)k - 1) : -1;
}

static void csv_json(Scheme *s, Model *m, const char *path, const char *text, Buf *b) {
  SrcFile *sf = srcfile_from_string(path, text);
  HashMap names = {0};
  const char *p = text;
  VEC(const char *) cols = {0};
  const char *eol = strchr(p, '\n');
  size_t hlen = eol ? (size_t)(eol - p) : strlen(p);
  if (hlen && p[hlen - 1] == '\r') hlen--;
  const char *h = xstrndup(p, hlen);
  if (!*h) error_at(pos_at(sf, 1, 1), "the CSV has no header line (the first line names the columns: t,x,...)");
  for (const char *q = h;;) {
    size_t n = strcspn(q, ",");
    const char *name = xstrndup(q, n);
    while (*name == ' ') name++;
    if (!*name) error_at(pos_at(sf, 1, (int)(q - h) + 1), "column %d of the CSV has no name", cols.len + 1);
    if (m && !(cols.len == 0 && strcmp(name, "t") == 0 && m->kind == TASK_TRANSIENT) && column_var(m, &names, name) < 0) {
      Buf want = {0};
      if (m->kind == TASK_TRANSIENT) buf_puts(&want, "t");
      for (int i = 0; i < m->nfinds; i++) buf_printf(&want, "%s%s", want.len ? "," : "", m->find_names[i]);
      error_at(pos_at(sf, 1, (int)(q - h) + 1), "column '%s' of the CSV is not a variable of task '%s' (its results have the columns %s%s)",
               name, m->task->name, m->sweep_param >= 0 ? "of the swept variable and " : "", want.data ? want.data : "");
    }
    vec_push(&cols, name);
    if (!q[n]) break;
    q += n + 1;
  }
  int nc = cols.len;
  if (m && m->kind == TASK_TRANSIENT && strcmp(cols.data[0], "t") != 0)
    error_at(pos_at(sf, 1, 1), "the CSV's first column is '%s', but the results of the transient '%s' begin with the time t",
             cols.data[0], m->task->name);
  VEC(double) vals = {0};
  int nrows = 0, line = 1;
  for (p = eol ? eol + 1 : p + hlen; *p; line++) {
    const char *e = strchr(p, '\n');
    const char *end = e ? e : p + strlen(p);
    if (end > p && end[-1] == '\r') end--;
    if (end == p) { p = e ? e + 1 : end; continue; }
    const char *q = p;
    for (int j = 0; j < nc; j++) {
      char *stop;
      errno = 0;
      double x = strtod(q, &stop);
      if (stop == q || (stop < end && *stop != ',') || (j == nc - 1 && stop != end) || (j < nc - 1 && stop >= end))
        error_at(pos_at(sf, line + 1, (int)(q - p) + 1),
                 "row %d of the CSV does not have %d numbers, one for each column of its header (%s ...)", nrows + 1, nc, cols.data[0]);
      vec_push(&vals, x);
      q = stop + 1;
    }
    nrows++;
    p = e ? e + 1 : end;
  }
  if (!nrows) error_at(pos_at(sf, 1, 1), "the CSV has a header but no rows");
  int stride = nrows > MAXROWS ? (nrows + MAXROWS - 1) / MAXROWS : 1;
  buf_puts(b, "{\"file\":");
  jstr(b, path);
  buf_printf(b, ",\"rows\":%d,\"stride\":%d,\"cols\":[", nrows, stride);
  for (int j = 0; j < nc; j++) { if (j) buf_putc(b, ','); jstr(b, cols.data[j]); }
  buf_puts(b, "],\"units\":[");
  for (int j = 0; j < nc; j++) {
    int v = m ? column_var(m, &names, cols.data[j]) : -1;
    intptr_t k = s ? (intptr_t)hashmap_get(&s->var_by_name, v >= 0 ? m->vars.data[v].name : cols.data[j]) : 0;
    const char *u = k ? s->units.data[k - 1] : NULL;
    if (!u && j == 0 && strcmp(cols.data[0], "t") == 0) u = "s";
    if (j) buf_putc(b, ',');
    if (u) jstr(b, u); else buf_puts(b, "null");
  }
  buf_puts(b, "],\"data\":[");
  for (int j = 0; j < nc; j++) {
    buf_puts(b, j ? ",[" : "[");
    bool first = true;
    for (int i = 0; i < nrows; i++) {
      if (i % stride && i != nrows - 1) continue;
      double x = vals.data[(size_t)i * (size_t)nc + (size_t)j];
      if (!first) buf_putc(b, ',');
      first = false;
      if (isfinite(x)) buf_printf(b, "%.10g", x); else buf_puts(b, "null");
    }
    buf_putc(b, ']');
  }
  buf_puts(b, "]}");
}

/* Builds and runs the plan as `nutc run` does, the CSV into a temporary file. */
static void run_results(Scheme *s, Plan *p, char **extra, int nextra, Buf *b) {
  const char *tmp = getenv("TMPDIR");
  char *path = xprintf("%s/nutc-view-XXXXXX", tmp && *tmp ? tmp : "/tmp");
  int fd = mkstemp(path);
  if (fd < 0) error_plain("cannot make a temporary file: %s", strerror(errno));
  close(fd);
  char **args = xalloc(sizeof(char *) * (size_t)(nextra + 3));
  int n = 0;
  for (int i = 0; i < nextra; i++) args[n++] = extra[i];
  args[n++] = "-o";
  args[n++] = path;
  int status = run_simulator(p, args, n);
  const char *text = status == 0 ? read_text(path) : NULL;
  unlink(path);
  if (!text) { buf_printf(b, "{\"error\":\"the simulator stopped with status %d (its message is on the terminal)\"}", status); return; }
  csv_json(s, p->m, xprintf("%s.csv", p->m->task->name), text, b);
}

/* ---- levels: block schemes and oriented graphs ------------------------------------------------------ */
typedef struct LevelCtx {
  Scheme *s;
  int *unit_of;             /* per scheme relation: unit at the level being built, -1 */
  int *count_in, *total;          /* per variable: relations of the level holding it, of the scheme */
  IntVec *holders;
} LevelCtx;

static void collect_rels(Scheme *s, int in, IntVec *out) {
  VInst *vi = &s->insts.data[in];
  for (int i = 0; i < vi->rels.len; i++) vec_push(out, vi->rels.data[i]);
  for (int i = 0; i < vi->kids.len; i++) collect_rels(s, vi->kids.data[i], out);
}

/* The members of a level: child instances holding relations, then its own relations. */
typedef struct Item { char type; int ref; } Item;

static int build_level(LevelCtx *c, Item *items, int n, int inst, int parent, const char *title);

static int port_of(Scheme *s, VUnit u, int var) {
  if (u.type != 'b') return -1;
  VInst *vi = &s->insts.data[u.ref];
  for (int k = 0; k < vi->nports; k++)
    if (vi->ports[k].a == var || vi->ports[k].b == var) return k;
  return -1;
}

static void add_edge(LevelCtx *c, Level *L, int a, int b, int var) {
  /* tail: the unit that computes var in the first task, where there is one */
  Scheme *s = c->s;
  int pr = s->prod_first.data[var];
  if (pr >= 0 && c->unit_of[pr] == b) { int t = a; a = b; b = t; }
  VEdge e = {a, b, var, port_of(s, L->units.data[a], var), port_of(s, L->units.data[b], var)};
  vec_push(&L->edges, e);
}

static int build_level(LevelCtx *c, Item *items, int n, int inst, int parent, const char *title) {
  Scheme *s = c->s;
  Level L0 = {0};
  L0.title = title;
  L0.inst = inst;
  L0.parent = parent;
  L0.layout = -1;
  vec_push(&s->levels, L0);
  int id = s->levels.len - 1;
  if (n > FOLD_OVER) {   /* at most FOLD groups of consecutive members, each a level of its own */
    int size = (n + FOLD - 1) / FOLD < FOLD ? FOLD : (n + FOLD - 1) / FOLD;   /* groups of 100, at most 100 of them */
    Item *groups = xalloc(sizeof(Item) * (size_t)(n / size + 2));
    int ng = 0;
    for (int i = 0; i < n; i += size) {
      int m = n - i < size ? n - i : size;
      /* blocks by their names (seg[1] … seg[100]), relations by their places among the
         level's (a `for` writes them all with one text) */
      int nb = 0;
      while (nb < n && items[nb].type == 'b') nb++;
      const char *first = items[i].type == 'b' ? s->insts.data[items[i].ref].name : xprintf("relation %d", i - nb + 1);
      const char *last = items[i + m - 1].type == 'b' ? s->insts.data[items[i + m - 1].ref].name : xprintf("%d", i + m - nb);
      const char *gt = xprintf("%.24s … %.24s (%d)", first, last, m);
      groups[ng++] = (Item){'g', build_level(c, items + i, m, inst, id, gt)};
    }
    items = groups;
    n = ng;
  }
  Level *L = &s->levels.data[id];
  /* units and the relations each holds */
  bool leaf = true;
  for (int i = 0; i < n; i++) {
    VUnit u = {items[i].type, items[i].ref};
    vec_push(&L->units, u);
    int ui = L->units.len - 1;
    if (u.type == 'r') { vec_push(&L->unit_of, u.ref); vec_push(&L->unit_of, ui); continue; }
    leaf = false;
    IntVec sub = {0};
    if (u.type == 'b') collect_rels(s, u.ref, &sub);
    else {
      Level *G = &s->levels.data[u.ref];
      for (int j = 0; j < G->unit_of.len; j += 2) vec_push(&sub, G->unit_of.data[j]);
    }
    for (int j = 0; j < sub.len; j++) { vec_push(&L->unit_of, sub.data[j]); vec_push(&L->unit_of, ui); }
    xfree(sub.data);
  }
  L->leaf = leaf;
  for (int i = 0; i < L->unit_of.len; i += 2) c->unit_of[L->unit_of.data[i]] = L->unit_of.data[i + 1];
  /* per variable the units holding it */
  IntVec touched = {0};
  int nunits = L->units.len;
  for (int i = 0; i < L->unit_of.len; i += 2) {
    int r = L->unit_of.data[i], u = L->unit_of.data[i + 1];
    VRel *vr = &s->rels.data[r];
    for (int j = 0; j < vr->vars.len; j++) {
      int v = vr->vars.data[j];
      if (!c->count_in[v]) vec_push(&touched, v);
      c->count_in[v]++;
      bool seen = false;
      for (int h = 0; h < c->holders[v].len; h++) seen |= c->holders[v].data[h] == u;
      if (!seen) vec_push(&c->holders[v], u);
    }
  }
  for (int t = 0; t < touched.len; t++) {
    int v = touched.data[t];
    IntVec *H = &c->holders[v];
    bool external = s->external.data[v] || c->count_in[v] < c->total[v];
    if (!leaf && H->len == 2 && !external) add_edge(c, L, H->data[0], H->data[1], v);
    else if (leaf || external || H->len >= 3) {
      VUnit vu = {'v', v};
      vec_push(&L->units, vu);
      int vn = L->units.len - 1;
      for (int h = 0; h < H->len; h++) add_edge(c, L, H->data[h], vn, v);
    }
    H->len = 0;
    c->count_in[v] = 0;
  }
  (void)nunits;
  for (int i = 0; i < L->unit_of.len; i += 2) c->unit_of[L->unit_of.data[i]] = -1;
  xfree(touched.data);

  return id;
}

static void build_levels(Scheme *s, int inst, int parent, LevelCtx *c, const char *title) {
  VInst *vi = &s->insts.data[inst];
  VEC(Item) items = {0};
  for (int i = 0; i < vi->kids.len; i++) vec_push(&items, ((Item){'b', vi->kids.data[i]}));
  for (int i = 0; i < vi->rels.len; i++) vec_push(&items, ((Item){'r', vi->rels.data[i]}));
  int first = s->levels.len;
  build_level(c, items.data, items.len, inst, parent, title);
  int last = s->levels.len;
  /* the instances shown as blocks open into levels of their own */
  for (int l = first; l < last; l++)
    for (int u = 0; u < s->levels.data[l].units.len; u++) {
      VUnit un = s->levels.data[l].units.data[u];
      if (un.type == 'b') build_levels(s, un.ref, l, c, s->insts.data[un.ref].path);
    }
}

/* ---- layout by Graphviz ---------------------------------------------------------------------------------- */
static double round_up(double x, double q) { return ceil(x / q - 1e-9) * q; }

static const char *unit_label(Scheme *s, VUnit u) {
  switch (u.type) {
  case 'b': { VInst *vi = &s->insts.data[u.ref]; return vi->cls ? xprintf("%s: %s", vi->name, vi->cls) : vi->name; }
  case 'r': return s->rels.data[u.ref].text;
  case 'g': return s->levels.data[u.ref].title;
  default: return s->vars.data[u.ref];
  }
}

/* The DOT of a level: sizes only, no text (so that levels of one shape share a layout). */
static const char *level_dot(Scheme *s, Level *L, int *nodes) {
  Buf b = {0};
  buf_puts(&b, "digraph L {\n rankdir=LR; nodesep=0.25; ranksep=0.55;\n node [fixedsize=true, label=\"\", shape=box];\n edge [dir=none];\n");
  for (int i = 0; i < L->units.len; i++) {
    VUnit u = L->units.data[i];
    const char *label = unit_label(s, u);
    int len = (int)strlen(label);
    if (u.type == 'r' && len > (L->leaf ? 44 : 32)) len = L->leaf ? 44 : 32;
    double w, h = 0.42;
    if (u.type == 'v') { w = round_up(0.3 + 0.075 * len, 0.25); h = 0.32; }
    else if (u.type == 'r') w = round_up(0.3 + 0.07 * len, 0.25);
    else w = round_up(0.5 + 0.085 * (len < 14 ? 14 : len), 0.25), h = 0.62;
    if (u.type == 'b' && s->insts.data[u.ref].nports) {
      VInst *vi = &s->insts.data[u.ref];
      int nl = 0, nr = 0;
      Buf lf = {0}, rf = {0};
      for (int k = 0; k < vi->nports; k++) {
        Buf *f = vi->ports[k].side ? &rf : &lf;
        buf_printf(f, "%s<p%d>", (vi->ports[k].side ? nr++ : nl++) ? "|" : "", k);
      }
      int most = nl > nr ? nl : nr;
      if (h < 0.3 * most) h = round_up(0.3 * most, 0.1);
      buf_printf(&b, " n%d [shape=record, width=%.2f, height=%.2f, label=\"{{%s}|<c>|{%s}}\"];\n", i, w + 0.6, h,
                 lf.data ? lf.data : "", rf.data ? rf.data : "");
      free(lf.data); free(rf.data);
    } else {
      buf_printf(&b, " n%d [%swidth=%.2f, height=%.2f];\n", i, u.type == 'v' ? "shape=ellipse, " : "", w, h);
    }
  }
  for (int i = 0; i < L->edges.len; i++) {
    VEdge *e = &L->edges.data[i];
    buf_printf(&b, " n%d", e->a);
    if (e->pa >= 0) buf_printf(&b, ":p%d:%s", e->pa, s->insts.data[L->units.data[e->a].ref].ports[e->pa].side ? "e" : "w");
    buf_printf(&b, " -> n%d", e->b);
    if (e->pb >= 0) buf_printf(&b, ":p%d:%s", e->pb, s->insts.data[L->units.data[e->b].ref].ports[e->pb].side ? "e" : "w");
    buf_puts(&b, ";\n");
  }
  buf_puts(&b, "}\n");
  *nodes = L->units.len;
  const char *dot = xstrdup(b.data);
  free(b.data);
  return dot;
}

/* One plain-format graph ("graph ... stop") as the page's layout JSON:
 * {"w","h","n":[[x,y,w,h]...],"e":[[x0,y0,x1,y1,...]...]} in points, y down,
 * the edges in the order the DOT gave them (matched by tail and head). */
static const char *plain_to_json(const char **cursor, int nunits, int nedges, const int *tails, const int *heads) {
  const char *p = *cursor;
  double scale = 1, W = 0, H = 0;
  double *nx = xalloc(sizeof(double) * 4 * (size_t)(nunits + 1));
  char **edge_json = xalloc(sizeof(char *) * (size_t)(nedges + 1));
  bool *taken = xalloc((size_t)nedges + 1);
  while (*p) {
    const char *e = strchr(p, '\n');
    size_t n = e ? (size_t)(e - p) : strlen(p);
    char *line = xstrndup(p, n);
    p = e ? e + 1 : p + n;
    if (strncmp(line, "stop", 4) == 0) break;
    if (sscanf(line, "graph %lf %lf %lf", &scale, &W, &H) == 3) continue;
    int a, b2;
    double x, y, w, h;
    if (sscanf(line, "node n%d %lf %lf %lf %lf", &a, &x, &y, &w, &h) == 5 && a >= 0 && a < nunits) {
      nx[4 * a] = x; nx[4 * a + 1] = y; nx[4 * a + 2] = w; nx[4 * a + 3] = h;
      continue;
    }
    int used = 0, np;
    if (sscanf(line, "edge n%d n%d %d%n", &a, &b2, &np, &used) == 3) {
      int k = -1;
      for (int i = 0; i < nedges; i++)
        if (!taken[i] && tails[i] == a && heads[i] == b2) { k = i; break; }
      if (k < 0) continue;
      taken[k] = true;
      Buf eb = {0};
      const char *q = line + used;
      buf_putc(&eb, '[');
      for (int i = 0; i < np; i++) {
        double px, py;
        int adv = 0;
        if (sscanf(q, " %lf %lf%n", &px, &py, &adv) != 2) break;
        q += adv;
        buf_printf(&eb, "%s%.1f,%.1f", i ? "," : "", px * 72, (H - py) * 72);
      }
      buf_putc(&eb, ']');
      edge_json[k] = xstrdup(eb.data);
      free(eb.data);
    }
  }
  *cursor = p;
  Buf b = {0};
  buf_printf(&b, "{\"w\":%.1f,\"h\":%.1f,\"n\":[", W * 72, H * 72);
  for (int i = 0; i < nunits; i++)
    buf_printf(&b, "%s[%.1f,%.1f,%.1f,%.1f]", i ? "," : "", nx[4 * i] * 72, (H - nx[4 * i + 1]) * 72, nx[4 * i + 2] * 72, nx[4 * i + 3] * 72);
  buf_puts(&b, "],\"e\":[");
  for (int i = 0; i < nedges; i++) buf_printf(&b, "%s%s", i ? "," : "", edge_json[i] ? edge_json[i] : "[]");
  buf_puts(&b, "]}");
  const char *r = xstrdup(b.data);
  free(b.data);
  return r;
}

/* dot -Tplain IN > OUT (with several graphs in one file, dot's -o takes only the first). */
static int run_dot(const char *dotexe, const char *in, const char *out) {
  fflush(stdout);
  pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    int fd = open(out, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd < 0 || dup2(fd, 1) < 0) _exit(127);
    execl(dotexe, dotexe, "-Tplain", in, (char *)NULL);
    _exit(127);
  }
  int st;
  while (waitpid(pid, &st, 0) < 0)
    if (errno != EINTR) return 127;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/* Every level's layout: the distinct shapes, in the order of the levels
 * (the top first), until the budget of nodes is spent; one dot run. */
static void layout_levels(View *v) {
  const char *dotexe = NULL;
  const char *path = getenv("PATH");
  for (const char *q = path; q && *q;) {   /* dot on PATH */
    size_t n = strcspn(q, ":");
    const char *cand = xprintf("%.*s/dot", (int)n, q);
    if (access(cand, X_OK) == 0) { dotexe = cand; break; }
    q += n + (q[n] ? 1 : 0);
  }
  if (!dotexe) {
    fprintf(stderr, "nutc: warning: Graphviz's 'dot' is not installed (Debian: apt-get install graphviz): "
                    "the page lists the blocks instead of drawing them\n");
    return;
  }
  HashMap by_dot = {0};
  VEC(const char *) dots = {0};
  VEC(Level *) first_of = {0};
  long budget = LAYOUT_BUDGET;
  for (int si = 0; si < v->schemes.len; si++) {
    Scheme *s = v->schemes.data[si];
    for (int l = 0; l < s->levels.len; l++) {
      Level *L = &s->levels.data[l];
      int nodes;
      const char *dot = level_dot(s, L, &nodes);
      const char *key = xprintf("%d|%s", si, dot);
      intptr_t k = (intptr_t)hashmap_get(&by_dot, key);
      if (k) { L->layout = (int)k - 1; continue; }
      if (budget < nodes) continue;
      budget -= nodes;
      L->layout = s->layouts.len;
      vec_push(&s->layouts, NULL);
      vec_push(&dots, dot);
      vec_push(&first_of, L);
      hashmap_put(&by_dot, key, (void *)(intptr_t)(L->layout + 1));
    }
  }
  if (!dots.len) return;
  const char *tmp = getenv("TMPDIR");
  char *in = xprintf("%s/nutc-view-XXXXXX", tmp && *tmp ? tmp : "/tmp");
  int fd = mkstemp(in);
  if (fd < 0) error_plain("cannot make a temporary file: %s", strerror(errno));
  FILE *f = fdopen(fd, "w");
  for (int i = 0; i < dots.len; i++) fputs(dots.data[i], f);
  fclose(f);
  char *out = xprintf("%s.plain", in);
  int status = run_dot(dotexe, in, out);
  const char *text = status == 0 ? read_text(out) : NULL;
  unlink(in);
  unlink(out);
  if (!text) {
    fprintf(stderr, "nutc: warning: dot failed (status %d) laying out the block schemes: the page lists the blocks\n", status);
    for (int si = 0; si < v->schemes.len; si++)
      for (int l = 0; l < v->schemes.data[si]->levels.len; l++) v->schemes.data[si]->levels.data[l].layout = -1;
    return;
  }
  const char *cursor = text;
  int di = 0;
  for (int si = 0; si < v->schemes.len; si++) {
    Scheme *s = v->schemes.data[si];
    for (int k = 0; k < s->layouts.len; k++, di++) {
      Level *L = first_of.data[di];
      int *tails = xalloc(sizeof(int) * (size_t)(L->edges.len + 1)), *heads = xalloc(sizeof(int) * (size_t)(L->edges.len + 1));
      for (int i = 0; i < L->edges.len; i++) { tails[i] = L->edges.data[i].a; heads[i] = L->edges.data[i].b; }
      s->layouts.data[k] = plain_to_json(&cursor, L->units.len, L->edges.len, tails, heads);
    }
  }
}

/* ---- the scheme as JSON ------------------------------------------------------------------------------------ */
static void scheme_json(Scheme *s, Buf *b) {
  buf_puts(b, "{\"root\":");
  jstr(b, s->root);
  buf_puts(b, ",\"vars\":[");
  for (int i = 0; i < s->vars.len; i++) { if (i) buf_putc(b, ','); jstr(b, s->vars.data[i]); }
  buf_puts(b, "],\"units\":[");
  for (int i = 0; i < s->vars.len; i++) { if (i) buf_putc(b, ','); if (s->units.data[i]) jstr(b, s->units.data[i]); else buf_puts(b, "null"); }
  buf_puts(b, "],\"rels\":[");   /* owner, text, where (string), source line (string), method?, variables */
  for (int i = 0; i < s->rels.len; i++) {
    VRel *r = &s->rels.data[i];
    buf_puts(b, i ? ",[" : "[");
    jstr(b, r->owner); buf_putc(b, ',');
    jstr(b, r->text);
    buf_printf(b, ",%d,%d,%d,", str_id(s, r->where), str_id(s, r->src), r->kind);
    jints(b, r->vars.data, r->vars.len);
    buf_putc(b, ']');
  }
  buf_puts(b, "],\"insts\":[");   /* path, class (string), ports: name, side, potential, flow */
  for (int i = 0; i < s->insts.len; i++) {
    VInst *vi = &s->insts.data[i];
    buf_puts(b, i ? ",[" : "[");
    jstr(b, vi->path);
    buf_printf(b, ",%d,[", str_id(s, vi->cls));
    for (int k = 0; k < vi->nports; k++) {
      buf_puts(b, k ? ",[" : "[");
      jstr(b, vi->ports[k].name);
      buf_printf(b, ",%d,%d,%d]", vi->ports[k].side, vi->ports[k].a, vi->ports[k].b);
    }
    buf_puts(b, "]]");
  }
  buf_puts(b, "],\"levels\":[");
  for (int l = 0; l < s->levels.len; l++) {
    Level *L = &s->levels.data[l];
    if (L->leaf) {   /* [inst, parent, layout, relations, title]: the page builds the variables and
                        edges as build_level does; the title only where it is not the instance's path */
      buf_printf(b, "%s[%d,%d,%d,[", l ? "," : "", L->inst, L->parent, L->layout);
      for (int i = 0, k = 0; i < L->units.len; i++)
        if (L->units.data[i].type == 'r') buf_printf(b, "%s%d", k++ ? "," : "", L->units.data[i].ref);
      buf_putc(b, ']');
      if (strcmp(L->title, s->insts.data[L->inst].path) != 0) { buf_putc(b, ','); jstr(b, L->title); }
      buf_putc(b, ']');
      continue;
    }
    buf_puts(b, l ? ",{\"title\":" : "{\"title\":");
    jstr(b, L->title);
    buf_printf(b, ",\"inst\":%d,\"parent\":%d,\"leaf\":%s,\"layout\":%d", L->inst, L->parent, L->leaf ? "true" : "false", L->layout);
    buf_puts(b, ",\"units\":[");
    for (int i = 0; i < L->units.len; i++) buf_printf(b, "%s\"%c%d\"", i ? "," : "", L->units.data[i].type, L->units.data[i].ref);
    buf_puts(b, "],\"edges\":[");
    for (int i = 0; i < L->edges.len; i++) {
      VEdge *e = &L->edges.data[i];
      buf_printf(b, "%s[%d,%d,%d,%d,%d]", i ? "," : "", e->a, e->b, e->var, e->pa, e->pb);
    }
    buf_puts(b, "],\"uof\":");
    jints(b, L->unit_of.data, L->unit_of.len);
    buf_putc(b, '}');
  }
  buf_puts(b, "],\"layouts\":[");
  for (int i = 0; i < s->layouts.len; i++) buf_printf(b, "%s%s", i ? "," : "", s->layouts.data[i] ? s->layouts.data[i] : "null");
  buf_puts(b, "],\"strs\":[");
  for (int i = 0; i < s->strs.len; i++) { if (i) buf_putc(b, ','); jstr(b, s->strs.data[i]); }
  buf_puts(b, "]}");
}

/* The class of every instance the elements did not name, from the declarations. */
static void name_classes(Program *prog, Scheme *s) {
  for (int i = 0; i < s->insts.len; i++) {
    VInst *vi = &s->insts.data[i];
    if (vi->cls) continue;
    if (!*vi->path) { vi->cls = s->root; continue; }
    const Member *mb = member_of_path(prog, s->cls, vi->path);
    if (mb && mb->type) vi->cls = mb->type->name;
  }
}

static void finish_schemes(View *v) {
  for (int si = 0; si < v->schemes.len; si++) {
    Scheme *s = v->schemes.data[si];
    name_classes(v->prog, s);
    int nv = s->vars.len;
    LevelCtx c = {s, NULL, xalloc(sizeof(int) * (size_t)(nv + 1)), xalloc(sizeof(int) * (size_t)(nv + 1)), NULL};
    c.holders = xalloc(sizeof(IntVec) * (size_t)(nv + 1));
    c.unit_of = xalloc(sizeof(int) * (size_t)(s->rels.len + 1));
    for (int r = 0; r < s->rels.len; r++) c.unit_of[r] = -1;
    for (int r = 0; r < s->rels.len; r++)
      for (int j = 0; j < s->rels.data[r].vars.len; j++) c.total[s->rels.data[r].vars.data[j]]++;
    build_levels(s, 0, -1, &c, s->root);
  }
  layout_levels(v);
}

/* ---- the page ------------------------------------------------------------------------------------------------ */
/* One task planned into vt (its diagnosis when it cannot be), run when asked
 * with the simulator arguments extra. */
static void plan_into(View *v, VTask *vt, Task *t, bool run, char **extra, int nextra) {
  vt->t = t;
  Scheme *s = scheme_for(v, t, &vt->scheme);
  PlanJob j = {v->prog, t, NULL, NULL};
  Captured c = capture_stderr(plan_job, &j);
  if (!c.status) fputs(c.text, stderr);   /* warnings */
  if (c.status) {
    vt->diag = *c.text ? c.text : "the task could not be planned";
    if (j.m) {   /* flattened, not planned: its relations still make the block scheme */
      Graph *g = graph_build(j.m, j.m->kind != TASK_TRANSIENT);
      HashMap seen = {0};
      for (int r = 0; r < j.m->rels.len; r++) scheme_rel(s, j.m, g, r, &seen);
    }
    buf_puts(&vt->json, "{\"name\":");
    jstr(&vt->json, t->name);
    buf_printf(&vt->json, ",\"scheme\":%d,\"kind\":\"\",\"where\":", vt->scheme);
    jstr(&vt->json, short_where(t->pos));
    buf_puts(&vt->json, ",\"diag\":");
    jstr(&vt->json, vt->diag);
    buf_puts(&vt->steps, "[]");
    return;
  }
  vt->m = j.m;
  task_json(v, vt, s, j.m, j.p, &vt->json);
  if (run) { buf_puts(&vt->json, ",\"csv\":"); run_results(s, j.p, extra, nextra, &vt->json); }
}

/* A task's data as one JSON object: with its steps, or steps null (they come apart). */
static void task_object(VTask *vt, bool with_steps, Buf *b) {
  buf_puts(b, vt->json.data);
  buf_puts(b, ",\"steps\":");
  buf_puts(b, with_steps ? vt->steps.data : "null");
  buf_putc(b, '}');
}

static void page_data(View *v, bool with_steps, Buf *b) {
  buf_puts(b, "{\"file\":");
  jstr(b, v->o->file);
  buf_puts(b, ",\"version\":\"" NUTC_VERSION "\",\"live\":");
  buf_puts(b, v->o->live ? "true" : "false");
  buf_puts(b, ",\"open\":");
  jstr(b, v->o->task);
  buf_puts(b, ",\"schemes\":[");
  for (int i = 0; i < v->schemes.len; i++) { if (i) buf_putc(b, ','); scheme_json(v->schemes.data[i], b); }
  buf_puts(b, "],\"tasks\":[");
  for (int i = 0; i < v->tasks.len; i++) {
    if (i) buf_putc(b, ',');
    task_object(&v->tasks.data[i], with_steps, b);
  }
  buf_puts(b, "]}");
}

View *view_build(Program *prog, const ViewOpts *o) {
  View *v = xalloc(sizeof *v);
  v->prog = prog;
  v->o = o;
  SrcFile *main_file = prog->files.data[0];
  Task *open = o->task ? find_task(prog, o->task, main_file) : NULL;
  for (int i = 0; i < prog->tasks.len; i++) {
    Task *t = prog->tasks.data[i];
    if (pos_file(t->pos) != main_file) continue;
    VTask vt = {0};
    plan_into(v, &vt, t, o->run && (!open || open == t), NULL, 0);
    vec_push(&v->tasks, vt);
  }
  if (!v->tasks.len) error_plain("%s has no task to view", main_file->path);
  if (o->data) {   /* --data: the CSV beside the task the page opens at */
    VTask *vt = &v->tasks.data[0];
    for (int i = 0; i < v->tasks.len; i++)
      if (v->tasks.data[i].t == open) vt = &v->tasks.data[i];
    const char *text = read_text(o->data);
    if (!text) error_plain("cannot read '%s': %s", o->data, strerror(errno));
    if (!vt->diag) {
      buf_puts(&vt->json, ",\"csv\":");
      csv_json(v->schemes.data[vt->scheme], vt->m, o->data, text, &vt->json);
    }
  }
  finish_schemes(v);
  return v;
}

/* data (len bytes) gzipped and in base64 as <script id=ID> into b;
 * false when zlib fails (the caller writes it plain). */
static bool gzip_base64(const char *id, const char *data, size_t len, Buf *b) {
  z_stream z = {0};
  if (deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) return false;   /* 15 + 16: a gzip header */
  size_t cap = deflateBound(&z, (uLong)len);
  unsigned char *out = malloc(cap);
  if (!out) { deflateEnd(&z); return false; }
  z.next_in = (unsigned char *)data;
  z.avail_in = (uInt)len;
  z.next_out = out;
  z.avail_out = (uInt)cap;
  int rc = deflate(&z, Z_FINISH);
  size_t n = cap - z.avail_out;
  deflateEnd(&z);
  if (rc != Z_STREAM_END) { free(out); return false; }
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  buf_printf(b, "<script id=\"%s\" type=\"application/octet-stream\">", id);
  buf_grow(b, (n + 2) / 3 * 4 + 16);
  for (size_t i = 0; i < n; i += 3) {
    unsigned w = (unsigned)out[i] << 16 | (i + 1 < n ? (unsigned)out[i + 1] << 8 : 0) | (i + 2 < n ? out[i + 2] : 0);
    char q[4] = {digits[w >> 18 & 63], digits[w >> 12 & 63], i + 1 < n ? digits[w >> 6 & 63] : '=', i + 2 < n ? digits[w & 63] : '='};
    for (int k = 0; k < 4; k++) buf_putc(b, q[k]);
  }
  buf_puts(b, "</script>\n");
  free(out);
  return true;
}

const char *view_html(View *v) {
  const ViewOpts *o = v->o;
  Buf data = {0};
  page_data(v, true, &data);
  bool big = data.len > GZIP_OVER;
  if (big) {   /* the steps apart, read after the top level is drawn */
    data.len = 0;
    page_data(v, false, &data);
  }
  Buf b = {0};
  buf_puts(&b, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>nutc view: ");
  for (const char *p = o->file; *p; p++) {
    if (*p == '<') buf_puts(&b, "&lt;"); else if (*p == '&') buf_puts(&b, "&amp;"); else buf_putc(&b, *p);
  }
  buf_puts(&b, "</title>\n<meta name=\"generator\" content=\"nutc " NUTC_VERSION "\">\n"
              "<link rel=\"icon\" href=\"data:,\">\n<style>\n");   /* no request for /favicon.ico */
  buf_puts(&b, view_uplot_css);
  buf_puts(&b, view_page_css);
  buf_puts(&b, "</style>\n</head><body>\n");
  if (big) {
    /* a big model's data: gzip (zlib) in base64, a quarter of the size; the page
       inflates it with the browser's DecompressionStream, the steps after drawing */
    Buf steps = {0};
    buf_putc(&steps, '[');
    for (int i = 0; i < v->tasks.len; i++) { if (i) buf_putc(&steps, ','); buf_puts(&steps, v->tasks.data[i].steps.data); }
    buf_putc(&steps, ']');
    if (!gzip_base64("nutc-data-gz", data.data, data.len, &b) || !gzip_base64("nutc-steps-gz", steps.data, steps.len, &b))
      error_plain("zlib could not compress the page's data");
    free(steps.data);
  } else {
    buf_puts(&b, "<script id=\"nutc-data\" type=\"application/json\">");
    buf_puts(&b, data.data);
    buf_puts(&b, "</script>\n");
  }
  free(data.data);
  buf_puts(&b, "<script>\n/* uPlot, MIT licence:\n");
  buf_puts(&b, view_uplot_license);
  buf_puts(&b, "*/\n");
  buf_puts(&b, view_uplot_js);
  buf_puts(&b, "\n</script>\n<script>\n");
  buf_puts(&b, view_page_js);
  buf_puts(&b, "\n</script>\n</body></html>\n");
  const char *page = xstrdup(b.data);
  free(b.data);
  return page;
}

void view_free(View *v) {
  for (int i = 0; i < v->tasks.len; i++) {
    free(v->tasks.data[i].json.data);
    free(v->tasks.data[i].steps.data);
    v->tasks.data[i].json = v->tasks.data[i].steps = (Buf){0};
  }
}

const char *view_page(Program *prog, const ViewOpts *o) {
  View *v = view_build(prog, o);
  const char *page = view_html(v);
  view_free(v);
  return page;
}

/* ---- the live mode: a task planned again with other givens and finds --------------------------------------- */
/* The task's source from its name to its closing brace: the class it is on
 * (with modifications) and its statements other than given, find, output
 * and plot, comments left out. */
static bool task_source(Task *t, Buf *on, StrVec *stmts) {
  if (!t->pos.file) return false;
  const char *p = pos_file(t->pos)->text;
  for (int l = 1; l < t->pos.line && *p; p++)
    if (*p == '\n') l++;
  p += t->pos.col - 1;
  const char *brace = strchr(p, '{');
  const char *kw = strstr(p, " on ");
  if (!brace || !kw || kw > brace) return false;
  buf_puts(on, xstrndup(kw + 4, (size_t)(brace - kw - 4)));
  Buf cur = {0};
  int depth = 0;
  for (const char *q = brace + 1; *q; q++) {
    if (*q == '/' && q[1] == '/') { while (*q && *q != '\n') q++; if (!*q) break; continue; }
    if (*q == '"') { const char *e = strchr(q + 1, '"'); if (!e) return false; buf_puts(&cur, xstrndup(q, (size_t)(e - q + 1))); q = e; continue; }
    if (*q == '(') depth++;
    if (*q == ')') depth--;
    if (*q == '}' && depth == 0) break;
    if (*q == ';' && depth == 0) {
      const char *st = cur.data ? cur.data : "";
      while (*st == ' ' || *st == '\n' || *st == '\t' || *st == '\r') st++;
      size_t w = strcspn(st, " \t\n(");
      bool drop = (w == 5 && strncmp(st, "given", 5) == 0) || (w == 4 && strncmp(st, "find", 4) == 0) ||
                  (w == 6 && strncmp(st, "output", 6) == 0) || (w == 4 && strncmp(st, "plot", 4) == 0);
      if (*st && !drop) vec_push(stmts, xstrdup(st));
      cur.len = 0;
      if (cur.data) cur.data[0] = 0;
      continue;
    }
    buf_putc(&cur, *q == '\n' ? ' ' : *q);
  }
  free(cur.data);
  return true;
}

typedef struct ParseJob { Program *prog; const char *path, *text; } ParseJob;

static void parse_job(void *arg) {
  ParseJob *j = arg;
  parse_file_into(j->prog, srcfile_from_string(j->path, j->text));
}

static const char *diag_json(const char *text) {
  Buf b = {0};
  buf_puts(&b, "{\"diag\":");
  jstr(&b, text);
  buf_putc(&b, '}');
  const char *r = xstrdup(b.data);
  free(b.data);
  return r;
}

static bool plain_text(const char *s) { return s && !strpbrk(s, ";{}\"/\n\r"); }

static const char *replan(View *v, const char *task, const char *given, const char *find, const char *params, bool run);

typedef struct ReplanJob { View *v; const char *task, *given, *find, *params; bool run; const char *out; } ReplanJob;

static void replan_job(void *arg) {
  ReplanJob *j = arg;
  j->out = replan(j->v, j->task, j->given, j->find, j->params, j->run);
}

/* Whatever goes wrong (cc, the simulator) is the page's to show: the server goes on. */
const char *view_replan(View *v, const char *task, const char *given, const char *find, const char *params, bool run) {
  ReplanJob j = {v, task, given, find, params, run, NULL};
  Captured c = capture_stderr(replan_job, &j);
  if (c.status || !j.out) return diag_json(*c.text ? c.text : "the task could not be planned");
  if (*c.text) fputs(c.text, stderr);
  return j.out;
}

static const char *replan(View *v, const char *task, const char *given, const char *find, const char *params, bool run) {
  static int serial;
  Task *orig = NULL;
  for (int i = 0; i < v->tasks.len; i++)
    if (task && strcmp(v->tasks.data[i].t->name, task) == 0) orig = v->tasks.data[i].t;
  if (!orig) return diag_json(xprintf("no task '%s' in the page", task ? task : ""));
  if (!plain_text(given) || !plain_text(find) || !plain_text(params))
    return diag_json("given, find and the parameters are lists of the form name = value, ... (no ; { } \" / or line breaks)");
  Buf on = {0}, text = {0};
  StrVec stmts = {0};
  if (!task_source(orig, &on, &stmts)) return diag_json(xprintf("cannot read task '%s' from its file", orig->name));
  const char *name = xprintf("%s__live%d", orig->name, ++serial);
  buf_printf(&text, "task %s on %s {\n", name, on.data);
  if (*given) buf_printf(&text, "  given %s;\n", given);
  if (*find) buf_printf(&text, "  find %s;\n", find);
  for (int i = 0; i < stmts.len; i++) buf_printf(&text, "  %s;\n", stmts.data[i]);
  buf_puts(&text, "}\n");
  ParseJob pj = {v->prog, xprintf("<live %d>", serial), xstrdup(text.data)};   /* a file of its own: each is read once */
  free(on.data);
  free(text.data);
  Captured c = capture_stderr(parse_job, &pj);
  if (c.status) return diag_json(c.text);
  Task *t = hashmap_get(&v->prog->task_by_name, name);
  if (!t) return diag_json("the task could not be made");
  /* -p name=value for each parameter */
  VEC(char *) args = {0};
  for (const char *p = params; p && *p;) {
    size_t n = strcspn(p, ",");
    char *one = xstrndup(p, n), *d = one;
    for (char *q = one; *q; q++) if (*q != ' ' && *q != '\t') *d++ = *q;
    *d = 0;
    if (*one) {
      if (!strchr(one, '=')) return diag_json(xprintf("parameter '%s' has no value (name = value)", one));
      vec_push(&args, "-p");
      vec_push(&args, one);
    }
    p += n + (p[n] ? 1 : 0);
  }
  VTask vt = {0};
  Scheme *s = scheme_for(v, t, &vt.scheme);
  int nv0 = s->vars.len, nr0 = s->rels.len;
  plan_into(v, &vt, t, run, args.data, args.len);
  Buf b = {0};
  buf_puts(&b, "{\"task\":");
  task_object(&vt, true, &b);
  free(vt.json.data);
  free(vt.steps.data);
  buf_puts(&b, ",\"vars\":[");   /* what the scheme met for the first time: the page adds it */
  for (int i = nv0; i < s->vars.len; i++) { if (i > nv0) buf_putc(&b, ','); jstr(&b, s->vars.data[i]); }
  buf_puts(&b, "],\"rels\":[");
  for (int i = nr0; i < s->rels.len; i++) {
    VRel *r = &s->rels.data[i];
    buf_puts(&b, i > nr0 ? ",[" : "[");
    jstr(&b, r->owner); buf_putc(&b, ',');
    jstr(&b, r->text); buf_putc(&b, ',');
    jstr(&b, r->where); buf_putc(&b, ',');
    jstr(&b, r->src);
    buf_printf(&b, ",%d,", r->kind);
    jints(&b, r->vars.data, r->vars.len);
    buf_putc(&b, ']');
  }
  buf_puts(&b, "]}");
  const char *r = xstrdup(b.data);
  free(b.data);
  return r;
}

typedef struct WhyJob { Program *prog; Task *t; const char *var; FILE *out; } WhyJob;

static void why_job(void *arg) {
  WhyJob *j = arg;
  Model *m = flatten_task(j->prog, j->t);
  plan_why(m, j->var, j->out);
}

const char *view_why(View *v, const char *task, const char *var) {
  Task *t = task ? hashmap_get(&v->prog->task_by_name, task) : NULL;
  if (!t || !var) return diag_json("why needs a task of the page and a variable");
  char *text = NULL;
  size_t len = 0;
  FILE *mem = open_memstream(&text, &len);
  if (!mem) return diag_json("out of memory");
  WhyJob j = {v->prog, t, var, mem};
  Captured c = capture_stderr(why_job, &j);
  fclose(mem);
  Buf b = {0};
  buf_puts(&b, "{\"text\":");
  jstr(&b, xprintf("%s%s", text ? text : "", c.text));
  buf_putc(&b, '}');
  free(text);
  const char *r = xstrdup(b.data);
  free(b.data);
  return r;
}
