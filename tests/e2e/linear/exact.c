/* The outlet orifice of exact.nut's Leak as a C method: Q = K2 sqrt(p). */
#include <math.h>
int leak_q(double p, double *q) {
  *q = 1e-8 * sqrt(p);
  return 0;
}
