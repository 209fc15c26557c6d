/* C methods for method.nut: inputs by value, outputs by pointer, int status. */
#include <math.h>

int orifice_q(double p1, double p2, double *Q) {
  if (p1 < p2) return 3;               /* this element only flows forward */
  *Q = 2e-8 * sqrt(p1 - p2);
  return 0;
}
