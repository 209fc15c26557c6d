/* The C method of groups.nut's cascade: w = sqrt(a) (the compiler cannot
 * differentiate it, so its input's column goes by differences). */
#include <math.h>
int root_of(double a, double *w) {
  *w = sqrt(a);
  return 0;
}
