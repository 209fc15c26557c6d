/*
 * units.c — units read by UDUNITS-2 and the arithmetic of dimensions
 * (see units.h).
 *
 * UDUNITS-2 knows the prefixes, the derived and the customary units
 * (bar, cSt, L/min, rpm, degC); nutc asks it once per spelling, walks
 * the unit down to its SI product of base units (ut_accept_visitor) for
 * the dimension, and keeps its converter to that product for values.
 */
#include "units.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <udunits2.h>

bool units_declared;
static ut_system *units_system;
/* The units read so far, on the C heap: they outlive the arena, which the
 * fuzzer and the tests free after every input (a model uses a few dozen). */
typedef struct Known { Unit unit; struct Known *next; } Known;
static Known *known_units;

/* The database is read on the first unit, so that a file without units
 * costs nothing. */
static ut_system *system_at(Pos pos) {
  if (units_system) return units_system;
  ut_set_error_message_handler(ut_ignore);
  units_system = ut_read_xml(NULL);
  if (!units_system)
    error_at(pos, "cannot read the UDUNITS-2 units database (is libudunits2-data installed? "
             "UDUNITS2_XML_PATH names another)");
  return units_system;
}

/* ---- walking a unit down to its dimension -------------------------------- */

typedef struct Walk {
  Dim dim;
  const ut_unit *si;    /* the product of base units it is a multiple of */
  bool scaled;          /* met a Galilean unit: a scale or an offset */
  double scale, offset; /* SI = scale*x + offset, composed from the Galilean units met
                           (exact where UDUNITS-2's are: degC is x + 273.15, scale 1) */
  const char *bad;      /* why it cannot be used, or NULL */
} Walk;

static int base_index(const ut_unit *u) {
  static const char *const names[] = {
    [DIM_KG] = "kilogram", [DIM_M] = "meter", [DIM_S] = "second", [DIM_A] = "ampere",
    [DIM_K] = "kelvin", [DIM_MOL] = "mole", [DIM_CD] = "candela", [DIM_RAD] = "radian",
  };
  const char *name = ut_get_name(u, UT_ASCII);
  for (int i = 0; name && i < DIM_COUNT; i++)
    if (strcmp(name, names[i]) == 0) return i;
  return -1;   /* steradian: dimensionless */
}

static ut_status visit_basic(const ut_unit *u, void *arg) {
  Walk *w = arg;
  int i = base_index(u);
  if (i >= 0) w->dim.e[i] += DIM_DEN;
  w->si = u;
  return UT_SUCCESS;
}

static ut_status visit_product(const ut_unit *u, int n, const ut_unit *const *bases, const int *powers,
                               void *arg) {
  Walk *w = arg;
  for (int k = 0; k < n; k++) {
    int i = base_index(bases[k]);
    if (i >= 0) w->dim.e[i] = (short)(w->dim.e[i] + powers[k] * DIM_DEN);
  }
  w->si = u;
  return UT_SUCCESS;
}

static ut_visitor walker;

static ut_status visit_galilean(const ut_unit *u, double scale, const ut_unit *under, double offset,
                                void *arg) {
  (void)u;
  Walk *w = arg;   /* the outer unit first: its value x is scale*(x + offset) of under */
  w->scaled = true;
  w->offset = scale * (w->offset + offset);
  w->scale *= scale;
  return ut_accept_visitor(under, &walker, arg);
}

static ut_status visit_timestamp(const ut_unit *u, const ut_unit *t, double origin, void *arg) {
  (void)u; (void)t; (void)origin;
  ((Walk *)arg)->bad = "a time stamp is not a unit of a model's quantity";
  return UT_SUCCESS;
}

static ut_status visit_log(const ut_unit *u, double base, const ut_unit *ref, void *arg) {
  (void)u; (void)base; (void)ref;
  ((Walk *)arg)->bad = "a logarithmic unit cannot be converted to SI by a scale";
  return UT_SUCCESS;
}

static ut_visitor walker = {visit_basic, visit_product, visit_galilean, visit_timestamp, visit_log};

/* ---- units ------------------------------------------------------------------ */

static bool is_number(const char *s) {
  char *end;
  strtod(s, &end);
  return end != s && *end == 0;
}

/* ---- fractional powers ------------------------------------------------------
 * UDUNITS-2 takes whole powers only, and reads 'Pa^0.5' as Pa^0 times 5
 * ('.' multiplies): an orifice's flow coefficient in m^3/(s*Pa^0.5) came
 * out five times too small.  A unit with a power that is not whole is
 * taken apart here: factors, quotients and powers by a small parser, each
 * name by UDUNITS-2 (read_unit), the dimension in twelfths (DIM_DEN), the
 * scales multiplied. */
static const Unit *read_unit(const char *text, Pos pos);
static const Unit *remember(Unit unit, const char *text);

static bool fractional_power(const char *s) {
  for (const char *c = strchr(s, '^'); c; c = strchr(c + 1, '^')) {
    const char *d = c + 1;
    if (*d == '(') return true;
    if (*d == '-' || *d == '+') d++;
    while (*d >= '0' && *d <= '9') d++;
    if (*d == '.' && d[1] >= '0' && d[1] <= '9') return true;
  }
  return false;
}

typedef struct UnitParse { const char *text, *at; Pos pos; } UnitParse;

static void up_blanks(UnitParse *P) { while (*P->at == ' ') P->at++; }

/* A power: an integer, a decimal (0.5, 1.5, 0.25) or (p/q), in twelfths. */
static int up_exponent(UnitParse *P) {
  bool paren = *P->at == '(';
  if (paren) P->at++;
  char *end;
  double num = strtod(P->at, &end), den = 1;
  if (end == P->at) error_at(P->pos, "unit '%s': a number must follow '^'", P->text);
  P->at = end;
  if (paren && *P->at == '/') {
    den = strtod(P->at + 1, &end);
    if (end == P->at + 1 || den == 0) error_at(P->pos, "unit '%s': a power (p/q) needs a number q other than 0", P->text);
    P->at = end;
  }
  if (paren && *P->at++ != ')') error_at(P->pos, "unit '%s': ')' expected after the power", P->text);
  double twelfths = num / den * DIM_DEN;
  if (!(fabs(twelfths - round(twelfths)) < 1e-9) || fabs(twelfths) > 1200)
    error_at(P->pos, "unit '%s': a power must be a whole number of twelfths (1/2, 1/3, 0.25, ...)", P->text);
  return (int)round(twelfths);
}

static void up_product(UnitParse *P, Dim *dim, double *scale);

/* A name (read by UDUNITS-2) or a parenthesised product, with its power. */
static void up_power(UnitParse *P, Dim *dim, double *scale) {
  up_blanks(P);
  if (*P->at == '(') {
    P->at++;
    up_product(P, dim, scale);
    if (*P->at++ != ')') error_at(P->pos, "unit '%s': ')' expected", P->text);
  } else {
    const char *start = P->at;
    while (*P->at && !strchr("*/^() ", *P->at) && !(*P->at == '.' && P->at > start)) P->at++;
    if (P->at == start) error_at(P->pos, "unit '%s': a unit's name expected at '%s'", P->text, start);
    char *name = xstrndup(start, (size_t)(P->at - start));
    const Unit *u = read_unit(name, P->pos);
    if (u->offset != 0) error_at(P->pos, "unit '%s': '%s' has an offset and cannot be multiplied or raised", P->text, name);
    *dim = u->dim;
    *scale = u->identity ? 1 : u->scale;
  }
  up_blanks(P);
  if (*P->at != '^') return;
  P->at++;
  int twelfths = up_exponent(P);
  for (int i = 0; i < DIM_COUNT; i++) {
    long e = (long)dim->e[i] * twelfths;
    if (e % DIM_DEN) error_at(P->pos, "unit '%s': its power leaves a base unit with a power finer than 1/12", P->text);
    dim->e[i] = (short)(e / DIM_DEN);
  }
  *scale = pow(*scale, (double)twelfths / DIM_DEN);
}

static void up_product(UnitParse *P, Dim *dim, double *scale) {
  up_power(P, dim, scale);
  for (;;) {
    up_blanks(P);
    char op = *P->at;
    if (!op || op == ')') return;
    if (op == '*' || op == '.' || op == '/') P->at++;   /* else a blank multiplied: "N m" */
    Dim d; double sc;
    up_power(P, &d, &sc);
    *dim = op == '/' ? dim_div(*dim, d) : dim_mul(*dim, d);
    *scale = op == '/' ? *scale / sc : *scale * sc;
  }
}

static Unit fractional_unit(const char *text, Pos pos) {
  UnitParse P = {text, text, pos};
  Dim dim; double scale;
  up_product(&P, &dim, &scale);
  if (*P.at) error_at(pos, "unit '%s': unexpected '%s'", text, P.at);
  return (Unit){.dim = dim, .scale = scale, .identity = scale == 1};
}

static const Unit *read_unit(const char *text, Pos pos) {
  /* The knowledge base writes [-] for "no unit"; UDUNITS-2 spells it 1. */
  const char *spelling = strcmp(text, "-") == 0 ? "1" : text;
  if (is_number(spelling) && strcmp(spelling, "1") != 0)
    error_at(pos, "a unit cannot be a number ('%s'); an array size goes right after the name, "
             "without a blank: x[%s]", text, text);
  if (fractional_power(spelling)) return remember(fractional_unit(spelling, pos), text);
  ut_system *sys = system_at(pos);
  ut_unit *u = ut_parse(sys, spelling, UT_UTF8);
  if (!u) error_at(pos, "unknown unit '%s'", text);
  Walk w = {.scale = 1};
  if (ut_accept_visitor(u, &walker, &w) != UT_SUCCESS || (!w.bad && !w.si)) w.bad = "UDUNITS-2 cannot take it apart";
  if (w.bad) { ut_free(u); error_at(pos, "unit '%s': %s", text, w.bad); }
  Unit unit = {.dim = w.dim, .identity = !w.scaled, .scale = 1};
  if (!unit.identity) {
    cv_converter *to = ut_get_converter(u, (ut_unit *)w.si), *back = ut_get_converter((ut_unit *)w.si, u);
    if (!to || !back) { ut_free(u); error_at(pos, "unit '%s': UDUNITS-2 gives no conversion to SI", text); }
    unit.conv = to;
    unit.inverse = back;
    unit.offset = w.offset;
    unit.scale = w.scale;
  }
  ut_free(u);   /* its dimension and converters are all a Unit keeps (the converters are their own) */
  return remember(unit, text);
}

static const Unit *remember(Unit unit, const char *text) {
  Known *k = calloc(1, sizeof *k);
  char *copy = strdup(text);
  if (!k || !copy) error_plain("out of memory");
  k->unit = unit;
  k->unit.text = copy;
  k->next = known_units;
  known_units = k;
  return &k->unit;
}

const Unit *unit_parse(const char *text, Pos pos) {
  units_declared = true;
  for (Known *k = known_units; k; k = k->next)
    if (strcmp(k->unit.text, text) == 0) return &k->unit;
  return read_unit(text, pos);
}

double unit_to_si(const Unit *u, double x) {
  return u->identity ? x : u->conv ? cv_convert_double(u->conv, x) : u->scale * x;   /* no converter: a fractional power's */
}

double unit_from_si(const Unit *u, double si) {
  return u->identity ? si : u->inverse ? cv_convert_double(u->inverse, si) : si / u->scale;
}

/* ---- port domains ---------------------------------------------------------- */

static const char *const domain_names[DOM_COUNT] = {
  "", "hydraulic", "translational", "rotational", "electrical", "thermal", "signal",
};

const char *port_domain_name(PortDomain d) { return (unsigned)d < DOM_COUNT ? domain_names[d] : ""; }

PortDomain port_domain_lookup(const char *name) {
  for (int i = 1; i < DOM_COUNT; i++)
    if (strcmp(name, domain_names[i]) == 0) return (PortDomain)i;
  return DOM_NONE;
}

/* ---- dimensions ------------------------------------------------------------- */

bool dim_equal(Dim a, Dim b) {
  for (int i = 0; i < DIM_COMPARED; i++)
    if (a.e[i] != b.e[i]) return false;
  return true;
}

bool dim_is_none(Dim a) { return dim_equal(a, dim_none()); }

Dim dim_mul(Dim a, Dim b) {
  for (int i = 0; i < DIM_COUNT; i++) a.e[i] = (short)(a.e[i] + b.e[i]);
  return a;
}

Dim dim_div(Dim a, Dim b) {
  for (int i = 0; i < DIM_COUNT; i++) a.e[i] = (short)(a.e[i] - b.e[i]);
  return a;
}

bool dim_pow(Dim a, long num, long den, Dim *out) {
  if (den <= 0 || num > 1000 || num < -1000 || den > 1000) return false;
  for (int i = 0; i < DIM_COUNT; i++) {
    long e = (long)a.e[i] * num;
    if (e % den) return false;
    e /= den;
    if (e > 30000 || e < -30000) return false;
    out->e[i] = (short)e;
  }
  return true;
}

static void put_exponent(Buf *b, int twelfths) {
  static const char *const sup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  if (twelfths == DIM_DEN) return;
  if (twelfths % DIM_DEN) {   /* a fraction: m^(1/2) */
    int n = twelfths, d = DIM_DEN;
    for (int g = 12; g > 1; g--)
      if (n % g == 0 && d % g == 0) { n /= g; d /= g; }
    buf_printf(b, "^(%d/%d)", n, d);
    return;
  }
  int e = twelfths / DIM_DEN;
  if (e < 0) { buf_puts(b, "⁻"); e = -e; }
  char digits[16];
  snprintf(digits, sizeof digits, "%d", e);
  for (const char *c = digits; *c; c++) buf_puts(b, sup[*c - '0']);
}

const char *dim_text(Dim d) {
  static const char *const symbols[] = {"kg", "m", "s", "A", "K", "mol", "cd", "rad"};
  Buf b = {0};
  for (int i = 0; i < DIM_COUNT; i++) {
    if (!d.e[i]) continue;
    if (b.len) buf_puts(&b, "·");
    buf_puts(&b, symbols[i]);
    put_exponent(&b, d.e[i]);
  }
  const char *text = b.len ? xstrdup(b.data) : "1";   /* in the arena: the Buf leaked on every call */
  free(b.data);
  return text;
}
