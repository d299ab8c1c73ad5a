/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_digitised: computed curves against digitised curves, within a per-curve tolerance

For every CSV file in `data/digitised/` (format: data/digitised/README.md) the computed curve named in
the file's header (HDF5 file, group, x and y datasets, transform) is interpolated onto the
digitised abscissae, and the worst deviation `max |y_dig - y_comp(x_dig)| / tol` is reported
against 1 (`tol = tolerance_abs + tolerance_rel |y_comp|`, in the plotted units). A digitised
point outside the computed range fails.

The paper's figures were not available: the files shipped are a worked example "digitised"
from OUR OWN plots (vehl_digitise.c), which shows the framework works; it cannot show agreement
with the paper. The data files `data/figN.h5` are products of `make data`; a curve whose HDF5 file
is absent is reported as skipped (not counted), so `make check` on a fresh clone stays
meaningful; `make check-regression` builds the data first and runs this group.

Negative tests (always run, on a synthetic curve written to a temporary HDF5 file): the checker
passes the curve itself with digitiser noise, and fails it once displaced beyond its tolerance
in y, or shifted in x, or when a point lies outside the computed range.
*/
#include "check.h"
#include <dirent.h>
#include "vehl_h5read.h"
#include "vehl_io.h"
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
#include <unistd.h>

typedef struct {
  char h5file[256], group[64], xname[64], yname[64], yover[64], interp[16], prov[256];
  double xscale, yscale, tol_abs, tol_rel, xshift;
  int xabs;
  size_t n;
  double *x, *y;
} digitised;

static int dig_read(const char *path, digitised *d)
{
  memset(d, 0, sizeof *d);
  d->xscale = d->yscale = 1;
  SNPRINTF(d->interp, sizeof d->interp, "linear");
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  char line[512];
  size_t cap = 0;
  while (fgets(line, sizeof line, f)) {
    line[strcspn(line, "\r\n")] = 0;
    if (line[0] == '#') {
      char key[64], val[400];
      if (sscanf(line, "# %63[a-z0-9_]: %399[^\n]", key, val) != 2) continue;
#define S(k, dst) if (!strcmp(key, k)) SNPRINTF(dst, sizeof dst, "%s", val)
      S("h5file", d->h5file); S("group", d->group); S("x", d->xname); S("y", d->yname);
      S("y_over", d->yover); S("interp", d->interp); S("provenance", d->prov);
#undef S
      if (!strcmp(key, "x_scale")) d->xscale = atof(val);
      if (!strcmp(key, "y_scale")) d->yscale = atof(val);
      if (!strcmp(key, "x_abs")) d->xabs = atoi(val);
      if (!strcmp(key, "tolerance_abs")) d->tol_abs = atof(val);
      if (!strcmp(key, "tolerance_rel")) d->tol_rel = atof(val);
      continue;
    }
    double x, y;
    if (sscanf(line, "%lf,%lf", &x, &y) != 2) continue; /* the "x,y" header line */
    if (d->n == cap) {
      cap = cap ? 2 * cap : 64;
      d->x = realloc(d->x, cap * sizeof *d->x);
      d->y = realloc(d->y, cap * sizeof *d->y);
    }
    d->x[d->n] = x;
    d->y[d->n++] = y;
  }
  fclose(f);
  if (!d->h5file[0] || !d->group[0] || !d->xname[0] || !d->yname[0] || !d->n ||
      !(d->tol_abs > 0 || d->tol_rel > 0))
    return -2;
  return 0;
}

static double *h5vec(vehl_h5 *f, const char *g, const char *name, size_t *n)
{
  double *v = vehl_h5_array(f, g, name, n);
  if (v && !*n) { free(v); v = NULL; }
  return v;
}

typedef struct { double x, y; } pt;
static int cmp_pt(const void *a, const void *b)
{
  double d = ((const pt *)a)->x - ((const pt *)b)->x;
  return (d > 0) - (d < 0);
}

/* worst |dev|/tol of d against its computed curve; -1: computed curve unavailable.
   `nout` receives the number of digitised points outside the computed range. */
static double dig_worst(const digitised *d, size_t *nout, double *worst_x)
{
  vehl_h5 *f = vehl_h5_open(d->h5file);
  if (!f) return -1;
  size_t nx = 0, ny = 0, no = 0;
  double *X = h5vec(f, d->group, d->xname, &nx), *Y = h5vec(f, d->group, d->yname, &ny);
  double *O = d->yover[0] ? h5vec(f, d->group, d->yover, &no) : NULL;
  vehl_h5_close(f);
  if (!X || !Y || nx != ny || (d->yover[0] && (!O || no != nx))) {
    free(X); free(Y); free(O);
    return -1;
  }
  pt *c = malloc(nx * sizeof *c);
  size_t m = 0;
  for (size_t i = 0; i < nx; i++) {
    double x = d->xscale * X[i], y = d->yscale * Y[i] / (O ? O[i] : 1);
    if (d->xabs) x = fabs(x);
    if (isfinite(x) && isfinite(y)) c[m++] = (pt){x, y};
  }
  qsort(c, m, sizeof *c, cmp_pt);
  int logx = !strcmp(d->interp, "logx");
  double worst = 0;
  *nout = 0;
  *worst_x = NAN;
  for (size_t k = 0; k < d->n; k++) {
    double x = d->x[k];
    if (m < 2 || x < c[0].x || x > c[m - 1].x) { (*nout)++; continue; }
    size_t j = 1;
    while (j < m - 1 && c[j].x < x) j++;
    double x0 = c[j - 1].x, x1 = c[j].x, t;
    if (logx && x0 > 0) t = log(x / x0) / log(x1 / x0);
    else t = x1 > x0 ? (x - x0) / (x1 - x0) : 0;
    double yc = c[j - 1].y + t * (c[j].y - c[j - 1].y);
    double r = fabs(d->y[k] - yc) / (d->tol_abs + d->tol_rel * fabs(yc));
    if (r > worst) { worst = r; *worst_x = x; }
  }
  free(c); free(X); free(Y); free(O);
  return *nout ? INFINITY : worst;
}

/* --- negative tests on a synthetic curve --- */
static void negative_tests(void)
{
  char dir[] = "/tmp/vehl_digitisedXXXXXX";
  if (!mkdtemp(dir)) { check_true("digitised: temporary directory", 0, "mkdtemp failed"); return; }
  char h5[128], csv[128];
  SNPRINTF(h5, sizeof h5, "%s/curve.h5", dir);
  SNPRINTF(csv, sizeof csv, "%s/curve.csv", dir);
  enum { NC = 512, ND = 23 };
  double th[NC], p[NC];
  for (int i = 0; i < NC; i++) { /* a pressure-like bump on (200, 340) deg, in rad */
    th[i] = (i + 0.5) * 2 * M_PI / NC;
    double s = (th[i] * 180 / M_PI - 270) / 70;
    p[i] = fabs(s) < 1 ? 2.385e3 * (1 - s * s) * (1 + 0.3 * s) : 0;
  }
  vehl_file *f = vehl_io_create(h5, "test_digitised");
  if (f) {
    vehl_io_write_array(f, "/synthetic", "theta", th, NC, "rad");
    vehl_io_write_array(f, "/synthetic", "p", p, NC, "Pa");
    vehl_io_close(f, 1);
  }
  /* "digitised": y in kPa, x in degrees, noise 0.3 % of the y range, tolerance 1.5 % of it */
  digitised d;
  memset(&d, 0, sizeof d);
  SNPRINTF(d.h5file, sizeof d.h5file, "%s", h5);
  SNPRINTF(d.group, sizeof d.group, "/synthetic");
  SNPRINTF(d.xname, sizeof d.xname, "theta");
  SNPRINTF(d.yname, sizeof d.yname, "p");
  SNPRINTF(d.interp, sizeof d.interp, "linear");
  d.xscale = 180 / M_PI;
  d.yscale = 1e-3;
  d.tol_abs = 0.015 * 2.7;
  double xs[ND], ys[ND];
  unsigned long long s = 2385;
  FILE *o = fopen(csv, "w");
  fprintf(o, "# synthetic test curve\n# h5file: %s\n# group: /synthetic\n# x: theta\n"
             "# x_scale: %.17g\n# y: p\n# y_scale: 1e-3\n# tolerance_abs: %.17g\nx,y\n",
          h5, d.xscale, d.tol_abs);
  for (int k = 0; k < ND; k++) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    double u = (double)(s >> 11) / 9007199254740992.0 - 0.5;
    xs[k] = 205 + 130.0 * k / (ND - 1);
    double sx = (xs[k] - 270) / 70;
    ys[k] = 2.385 * (1 - sx * sx) * (1 + 0.3 * sx) + 2 * u * 0.003 * 2.7;
    fprintf(o, "%.6f,%.6f\n", xs[k], ys[k]);
  }
  fclose(o);
  digitised r;
  int rs = dig_read(csv, &r);
  check_true("digitised: the CSV format is read back (header keys, 23 points)", rs == 0 && r.n == ND &&
             !strcmp(r.yname, "p") && fabs(r.xscale - d.xscale) < 1e-12,
             "status %d, %zu points", rs, r.n);
  size_t nout;
  double wx, w0 = rs == 0 ? dig_worst(&r, &nout, &wx) : -1;
  check_true("digitised: the curve with digitiser noise passes", w0 >= 0 && w0 <= 1,
             "worst |dev|/tol = %.3g", w0);
  /* displaced in y by 2 tolerances at every point: must fail */
  for (size_t k = 0; k < r.n; k++) r.y[k] = ys[k] + 2 * r.tol_abs;
  double w1 = dig_worst(&r, &nout, &wx);
  check_true("digitised (negative): the curve displaced by 2 tol in y fails", w1 > 1,
             "worst |dev|/tol = %.3g > 1", w1);
  /* shifted 5 degrees in x: must fail (the bump's slope is ~0.07 kPa/deg) */
  for (size_t k = 0; k < r.n; k++) { r.y[k] = ys[k]; r.x[k] = xs[k] + 5; }
  double w2 = dig_worst(&r, &nout, &wx);
  check_true("digitised (negative): the curve shifted by 5 deg in x fails", w2 > 1,
             "worst |dev|/tol = %.3g > 1 (at x = %.1f)", w2, wx);
  /* a point outside the computed range: must fail */
  for (size_t k = 0; k < r.n; k++) r.x[k] = xs[k];
  r.x[r.n - 1] = 400;
  double w3 = dig_worst(&r, &nout, &wx);
  check_true("digitised (negative): a point outside the computed range fails", w3 > 1 && nout == 1,
             "%zu point(s) outside", nout);
  free(r.x);
  free(r.y);
  remove(csv);
  remove(h5);
  rmdir(dir);
}

void test_digitised(void)
{
  negative_tests();
  const char *dirname = "data/digitised";
  DIR *dir = opendir(dirname);
  if (!dir) { check_true("digitised: data/digitised exists", 0, "cannot open %s", dirname); return; }
  struct dirent *e;
  char names[64][256];
  int n = 0;
  while ((e = readdir(dir)) && n < 64) {
    size_t l = strlen(e->d_name);
    if (l > 4 && !strcmp(e->d_name + l - 4, ".csv")) SNPRINTF(names[n++], 256, "%s", e->d_name);
  }
  closedir(dir);
  qsort(names, n, sizeof names[0], (int (*)(const void *, const void *))strcmp);
  check_true("digitised: curves present", n > 0, "%d file(s) in %s", n, dirname);
  for (int i = 0; i < n; i++) {
    char path[512], name[600];
    SNPRINTF(path, sizeof path, "%s/%s", dirname, names[i]);
    digitised d;
    int rs = dig_read(path, &d);
    SNPRINTF(name, sizeof name, "digitised %s (%s%s %s vs %s): worst |dev|/tol", names[i], d.h5file, d.group,
             d.yname, d.xname);
    if (rs) { check_true(name, 0, "malformed file (status %d): needs h5file, group, x, y, tolerance, points", rs); continue; }
    if (access(d.h5file, R_OK)) {
      printf("skip %s: %s absent (make data; make check-regression runs this)\n", name, d.h5file);
      free(d.x); free(d.y);
      continue;
    }
    size_t nout;
    double wx, w = dig_worst(&d, &nout, &wx);
    char prov[400];
    SNPRINTF(prov, sizeof prov, "%zu points, tol %.3g abs + %.3g rel, worst at x = %.4g; %s",
             d.n, d.tol_abs, d.tol_rel, wx, d.prov[0] ? d.prov : "see file header");
    if (w < 0) check_true(name, 0, "computed curve not found in %s", d.h5file);
    else check_close(name, w, 0, 0, 1.0, prov);
    if (w >= 0 && i == 0) { /* negative test on a real file: displaced by 1.5 tolerances */
      for (size_t k = 0; k < d.n; k++) d.y[k] += 1.5 * (d.tol_abs + d.tol_rel * fabs(d.y[k]));
      double wd = dig_worst(&d, &nout, &wx);
      check_true("digitised (negative): that curve displaced by 1.5 tol in y fails", wd > 1,
                 "worst |dev|/tol = %.3g > 1", wd);
    }
    free(d.x);
    free(d.y);
  }
}
