/* C methods for method.nut: inputs by value, outputs by pointer, int status. */
#include <math.h>

int orifice_q(double p1, double p2, double *Q) {
  if (p1 < p2) return 3;               /* this element only flows forward */
  *Q = 2e-8 * sqrt(p1 - p2);
  return 0;
}

#include "nutrt.h"

/* Simpson's rule on 100 intervals of the subtask f: exact for a parabola. */
int simpson(const nrt_subtask *f, double a, double b, double *I) {
  int n = 100;
  double h = (b - a) / n, sum = 0;
  for (int i = 0; i <= n; i++) {
    double x = a + i * h, y;
    int st = f->run(f->ctx, &x, &y);
    if (st) return st;
    sum += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * y;
  }
  *I = sum * h / 3;
  return 0;
}
