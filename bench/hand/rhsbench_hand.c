/* bench/hand/rhsbench_hand.c — the same measurement as bench/rhsbench.c for
 * the hand-written right-hand sides (cascade.c, rcladder.c are included with
 * their main renamed; HAND_RHS, HAND_SETUP name the model's parts). */
#define _POSIX_C_SOURCE 200809L
#include <time.h>

#define main hand_main
#include HAND
#undef main

int main(int argc, char **argv) {
  long reps = argc > 1 ? atol(argv[1]) : 100;
  int n = argc > 2 ? atoi(argv[2]) : 1000;
  Model m;
  HAND_SETUP(m, n);
  double *y = calloc((size_t)n, sizeof *y), *ydot = calloc((size_t)n, sizeof *ydot);
  rhs(&m, 0, y, ydot);
  struct timespec a, b;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &a);
  for (long r = 0; r < reps; r++) rhs(&m, 0, y, ydot);
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
  double ns = ((double)(b.tv_sec - a.tv_sec) * 1e9 + (double)(b.tv_nsec - a.tv_nsec)) / (double)reps;
  double sum = 0;
  for (int i = 0; i < n; i++) sum += ydot[i];
  printf("hand %d states %.1f ns per rhs (%.3f ns per state) checksum %.17g\n", n, ns, ns / n, sum);
  return 0;
}
