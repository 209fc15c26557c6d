/*
 * lex.c — turns one source file into tokens, one at a time (see ast.h).
 *
 * The lexer works on bytes and counts columns in bytes (a tab is one
 * column), so that a caret printed under the source line by error_at
 * points at the right byte.  Every lexical error is fatal and reported at
 * the first byte of the offending token.
 */
#include "ast.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Keywords first, then punctuators longest first, so that `..` wins over
 * `.` and `->` over `-`. */
static const char *const spellings[TOK_COUNT] = {
  [TOK_NONE] = "",
  [TOK_USE] = "use", [TOK_CLASS] = "class", [TOK_SUPER] = "super", [TOK_PARAM] = "param",
  [TOK_VAR] = "var", [TOK_ALIAS] = "alias", [TOK_REL] = "rel", [TOK_FOR] = "for", [TOK_IN] = "in",
  [TOK_FUN] = "fun", [TOK_TASK] = "task", [TOK_ON] = "on", [TOK_GIVEN] = "given", [TOK_FIND] = "find",
  [TOK_STATIC] = "static", [TOK_STEADY] = "steady", [TOK_TRANSIENT] = "transient",
  [TOK_OUTPUT] = "output", [TOK_PLOT] = "plot", [TOK_IF] = "if", [TOK_THEN] = "then",
  [TOK_ELSE] = "else", [TOK_AND] = "and", [TOK_OR] = "or", [TOK_NOT] = "not", [TOK_VARY] = "vary",
  [TOK_MINIMIZE] = "minimize", [TOK_SUBJECT] = "subject", [TOK_TO] = "to", [TOK_FIT] = "fit",
  [TOK_ALGORITHM] = "algorithm",
  [TOK_DOTDOT] = "..", [TOK_ARROW] = "->", [TOK_LE] = "<=", [TOK_GE] = ">=", [TOK_EQEQ] = "==",
  [TOK_NE] = "!=", [TOK_LPAREN] = "(", [TOK_RPAREN] = ")", [TOK_LBRACKET] = "[", [TOK_RBRACKET] = "]",
  [TOK_LBRACE] = "{", [TOK_RBRACE] = "}", [TOK_COMMA] = ",", [TOK_SEMI] = ";", [TOK_COLON] = ":",
  [TOK_DOT] = ".", [TOK_EQ] = "=", [TOK_PLUS] = "+", [TOK_MINUS] = "-", [TOK_STAR] = "*",
  [TOK_SLASH] = "/", [TOK_CARET] = "^", [TOK_LT] = "<", [TOK_GT] = ">",
};
#define FIRST_KEYWORD TOK_USE
#define LAST_KEYWORD TOK_ALGORITHM
#define FIRST_PUNCT TOK_DOTDOT
#define LAST_PUNCT TOK_GT

const char *token_spelling(TokenId id) {
  return (unsigned)id < TOK_COUNT ? spellings[id] : "?";
}

/* For each first byte, the fixed spellings that start with it (bit i:
 * FIRST_KEYWORD + i, or FIRST_PUNCT + i), so that a token is held against
 * the one to four that can match, not all fifty-five.  Filled on first
 * use; they depend on nothing but the table above. */
_Static_assert(LAST_KEYWORD - FIRST_KEYWORD < 32 && LAST_PUNCT - FIRST_PUNCT < 32, "masks of 32 bits");
static uint32_t keywords_at[256], punctuators_at[256];

static void index_spellings(void) {
  static bool done;
  if (done) return;
  for (int i = FIRST_KEYWORD; i <= LAST_KEYWORD; i++)
    keywords_at[(unsigned char)spellings[i][0]] |= (uint32_t)1 << (i - FIRST_KEYWORD);
  for (int i = FIRST_PUNCT; i <= LAST_PUNCT; i++)
    punctuators_at[(unsigned char)spellings[i][0]] |= (uint32_t)1 << (i - FIRST_PUNCT);
  done = true;
}

static Pos pos_of(Lexer *L, const char *at) {
  return pos_at(L->file, L->line, (int)(at - L->line_start) + 1);
}

static bool is_ident_start(int c) { return isalpha(c) || c == '_'; }
static bool is_ident_char(int c) { return isalnum(c) || c == '_'; }

static bool starts_with(Lexer *L, const char *s) {
  if (L->p >= L->end || *L->p != s[0]) return false;   /* most tries end here */
  size_t n = strlen(s);
  return (size_t)(L->end - L->p) >= n && memcmp(L->p, s, n) == 0;
}

static void newline(Lexer *L, const char *nl) {
  L->line++;
  L->line_start = nl + 1;
}

/* The byte as it should appear in a message: itself when printable,
 * \xNN otherwise. */
static const char *char_desc(unsigned char c) {
  if (c > ' ' && c < 0x7f) return xprintf("%c", c);
  return xprintf("\\x%02x", c);
}

static noreturn void invalid_char(Lexer *L, const char *at) {
  error_at(pos_of(L, at), "invalid character '%s'", char_desc((unsigned char)*at));
}

/* ---- comments ---------------------------------------------------------------- */

/* Doc comments before one token are joined, one line each. */
static void add_doc_line(Lexer *L, const char *s, size_t n) {
  if (L->have_doc) vec_push(&L->doc, '\n');
  for (size_t i = 0; i < n; i++) vec_push(&L->doc, s[i]);
  L->have_doc = true;
}

static const char *take_doc(Lexer *L) {
  if (!L->have_doc) return NULL;
  const char *doc = L->doc.len ? xstrndup(L->doc.data, (size_t)L->doc.len) : "";
  L->doc.len = 0;
  L->have_doc = false;
  return doc;
}

static void trim(const char **s, const char **e) {
  while (*s < *e && isspace((unsigned char)**s)) (*s)++;
  while (*e > *s && isspace((unsigned char)(*e)[-1])) (*e)--;
}

/* `// ...` up to the end of the line; `/// text` is a doc line. */
static void line_comment(Lexer *L) {
  const char *start = L->p;
  const char *e = memchr(start, '\n', (size_t)(L->end - start));
  if (!e) e = L->end;
  L->p = e;
  bool is_doc = e - start >= 3 && start[2] == '/' && !(e - start >= 4 && start[3] == '/');
  if (!is_doc) return;
  const char *s = start + 3;
  trim(&s, &e);
  add_doc_line(L, s, (size_t)(e - s));
}

/* The inside of a doc block comment (slash, two stars ... star, slash): each line trimmed, a leading `*`
 * (javadoc style) dropped, blank first and last lines dropped. */
static void block_doc(Lexer *L, const char *s, const char *e) {
  VEC(const char *) lines = {0};
  VEC(size_t) lens = {0};
  while (s <= e) {
    const char *nl = memchr(s, '\n', (size_t)(e - s));
    const char *le = nl ? nl : e;
    const char *ls = s;
    trim(&ls, &le);
    if (ls < le && *ls == '*') { ls++; if (ls < le && *ls == ' ') ls++; }
    vec_push(&lines, ls);
    vec_push(&lens, (size_t)(le - ls));
    if (!nl) break;
    s = nl + 1;
  }
  int first = 0, last = lines.len - 1;
  while (first <= last && lens.data[first] == 0) first++;
  while (last >= first && lens.data[last] == 0) last--;
  if (first > last) { add_doc_line(L, "", 0); return; }
  for (int i = first; i <= last; i++) add_doc_line(L, lines.data[i], lens.data[i]);
}

static void block_comment(Lexer *L) {
  const char *start = L->p;
  int start_line = L->line;
  const char *start_line_start = L->line_start;
  const char *q = start + 2;
  for (;; q++) {
    if (q + 1 >= L->end) {
      L->line = start_line;
      L->line_start = start_line_start;
      error_at(pos_of(L, start), "unterminated comment");
    }
    if (q[0] == '*' && q[1] == '/') break;
    if (*q == '\n') newline(L, q);
  }
  L->p = q + 2;
  /* Two stars open a doc comment; an empty comment of two stars and a
   * slash, or three stars, do not. */
  bool is_doc = q - start >= 3 && start[2] == '*' && start[3] != '*';
  if (is_doc) block_doc(L, start + 3, q);
}

/* Skips white space and comments; returns at the next token or the end. */
static void skip_space(Lexer *L) {
  while (L->p < L->end) {
    char c = *L->p;
    if (c == '\n') { newline(L, L->p); L->p++; }
    else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') L->p++;
    else if (c != '/') return;   /* a token: the common case */
    else if (starts_with(L, "//")) line_comment(L);
    else if (starts_with(L, "/*")) block_comment(L);
    else return;
  }
}

/* ---- tokens ------------------------------------------------------------------ */

/* Fills *t with the token spelled start..end (a keyword or punctuator
 * when id is not TOK_NONE) and moves past it. */
static void new_token(Lexer *L, Token *t, TokenKind kind, TokenId id, const char *start, const char *end) {
  *t = (Token){0};
  t->kind = kind;
  t->id = id;
  t->pos = pos_of(L, start);
  t->loc = start;
  t->len = (int)(end - start);
  t->text = id ? L->spelled[id] : intern(start, (size_t)(end - start));
  t->doc = take_doc(L);
  L->p = end;
  L->after = t->pos;          /* tokens do not span lines */
  L->after = pos_at(L->file, t->pos.line, (long)t->pos.col + t->len);
  L->after_loc = end;
}

static TokenId keyword_id(const char *s, size_t n) {
  uint32_t m = keywords_at[(unsigned char)s[0]];
  for (int i = FIRST_KEYWORD; m; i++, m >>= 1) {
    const char *kw = spellings[i];
    if ((m & 1) && strncmp(kw, s, n) == 0 && kw[n] == 0) return (TokenId)i;
  }
  return TOK_NONE;
}

static void ident(Lexer *L, Token *t) {
  const char *q = L->p;
  while (q < L->end && is_ident_char((unsigned char)*q)) q++;
  TokenId id = keyword_id(L->p, (size_t)(q - L->p));
  new_token(L, t, id ? TK_KEYWORD : TK_IDENT, id, L->p, q);
}

static const char *digits(const char *q, const char *end) {
  while (q < end && isdigit((unsigned char)*q)) q++;
  return q;
}

/* The value of the number spelled s..s+n: strtod wants a terminated string,
 * and a copy on the stack costs nothing (a long spelling, 000...1, is rare). */
static double number_value(const char *s, size_t n) {
  char tmp[64];
  char *copy = n < sizeof tmp ? tmp : xalloc(n + 1);
  memcpy(copy, s, n);
  copy[n] = 0;
  return strtod(copy, NULL);
}

/* 12, 0.5, .5, 1., 1e-6, 2.5E+3.  A `.` followed by another `.` is not
 * part of the number, so that `1..N` is 1 `..` N. */
static void number(Lexer *L, Token *t) {
  const char *start = L->p, *end = L->end;
  const char *q = digits(start, end);
  if (q < end && *q == '.' && !(q + 1 < end && q[1] == '.')) q = digits(q + 1, end);
  if (q < end && (*q == 'e' || *q == 'E')) {
    const char *x = q + 1;
    if (x < end && (*x == '+' || *x == '-')) x++;
    if (x < end && isdigit((unsigned char)*x)) q = digits(x, end);
  }
  if (q < end && is_ident_char((unsigned char)*q)) {
    const char *bad = q;
    while (bad < end && (is_ident_char((unsigned char)*bad) || *bad == '.')) bad++;
    error_at(pos_of(L, start), "invalid number '%.*s'", (int)(bad - start), start);
  }
  double v = number_value(start, (size_t)(q - start));
  if (isinf(v)) error_at(pos_of(L, start), "number out of range");
  new_token(L, t, TK_NUM, TOK_NONE, start, q);
  t->num = v;
}

/* Where the string starting at `start` ends (its closing quote); it must
 * end on the line it starts. */
static const char *string_end(Lexer *L, const char *start) {
  for (const char *q = start + 1;; q++) {
    if (q >= L->end || *q == '\n') error_at(pos_of(L, start), "unterminated string");
    if (*q == '"') return q;
    if (*q == '\\' && q + 1 < L->end && q[1] != '\n') q++;
  }
}

/* "...": escapes \" \\ \n \t. */
static void string(Lexer *L, Token *t) {
  const char *start = L->p;
  const char *close = string_end(L, start);
  char *val = xalloc((size_t)(close - start));  /* escapes only shrink */
  size_t n = 0;
  for (const char *q = start + 1; q < close; q++) {
    unsigned char c = (unsigned char)*q;
    if (c == '\\') {
      char e = *++q;
      if (e == '"' || e == '\\') val[n++] = e;
      else if (e == 'n') val[n++] = '\n';
      else if (e == 't') val[n++] = '\t';
      else error_at(pos_of(L, q - 1), "unknown escape sequence '\\%s'", char_desc((unsigned char)e));
      continue;
    }
    /* Non-ASCII bytes (UTF-8 text) are fine inside strings; control
     * characters other than tab are not. */
    if ((c < ' ' && c != '\t') || c == 0x7f) invalid_char(L, q);
    val[n++] = (char)c;
  }
  new_token(L, t, TK_STR, TOK_NONE, start, close + 1);
  t->str = val;
}

/* Every punctuator is one or two bytes long; the two-byte ones come first. */
static bool punctuator(Lexer *L, Token *t) {
  const char *p = L->p;
  bool two = p + 1 < L->end;
  uint32_t m = punctuators_at[(unsigned char)p[0]];
  for (int i = FIRST_PUNCT; m; i++, m >>= 1) {
    const char *s = spellings[i];
    if (!(m & 1) || (s[1] && !(two && p[1] == s[1]))) continue;
    new_token(L, t, TK_PUNCT, (TokenId)i, p, p + (s[1] ? 2 : 1));
    return true;
  }
  return false;
}

/* The end-of-file token sits right after the last token, so that
 * "expected '}' before end of file" points at a line with text on it. */
static void end_of_file(Lexer *L, Token *t) {
  *t = (Token){0};
  t->kind = TK_EOF;
  t->text = intern_str("end of file");
  t->pos = L->after;
  t->loc = L->after_loc;
  t->doc = take_doc(L);
}

void lex_init(Lexer *L, SrcFile *f) {
  /* the fixed spellings interned once an arena (an equation read again
   * starts a lexer: 10^6 of them) */
  static const char *spelled[TOK_COUNT];
  static unsigned spelled_gen;
  static bool have_spelled;
  *L = (Lexer){.file = f, .p = f->text, .end = f->text + f->len, .line_start = f->text, .line = 1};
  L->after = pos_at(f, 1, 1);
  L->after_loc = f->text;
  if (!have_spelled || spelled_gen != arena_generation()) {
    for (int i = 1; i < TOK_COUNT; i++) spelled[i] = intern_str(spellings[i]);
    spelled_gen = arena_generation();
    have_spelled = true;
  }
  memcpy(L->spelled, spelled, sizeof spelled);
  index_spellings();
  if (starts_with(L, "\xef\xbb\xbf")) { L->p += 3; L->line_start = L->p; }  /* UTF-8 BOM */
}

void lex_init_at(Lexer *L, SrcFile *f, const char *at, int line) {
  lex_init(L, f);
  const char *start = at;
  while (start > L->line_start && start[-1] != '\n') start--;
  L->p = at;
  L->line = line;
  L->line_start = start;
}

void lex_next(Lexer *L, Token *t) {
  skip_space(L);
  if (L->p >= L->end) { end_of_file(L, t); return; }
  unsigned char c = (unsigned char)*L->p;
  if (is_ident_start(c)) ident(L, t);
  else if (isdigit(c) || (c == '.' && L->p + 1 < L->end && isdigit((unsigned char)L->p[1]))) number(L, t);
  else if (c == '"') string(L, t);
  else if (!punctuator(L, t)) invalid_char(L, L->p);
}

void lex_unit(Lexer *L, Token *t) {
  const char *open = L->p - 1, *q = L->p;
  while (q < L->end && *q != ']' && *q != '\n') {
    unsigned char c = (unsigned char)*q;
    if ((c < ' ' && c != '\t') || c == 0x7f || c == '[') invalid_char(L, q);
    q++;
  }
  if (q >= L->end || *q != ']') error_at(pos_of(L, open), "expected ']' to close the unit");
  const char *s = L->p, *e = q;
  trim(&s, &e);
  if (s == e) error_at(pos_of(L, open), "empty unit");
  new_token(L, t, TK_STR, TOK_NONE, s, e);
  t->str = t->text;
  L->p = q + 1;
  L->after = pos_of(L, q + 1);
  L->after_loc = q + 1;
}

/* The parser pulls tokens one by one; the unit tests look at a whole file's. */
Token *lex_file(SrcFile *f) {
  Lexer L;
  lex_init(&L, f);
  VEC(Token) toks = {0};
  Token t;
  do {
    lex_next(&L, &t);
    vec_push(&toks, t);
  } while (t.kind != TK_EOF);
  return toks.data;
}
