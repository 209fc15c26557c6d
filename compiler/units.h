/*
 * units.h — declared units (`[bar]`, `[L/min]`, `[N*m/rad]`), read by
 * UDUNITS-2 (units.c), and dimensions: exponents of the SI base units.
 *
 * Values are SI inside the compiler and the simulator: a unit on input
 * is a conversion to SI done once, at compile time (unit_to_si); a unit
 * on output (find x [L/min]) the conversion back (unit_from_si).
 * UDUNITS-2's database is read on the first unit met, so that files
 * without units never pay for it.
 */
#ifndef NUTC_UNITS_H
#define NUTC_UNITS_H

#include "util.h"

/* The base dimensions, in the order they are printed (kg·m⁻¹·s⁻²).  The
 * radian is dimensionless (UDUNITS-2 says so too) but kept apart, so
 * that a message can say rad/s, and never compared. */
enum { DIM_KG, DIM_M, DIM_S, DIM_A, DIM_K, DIM_MOL, DIM_CD, DIM_RAD, DIM_COUNT, DIM_COMPARED = DIM_RAD };

/* Exponents in twelfths, so that sqrt, ^(1/3) and ^0.25 stay exact. */
#define DIM_DEN 12
typedef struct Dim { short e[DIM_COUNT]; } Dim;

typedef struct Unit {
  const char *text;     /* as written, blanks trimmed */
  Dim dim;
  double scale, offset; /* SI = scale*x + offset (offset: degC) */
  bool identity;        /* already SI: no conversion at all */
  void *conv;           /* UDUNITS-2 converter to SI (cv_converter *) */
  void *inverse;        /* and back */
} Unit;

/* The unit spelled text (from pos, for messages): each text is read once.
 * An unknown or unusable unit (a logarithmic one, a bare number) is an
 * error at pos. */
const Unit *unit_parse(const char *text, Pos pos);
extern bool units_declared;     /* some unit was read: the check has work */
double unit_to_si(const Unit *u, double x);
double unit_from_si(const Unit *u, double si);

/* The domain of a port (an alias of a potential and a flow). */
typedef enum {
  DOM_NONE, DOM_HYDRAULIC, DOM_TRANSLATIONAL, DOM_ROTATIONAL, DOM_ELECTRICAL, DOM_THERMAL, DOM_SIGNAL, DOM_COUNT
} PortDomain;
const char *port_domain_name(PortDomain d);   /* "hydraulic" */
PortDomain port_domain_lookup(const char *name);   /* DOM_NONE if it is none */

static inline Dim dim_none(void) { return (Dim){{0}}; }
bool dim_equal(Dim a, Dim b);           /* the radian not compared */
bool dim_is_none(Dim a);
Dim dim_mul(Dim a, Dim b);
Dim dim_div(Dim a, Dim b);
/* a^(num/den); false when an exponent would not be a whole twelfth */
bool dim_pow(Dim a, long num, long den, Dim *out);
/* "kg·m⁻¹·s⁻²" ("1" when dimensionless) */
const char *dim_text(Dim d);

#endif
