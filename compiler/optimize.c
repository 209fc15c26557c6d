/*
 * optimize.c — the compiler's side of optimisation and identification:
 * `vary`, `minimize`, `subject to`, `fit` and the optimiser's settings
 * (see optimize.h).
 *
 * An aggregate over the run — integral(e), final(e), initial(e), max(e),
 * min(e), mean(e) — becomes a sampled expression: e is computed at every
 * output point and the runtime aggregates it into a hidden variable, which
 * the objective and the constraints then read like any other.  In a
 * transient task integral(e) and mean(e) are integrated with the model
 * instead (a hidden state q with der(q) = e, start 0), so the integral is
 * as accurate as the integrator, not a trapezoid over the output grid.
 * A variable outside every aggregate means its final value.
 */
#include "optimize.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The algorithms the runtime knows (runtime/optim.c maps them to NLopt). */
static const struct { const char *name; bool ineq, eq; } algorithms[] = {
  {"bobyqa", false, false}, {"cobyla", true, true},   {"neldermead", false, false},
  {"sbplx", false, false},  {"slsqp", true, true},    {"lbfgs", false, false},
  {"mma", true, false},     {"direct", false, false}, {"crs", false, false},
  {"isres", true, true},
};
enum { NALGORITHMS = sizeof algorithms / sizeof algorithms[0] };

static int algorithm_index(const char *name) {
  for (int i = 0; i < NALGORITHMS; i++)
    if (strcmp(algorithms[i].name, name) == 0) return i;
  return -1;
}

static const char *algorithm_list(bool ineq, bool eq) {
  Buf b = {0};
  for (int i = 0; i < NALGORITHMS; i++)
    if ((!ineq || algorithms[i].ineq) && (!eq || algorithms[i].eq))
      buf_printf(&b, "%s%s", b.len ? ", " : "", algorithms[i].name);
  const char *s = xstrdup(b.data ? b.data : "");
  free(b.data);
  return s;
}

/* ---- aggregates ------------------------------------------------------------------ */
static bool has_time_leaf(const FExpr *e) {
  if (!e) return false;
  if (e->kind == FX_VAR || e->kind == FX_TIME || e->kind == FX_TABLE || e->kind == FX_PRE) return true;
  if (has_time_leaf(e->a) || has_time_leaf(e->b) || has_time_leaf(fx_cond(e))) return true;
  for (int i = 0; i < e->nargs; i++)
    if (has_time_leaf(e->args[i])) return true;
  return false;
}

/* Variables (and time) outside aggregates: their final values. */
static FExpr *finalize(Model *m, Optim *o, FExpr *e, int first_hidden) {
  if (!e || o->static_point) return e;
  switch (e->kind) {
  case FX_VAR:
    if (e->id >= first_hidden) return e;   /* an aggregate's value */
    /* fall through */
  case FX_TIME: case FX_TABLE:
    return fx_var(scope_new_agg(m, o, AGG_FINAL, e, NULL, e->pos), e->pos);
  case FX_PRE:
    error_at(e->pos, "pre() has no meaning in an objective; use final(), initial(), max(), ...");
  default: break;
  }
  if (!has_time_leaf(e)) return e;
  e->a = finalize(m, o, e->a, first_hidden);
  e->b = finalize(m, o, e->b, first_hidden);
  if (e->kind == FX_IF) e->cond_ = finalize(m, o, e->cond_, first_hidden);
  for (int i = 0; i < e->nargs; i++) e->args[i] = finalize(m, o, e->args[i], first_hidden);
  return e;
}

static FExpr *task_expr(Model *m, Optim *o, Expr *e) {
  int first_hidden = m->vars.len;
  FExpr *r = scope_expr(o->scope, e);
  return finalize(m, o, r, first_hidden);
}

/* ---- the pieces of the task ------------------------------------------------------- */
static void add_vary(Model *m, Optim *o, Vary *v) {
  int id;
  const char *what = NULL;
  const char *name = scope_ref_name(o->scope, &v->target);
  int kind = scope_target(o->scope, &v->target, &id, &what);
  if (kind == 0) error_at(ref_pos(&v->target), "'%s' is %s; vary takes parameters (or given numbers)", name, what);
  if (kind == 1) {
    FExpr *g = m->vars.data[var_rep(m, id)].given;
    if (!g)
      error_at(ref_pos(&v->target), "'%s' is a variable, not a parameter: vary takes parameters, or variables "
               "given a number (given %s = ...;)", name, name);
    if (g->kind != FX_PARAM)
      error_at(ref_pos(&v->target), "'%s' is given a signal or an expression; only a parameter or a given number can be varied", name);
    id = g->id;
  }
  FParam *p = &m->params.data[id];
  if (p->structural)
    error_at(ref_pos(&v->target), "'%s' sets a size or an index: it is fixed when the model is compiled and cannot be varied", name);
  if (id == m->sweep_param) error_at(ref_pos(&v->target), "'%s' is swept by the task; it cannot be varied too", name);
  for (int i = 0; i < o->vary.len; i++)
    if (o->vary.data[i].param == id) error_at(ref_pos(&v->target), "'%s' is varied twice", name);
  OptVary ov = {.param = id, .pos = v->pos};
  ov.lo = scope_const(o->scope, v->lo, "a lower bound");
  ov.hi = scope_const(o->scope, v->hi, "an upper bound");
  if (!(ov.lo < ov.hi))
    error_at(v->lo->pos, "bad bounds for '%s': the lower bound %g must be below the upper bound %g", name, ov.lo, ov.hi);
  if (v->start) {
    ov.start = scope_const(o->scope, v->start, "a start value");
    if (ov.start < ov.lo || ov.start > ov.hi)
      error_at(v->start->pos, "the start value %g of '%s' is outside its bounds [%g, %g]", ov.start, name, ov.lo, ov.hi);
  } else if (p->is_num && p->num >= ov.lo && p->num <= ov.hi) {
    ov.start = p->num;
  } else {
    ov.start = 0.5 * (ov.lo + ov.hi);
  }
  vec_push(&o->vary, ov);
}

static void add_constraint(Model *m, Optim *o, Expr *e) {
  if (e->kind != EX_BINARY || !(e->op == OP_LE || e->op == OP_LT || e->op == OP_GE || e->op == OP_GT || e->op == OP_EQ))
    error_at(e->pos, "a constraint is a comparison: a <= b, a >= b or a == b");
  FExpr *a = task_expr(m, o, e->lhs), *b = task_expr(m, o, e->rhs);
  bool ge = e->op == OP_GE || e->op == OP_GT;
  vec_push(&o->cons, fx_bin(OP_SUB, ge ? b : a, ge ? a : b, e->pos));
  vec_push(&o->cons_eq, e->op == OP_EQ);
  vec_push(&o->cons_text, expr_as_written(e));
}

static void add_fit(Model *m, Optim *o, Task *t) {
  if (o->static_point)
    error_at(t->fit_pos, "fit needs a transient task or a sweep: the data's first column is the time or the swept value");
  for (int i = 0; i < t->nfit_vars; i++) {
    int id;
    const char *what = NULL;
    const char *name = scope_ref_name(o->scope, &t->fit_vars[i]);
    if (scope_target(o->scope, &t->fit_vars[i], &id, &what) != 1)
      error_at(ref_pos(&t->fit_vars[i]), "'%s' is not a variable; fit takes variables (the data's column names)", name);
    for (int k = 0; k < o->fit_vars.len; k++)
      if (var_rep(m, o->fit_vars.data[k]) == var_rep(m, id)) error_at(ref_pos(&t->fit_vars[i]), "'%s' is fitted twice", name);
    vec_push(&o->fit_vars, id);
    vec_push(&o->fit_names, name);
  }
  const char *path = t->fit_file;
  if (path[0] != '/' && t->fit_pos.file) path = xprintf("%s/%s", pos_file(t->fit_pos)->dir, path);
  o->fit_path = path;
}

static double number_setting(Optim *o, Setting *s, double lo) {
  double v = scope_const(o->scope, s->value, xprintf("'%s'", s->name));
  if (v < lo) error_at(s->value->pos, "'%s' must be at least %g, not %g", s->name, lo, v);
  return v;
}

static const char *ident_setting(Setting *s) {
  if (s->value->kind != EX_REF || s->value->ref.nsegs != 1) error_at(s->value->pos, "'%s' takes a name", s->name);
  return s->value->ref.segs[0].name;
}

static void apply_opt_settings(Optim *o, Task *t, Pos *alg_pos) {
  for (int i = 0; i < t->nopt_settings; i++) {
    Setting *s = &t->opt_settings[i];
    const char *n = s->name;
    if (study_setting(n)) continue;
    if (strcmp(n, "algorithm") == 0) {
      o->algorithm = ident_setting(s);
      *alg_pos = s->value->pos;
      if (algorithm_index(o->algorithm) < 0)
        error_at(s->value->pos, "unknown algorithm '%s' (%s)", o->algorithm, algorithm_list(false, false));
    } else if (strcmp(n, "on_failure") == 0) {
      const char *v = ident_setting(s);
      if (strcmp(v, "penalty") && strcmp(v, "error"))
        error_at(s->value->pos, "on_failure is 'error' or 'penalty', not '%s'", v);
      o->penalize = strcmp(v, "penalty") == 0;
    } else if (strcmp(n, "xtol") == 0) o->xtol = number_setting(o, s, 0);
    else if (strcmp(n, "ftol") == 0) o->ftol = number_setting(o, s, 0);
    else if (strcmp(n, "maxtime") == 0) o->maxtime = number_setting(o, s, 0);
    else if (strcmp(n, "fdstep") == 0) {
      o->fdstep = number_setting(o, s, 0);
      if (o->fdstep <= 0 || o->fdstep >= 0.5) error_at(s->value->pos, "'fdstep' is a fraction of the bounds' width, in (0, 0.5)");
    } else if (strcmp(n, "penalty") == 0) o->penalty = scope_const(o->scope, s->value, "'penalty'");
    else if (strcmp(n, "maxeval") == 0) {
      double v = number_setting(o, s, 1);
      if (v != floor(v) || v > 1e12) error_at(s->value->pos, "'maxeval' must be a whole number, not %g", v);
      o->maxeval = (long)v;
    } else {
      error_at(s->pos, "unknown setting '%s' (algorithm, xtol, ftol, maxeval, maxtime, on_failure, penalty, fdstep)", n);
    }
  }
}

static int optim_settings(Task *t) {   /* samples, seed, quantiles are a study's (flatten.c) */
  int n = 0;
  for (int i = 0; i < t->nopt_settings; i++) n += !study_setting(t->opt_settings[i].name);
  return n;
}

static bool optim_items(Task *t) {
  return t->nvaries || t->minimize || t->nconstraints || t->fit_file || optim_settings(t);
}

static Pos first_item_pos(Task *t) {
  if (t->minimize) return t->minimize_pos;
  if (t->fit_file) return t->fit_pos;
  if (t->nconstraints) return t->constraints[0]->pos;
  for (int i = 0; i < t->nopt_settings; i++)
    if (!study_setting(t->opt_settings[i].name)) return t->opt_settings[i].pos;
  return t->pos;
}

static void add_goal(Model *m, IntVec *goals, int v) {
  v = var_rep(m, v);
  for (int i = 0; i < goals->len; i++)
    if (goals->data[i] == v) return;
  vec_push(goals, v);
}

static void collect_goals(Model *m, const FExpr *e, IntVec *goals) {
  if (!e) return;
  if (e->kind == FX_VAR || e->kind == FX_PRE) add_goal(m, goals, e->id);
  collect_goals(m, e->a, goals);
  collect_goals(m, e->b, goals);
  collect_goals(m, fx_cond(e), goals);
  for (int i = 0; i < e->nargs; i++) collect_goals(m, e->args[i], goals);
}

/* A task-level `name = value` that no optimiser takes: a setting of the
 * task's kind written outside its parentheses, or a typo (either read as
 * an optimisation that "optimises nothing"). */
static void check_setting_names(Task *t) {
  static const char *const optim[] = {"algorithm", "on_failure", "xtol", "ftol", "maxtime", "fdstep", "penalty", "maxeval"};
  static const char *const kind[] = {"t0", "t1", "dt", "method", "rtol", "atol", "start", "loops",
                                     "at", "inputs", "f1", "f2", "n", "amplitude"};
  int nopt = sizeof optim / sizeof *optim, nkind = sizeof kind / sizeof *kind;
  for (int i = 0; i < t->nopt_settings; i++) {
    Setting *st = &t->opt_settings[i];
    bool known = study_setting(st->name);
    for (int k = 0; k < nopt && !known; k++) known = strcmp(st->name, optim[k]) == 0;
    if (known) continue;
    const char *kname = t->analysis == AN_LINEAR ? "linear" : t->analysis == AN_FREQUENCY ? "frequency"
                        : t->kind == TASK_STATIC ? "static" : t->kind == TASK_STEADY ? "steady" : "transient";
    for (int k = 0; k < nkind; k++)
      if (strcmp(st->name, kind[k]) == 0)
        error_at(st->pos, "'%s' is a setting of the task's kind: write it in its parentheses, %s(%s = ...)", st->name,
                 kname, st->name);
    const char *all[sizeof optim / sizeof *optim + sizeof kind / sizeof *kind];
    for (int k = 0; k < nopt; k++) all[k] = optim[k];
    for (int k = 0; k < nkind; k++) all[nopt + k] = kind[k];
    error_at(st->pos, "unknown setting '%s' (the optimiser's: algorithm, xtol, ftol, maxeval, maxtime, on_failure, "
             "penalty, fdstep; a kind's go in its parentheses: %s(...))%s", st->name, kname, did_you_mean(st->name, all, nopt + nkind));
  }
}

void optim_flatten(Model *m, TaskScope *s) {
  Task *t = m->task;
  if (!t || !optim_items(t)) return;
  check_setting_names(t);
  if (m->study && t->nvaries)
    error_at(t->varies[0].pos, "a study (several sweeps, a swept transient or random givens) cannot be optimised too");
  if (!t->nvaries)
    error_at(first_item_pos(t), "task '%s' optimises nothing: say which parameters to change with "
             "'vary name in [lo, hi] = start;'", t->name);
  if (!t->minimize && !t->fit_file)
    error_at(t->varies[0].pos, "task '%s' varies parameters but has nothing to minimize: add "
             "'minimize expr;' or 'fit y to \"data.csv\";'", t->name);
  if (t->minimize && t->fit_file)
    error_at(t->fit_pos, "a task either minimizes an objective or fits data, not both");
  int hidden_start = m->vars.len, rels_start = m->rels.len;
  Optim *o = xalloc(sizeof *o);
  o->scope = s;
  o->xtol = 1e-6;
  o->maxeval = 2000;
  o->penalty = NAN;
  o->static_point = m->kind != TASK_TRANSIENT && m->sweep_param < 0;
  m->optim = o;
  for (int i = 0; i < t->nvaries; i++) add_vary(m, o, &t->varies[i]);
  scope_set_aggregates(s, o);
  if (t->minimize) {
    o->objective = task_expr(m, o, t->minimize);
    o->objective_text = expr_as_written(t->minimize);
  }
  for (int i = 0; i < t->nconstraints; i++) add_constraint(m, o, t->constraints[i]);
  scope_set_aggregates(s, NULL);
  if (t->fit_file) add_fit(m, o, t);
  Pos alg_pos = t->pos;
  apply_opt_settings(o, t, &alg_pos);
  bool ineq = false, eq = false;
  for (int i = 0; i < o->cons.len; i++) { if (o->cons_eq.data[i]) eq = true; else ineq = true; }
  if (!o->algorithm) o->algorithm = ineq || eq ? "cobyla" : "bobyqa";
  int a = algorithm_index(o->algorithm);
  if ((ineq && !algorithms[a].ineq) || (eq && !algorithms[a].eq)) {
    report_at(alg_pos, "error", "algorithm '%s' cannot handle %s constraints ('subject to'); use %s", o->algorithm,
              eq && !algorithms[a].eq ? "equality" : "inequality", algorithm_list(ineq, eq));
    note_at(t->constraints[0]->pos, "the first constraint is here");
    nutc_unwind();
  }
  /* the variables the objective reads must be computed (the hidden ones are
   * integral states, computed by the integration, or aggregates) */
  IntVec read = {0}, goals = {0};
  for (int i = 0; i < o->aggs.len; i++) collect_goals(m, o->aggs.data[i].arg, &read);
  for (int r = rels_start; r < m->rels.len; r++) collect_goals(m, m->rels.data[r].rhs, &read);
  if (o->static_point) {
    collect_goals(m, o->objective, &read);
    for (int i = 0; i < o->cons.len; i++) collect_goals(m, o->cons.data[i], &read);
  }
  for (int i = 0; i < o->fit_vars.len; i++) add_goal(m, &read, o->fit_vars.data[i]);
  for (int i = 0; i < read.len; i++)
    if (read.data[i] < hidden_start) vec_push(&goals, read.data[i]);
  m->extra_goals = goals.data;
  m->nextra_goals = goals.len;
  /* without `find`, the response at the optimum shows what the objective reads */
  if (m->nfinds == 0) {
    IntVec shown = {0};
    for (int i = 0; i < o->fit_vars.len; i++) vec_push(&shown, o->fit_vars.data[i]);
    for (int i = 0; i < goals.len; i++) {
      bool dup = false;
      for (int k = 0; k < shown.len; k++) dup |= var_rep(m, shown.data[k]) == goals.data[i];
      if (!dup) vec_push(&shown, goals.data[i]);
    }
    if (shown.len == 0) error_at(t->pos, "task '%s': the objective reads no variable of the model", t->name);
    m->nfinds = shown.len;
    m->finds = shown.data;
    m->find_names = xalloc(sizeof(char *) * (size_t)shown.len);
    m->find_units = xalloc(sizeof *m->find_units * (size_t)shown.len);   /* SI */
    for (int i = 0; i < shown.len; i++) {
      bool fitted = i < o->fit_vars.len;
      m->find_names[i] = fitted ? o->fit_names.data[i] : m->vars.data[var_rep(m, shown.data[i])].name;
    }
  }
}

/* ---- C ------------------------------------------------------------------------------- */

static void comment(Buf *b, const char *s) {
  for (; s && *s; s++) {
    if ((s[0] == '*' && s[1] == '/') || (s[0] == '/' && s[1] == '*')) { buf_putc(b, s[0]); buf_putc(b, ' '); continue; }
    buf_putc(b, (unsigned char)*s < 32 ? ' ' : *s);
  }
}

static void int_table(Buf *b, const char *name, const int *v, int n) {
  buf_printf(b, "static const int %s[%d] = {", name, n ? n : 1);
  for (int i = 0; i < n; i++) buf_printf(b, "%s%d", i ? ", " : "", v[i]);
  buf_puts(b, n ? "};\n" : "0};\n");
}

void optim_emit(Model *m, Buf *b) {
  Optim *o = m->optim;
  int nv = o->vary.len, na = o->aggs.len, nc = o->cons.len;
  buf_printf(b, "/* optimisation (%s): %d varied, %d aggregates, %d constraints */\n", emit_comment_safe(pos_str(m->task->pos)), nv, na, nc);
  buf_printf(b, "static const int vary_param[%d] = {", nv);
  for (int i = 0; i < nv; i++) buf_printf(b, "%s%d", i ? ", " : "", o->vary.data[i].param);
  buf_puts(b, "};  /* ");
  for (int i = 0; i < nv; i++) { buf_puts(b, i ? ", " : ""); comment(b, m->params.data[o->vary.data[i].param].name); }
  buf_puts(b, " */\n");
  const char *names[3] = {"vary_lo", "vary_hi", "vary_start"};
  for (int k = 0; k < 3; k++) {
    buf_printf(b, "static const double %s[%d] = {", names[k], nv);
    for (int i = 0; i < nv; i++) {
      OptVary *v = &o->vary.data[i];
      buf_puts(b, i ? ", " : "");
      buf_c_number(b, k == 0 ? v->lo : k == 1 ? v->hi : v->start);
    }
    buf_puts(b, "};\n");
  }
  int *kinds = xalloc(sizeof(int) * (size_t)(na + 1)), *vars = xalloc(sizeof(int) * (size_t)(na + 1));
  for (int i = 0; i < na; i++) { kinds[i] = (int)o->aggs.data[i].kind; vars[i] = o->aggs.data[i].var; }
  int_table(b, "agg_kind", kinds, na);
  int_table(b, "agg_var", vars, na);
  buf_puts(b, "\n/* the aggregates' arguments at one output point */\n"
              "static void opt_sample(nrt_inst *in, double t, double *a) {\n  (void)in; (void)t; (void)a;\n");
  for (int i = 0; i < na; i++) {
    OptAgg *a = &o->aggs.data[i];
    buf_printf(b, "  a[%d] = ", i);
    emit_fx_c(m, b, a->arg);
    buf_puts(b, ";  /* ");
    comment(b, m->vars.data[a->var].name);
    buf_printf(b, " (%s) */\n", emit_comment_safe(pos_str(a->pos)));
  }
  buf_puts(b, "}\n\n/* the objective f[0] and the constraints f[1..] (<= 0, or == 0), the aggregates in V[] */\n"
              "static void opt_finish(nrt_inst *in, double *f) {\n  double t = in->t;\n  (void)t;\n");
  if (o->objective) {
    buf_puts(b, "  f[0] = ");
    emit_fx_c(m, b, o->objective);
    buf_puts(b, ";  /* minimize ");
    comment(b, o->objective_text);
    buf_puts(b, " */\n");
  } else {
    buf_puts(b, "  f[0] = 0;  /* the fit's least squares: the runtime's */\n");
  }
  for (int i = 0; i < nc; i++) {
    buf_printf(b, "  f[%d] = ", i + 1);
    emit_fx_c(m, b, o->cons.data[i]);
    buf_puts(b, ";  /* ");
    comment(b, o->cons_text.data[i]);
    buf_puts(b, " */\n");
  }
  buf_puts(b, "}\n\n");
  int *eqs = xalloc(sizeof(int) * (size_t)(nc + 1));
  for (int i = 0; i < nc; i++) eqs[i] = o->cons_eq.data[i];
  int_table(b, "cons_eq", eqs, nc);
  buf_printf(b, "static const char *const cons_text[%d] = {", nc ? nc : 1);
  for (int i = 0; i < nc; i++) { buf_puts(b, i ? ", " : ""); buf_c_string(b, o->cons_text.data[i]); }
  buf_puts(b, nc ? "};\n" : "\"\"};\n");
  int nf = o->fit_vars.len;
  int *fv = xalloc(sizeof(int) * (size_t)(nf + 1));
  for (int i = 0; i < nf; i++) fv[i] = var_rep(m, o->fit_vars.data[i]);
  int_table(b, "fit_var", fv, nf);
  buf_printf(b, "static const char *const fit_names[%d] = {", nf ? nf : 1);
  for (int i = 0; i < nf; i++) { buf_puts(b, i ? ", " : ""); buf_c_string(b, o->fit_names.data[i]); }
  buf_puts(b, nf ? "};\n" : "\"\"};\n");
  buf_printf(b, "static const nrt_optim optim = {\n  .nvary = %d, .vary_param = vary_param, .vary_lo = vary_lo, "
                ".vary_hi = vary_hi, .vary_start = vary_start,\n  .nagg = %d, .agg_kind = agg_kind, .agg_var = agg_var, "
                ".sample = opt_sample,\n  .ncons = %d, .cons_eq = cons_eq, .cons_text = cons_text, .finish = opt_finish,\n"
                "  .objective_text = ", nv, na, nc);
  if (o->objective_text) buf_c_string(b, o->objective_text); else buf_puts(b, "NULL");
  buf_puts(b, ",\n  .fit_path = ");
  if (o->fit_path) buf_c_string(b, o->fit_path); else buf_puts(b, "NULL");
  buf_printf(b, ", .nfit = %d, .fit_var = fit_var, .fit_names = fit_names,\n  .algorithm = ", nf);
  buf_c_string(b, o->algorithm);
  buf_puts(b, ", .xtol = "); buf_c_number(b, o->xtol);
  buf_puts(b, ", .ftol = "); buf_c_number(b, o->ftol);
  buf_puts(b, ", .maxtime = "); buf_c_number(b, o->maxtime);
  buf_printf(b, ", .maxeval = %ld,\n  .penalize = %d, .penalty = ", o->maxeval, o->penalize);
  buf_c_number(b, o->penalty);
  buf_puts(b, ", .fdstep = "); buf_c_number(b, o->fdstep);
  buf_puts(b, ",\n};\n\n");
}

/* ---- the task ------------------------------------------------------------------------- */
/* flatten.c's model of the task, then its optimisation items resolved in
 * the task's scope, their C written while the model is fresh (emit_c puts
 * it in the file: emit.c does not call up here). */
Model *flatten_task(Program *prog, Task *task) {
  TaskScope *s = flatten_task_scope(prog, task);
  optim_flatten(scope_model(s), s);
  Model *m = scope_close(s);
  if (m->optim) {
    Buf c = {0};
    optim_emit(m, &c);
    m->optim_c = xstrdup(c.data);
    free(c.data);
  }
  return m;
}
