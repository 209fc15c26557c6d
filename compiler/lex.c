/*
 * lex.c — turns one source file into an array of tokens (see ast.h).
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

static const char *keywords[] = {
  "use", "class", "super", "param", "var", "alias", "rel", "for", "in", "fun",
  "task", "on", "given", "find", "static", "steady", "transient", "output",
  "plot", "if", "then", "else", "and", "or", "not", "vary", "minimize",
  "subject", "to", "fit", "algorithm",
};

/* Longest first, so that `..` wins over `.` and `->` over `-`. */
static const char *punctuators[] = {
  "..", "->", "<=", ">=", "==", "!=",
  "(", ")", "[", "]", "{", "}", ",", ";", ":", ".", "=", "+", "-", "*", "/",
  "^", "<", ">",
};

typedef struct Lexer {
  SrcFile *file;
  const char *p, *end;
  const char *line_start;
  int line;
  VEC(Token) toks;
  VEC(char) doc;        /* doc comment text waiting for the next token */
  bool have_doc;
} Lexer;

static Pos pos_of(Lexer *L, const char *at) {
  return (Pos){L->file, L->line, (int)(at - L->line_start) + 1};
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
    else if (starts_with(L, "//")) line_comment(L);
    else if (starts_with(L, "/*")) block_comment(L);
    else return;
  }
}

/* ---- tokens ------------------------------------------------------------------ */

static Token *new_token(Lexer *L, TokenKind kind, const char *start, const char *end) {
  Token t = {0};
  t.kind = kind;
  t.pos = pos_of(L, start);
  t.loc = start;
  t.len = (int)(end - start);
  t.text = intern(start, (size_t)(end - start));
  t.doc = take_doc(L);
  vec_push(&L->toks, t);
  L->p = end;
  return &L->toks.data[L->toks.len - 1];
}

static bool is_keyword(const char *s, size_t n) {
  for (size_t i = 0; i < sizeof keywords / sizeof *keywords; i++)
    if (keywords[i][0] == s[0] && strlen(keywords[i]) == n && memcmp(keywords[i], s, n) == 0) return true;
  return false;
}

static void ident(Lexer *L) {
  const char *q = L->p;
  while (q < L->end && is_ident_char((unsigned char)*q)) q++;
  new_token(L, is_keyword(L->p, (size_t)(q - L->p)) ? TK_KEYWORD : TK_IDENT, L->p, q);
}

static const char *digits(const char *q, const char *end) {
  while (q < end && isdigit((unsigned char)*q)) q++;
  return q;
}

/* 12, 0.5, .5, 1., 1e-6, 2.5E+3.  A `.` followed by another `.` is not
 * part of the number, so that `1..N` is 1 `..` N. */
static void number(Lexer *L) {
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
  char *spelling = xstrndup(start, (size_t)(q - start));
  double v = strtod(spelling, NULL);
  if (isinf(v)) error_at(pos_of(L, start), "number out of range");
  new_token(L, TK_NUM, start, q)->num = v;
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
static void string(Lexer *L) {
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
  new_token(L, TK_STR, start, close + 1)->str = val;
}

static bool punctuator(Lexer *L) {
  for (size_t i = 0; i < sizeof punctuators / sizeof *punctuators; i++) {
    if (starts_with(L, punctuators[i])) {
      new_token(L, TK_PUNCT, L->p, L->p + strlen(punctuators[i]));
      return true;
    }
  }
  return false;
}

/* The end-of-file token sits right after the last token, so that
 * "expected '}' before end of file" points at a line with text on it. */
static void end_of_file(Lexer *L) {
  Token t = {0};
  t.kind = TK_EOF;
  t.text = intern_str("end of file");
  if (L->toks.len) {
    Token *last = &L->toks.data[L->toks.len - 1];
    t.pos = last->pos;
    t.pos.col += last->len;
    t.loc = last->loc + last->len;
  } else {
    t.pos = (Pos){L->file, 1, 1};
    t.loc = L->file->text;
  }
  t.doc = take_doc(L);
  vec_push(&L->toks, t);
}

Token *lex_file(SrcFile *f) {
  Lexer L = {.file = f, .p = f->text, .end = f->text + f->len, .line_start = f->text, .line = 1};
  /* room for a token every 4 bytes (model files have about one in 5-6): few regrowths */
  size_t guess = f->len / 4 + 8;
  if (guess < (size_t)1 << 30) {
    L.toks.data = xrealloc_arr(NULL, 0, guess, sizeof(Token));
    L.toks.cap = (int)guess;
  }
  if (starts_with(&L, "\xef\xbb\xbf")) { L.p += 3; L.line_start = L.p; }  /* UTF-8 BOM */
  for (;;) {
    skip_space(&L);
    if (L.p >= L.end) break;
    unsigned char c = (unsigned char)*L.p;
    if (is_ident_start(c)) ident(&L);
    else if (isdigit(c) || (c == '.' && L.p + 1 < L.end && isdigit((unsigned char)L.p[1]))) number(&L);
    else if (c == '"') string(&L);
    else if (!punctuator(&L)) invalid_char(&L, L.p);
  }
  end_of_file(&L);
  return L.toks.data;
}
