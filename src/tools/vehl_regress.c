/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_regress: frozen regression references of the figure data (bless / check)

    vehl_regress bless FILE.h5 OUT.csv "WHAT"   freeze FILE.h5 into OUT.csv (make bless)
    vehl_regress check FILE.h5 REF.csv          compare FILE.h5 with REF.csv (make check-regression)

A frozen reference is OUR OWN earlier output, kept in `data/regression/`, apart from the
published and analytic references of `data/reference/`. It detects that a curve or scalar has
moved; it says nothing about whether either value is right (that is what the other checks do).

What is frozen, from every top-level group of the file:

- a solution group (it has a `theta` dataset): the quantities of vehl_quantity.h flagged
  VEHL_QF_REG (attributes), and every
  `STRIDE`-th sample of the curves p, h, uB, uJ;
- a sweep group (it has an `x` dataset): every point of x, status and the VEHL_QF_REGSWEEP
  quantities; at check time
  a point is matched by its swept value `x` (relative 1e-12), not by its position, so a sweep run
  in another order compares point by point; a frozen `x` that is no longer swept fails.

Tolerances (written on every row, so each reference carries its own): `|x - ref| <= rtol |ref| +
atol` with rtol = REG_RTOL = 1e-6 and atol = REG_RTOL times a scale of the quantity (c for film
and gap, the curve's max |value| for p, uB, uJ, 1 rad/1 for angles and eps, max(chi_B, chi_J)
for the torque parameters, P_in for powers); integer sweep statuses exactly. Why 1e-6: at the
default Newton tolerance 1e-10 the converged residual is ~1e-15; re-solving the Fig. 3 HS case
at tol 1e-6 moves scalars and p by at most a few 1e-9 relative (measured by vehl_macros at every
make paper, quoted there), and a change of the continuation path (revision 5eff599 -> ed4e132) moved no frozen value
by more than 2.3e-4 of this tolerance; 1e-6 leaves a factor ~1000 for
summation-order differences between BLAS/FFTW builds, and still catches any change of the
discretisation, kernel or post-processing (those move results by 1e-4 and more). NaN (a sweep
point without a result) matches only NaN.
*/
#include "vehl_error.h"
#include "vehl_h5read.h"
#include "vehl_quantity.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define REG_RTOL 1e-6
#define STRIDE 16
/* the revision of the blessing build: $VEHL_REVISION (the Makefile exports git describe) */
static const char *revision(void)
{
  const char *r = getenv("VEHL_REVISION");
  return r && *r ? r : "unknown";
}

/* what is frozen: the quantities of vehl_quantity.h flagged VEHL_QF_REG (solution groups) and
   VEHL_QF_REGSWEEP (sweep groups, after x and status), and these curves */
static const char *CURVES[] = {"p", "h", "uB", "uJ", 0};

static int has_dset(vehl_h5 *f, const char *g, const char *d) { return vehl_h5_exists(f, g, d); }

static double *read_dset(vehl_h5 *f, const char *g, const char *d, size_t *n)
{
  return vehl_h5_array(f, g, d, n);
}

static int get_attr(vehl_h5 *f, const char *g, const char *name, double *v)
{
  return vehl_h5_scalar(f, g, name, v) ? -1 : 0;
}

/* the absolute-tolerance scale of a quantity (see the header and vehl_qscale) */
static double scalar_scale(vehl_h5 *f, const char *g, int q)
{
  double c = 1, a = 0, b = 0;
  switch (vehl_quantities[q].scale) {
  case VEHL_QS_CLEARANCE: get_attr(f, g, "c", &c); return c;
  case VEHL_QS_MAGNITUDE: get_attr(f, g, vehl_quantities[q].name, &a); return fabs(a);
  case VEHL_QS_TORQUE:
    get_attr(f, g, "chi_B", &a);
    get_attr(f, g, "chi_J", &b);
    return fmax(fabs(a), fabs(b));
  case VEHL_QS_POWER: get_attr(f, g, "P_in", &a); return fabs(a);
  default: return 1; /* eps [-], angles [rad] */
  }
}

static double maxabs(const double *v, size_t n)
{
  double m = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(v[i])) m = fmax(m, fabs(v[i]));
  return m;
}

static int bless(const char *h5, const char *out, const char *what)
{
  vehl_h5 *f = vehl_h5_open(h5);
  if (!f) { fprintf(stderr, "vehl_regress: %s\n", vehl_last_error()); return 2; }
  char tmp[1024];
  snprintf(tmp, sizeof tmp, "%s.tmp", out);
  FILE *o = fopen(tmp, "w");
  if (!o) { fprintf(stderr, "vehl_regress: cannot write %s\n", tmp); vehl_h5_close(f); return 2; }
  char *rs = vehl_h5_string(f, "/", "revision"), *ds = vehl_h5_string(f, "/", "driver");
  const char *rev = rs ? rs : "unknown", *drv = ds ? ds : "unknown";
  size_t ng = 0;
  char **groups = vehl_h5_groups(f, "/", &ng);
  double N = 0;
  for (size_t k = 0; k < ng && !N; k++) get_attr(f, groups[k], "N", &N);
  time_t now = time(NULL);
  char date[32];
  strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", gmtime(&now));
  fprintf(o, "# vehl frozen regression reference: OUR OWN output, frozen; not a published or analytic value\n");
  fprintf(o, "# what: %s\n", what);
  fprintf(o, "# source: %s, written by driver %s at revision %s\n", h5, drv, rev);
  if (N > 0) fprintf(o, "# N: %.0f\n", N);
  else fprintf(o, "# N: not recorded in this file's groups (the driver's default; see its usage line)\n");
  fprintf(o, "# blessed: %s by vehl_regress at revision %s (make bless)\n", date, revision());
  fprintf(o, "# tolerance: |x - value| <= rtol |value| + atol per row; rtol = %g, atol = %g x scale "
             "(c for h, max|curve| for p/uB/uJ, max(chi_B, chi_J) for chi, P_in for powers, 1 for "
             "eps and angles [rad]); sweep status exact; NaN matches NaN only\n", REG_RTOL, REG_RTOL);
  fprintf(o, "# samples: every %d-th arc of each curve; index -1 = scalar attribute of the group\n", STRIDE);
  fprintf(o, "group,name,index,value,rtol,atol\n");
  size_t rows = 0;
  for (size_t k = 0; k < ng; k++) {
    const char *g = groups[k];
    if (has_dset(f, g, "theta")) {
      for (int q = 0; q < VEHL_NQ; q++) {
        double v;
        const char *s = vehl_quantities[q].name;
        if (!(vehl_quantities[q].flags & VEHL_QF_REG) || get_attr(f, g, s, &v)) continue;
        fprintf(o, "%s,%s,-1,%.17g,%g,%.3g\n", g, s, v, REG_RTOL, REG_RTOL * scalar_scale(f, g, q));
        rows++;
      }
      double c = 1;
      get_attr(f, g, "c", &c);
      for (const char **s = CURVES; *s; s++) {
        size_t n;
        double *v = read_dset(f, g, *s, &n);
        if (!v) continue;
        double sc = !strcmp(*s, "h") ? c : maxabs(v, n);
        for (size_t i = 0; i < n; i += STRIDE, rows++)
          fprintf(o, "%s,%s,%zu,%.17g,%g,%.3g\n", g, *s, i, v[i], 0.0, REG_RTOL * sc);
        free(v);
      }
    } else if (has_dset(f, g, "x")) {
      /* x and status first (check matches points by x), then the VEHL_QF_REGSWEEP quantities */
      for (int q = -2; q < VEHL_NQ; q++) {
        if (q >= 0 && !(vehl_quantities[q].flags & VEHL_QF_REGSWEEP)) continue;
        const char *s = q == -2 ? "x" : q == -1 ? "status" : vehl_quantities[q].name;
        size_t n;
        double *v = read_dset(f, g, s, &n);
        if (!v) continue;
        int exact = q == -1, isx = q == -2;
        /* in a sweep every scaled quantity is scaled by its largest |value| over the sweep */
        double sc = q >= 0 && vehl_quantities[q].scale != VEHL_QS_ONE ? maxabs(v, n) : 1;
        for (size_t i = 0; i < n; i++, rows++)
          fprintf(o, "%s,%s,%zu,%.17g,%g,%.3g\n", g, s, i, v[i], exact ? 0 : isx ? 1e-12 : REG_RTOL,
                  exact || isx ? 0 : REG_RTOL * sc);
        free(v);
      }
    }
  }
  vehl_h5_free_list(groups, ng);
  free(rs);
  free(ds);
  vehl_h5_close(f);
  if (fclose(o) || rows == 0 || rename(tmp, out)) {
    fprintf(stderr, "vehl_regress: nothing frozen from %s (or cannot rename)\n", h5);
    remove(tmp);
    return 2;
  }
  printf("vehl_regress: froze %zu values of %s into %s\n", rows, h5, out);
  return 0;
}

static int check(const char *h5, const char *ref)
{
  vehl_h5 *f = vehl_h5_open(h5);
  if (!f) { printf("FAIL %s: cannot open (run make data)\n", h5); return 1; }
  FILE *in = fopen(ref, "r");
  if (!in) { printf("FAIL %s: cannot read\n", ref); vehl_h5_close(f); return 1; }
  char line[1024], cur[160] = "", curg[64] = "";
  double worst = 0, worst_err = 0, worst_ref = 0;
  size_t nrow = 0, nitem = 0, fails = 0, nsum = 0;
  double *v = NULL;
  size_t nv = 0;
  int bad = 0;
  /* sweeps: a frozen point is found by its swept value x, not its position, so that reordering
     a sweep is not reported as a change (rows "x" come first in each sweep group) */
  enum { MAXPTS = 4096 };
  static long map[MAXPTS];
  char mapg[64] = "";
#define FLUSH()                                                                               \
  if (cur[0]) {                                                                               \
    printf("%s %s %s: worst |err|/tol = %.3g over %zu value(s) (err %.3g at ref %.6g)\n",      \
           bad ? "FAIL" : "ok  ", h5, cur, worst, nitem, worst_err, worst_ref);                \
    fails += bad;                                                                             \
    nsum++;                                                                                   \
  }
  while (fgets(line, sizeof line, in)) {
    if (line[0] == '#' || !strncmp(line, "group,", 6)) continue;
    char g[64], name[64];
    long idx;
    double val, rtol, atol;
    if (sscanf(line, "%63[^,],%63[^,],%ld,%lf,%lf,%lf", g, name, &idx, &val, &rtol, &atol) != 6)
      continue;
    nrow++;
    char key[160];
    snprintf(key, sizeof key, "%s/%s", g, name);
    if (strcmp(key, cur)) {
      FLUSH();
      snprintf(cur, sizeof cur, "%s", key);
      worst = worst_err = worst_ref = 0;
      nitem = 0;
      bad = 0;
      free(v);
      v = NULL;
      nv = 0;
      if (idx >= 0) v = read_dset(f, g, name, &nv);
      snprintf(curg, sizeof curg, "%s", g);
    }
    double x = NAN;
    int found = 1;
    long at = idx;
    if (!strcmp(name, "x") && idx >= 0 && idx < MAXPTS) {
      if (strcmp(mapg, g)) {
        snprintf(mapg, sizeof mapg, "%s", g);
        for (long i = 0; i < MAXPTS; i++) map[i] = -1;
      }
      for (size_t j = 0; v && j < nv; j++)
        if (fabs(v[j] - val) <= 1e-12 * fabs(val)) { map[idx] = (long)j; break; }
      at = map[idx];
    } else if (idx >= 0 && !strcmp(mapg, g)) at = idx < MAXPTS ? map[idx] : -1;
    if (idx < 0) found = get_attr(f, g, name, &x) == 0;
    else if (v && at >= 0 && (size_t)at < nv) x = v[at];
    else found = 0;
    nitem++;
    double err, tol = rtol * fabs(val) + atol, r;
    if (!found) { bad = 1; err = INFINITY; r = INFINITY; }
    else if (isnan(val) || isnan(x)) { err = isnan(val) && isnan(x) ? 0 : INFINITY; r = err; }
    else { err = fabs(x - val); r = tol > 0 ? err / tol : (err > 0 ? INFINITY : 0); }
    if (r > 1) bad = 1;
    if (r > worst || (nitem == 1)) { worst = r; worst_err = err; worst_ref = val; }
  }
  FLUSH();
  free(v);
  fclose(in);
  vehl_h5_close(f);
  if (nrow == 0) { printf("FAIL %s: no reference rows\n", ref); return 1; }
  printf("%s %s vs %s: %zu curve(s)/scalar(s), %zu value(s), %zu failed\n",
         fails ? "FAIL" : "ok  ", h5, ref, nsum, nrow, fails);
  return fails ? 1 : 0;
}

int main(int argc, char **argv)
{
  if (argc == 5 && !strcmp(argv[1], "bless")) return bless(argv[2], argv[3], argv[4]);
  if (argc == 4 && !strcmp(argv[1], "check")) return check(argv[2], argv[3]);
  fprintf(stderr, "usage: vehl_regress bless FILE.h5 OUT.csv WHAT | vehl_regress check FILE.h5 REF.csv\n");
  return 2;
}
