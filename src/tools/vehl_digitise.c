/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_digitise: the worked example of data/digitised/ -- curves "digitised" from OUR OWN plots

    vehl_digitise            (make digitised-example; run from the top of the repository)

The paper's figures were not available, so no curve could be digitised from them. To show the
digitised-curve check working end to end, this program imitates a plot digitiser on our own
figures: it samples a curve coarsely at hand-picked-looking abscissae, reads the ordinate off the
plotted line, and adds the small errors a digitiser makes (uniform noise of 0.3 % of the axis
range in x and in y, deterministic seed). The tolerance written in each file is 2 % of the
plotted y range, a usual accuracy for curves read off a journal figure. The output states all
this in its provenance header; these files compare our data with itself plus noise, nothing more.
*/
#include "vehl_error.h"
#include "vehl_h5read.h"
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

static unsigned long long seed = 20240214ULL;
static double unoise(void) /* uniform in (-0.5, 0.5) */
{
  seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(seed >> 11) / 9007199254740992.0 - 0.5;
}

typedef struct {
  const char *out, *h5, *group, *x, *y, *y_over, *interp, *what, *xlabel, *ylabel;
  double xscale, yscale;
  int xabs;
  double x0, x1; /* sampled range in plotted units */
  double yrange; /* plotted y-axis range (for noise and tolerance) */
  int n;
} curve;

static double *rd(vehl_h5 *f, const char *g, const char *d, size_t *n)
{
  return vehl_h5_array(f, g, d, n);
}

static int digitise(const curve *c)
{
  vehl_h5 *f = vehl_h5_open(c->h5);
  if (!f) { fprintf(stderr, "vehl_digitise: %s\n", vehl_last_error()); return 1; }
  char rev[128] = "?", *rs = vehl_h5_string(f, "/", "revision");
  if (rs) SNPRINTF(rev, sizeof rev, "%s", rs);
  free(rs);
  size_t n, m = 0;
  double *X = rd(f, c->group, c->x, &n), *Y = rd(f, c->group, c->y, &n);
  double *O = c->y_over ? rd(f, c->group, c->y_over, &m) : NULL;
  vehl_h5_close(f);
  if (!X || !Y || (c->y_over && !O)) { fprintf(stderr, "vehl_digitise: %s: datasets missing\n", c->out); return 1; }
  /* plotted curve, sorted by x, finite points only */
  double *px = malloc(n * sizeof *px), *py = malloc(n * sizeof *py);
  size_t k = 0;
  for (size_t i = 0; i < n; i++) {
    double x = c->xscale * X[i], y = c->yscale * Y[i] / (O ? O[i] : 1);
    if (c->xabs) x = fabs(x);
    if (!isfinite(x) || !isfinite(y)) continue;
    size_t j = k++;
    while (j > 0 && px[j - 1] > x) { px[j] = px[j - 1]; py[j] = py[j - 1]; j--; }
    px[j] = x;
    py[j] = y;
  }
  char tmp[300];
  SNPRINTF(tmp, sizeof tmp, "%s.tmp", c->out);
  FILE *o = fopen(tmp, "w");
  if (!o) return 1;
  int logx = c->interp && !strcmp(c->interp, "logx");
  fprintf(o, "# vehl digitised curve, format 1 (data/digitised/README.md)\n");
  fprintf(o, "# provenance: NOT from the paper (its figures were not available). Worked example: "
             "\"digitised\" by src/tools/vehl_digitise.c from OUR OWN %s (%s), revision %s; "
             "coarse samples plus uniform noise of 0.3 %% of the axis range in x and y\n", c->what, c->h5, rev);
  fprintf(o, "# axes: x = %s, y = %s\n", c->xlabel, c->ylabel);
  fprintf(o, "# h5file: %s\n# group: %s\n# x: %s\n# x_scale: %.17g\n# x_abs: %d\n# y: %s\n# y_scale: %.17g\n",
          c->h5, c->group, c->x, c->xscale, c->xabs, c->y, c->yscale);
  if (c->y_over) fprintf(o, "# y_over: %s\n", c->y_over);
  fprintf(o, "# interp: %s\n", logx ? "logx" : "linear");
  fprintf(o, "# tolerance_abs: %.6g\n# tolerance_rel: 0\n", 0.02 * c->yrange);
  fprintf(o, "# tolerance: 2 %% of the plotted y range (%.4g), usual for a curve read off a journal figure\n", c->yrange);
  fprintf(o, "x,y\n");
  for (int i = 0; i < c->n; i++) {
    double t = (double)i / (c->n - 1), x;
    if (logx) x = c->x0 * pow(c->x1 / c->x0, t);
    else x = c->x0 + t * (c->x1 - c->x0);
    /* the digitiser clicks near x and reads y there: both carry its error */
    double xr = logx ? x * exp(0.003 * log(c->x1 / c->x0) * 2 * unoise())
                     : x + 0.003 * (c->x1 - c->x0) * 2 * unoise();
    if (xr < px[0]) xr = px[0];
    if (xr > px[k - 1]) xr = px[k - 1];
    size_t j = 1;
    while (j < k - 1 && px[j] < xr) j++;
    double s = logx ? log(xr / px[j - 1]) / log(px[j] / px[j - 1]) : (xr - px[j - 1]) / (px[j] - px[j - 1]);
    double y = py[j - 1] + s * (py[j] - py[j - 1]) + 0.003 * c->yrange * 2 * unoise();
    fprintf(o, "%.6g,%.6g\n", xr, y);
  }
  fclose(o);
  free(px); free(py); free(X); free(Y); free(O);
  if (rename(tmp, c->out)) return 1;
  printf("vehl_digitise: %s (%d points)\n", c->out, c->n);
  return 0;
}

int main(void)
{
  const curve cs[] = {
    {"data/digitised/fig3_HS_pressure.csv", "data/fig3.h5", "/HS", "theta", "p", NULL, "linear",
     "Fig. 3 HS pressure plot (figures/fig3.pdf, right panel)", "theta [deg]", "p/E0 [-]",
     180 / M_PI, 1e-6, 0, 215, 325, 0.004, 24},
    {"data/digitised/fig3_HS_film.csv", "data/fig3.h5", "/HS", "theta", "h", NULL, "linear",
     "Fig. 3 HS film plot (figures/fig3.pdf, right panel)", "theta [deg]", "h/c [-]",
     180 / M_PI, 1 / 5e-4, 0, 185, 355, 1.2, 24},
    {"data/digitised/fig6_F1_hysteresis_share.csv", "data/fig6.h5", "/F1", "x", "chi_vB", "chi_B",
     "logx", "Fig. 6 lower panel, F = 2.2e-3, chi_vB/chi_B [%] (figures/fig6.pdf)",
     "|w_J| [-] (log axis)", "100 chi_vB/chi_B [%]", 1, 100, 1, 0.26, 9.5, 60, 14},
  };
  int bad = 0;
  for (size_t i = 0; i < sizeof cs / sizeof *cs; i++) bad |= digitise(&cs[i]);
  return bad;
}
