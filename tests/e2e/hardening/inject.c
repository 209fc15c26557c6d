/* the C method of inject.nut: m = 2*y; status 7 below y = 0.3 */
int twice(double y, double *m) {
  *m = 2 * y;
  return y < 0.3 ? 7 : 0;
}
