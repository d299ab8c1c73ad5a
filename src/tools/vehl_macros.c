/*
# vehl_macros: every number the paper quotes, from the data (paper/gen/macros.tex)

    vehl_macros DATADIR OUT.tex

Reads `DATADIR/fig2.h5 .. fig6.h5` (written by the figure drivers) and writes one
`\vehldef{key}{value}` line per quantity; the paper prints them with `\val{key}` (an unknown key
stops LaTeX, so no number can silently go missing). Keys are `fig/group/quantity`, e.g.
`fig3/HS/eps`. Derived quantities (degrees, h/c, p/E_0, chi_vB/chi_B in %) are computed here,
never in the text. It also measures, with the library, how far a solution moves when the Newton
tolerance is loosened from 1e-10 to 1e-6 (the Fig. 3 HS case, N = 1024, about 1 s): the basis of
the regression tolerances (vehl_regress.c).
*/
#include "vehl.h"
#include <hdf5.h>
#include <hdf5_hl.h>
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

static FILE *out;
static int missing;

/* a number in LaTeX: fixed for moderate magnitudes, a x 10^b otherwise; `sig` significant digits */
static void fmt(char *buf, size_t n, double v, int sig)
{
  if (!isfinite(v)) { SNPRINTF(buf, n, "\\text{n/a}"); return; }
  double a = fabs(v);
  if (a == 0) { SNPRINTF(buf, n, "0"); return; }
  int e = (int)floor(log10(a));
  if (e >= -2 && e < 5) {
    int dec = sig - 1 - e;
    if (dec < 0) dec = 0;
    SNPRINTF(buf, n, "%.*f", dec, v);
  } else {
    double m = v / pow(10, e);
    if (fabs(m) >= 9.9999999 && sig < 6) { /* rounding to 10.0 */
      char t[32];
      SNPRINTF(t, sizeof t, "%.*f", sig - 1, m);
      if (fabs(atof(t)) >= 10) { m /= 10; e++; }
    }
    SNPRINTF(buf, n, "%.*f\\times10^{%d}", sig - 1, m, e);
  }
}

static void def(const char *key, double v, int sig)
{
  char b[96];
  fmt(b, sizeof b, v, sig);
  fprintf(out, "\\vehldef{%s}{\\ensuremath{%s}}\n", key, b);
}

static void defi(const char *key, double v)
{
  if (isfinite(v)) fprintf(out, "\\vehldef{%s}{%.0f}\n", key, v);
  else fprintf(out, "\\vehldef{%s}{n/a}\n", key);
}

static void defs(const char *key, const char *s) { fprintf(out, "\\vehldef{%s}{%s}\n", key, s); }

static double attr(hid_t f, const char *g, const char *name)
{
  double v = NAN;
  if (H5Aexists_by_name(f, g, name, H5P_DEFAULT) <= 0 || H5LTget_attribute_double(f, g, name, &v) < 0) {
    fprintf(stderr, "vehl_macros: no attribute %s on %s\n", name, g);
    missing++;
  }
  return v;
}

static double *dset(hid_t f, const char *g, const char *d, size_t *n)
{
  char p[256];
  SNPRINTF(p, sizeof p, "%s/%s", g, d);
  hsize_t dims[1] = {0};
  H5T_class_t c;
  size_t sz;
  if (H5LTget_dataset_info(f, p, dims, &c, &sz) < 0) { missing++; *n = 0; return NULL; }
  double *v = malloc((dims[0] + 1) * sizeof *v);
  H5LTread_dataset_double(f, p, v);
  *n = dims[0];
  return v;
}

static double attr_opt(hid_t f, const char *g, const char *name)
{
  double v = NAN;
  if (H5Aexists_by_name(f, g, name, H5P_DEFAULT) > 0) H5LTget_attribute_double(f, g, name, &v);
  return v;
}

/* the scalars of one solution group */
static void solution(hid_t f, const char *fig, const char *g)
{
  char k[128];
  double c = attr(f, g, "c"), E0 = attr_opt(f, g, "bearing_E0");
  if (!(E0 > 0 && isfinite(E0))) E0 = attr(f, g, "journal_E0"); /* p is scaled by the soft body's E_0 */
#define K(q) (snprintf(k, sizeof k, "%s%s/%s", fig, g, q), k)
  def(K("eps"), attr(f, g, "eps"), 3);
  def(K("attitude"), attr(f, g, "attitude") * 180 / M_PI, 3);
  def(K("hmin"), attr(f, g, "h_min") / c, 3);
  def(K("thetahmin"), attr(f, g, "theta_h_min") * 180 / M_PI, 4);
  def(K("pmax"), attr(f, g, "p_max") / E0, 3);
  def(K("thetapmax"), attr(f, g, "theta_p_max") * 180 / M_PI, 4);
  double cB = attr(f, g, "chi_B"), cJ = attr(f, g, "chi_J"), vB = attr(f, g, "chi_vB"),
         vB1 = attr(f, g, "chi_vB_no_n1"), vJ = attr(f, g, "chi_vJ");
  def(K("chiB"), cB, 3);
  def(K("chiJ"), cJ, 3);
  def(K("chivB"), vB, 3);
  def(K("chivBnoone"), vB1, 3);
  def(K("chivJ"), vJ, 3);
  def(K("ratio"), 100 * vB / cB, 3);
  def(K("rationoone"), 100 * vB1 / cB, 3);
  def(K("hersey"), attr(f, g, "hersey"), 2);
  defi(K("iterations"), attr(f, g, "iterations"));
  defi(K("N"), attr(f, g, "N"));
  double Pin = attr(f, g, "P_in"), D = attr(f, g, "D_film"), PB = attr(f, g, "P_vd_B"),
         PJ = attr(f, g, "P_vd_J");
  def(K("powerdefect"), fabs(Pin - D - PB - PJ) / Pin, 2);
  def(K("hystshare"), 100 * (PB + PJ) / Pin, 3);
#undef K
}

static hid_t openfig(const char *dir, const char *fig)
{
  char p[512];
  SNPRINTF(p, sizeof p, "%s/%s.h5", dir, fig);
  hid_t f = H5Fopen(p, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) { fprintf(stderr, "vehl_macros: cannot open %s (make data)\n", p); missing++; }
  else {
    char rev[128] = "?", k[64];
    H5LTget_attribute_string(f, "/", "revision", rev);
    SNPRINTF(k, sizeof k, "%s/revision", fig);
    defs(k, rev);
  }
  return f;
}

int main(int argc, char **argv)
{
  if (argc != 3) { fprintf(stderr, "usage: vehl_macros DATADIR OUT.tex\n"); return 2; }
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  char tmp[1024];
  SNPRINTF(tmp, sizeof tmp, "%s.tmp", argv[2]);
  out = fopen(tmp, "w");
  if (!out) { fprintf(stderr, "vehl_macros: cannot write %s\n", tmp); return 2; }
  fprintf(out, "%% generated by vehl_macros from %s/*.h5 -- do not edit (make paper)\n", argv[1]);
  defs("revision", vehl_revision());

  hid_t f = openfig(argv[1], "fig2");
  if (f >= 0) { solution(f, "fig2", "/ring"); solution(f, "fig2", "/halfplane"); H5Fclose(f); }
  f = openfig(argv[1], "fig3");
  if (f >= 0) {
    solution(f, "fig3", "/HS"); solution(f, "fig3", "/SH"); solution(f, "fig3", "/SS");
    H5Fclose(f);
  }
  /* the paper's data, as the drivers used them (Fig. 3 HS group) */
  f = openfig(argv[1], "fig3");
  if (f >= 0) {
    double RB = attr(f, "/HS", "R_B"), E0 = attr(f, "/HS", "bearing_E0"), W = attr(f, "/HS", "W"),
           tau = attr(f, "/HS", "bearing_tau0");
    def("par/RB", RB, 2);
    def("par/c", attr(f, "/HS", "c"), 2);
    def("par/eta", attr(f, "/HS", "eta"), 2);
    def("par/Einf", attr(f, "/HS", "bearing_E_inf") / 1e6, 3);
    def("par/E0", E0 / 1e6, 2);
    def("par/ratioE", attr(f, "/HS", "bearing_E_inf") / E0, 3);
    def("par/tau", tau, 2);
    def("par/nu", attr(f, "/HS", "bearing_nu"), 2);
    def("par/F", W / (E0 * RB), 2);
    def("par/wB", attr(f, "/HS", "omega_B") * tau, 2);
    def("par/wJ", attr(f, "/HS", "omega_J") * tau, 2);
    /* zero entrainment: w_J = -w_B R_B / R_J */
    def("par/wJzero", -attr(f, "/HS", "omega_B") * tau * RB / (RB - attr(f, "/HS", "c")), 3);
    H5Fclose(f);
  }
  /* the history truncation of paper Eq. 6/12: factor 1 - exp(-2 pi/|w tau|) (MODEL.md s. 4) */
  {
    const double w[] = {0.2, 0.4, 1.0, 5.0};
    const char *k[] = {"trunc/a", "trunc/b", "trunc/c", "trunc/d"};
    char key[64];
    for (int i = 0; i < 4; i++) {
      def(k[i], w[i], 2);
      SNPRINTF(key, sizeof key, "%s/err", k[i]);
      def(key, 100 * (1 / (1 - exp(-2 * M_PI / w[i])) - 1), 2); /* exact / truncated - 1 [%] */
    }
    def("trunc/wone", 2 * M_PI / log(1e3), 3);  /* error 1e-3 above this |w tau| */
    def("trunc/wtwo", 2 * M_PI / log(1e2), 3);  /* error 1e-2 above this */
  }
  f = openfig(argv[1], "fig4");
  if (f >= 0) { solution(f, "fig4", "/SS"); H5Fclose(f); }
  f = openfig(argv[1], "fig5");
  if (f >= 0) {
    int nc = (int)attr(f, "/", "ncurves");
    defi("fig5/ncurves", nc);
    char g[32], k[64];
    for (int i = 0; i < nc; i++) {
      SNPRINTF(g, sizeof g, "/curve%d", i);
      solution(f, "fig5", g);
      SNPRINTF(k, sizeof k, "fig5/curve%d/abswJ", i);
      def(k, attr(f, g, "abs_wJ"), 3);
    }
    SNPRINTF(g, sizeof g, "/curve%d", nc - 1);
    def("fig5/abswJmin", attr(f, "/curve0", "abs_wJ"), 3);
    def("fig5/abswJmax", attr(f, g, "abs_wJ"), 3);
    H5Fclose(f);
  }
  f = openfig(argv[1], "fig6");
  if (f >= 0) {
    /* chi_B of every load at every speed (ascending |w_J|), for its trend in the load */
    enum { MAXP = 256 };
    static double cBall[3][MAXP], xall[MAXP];
    size_t nall = 0;
    int okall[3][MAXP] = {{0}};
    for (int k = 0; k < 3; k++) {
      char g[8], key[96];
      SNPRINTF(g, sizeof g, "/F%d", k);
      size_t n;
      double *x = dset(f, g, "x", &n), *st = dset(f, g, "status", &n),
             *cB = dset(f, g, "chi_B", &n), *vB = dset(f, g, "chi_vB", &n),
             *vB1 = dset(f, g, "chi_vB_no_n1", &n), *eps = dset(f, g, "eps", &n),
             *cJ = dset(f, g, "chi_J", &n);
      if (!x || !st || !cB || !vB || !vB1 || !eps || !cJ) continue;
#define KK(q) (snprintf(key, sizeof key, "fig6%s/%s", g, q), key)
      def(KK("F"), attr(f, g, "F"), 2);
      /* ascending |w_J| whatever order the driver swept in ("first" = lowest converged speed) */
      if (n > 1 && fabs(x[0]) > fabs(x[n - 1])) {
        double *arr[] = {x, st, cB, vB, vB1, eps, cJ};
        for (int a = 0; a < 7; a++)
          for (size_t i = 0, j = n - 1; i < j; i++, j--) {
            double t = arr[a][i];
            arr[a][i] = arr[a][j];
            arr[a][j] = t;
          }
      }
      int nfail = 0, first = -1, imin = -1;
      for (size_t i = 0; i < n; i++) {
        if (st[i] != 0) { nfail++; continue; }
        if (first < 0) first = (int)i;
        if (imin < 0 || cB[i] < cB[imin]) imin = (int)i;
      }
      defi(KK("npoints"), (double)n);
      defi(KK("nfailed"), nfail);
      def(KK("abswJmin"), fabs(x[0]), 3);
      def(KK("abswJmax"), fabs(x[n - 1]), 3);
      if (first >= 0) {
        def(KK("firstabswJ"), fabs(x[first]), 3);
        def(KK("firstratio"), 100 * vB[first] / cB[first], 3);
        def(KK("firstrationoone"), 100 * vB1[first] / cB[first], 3);
        def(KK("firsteps"), eps[first], 3);
        def(KK("lastratio"), 100 * vB[n - 1] / cB[n - 1], 3);
        def(KK("lasteps"), eps[n - 1], 3);
        int imax = first;
        for (size_t i = 0; i < n; i++)
          if (st[i] == 0 && vB[i] / cB[i] > vB[imax] / cB[imax]) imax = (int)i;
        def(KK("maxratio"), 100 * vB[imax] / cB[imax], 3);
        def(KK("maxratioabswJ"), fabs(x[imax]), 3);
        def(KK("maxrationoone"), 100 * vB1[imax] / cB[imax], 3);
        def(KK("chiBminabswJ"), fabs(x[imin]), 3);
        def(KK("chiBmin"), cB[imin], 3);
        /* chi_B monotone in |w_J| over the converged points? count the downward steps */
        int down = 0;
        double prev = NAN;
        for (size_t i = 0; i < n; i++)
          if (st[i] == 0) { if (cB[i] < prev) down++; prev = cB[i]; }
        defi(KK("chiBdownsteps"), down);
        fprintf(out, "\\vehldef{fig6%s/chiBmonotone}{%s}\n", g, down ? "no" : "yes");
        /* chi_J at the lowest converged speed and its minimum (it first falls, then rises) */
        int jmin = first;
        for (size_t i = 0; i < n; i++)
          if (st[i] == 0 && cJ[i] < cJ[jmin]) jmin = (int)i;
        def(KK("firstchiJ"), cJ[first], 3);
        def(KK("chiJmin"), cJ[jmin], 3);
        def(KK("chiJminabswJ"), fabs(x[jmin]), 3);
      }
      if (n <= MAXP) {
        nall = n;
        for (size_t i = 0; i < n; i++) { xall[i] = fabs(x[i]); cBall[k][i] = cB[i]; okall[k][i] = st[i] == 0; }
      }
#undef KK
      free(x); free(st); free(cB); free(vB); free(vB1); free(eps); free(cJ);
    }
    /* chi_B against the load at fixed speed: the fastest speed at which it is not monotone
       (F0 < F1 < F2, all three converged), and the slowest speed above it */
    double nonmono = NAN, mono = NAN;
    for (size_t i = 0; i < nall; i++) {
      if (!okall[0][i] || !okall[1][i] || !okall[2][i]) continue;
      double a = cBall[0][i], b = cBall[1][i], c = cBall[2][i];
      if (!((a >= b && b >= c) || (a <= b && b <= c))) nonmono = xall[i];
    }
    for (size_t i = 0; i < nall; i++)
      if (xall[i] > nonmono && okall[0][i] && okall[1][i] && okall[2][i]) { mono = xall[i]; break; }
    defi("fig6/N", attr(f, "/", "N"));
    def("fig6/chiBload/nonmonoabswJ", nonmono, 3);
    def("fig6/chiBload/monoabswJ", mono, 3);
    H5Fclose(f);
  }

  /* solver-tolerance sensitivity: the basis of the regression tolerances */
  {
    size_t N = 1024;
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *a = vehl_result_alloc(N), *b = vehl_result_alloc(N);
    vehl_solver_opts o = vehl_solver_opts_default();
    vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
    int s1 = vehl_solve(w, &p, &o, a);
    double tol0 = o.tol;
    o.tol = 1e-6;
    int s2 = vehl_solve(w, &p, &o, b);
    if (s1 || s2) { fprintf(stderr, "vehl_macros: tolerance study did not converge\n"); missing++; }
    double ds = 0, dp = 0, pm = a->p_max;
    const double va[] = {a->eps, a->attitude, a->h_min, a->p_max, a->chi_B, a->chi_J, a->chi_vB};
    const double vb[] = {b->eps, b->attitude, b->h_min, b->p_max, b->chi_B, b->chi_J, b->chi_vB};
    for (int i = 0; i < 7; i++) ds = fmax(ds, fabs(va[i] - vb[i]) / fabs(va[i]));
    for (size_t i = 0; i < N; i++) dp = fmax(dp, fabs(a->p[i] - b->p[i]) / pm);
    def("tolstudy/tol", tol0, 2);
    def("tolstudy/loosetol", o.tol, 2);
    def("tolstudy/scalar", ds, 2);
    def("tolstudy/pressure", dp, 2);
    def("tolstudy/residual", a->stats.residual, 2);
    /* the same fixed point by another path: warm start from the neighbouring speed w_J = -0.6
       (as a sweep does) instead of the cold driver */
    o.tol = tol0;
    vehl_params q = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.6, N);
    int s3 = vehl_solve(w, &q, &o, b);
    int s4 = s3 ? s3 : vehl_solve_warm(w, &p, &o, b);
    if (s3 || s4) { fprintf(stderr, "vehl_macros: path study did not converge\n"); missing++; }
    const double vc[] = {b->eps, b->attitude, b->h_min, b->p_max, b->chi_B, b->chi_J, b->chi_vB};
    double ps = 0, pp = 0;
    for (int i = 0; i < 7; i++) ps = fmax(ps, fabs(va[i] - vc[i]) / fabs(va[i]));
    for (size_t i = 0; i < N; i++) pp = fmax(pp, fabs(a->p[i] - b->p[i]) / pm);
    def("pathstudy/scalar", ps, 2);
    def("pathstudy/pressure", pp, 2);
    /* the regression rtol, as frozen (first scalar row of data/regression/fig3.csv) */
    FILE *rf = fopen("data/regression/fig3.csv", "r");
    char line[512];
    double rt = NAN;
    while (rf && fgets(line, sizeof line, rf)) {
      char g[64], nm[64];
      long ix;
      double v, r, at;
      if (line[0] != '#' && sscanf(line, "%63[^,],%63[^,],%ld,%lf,%lf,%lf", g, nm, &ix, &v, &r, &at) == 6) { rt = r; break; }
    }
    if (rf) fclose(rf);
    if (!(rt > 0)) { fprintf(stderr, "vehl_macros: no rtol in data/regression/fig3.csv\n"); missing++; }
    def("regtol", rt, 1);
    vehl_result_free(a); vehl_result_free(b); vehl_workspace_free(w);
  }

  if (fclose(out) || missing) {
    fprintf(stderr, "vehl_macros: %d quantities missing; %s not written\n", missing, argv[2]);
    remove(tmp);
    return 1;
  }
  return rename(tmp, argv[2]) ? 1 : 0;
}
