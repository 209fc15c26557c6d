/* test_plan.c — the planner on small models: propagation order, symbolic
 * solving for every position of a variable (checked numerically), loops
 * and tearing, pruning, subtasks, structural diagnosis. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "graph.h"

static Model *model;
static Plan *plan;
static const char *source;
static const char *task_name;

static void build(void *unused) {
  (void)unused;
  Program *prog = xalloc(sizeof *prog);
  parse_file_into(prog, srcfile_from_string("test.nut", source));
  Task *t = find_task(prog, task_name, prog->files.data[0]);
  model = flatten_task(prog, t);
  plan = plan_task(model);
}

/* Plans src's task; returns 0 when planning succeeded. */
static int plan_src(const char *src, const char *task) {
  source = src; task_name = task;
  model = NULL; plan = NULL;
  return nutc_catch(build, NULL);
}

static int var_id(const char *name) {
  for (int v = 0; v < model->vars.len; v++)
    if (strcmp(model->vars.data[v].name, name) == 0) return var_rep(model, v);
  return -1;
}

/* Index of the step computing var name (-1 if none, or inside a loop) */
static int step_of(const char *name) {
  int v = var_id(name);
  for (int i = 0; i < plan->steps.len; i++) {
    Step *s = plan->steps.data[i];
    if ((s->kind == ST_ASSIGN || s->kind == ST_SOLVE1) && s->var == v) return i;
    if (s->kind == ST_METHOD) {
      FRel *r = &model->rels.data[s->rel];
      for (int k = 0; k < r->meth->nouts; k++)
        if (var_rep(model, r->meth->outs[k]) == v) return i;
    }
  }
  return -1;
}

/* ---- a tiny evaluator for checking solved forms ---------------------------------- */
static double vals[64];

static double eval(const FExpr *e) {
  switch (e->kind) {
  case FX_NUM: return e->num;
  case FX_VAR: return vals[var_rep(model, e->id)];
  case FX_PARAM: return model->params.data[e->id].num;
  case FX_UNARY: return e->op == OP_NEG ? -eval(e->a) : !eval(e->a);
  case FX_BINARY: {
    double a = eval(e->a), b = eval(e->b);
    switch (e->op) {
    case OP_ADD: return a + b; case OP_SUB: return a - b;
    case OP_MUL: return a * b; case OP_DIV: return a / b;
    case OP_POW: return pow(a, b);
    default: return NAN;
    }
  }
  case FX_CALL: {
    double a = eval(e->args[0]);
    switch (e->id) {
    case FN_SQRT: return sqrt(a);  case FN_EXP: return exp(a);
    case FN_LOG: return log(a);    case FN_LOG10: return log10(a);
    case FN_SIN: return sin(a);    case FN_ASIN: return asin(a);
    case FN_COS: return cos(a);    case FN_ACOS: return acos(a);
    case FN_TAN: return tan(a);    case FN_ATAN: return atan(a);
    case FN_SINH: return sinh(a);  case FN_ASINH: return asinh(a);
    case FN_TANH: return tanh(a);  case FN_ATANH: return atanh(a);
    case FN_COSH: return cosh(a);  case FN_ACOSH: return acosh(a);
    case FN_ABS: return fabs(a);   case FN_SIGN: return (a > 0) - (a < 0);
    default: return NAN;
    }
  }
  default: return NAN;
  }
}

/* For `rel EQ;` with x at some position: solve for x symbolically, put the
 * other variables at fixed values, evaluate x and check the residual. */
static void check_inversion(const char *name, const char *eq, double xtrue) {
  char src[512];
  snprintf(src, sizeof src,
           "class C { var x, a, b; rel %s; }\n"
           "task t on C { given a = 1.3, b = 0.7; find x; static; }\n", eq);
  char label[128];
  if (plan_src(src, "t") != 0) { snprintf(label, sizeof label, "invert.%s", name); check_true(label, 0, "did not plan"); return; }
  int x = var_id("x"), a = var_id("a"), b = var_id("b");
  vals[a] = 1.3; vals[b] = 0.7;
  Step *s = plan->steps.data[step_of("x")];
  snprintf(label, sizeof label, "invert.%s.symbolic", name);
  check_true(label, s->kind == ST_ASSIGN, "was not solved symbolically");
  if (s->kind != ST_ASSIGN) return;
  vals[x] = eval(s->expr);
  snprintf(label, sizeof label, "invert.%s.value", name);
  check_near(label, vals[x], xtrue, 1e-12, 1e-14);
  FRel *r = &model->rels.data[s->rel];
  snprintf(label, sizeof label, "invert.%s.residual", name);
  check_near(label, eval(r->lhs) - eval(r->rhs), 0, 0, 1e-12);
}

static void test_inversions(void) {
  double a = 1.3, b = 0.7;
  check_inversion("add_left", "x + a = b", b - a);
  check_inversion("add_right", "a + x = b", b - a);
  check_inversion("sub_left", "x - a = b", b + a);
  check_inversion("sub_right", "a - x = b", a - b);
  check_inversion("mul", "a*x = b", b / a);
  check_inversion("div_num", "x/a = b", a * b);
  check_inversion("div_den", "a/x = b", a / b);
  check_inversion("neg", "-x = b", -b);
  check_inversion("square", "x^2 = a", sqrt(a));     /* non-negative branch */
  check_inversion("cube_neg", "x^3 = -a", -cbrt(a)); /* odd power keeps the sign */
  check_inversion("recip_pow", "x^-1 = a", 1 / a);
  check_inversion("exponent", "a^x = b", log(b) / log(a));
  check_inversion("sqrt", "sqrt(x) = a", a * a);
  check_inversion("exp", "exp(x) = a", log(a));
  check_inversion("log", "log(x) = a", exp(a));
  check_inversion("log10", "log10(x) = a", pow(10, a));
  check_inversion("sin", "sin(x) = b", asin(b));
  check_inversion("asin", "asin(x) = b", sin(b));
  check_inversion("cos", "cos(x) = b", acos(b));
  check_inversion("tan", "tan(x) = a", atan(a));
  check_inversion("atan", "atan(x) = b", tan(b));
  check_inversion("sinh", "sinh(x) = a", asinh(a));
  check_inversion("tanh", "tanh(x) = b", atanh(b));
  check_inversion("cosh", "cosh(x) = a", acosh(a));
  check_inversion("nested", "a = b + 2*sqrt(3*x - b)", (pow((a - b) / 2, 2) + b) / 3);
  check_inversion("rhs_side", "b = a*exp(-x/a)", -a * log(b / a));
}

static void test_numeric_fallback(void) {
  /* x occurs twice: a 1-D Newton on the equation */
  plan_src("class C { var x, a; rel x + exp(x) = a; }\ntask t on C { given a = 3; find x; static; }\n", "t");
  check_true("numeric.twice", plan && plan->steps.data[step_of("x")]->kind == ST_SOLVE1, "not numeric");
  /* behind abs(): not invertible */
  plan_src("class C { var x, a; rel abs(x) = a; }\ntask t on C { given a = 3; find x; static; }\n", "t");
  check_true("numeric.abs", plan && plan->steps.data[step_of("x")]->kind == ST_SOLVE1, "not numeric");
}

static void test_propagation_order(void) {
  const char *src =
    "class C { var a, b, c, d; rel d = c + 1; rel c = b*2; rel b = a - 1; }\n"
    "task t on C { given a = 5; find d; static; }\n";
  plan_src(src, "t");
  check_true("order.b_before_c", plan && step_of("b") < step_of("c"), "b after c");
  check_true("order.c_before_d", plan && step_of("c") < step_of("d"), "c after d");
  check_true("order.no_loop", plan && plan->nloops == 0, "loop found");
}

static void test_pruning(void) {
  const char *src =
    "class C { var a, b, c, e; rel b = a + 1; rel c = a*2; rel e = c + b; }\n"
    "task t on C { given a = 5; find b; static; }\n";
  plan_src(src, "t");
  check_true("prune.keeps_goal", plan && step_of("b") >= 0, "b not computed");
  check_true("prune.drops_c", plan && step_of("c") < 0, "c computed though not needed");
  check_true("prune.drops_e", plan && step_of("e") < 0, "e computed though not needed");
}

static void test_loop_tearing(void) {
  /* a 3x3 linear loop: x + y + z = 6, x - y = -1 (y = x + 1), z = 2y - x; solution 1, 2, 3 */
  const char *src =
    "class C { var x, y, z, s; rel x + y + z = s; rel y - x = 1; rel z = 2*y - x; }\n"
    "task t on C { given s = 6; find x, y, z; static; }\n";
  plan_src(src, "t");
  int loops = 0, tears = 0;
  for (int i = 0; plan && i < plan->steps.len; i++)
    if (plan->steps.data[i]->kind == ST_LOOP) { loops++; tears += plan->steps.data[i]->loop->ntears; }
  check_true("loop.found", loops == 1, "no single loop");
  check_true("loop.one_tear", tears == 1, "a 3-variable loop should tear to one unknown");
}

static void test_subtask(void) {
  const char *src =
    "class C { var x, g, x0, xs, y; rel g = cos(x); rel [x -> g], x0 -> xs { wegstein }; rel y = 2*xs; }\n"
    "task t on C { given x0 = 1; find y; static; }\n";
  plan_src(src, "t");
  int s = plan ? step_of("xs") : -1;
  check_true("subtask.planned", s >= 0 && plan->steps.data[s]->nsubplans == 1, "no subplan");
  check_true("subtask.before_use", s >= 0 && s < step_of("y"), "method after its user");
}

static void test_diagnosis(void) {
  /* under-determined: b is free */
  int failed = plan_src("class C { var a, b, c; rel c = a + b; }\ntask t on C { given a = 1; find c; static; }\n", "t");
  check_true("diagnose.under", failed == 1, "an under-determined task planned");
  /* over-determined: every variable given */
  failed = plan_src("class C { var a, b, c; rel c = a + b; }\ntask t on C { given a = 1, b = 2, c = 4; find c; static; }\n", "t");
  check_true("diagnose.over", failed == 1, "an over-determined task planned");
  /* a goal that is well determined next to an under-determined part plans */
  failed = plan_src("class C { var a, c, u, w; rel c = a*2; rel u = w + 1; }\ntask t on C { given a = 1; find c; static; }\n", "t");
  check_true("diagnose.unrelated_free_part_ok", failed == 0, "a free unrelated part blocked the goal");
}

/* fx_print, the form messages and `nutc plan` show: parentheses only
 * where the parser needs them.  Each case prints as written (the minimal
 * form, by the grammar's precedence), and reading the print back gives the
 * same value and the same print. */
static void check_print(const char *name, const char *expr, const char *want) {
  char src[512], label[128];
  double value[2];
  char printed[2][256];
  for (int round = 0; round < 2; round++) {
    snprintf(src, sizeof src, "class C { var x, a, b; rel x = %s; }\n"
             "task t on C { given a = 1.3, b = 0.7; find x; static; }\n", round ? printed[0] : expr);
    snprintf(label, sizeof label, "print.%s.plans", name);
    if (plan_src(src, "t") != 0) { check_true(label, 0, round ? printed[0] : expr); return; }
    vals[var_id("a")] = 1.3; vals[var_id("b")] = 0.7;
    int k = step_of("x");
    if (k < 0 || plan->steps.data[k]->rel < 0) { check_true(label, 0, "no relation computes x"); return; }
    FRel *r = &model->rels.data[plan->steps.data[k]->rel];
    Buf b = {0};
    fx_print(model, &b, r->rhs);
    snprintf(printed[round], sizeof printed[round], "%s", b.data);
    free(b.data);
    value[round] = eval(r->rhs);
  }
  snprintf(label, sizeof label, "print.%s", name);
  check_str(label, printed[0], want);
  snprintf(label, sizeof label, "print.%s.reads_back", name);
  check_near(label, value[1], value[0], 1e-15, 0);
  snprintf(label, sizeof label, "print.%s.fixed_point", name);
  check_str(label, printed[1], printed[0]);
}

static void test_print(void) {
  check_print("redundant", "((a + b))", "a + b");
  check_print("left_assoc", "(a - b) - a", "a - b - a");
  check_print("right_operand", "a - (b - a)", "a - (b - a)");
  check_print("sum_times", "(a + b)*a", "(a + b) * a");
  check_print("quotient", "a/(b*a)", "a / (b * a)");
  check_print("product_over", "(a*b)/a", "a * b / a");
  check_print("neg_power", "-a^2", "-a^2");
  check_print("power_of_neg", "(-a)^2", "(-a)^2");
  check_print("power_right", "a^(b^2)", "a^b^2");
  check_print("power_left", "(a^b)^2", "(a^b)^2");
  check_print("neg_operand", "b * -a", "b * -a");
  check_print("neg_sum", "-(a + b)", "-(a + b)");
  check_print("call", "sqrt((a + b))*exp(-a)", "sqrt(a + b) * exp(-a)");
}

int main(void) {
  test_inversions();
  test_numeric_fallback();
  test_propagation_order();
  test_pruning();
  test_loop_tearing();
  test_subtask();
  test_diagnosis();
  test_print();
  CHECK_DONE();
}
