/*
 * model.h — the flat model (flatten.c) and the plan (graph.c, plan.c) that
 * emit.c turns into C.
 *
 * The flat model has no classes any more: a list of real variables with
 * dotted names, a list of parameters (runtime-overridable numbers and
 * expressions of them) and a list of relations over resolved expressions.
 */
#ifndef NUTC_MODEL_H
#define NUTC_MODEL_H

#include <stdio.h>

#include "ast.h"

/* ---- flat expressions ------------------------------------------------------- */
typedef enum {
  FX_NUM, FX_VAR, FX_PARAM, FX_TIME, FX_PRE, FX_CALL, FX_UNARY, FX_BINARY, FX_IF,
  FX_TABLE     /* table column at time: id = table index */
} FxKind;

/* builtin functions, in the order of builtin_names[] (flatten.c) */
typedef enum {
  FN_SIN, FN_COS, FN_TAN, FN_ASIN, FN_ACOS, FN_ATAN, FN_ATAN2, FN_EXP, FN_LOG,
  FN_LOG10, FN_SQRT, FN_ABS, FN_SIGN, FN_MIN, FN_MAX, FN_TANH, FN_SINH, FN_COSH,
  FN_POW, FN_HYPOT, FN_FLOOR, FN_ASINH, FN_ACOSH, FN_ATANH,
  FN_STEP, FN_RAMP, FN_SINE, FN_PULSE,
  FN_COUNT
} BuiltinFn;

typedef struct FExpr FExpr;
struct FExpr {         /* 40 bytes: models have millions */
  FxKind kind : 8;
  OpKind op : 8;       /* UNARY, BINARY */
  signed char konst;   /* emit.c: 0 not yet known, 1 numbers and parameters only, -1 not */
  unsigned char nargs; /* CALL (builtins take at most 64) */
  int id;              /* VAR var id, PARAM param id, PRE var id, CALL BuiltinFn, TABLE */
  union {
    double num;        /* NUM */
    FExpr **args;      /* CALL */
    FExpr *cond_;      /* IF: the condition; read it with fx_cond (NULL for other kinds) */
  };
  FExpr *a, *b;        /* operands; IF: cond ? a : b */
  Pos pos;
};
_Static_assert(sizeof(void *) != 8 || sizeof(FExpr) <= 40, "FExpr grew");
static inline FExpr *fx_cond(const FExpr *e) { return e && e->kind == FX_IF ? e->cond_ : NULL; }

/* ---- flat model ---------------------------------------------------------------- */
typedef struct FVar {
  const char *name;    /* dotted path, e.g. "drive.vel.p"; "der(x)" for derivatives */
  Pos pos;             /* (its description stays in the syntax tree: nothing here reads it) */
  FExpr *start;        /* start value (initial state / iteration guess), or NULL */
  int der_of : 31;     /* >= 0: this is der(var der_of) (ids stay below nutc_limits.elems, 10^8) */
  unsigned uses_pre : 1;  /* pre(this) occurs somewhere */
  int der;             /* >= 0: the var holding der(this): this is a state */
  FExpr *given;        /* task `given` value, or NULL */
} FVar;
/* one per variable, millions in a big model: keep it at 40 bytes */
_Static_assert(sizeof(void *) != 8 || sizeof(FVar) == 40, "FVar grew past 40 bytes");

typedef struct FParam {
  const char *name;
  Pos pos;
  FExpr *value;        /* NULL: no value (error if used) */
  double num;          /* value when it is a plain number */
  bool is_num;         /* value is a number (a default, not derived) */
  bool structural;     /* used for a size or index: fixed at compile time */
  const struct Unit *unit;   /* declared or given in (param A = 1 [mm2]), or NULL: -p, --params */
  bool given;          /* made for a given variable's number (not the model's) */
} FParam;

typedef enum { REL_EQ, REL_METHOD } RelKind;

typedef struct FSub {   /* a subtask [ins -> outs] of a method */
  int *ins; int nins;
  int *outs; int nouts;
} FSub;

/* A method's call: inputs are expressions (vars or params), outputs vars. */
typedef struct FMethod {
  const char *fn; Pos fn_pos;
  FExpr **ins; int nins;
  int *outs; int nouts;
  FSub *subs; int nsubs;
} FMethod;
extern FMethod fmethod_none;   /* an equation's: no inputs, outputs or subtasks */

typedef struct FRel {  /* 56 bytes: a model has millions of equations, few methods */
  RelKind kind;
  bool implied;        /* der(x) = y with x given: y follows from the signal */
  Pos pos;
  const char *text;    /* source text */
  const char *owner;   /* instance path that declared it ("" for the root) */
  FExpr *lhs, *rhs;    /* EQ */
  FMethod *meth;       /* METHOD; &fmethod_none for an equation */
} FRel;
_Static_assert(sizeof(void *) != 8 || sizeof(FRel) <= 56, "FRel grew");

typedef struct ElemPort {    /* a port: potential (A) and flow (B) var ids */
  const char *name;
  int vars[2];
} ElemPort;

typedef struct Elem {   /* an element instance with ports, for multi-port forms */
  const char *path;
  const char *cls;
  ElemPort *ports;      /* at most 8, in declaration order */
  int nports;
} Elem;

/* What index reduction (index.c) did to a transient model: relations from
 * nrels0 on are time derivatives of earlier ones, variables from nvars0 on
 * derivatives it introduced; the dependent states follow from the
 * constraints instead of being integrated. */
typedef struct IndexInfo {
  int nrels0, nvars0;
  int *base, *order;    /* per new relation r: base[r - nrels0] differentiated order[...] times */
  int *dep; int ndep;   /* the dependent states (var ids) */
  int *dep_rel;         /* per dependent: the constraint (or derivative) that gives it */
  int *dep_der;         /* per dependent: its derivative, now a dummy derivative (var id) */
  bool *is_dep;         /* per variable: a dependent state (solved without branch choices:
                           numerically from its last value where the inversion has several) */
  bool kept;            /* the constraints were redundant (index.c): their derivatives are
                           identities of the other relations, nothing was differentiated */
} IndexInfo;

/* A study (docs/studies.md): several sweeps (a grid, the first outermost),
 * a sweep of a transient, or random givens with `samples` (Monte Carlo).
 * Each dimension sets a parameter (a given variable's hidden one). */
typedef enum { DIM_SWEEP, DIM_NORMAL, DIM_UNIFORM, DIM_LOGNORMAL } DimKind;
typedef struct StudyDim { int param; DimKind kind; double a, b; long n; Pos pos; } StudyDim;
typedef struct Study {
  VEC(StudyDim) dims;
  long samples;                /* Monte Carlo: the points; 0: a grid */
  double seed;
  double *quantiles; int nquantiles;
} Study;

typedef struct Model {
  Program *prog;
  Task *task;
  Class *root;
  VEC(FVar) vars;
  VEC(int) rep;                /* per var: union-find parent (alias elimination); apart
                                  from vars, so that var_rep's walks stay in cache */
  VEC(FParam) params;
  VEC(FRel) rels;
  VEC(const char *) tables;   /* table("f.csv") paths, by id */
  VEC(Elem) elems;
  VEC(const char *) cfiles;
  /* task settings resolved */
  TaskKind kind;
  int *finds; int nfinds;      /* var ids (representatives) */
  const char **find_names;
  int *plots; int nplots;      /* indices into finds */
  const struct Unit **find_units, **plot_units;   /* per find, per plot: shown in (NULL: SI) */
  int sweep_param;             /* -1 if none */
  double sweep_a, sweep_b; int sweep_n;
  Study *study;                /* NULL: not a study (one sweep of a static task is the plain sweep above) */
  const char *method;          /* rk4 dopri5 cvode twolevel */
  const char *start;           /* transient: values | static | steady (where the states start) */
  double t0, t1, dt, rtol, atol;
  const char *output;
  const char *loop_solver;     /* newton | wegstein | kinsol | NULL (auto) */
  /* linear / frequency tasks (a transient plan analysed at its operating point) */
  TaskAnalysis analysis;
  bool at_steady;              /* at = steady */
  int *input_params; const char **input_names; int ninputs;
  double f1, f2, amplitude; int nfreq;
  bool sine;                   /* frequency: method = sine */
  /* optimisation (optimize.c): NULL when the task does not optimise */
  struct Optim *optim;
  const char *optim_c;         /* its tables and functions as C, for emit_c (optimize.c) */
  const char *lin_c;           /* linear/frequency: the exact derivatives as C, for linear_emit (lindiff.c) */
  const char *lin_note;        /* ... and what of them falls back to differences, in words (NULL: nothing) */
  const char *lin_orders;      /* ... the variables holding time derivatives of inputs, in words (NULL: none) */
  bool fmu;                    /* nutc fmu: a transient whose exact derivatives lindiff.c forms too, over the
                                  FMU's inputs (input_params), for fmi2GetDirectionalDerivative (fmu.c) */
  bool lin_odeps;              /* linear/frequency: the outputs' states are known (lindiff.c; the differences' column groups) */
  int *sine_der_params;        /* frequency, method = sine: per (r - 1) ninputs + k the parameter holding input k's
                                  r-th time derivative (-1: none enters), or NULL (lindiff.c) */
  int *extra_goals; int nextra_goals;   /* computed though not found (the objective reads them) */
  IndexInfo *index;            /* NULL: the task was planned as written */
  /* sample(e, T) (flatten.c): each call a hidden variable h = e, read as pre(h), whose
   * memory a transient updates only at t0 + k*T (emit.c); T > 0, a constant */
  VEC(struct Sample { int var; double period; }) samples;
} Model;

int var_rep(Model *m, int v);          /* union-find representative */

/* Size limits of one model (flatten.c), so that no input exhausts memory or
 * time: the size of one array, the variables + relations + instances of the
 * whole model, the iterations of all `for` loops.  The fuzzer lowers them. */
typedef struct NutcLimits { long array, elems, iterations; } NutcLimits;
extern NutcLimits nutc_limits;

/* Instantiate the task's class and produce the flat model, its optimisation
 * items included; fatal errors.  (optimize.c, over flatten.c's scope below.) */
Model *flatten_task(Program *prog, Task *task);
/* Only classes: check every class instantiates with defaults (nutc check). */
void flatten_check_class(Program *prog, Class *cls);
Task *find_task(Program *prog, const char *name, SrcFile *main_file);

/* ---- expression helpers (expr.c) ---------------------------------------------- */
FExpr *fx_num(double v, Pos pos);
FExpr *fx_var(int id, Pos pos);
FExpr *fx_bin(OpKind op, FExpr *a, FExpr *b, Pos pos);
FExpr *fx_un(OpKind op, FExpr *a, Pos pos);
FExpr *fx_call(BuiltinFn fn, FExpr **args, int nargs, Pos pos);
const char *builtin_name(BuiltinFn fn);
int builtin_arity(BuiltinFn fn);       /* -1: variable */
int builtin_lookup(const char *name);  /* -1 if none */
/* occurrences of var (by representative) in e; inside conditions counted apart */
int fx_count_var(Model *m, const FExpr *e, int var, bool *in_cond);
/* print as nut source (for plans) */
void fx_print(Model *m, Buf *b, const FExpr *e);
/* symbolic inversion: the expression for var from lhs = rhs, or NULL */
FExpr *fx_solve_for(Model *m, FExpr *lhs, FExpr *rhs, int var);
/* the same, NULL when it would choose a branch (a root, a principal value) */
FExpr *fx_solve_unique(Model *m, FExpr *lhs, FExpr *rhs, int var);
/* d e / d time, for expressions of time and parameters only; NULL if not possible */
FExpr *fx_time_derivative(Model *m, const FExpr *e);
/* d e / d time with the chain rule through variables: dvar gives d/dt of a
 * variable (its der(), a given's signal derivative), NULL if it has none */
typedef FExpr *(*FxDerVar)(void *ctx, int var, Pos pos);
FExpr *fx_derivative(Model *m, const FExpr *e, FxDerVar dvar, void *ctx);
/* The directional derivative of e at a fixed time (forward mode): dvar and
 * dparam give d of a variable and of a parameter (dparam NULL: parameters
 * are constant); signals and tables do not move.  NULL where e cannot be
 * differentiated (a signal whose arguments move, a variable dvar refuses). */
FExpr *fx_tangent(Model *m, const FExpr *e, FxDerVar dvar, FxDerVar dparam, void *ctx);
bool fx_has_time(const FExpr *e);
bool fx_param_only(FExpr *e);             /* numbers and parameters only (memoised in e->konst) */
bool fx_time_switch(const FExpr *e);     /* time compared with numbers and parameters */

/* ---- plan ------------------------------------------------------------------------- */
typedef enum {
  ST_ASSIGN,     /* var := expr (explicit, from symbolic solving or a given) */
  ST_SOLVE1,     /* solve rel for var numerically (1-D Newton) */
  ST_METHOD,     /* call the C method rel */
  ST_LOOP        /* algebraic loop */
} StepKind;

typedef struct Step Step;
typedef struct Loop {
  int id;
  int *tears; int ntears;      /* unknowns of the iteration */
  Step **inner; int ninner;    /* steps computing the other block vars from tears */
  int *resid; int nresid;      /* relations giving the residuals */
  int *resid_var;              /* per residual: -1 (equation lhs - rhs) or the torn
                                  output of a method (tear - method's value) */
  int *vars; int nvars;        /* all block vars */
  const char *solver;          /* "newton" | "kinsol" | "wegstein"; whole: "sparse" |
                                  "kinsol (sparse, KLU)" */
  bool whole;                  /* solved whole: every block var a tear, a sparse Jacobian */
  /* wegstein: residual i becomes the fixed-point map tears[wtear[i]] = wexpr[i]
   * (the relation solved for that tear; NULL: a method's torn output) */
  int *wtear;
  FExpr **wexpr;
} Loop;

struct Step {
  StepKind kind;
  int rel;                     /* relation index, -1 for givens */
  int var;                     /* ASSIGN, SOLVE1 */
  FExpr *expr;                 /* ASSIGN */
  const char *how;             /* "given", "symbolic", "numeric", "method", ... */
  Loop *loop;                  /* LOOP */
  int *subplans; int nsubplans;/* METHOD with subtasks: indices into Plan.subplans */
};

typedef struct StepVec { Step **data; int len, cap; } StepVec;

typedef struct Plan {
  Model *m;
  StepVec steps;
  bool *known;                 /* per var: known at the end */
  bool *is_input;              /* per var: known at the start */
  int nloops;
  int nstates;
  int *states;                 /* var ids of states (in y order) */
  int *pre_vars; int npre;     /* var ids with pre() memory */
  VEC(struct Plan *) subplans; /* for methods with subtasks */
  int sub_nins, sub_nouts; int *sub_ins, *sub_outs;  /* when this is a subplan */
  int nrels_used, nrels_pruned;
} Plan;

/* Plan the task (static/steady: the solve; transient: the right-hand side).
 * Fatal error with a structural diagnosis when a goal cannot be computed. */
Plan *plan_task(Model *m);
void plan_print(Plan *p, FILE *out);
/* Transient plans: true when the half bandwidths of d(ydot)/dy (states in
 * y order) are known, into *ml (below the diagonal) and *mu (structure.c). */
bool plan_band(Plan *p, int *ml, int *mu);
/* Transient plans: the sparse structure of d(ydot)/dy as compressed columns
 * (column j: the derivatives state j enters, rows ascending, the diagonal
 * always in), when it is sparse enough to pay (structure.c). */
bool plan_jac_pattern(Plan *p, int **colptr, int **rowind, int *nnz);
void graph_print_dot(Model *m, Plan *p, bool all, FILE *out);   /* dot.c */

/* ---- emit ----------------------------------------------------------------------------- */
void emit_c(Plan *p, FILE *out);
/* An expression as C over V[], P[] and t (optimize.c writes its own with it). */
void emit_fx_c(Model *m, Buf *b, const FExpr *e);
const char *emit_comment_safe(const char *s);   /* s safe inside a C comment */
void emit_check_params(Model *m);   /* the parameters can be computed in some order */
typedef VEC(double) DoubleVec;
/* stops.c: the integrator's stops of a transient plan (signal jumps, time switches, sample instants), sorted, each once */
void plan_stops(Model *m, Step **steps, int n, DoubleVec *stops);
/* index reduction's check in the simulator (consistent.c): a dependent state's own
 * start value against its constraint, in consistent_() */
bool consistent_checks_start(const Model *m);
void consistent_emit(Model *m, FILE *out);
/* what each computed variable's step read, for the message of a value that is not a number
 * (operands.c): nan_operands(), and with direct (states read from y) nan_states() */
void emit_operands(Plan *p, FILE *out, bool direct);
/* the variables a step reads (loops' inner steps included) and, with params, the parameters
 * as -1 - id; hints NULL or the partial functions it applies; and writer[v] = k for what step k
 * computes (operands.c, for lindiff.c too) */
void step_reads(Model *m, const Step *s, bool params, IntVec *out, int *hints);
void step_writes(Model *m, const Step *s, int k, int *writer);
/* linear and frequency tasks: the runtime's nrt_linear table, named `linear` (linear.c) */
void linear_emit(Plan *p, Buf *b);
/* ... and their exact derivatives, into m->lin_c and m->lin_note, before emit_c (lindiff.c) */
void lindiff_emit(Plan *p);
void lindiff_print(Plan *p, FILE *out);   /* for nutc plan: how A, B, C, D are formed */
/* declared units (unitemit.c): the nrt_unit tables into b, the model's fields naming
 * them into fields; output()'s row[i] = V[var], in find i's unit */
void units_emit_tables(const Model *m, Buf *b, Buf *fields);
void units_emit_output(const Model *m, int i, int var, Buf *b);
void study_emit(Model *m, Buf *b);   /* the nrt_study table (study.c) */
bool study_setting(const char *name);   /* samples, seed, quantiles: a study's, not an optimisation's (flatten.c) */

#endif
