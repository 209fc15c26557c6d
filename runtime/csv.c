/* csv.c — the result file: a header row of names, then one row of numbers
 * per output point, each printed as %.17g prints it (nrt_fmt_g17; round-trips
 * a double exactly)
 * and flushed within 20 ms, so that the rows computed before a failure
 * survive it. */
#include "nutrt.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

struct nrt_csv {
  FILE *f;
  int ncols;
  int owned;   /* 0 for stdout: flushed but not closed */
  double flushed;   /* wall-clock seconds of the last flush */
};

static int to_stdout(const char *path) { return !path || strcmp(path, "-") == 0; }

nrt_csv *nrt_csv_open(const char *path, int ncols, const char *const *names, nrt_err *err) {
  nrt_csv *csv = calloc(1, sizeof *csv);
  if (!csv) { nrt_fail(err, NRT_ENOMEM, NAN, "out of memory"); return NULL; }
  csv->ncols = ncols;
  csv->owned = !to_stdout(path);
  csv->f = csv->owned ? fopen(path, "w") : stdout;
  if (!csv->f) {
    nrt_fail(err, NRT_EIO, NAN, "cannot write '%s': %s", path, strerror(errno));
    free(csv);
    return NULL;
  }
  for (int i = 0; i < ncols; i++) fprintf(csv->f, "%s%s", i ? "," : "", names[i]);
  fputc('\n', csv->f);
  if (fflush(csv->f) != 0 || ferror(csv->f)) {
    nrt_fail(err, NRT_EIO, NAN, "cannot write '%s': %s", csv->owned ? path : "standard output",
             strerror(errno));
    nrt_csv_close(csv);
    return NULL;
  }
  return csv;
}

/* NRT_EIO when the row could not be written (disk full, closed pipe). */
int nrt_csv_row(nrt_csv *csv, const double *vals) {
  char num[NRT_FMT_MAX + 1];
  for (int i = 0; i < csv->ncols; i++) {
    char *p = num;
    if (i) *p++ = ',';
    p += nrt_fmt_g17(vals[i], p);
    fwrite(num, 1, (size_t)(p - num), csv->f);
  }
  fputc('\n', csv->f);
  /* flushed every 20 ms of wall time, not every row: a write per row was a
   * third of a fast simulation.  Failures close the file, which flushes. */
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  double t = (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
  if (t - csv->flushed >= 0.02) {
    csv->flushed = t;
    if (fflush(csv->f) != 0) return NRT_EIO;
  }
  return ferror(csv->f) ? NRT_EIO : NRT_OK;
}

void nrt_csv_close(nrt_csv *csv) {
  if (!csv) return;
  if (csv->owned) fclose(csv->f);
  else fflush(csv->f);
  free(csv);
}
