/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_operator.c: compliance operators against closed forms, quadrature and limits

MODEL.md sections 3-4: Lame (n = 0), half-plane limit, the FFT operator against dense matrices
assembled by quadrature of paper Eqs. 8, 10, 12, 13, shift-equivariance, symmetry, the
viscoelastic limits, the exact hereditary integral and the truncation factor.
*/
#include "check.h"
#include "vehl.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static double maxabs(const double *a, size_t n)
{
  double m = 0;
  for (size_t i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
  return m;
}

static double maxdiff(const double *a, const double *b, size_t n)
{
  double m = 0;
  for (size_t i = 0; i < n; i++) m = fmax(m, fabs(a[i] - b[i]));
  return m;
}

static void fill_random(double *p, size_t n, unsigned seed)
{
  srand(seed);
  for (size_t i = 0; i < n; i++) p[i] = 1000.0 * rand() / RAND_MAX + 13.7;
}

static void test_lame(void)
{
  const size_t N = 96;
  const double E = 2.385e6, nu = 0.3, R = 0.0873, p0 = 1234.5;
  vehl_material m = vehl_material_elastic(E, nu);
  vehl_operator *op = vehl_operator_alloc(N);
  double p[96], u[96];
  for (size_t i = 0; i < N; i++) p[i] = p0;
  vehl_operator_build(op, VEHL_KERNEL_BEARING, &m, R, 0.0, 1.0);
  vehl_operator_apply(op, p, u);
  check_close("Lame hole under internal pressure, u = (1+nu) p R/E", u[17], (1 + nu) * p0 * R / E,
              1e-13, 0, "closed form");
  check_true("Lame hole: uniform displacement", maxdiff(u, u + 1, N - 1) < 1e-15 * fabs(u[0]),
             "spread %.2e", maxdiff(u, u + 1, N - 1));
  vehl_operator_build(op, VEHL_KERNEL_JOURNAL, &m, R, 0.0, 1.0);
  vehl_operator_apply(op, p, u);
  check_close("Lame disk under external pressure, u = -(1+nu)(1-2nu) p R/E", u[40],
              -(1 + nu) * (1 - 2 * nu) * p0 * R / E, 1e-13, 0, "closed form");
  vehl_operator_free(op);
}

static void test_halfplane_limit(void)
{
  const double nu = 0.3, kap = 3 - 4 * nu;
  char name[128];
  for (long n = 100; n <= 1000000; n *= 100) {
    double hp = vehl_kernel_g(VEHL_KERNEL_HALFPLANE, n, nu, 0.1, 1.0);
    double rb = vehl_kernel_g(VEHL_KERNEL_BEARING, n, nu, 0.1, 1.0) / hp - 1;
    double rj = -vehl_kernel_g(VEHL_KERNEL_JOURNAL, n, nu, 0.1, 1.0) / hp - 1;
    snprintf(name, sizeof name, "bearing g_n / half-plane - 1 at n = %ld, times n", n);
    check_close(name, rb * n, (kap - 1) / (kap + 1), 0, 1.5 / n, "asymptotic expansion, next term 1/n");
    snprintf(name, sizeof name, "journal -g_n / half-plane - 1 at n = %ld, times n", n);
    check_close(name, rj * n, -(kap - 1) / (kap + 1), 0, 1.5 / n, "asymptotic expansion, next term 1/n");
  }
}

static void dense_vs_fft(vehl_kernel vk, double nu, double R, const char *label)
{
  const size_t N = 64;
  const double h = 2 * M_PI / N;
  vehl_material m = vehl_material_elastic(1.0, nu);
  vehl_operator *op = vehl_operator_alloc(N);
  vehl_operator_build(op, vk, &m, R, 0.0, 1.0);
  const double *col = vehl_operator_column(op);
  double lq[64], lx[64], p[64], u1[64], u2[64];
  for (size_t j = 0; j < N; j++) {
    lq[j] = vehl_dense_element_quad(vk, j * h, h, nu, R, 1.0, 0);
    lx[j] = vehl_dense_element(vk, j * h, h, nu, R, 1.0);
  }
  char name[160];
  snprintf(name, sizeof name, "%s: FFT column vs quadrature of Eqs. 12-13 (rel. max)", label);
  check_close(name, maxdiff(col, lq, N) / maxabs(lq, N), 0, 0, 1e-10, "GSL QAGS, 1e-13");
  snprintf(name, sizeof name, "%s: closed-form element integral vs quadrature", label);
  check_close(name, maxdiff(lx, lq, N) / maxabs(lq, N), 0, 0, 1e-12, "closed form");
  fill_random(p, N, 7);
  vehl_operator_apply(op, p, u1);
  for (size_t i = 0; i < N; i++) {
    u2[i] = 0;
    for (size_t kk = 0; kk < N; kk++) u2[i] += lq[(i + N - kk) % N] * p[kk];
  }
  snprintf(name, sizeof name, "%s: FFT apply vs dense matrix-vector product (rel. max)", label);
  check_close(name, maxdiff(u1, u2, N) / maxabs(u2, N), 0, 0, 1e-10, "dense quadrature matrix");
  vehl_operator_free(op);
}

static void test_dense(void)
{
  dense_vs_fft(VEHL_KERNEL_BEARING, 0.3, 0.1, "bearing nu=0.3");
  dense_vs_fft(VEHL_KERNEL_BEARING, 0.5, 0.1, "bearing nu=0.5");
  dense_vs_fft(VEHL_KERNEL_JOURNAL, 0.3, 0.0995, "journal nu=0.3 (A'=-A)");
  dense_vs_fft(VEHL_KERNEL_JOURNAL, 0.5, 0.0995, "journal nu=0.5");
  dense_vs_fft(VEHL_KERNEL_HALFPLANE, 0.5, 0.1, "half-plane nu=0.5");
  /* MODEL.md s. 3: the printed principal branch of A' in Eq. 10 is wrong for nu != 1/2; its
     uniform-pressure (n = 0) response is not Lame's */
  const size_t N = 64;
  const double h = 2 * M_PI / N;
  double s_pr = 0, s_ok = 0;
  for (size_t j = 0; j < N; j++) {
    s_pr += vehl_dense_element_quad(VEHL_KERNEL_JOURNAL, j * h, h, 0.3, 0.0995, 1.0, 1);
    s_ok += vehl_dense_element_quad(VEHL_KERNEL_JOURNAL, j * h, h, 0.3, 0.0995, 1.0, 0);
  }
  double lame = -(1 + 0.3) * (1 - 0.6) * 0.0995;
  check_close("journal Eq. 10 with A' = -A: uniform pressure gives Lame", s_ok, lame, 1e-10, 0,
              "closed form (Lame)");
  check_true("journal Eq. 10 with the printed principal A': uniform pressure is NOT Lame (nu=0.3)",
             fabs(s_pr - lame) > 1e-2 * fabs(lame), "printed %.6g vs Lame %.6g", s_pr, lame);
  s_pr = 0;
  for (size_t j = 0; j < N; j++) s_pr += vehl_dense_element_quad(VEHL_KERNEL_JOURNAL, j * h, h, 0.5, 0.0995, 1.0, 1);
  check_close("journal Eq. 10 printed branch is harmless at nu = 1/2 (A terms vanish)", s_pr,
              -(1.5) * 0 * 0.0995, 0, 1e-12, "closed form (Lame, nu = 1/2: 0)");
}

static void test_shift_symmetry(void)
{
  const size_t N = 80;
  vehl_material m = vehl_material_sls(1.3e6, 87e6, 0.73, 0.45);
  vehl_operator *op = vehl_operator_alloc(N), *opm = vehl_operator_alloc(N);
  vehl_operator_build(op, VEHL_KERNEL_BEARING, &m, 0.1, 0.31, 1.0);
  double p[80], ps[80], u[80], us[80], ur[80], pr[80];
  fill_random(p, N, 3);
  const size_t s = 23;
  for (size_t i = 0; i < N; i++) ps[(i + s) % N] = p[i];
  vehl_operator_apply(op, p, u);
  vehl_operator_apply(op, ps, us);
  double e = 0;
  for (size_t i = 0; i < N; i++) e = fmax(e, fabs(us[(i + s) % N] - u[i]));
  check_close("circulant shift-equivariance (viscoelastic, rel.)", e / maxabs(u, N), 0, 0, 1e-13,
              "exact property");
  /* mirror: reflecting the pressure and reversing the rotation reflects the displacement */
  vehl_operator_build(opm, VEHL_KERNEL_BEARING, &m, 0.1, -0.31, 1.0);
  for (size_t i = 0; i < N; i++) pr[i] = p[N - 1 - i];
  vehl_operator_apply(opm, pr, ur);
  e = 0;
  for (size_t i = 0; i < N; i++) e = fmax(e, fabs(ur[N - 1 - i] - u[i]));
  check_close("mirror symmetry: reflect p and reverse omega (rel.)", e / maxabs(u, N), 0, 0,
              1e-13, "exact property");
  /* elastic: symmetric matrix; viscoelastic: not */
  vehl_material el = vehl_material_elastic(2e6, 0.45);
  vehl_operator_build(opm, VEHL_KERNEL_JOURNAL, &el, 0.1, 0.0, 1.0);
  const double *c = vehl_operator_column(opm);
  e = 0;
  for (size_t j = 1; j < N; j++) e = fmax(e, fabs(c[j] - c[N - j]));
  check_close("elastic influence matrix symmetric (rel.)", e / maxabs(c, N), 0, 0, 1e-14,
              "exact property");
  c = vehl_operator_column(op);
  e = 0;
  for (size_t j = 1; j < N; j++) e = fmax(e, fabs(c[j] - c[N - j]));
  check_true("viscoelastic influence matrix is not symmetric (lag)", e > 1e-3 * maxabs(c, N),
             "asymmetry %.3g of max %.3g", e, maxabs(c, N));
  vehl_operator_free(op);
  vehl_operator_free(opm);
}

static void test_ve_limits(void)
{
  const size_t N = 64;
  const double E0 = 1.7e6, Einf = 123e6, tau = 0.61, nu = 0.42;
  vehl_material ve = vehl_material_sls(E0, Einf, tau, nu);
  vehl_material e0 = vehl_material_elastic(E0, nu), ei = vehl_material_elastic(Einf, nu);
  vehl_operator *a = vehl_operator_alloc(N), *b = vehl_operator_alloc(N);
  for (int k = 0; k < 2; k++) {
    vehl_kernel kk = k ? VEHL_KERNEL_JOURNAL : VEHL_KERNEL_BEARING;
    const char *nm = k ? "journal" : "bearing";
    char name[128];
    vehl_operator_build(a, kk, &ve, 0.1, 0.0, 1.0);
    vehl_operator_build(b, kk, &e0, 0.1, 0.0, 1.0);
    double e = 0, s = 0;
    for (size_t m = 0; m <= N / 2; m++) {
      e = fmax(e, cabs(vehl_operator_eigenvalue(a, m) - vehl_operator_eigenvalue(b, m)));
      s = fmax(s, cabs(vehl_operator_eigenvalue(b, m)));
    }
    snprintf(name, sizeof name, "%s: zero speed = elastic at E0 (rel., all modes)", nm);
    check_close(name, e / s, 0, 0, 1e-14, "exact limit");
    const double wbig = 1e12; /* first-order remainder C E_inf/(w tau) = 1.6e-10 */
    vehl_operator_build(a, kk, &ve, 0.1, wbig, 1.0);
    vehl_operator_build(b, kk, &ei, 0.1, 0.0, 1.0);
    e = 0;
    s = 0;
    for (size_t m = 1; m <= N / 2; m++) {
      e = fmax(e, cabs(vehl_operator_eigenvalue(a, m) - vehl_operator_eigenvalue(b, m)));
      s = fmax(s, cabs(vehl_operator_eigenvalue(b, m)));
    }
    snprintf(name, sizeof name, "%s: infinite speed (omega = 1e12): modes m != 0 respond with E_inf", nm);
    check_close(name, e / s, 0, 0, 2 * (1 / E0 - 1 / Einf) * Einf / (wbig * tau),
                "exact limit; tolerance: twice the first-order remainder C E_inf/(omega tau)");
    vehl_operator_build(b, kk, &e0, 0.1, 0.0, 1.0);
    snprintf(name, sizeof name, "%s: infinite speed: mode 0 still responds with E0", nm);
    check_close(name, creal(vehl_operator_eigenvalue(a, 0)), creal(vehl_operator_eigenvalue(b, 0)),
                1e-14, 0, "exact limit");
  }
  vehl_operator_free(a);
  vehl_operator_free(b);
}

/* the viscoelastic operator in real space: paper Eq. 12 element by element (vehl_dense, GSL
   QAGS on the history variable), exact periodic history and the printed one-revolution
   truncation, against the FFT operator of the same material */
static void test_hereditary(void)
{
  const size_t N = 48;
  const double E0 = 1.1e6, Einf = 97e6, tau = 0.83, nu = 0.37, R = 0.1;
  const double omegas[] = {0.4 / 0.83, -2.9};
  vehl_operator *op = vehl_operator_alloc(N);
  double ref[48];
  for (int hist = 0; hist < 2; hist++)
    for (int kind = 0; kind < 2; kind++)
      for (int io = 0; io < 2; io++) {
        const double om = omegas[io];
        vehl_material ve = vehl_material_sls(E0, Einf, tau, nu);
        ve.history = hist ? VEHL_HISTORY_TRUNCATED : VEHL_HISTORY_EXACT;
        vehl_kernel k = kind ? VEHL_KERNEL_JOURNAL : VEHL_KERNEL_BEARING;
        vehl_operator_build(op, k, &ve, R, om, 1.0);
        vehl_dense_column(k, &ve, R, om, 1.0, N, ref);
        const double *col = vehl_operator_column(op);
        char name[200];
        snprintf(name, sizeof name, "%s, w tau = %.2f, %s history: FFT operator vs direct hereditary integral (Eq. 12)",
                 kind ? "journal" : "bearing", om * tau, hist ? "truncated (as printed)" : "exact periodic");
        check_close(name, maxdiff(col, ref, N) / maxabs(ref, N), 0, 0, 1e-10,
                    "GSL QAGS on the history variable");
      }
  /* a three-term Prony spectrum (paper Eq. 3 with any number of terms) */
  vehl_material m3 = vehl_material_sls(E0, Einf, tau, nu);
  m3.nterms = 3;
  m3.C[0] = 0.41 / E0; m3.tau[0] = 0.083;
  m3.C[1] = 0.33 / E0; m3.tau[1] = 0.83;
  m3.C[2] = 0.25 / E0; m3.tau[2] = 8.3;
  vehl_operator_build(op, VEHL_KERNEL_BEARING, &m3, R, 0.7, 1.0);
  vehl_dense_column(VEHL_KERNEL_BEARING, &m3, R, 0.7, 1.0, N, ref);
  check_close("three-term Prony bearing: FFT operator vs direct hereditary integral",
              maxdiff(vehl_operator_column(op), ref, N) / maxabs(ref, N), 0, 0, 1e-10,
              "GSL QAGS on the history variable");
  vehl_operator_free(op);
}

static void test_truncation(void)
{
  const size_t N = 64;
  const double wt[] = {0.4, 2.7};
  for (int k = 0; k < 2; k++) {
    vehl_material ex = vehl_material_sls(1e6, 1e8, 1.0, 0.5), tr = ex;
    tr.history = VEHL_HISTORY_TRUNCATED;
    vehl_material ei = vehl_material_elastic(1e8, 0.5);
    vehl_operator *a = vehl_operator_alloc(N), *b = vehl_operator_alloc(N), *c = vehl_operator_alloc(N);
    vehl_operator_build(a, VEHL_KERNEL_BEARING, &ex, 0.1, wt[k], 1.0);
    vehl_operator_build(b, VEHL_KERNEL_BEARING, &tr, 0.1, wt[k], 1.0);
    vehl_operator_build(c, VEHL_KERNEL_BEARING, &ei, 0.1, 0.0, 1.0);
    const double fac = -expm1(-2 * M_PI / wt[k]);
    double e = 0, s = 0;
    for (size_t m = 0; m <= N / 2; m++) {
      double complex d_ex = vehl_operator_eigenvalue(a, m) - vehl_operator_eigenvalue(c, m);
      double complex d_tr = vehl_operator_eigenvalue(b, m) - vehl_operator_eigenvalue(c, m);
      e = fmax(e, cabs(d_tr - fac * d_ex));
      s = fmax(s, cabs(d_ex));
    }
    char name[128];
    snprintf(name, sizeof name, "truncated history = exact delayed part x (1 - exp(-2pi/|w tau|)), w tau = %.1f (factor %.4f)", wt[k], fac);
    check_close(name, e / s, 0, 0, 1e-13, "MODEL.md s. 4");
    vehl_operator_free(a); vehl_operator_free(b); vehl_operator_free(c);
  }
}

static void test_edge(void)
{
  const size_t N = 64;
  const double h = 2 * M_PI / N, nu = 0.3, R = 0.1;
  vehl_material el = vehl_material_elastic(1.0, nu);
  vehl_operator *op = vehl_operator_alloc(N);
  vehl_operator_build(op, VEHL_KERNEL_BEARING, &el, R, 0, 1.0);
  double p[64], du[64], ref[64];
  fill_random(p, N, 11);
  vehl_operator_apply_edge(op, p, du);
  for (size_t i = 0; i < N; i++) {
    ref[i] = 0;
    for (size_t k = 0; k < N; k++) {
      double t = (double)i * h - (double)k * h;
      ref[i] += p[k] * (vehl_dense_element(VEHL_KERNEL_BEARING, t + 0.5 * h, h, nu, R, 1.0) -
                        vehl_dense_element(VEHL_KERNEL_BEARING, t - 0.5 * h, h, nu, R, 1.0));
    }
  }
  check_close("edge-difference operator u(th+h/2) - u(th-h/2) vs closed form (rel.)",
              maxdiff(du, ref, N) / maxabs(ref, N), 0, 0, 1e-9, "closed-form element integrals");
  double s = 0, sa = 0;
  for (size_t i = 0; i < N; i++) { s += p[i] * du[i]; sa += fabs(p[i] * du[i]); }
  check_close("elastic body dissipates nothing: int p du/dtheta = 0 (rel.)", s / sa, 0, 0, 1e-13,
              "exact property");
  vehl_material ve = vehl_material_sls(1e6, 1e8, 1.0, 0.5);
  vehl_operator_build(op, VEHL_KERNEL_BEARING, &ve, R, 0.3, 1.0);
  vehl_operator_apply_edge(op, p, du);
  s = 0;
  for (size_t i = 0; i < N; i++) s += p[i] * du[i];
  check_true("viscoelastic bearing, omega > 0: omega int p du/dtheta > 0", s > 0, "%.4g", s);
  vehl_operator_build(op, VEHL_KERNEL_JOURNAL, &ve, R, 0.3, 1.0);
  vehl_operator_apply_edge(op, p, du);
  s = 0;
  for (size_t i = 0; i < N; i++) s += p[i] * du[i];
  check_true("viscoelastic journal (outward u), omega > 0: -omega int p du/dtheta > 0", s < 0,
             "%.4g", -s);
  vehl_operator_free(op);
}

void test_operator(void)
{
  test_lame();
  test_halfplane_limit();
  test_dense();
  test_shift_symmetry();
  test_ve_limits();
  test_hereditary();
  test_truncation();
  test_edge();
}
