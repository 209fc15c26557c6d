/* test_rt_signal.c — disturbance signals and tables against hand-computed
 * values; every table error message. */
#include "check.h"
#include "nutrt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  fputs(text, f);
  fclose(f);
}

static void test_step_ramp(void) {
  check_near("step before", nrt_sig_step(0.5, 1, 3, 1), 1, 0, 0);
  check_near("step at", nrt_sig_step(1, 1, 3, 1), 3, 0, 0);
  check_near("step after", nrt_sig_step(7, 1, 3, 1), 3, 0, 0);
  /* ramp 10 → 20 over [1, 3]: slope 5 */
  check_near("ramp before", nrt_sig_ramp(0, 1, 3, 10, 20), 10, 0, 0);
  check_near("ramp at t0", nrt_sig_ramp(1, 1, 3, 10, 20), 10, 0, 0);
  check_near("ramp middle", nrt_sig_ramp(2, 1, 3, 10, 20), 15, 1e-15, 0);
  check_near("ramp 2.5", nrt_sig_ramp(2.5, 1, 3, 10, 20), 17.5, 1e-15, 0);
  check_near("ramp at t1", nrt_sig_ramp(3, 1, 3, 10, 20), 20, 0, 0);
  check_near("ramp after", nrt_sig_ramp(9, 1, 3, 10, 20), 20, 0, 0);
  check_near("ramp zero length is a step", nrt_sig_ramp(2, 2, 2, 10, 20), 20, 0, 0);
}

static void test_sine(void) {
  /* 1 + 2 sin(2π·1·0.125) = 1 + 2 sin(π/4) = 1 + √2 */
  check_near("sine eighth period", nrt_sig_sine(0.125, 2, 1, 0, 1), 1 + sqrt(2), 1e-14, 0);
  /* 3 sin(π/6) = 1.5 at t = 0 */
  check_near("sine phase", nrt_sig_sine(0, 3, 50, 3.14159265358979323846 / 6, 0), 1.5, 1e-14, 0);
  /* 50 Hz, t = 5 ms: a quarter period, sin(π/2) = 1 */
  check_near("sine 50 Hz quarter", nrt_sig_sine(0.005, 4, 50, 0, -1), 3, 1e-14, 0);
}

static void test_pulse(void) {
  /* low 0, high 5, from t = 1, 0.2 wide, every 1 s */
  check_near("pulse before start", nrt_sig_pulse(0.5, 0, 5, 1, 0.2, 1), 0, 0, 0);
  check_near("pulse rising edge", nrt_sig_pulse(1, 0, 5, 1, 0.2, 1), 5, 0, 0);
  check_near("pulse on", nrt_sig_pulse(1.1, 0, 5, 1, 0.2, 1), 5, 0, 0);
  check_near("pulse falling edge", nrt_sig_pulse(1.2, 0, 5, 1, 0.2, 1), 0, 0, 0);
  check_near("pulse off", nrt_sig_pulse(1.9, 0, 5, 1, 0.2, 1), 0, 0, 0);
  check_near("pulse second", nrt_sig_pulse(2.0, 0, 5, 1, 0.2, 1), 5, 0, 0);
  check_near("pulse fourth on", nrt_sig_pulse(4.15, 0, 5, 1, 0.2, 1), 5, 0, 0);
  check_near("pulse fourth off", nrt_sig_pulse(4.25, 0, 5, 1, 0.2, 1), 0, 0, 0);
  /* t_on + 3*period computed in floating point: 1 + 3*0.1 rounds to just
   * below 1.3 of (1.3 - 1)/0.1; it is still the start of pulse 3 */
  check_near("pulse edge rounding", nrt_sig_pulse(1 + 3 * 0.1, -1, 1, 1, 0.05, 0.1), 1, 0, 0);
  check_near("single pulse on", nrt_sig_pulse(1.1, 0, 5, 1, 0.2, 0), 5, 0, 0);
  check_near("single pulse after", nrt_sig_pulse(2.05, 0, 5, 1, 0.2, 0), 0, 0, 0);
  check_near("single pulse negative period", nrt_sig_pulse(2.05, 0, 5, 1, 0.2, -1), 0, 0, 0);
}

static void test_table(void) {
  write_file("tab.csv",
             "# measured supply pressure\n"
             "time, p, Q\n"
             "\n"
             "0, 10, 1\n"
             "1, 20, 3\r\n"
             "  # a comment between rows\n"
             "3, 0, 4\n");
  nrt_err err = {0};
  nrt_table *p = nrt_table_load("tab.csv", NULL, &err);
  if (!check_true("table load", p != NULL, err.msg)) return;
  check_near("table clamp left", nrt_table_eval(p, -1), 10, 0, 0);
  check_near("table at first", nrt_table_eval(p, 0), 10, 0, 0);
  check_near("table interp 0.5", nrt_table_eval(p, 0.5), 15, 1e-15, 0);
  check_near("table at knot", nrt_table_eval(p, 1), 20, 0, 0);
  check_near("table interp 2", nrt_table_eval(p, 2), 10, 1e-15, 0);
  check_near("table interp 2.5", nrt_table_eval(p, 2.5), 5, 1e-15, 0);
  check_near("table at last", nrt_table_eval(p, 3), 0, 0, 0);
  check_near("table clamp right", nrt_table_eval(p, 100), 0, 0, 0);
  nrt_table_free(p);
  nrt_table *q = nrt_table_load("tab.csv", "Q", &err);
  if (!check_true("table load column Q", q != NULL, err.msg)) return;
  check_near("table Q interp 2", nrt_table_eval(q, 2), 3.5, 1e-15, 0);
  nrt_table_free(q);

  /* a longer table exercises the binary search: v = 2t + 1 at t = 0..99 */
  FILE *f = fopen("long.csv", "w");
  fputs("t,v\n", f);
  for (int i = 0; i < 100; i++) fprintf(f, "%d,%d\n", i, 2 * i + 1);
  fclose(f);
  nrt_table *l = nrt_table_load("long.csv", "v", &err);
  if (!check_true("table load long", l != NULL, err.msg)) return;
  int ok = 1;
  for (double t = 0; t <= 99; t += 0.37) ok &= fabs(nrt_table_eval(l, t) - (2 * t + 1)) <= 1e-12;
  check_true("table long interpolation", ok, "some point off the line v = 2t + 1");
  nrt_table_free(l);
}

/* Loads `text` as f.csv and checks the message. */
static void check_table_error(const char *name, const char *text, const char *column, const char *want) {
  write_file("f.csv", text);
  nrt_err err = {0};
  nrt_table *tab = nrt_table_load("f.csv", column, &err);
  if (tab) { check_true(name, 0, "loaded a bad table"); nrt_table_free(tab); return; }
  check_str(name, err.msg, want);
}

static void test_table_errors(void) {
  nrt_err err = {0};
  nrt_table *tab = nrt_table_load("no-such.csv", NULL, &err);
  check_true("table missing file", !tab && strncmp(err.msg, "no-such.csv: cannot open: ", 26) == 0 &&
             err.status == NRT_EIO, err.msg);
  check_table_error("table empty file", "# only a comment\n\n", NULL,
                    "f.csv: no header row: the file holds no data");
  write_file("f.csv", "\n0, 1\n1, 2\n");
  tab = nrt_table_load("f.csv", NULL, &err);
  check_true("table numbers instead of header", !tab && strncmp(err.msg, "f.csv:2: no header row", 22) == 0,
             err.msg);
  check_table_error("table unknown column", "#\nt, p, Q\n0, 1, 2\n1, 2, 3\n", "x",
                    "f.csv:2: no column 'x'; the columns are: t, p, Q");
  check_table_error("table one column", "t\n0\n1\n", NULL,
                    "f.csv:1: a table needs two columns (time and a value), found one");
  check_table_error("table not a number", "t, p\n0, 1\n\n0.5, abc\n", NULL,
                    "f.csv:4: 'abc' in column 'p' is not a number");
  check_table_error("table bad time", "t, p\n0, 1\n1x, 2\n", NULL,
                    "f.csv:3: '1x' in column 't' is not a number");
  check_table_error("table short row", "t, p, Q\n0, 1, 2\n1, 2\n", "Q",
                    "f.csv:3: 2 cells, but column 'Q' is column 3");
  check_table_error("table one row", "t, p\n0, 1\n", NULL,
                    "f.csv: a table needs at least 2 data rows, found 1");
  check_table_error("table time not increasing", "t,p\n0,0\n0.1,1\n# x\n0.2,2\n0.4,3\n0.3,4\n", NULL,
                    "f.csv:7: time 0.3 is not greater than the previous 0.4");
  check_table_error("table repeated time", "t,p\n0,0\n0,1\n", NULL,
                    "f.csv:3: time 0 is not greater than the previous 0");
}

int main(void) {
  test_step_ramp();
  test_sine();
  test_pulse();
  test_table();
  test_table_errors();
  CHECK_DONE();
}
