/* csv.c — the result file: a header row of names, then one row of numbers
 * per output point, each printed as %.17g prints it (nrt_fmt_g17; round-trips
 * a double exactly)
 * and flushed within 20 ms, so that the rows computed before a failure
 * survive it.  A file (not standard output) is written whole (outfile.c):
 * to a temporary file renamed onto its name when closed, after a failure
 * too, then holding the whole rows written before it. */
#include "nutrt.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

struct nrt_csv {
  nrt_wfile w;
  FILE *f;
  int ncols;
  int owned;   /* 0 for stdout: flushed but not closed */
  double flushed;   /* wall-clock seconds of the last flush */
  long rows;
  char *path;
};

static int to_stdout(const char *path) { return !path || strcmp(path, "-") == 0; }

long nrt_csv_rows(const nrt_csv *csv) { return csv ? csv->rows : 0; }
const char *nrt_csv_path(const nrt_csv *csv) { return csv && csv->owned ? csv->path : NULL; }

nrt_csv *nrt_csv_open(const char *path, int ncols, const char *const *names, nrt_err *err) {
  nrt_csv *csv = calloc(1, sizeof *csv);
  if (!csv) { nrt_fail(err, NRT_ENOMEM, NAN, "out of memory"); return NULL; }
  csv->ncols = ncols;
  csv->owned = !to_stdout(path);
  int e = nrt_wopen(&csv->w, path);
  csv->f = csv->w.f;
  csv->path = csv->owned ? strdup(path) : NULL;
  if (e || (csv->owned && !csv->path)) {
    nrt_fail(err, NRT_EIO, NAN, "cannot write '%s': %s", path, strerror(e ? e : ENOMEM));
    nrt_wclose(&csv->w, 0);
    free(csv->path);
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
  csv->rows++;
  if (nrt_stopped()) return NRT_ESIGNAL;   /* after a whole row */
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
  nrt_wclose(&csv->w, 1);
  free(csv->path);
  free(csv);
}
