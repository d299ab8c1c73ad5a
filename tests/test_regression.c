/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_regression: a cheap subset of the frozen figure references, recomputed (make check)

Re-solving every figure takes ~40 s, too slow for `make check`. This group re-solves only the
Fig. 3 HS case (F = 2.2e-3, w_B = 0.2, w_J = -0.4, at the N of the frozen file, ~1 s) exactly as
figures/fig3.c does, and compares its scalars and the sampled p, h, uB, uJ with the rows of
`data/regression/fig3.csv` for group /HS, each within the tolerance written on its row
(vehl_regress.c explains the choice: rtol 1e-6, measured variation ~1e-9). The full comparison
of every figure's data is `make check-regression` (it builds the data files first).

A frozen reference is our own earlier output: a miss means the solution moved (a change of the
model, the discretisation or the solver's fixed point), not necessarily that it became wrong.
Re-freeze deliberately with `make bless` and say why in the commit.
*/
#include "check.h"
#include "vehl.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdarg.h>
/* snprintf for labels and keys: truncation is acceptable there */
static void SNPRINTF(char *dst, size_t n, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(dst, n, fmt, ap);
  va_end(ap);
}

static const char *REF = "data/regression/fig3.csv";

static double scalar(const vehl_result *r, const char *n, int *ok)
{
  *ok = 1;
#define F(name, expr) if (!strcmp(n, name)) return (expr)
  F("eps", r->eps); F("attitude", r->attitude); F("h_min", r->h_min);
  F("theta_h_min", r->theta_h_min); F("p_max", r->p_max); F("theta_p_max", r->theta_p_max);
  F("chi_B", r->chi_B); F("chi_J", r->chi_J); F("chi_vB", r->chi_vB); F("chi_vJ", r->chi_vJ);
  F("chi_vB_no_n1", r->chi_vB_no_n1); F("P_in", r->P_in); F("D_film", r->D_film);
  F("P_vd_B", r->P_vd_B); F("P_vd_J", r->P_vd_J);
#undef F
  *ok = 0;
  return NAN;
}

static const double *curve(const vehl_result *r, const char *n)
{
  if (!strcmp(n, "p")) return r->p;
  if (!strcmp(n, "h")) return r->h;
  if (!strcmp(n, "uB")) return r->uB;
  if (!strcmp(n, "uJ")) return r->uJ;
  return NULL;
}

/* Compare r with the /HS rows of `in`; returns the worst |x - ref|/tol over all of them. With
   `report`, one check line per scalar and per curve. */
static double compare(FILE *in, const vehl_result *r, size_t N, const char *prov, int report,
                      size_t *nrows_out, int *unknown_out)
{
  char line[1024];
  double all = 0;
  rewind(in);
  char cur[64] = "";
  double worst = 0, wval = 0, wref = 0;
  size_t nrows = 0, ncur = 0;
  int unknown = 0;
#define FLUSHC()                                                                               \
  if (cur[0]) {                                                                                \
    char nm[160];                                                                              \
    SNPRINTF(nm, sizeof nm, "regression Fig. 3 HS %s: worst |x - ref|/tol over %zu samples "    \
             "(x %.6g, ref %.6g)", cur, ncur, wval, wref);                                      \
    if (report) check_close(nm, worst, 0, 0, 1.0, prov);                                       \
    all = fmax(all, worst);                                                                    \
  }
  while (fgets(line, sizeof line, in)) {
    char g[64], name[64];
    long idx;
    double val, rtol, atol;
    if (line[0] == '#' || sscanf(line, "%63[^,],%63[^,],%ld,%lf,%lf,%lf", g, name, &idx, &val,
                                 &rtol, &atol) != 6 || strcmp(g, "/HS"))
      continue;
    nrows++;
    if (idx < 0) {
      int ok;
      double x = scalar(r, name, &ok);
      char nm[128];
      SNPRINTF(nm, sizeof nm, "regression Fig. 3 HS %s", name);
      if (!ok) { unknown++; continue; }
      if (report) check_close(nm, x, val, rtol, atol, prov);
      double tol = rtol * fabs(val) + atol, e = fabs(x - val);
      all = fmax(all, tol > 0 ? e / tol : (e > 0 ? INFINITY : 0));
      continue;
    }
    const double *c = curve(r, name);
    if (!c || (size_t)idx >= N) { unknown++; continue; }
    if (strcmp(cur, name)) {
      FLUSHC();
      SNPRINTF(cur, sizeof cur, "%s", name);
      worst = 0;
      ncur = 0;
    }
    double e = fabs(c[idx] - val), tol = rtol * fabs(val) + atol;
    double q = tol > 0 ? e / tol : (e > 0 ? INFINITY : 0);
    if (q >= worst) { worst = q; wval = c[idx]; wref = val; }
    ncur++;
  }
  FLUSHC();
  *nrows_out = nrows;
  *unknown_out = unknown;
  return all;
}

void test_regression(void)
{
  FILE *in = fopen(REF, "r");
  if (!in) { check_true("regression: frozen reference present", 0, "cannot read %s (make bless)", REF); return; }
  char line[1024], rev[200] = "?";
  size_t N = 0;
  while (fgets(line, sizeof line, in) && line[0] == '#') {
    unsigned long n;
    if (sscanf(line, "# N: %lu", &n) == 1) N = n;
    if (!strncmp(line, "# source:", 9)) {
      const char *s = strstr(line, "revision ");
      if (s) SNPRINTF(rev, sizeof rev, "%.*s", (int)strcspn(s + 9, "\r\n"), s + 9);
    }
  }
  if (N < 32) { check_true("regression: N in the frozen header", 0, "N = %zu", N); fclose(in); return; }
  vehl_params par = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
  vehl_solver_opts opt = vehl_solver_opts_default();
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  int st = vehl_solve(w, &par, &opt, r);
  check_true("regression Fig. 3 HS: re-solved", st == 0, "status %d, N = %zu", st, N);
  char prov[300];
  SNPRINTF(prov, sizeof prov, "frozen regression %s, data revision %s", REF, rev);
  size_t nrows = 0;
  int unknown = 0;
  if (st == 0) compare(in, r, N, prov, 1, &nrows, &unknown);
  /* negative test: the same case at a load 2e-5 higher (a solution that has really moved) must
     fail the comparison */
  vehl_params moved = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3 * (1 + 2e-5), 0.2, -0.4, N);
  int st2 = vehl_solve(w, &moved, &opt, r);
  size_t n2;
  int u2;
  double wm = st2 == 0 ? compare(in, r, N, prov, 0, &n2, &u2) : 0;
  check_true("regression (negative): the HS solution at a 2e-5 larger load fails the comparison",
             st2 == 0 && wm > 1, "status %d, worst |x - ref|/tol = %.3g > 1", st2, wm);
  fclose(in);
  check_true("regression Fig. 3 HS: every frozen /HS row compared", st == 0 && nrows > 100 && !unknown,
             "%zu rows, %d not understood", nrows, unknown);
  vehl_result_free(r);
  vehl_workspace_free(w);
}
