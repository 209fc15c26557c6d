/* y = GAIN * u, GAIN from gain.h (the test rewrites it) */
#include "gain.h"

int amplify(double u, double *y) {
  *y = GAIN * u;
  return 0;
}
