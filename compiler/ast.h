/*
 * ast.h — tokens and the syntax tree of class files (lex.c, parse.c).
 *
 * The tree is close to the text: names are interned, every node carries the
 * Pos of its first token.  Meaning (what a name refers to, whether `a = b`
 * connects aliases or states an equation) is decided later, in flatten.c.
 */
#ifndef NUTC_AST_H
#define NUTC_AST_H

#include "util.h"

/* ---- tokens ------------------------------------------------------------------ */
typedef enum { TK_IDENT, TK_KEYWORD, TK_NUM, TK_STR, TK_PUNCT, TK_EOF } TokenKind;

/* The fixed spellings: keywords, then punctuators.  The lexer sets a
 * keyword's or punctuator's Token.id, so that the parser tests a token with
 * one integer comparison instead of a strcmp. */
typedef enum {
  TOK_NONE,       /* identifiers, numbers, strings, end of file */
  TOK_USE, TOK_CLASS, TOK_SUPER, TOK_PARAM, TOK_VAR, TOK_ALIAS, TOK_REL, TOK_FOR, TOK_IN, TOK_FUN,
  TOK_TASK, TOK_ON, TOK_GIVEN, TOK_FIND, TOK_STATIC, TOK_STEADY, TOK_TRANSIENT, TOK_OUTPUT,
  TOK_PLOT, TOK_IF, TOK_THEN, TOK_ELSE, TOK_AND, TOK_OR, TOK_NOT, TOK_VARY, TOK_MINIMIZE,
  TOK_SUBJECT, TOK_TO, TOK_FIT, TOK_ALGORITHM,
  TOK_DOTDOT, TOK_ARROW, TOK_LE, TOK_GE, TOK_EQEQ, TOK_NE,
  TOK_LPAREN, TOK_RPAREN, TOK_LBRACKET, TOK_RBRACKET, TOK_LBRACE, TOK_RBRACE, TOK_COMMA,
  TOK_SEMI, TOK_COLON, TOK_DOT, TOK_EQ, TOK_PLUS, TOK_MINUS, TOK_STAR, TOK_SLASH, TOK_CARET,
  TOK_LT, TOK_GT,
  TOK_COUNT
} TokenId;

const char *token_spelling(TokenId id);   /* "class", "->", ... */

typedef struct Token {
  TokenKind kind;
  TokenId id;           /* TK_KEYWORD, TK_PUNCT: which; TOK_NONE otherwise */
  const char *text;     /* interned spelling (idents, keywords, punctuators) */
  union {
    double num;         /* TK_NUM */
    const char *str;    /* TK_STR: contents with escapes resolved */
  };
  const char *doc;      /* doc comment (/// or slash-star-star) right before it, or NULL */
  Pos pos;
  const char *loc;      /* start of its spelling in pos.file->text */
  int len;              /* length of its spelling in bytes */
} Token;

/* The lexer hands out one token at a time (lex_next), so that a big file's
 * tokens never exist all at once. */
typedef struct Lexer {
  SrcFile *file;
  const char *p, *end;
  const char *line_start;
  int line;
  Pos after;            /* right after the last token: where end of file is */
  const char *after_loc;
  VEC(char) doc;        /* doc comment text waiting for the next token */
  bool have_doc;
  const char *spelled[TOK_COUNT];   /* the fixed spellings, interned once a file */
} Lexer;

/* Keywords: use class super param var alias rel for in fun task on given find
 * static steady transient output plot if then else and or not vary minimize
 * subject to fit algorithm.  (der, pre, time, sweep, step... are identifiers.)
 * Punctuators: ( ) [ ] { } , ; : . .. = -> + - * / ^ < <= > >= == != */
void lex_init(Lexer *L, SrcFile *f);
/* The same, at a place already lexed once: at, on line (an equation read again). */
void lex_init_at(Lexer *L, SrcFile *f, const char *at, int line);
void lex_next(Lexer *L, Token *t);     /* TK_EOF at the end, and again after it */
/* Right after a `[` that opens a unit: its text up to the `]` on the same
 * line, as a TK_STR token (blanks trimmed); the lexer moves past the `]`. */
void lex_unit(Lexer *L, Token *t);
Token *lex_file(SrcFile *f);           /* every token, ending with TK_EOF (tests) */

/* ---- expressions ------------------------------------------------------------- */
typedef enum {
  EX_NUM,     /* num */
  EX_STR,     /* str (only as a call argument: table("f.csv")) */
  EX_REF,     /* ref: a.b[i].c, also `time` */
  EX_CALL,    /* ref(args...): builtins, der(x), pre(x), comp.fun(p), step(...) */
  EX_UNARY,   /* op (OP_NEG, OP_NOT) lhs */
  EX_BINARY,  /* lhs op rhs */
  EX_IF,      /* if cond then lhs else rhs */
  EX_TUPLE    /* (a, b, ...) in alias declarations: args */
} ExprKind;

typedef enum {
  OP_ADD, OP_SUB, OP_MUL, OP_DIV, OP_POW,
  OP_LT, OP_LE, OP_GT, OP_GE, OP_EQ, OP_NE,
  OP_AND, OP_OR, OP_NEG, OP_NOT
} OpKind;

typedef struct Expr Expr;

typedef struct RefSeg {
  const char *name;     /* interned */
  Expr *index;          /* seg[index], or NULL */
  Pos pos;
} RefSeg;

typedef struct Ref {
  RefSeg *segs;         /* at least one: a reference starts with a name */
  int nsegs;
} Ref;

/* where a reference starts: its first name */
static inline Pos ref_pos(const Ref *r) { return r->nsegs ? r->segs[0].pos : (Pos){0}; }

/* 40 bytes (a big model has millions): the fields of each kind share
 * storage, so that only the kind's own fields may be read. */
struct Expr {
  ExprKind kind : 8;
  OpKind op : 8;        /* EX_UNARY, EX_BINARY */
  unsigned height : 16; /* levels of the tree below and with it (parse.c limits it to 10000) */
  int nargs;            /* EX_CALL, EX_TUPLE (beside the union: it fills the header's word) */
  Pos pos;
  union {
    double num;         /* EX_NUM */
    const char *str;    /* EX_STR */
    struct {
      Ref ref;          /* EX_REF, EX_CALL (callee) */
      Expr **args;      /* EX_CALL, EX_TUPLE */
    };
    struct { Expr *lhs, *rhs, *cond; };   /* EX_UNARY (lhs), EX_BINARY, EX_IF */
  };
};
_Static_assert(sizeof(void *) != 8 || sizeof(Expr) <= 40, "Expr grew");

/* A declared unit, `[bar]` (units.h: its dimension and conversion); unit
 * NULL when none was written.  Values written with a unit are SI in the
 * tree already: the parser converts them. */
struct Unit;
typedef struct UnitSpec { const struct Unit *unit; Pos pos; } UnitSpec;

/* ---- classes ----------------------------------------------------------------- */
typedef struct Mod Mod;
typedef struct TypeRef {
  const char *name;     /* class name, interned */
  Mod *mods;            /* modifications in parentheses, or NULL */
  int nmods;
  Pos pos;
} TypeRef;

/* One modification: `target = value` or `target: Class(mods)`.
 * target may be dotted (vel.V = 2e-4). */
struct Mod {
  Ref target;
  Expr *value;          /* `= expr`, or NULL */
  TypeRef *type;        /* `: Class(...)` (class choice), or NULL */
  Pos pos;
  UnitSpec unit;        /* `= 2 [m]` */
};

typedef enum {
  M_PARAM,    /* param name = value */
  M_VAR,      /* var name[dim]: Type(mods) = start */
  M_ALIAS,    /* alias name = (refs) */
  M_EQ,       /* rel lhs = rhs */
  M_METHOD,   /* rel [sub], ins -> outs { fn } */
  M_FOR,      /* for v in lo .. hi { body } */
  M_FUN,      /* fun name(params) = body */
  M_USE_C     /* use "file.c" inside a class (rare; also allowed at top) */
} MemberKind;

typedef struct Subtask {
  Ref *ins;  int nins;
  Ref *outs; int nouts;
  Pos pos;
} Subtask;

/* METHOD: rel [subs], ins -> outs { fn } (few: out of the member) */
typedef struct MethodDecl {
  Subtask *subs;
  Ref *ins, *outs;
  int nsubs, nins, nouts;
  const char *fn;       /* C function name, or a runtime procedure (wegstein) */
  Pos fn_pos;
} MethodDecl;

typedef struct Member Member;
/* 88 bytes (a big class has 10^6): the fields of each kind share storage
 * (a union), so that only the kind's own fields may be read. */
struct Member {
  MemberKind kind;
  int src_line;         /* EQ: the line of src (below) */
  Pos pos;              /* declarators: the name; EQ/METHOD/FOR/FUN: the keyword */
  const char *doc;      /* doc comment before the member, or NULL */
  const char *name;     /* PARAM VAR ALIAS FUN FOR(loop variable); USE_C: the file as written */
  const char *text;     /* EQ/METHOD: source text from after `rel` to before `;`,
                           runs of white space folded to one blank (for plans) */
  Expr *value;          /* PARAM value, VAR start value, FUN body */
  const char *descr;    /* PARAM VAR ALIAS: description string after the declarator, or NULL */
  union {
    struct {            /* VAR (and PARAM: unit only) */
      Expr *dim;        /* array size, or NULL */
      TypeRef *type;    /* component type, or NULL for a real */
      UnitSpec unit;    /* var p [Pa], param A = 1e-6 [m2] */
    };
    struct {            /* ALIAS elements, and the port's domain if declared */
      Ref *refs; int nrefs;
      int domain;       /* PortDomain (units.h): alias left = (p1, Q1) [hydraulic] */
      Pos domain_pos;
    };
    struct { const char **fparams; int nfparams; };   /* FUN */
    struct {            /* EQ: lhs = rhs; FOR: lo (lhs) .. hi (rhs) { body } */
      Expr *lhs, *rhs;  /* EQ in a class body: NULL but while eq_sides has them (below) */
      union {
        struct { Member **body; int nbody; };   /* FOR */
        const char *src;   /* EQ: where lhs starts in the file's text (on line src_line) */
      };
    };
    MethodDecl *meth;   /* METHOD */
    const char *path;   /* USE_C: the C file's resolved path */
  };
};
_Static_assert(sizeof(void *) != 8 || sizeof(Member) <= 88, "Member grew");

typedef struct Class {
  const char *name;
  Pos pos;
  const char *doc;
  TypeRef *supers; int nsupers;   /* names only (mods not allowed) */
  Member **members; int nmembers;
} Class;

/* ---- tasks ------------------------------------------------------------------- */
typedef enum { TASK_STATIC, TASK_STEADY, TASK_TRANSIENT } TaskKind;

typedef struct Setting {        /* name = expr  (method = rk4 is an EX_REF) */
  const char *name;
  Expr *value;
  Pos pos;
} Setting;

typedef struct Given { Ref target; Expr *value; Pos pos; UnitSpec unit; } Given;

/* vary name in [lo, hi] = start */
typedef struct Vary { Ref target; Expr *lo, *hi, *start; Pos pos; } Vary;

/* linear(...) and frequency(...): a transient plan analysed at its operating point */
typedef enum { AN_NONE, AN_LINEAR, AN_FREQUENCY } TaskAnalysis;

typedef struct Task {
  const char *name;
  Pos pos;
  const char *doc;
  TypeRef on;                    /* class with task-level modifications */
  Given *givens; int ngivens;
  Ref *finds; int nfinds;
  UnitSpec *find_units;          /* per find: the unit to show it in (find Qp [L/min]) */
  TaskKind kind; bool kind_set; Pos kind_pos;
  Setting *settings; int nsettings;       /* transient(...) arguments, or linear's, frequency's */
  TaskAnalysis analysis;                  /* kind is then TASK_TRANSIENT */
  Ref *inputs; int ninputs; Pos inputs_pos;   /* linear/frequency: inputs = (u1, u2) */
  const char *output; Pos output_pos;
  Ref *plots; int nplots;
  UnitSpec *plot_units;
  /* optimisation (issue 7) */
  Vary *varies; int nvaries;
  Expr *minimize; Pos minimize_pos;
  Expr **constraints; int nconstraints;  /* subject to e1, e2 ...: comparisons */
  Ref *fit_vars; int nfit_vars; const char *fit_file; Pos fit_pos;
  Setting *opt_settings; int nopt_settings;  /* algorithm = bobyqa, xtol = ... */
} Task;

/* ---- a whole program (all files reached through `use`) --------------------- */
typedef struct Program {
  VEC(SrcFile *) files;
  VEC(Class *) classes;
  VEC(Task *) tasks;
  VEC(const char *) cfiles;     /* C sources: from use "x.c" and x.nut → x.c */
  HashMap class_by_name;
  HashMap task_by_name;         /* name → Task * */
  HashMap file_by_path;         /* realpath (or path as given) → SrcFile *: each file once */
} Program;

/* Parse path and everything it uses (each file once; `use` resolved relative
 * to the using file, then along NUTPATH, colon separated).  Errors are fatal
 * (error_at).  Duplicate class or task names are errors. */
Program *parse_program(const char **paths, int npaths);
/* The sides of an equation of a class body (M_EQ) are not kept by the
 * parse, only where they start: 10^6 equations would hold 10^6 trees.
 * eq_sides parses them again into mb->lhs, mb->rhs: for good (the tree
 * pool: a class with many instances, a `for`'s body), or, once, for_now,
 * until eq_done gives them back (a class instantiated once).  It returns
 * whether eq_done is due (false: they were there already).  An equation
 * outside a class body (tests) keeps its sides. */
bool eq_sides(Member *mb, bool for_now);
void eq_done(Member *mb);

/* Parse one more file into prog (used by parse_program and tests). */
void parse_file_into(Program *prog, SrcFile *f);
/* The classes' members, their expressions and references (the tree pool,
 * util.h) given back: nothing reads them once the last task is flattened and
 * checked in units; the classes stay, with no members. */
void program_drop_bodies(Program *prog);

/* Debug / test aid: the expression as nutc source text (fully parenthesised
 * where needed), e.g. "(a + b)*c". */
void expr_print(Buf *out, const Expr *e);
const char *op_text(OpKind op);

#endif
