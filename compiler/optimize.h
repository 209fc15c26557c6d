/*
 * optimize.h — optimisation and identification tasks (optimize.c):
 * `vary`, `minimize`, `subject to`, `fit` and the optimiser's settings.
 *
 * Every varied name is a parameter of the flat model (a given number is one
 * already), so one evaluation of the objective is one run of the generated
 * model with other p[] values: the generated simulator optimises itself
 * (runtime/optim.c, NLopt).  The compiler's part: resolve the objective and
 * the constraints, turn their aggregates over the run (integral, final, max,
 * ...) into sampled expressions, and emit them with the optimiser's tables.
 */
#ifndef NUTC_OPTIMIZE_H
#define NUTC_OPTIMIZE_H

#include "model.h"

/* ---- the task's scope while flatten_task runs (flatten.c) -------------------
 * optimize.c stands above flatten.c and emit.c and uses both: flatten_task
 * (optimize.c) flattens the task's class with flatten.c, resolves the
 * optimisation items in its scope and writes their C with emit.c's
 * expressions; neither of them calls optimize.c. */
typedef struct TaskScope TaskScope;

/* The task's class flattened, givens and finds applied, its scope kept open
 * for the optimisation items; scope_close releases what only flattening
 * needed and returns the model. */
TaskScope *flatten_task_scope(Program *prog, Task *task);
Model *scope_model(TaskScope *s);
Model *scope_close(TaskScope *s);
FExpr *scope_expr(TaskScope *s, Expr *e);          /* in the task's class */
double scope_const(TaskScope *s, Expr *e, const char *what);  /* numbers and parameters */
/* What ref names: 1 variable (*id = var id), 2 parameter (*id = param id),
 * 0 anything else (*what = "a component", "an alias", ...). */
int scope_target(TaskScope *s, Ref *r, int *id, const char **what);
const char *scope_ref_name(TaskScope *s, Ref *r);  /* "a.b[2].c" */
int scope_new_var(TaskScope *s, const char *name, Pos pos);
const char *expr_as_written(const Expr *e);        /* without the outer parentheses */

/* ---- the optimisation of one task ------------------------------------------- */
/* The same numbering as the runtime's NRT_AGG_* (nutrt.h). */
typedef enum { AGG_FINAL, AGG_INITIAL, AGG_MAX, AGG_MIN, AGG_INTEGRAL, AGG_MEAN, AGG_RATE } AggKind;

typedef struct OptAgg {
  AggKind kind;
  FExpr *arg;          /* sampled at every output point */
  int var;             /* hidden variable that holds the aggregate for the finish */
  Pos pos;
} OptAgg;

typedef struct OptVary {
  int param;
  double lo, hi, start;
  Pos pos;
} OptVary;

typedef struct Optim {
  VEC(OptVary) vary;
  VEC(OptAgg) aggs;
  FExpr *objective;            /* NULL when the task fits data */
  const char *objective_text;
  VEC(FExpr *) cons;           /* c <= 0, or h == 0 when cons_eq */
  VEC(bool) cons_eq;
  VEC(const char *) cons_text;
  const char *fit_path;        /* data file, resolved beside the .nut file */
  VEC(int) fit_vars;
  VEC(const char *) fit_names; /* column names = the names as written */
  const char *algorithm;
  double xtol, ftol, maxtime, penalty, fdstep;
  long maxeval;
  bool penalize;               /* on_failure = penalty */
  /* while resolving */
  TaskScope *scope;
  int depth;                   /* inside an aggregate's argument */
  bool static_point;           /* a static/steady task without a sweep */
} Optim;

/* ---- aggregates (flatten.c) ------------------------------------------------ */
/* While o is set (NULL: no longer), a call such as max(e) in an expression
 * resolved by scope_expr becomes the hidden variable of an aggregate in
 * o->aggs (integral(e) of a transient: of a hidden state). */
void scope_set_aggregates(TaskScope *s, Optim *o);
/* A hidden variable for an aggregate of arg, named as written: "max(fi)"
 * (text NULL: arg printed). */
int scope_new_agg(Model *m, Optim *o, AggKind kind, FExpr *arg, const char *text, Pos pos);

/* ---- optimize.c -------------------------------------------------------------- */
/* The task's vary/minimize/subject to/fit and settings into m->optim (NULL
 * when the task has none); fatal errors at file:line.  Called by
 * flatten_task once givens and finds are applied. */
void optim_flatten(Model *m, TaskScope *s);

/* The optimiser's tables and the sampling and finishing functions, as C
 * (flatten_task keeps them in m->optim_c, emit_c writes them before the
 * nrt_model; the model then names &optim). */
void optim_emit(Model *m, Buf *b);

#endif
