/* The outlet orifice of leak.nut as a C method: Q = 1e-8 sqrt(p). */
#include <math.h>
int leak_q(double p, double *q) {
  *q = 1e-8 * sqrt(p);
  return 0;
}
