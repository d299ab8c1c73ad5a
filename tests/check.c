/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# check.c: harness and test runner

`run_tests [group ...]` runs every registered group (or those named). The closing line is
`N passed, N failed`; the exit status is non-zero on any failure.
*/
#include "check.h"
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int npass, nfail;

void check_close(const char *name, double x, double ref, double rtol, double atol,
                 const char *provenance)
{
  double err = fabs(x - ref), tol = rtol * fabs(ref) + atol;
  int ok = isfinite(x) && err <= tol;
  printf("%s %s: %.10g vs %.10g (err %.3g, tol %.3g = %.1e rel + %.1e abs; %s)\n",
         ok ? "ok  " : "FAIL", name, x, ref, err, tol, rtol, atol, provenance);
  ok ? npass++ : nfail++;
}

void check_true(const char *name, int ok, const char *fmt, ...)
{
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  printf("%s %s: %s\n", ok ? "ok  " : "FAIL", name, buf);
  ok ? npass++ : nfail++;
}

int check_failed(void) { return nfail; }

int check_summary(void)
{
  printf("%d passed, %d failed\n", npass, nfail);
  return nfail;
}

/* the registry lives in tests/registry.c */
extern const test_entry vehl_tests[], vehl_tests_on_request[];

/* no arguments: every group of vehl_tests; else the groups named (of either table) */
int main(int argc, char **argv)
{
  setvbuf(stdout, NULL, _IOLBF, 0);
  const test_entry *table[2] = {vehl_tests, vehl_tests_on_request};
  for (int k = 0; k < 2; k++)
    for (const test_entry *t = table[k]; t->group; t++) {
      int run = argc < 2 && k == 0;
      for (int a = 1; a < argc; a++) run |= strcmp(argv[a], t->group) == 0;
      if (!run) continue;
      clock_t c0 = clock();
      printf("# %s\n", t->group);
      t->fn();
      printf("# %s: %.2f s cpu\n", t->group, (double)(clock() - c0) / CLOCKS_PER_SEC);
    }
  return check_summary() ? 1 : 0;
}
