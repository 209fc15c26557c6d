/* laminar resistance: Q = (p1 - p2)/R */
int laminar_q(double p1, double p2, double R, double *Q) {
  if (R <= 0) return 1;
  *Q = (p1 - p2) / R;
  return 0;
}
