/* test_parse.c — lexer and parser: the core language of DESIGN.md, the
 * tree it gives, precedence, member texts, doc comments, `use` resolution,
 * and the first line of error messages. */
#include "ast.h"
#include "check.h"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- helpers ------------------------------------------------------------------- */

static Program *cur_prog;
static SrcFile *cur_file;

static void run_parse(void *arg) {
  (void)arg;
  parse_file_into(cur_prog, cur_file);
}

/* Parses text as if it were the file `path`; NULL on a syntax error. */
static Program *parse_as(const char *path, const char *text) {
  cur_prog = xalloc(sizeof *cur_prog);
  cur_file = srcfile_from_string(path, text);
  return nutc_catch(run_parse, NULL) ? NULL : cur_prog;
}

static Program *parse(const char *text) { return parse_as("test.nut", text); }

/* The first line that parsing text writes to stderr ("" when it succeeds). */
static const char *first_error(const char *text) {
  char tmpl[] = "/tmp/nutc_test_parse_XXXXXX";
  int fd = mkstemp(tmpl);
  fflush(stderr);
  int saved = dup(2);
  dup2(fd, 2);
  Program *p = parse(text);
  fflush(stderr);
  dup2(saved, 2);
  close(saved);
  char line[1024] = "";
  FILE *f = fdopen(fd, "r");
  rewind(f);
  if (!fgets(line, sizeof line, f)) line[0] = 0;
  fclose(f);
  unlink(tmpl);
  line[strcspn(line, "\n")] = 0;
  if (p && line[0]) return xprintf("(parsed, but printed) %s", line);
  return xstrdup(line);
}

/* An equation's sides, which the parse leaves in its text (eq_sides, ast.h). */
static Member *sides(Member *m) {
  eq_sides(m, false);
  return m;
}

static const char *print(const Expr *e) {
  Buf b = {0};
  buf_puts(&b, "");
  expr_print(&b, e);
  const char *s = xstrdup(b.data);
  free(b.data);
  return s;
}

static const char *print_ref(Ref r) {
  Expr e = {.kind = EX_REF, .ref = r};
  return print(&e);
}

static const char *refs_text(const Ref *refs, int n) {
  Buf b = {0};
  buf_puts(&b, "");
  for (int i = 0; i < n; i++) buf_printf(&b, "%s%s", i ? ", " : "", print_ref(refs[i]));
  const char *s = xstrdup(b.data);
  free(b.data);
  return s;
}

/* The expression `src` as expr_print shows it (parsed as a parameter value). */
static const char *reprint(const char *src) {
  Program *p = parse(xprintf("class T { param x = %s; }", src));
  if (!p || p->classes.len != 1 || p->classes.data[0]->nmembers != 1) return "<parse error>";
  return print(p->classes.data[0]->members[0]->value);
}

static Class *class_named(Program *p, const char *name) {
  return p ? hashmap_get(&p->class_by_name, name) : NULL;
}

static Member *member_named(Class *c, const char *name) {
  for (int i = 0; c && i < c->nmembers; i++)
    if (c->members[i]->name && strcmp(c->members[i]->name, name) == 0) return c->members[i];
  return NULL;
}

static Task *task_named(Program *p, const char *name) {
  return p ? hashmap_get(&p->task_by_name, name) : NULL;
}

static const char *tmpdir;

static const char *write_file(const char *name, const char *text) {
  const char *path = xprintf("%s/%s", tmpdir, name);
  FILE *f = fopen(path, "w");
  fputs(text, f);
  fclose(f);
  return path;
}

/* ---- DESIGN.md, first block ------------------------------------------------------ */

static const char *design_block1 =
  "// line comment      /* block comment */\n"
  "use \"hydraulics.nut\";                     // include another file (relative path or NUTPATH)\n"
  "\n"
  "class Orifice super TwoPort {             // super: inheritance (several allowed, comma-separated)\n"
  "  param Cd = 0.62, A = 1e-6;              // parameters: known numbers, overridable per instance/task/run\n"
  "  var p1, p2, Q;                          // real variables\n"
  "  var x = 0.01;                           // \"= expr\": start value (initial state, or iteration guess)\n"
  "  var oil: Liquid;                        // a component: an instance of a class\n"
  "  var seg[N]: Pipe(l = 0.1);              // component array with modifications; N is a param\n"
  "  var p[N];                               // variable array\n"
  "  alias left = (p1, Q);                   // a port: a named tuple of variables\n"
  "  rel Q = Cd*A*sqrt(2/oil.rho)*sqrt(p1 - p2);   // equation, solved for whatever the plan needs\n"
  "  rel m*der(v) = F;                       // der(x): time derivative; x becomes a state\n"
  "  rel seg[1].left = left;                 // alias = alias: element-wise equality (a connection)\n"
  "  rel p1, p2 -> Q { orifice_q };          // method: C function computes Q from p1, p2\n"
  "  rel [x -> r], x0 -> xs { wegstein };    // method with a subtask [x -> r]\n"
  "  for i in 1 .. N-1 { rel seg[i].right = seg[i+1].left; }\n"
  "}\n"
  "\n"
  "task static_flow on Orifice(A = 2e-6) {   // a task: what to compute, on which class\n"
  "  given p1 = 21e6, p2 = 0.3e6;            // inputs: numbers or signals\n"
  "  find Q;                                 // requested outputs\n"
  "  static;                                 // static | steady | transient(...)\n"
  "}\n"
  "\n"
  "task step on ServoDrive {\n"
  "  given Uin = step(0, 5, 0.01), T = 0;    // step(from, to, at), also ramp, sine, pulse, table(\"f.csv\")\n"
  "  find fi, Iin;\n"
  "  transient(t1 = 0.5, dt = 1e-5, method = rk4);  // rk4 | dopri5 | cvode | twolevel; rtol, atol, t0\n"
  "  output \"step.csv\";                      // optional; default: CSV to standard output\n"
  "  plot fi, Iin;                           // optional SVG\n"
  "}\n";

static void test_design_classes(Program *p) {
  Class *c = class_named(p, "Orifice");
  if (!check_true("design1 class Orifice", c != NULL, "not found")) return;
  check_true("design1 super", c->nsupers == 1 && strcmp(c->supers[0].name, "TwoPort") == 0, "super TwoPort");
  check_true("design1 member count", c->nmembers == 16, xprintf("%d members", c->nmembers));
  static const MemberKind kinds[] = {M_PARAM, M_PARAM, M_VAR, M_VAR, M_VAR, M_VAR, M_VAR, M_VAR,
                                     M_VAR, M_ALIAS, M_EQ, M_EQ, M_EQ, M_METHOD, M_METHOD, M_FOR};
  int same = c->nmembers == 16;
  for (int i = 0; same && i < 16; i++) same = c->members[i]->kind == kinds[i];
  check_true("design1 member kinds", same, "kinds differ");

  Member *A = member_named(c, "A");
  check_str("design1 param A", A ? print(A->value) : NULL, "1e-06");
  check_true("design1 param pos", A && A->pos.line == 5 && A->pos.col == 20, "A at 5:20");
  Member *x = member_named(c, "x");
  check_str("design1 var start", x ? print(x->value) : NULL, "0.01");
  Member *oil = member_named(c, "oil");
  check_true("design1 component", oil && oil->type && strcmp(oil->type->name, "Liquid") == 0 &&
             oil->type->nmods == 0 && !oil->dim, "oil: Liquid");
  Member *seg = member_named(c, "seg");
  check_true("design1 component array", seg && seg->dim && seg->type && seg->type->nmods == 1 &&
             strcmp(seg->type->name, "Pipe") == 0, "seg[N]: Pipe(l = 0.1)");
  if (seg && seg->type && seg->type->nmods == 1) {
    check_str("design1 mod target", print_ref(seg->type->mods[0].target), "l");
    check_str("design1 mod value", print(seg->type->mods[0].value), "0.1");
    check_str("design1 array dim", print(seg->dim), "N");
  }
  Member *pv = member_named(c, "p");
  check_true("design1 real array", pv && pv->dim && !pv->type, "p[N]");
  Member *left = member_named(c, "left");
  check_str("design1 alias", left ? refs_text(left->refs, left->nrefs) : NULL, "p1, Q");

  Member *eq = c->members[10];
  check_str("design1 eq text", eq->text, "Q = Cd*A*sqrt(2/oil.rho)*sqrt(p1 - p2)");
  check_str("design1 eq lhs", print(sides(eq)->lhs), "Q");
  check_str("design1 eq rhs", print(sides(eq)->rhs), "(((Cd * A) * sqrt((2 / oil.rho))) * sqrt((p1 - p2)))");
  check_true("design1 eq pos is rel", eq->pos.line == 12 && eq->pos.col == 3, "rel at 12:3");
  check_str("design1 der", print(sides(c->members[11])->lhs), "(m * der(v))");
  check_str("design1 connection", print(sides(c->members[12])->lhs), "seg[1].left");

  Member *m = c->members[13];
  check_str("design1 method ins", refs_text(m->meth->ins, m->meth->nins), "p1, p2");
  check_str("design1 method outs", refs_text(m->meth->outs, m->meth->nouts), "Q");
  check_str("design1 method fn", m->meth->fn, "orifice_q");
  check_true("design1 method fn pos", m->meth->fn_pos.line == 15 && m->meth->fn_pos.col == 21, "fn at 15:21");
  check_str("design1 method text", m->text, "p1, p2 -> Q { orifice_q }");

  Member *w = c->members[14];
  check_true("design1 subtask", w->meth->nsubs == 1 && w->meth->subs[0].nins == 1 && w->meth->subs[0].nouts == 1,
             "one subtask x -> r");
  if (w->meth->nsubs == 1) {
    check_str("design1 subtask ins", refs_text(w->meth->subs[0].ins, w->meth->subs[0].nins), "x");
    check_str("design1 subtask outs", refs_text(w->meth->subs[0].outs, w->meth->subs[0].nouts), "r");
  }
  check_str("design1 subtask method ins", refs_text(w->meth->ins, w->meth->nins), "x0");
  check_str("design1 subtask method outs", refs_text(w->meth->outs, w->meth->nouts), "xs");
  check_str("design1 subtask method fn", w->meth->fn, "wegstein");
  check_str("design1 subtask text", w->text, "[x -> r], x0 -> xs { wegstein }");

  Member *f = c->members[15];
  check_str("design1 for var", f->name, "i");
  check_str("design1 for lo", print(f->lhs), "1");
  check_str("design1 for hi", print(f->rhs), "(N - 1)");
  check_true("design1 for body", f->nbody == 1 && f->body[0]->kind == M_EQ, "one equation");
  if (f->nbody == 1) check_str("design1 for body text", f->body[0]->text, "seg[i].right = seg[i+1].left");
}

static void test_design_tasks(Program *p) {
  Task *t = task_named(p, "static_flow");
  if (!check_true("design1 task static_flow", t != NULL, "not found")) return;
  check_true("design1 task on", strcmp(t->on.name, "Orifice") == 0 && t->on.nmods == 1, "on Orifice(A = 2e-6)");
  if (t->on.nmods == 1) check_str("design1 task mod", print(t->on.mods[0].value), "2e-06");
  check_true("design1 givens", t->ngivens == 2, "two givens");
  if (t->ngivens == 2) {
    check_str("design1 given p1", print(t->givens[0].value), "21000000");
    check_str("design1 given p2 name", print_ref(t->givens[1].target), "p2");
    check_str("design1 given p2", print(t->givens[1].value), "300000");
  }
  check_str("design1 find", refs_text(t->finds, t->nfinds), "Q");
  check_true("design1 static", t->kind_set && t->kind == TASK_STATIC, "static");

  Task *s = task_named(p, "step");
  if (!check_true("design1 task step", s != NULL, "not found")) return;
  check_true("design1 step givens", s->ngivens == 2, "two givens");
  if (s->ngivens == 2) check_str("design1 signal", print(s->givens[0].value), "step(0, 5, 0.01)");
  check_str("design1 step finds", refs_text(s->finds, s->nfinds), "fi, Iin");
  check_true("design1 transient", s->kind_set && s->kind == TASK_TRANSIENT && s->nsettings == 3, "3 settings");
  if (s->nsettings == 3) {
    check_str("design1 setting t1", s->settings[0].name, "t1");
    check_str("design1 setting dt", print(s->settings[1].value), "1e-05");
    check_true("design1 method is a ref", s->settings[2].value->kind == EX_REF, "EX_REF");
    check_str("design1 method", print(s->settings[2].value), "rk4");
  }
  check_str("design1 output", s->output, "step.csv");
  check_str("design1 plot", refs_text(s->plots, s->nplots), "fi, Iin");
  check_true("design1 task order", p->tasks.len == 2 && p->tasks.data[0] == t && p->tasks.data[1] == s, "in order");
}

static void test_design_block1(void) {
  write_file("hydraulics.nut", "class TwoPort { var p1, p2, Q; }\n");
  Program *p = parse_as(xprintf("%s/design1.nut", tmpdir), design_block1);
  if (!check_true("design1 parses", p != NULL, "parse error")) return;
  check_true("design1 used file parsed", p->files.len == 2 && class_named(p, "TwoPort"), "hydraulics.nut");
  check_true("design1 classes", p->classes.len == 2 && p->classes.data[0] == class_named(p, "TwoPort"),
             "TwoPort (used first), Orifice");
  test_design_classes(p);
  test_design_tasks(p);
}

/* ---- DESIGN.md, second block (its task body `{ ... }` filled in) ------------------- */

static const char *design_block2 =
  "class Liquid {\n"
  "  param T = 40, air = 0.005, rho15 = 870;\n"
  "  param alfa = (4 + 0.1*T)*1e-4;          // a parameter may be an expression of parameters\n"
  "  fun E(p) = 1/(1/(14*p + 1.84e9) + air/(p + 1e5));   // fun: a pure expression function\n"
  "  fun rho(p) = rho15/(1 + alfa*(T - 15))*(1 + p/E(p));\n"
  "}\n"
  "class Elastance {\n"
  "  param V = 1e-4;\n"
  "  var oil: Liquid;                        // left unbound: its own instance with defaults\n"
  "  var p, Q;\n"
  "  rel der(p) = oil.E(p)/V*Q;              // a component's fun, called at this element's pressure\n"
  "}\n"
  "class Drive {\n"
  "  var oil: HLP22(T = 40);                 // HLP22 super Liquid\n"
  "  var vel: Elastance(oil = oil), ver: Elastance(oil = oil, V = 2e-4);  // bound: the very same instance\n"
  "}\n"
  "task cold on Drive(oil: MIL5606(T = -20)) { find vel.p; static; }   // a modification may replace a component's\n"
  "                                                    // class by a subclass of the declared one\n";

static void test_design_block2(void) {
  Program *p = parse(design_block2);
  if (!check_true("design2 parses", p != NULL, "parse error")) return;
  Class *liq = class_named(p, "Liquid");
  check_true("design2 Liquid", liq && liq->nmembers == 6, "6 members");
  Member *alfa = member_named(liq, "alfa");
  check_str("design2 alfa", alfa ? print(alfa->value) : NULL, "((4 + (0.1 * T)) * 0.0001)");
  Member *E = member_named(liq, "E");
  check_true("design2 fun E", E && E->kind == M_FUN && E->nfparams == 1 && strcmp(E->fparams[0], "p") == 0,
             "fun E(p)");
  if (E) check_str("design2 fun E body", print(E->value),
                   "(1 / ((1 / ((14 * p) + 1840000000)) + (air / (p + 100000))))");
  Member *rho = member_named(liq, "rho");
  if (rho) check_str("design2 fun rho body", print(rho->value),
                     "((rho15 / (1 + (alfa * (T - 15)))) * (1 + (p / E(p))))");
  Class *el = class_named(p, "Elastance");
  Member *rel = el ? el->members[el->nmembers - 1] : NULL;
  check_str("design2 component fun call", rel ? print(sides(rel)->rhs) : NULL, "((oil.E(p) / V) * Q)");
  Class *dr = class_named(p, "Drive");
  Member *ver = member_named(dr, "ver");
  check_true("design2 bound component", ver && ver->type && ver->type->nmods == 2, "ver: Elastance(oil = oil, V = 2e-4)");
  if (ver && ver->type && ver->type->nmods == 2) {
    check_str("design2 binding", print(ver->type->mods[0].value), "oil");
    check_str("design2 second mod", print_ref(ver->type->mods[1].target), "V");
  }
  Task *t = task_named(p, "cold");
  check_true("design2 class choice", t && t->on.nmods == 1 && t->on.mods[0].type && !t->on.mods[0].value,
             "oil: MIL5606(...)");
  if (t && t->on.nmods == 1 && t->on.mods[0].type) {
    TypeRef *ty = t->on.mods[0].type;
    check_str("design2 class choice name", ty->name, "MIL5606");
    check_str("design2 nested mod", ty->nmods == 1 ? print(ty->mods[0].value) : NULL, "(-20)");
    check_str("design2 find dotted", refs_text(t->finds, t->nfinds), "vel.p");
  }
}

/* ---- expressions ------------------------------------------------------------------ */

static void test_precedence(void) {
  static const char *cases[][2] = {
    {"a + b * c", "(a + (b * c))"},
    {"a * b + c", "((a * b) + c)"},
    {"a - b - c", "((a - b) - c)"},
    {"a / b / c", "((a / b) / c)"},
    {"a - b + c", "((a - b) + c)"},
    {"2 ^ 3 ^ 2", "(2 ^ (3 ^ 2))"},
    {"-a ^ 2", "(-(a ^ 2))"},
    {"-a * b", "((-a) * b)"},
    {"a ^ -2", "(a ^ (-2))"},
    {"a ^ -b ^ c", "(a ^ (-(b ^ c)))"},
    {"-2 ^ -2", "(-(2 ^ (-2)))"},
    {"a * b ^ c", "(a * (b ^ c))"},
    {"a ^ b * c", "((a ^ b) * c)"},
    {"- - a", "(-(-a))"},
    {"a < b + c", "(a < (b + c))"},
    {"a + b >= c * d", "((a + b) >= (c * d))"},
    {"a == b and c != d", "((a == b) and (c != d))"},
    {"a or b and c", "(a or (b and c))"},
    {"a and b or c", "((a and b) or c)"},
    {"not a and b", "((not a) and b)"},
    {"not a < b", "(not (a < b))"},
    {"not not a", "(not (not a))"},
    {"a or b or c", "((a or b) or c)"},
    {"if a then b else c + 1", "(if a then b else (c + 1))"},
    {"if a then b else if c then d else e", "(if a then b else (if c then d else e))"},
    {"if a < 0 then -a else a", "(if (a < 0) then (-a) else a)"},
    {"(a + b) * c", "((a + b) * c)"},
    {"((a))", "a"},
    {"(a, b + 1, c)", "(a, (b + 1), c)"},
    {"f()", "f()"},
    {"max(a, b) + min(c, 1)", "(max(a, b) + min(c, 1))"},
    {"max(a, b, c, d)", "max(a, b, c, d)"},
    {"min(a, b, c, d, e, f(g, h, i, j, k))", "min(a, b, c, d, e, f(g, h, i, j, k))"},
    {"seg[i + 1].left.p", "seg[(i + 1)].left.p"},
    {"table(\"f.csv\")", "table(\"f.csv\")"},
    {"2 * (if a then 1 else 2)", "(2 * (if a then 1 else 2))"},
    {"a <= b", "(a <= b)"},
    {"a > -b", "(a > (-b))"},
    {"1 - -1", "(1 - (-1))"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++)
    check_str(xprintf("precedence '%s'", cases[i][0]), reprint(cases[i][0]), cases[i][1]);
}

static void test_numbers(void) {
  static const char *cases[][2] = {
    {"12", "12"}, {"0.5", "0.5"}, {".5", "0.5"}, {"1e-6", "1e-06"}, {"2.5E+3", "2500"},
    {"0.1", "0.1"}, {"1.", "1"}, {"1e-999", "0"}, {"0.30000000000000004", "0.30000000000000004"},
    {"3.141592653589793", "3.141592653589793"}, {"1e300", "1e+300"},
    {"\"a\\\"b\\\\c\\nd\\te\"", "\"a\\\"b\\\\c\\nd\\te\""},
  };
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++)
    check_str(xprintf("number %s", cases[i][0]), reprint(cases[i][0]), cases[i][1]);
}

static void test_positions(void) {
  Program *p = parse("class T {\n  param x = a +\tb * -c;\n}\n");
  Expr *e = p ? p->classes.data[0]->members[0]->value : NULL;
  if (!check_true("positions parse", e != NULL, "parse error")) return;
  check_true("binary pos is the operator", e->pos.line == 2 && e->pos.col == 15, xprintf("%d:%d", e->pos.line, e->pos.col));
  check_true("lhs pos", e->lhs->pos.col == 13, "a at col 13");
  check_true("tab counts one column", e->rhs->pos.col == 19 && e->rhs->lhs->pos.col == 17, "* at 19, b at 17");
  check_true("unary pos", e->rhs->rhs->kind == EX_UNARY && e->rhs->rhs->pos.col == 21, "- at 21");
  check_true("member pos is its name", p->classes.data[0]->members[0]->pos.col == 9, "x at col 9");
  check_true("class pos is its name", p->classes.data[0]->pos.line == 1 && p->classes.data[0]->pos.col == 7, "T at 1:7");
}

/* ---- lexer --------------------------------------------------------------------------- */

static void test_lexer(void) {
  SrcFile *f = srcfile_from_string("lex.nut", "for i in 1..N { x.y[2]->z <= >= == != } \"s\\\"q\" der time");
  Token *t = lex_file(f);
  static const char *want[] = {"for", "i", "in", "1", "..", "N", "{", "x", ".", "y", "[", "2", "]",
                               "->", "z", "<=", ">=", "==", "!=", "}", "\"s\\\"q\"", "der", "time"};
  int n = 0;
  bool same = true;
  for (; t[n].kind != TK_EOF; n++)
    if (n >= (int)(sizeof want / sizeof *want) || strcmp(t[n].text, want[n]) != 0) same = false;
  check_true("lex tokens", same && n == (int)(sizeof want / sizeof *want), xprintf("%d tokens", n));
  check_true("lex keyword kinds", t[0].kind == TK_KEYWORD && t[2].kind == TK_KEYWORD && t[1].kind == TK_IDENT,
             "for/in keywords, i ident");
  check_true("lex der and time are identifiers", t[21].kind == TK_IDENT && t[22].kind == TK_IDENT, "idents");
  check_true("lex 1..N number", t[3].kind == TK_NUM && t[3].num == 1 && t[4].kind == TK_PUNCT, "1 then ..");
  check_str("lex string value", t[20].str, "s\"q");
  check_true("lex interned", t[1].text == intern_str("i"), "interned");
  check_true("lex columns", t[4].pos.col == 11 && t[5].pos.col == 13, "'..' at 11, N at 13");
  check_true("lex eof", t[n].kind == TK_EOF, "EOF");

  Token *u = lex_file(srcfile_from_string("lex2.nut", "a\r\n\tb /* x\n y */ c // z\n"));
  check_true("lex CRLF and comments", u[0].pos.line == 1 && u[1].pos.line == 2 && u[1].pos.col == 2 &&
             u[2].pos.line == 3 && u[2].pos.col == 7 && u[3].kind == TK_EOF, "positions");
}

/* The parser pulls tokens one at a time: a relation's text is gathered as
 * its tokens go by, end of file sits right after the last token, errors
 * come in the order of the text, and long numbers are read whole. */
static void test_streaming(void) {
  Program *p = parse("class A {\n  rel a /* one */ +b\n    // two\n    /// three\n    = c*(d); /* end */\n}\n");
  Class *c = p ? class_named(p, "A") : NULL;
  if (check_true("streaming parse", c && c->nmembers == 1, "one member"))
    check_str("rel text across lines and comments", c->members[0]->text, "a +b = c*(d)");
  check_str("end of file after the last token, comments after it",
            first_error("class A {\n  param x = 1;\n// tail\n/* more */\n"),
            "test.nut:2:15: error: expected '}' before end of file, to close the '{' of line 1");
  check_str("a syntax error before a lexical one", first_error("class A { param x 1; } @"),
            "test.nut:1:19: error: expected '=' in parameter declaration");
  Buf num = {0};
  buf_puts(&num, "class A { param x = ");
  for (int i = 0; i < 100; i++) buf_putc(&num, '0');
  buf_puts(&num, "1.5e0; }");
  p = parse(num.data);
  free(num.data);
  c = p ? class_named(p, "A") : NULL;
  check_true("a 106-byte number", c && c->members[0]->value->num == 1.5, "1.5");
  p = parse("task t on A { xtol = 1e-6; algorithm = cobyla; }");
  Task *t = p ? task_named(p, "t") : NULL;
  check_true("name = value looks one token ahead", t && t->nopt_settings == 2, "two settings");
}

static void test_empty(void) {
  Program *p = parse("");
  check_true("empty file", p && p->classes.len == 0 && p->tasks.len == 0 && p->files.len == 1, "no error");
  p = parse("// only a comment\n/* and a block */\n/// a dangling doc comment\n");
  check_true("comments only", p && p->classes.len == 0, "no error");
  p = parse("\xef\xbb\xbf" "class A { }");
  check_true("utf-8 bom", p && p->classes.len == 1, "BOM skipped");
  p = parse("class A { var s = \"δ → ok\"; } /* é */ // ü\n");
  check_true("non-ascii in strings and comments", p && p->classes.len == 1, "accepted");
}

/* ---- members, docs, descriptions ------------------------------------------------------ */

static void test_docs_and_descr(void) {
  Program *p = parse(
    "/// A valve.\n"
    "/// Two lines.\n"
    "class Valve {\n"
    "  /** Opening area */\n"
    "  param A = 1e-4 \"opening area, m^2\", Cd \"discharge coefficient\";\n"
    "  /**\n"
    "   * Pressures.\n"
    "   * In Pa.\n"
    "   */\n"
    "  var p1 = 1e5 \"inlet\", p2: Liquid(T = 40) = 0 \"outlet\";\n"
    "  // not a doc comment\n"
    "  alias port = (p1, p2) \"a port\";\n"
    "  //// not a doc comment either\n"
    "  /// the flow law\n"
    "  rel   p1   -\n"
    "        p2 /* drop */ =  0 ;\n"
    "}\n"
    "/// the task\n"
    "task t on Valve { find p1; steady; }\n");
  Class *c = class_named(p, "Valve");
  if (!check_true("docs parse", c != NULL, "parse error")) return;
  check_str("class doc", c->doc, "A valve.\nTwo lines.");
  Member *A = member_named(c, "A"), *Cd = member_named(c, "Cd");
  check_str("block doc", A ? A->doc : NULL, "Opening area");
  check_str("doc for every declarator", Cd ? Cd->doc : NULL, "Opening area");
  check_str("descr after value", A ? A->descr : NULL, "opening area, m^2");
  check_true("param without value", Cd && !Cd->value, "no value");
  check_str("descr without value", Cd ? Cd->descr : NULL, "discharge coefficient");
  Member *p1 = member_named(c, "p1"), *p2 = member_named(c, "p2");
  check_str("javadoc block doc", p1 ? p1->doc : NULL, "Pressures.\nIn Pa.");
  check_str("var descr", p2 ? p2->descr : NULL, "outlet");
  check_true("var type start descr", p2 && p2->type && p2->value && p2->type->nmods == 1, "p2: Liquid(T = 40) = 0");
  Member *port = member_named(c, "port");
  check_true("plain comment is no doc", port && !port->doc, "NULL doc");
  check_str("alias descr", port ? port->descr : NULL, "a port");
  Member *rel = c->members[c->nmembers - 1];
  check_str("rel doc", rel->doc, "the flow law");
  check_str("rel text folded", rel->text, "p1 - p2 = 0");
  check_str("task doc", task_named(p, "t") ? task_named(p, "t")->doc : NULL, "the task");
  check_true("steady", task_named(p, "t") && task_named(p, "t")->kind == TASK_STEADY, "steady");
}

static void test_member_forms(void) {
  write_file("helpers.c", "int source(double *x);\n");
  Program *p = parse_as(xprintf("%s/forms.nut", tmpdir),
    "class M {\n"
    "  alias single = p;\n"
    "  alias a = (x[1], y.z), b = (u, v);\n"
    "  rel -> x { source };\n"
    "  rel [a -> b] -> c { with_sub };\n"
    "  rel [a, b -> c, d], [e -> f], g, h -> i, j { two_subs };\n"
    "  rel (a, b) = (c, d);\n"
    "  rel x = if t < 1 then 0 else 1;\n"
    "  fun zero() = 0;\n"
    "  fun hyp(a, b) = sqrt(a^2 + b^2);\n"
    "  for i in 1 .. n { for j in i .. n { rel m[i].c[j] = 0; } param q = i; }\n"
    "  use \"helpers.c\";\n"
    "  var big[2*N + 1];\n"
    "}\n");
  Class *c = class_named(p, "M");
  if (!check_true("member forms parse", c != NULL, "parse error")) return;
  check_true("member forms count", c->nmembers == 13, xprintf("%d", c->nmembers));
  if (c->nmembers != 13) return;
  check_true("alias single ref", c->members[0]->nrefs == 1, "one ref");
  check_str("alias refs", refs_text(c->members[1]->refs, c->members[1]->nrefs), "x[1], y.z");
  check_str("second alias", c->members[2]->name, "b");
  Member *src = c->members[3];
  check_true("method without inputs", src->kind == M_METHOD && src->meth->nins == 0 && src->meth->nouts == 1, "-> x");
  Member *ws = c->members[4];
  check_true("subtask then arrow", ws->kind == M_METHOD && ws->meth->nsubs == 1 && ws->meth->nins == 0, "[a -> b] -> c");
  Member *two = c->members[5];
  check_true("two subtasks", two->meth->nsubs == 2 && two->meth->subs[0].nins == 2 && two->meth->subs[0].nouts == 2 &&
             two->meth->nins == 2 && two->meth->nouts == 2, "[a, b -> c, d], [e -> f], g, h -> i, j");
  check_str("two subtasks text", two->text, "[a, b -> c, d], [e -> f], g, h -> i, j { two_subs }");
  check_str("tuple equation", print(sides(c->members[6])->lhs), "(a, b)");
  check_str("if equation", print(sides(c->members[7])->rhs), "(if (t < 1) then 0 else 1)");
  check_true("fun without params", c->members[8]->kind == M_FUN && c->members[8]->nfparams == 0, "zero()");
  check_true("fun two params", c->members[9]->nfparams == 2, "hyp(a, b)");
  Member *outer = c->members[10];
  check_true("nested for", outer->nbody == 2 && outer->body[0]->kind == M_FOR && outer->body[0]->nbody == 1 &&
             outer->body[1]->kind == M_PARAM, "for { for { rel } param }");
  if (outer->nbody == 2 && outer->body[0]->nbody == 1)
    check_str("nested for ref", print(sides(outer->body[0]->body[0])->lhs), "m[i].c[j]");
  check_true("use c in class", c->members[11]->kind == M_USE_C && strcmp(c->members[11]->name, "helpers.c") == 0 &&
             c->members[11]->path, "M_USE_C");
  check_true("use c recorded", p->cfiles.len == 1 && strstr(p->cfiles.data[0], "helpers.c"), "cfiles");
  check_str("array dim expr", print(c->members[12]->dim), "((2 * N) + 1)");
}

static void test_task_items(void) {
  Program *p = parse(
    "task opt on Servo(vel.V = 2e-4, seg[2].l = 0.3, oil: Oil) {\n"
    "  given Uin = sweep(0, 10, 11);\n"
    "  given x = 1, T = table(\"t.csv\");\n"
    "  find a, b.c;\n"
    "  find d;\n"
    "  static;\n"
    "  vary k in [0, 10] = 5, m in [-1, 1];\n"
    "  minimize (y - 1)^2;\n"
    "  subject to k < 8, m >= -0.5;\n"
    "  fit k, m to \"measured.csv\";\n"
    "  algorithm = bobyqa;\n"
    "  xtol = 1e-6;\n"
    "  maxeval = 200;\n"
    "}\n"
    "task tr on Servo { transient; find y; }\n"
    "task tr2 on Servo { transient(); find y; output \"o.csv\"; }\n");
  Task *t = task_named(p, "opt");
  if (!check_true("task items parse", t != NULL, "parse error")) return;
  check_true("task mods", t->on.nmods == 3 && t->on.mods[2].type, "3 mods");
  if (t->on.nmods == 3) check_str("task dotted mod", print_ref(t->on.mods[1].target), "seg[2].l");
  check_true("givens accumulate", t->ngivens == 3, xprintf("%d", t->ngivens));
  if (t->ngivens == 3) check_str("given table", print(t->givens[2].value), "table(\"t.csv\")");
  check_str("finds accumulate", refs_text(t->finds, t->nfinds), "a, b.c, d");
  check_true("varies", t->nvaries == 2 && t->varies[0].start && !t->varies[1].start, "2 varies");
  if (t->nvaries == 2) check_str("vary bounds", print(t->varies[1].lo), "(-1)");
  check_str("minimize", print(t->minimize), "((y - 1) ^ 2)");
  check_true("constraints", t->nconstraints == 2, "2");
  if (t->nconstraints == 2) check_str("constraint", print(t->constraints[1]), "(m >= (-0.5))");
  check_str("fit vars", refs_text(t->fit_vars, t->nfit_vars), "k, m");
  check_str("fit file", t->fit_file, "measured.csv");
  check_true("opt settings", t->nopt_settings == 3, "3");
  if (t->nopt_settings == 3) {
    check_str("opt algorithm", t->opt_settings[0].name, "algorithm");
    check_str("opt algorithm value", print(t->opt_settings[0].value), "bobyqa");
    check_str("opt maxeval", print(t->opt_settings[2].value), "200");
  }
  Task *tr = task_named(p, "tr"), *tr2 = task_named(p, "tr2");
  check_true("transient without settings", tr && tr->kind == TASK_TRANSIENT && tr->nsettings == 0, "transient;");
  check_true("transient()", tr2 && tr2->kind == TASK_TRANSIENT && tr2->nsettings == 0, "transient();");
  check_true("task without kind", p && !task_named(p, "x"), "absent");
}

/* ---- use, NUTPATH, C files ------------------------------------------------------------- */

static void test_use(void) {
  mkdir(xprintf("%s/lib", tmpdir), 0755);
  mkdir(xprintf("%s/inst", tmpdir), 0755);
  write_file("cyc_a.nut", "use \"cyc_b.nut\";\nclass CA { }\n");
  write_file("cyc_b.nut", "use \"cyc_a.nut\";\nuse \"./cyc_a.nut\";\nclass CB { }\n");
  write_file("cyc_a.c", "/* beside cyc_a.nut */\n");
  write_file("lib/libclass.nut", "class FromLib { }\n");
  write_file("inst/hydraulics2.nut", "class FromInstall { }\n");
  write_file("lib/ext.c", "int f(void);\n");

  const char *a = xprintf("%s/cyc_a.nut", tmpdir);
  Program *p = parse_program(&a, 1);
  check_true("use cycle once", p->files.len == 2 && p->classes.len == 2, xprintf("%d files", p->files.len));
  check_true("c file beside", p->cfiles.len == 1 && strstr(p->cfiles.data[0], "cyc_a.c"), "cyc_a.c");

  setenv("NUTPATH", xprintf("/nonexistent::%s/lib", tmpdir), 1);
  setenv("NUTC_CLASSES", xprintf("%s/inst", tmpdir), 1);
  p = parse_as(xprintf("%s/main.nut", tmpdir),
               "use \"libclass.nut\"; use \"hydraulics2.nut\"; use \"ext.c\"; use \"ext.c\";\n");
  check_true("NUTPATH search", p && class_named(p, "FromLib"), "found in lib/");
  check_true("NUTC_CLASSES search", p && class_named(p, "FromInstall"), "found in inst/");
  check_true("use c once", p && p->cfiles.len == 1 && p->cfiles.data[0][0] == '/', "absolute, once");
  unsetenv("NUTPATH");
  unsetenv("NUTC_CLASSES");
  check_str("use not found", first_error("use \"libclass.nut\";"),
            "test.nut:1:5: error: cannot find 'libclass.nut' (looked beside this file, along NUTPATH and among nutc's classes)");
}

/* ---- errors ------------------------------------------------------------------------------- */

static void test_errors(void) {
  static const char *cases[][2] = {
    {"class A { param x = 1 }", "test.nut:1:23: error: expected ';' after declaration"},
    {"class A { param x 1; }", "test.nut:1:19: error: expected '=' in parameter declaration"},
    {"class A { param x = (1 + ); }", "test.nut:1:26: error: expected expression before ')'"},
    {"class A { rel a < b < c = 0; }", "test.nut:1:21: error: comparisons do not chain"},
    {"class A { rel 2*a, b -> c { f }; }", "test.nut:1:16: error: expected a variable name in a method's input list"},
    {"class A { rel a, 2 -> c { f }; }", "test.nut:1:18: error: expected a variable name in a method's input list"},
    {"class A { for i in 1 { } }", "test.nut:1:22: error: expected '..' in 'for' range"},
    {"task t on A { static; steady; }", "test.nut:1:23: error: task kind already given"},
    {"task t on A { transient; static; }", "test.nut:1:26: error: task kind already given"},
    {"class A {", "test.nut:1:10: error: expected '}' before end of file, to close the '{' of line 1"},
    {"class A { var x\n}", "test.nut:2:1: error: expected ';' after declaration"},
    {"x = 1;", "test.nut:1:1: error: expected 'class', 'task' or 'use' before 'x'"},
    {"class A { param x = @; }", "test.nut:1:21: error: invalid character '@'"},
    {"class A { param x = 1e999; }", "test.nut:1:21: error: number out of range"},
    {"/* open", "test.nut:1:1: error: unterminated comment"},
    {"use \"abc\n\";", "test.nut:1:5: error: unterminated string"},
    {"class A { } class B { } class A { }", "test.nut:1:31: error: duplicate class 'A'"},
    {"task t on A { find x; output \"a\"; output \"b\"; }", "test.nut:1:35: error: 'output' already given in this task"},
    {"class A { rel x = 2 * if a then 1 else 2; }",
     "test.nut:1:23: error: an 'if' expression inside an operation needs parentheses"},
    {"class A { var x[1:2]; }", "test.nut:1:18: error: expected ']' after array size"},
    {"task t A { }", "test.nut:1:8: error: expected 'on' after the task name"},
    {"class A { rel [a -> b] c -> d { f }; }", "test.nut:1:24: error: expected ',' or '->' after subtask"},
    {"class A { rel a, b = c; }", "test.nut:1:20: error: expected '->' in method"},
    {"class A { rel a -> b, 2 { f }; }", "test.nut:1:23: error: expected a variable name in a method's output list before '2'"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++)
    check_str(xprintf("error '%s'", cases[i][0]), first_error(cases[i][0]), cases[i][1]);
}

/* Nesting is limited so that no input overflows the stack. */
static void test_depth(void) {
  int n = 1000;
  Buf ok = {0};
  buf_puts(&ok, "class A { param x = ");
  for (int i = 0; i < n; i++) buf_putc(&ok, '(');
  buf_putc(&ok, '1');
  for (int i = 0; i < n; i++) buf_putc(&ok, ')');
  buf_puts(&ok, "; }");
  check_true("1000 parentheses are fine", parse(ok.data) != NULL, "parse error");
  free(ok.data);

  Buf deep = {0};
  buf_puts(&deep, "class A { param x = ");
  for (int i = 0; i < 100000; i++) buf_putc(&deep, '(');
  check_str("100000 parentheses", first_error(deep.data), "test.nut:1:1021: error: nesting too deep (limit 1000)");
  free(deep.data);

  Buf un = {0};
  buf_puts(&un, "class A { param x = ");
  for (int i = 0; i < 50000; i++) buf_puts(&un, "not ");
  check_true("long not chain", strstr(first_error(un.data), "nesting too deep") != NULL, "depth error");
  un.len = 0;
  buf_puts(&un, "class A { param x = ");
  for (int i = 0; i < 50000; i++) buf_puts(&un, "-");
  check_true("long minus chain", strstr(first_error(un.data), "nesting too deep") != NULL, "depth error");
  check_str("minus before not", first_error("class A { param x = -not a; }"),
            "test.nut:1:22: error: expected expression before 'not'");
  free(un.data);

  Buf ifs = {0};
  buf_puts(&ifs, "class A { param x = ");
  for (int i = 0; i < 50000; i++) buf_puts(&ifs, "if a then b else ");
  check_true("long if chain", strstr(first_error(ifs.data), "nesting too deep") != NULL, "depth error");
  free(ifs.data);

  Buf fors = {0};
  buf_puts(&fors, "class A { ");
  for (int i = 0; i < 50000; i++) buf_puts(&fors, "for i in 1 .. 2 { ");
  check_true("deep for blocks", strstr(first_error(fors.data), "nesting too deep") != NULL, "depth error");
  free(fors.data);

  Buf wide = {0};
  buf_puts(&wide, "class A { param x = 0");
  for (int i = 0; i < 9999; i++) buf_puts(&wide, " + 1");
  buf_puts(&wide, "; }");
  check_true("long flat sums are fine", parse(wide.data) != NULL, "parse error");
  free(wide.data);

  /* the passes after parsing recurse along the chain: 10^5 terms overflowed them */
  Buf wider = {0};
  buf_puts(&wider, "class A { param x = 0");
  for (int i = 0; i < 100000; i++) buf_puts(&wider, " + 1");
  buf_puts(&wider, "; }");
  check_true("10^5-term sums stop at the limit",
             strstr(first_error(wider.data), "expression more than 10000 levels deep") != NULL, "height error");
  free(wider.data);
}

int main(void) {
  char tmpl[] = "/tmp/nutc_parse_XXXXXX";
  tmpdir = mkdtemp(tmpl);
  if (!tmpdir) { printf("FAIL test_parse: mkdtemp\n"); return 1; }
  unsetenv("NUTPATH");
  unsetenv("NUTC_CLASSES");
  test_design_block1();
  test_design_block2();
  test_precedence();
  test_numbers();
  test_positions();
  test_lexer();
  test_streaming();
  test_empty();
  test_docs_and_descr();
  test_member_forms();
  test_task_items();
  test_use();
  test_errors();
  test_depth();
  if (system(xprintf("rm -rf '%s'", tmpdir)) != 0) printf("FAIL cleanup\n");
  CHECK_DONE();
}
