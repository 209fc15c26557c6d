/* outfile.c — result files written whole, and simulators stopped by a
 * signal between two rows.
 *
 * A result file (CSV, SVG) is written to a temporary file in its own
 * directory and renamed onto its name when it is closed: a reader, or
 * another simulator writing the same file at the same time, never sees it
 * half written.  Standard output, devices and pipes are written directly.
 *
 * SIGINT, SIGTERM and SIGHUP (nutc run forwards them, and sends SIGTERM
 * when it dies) set a flag that the CSV writer reads after each row: the
 * run stops there, keeping the rows so far, and the simulator exits with
 * 128 + the signal.  A run that writes no row for 3 seconds after the
 * signal dies of SIGALRM.  The flag is the runtime's one piece of global
 * state: a signal handler has nowhere else to put it. */
#include "nutrt.h"

#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static volatile sig_atomic_t stop_signal;

static void on_stop(int sig) {
  if (!stop_signal) stop_signal = sig;
  alarm(3);
}

void nrt_stop_on_signals(void) {
  struct sigaction sa = {0};
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  int sigs[] = {SIGINT, SIGTERM, SIGHUP};
  for (int i = 0; i < 3; i++) {
    struct sigaction old;
    sigaction(sigs[i], NULL, &old);
    if (old.sa_handler != SIG_IGN) sigaction(sigs[i], &sa, NULL);
  }
}

int nrt_stopped(void) { return stop_signal; }

int nrt_wopen(nrt_wfile *w, const char *path) {
  *w = (nrt_wfile){0};
  if (!path || strcmp(path, "-") == 0) { w->f = stdout; return 0; }
  char *real = realpath(path, NULL);   /* through a symbolic link, not onto it */
  struct stat st;
  if (real && stat(real, &st) == 0 && !S_ISREG(st.st_mode)) {   /* /dev/null, a pipe: as it is */
    free(real);
    w->f = fopen(path, "w");
    return w->f ? 0 : errno;
  }
  w->target = real ? real : strdup(path);
  const char *slash = strrchr(w->target, '/');
  int dirlen = slash ? (int)(slash - w->target) : 0;
  size_t n = (size_t)dirlen + 40;
  w->tmp = malloc(n);
  if (!w->target || !w->tmp) { nrt_wclose(w, 0); return ENOMEM; }
  if (slash) snprintf(w->tmp, n, "%.*s/.nutc-%d-XXXXXX", dirlen, w->target, (int)getpid());
  else snprintf(w->tmp, n, ".nutc-%d-XXXXXX", (int)getpid());
  int fd = mkstemp(w->tmp);
  if (fd < 0) { int e = errno; free(w->tmp); w->tmp = NULL; nrt_wclose(w, 0); return e; }
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  w->f = fdopen(fd, "w");
  if (!w->f) { int e = errno; close(fd); nrt_wclose(w, 0); return e; }
  return 0;
}

/* The last whole line: a file that failed mid-row is cut after its last '\n'. */
static void cut_to_last_line(FILE *f) {
  int fd = fileno(f);
  struct stat st;
  if (fstat(fd, &st) != 0 || st.st_size == 0) return;
  char buf[4096];
  off_t end = st.st_size;
  while (end > 0) {
    off_t from = end > (off_t)sizeof buf ? end - (off_t)sizeof buf : 0;
    ssize_t n = pread(fd, buf, (size_t)(end - from), from);
    if (n <= 0) return;
    for (ssize_t i = n; i > 0; i--)
      if (buf[i - 1] == '\n') {
        if (from + i != st.st_size) (void)!ftruncate(fd, from + i);
        return;
      }
    end = from;
  }
  (void)!ftruncate(fd, 0);
}

int nrt_wclose(nrt_wfile *w, int keep) {
  int err = 0;
  if (w->f) {
    int bad = fflush(w->f) != 0 || ferror(w->f);
    err = bad ? (errno ? errno : EIO) : 0;
    if (bad && w->tmp && keep) cut_to_last_line(w->f);
    if (w->f != stdout && fclose(w->f) != 0 && !err) err = errno ? errno : EIO;
  }
  if (w->tmp) {
    if ((err && !keep) || !w->f || rename(w->tmp, w->target) != 0) {
      if (!err) err = errno ? errno : EIO;
      unlink(w->tmp);
    }
  }
  free(w->tmp);
  free(w->target);
  *w = (nrt_wfile){0};
  return err;
}
