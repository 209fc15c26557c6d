/*
 * parse.c — recursive-descent parser: tokens of each file → classes and
 * tasks of one Program (see ast.h and docs/language.md for the grammar).
 *
 * Every syntax error is fatal (error_at) and points at the offending token.
 * The parser keeps one counter of nesting depth (parentheses, prefix
 * operators, exponents, `if` chains, modifications, `for` blocks) and stops
 * at a fixed limit, so that no input can overflow the C stack.
 */
#include "ast.h"
#include "units.h"

#include <ctype.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define MAX_DEPTH 1000

typedef struct Parser {
  Program *prog;
  SrcFile *file;
  Lexer lex;            /* tokens come on demand: a file's are never all held */
  Token tok;            /* the current token */
  Token next;           /* the one after it, when has_next (peek) */
  bool has_next;
  int depth;
  /* While recording, each consumed token's spelling goes to text (a
   * relation's source text, for plans); text_end is where the last one
   * ended in the source, to tell whether a blank goes between. */
  bool recording;
  VEC(char) text;
  const char *text_end;
  /* While a value that may end in a unit is read (param A = B [m2]), a `[`
   * after a blank starts the unit, not an index of the name before it. */
  bool unit_may_follow;
} Parser;

static Expr *expr(Parser *P);
static void drop_held(void);
static int member_list(Parser *P, const Token *lbrace, Member ***out);
static TypeRef *type_ref(Parser *P);

/* ---- token helpers ------------------------------------------------------------
 * Parsing functions keep the tokens they need later (a keyword for its
 * position and doc, a name) as copies: P->tok changes with every advance. */

/* Where the nodes go: a class body's to the tree pool (util.h), which main.c
 * gives back once the task is flattened, the sides of its equations to the
 * pool of one equation at a time (eq_sides reads them again); a task's, and
 * names and texts, to the arena (a model keeps those). */
typedef enum { NODES_ARENA, NODES_TREE, NODES_EQ } NodePool;
static NodePool nodes_to;
static void *node_alloc(size_t size) {
  return nodes_to == NODES_TREE ? tree_alloc(size) : nodes_to == NODES_EQ ? eq_alloc(size) : xalloc(size);
}

static bool equal(const Token *t, TokenId id) { return t->id == id; }

static bool at(Parser *P, TokenId id) { return P->tok.id == id; }

/* The token after the current one (a task item looks one further). */
static const Token *peek(Parser *P) {
  if (!P->has_next) {
    lex_next(&P->lex, &P->next);
    P->has_next = true;
  }
  return &P->next;
}

static void record(Parser *P, const Token *t) {
  int need = P->text.len + 1 + t->len;
  if (need > P->text.cap) {
    int cap = 2 * need;
    P->text.data = xrealloc_arr(P->text.data, (size_t)P->text.cap, (size_t)cap, 1);
    P->text.cap = cap;
  }
  if (P->text_end && P->text_end != t->loc) P->text.data[P->text.len++] = ' ';
  memcpy(P->text.data + P->text.len, t->loc, (size_t)t->len);
  P->text.len += t->len;
  P->text_end = t->loc + t->len;
}

/* Consumes the current token and returns it. */
static Token advance(Parser *P) {
  Token t = P->tok;
  if (t.kind == TK_EOF) return t;
  if (P->recording) record(P, &t);
  if (P->has_next) {
    P->tok = P->next;
    P->has_next = false;
  } else {
    lex_next(&P->lex, &P->tok);
  }
  return t;
}

/* The tokens consumed from here to end_text, white space and comments
 * between them folded to one blank. */
static void start_text(Parser *P) {
  P->recording = true;
  P->text.len = 0;
  P->text_end = NULL;
}

static const char *end_text(Parser *P) {
  P->recording = false;
  return P->text.len ? xstrndup(P->text.data, (size_t)P->text.len) : "";
}

static bool consume(Parser *P, TokenId id) {
  if (!at(P, id)) return false;
  advance(P);
  return true;
}

/* How a token is named in a message: 'x', or end of file. */
static const char *tok_desc(const Token *t) {
  if (t->kind == TK_EOF) return "end of file";
  if (t->len > 40) return xprintf("'%.37s...'", t->loc);
  return xprintf("'%.*s'", t->len, t->loc);
}

/* expect(P, TOK_SEMI, "after declaration") → "expected ';' after declaration";
 * without a context the message names the token found instead. */
static Token expect(Parser *P, TokenId id, const char *context) {
  if (!at(P, id)) {
    const char *s = token_spelling(id);
    if (context) error_at(P->tok.pos, "expected '%s' %s", s, context);
    error_at(P->tok.pos, "expected '%s' before %s", s, tok_desc(&P->tok));
  }
  return advance(P);
}

/* A name: `what` says which ("class name", "parameter name"...). */
static Token expect_name(Parser *P, const char *what) {
  const Token *t = &P->tok;
  if (t->kind == TK_IDENT) return advance(P);
  if (t->kind == TK_KEYWORD) error_at(t->pos, "expected %s, but '%s' is a keyword", what, t->text);
  error_at(t->pos, "expected %s before %s", what, tok_desc(t));
}

static Token expect_string(Parser *P, const char *what) {
  if (P->tok.kind != TK_STR) error_at(P->tok.pos, "expected %s before %s", what, tok_desc(&P->tok));
  return advance(P);
}

/* Blocks and nested expressions go through enter/leave. */
static void enter(Parser *P) {
  if (++P->depth > MAX_DEPTH) error_at(P->tok.pos, "nesting too deep (limit %d)", MAX_DEPTH);
}

static void leave(Parser *P) { P->depth--; }

/* The closing `}` of a block opened by lbrace. */
static void expect_rbrace(Parser *P, const Token *lbrace) {
  if (at(P, TOK_RBRACE)) { advance(P); return; }
  if (P->tok.kind == TK_EOF)
    error_at(P->tok.pos, "expected '}' before end of file, to close the '{' of line %d",
             lbrace->pos.line);
  error_at(P->tok.pos, "expected '}' before %s", tok_desc(&P->tok));
}

/* ---- units -------------------------------------------------------------------
 * A unit is written in square brackets after a declared name or a value:
 * `var p1 [Pa]`, `param nu = 46 [cSt]`.  An array size sits right after
 * its name (`var p[N]`); a `[` after a blank is a unit (`var F [N]`). */

static bool blank_before(const Token *t) {
  return t->pos.file && t->loc > pos_file(t->pos)->text && isspace((unsigned char)t->loc[-1]);
}

/* [ "[" unit "]" ] — the unit's text is taken as written (L/min, N*m/rad,
 * m^2 are no tokens of the language) and read by UDUNITS-2. */
static UnitSpec unit_spec(Parser *P) {
  UnitSpec u = {0};
  if (!at(P, TOK_LBRACKET) || P->has_next) return u;
  Token text;
  lex_unit(&P->lex, &text);
  u.pos = text.pos;
  u.unit = unit_parse(text.str, text.pos);
  lex_next(&P->lex, &P->tok);
  return u;
}

static Expr *new_expr(ExprKind kind, Pos pos);
static Expr *new_binary(OpKind op, Pos pos, Expr *lhs, Expr *rhs);

static Expr *num_expr(double v, Pos pos) {
  Expr *e = new_expr(EX_NUM, pos);
  e->num = v;
  return e;
}

static bool is_call2(const Expr *e, const char *name) {
  return e->kind == EX_CALL && e->ref.nsegs == 1 && strcmp(e->ref.segs[0].name, name) == 0 && e->nargs == 2;
}

/* The value e, written in unit u, in SI: a number is converted here, once;
 * sweep(a, b, n) and uniform(a, b) convert their ends, normal(mean, sd) its
 * mean (the sd only scales), lognormal(mu, sigma) shifts mu by log(scale)
 * (docs/studies.md); anything else becomes scale*e + offset. */
static Expr *in_si(Expr *e, UnitSpec u) {
  if (!e || !u.unit || u.unit->identity) return e;
  if (e->kind == EX_NUM) { e->num = unit_to_si(u.unit, e->num); return e; }
  if (e->kind == EX_UNARY && e->op == OP_NEG && e->lhs->kind == EX_NUM)
    return num_expr(unit_to_si(u.unit, -e->lhs->num), e->pos);
  if (e->kind == EX_CALL && e->ref.nsegs == 1 && strcmp(e->ref.segs[0].name, "sweep") == 0 && e->nargs == 3) {
    e->args[0] = in_si(e->args[0], u);
    e->args[1] = in_si(e->args[1], u);
    return e;
  }
  if (is_call2(e, "uniform")) { e->args[0] = in_si(e->args[0], u); e->args[1] = in_si(e->args[1], u); return e; }
  if (is_call2(e, "normal")) {   /* the mean converts, the spread only scales */
    e->args[0] = in_si(e->args[0], u);
    e->args[1] = new_binary(OP_MUL, u.pos, e->args[1], num_expr(u.unit->scale, u.pos));
    return e;
  }
  if (is_call2(e, "lognormal")) {   /* log(scale*x) = log(scale) + log(x) */
    e->args[0] = new_binary(OP_ADD, u.pos, e->args[0], num_expr(log(u.unit->scale), u.pos));
    return e;
  }
  Expr *r = new_binary(OP_MUL, u.pos, e, num_expr(u.unit->scale, u.pos));
  if (u.unit->offset) r = new_binary(OP_ADD, u.pos, r, num_expr(u.unit->offset, u.pos));
  return r;
}

/* A value that may end in its unit: `= 210 [bar]`.  *unit is the declared
 * one (var p [Pa] = 2 [bar]): the value's unit converts the value and must
 * have its dimension; without a declared unit it becomes the declared one. */
static Expr *value_with_unit(Parser *P, UnitSpec *unit) {
  bool was = P->unit_may_follow;
  P->unit_may_follow = true;
  Expr *e = expr(P);
  P->unit_may_follow = was;
  UnitSpec own = unit_spec(P);
  if (!own.unit) return in_si(e, *unit);
  if (unit->unit && !dim_equal(unit->unit->dim, own.unit->dim))
    error_at(own.pos, "a value in %s (%s) for a quantity declared in %s (%s)", own.unit->text,
             dim_text(own.unit->dim), unit->unit->text, dim_text(unit->unit->dim));
  if (!unit->unit) *unit = own;
  return in_si(e, own);
}

/* ---- references -------------------------------------------------------------- */

/* a.b[expr].c — one optional index per name. */
static Ref ref(Parser *P, const char *what) {
  VEC(RefSeg) segs = {0};
  RefSeg first[4];      /* most references have one or two names: no vector */
  int nfirst = 0;
  Ref r = {0};
  do {
    Token name = expect_name(P, what);
    RefSeg seg = {name.text, NULL, name.pos};
    if (at(P, TOK_LBRACKET) && !(P->unit_may_follow && blank_before(&P->tok))) {
      enter(P);
      advance(P);
      seg.index = expr(P);
      expect(P, TOK_RBRACKET, "after array index");
      leave(P);
      if (at(P, TOK_LBRACKET)) error_at(P->tok.pos, "only one index per name is allowed");
    }
    if (nfirst < 4 && !segs.data) first[nfirst++] = seg;
    else {
      for (int i = 0; i < nfirst; i++) vec_push(&segs, first[i]);
      nfirst = 0;
      vec_push(&segs, seg);
    }
    what = "name after '.'";
  } while (consume(P, TOK_DOT));
  if (segs.data) { r.segs = segs.data; r.nsegs = segs.len; return r; }
  r.segs = node_alloc(sizeof *r.segs * (size_t)nfirst);
  memcpy(r.segs, first, sizeof *r.segs * (size_t)nfirst);
  r.nsegs = nfirst;
  return r;
}

/* ref {, ref} */
static Ref *ref_list(Parser *P, const char *what, int *n) {
  VEC(Ref) refs = {0};
  do vec_push(&refs, ref(P, what));
  while (consume(P, TOK_COMMA));
  *n = refs.len;
  return refs.data;
}

/* name [unit] {, name [unit]} appended to *list (finds, plots), each with its
 * unit (or none) in *units. */
static void append_outputs(Parser *P, const char *what, Ref **list, UnitSpec **units, int *n) {
  VEC(Ref) refs = {0};
  VEC(UnitSpec) us = {0};
  bool was = P->unit_may_follow;
  P->unit_may_follow = true;
  do {
    vec_push(&refs, ref(P, what));
    vec_push(&us, unit_spec(P));
  } while (consume(P, TOK_COMMA));
  P->unit_may_follow = was;
  *list = xrealloc_arr(*list, (size_t)*n, (size_t)(*n + refs.len), sizeof **list);
  *units = xrealloc_arr(*units, (size_t)*n, (size_t)(*n + refs.len), sizeof **units);
  memcpy(*list + *n, refs.data, (size_t)refs.len * sizeof *refs.data);
  memcpy(*units + *n, us.data, (size_t)us.len * sizeof *us.data);
  *n += refs.len;
}

/* ---- expressions -------------------------------------------------------------- */

static Expr *new_expr(ExprKind kind, Pos pos) {
  Expr *e = node_alloc(sizeof *e);
  e->kind = kind;
  e->pos = pos;
  e->height = 1;
  return e;
}

/* e made again where nodes go now (a method's inputs, first read as an
 * equation's left side into the pool of one equation). */
static Expr *expr_copy(const Expr *e) {
  if (!e) return NULL;
  Expr *c = node_alloc(sizeof *c);
  *c = *e;
  switch (e->kind) {
  case EX_REF: case EX_CALL: case EX_TUPLE:
    if (e->kind != EX_TUPLE) {
      c->ref.segs = node_alloc(sizeof *c->ref.segs * (size_t)e->ref.nsegs);
      for (int i = 0; i < e->ref.nsegs; i++) {
        c->ref.segs[i] = e->ref.segs[i];
        c->ref.segs[i].index = expr_copy(e->ref.segs[i].index);
      }
    }
    if (e->nargs) {
      c->args = node_alloc(sizeof *c->args * (size_t)e->nargs);
      for (int i = 0; i < e->nargs; i++) c->args[i] = expr_copy(e->args[i]);
    }
    break;
  case EX_UNARY: case EX_BINARY: case EX_IF:
    c->lhs = expr_copy(e->lhs);
    c->rhs = expr_copy(e->rhs);
    c->cond = expr_copy(e->cond);
    break;
  default: break;
  }
  return c;
}

/* The passes after parsing walk expressions recursively: a chain of
 * operators (a sum of 10^5 terms) is as deep as it is long, and nesting
 * (limited by enter) adds to it. */
#define MAX_HEIGHT 10000
_Static_assert(MAX_HEIGHT < 0xffff, "Expr.height has 16 bits");
static int height(const Expr *e) { return e ? e->height : 0; }
static void grow(Expr *e, const Expr *kid) {
  if (height(kid) + 1 > e->height) e->height = height(kid) + 1;
  if (e->height > MAX_HEIGHT)
    error_at(e->pos, "expression more than %d levels deep (the limit; each operator of a chain is a level): "
             "split it", MAX_HEIGHT);
}

/* pos: the operator's */
static Expr *new_binary(OpKind op, Pos pos, Expr *lhs, Expr *rhs) {
  Expr *e = new_expr(EX_BINARY, pos);
  e->op = op;
  e->lhs = lhs;
  e->rhs = rhs;
  grow(e, lhs); grow(e, rhs);
  return e;
}

static Expr *new_unary(OpKind op, Pos pos, Expr *operand) {
  Expr *e = new_expr(EX_UNARY, pos);
  e->op = op;
  e->lhs = operand;
  grow(e, operand);
  return e;
}

static void grow_ref(Expr *e, const Ref *r) {
  for (int i = 0; i < r->nsegs; i++) grow(e, r->segs[i].index);
}

/* ( expr ) or the tuple ( expr, expr, ... ) */
static Expr *paren(Parser *P) {
  enter(P);
  Pos lparen = advance(P).pos;
  Expr *e = expr(P);
  if (at(P, TOK_COMMA)) {
    VEC(Expr *) elems = {0};
    vec_push(&elems, e);
    while (consume(P, TOK_COMMA)) vec_push(&elems, expr(P));
    e = new_expr(EX_TUPLE, lparen);
    e->args = elems.data;
    e->nargs = elems.len;
    for (int i = 0; i < e->nargs; i++) grow(e, e->args[i]);
  }
  expect(P, TOK_RPAREN, "to close '('");
  leave(P);
  return e;
}

/* ref ( [expr {, expr}] ) — the arguments in an array of their own size (a
 * vector's first 8 would be most of a big model's der(x) calls' memory). */
static Expr *call(Parser *P, Ref callee) {
  Expr *e = new_expr(EX_CALL, ref_pos(&callee));
  e->ref = callee;
  enter(P);
  advance(P);
  Expr *few[4];
  VEC(Expr *) many = {0};
  int n = 0;
  if (!at(P, TOK_RPAREN)) {
    do {
      Expr *arg = expr(P);
      if (n < 4) few[n] = arg;
      else {
        for (int i = 0; n == 4 && i < 4; i++) vec_push(&many, few[i]);
        vec_push(&many, arg);
      }
      n++;
    } while (consume(P, TOK_COMMA));
  }
  expect(P, TOK_RPAREN, "after function arguments");
  leave(P);
  if (n > 4) e->args = many.data;
  else if (n) {
    e->args = node_alloc(sizeof *e->args * (size_t)n);
    memcpy(e->args, few, sizeof *e->args * (size_t)n);
  }
  e->nargs = n;
  grow_ref(e, &callee);
  for (int i = 0; i < e->nargs; i++) grow(e, e->args[i]);
  return e;
}

/* primary = number | string | ref | call | "(" expr ")" | tuple */
static Expr *primary(Parser *P) {
  const Token *t = &P->tok;
  if (t->kind == TK_NUM) {
    Expr *e = new_expr(EX_NUM, t->pos);
    e->num = t->num;
    advance(P);
    return e;
  }
  if (t->kind == TK_STR) {
    Expr *e = new_expr(EX_STR, t->pos);
    e->str = t->str;
    advance(P);
    return e;
  }
  if (t->kind == TK_IDENT) {
    Ref r = ref(P, "name");
    if (at(P, TOK_LPAREN)) return call(P, r);
    Expr *e = new_expr(EX_REF, ref_pos(&r));
    e->ref = r;
    grow_ref(e, &r);
    return e;
  }
  if (equal(t, TOK_LPAREN)) return paren(P);
  if (equal(t, TOK_IF))
    error_at(t->pos, "an 'if' expression inside an operation needs parentheses");
  error_at(t->pos, "expected expression before %s", tok_desc(t));
}

static Expr *unary(Parser *P);

/* power = primary [ "^" exponent ];  exponent = "-" exponent | power.
 * Right associative, and tighter than a unary minus on its left:
 * -a^2 = -(a^2), 2^3^2 = 2^(3^2), a^-2 = a^(-2). */
static Expr *exponent(Parser *P) {
  enter(P);
  Expr *e;
  if (at(P, TOK_MINUS)) {
    Pos minus = advance(P).pos;
    e = new_unary(OP_NEG, minus, exponent(P));
  } else {
    e = primary(P);
    if (at(P, TOK_CARET)) {
      Pos op = advance(P).pos;
      e = new_binary(OP_POW, op, e, exponent(P));
    }
  }
  leave(P);
  return e;
}

static Expr *power(Parser *P) {
  Expr *e = primary(P);
  if (at(P, TOK_CARET)) {
    Pos op = advance(P).pos;
    e = new_binary(OP_POW, op, e, exponent(P));
  }
  return e;
}

/* unary = "-" unary | power */
static Expr *unary(Parser *P) {
  if (!at(P, TOK_MINUS)) return power(P);
  enter(P);
  Pos minus = advance(P).pos;
  Expr *e = new_unary(OP_NEG, minus, unary(P));
  leave(P);
  return e;
}

/* mul = unary { ("*" | "/") unary } */
static Expr *mul(Parser *P) {
  Expr *e = unary(P);
  for (;;) {
    Pos op = P->tok.pos;
    if (consume(P, TOK_STAR)) e = new_binary(OP_MUL, op, e, unary(P));
    else if (consume(P, TOK_SLASH)) e = new_binary(OP_DIV, op, e, unary(P));
    else return e;
  }
}

/* add = mul { ("+" | "-") mul } */
static Expr *add(Parser *P) {
  Expr *e = mul(P);
  for (;;) {
    Pos op = P->tok.pos;
    if (consume(P, TOK_PLUS)) e = new_binary(OP_ADD, op, e, mul(P));
    else if (consume(P, TOK_MINUS)) e = new_binary(OP_SUB, op, e, mul(P));
    else return e;
  }
}

static bool comparison_op(const Token *t, OpKind *op) {
  static const struct { TokenId id; OpKind op; } ops[] = {
    {TOK_LT, OP_LT}, {TOK_LE, OP_LE}, {TOK_GT, OP_GT}, {TOK_GE, OP_GE}, {TOK_EQEQ, OP_EQ}, {TOK_NE, OP_NE},
  };
  for (size_t i = 0; i < sizeof ops / sizeof *ops; i++)
    if (equal(t, ops[i].id)) { *op = ops[i].op; return true; }
  return false;
}

/* compare = add [ cmp-op add ] — comparisons do not chain. */
static Expr *compare(Parser *P) {
  Expr *e = add(P);
  OpKind op;
  if (!comparison_op(&P->tok, &op)) return e;
  Pos optok = advance(P).pos;
  e = new_binary(op, optok, e, add(P));
  if (comparison_op(&P->tok, &op)) error_at(P->tok.pos, "comparisons do not chain");
  return e;
}

/* not = "not" not | compare */
static Expr *not_expr(Parser *P) {
  if (!at(P, TOK_NOT)) return compare(P);
  enter(P);
  Pos op = advance(P).pos;
  Expr *e = new_unary(OP_NOT, op, not_expr(P));
  leave(P);
  return e;
}

/* and = not { "and" not } */
static Expr *and_expr(Parser *P) {
  Expr *e = not_expr(P);
  while (at(P, TOK_AND)) {
    Pos op = advance(P).pos;
    e = new_binary(OP_AND, op, e, not_expr(P));
  }
  return e;
}

/* or = and { "or" and } */
static Expr *or_expr(Parser *P) {
  Expr *e = and_expr(P);
  while (at(P, TOK_OR)) {
    Pos op = advance(P).pos;
    e = new_binary(OP_OR, op, e, and_expr(P));
  }
  return e;
}

/* expr = "if" expr "then" expr "else" expr | or */
static Expr *expr(Parser *P) {
  if (!at(P, TOK_IF)) return or_expr(P);
  enter(P);
  Expr *e = new_expr(EX_IF, advance(P).pos);
  e->cond = expr(P);
  expect(P, TOK_THEN, "after the condition of 'if'");
  e->lhs = expr(P);
  expect(P, TOK_ELSE, "in 'if' expression");
  e->rhs = expr(P);
  leave(P);
  grow(e, e->cond); grow(e, e->lhs); grow(e, e->rhs);
  return e;
}

/* ---- types and modifications --------------------------------------------------- */

/* mod = ref "=" expr | ref ":" type */
static Mod mod(Parser *P) {
  Mod m = {0};
  m.pos = P->tok.pos;
  m.target = ref(P, "name of a parameter or component to modify");
  if (consume(P, TOK_EQ)) m.value = value_with_unit(P, &m.unit);
  else if (consume(P, TOK_COLON)) m.type = type_ref(P);
  else if (at(P, TOK_LPAREN)) {   /* oil(rho = 900): the members of a component are reached by a dotted name */
    const char *c = m.target.segs[m.target.nsegs - 1].name;
    const Token *next = peek(P);
    const char *p = next->kind == TK_IDENT ? next->text : "p";
    error_at(P->tok.pos, "expected '=' or ':' in modification: a component's member is modified by a dotted name "
             "(%s.%s = ...), its class chosen with ':' (%s: Class(%s = ...))", c, p, c, p);
  }
  else error_at(P->tok.pos, "expected '=' or ':' in modification");
  return m;
}

/* type = Name [ "(" [ mod {, mod} ] ")" ] */
static TypeRef *type_ref(Parser *P) {
  TypeRef *t = node_alloc(sizeof *t);
  Token name = expect_name(P, "class name");
  t->name = name.text;
  t->pos = name.pos;
  if (!at(P, TOK_LPAREN)) return t;
  enter(P);
  advance(P);
  VEC(Mod) mods = {0};
  if (!at(P, TOK_RPAREN)) {
    do vec_push(&mods, mod(P));
    while (consume(P, TOK_COMMA));
  }
  expect(P, TOK_RPAREN, "after modifications");
  leave(P);
  t->mods = mods.data;
  t->nmods = mods.len;
  return t;
}

/* ---- class members ------------------------------------------------------------- */

static Member *new_member(MemberKind kind, Pos pos, const char *doc) {
  Member *m = node_alloc(sizeof *m);
  m->kind = kind;
  m->pos = pos;
  m->doc = doc;
  return m;
}

typedef VEC(Member *) MemberVec;

/* An optional description string after a declarator. */
static const char *descr(Parser *P) {
  return P->tok.kind == TK_STR ? advance(P).str : NULL;
}

/* param name [unit] [= expr [unit]] ["descr"] {, ...} ; */
static void param_decl(Parser *P, const char *doc, MemberVec *out) {
  do {
    Token name = expect_name(P, "parameter name");
    Member *m = new_member(M_PARAM, name.pos, doc);
    m->name = name.text;
    m->unit = unit_spec(P);
    if (consume(P, TOK_EQ)) m->value = value_with_unit(P, &m->unit);
    m->descr = descr(P);
    if (!at(P, TOK_COMMA) && !at(P, TOK_SEMI)) {
      if (!m->value) error_at(P->tok.pos, "expected '=' in parameter declaration");
      error_at(P->tok.pos, "expected ';' after declaration");
    }
    vec_push(out, m);
  } while (consume(P, TOK_COMMA));
  expect(P, TOK_SEMI, "after declaration");
}

/* var name [ "[" expr "]" ] [unit] [ ":" type ] [ "=" expr [unit] ] ["descr"] {, ...} ; */
static void var_decl(Parser *P, const char *doc, MemberVec *out) {
  do {
    Token name = expect_name(P, "variable name");
    Member *m = new_member(M_VAR, name.pos, doc);
    m->name = name.text;
    if (at(P, TOK_LBRACKET) && !blank_before(&P->tok)) {
      advance(P);
      m->dim = expr(P);
      expect(P, TOK_RBRACKET, "after array size");
    }
    m->unit = unit_spec(P);
    if (consume(P, TOK_COLON)) m->type = type_ref(P);
    if (m->type && m->unit.unit)
      error_at(m->unit.pos, "a component has no unit (its variables have): '%s' is a %s", m->name, m->type->name);
    if (consume(P, TOK_EQ)) m->value = value_with_unit(P, &m->unit);
    m->descr = descr(P);
    vec_push(out, m);
  } while (consume(P, TOK_COMMA));
  expect(P, TOK_SEMI, "after declaration");
}

/* [ "[" domain "]" ] after an alias: the port's domain, declared. */
static void port_domain(Parser *P, Member *m) {
  if (!at(P, TOK_LBRACKET) || P->has_next) return;
  Token text;
  lex_unit(&P->lex, &text);
  m->domain = (int)port_domain_lookup(text.str);
  m->domain_pos = text.pos;
  if (!m->domain)
    error_at(text.pos, "unknown port domain '%s' (hydraulic, translational, rotational, electrical, thermal or signal)",
             text.str);
  lex_next(&P->lex, &P->tok);
}

/* alias name = "(" ref {, ref} ")" | ref  [ "[" domain "]" ] ["descr"] {, ...} ; */
static void alias_decl(Parser *P, const char *doc, MemberVec *out) {
  do {
    Token name = expect_name(P, "alias name");
    Member *m = new_member(M_ALIAS, name.pos, doc);
    m->name = name.text;
    expect(P, TOK_EQ, "in alias declaration");
    if (consume(P, TOK_LPAREN)) {
      m->refs = ref_list(P, "variable name", &m->nrefs);
      expect(P, TOK_RPAREN, "after the elements of an alias");
    } else {
      bool was = P->unit_may_follow;
      P->unit_may_follow = true;
      m->refs = node_alloc(sizeof *m->refs);
      m->refs[0] = ref(P, "variable name or '('");
      m->nrefs = 1;
      P->unit_may_follow = was;
    }
    port_domain(P, m);
    m->descr = descr(P);
    vec_push(out, m);
  } while (consume(P, TOK_COMMA));
  expect(P, TOK_SEMI, "after declaration");
}

static Ref expr_to_ref(Expr *e, const char *msg) {
  if (e->kind != EX_REF) error_at(e->pos, "%s", msg);
  return e->ref;
}

static const char *const input_msg = "expected a variable name in a method's input list";

/* ins: a list of plain refs (each parsed as an expression first, so that
 * `rel a + b, c -> d` gets a clear message). */
static Ref *method_inputs(Parser *P, Expr *first, int *n) {
  VEC(Ref) ins = {0};
  if (first) {
    vec_push(&ins, expr_to_ref(first, input_msg));
    while (consume(P, TOK_COMMA)) vec_push(&ins, expr_to_ref(expr(P), input_msg));
  }
  *n = ins.len;
  return ins.data;
}

/* "[" [refs] "->" refs "]" */
static Subtask subtask(Parser *P) {
  Subtask s = {0};
  s.pos = advance(P).pos;
  if (!at(P, TOK_ARROW)) s.ins = method_inputs(P, expr(P), &s.nins);
  expect(P, TOK_ARROW, "in subtask");
  s.outs = ref_list(P, "a variable name in a subtask's output list", &s.nouts);
  expect(P, TOK_RBRACKET, "after subtask");
  return s;
}

/* The rest of a method after its subtasks and inputs: "->" outs "{" fn "}". */
static void method_tail(Parser *P, Member *m) {
  expect(P, TOK_ARROW, "in method");
  m->meth->outs = ref_list(P, "a variable name in a method's output list", &m->meth->nouts);
  expect(P, TOK_LBRACE, "before the method's function name");
  Token fn = expect_name(P, "function name");
  m->meth->fn = fn.text;
  m->meth->fn_pos = fn.pos;
  expect(P, TOK_RBRACE, "after the method's function name");
}

/* rel: a method when it starts with `[` or `->`, or when its first
 * expression is followed by `,` or `->`; otherwise an equation. */
static Member *rel_decl(Parser *P, const Token *kw) {
  start_text(P);
  Member *m = new_member(M_EQ, kw->pos, kw->doc);
  if (at(P, TOK_LBRACKET) || at(P, TOK_ARROW)) {
    m->kind = M_METHOD;
    m->meth = node_alloc(sizeof *m->meth);
    VEC(Subtask) subs = {0};
    while (at(P, TOK_LBRACKET)) {
      vec_push(&subs, subtask(P));
      if (!consume(P, TOK_COMMA) && !at(P, TOK_ARROW)) error_at(P->tok.pos, "expected ',' or '->' after subtask");
    }
    m->meth->subs = subs.data;
    m->meth->nsubs = subs.len;
    if (!at(P, TOK_ARROW)) m->meth->ins = method_inputs(P, expr(P), &m->meth->nins);
    method_tail(P, m);
  } else {
    /* a class body's equation: checked here, its sides read again when a
     * pass needs them (eq_sides), kept meanwhile as where they start */
    bool again = nodes_to == NODES_TREE;
    const char *src = P->tok.loc;
    int src_line = P->tok.pos.line;
    if (again) { drop_held(); nodes_to = NODES_EQ; }
    Expr *lhs = expr(P);
    if (at(P, TOK_COMMA) || at(P, TOK_ARROW)) {
      if (again) { nodes_to = NODES_TREE; lhs = expr_copy(lhs); eq_release(); again = false; }   /* a method's inputs stay */
      m->kind = M_METHOD;
      m->meth = node_alloc(sizeof *m->meth);
      m->meth->ins = method_inputs(P, lhs, &m->meth->nins);
      method_tail(P, m);
    } else if (consume(P, TOK_EQ)) {
      m->lhs = lhs;
      m->rhs = expr(P);
    } else if (lhs->kind == EX_BINARY && lhs->op == OP_EQ) {   /* rel y == 2*x; */
      error_at(lhs->pos, "a relation is an equation with one '=' ('==' compares, in a condition): rel a = b;");
    } else {
      error_at(P->tok.pos, "expected '=' or '->' in relation");
    }
    if (again) {
      nodes_to = NODES_TREE;
      eq_release();
      m->lhs = m->rhs = NULL;
      m->src = src;
      m->src_line = src_line;
    }
  }
  m->text = end_text(P);
  expect(P, TOK_SEMI, "after relation");
  return m;
}

/* for name in expr .. expr { member* } */
static Member *for_decl(Parser *P, const Token *kw) {
  Member *m = new_member(M_FOR, kw->pos, kw->doc);
  m->name = expect_name(P, "loop variable name").text;
  expect(P, TOK_IN, "after the loop variable");
  m->lhs = expr(P);
  expect(P, TOK_DOTDOT, "in 'for' range");
  m->rhs = expr(P);
  Token lbrace = expect(P, TOK_LBRACE, "to begin the body of 'for'");
  enter(P);
  m->nbody = member_list(P, &lbrace, &m->body);
  leave(P);
  return m;
}

/* fun name ( [ident {, ident}] ) = expr ; */
static Member *fun_decl(Parser *P, const Token *kw) {
  Member *m = new_member(M_FUN, kw->pos, kw->doc);
  m->name = expect_name(P, "function name").text;
  expect(P, TOK_LPAREN, "after the function name");
  VEC(const char *) params = {0};
  if (!at(P, TOK_RPAREN)) {
    do vec_push(&params, expect_name(P, "parameter name").text);
    while (consume(P, TOK_COMMA));
  }
  expect(P, TOK_RPAREN, "after the function's parameters");
  m->fparams = params.data;
  m->nfparams = params.len;
  expect(P, TOK_EQ, "before the function body");
  m->value = expr(P);
  expect(P, TOK_SEMI, "after function definition");
  return m;
}

static void use_decl(Parser *P, const Token *kw, Member **c_member);

/* One member statement (possibly several declarators). */
static void member(Parser *P, MemberVec *out) {
  Token kw = P->tok;
  const char *doc = kw.doc;
  if (consume(P, TOK_PARAM)) param_decl(P, doc, out);
  else if (consume(P, TOK_VAR)) var_decl(P, doc, out);
  else if (consume(P, TOK_ALIAS)) alias_decl(P, doc, out);
  else if (consume(P, TOK_REL)) vec_push(out, rel_decl(P, &kw));
  else if (consume(P, TOK_FOR)) vec_push(out, for_decl(P, &kw));
  else if (consume(P, TOK_FUN)) vec_push(out, fun_decl(P, &kw));
  else if (consume(P, TOK_USE)) {
    Member *m = NULL;
    use_decl(P, &kw, &m);
    vec_push(out, m);
  } else {
    error_at(kw.pos, "expected a member (param, var, alias, rel, for, fun or use) before %s",
             tok_desc(&kw));
  }
}

/* Members up to the `}` closing lbrace; returns how many. */
static int member_list(Parser *P, const Token *lbrace, Member ***out) {
  MemberVec members = {0};
  while (!at(P, TOK_RBRACE) && P->tok.kind != TK_EOF) member(P, &members);
  expect_rbrace(P, lbrace);
  *out = members.data;
  return members.len;
}

/* ---- files: use, NUTPATH, C sources ------------------------------------------------ */

static bool is_file(const char *path) {
  struct stat st;
  return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static bool ends_with(const char *s, const char *suffix) {
  size_t n = strlen(s), m = strlen(suffix);
  return n >= m && strcmp(s + n - m, suffix) == 0;
}

static const char *join(const char *dir, const char *name) {
  if (name[0] == '/' || strcmp(dir, ".") == 0) return name;
  return xprintf("%s/%s", dir, name);
}

/* One name for a file however it was reached, so that each is read once. */
static const char *canonical(const char *path) {
  char *real = realpath(path, NULL);
  if (!real) return intern_str(path);
  const char *s = intern_str(real);
  free(real);
  return s;
}

/* The knowledge base's files as messages and comments show them: the
 * installation's classes/ is found from the binary (build/../classes), so
 * the path is made canonical, and relative when it lies below the current
 * directory ("classes/hydraulics.nut"). */
static const char *shown_path(const char *path) {
  char *real = realpath(path, NULL), *cwd = getcwd(NULL, 0);
  const char *s = path;
  if (real) {
    size_t n = cwd ? strlen(cwd) : 0;
    s = intern_str(cwd && strncmp(real, cwd, n) == 0 && real[n] == '/' ? real + n + 1 : real);
  }
  free(real);
  free(cwd);
  return s;
}

/* A `use`d file: beside the using file, then along NUTPATH (colon
 * separated), then in the installation's classes/ (NUTC_CLASSES). */
static const char *find_file(const char *dir, const char *name) {
  if (name[0] == '/') return is_file(name) ? name : NULL;
  const char *path = join(dir, name);
  if (is_file(path)) return path;
  for (const char *s = getenv("NUTPATH"); s && *s;) {
    const char *colon = strchr(s, ':');
    int n = colon ? (int)(colon - s) : (int)strlen(s);
    if (n > 0 && is_file(path = xprintf("%.*s/%s", n, s, name))) return path;
    s = colon ? colon + 1 : s + n;
  }
  const char *classes = getenv("NUTC_CLASSES");
  if (classes && *classes && is_file(path = xprintf("%s/%s", classes, name))) return shown_path(path);
  return NULL;
}

static void add_cfile(Program *prog, const char *path) {
  const char *key = canonical(path);
  for (int i = 0; i < prog->cfiles.len; i++)
    if (strcmp(prog->cfiles.data[i], key) == 0) return;
  vec_push(&prog->cfiles, key);
}

/* nutc's own output (nutc emit X.nut -o X.c) is never a file of C methods. */
static bool generated_by_nutc(const char *path) {
  static const char mark[] = "/* Generated by nutc ";
  char head[sizeof mark] = {0};
  FILE *f = fopen(path, "r");
  if (!f) return false;
  size_t n = fread(head, 1, sizeof mark - 1, f);
  fclose(f);
  return n == sizeof mark - 1 && memcmp(head, mark, n) == 0;
}

/* a.nut brings in a.c when it exists (and is not nutc's). */
static void add_c_beside(Program *prog, SrcFile *f) {
  if (!ends_with(f->path, ".nut")) return;
  const char *c = xprintf("%.*s.c", (int)(strlen(f->path) - 4), f->path);
  if (!is_file(c)) return;
  if (generated_by_nutc(c)) {
    fprintf(stderr, "nutc: note: %s was generated by nutc (nutc emit), so it is not linked as the C methods of %s\n", c, f->path);
    return;
  }
  add_cfile(prog, c);
}

/* use "file" ;  — a .c file is recorded (and, inside a class, becomes an
 * M_USE_C member in *c_member); any other file is parsed, once. */
static void use_decl(Parser *P, const Token *kw, Member **c_member) {
  Token str = expect_string(P, "a file name string after 'use'");
  expect(P, TOK_SEMI, "after 'use'");
  const char *name = str.str;
  bool is_c = ends_with(name, ".c");
  if (c_member && !is_c) error_at(str.pos, "only a C file can be used inside a class");
  const char *path = *name ? find_file(P->file->dir, name) : NULL;
  if (!path && name[0] == '/') error_at(str.pos, "cannot find '%s'", name);
  if (!path)
    error_at(str.pos, "cannot find '%s' (looked beside this file, along NUTPATH and among nutc's classes)", name);
  if (is_c) {
    if (generated_by_nutc(path)) error_at(str.pos, "'%s' was generated by nutc (nutc emit): it is no file of C methods", name);
    add_cfile(P->prog, path);
    if (c_member) {
      *c_member = new_member(M_USE_C, str.pos, kw->doc);
      (*c_member)->name = name;
      (*c_member)->path = canonical(path);
    }
    return;
  }
  if (hashmap_get(&P->prog->file_by_path, canonical(path))) return;
  SrcFile *f = srcfile_read(path);
  if (!f) error_at(str.pos, "cannot read '%s'", name);
  parse_file_into(P->prog, f);
}

/* ---- classes and tasks ------------------------------------------------------------ */

/* The error for a second definition, with a note at the first.  error_at
 * would unwind before the note, so the error is reported and parsing goes
 * on; parse_file_into stops at the end of the file. */
static void duplicate(const char *what, const Token *name, Pos first) {
  report_at(name->pos, "error", "duplicate %s '%s'", what, name->text);
  note_at(first, "previous definition is here");
}

/* class Name [super A, B] { member* } */
static void class_decl(Parser *P, const Token *kw) {
  Class *c = xalloc(sizeof *c);
  Token name = expect_name(P, "class name");
  c->name = name.text;
  c->pos = name.pos;
  c->doc = kw->doc;
  Class *prev = hashmap_get(&P->prog->class_by_name, c->name);
  if (prev) duplicate("class", &name, prev->pos);
  if (consume(P, TOK_SUPER)) {
    VEC(TypeRef) supers = {0};
    do {
      Token s = expect_name(P, "superclass name");
      if (at(P, TOK_LPAREN)) error_at(P->tok.pos, "a superclass cannot take modifications");
      vec_push(&supers, ((TypeRef){.name = s.text, .pos = s.pos}));
    } while (consume(P, TOK_COMMA));
    c->supers = supers.data;
    c->nsupers = supers.len;
  }
  Token lbrace = expect(P, TOK_LBRACE, "to begin the class body");
  nodes_to = NODES_TREE;
  c->nmembers = member_list(P, &lbrace, &c->members);
  nodes_to = NODES_ARENA;
  if (prev) return;
  hashmap_put(&P->prog->class_by_name, c->name, c);
  vec_push(&P->prog->classes, c);
}

/* Appends x to arr[0..n), an arena array whose capacity is n rounded up to
 * a power of two (the Task's arrays are plain pointer + count pairs). */
#define PUSH(arr, n, x)                                                          \
  do {                                                                           \
    if (((n) & ((n) - 1)) == 0)                                                  \
      (arr) = xrealloc_arr((arr), (size_t)(n), (n) ? 2 * (size_t)(n) : 1, sizeof *(arr)); \
    (arr)[(n)++] = (x);                                                          \
  } while (0)

/* name = expr; `algorithm` is a keyword but also a setting name. */
static Setting setting(Parser *P) {
  Token name = P->tok;
  if (!equal(&name, TOK_ALGORITHM)) name = expect_name(P, "setting name");
  else advance(P);
  expect(P, TOK_EQ, "after the setting name");
  if (equal(&P->tok, TOK_STATIC) || equal(&P->tok, TOK_STEADY)) {   /* start = static: a kind as a name */
    Token kind = advance(P);
    RefSeg *seg = xalloc(sizeof *seg);
    *seg = (RefSeg){intern(equal(&kind, TOK_STATIC) ? "static" : "steady", 6), NULL, kind.pos};
    Expr *e = new_expr(EX_REF, kind.pos);
    e->ref = (Ref){seg, 1};
    return (Setting){name.text, e, name.pos};
  }
  return (Setting){name.text, expr(P), name.pos};
}

static void set_kind(Task *t, const Token *kw, TaskKind kind) {
  if (t->kind_set) error_at(kw->pos, "task kind already given");
  t->kind = kind;
  t->kind_set = true;
  t->kind_pos = kw->pos;
}

static void given_item(Parser *P, Task *t) {
  do {
    Given g = {0};
    g.pos = P->tok.pos;
    g.target = ref(P, "name of a variable or parameter");
    expect(P, TOK_EQ, "after the name in 'given'");
    g.value = value_with_unit(P, &g.unit);
    PUSH(t->givens, t->ngivens, g);
  } while (consume(P, TOK_COMMA));
}

/* static | steady | transient, each with optional settings in parentheses
 * (static and steady take only `loops = ...`; flatten.c checks). */
static void kind_item(Parser *P, Task *t, const Token *kw, TaskKind kind) {
  set_kind(t, kw, kind);
  if (!consume(P, TOK_LPAREN)) return;
  if (!at(P, TOK_RPAREN)) {
    do PUSH(t->settings, t->nsettings, setting(P));
    while (consume(P, TOK_COMMA));
  }
  expect(P, TOK_RPAREN, kind == TASK_TRANSIENT ? "after the settings of 'transient'" :
                 kind == TASK_STATIC ? "after the settings of 'static'" : "after the settings of 'steady'");
}

/* linear(...) / frequency(...): the settings of transient, plus
 * inputs = (u1, u2) — a list of names, not an expression (flatten.c checks
 * the rest).  The plan is a transient's: the right-hand side. */
static void analysis_item(Parser *P, Task *t, const Token *kw, TaskAnalysis an) {
  set_kind(t, kw, TASK_TRANSIENT);
  t->analysis = an;
  if (!consume(P, TOK_LPAREN)) return;
  while (!at(P, TOK_RPAREN)) {
    if (P->tok.kind == TK_IDENT && strcmp(P->tok.text, "inputs") == 0 && equal(peek(P), TOK_EQ)) {
      if (t->inputs) error_at(P->tok.pos, "'inputs' already given");
      t->inputs_pos = P->tok.pos;
      advance(P);
      advance(P);
      expect(P, TOK_LPAREN, "before the names of 'inputs'");
      t->inputs = ref_list(P, "name of a given variable", &t->ninputs);
      expect(P, TOK_RPAREN, "after the names of 'inputs'");
    } else {
      PUSH(t->settings, t->nsettings, setting(P));
    }
    if (!consume(P, TOK_COMMA)) break;
  }
  expect(P, TOK_RPAREN, an == AN_LINEAR ? "after the settings of 'linear'" : "after the settings of 'frequency'");
}

/* vary ref in [lo, hi] [= start] {, ...} */
static void vary_item(Parser *P, Task *t) {
  do {
    Vary v = {0};
    v.pos = P->tok.pos;
    v.target = ref(P, "name of a parameter to vary");
    expect(P, TOK_IN, "after the name in 'vary'");
    expect(P, TOK_LBRACKET, "before the range of 'vary'");
    v.lo = expr(P);
    expect(P, TOK_COMMA, "between the bounds of 'vary'");
    v.hi = expr(P);
    expect(P, TOK_RBRACKET, "after the range of 'vary'");
    if (consume(P, TOK_EQ)) v.start = expr(P);
    PUSH(t->varies, t->nvaries, v);
  } while (consume(P, TOK_COMMA));
}

static void once(bool already, const Token *kw) {
  if (already) error_at(kw->pos, "'%s' already given in this task", kw->text);
}

/* One task item, up to and including its `;`. */
static void task_item(Parser *P, Task *t) {
  Token kw_copy = P->tok;
  const Token *kw = &kw_copy;
  if (consume(P, TOK_GIVEN)) given_item(P, t);
  else if (consume(P, TOK_FIND)) append_outputs(P, "name of a variable to find", &t->finds, &t->find_units, &t->nfinds);
  else if (consume(P, TOK_STATIC)) kind_item(P, t, kw, TASK_STATIC);
  else if (consume(P, TOK_STEADY)) kind_item(P, t, kw, TASK_STEADY);
  else if (consume(P, TOK_TRANSIENT)) kind_item(P, t, kw, TASK_TRANSIENT);
  else if (kw->kind == TK_IDENT && (strcmp(kw->text, "linear") == 0 || strcmp(kw->text, "frequency") == 0) &&
           (equal(peek(P), TOK_LPAREN) || equal(peek(P), TOK_SEMI))) {
    advance(P);
    analysis_item(P, t, kw, kw->text[0] == 'l' ? AN_LINEAR : AN_FREQUENCY);
  } else if (consume(P, TOK_OUTPUT)) {
    once(t->output, kw);
    Token file = expect_string(P, "a file name string after 'output'");
    if (!*file.str) error_at(file.pos, "the output file's name is empty (leave 'output' out for standard output)");
    t->output = file.str;
    t->output_pos = kw->pos;
  } else if (consume(P, TOK_PLOT)) append_outputs(P, "name of a variable to plot", &t->plots, &t->plot_units, &t->nplots);
  else if (consume(P, TOK_VARY)) vary_item(P, t);
  else if (consume(P, TOK_MINIMIZE)) {
    once(t->minimize, kw);
    t->minimize = expr(P);
    t->minimize_pos = kw->pos;
  } else if (consume(P, TOK_SUBJECT)) {
    expect(P, TOK_TO, "after 'subject'");
    do PUSH(t->constraints, t->nconstraints, expr(P));
    while (consume(P, TOK_COMMA));
  } else if (consume(P, TOK_FIT)) {
    once(t->fit_file, kw);
    t->fit_vars = ref_list(P, "name of a variable to fit", &t->nfit_vars);
    expect(P, TOK_TO, "after the names in 'fit'");
    t->fit_file = expect_string(P, "a file name string after 'to'").str;
    t->fit_pos = kw->pos;
  } else if ((kw->kind == TK_IDENT || equal(kw, TOK_ALGORITHM)) && equal(peek(P), TOK_EQ)) {
    PUSH(t->opt_settings, t->nopt_settings, setting(P));
  } else {
    static const char *const items[] = {"given", "find", "static", "steady", "transient", "linear",
                                        "frequency", "output", "plot", "vary", "minimize", "subject", "fit"};
    error_at(kw->pos, "expected a task item (given, find, static, steady, transient, linear, frequency, output, "
             "plot, vary, minimize, subject to, fit or name = value) before %s%s", tok_desc(kw),
             kw->kind == TK_IDENT ? did_you_mean(kw->text, items, (int)(sizeof items / sizeof *items)) : "");
  }
  expect(P, TOK_SEMI, "after task item");
}

/* task Name on Type { item* } */
static void task_decl(Parser *P, const Token *kw) {
  Task *t = xalloc(sizeof *t);
  Token name = expect_name(P, "task name");
  t->name = name.text;
  t->pos = name.pos;
  t->doc = kw->doc;
  Task *prev = hashmap_get(&P->prog->task_by_name, t->name);
  if (prev) duplicate("task", &name, prev->pos);
  expect(P, TOK_ON, "after the task name");
  t->on = *type_ref(P);
  Token lbrace = expect(P, TOK_LBRACE, "to begin the task body");
  while (!at(P, TOK_RBRACE) && P->tok.kind != TK_EOF) task_item(P, t);
  expect_rbrace(P, &lbrace);
  if (prev) return;
  hashmap_put(&P->prog->task_by_name, t->name, t);
  vec_push(&P->prog->tasks, t);
}

static bool is_member_keyword(const Token *t) {
  static const TokenId kws[] = {TOK_PARAM, TOK_VAR, TOK_ALIAS, TOK_REL, TOK_FOR, TOK_FUN};
  for (size_t i = 0; i < sizeof kws / sizeof *kws; i++)
    if (equal(t, kws[i])) return true;
  return false;
}

/* program = { use | class | task } */
static void top_level(Parser *P) {
  Token kw_copy = P->tok;
  const Token *kw = &kw_copy;
  if (consume(P, TOK_USE)) use_decl(P, kw, NULL);
  else if (consume(P, TOK_CLASS)) class_decl(P, kw);
  else if (consume(P, TOK_TASK)) task_decl(P, kw);
  else if (is_member_keyword(kw)) error_at(kw->pos, "'%s' must be inside a class", kw->text);
  else error_at(kw->pos, "expected 'class', 'task' or 'use' before %s", tok_desc(kw));
}

void parse_file_into(Program *prog, SrcFile *f) {
  const char *key = canonical(f->path);
  if (hashmap_get(&prog->file_by_path, key)) return;
  hashmap_put(&prog->file_by_path, key, f);
  vec_push(&prog->files, f);
  add_c_beside(prog, f);
  int errors_before = nutc_error_count;
  nodes_to = NODES_ARENA;   /* an error may have unwound from a class body */
  Parser P = {.prog = prog, .file = f};
  lex_init(&P.lex, f);
  lex_next(&P.lex, &P.tok);
  while (P.tok.kind != TK_EOF) top_level(&P);
  /* Errors that came with notes (duplicates) did not unwind. */
  int errors = nutc_error_count - errors_before;
  if (errors) nutc_unwind();
}

/* The member whose sides are in the pool of one equation (eq_sides for
 * now): they go when another's come, also when an error unwound past its
 * eq_done (nutc_catch: the fuzzer, view). */
static Member *held;
static unsigned held_generation;

static void drop_held(void) {
  if (held && held_generation == arena_generation()) held->lhs = held->rhs = NULL;
  held = NULL;
  eq_release();
}

bool eq_sides(Member *mb, bool for_now) {
  if (mb->kind != M_EQ || !mb->src || mb->lhs) return false;   /* kept, or there */
  if (for_now) drop_held();
  NodePool was = nodes_to;
  Parser P = {.file = pos_file(mb->pos)};
  lex_init_at(&P.lex, P.file, mb->src, mb->src_line);
  lex_next(&P.lex, &P.tok);
  nodes_to = for_now ? NODES_EQ : NODES_TREE;
  mb->lhs = expr(&P);
  expect(&P, TOK_EQ, "in relation");   /* it was there the first time */
  mb->rhs = expr(&P);
  nodes_to = was;
  if (for_now) { held = mb; held_generation = arena_generation(); }
  return for_now;
}

void eq_done(Member *mb) {
  if (held == mb) drop_held();
}

void program_drop_bodies(Program *prog) {
  for (int i = 0; i < prog->classes.len; i++) {
    Class *c = prog->classes.data[i];
    xfree(c->members);   /* a long list's pages go back */
    c->members = NULL;
    c->nmembers = 0;
  }
  tree_release();
}

Program *parse_program(const char **paths, int npaths) {
  Program *prog = xalloc(sizeof *prog);
  for (int i = 0; i < npaths; i++) {
    SrcFile *f = srcfile_read(paths[i]);
    if (!f) error_plain("cannot read '%s': %s", paths[i], strerror(errno));
    parse_file_into(prog, f);
  }
  return prog;
}

/* ---- printing ---------------------------------------------------------------------- */

const char *op_text(OpKind op) {
  static const char *texts[] = {
    [OP_ADD] = "+", [OP_SUB] = "-", [OP_MUL] = "*", [OP_DIV] = "/", [OP_POW] = "^",
    [OP_LT] = "<", [OP_LE] = "<=", [OP_GT] = ">", [OP_GE] = ">=", [OP_EQ] = "==",
    [OP_NE] = "!=", [OP_AND] = "and", [OP_OR] = "or", [OP_NEG] = "-", [OP_NOT] = "not",
  };
  return (unsigned)op < sizeof texts / sizeof *texts && texts[op] ? texts[op] : "?";
}

static void print_num(Buf *out, double v) { buf_number(out, v); }

static void print_str(Buf *out, const char *s) {
  buf_putc(out, '"');
  for (; *s; s++) {
    if (*s == '"' || *s == '\\') { buf_putc(out, '\\'); buf_putc(out, *s); }
    else if (*s == '\n') buf_puts(out, "\\n");
    else if (*s == '\t') buf_puts(out, "\\t");
    else buf_putc(out, *s);
  }
  buf_putc(out, '"');
}

static void print_ref(Buf *out, const Ref *r) {
  for (int i = 0; i < r->nsegs; i++) {
    if (i) buf_putc(out, '.');
    buf_puts(out, r->segs[i].name);
    if (r->segs[i].index) {
      buf_putc(out, '[');
      expr_print(out, r->segs[i].index);
      buf_putc(out, ']');
    }
  }
}

static void print_list(Buf *out, Expr **args, int n) {
  for (int i = 0; i < n; i++) {
    if (i) buf_puts(out, ", ");
    expr_print(out, args[i]);
  }
}

void expr_print(Buf *out, const Expr *e) {
  if (!e) { buf_puts(out, "<null>"); return; }
  switch (e->kind) {
  case EX_NUM: print_num(out, e->num); return;
  case EX_STR: print_str(out, e->str); return;
  case EX_REF: print_ref(out, &e->ref); return;
  case EX_CALL:
    print_ref(out, &e->ref);
    buf_putc(out, '(');
    print_list(out, e->args, e->nargs);
    buf_putc(out, ')');
    return;
  case EX_UNARY:
    buf_printf(out, e->op == OP_NOT ? "(%s " : "(%s", op_text(e->op));
    expr_print(out, e->lhs);
    buf_putc(out, ')');
    return;
  case EX_BINARY:
    buf_putc(out, '(');
    expr_print(out, e->lhs);
    buf_printf(out, " %s ", op_text(e->op));
    expr_print(out, e->rhs);
    buf_putc(out, ')');
    return;
  case EX_IF:
    buf_puts(out, "(if ");
    expr_print(out, e->cond);
    buf_puts(out, " then ");
    expr_print(out, e->lhs);
    buf_puts(out, " else ");
    expr_print(out, e->rhs);
    buf_putc(out, ')');
    return;
  case EX_TUPLE:
    buf_putc(out, '(');
    print_list(out, e->args, e->nargs);
    buf_putc(out, ')');
    return;
  }
}
