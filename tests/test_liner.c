/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_liner.c: the liner bonded in a rigid housing (issue 15) against closed forms, limits,
# an independent finite-element solution and the operator's alias sums

- n = 0: Lame's thick cylinder in Lame-constant form (u(R_o) = 0, sigma_rr(R_B) = -p), derived
  independently of the code's kappa form; nu = 1/2 gives no uniform inflation.
- R_o -> infinity: modes n >= 2 tend to the holed plane (MODEL.md s. 3) as (R_B/R_o)^(2(n-1)).
- Thin layer, t = R_o - R_B, tau = t/R_B: nu < 1/2, n tau << 1: constrained (Winkler) layer
  g = tau (1+nu)(1-2nu)/(1-nu). nu = 1/2: the thin incompressible bonded layer with a shear-free
  loaded face (lubrication-type analysis, cf. Johnson, Contact Mechanics, 1985, on thin layers):
  G d^2u_x/dy^2 = dp/dx, u_x(0) = 0, du_x/dy(t) = 0, surface displacement
  w = -d/dx int_0^t u_x dy = (t^3/(3G)) p''; for p = P cos(k x): compliance t^3 k^2/(3G),
  i.e. g_n = E w/(R P) = n^2 tau^3 (E = 3G). Both with a first-order curvature correction O(tau).
- nu = 1/2 - 1e-9 against nu = 1/2: the formulation is regular there.
- Large n: the housing's correction decays like x^2 exp(-x), x = 2(n-1) ln(R_o/R_B); the closed
  form past x = 60 equals the 4 x 4 system.
- FreeFem++ (tests/freefem/annulus.edp, P2 / Taylor-Hood P2-P1): the stored
  data/reference/freefem_annulus.csv always; a fresh run when VEHL_FREEFEM_CSV names it
  (`make check-freefem`).
- The FFT operator's alias sums: the liner minus the holed plane has modes that decay
  exponentially, so its alias sum converges absolutely and is brute-forced; the holed plane's
  own alias sums are tested in test_operator.c.
*/
#include "check.h"
#include "refdata.h"
#include "vehl.h"
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static double gB(long n, double nu) { return vehl_kernel_g(VEHL_KERNEL_BEARING, n, nu, 1.0, 1.0); }

static void test_lame(void)
{
  const double nus[] = {0.0, 0.3, 0.45}, bs[] = {1.005, 1.1, 3.0};
  char name[160];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      const double nu = nus[i], b = bs[j], E = 1.0, G = E / (2 * (1 + nu)),
                   lam = E * nu / ((1 + nu) * (1 - 2 * nu));
      /* u = C1 r + C2/r, u(b) = 0, sigma_rr(1) = 2(lam+G) C1 - 2G C2 = -p (p = 1, R_B = 1) */
      const double C1 = -1 / (2 * (lam + G) + 2 * G * b * b), ua = C1 * (1 - b * b);
      snprintf(name, sizeof name, "liner n = 0, nu = %.2f, R_o/R_B = %.3f: g_0 vs Lame thick cylinder", nu, b);
      check_close(name, vehl_liner_g(0, nu, 0.1, 0.1 * b), E * ua, 1e-13, 0,
                  "closed form (Lame constants, u(R_o) = 0)");
    }
  check_close("liner n = 0, nu = 1/2: no uniform inflation of a bonded incompressible liner",
              vehl_liner_g(0, 0.5, 0.1, 0.102), 0, 0, 1e-300, "closed form (incompressible)");
  /* the operator: uniform pressure */
  const size_t N = 32;
  vehl_material m = vehl_material_elastic(2.1e9, 0.38);
  vehl_operator *op = vehl_operator_alloc(N);
  double p[32], u[32];
  for (size_t i = 0; i < N; i++) p[i] = 3.3e6;
  vehl_operator_build_liner(op, &m, 0.05, 0.052, 0.0);
  vehl_operator_apply(op, p, u);
  const double nu = 0.38, E = 2.1e9, G = E / (2 * (1 + nu)), lam = E * nu / ((1 + nu) * (1 - 2 * nu)),
               b = 0.052 / 0.05, C1 = -3.3e6 / (2 * (lam + G) + 2 * G * b * b);
  check_close("liner operator, uniform pressure: u = Lame bore displacement", u[7],
              C1 * (0.05 - 0.052 * 0.052 / 0.05), 1e-12, 0, "closed form (Lame constants)");
  vehl_operator_free(op);
}

static void test_far_housing(void)
{
  char name[200];
  const double nus[] = {0.3, 0.5};
  for (int i = 0; i < 2; i++)
    for (long n = 2; n <= 4; n++) {
      const double nu = nus[i];
      double e1 = vehl_liner_g(n, nu, 1, 100) / gB(n, nu) - 1;
      double e2 = vehl_liner_g(n, nu, 1, 200) / gB(n, nu) - 1;
      snprintf(name, sizeof name, "liner -> holed plane, nu = %.1f, n = %ld: rel. difference at R_o/R_B = 100", nu, n);
      check_close(name, e1, 0, 0, 20 * pow(100, -2.0 * (n - 1)), "MODEL.md s. 3; bound 20 (R_B/R_o)^(2(n-1))");
      snprintf(name, sizeof name, "liner -> holed plane, nu = %.1f, n = %ld: rate, diff(100)/diff(200) = 2^(2(n-1))", nu, n);
      check_close(name, e1 / e2, pow(2, 2.0 * (n - 1)), 0.02, 0, "leading order (R_B/R_o)^(2(n-1))");
    }
  /* n = 1: the housing fixes the translation; the log grows like kappa/(kappa+1) ln(R_o/R_B) */
  for (int i = 0; i < 2; i++) {
    const double nu = nus[i], kap = 3 - 4 * nu;
    double d = (vehl_liner_g(1, nu, 1, 2e4) - vehl_liner_g(1, nu, 1, 1e4)) / log(2.0);
    snprintf(name, sizeof name, "liner n = 1, nu = %.1f: d g_1/d ln(R_o) -> (1+nu) kappa/(kappa+1) (paper Eq. 8 log term)", nu);
    check_close(name, d, (1 + nu) * kap / (kap + 1), 1e-6, 0, "paper Eq. 8, coefficient of ln R");
  }
}

static void test_thin(void)
{
  char name[200];
  const long ns[] = {0, 1, 2, 10};
  const double nu = 0.3;
  for (int i = 0; i < 4; i++) {
    const long n = ns[i];
    double r1 = vehl_liner_g(n, nu, 1, 1 + 1e-3) / (1e-3 * (1 + nu) * (1 - 2 * nu) / (1 - nu)) - 1;
    double r2 = vehl_liner_g(n, nu, 1, 1 + 2e-3) / (2e-3 * (1 + nu) * (1 - 2 * nu) / (1 - nu)) - 1;
    snprintf(name, sizeof name, "thin liner nu = 0.3, n = %ld, t/R = 1e-3: g / Winkler t(1+nu)(1-2nu)/((1-nu)E) - 1", n);
    check_close(name, r1, 0, 0, 1e-3, "constrained-layer closed form; O(t/R) + O((n t/R)^2)");
    if (n > 2) continue; /* (n t/R)^2 = 1e-4 is no longer small against t/R = 1e-3 */
    snprintf(name, sizeof name, "thin liner nu = 0.3, n = %ld: first-order correction, ratio at t/R = 2e-3 and 1e-3", n);
    check_close(name, r2 / r1, 2.0, 0.01, 0, "rate O(t/R)");
  }
  const long ni[] = {1, 2, 5, 10};
  for (int i = 0; i < 4; i++) {
    const long n = ni[i];
    double r1 = vehl_liner_g(n, 0.5, 1, 1 + 1e-3) / ((double)(n * n) * 1e-9) - 1;
    double r2 = vehl_liner_g(n, 0.5, 1, 1 + 2e-3) / ((double)(n * n) * 8e-9) - 1;
    snprintf(name, sizeof name, "thin incompressible liner, n = %ld, t/R = 1e-3: g / (n^2 (t/R)^3) - 1", n);
    check_close(name, r1, 0, 0, 3e-3, "thin-layer lubrication analysis (t^3 k^2/(3G)); O(t/R)");
    if (n > 2) continue; /* (n t/R)^2 not small against t/R */
    snprintf(name, sizeof name, "thin incompressible liner, n = %ld: first-order correction, ratio at t/R = 2e-3 and 1e-3", n);
    check_close(name, r2 / r1, 2.0, 0.01, 0, "rate O(t/R)");
  }
  /* nu = 1/2 - eps: regular; the derivative dg/dnu at 1/2 by two one-sided differences */
  const double taus[] = {0.005, 0.02, 0.1, 1.0};
  for (int i = 0; i < 4; i++)
    for (long n = 0; n <= 10; n += 5) {
      const double b = 1 + taus[i], g5 = vehl_liner_g(n, 0.5, 1, b);
      const double d9 = (g5 - vehl_liner_g(n, 0.5 - 1e-9, 1, b)) / 1e-9;
      const double d6 = (g5 - vehl_liner_g(n, 0.5 - 1e-6, 1, b)) / 1e-6;
      snprintf(name, sizeof name, "liner t/R = %.3f, n = %ld: (g(1/2) - g(1/2 - 1e-9))/1e-9 vs the same at 1e-6", taus[i], n);
      check_close(name, d9, d6, 2e-3, 1e-6 * fabs(g5), "regular at nu = 1/2: one-sided differences agree");
    }
}

static void test_large_n(void)
{
  char name[200];
  const double taus[] = {0.005, 0.02, 0.1};
  for (int i = 0; i < 3; i++) {
    const double b = 1 + taus[i], L = log(b);
    for (double x = 10; x <= 30; x += 10) {
      long n = lrint(x / (2 * L)) + 1;
      double xx = 2 * (n - 1.0) * L, d = fabs(vehl_liner_g_system(n, 0.3, 1, b) / gB(n, 0.3) - 1);
      snprintf(name, sizeof name, "liner t/R = %.3f, n = %ld: |g/g_holed - 1| / (x^2 e^-x), x = 2(n-1) ln(R_o/R_B) = %.1f", taus[i], n, xx);
      check_close(name, d / (xx * xx * exp(-xx)), 0.6, 0.25, 0, "decay law of the housing's correction (measured prefactor 0.5-0.7)");
    }
    /* both sides of the switch to the closed form (x = 60) */
    long n0 = (long)floor(60 / (2 * L)) + 1;
    for (long n = n0 - 1; n <= n0 + 1; n++) {
      snprintf(name, sizeof name, "liner t/R = %.3f, n = %ld (switch at x = 60): g vs the 4x4 system", taus[i], n);
      check_close(name, vehl_liner_g(n, 0.3, 1, b), vehl_liner_g_system(n, 0.3, 1, b), 1e-13, 0,
                  "the same model; correction below 1e-22");
    }
    snprintf(name, sizeof name, "liner t/R = %.3f, n = 1e6: g n /(2(1-nu^2)) - 1 (half-plane, next term O(1/n))", taus[i]);
    check_close(name, vehl_liner_g(1000000, 0.3, 1, b) * 1e6 / (2 * (1 - 0.09)) - 1, 0, 0, 1e-6,
                "Flamant half-plane");
  }
}

static int freefem_compare(const char *path, const char *label)
{
  refdata t;
  if (refdata_load(&t, path) != 0) {
    check_true("FreeFem table readable", 0, "%s: cannot read %s", label, path);
    return -1;
  }
  char name[200];
  double worst = 0;
  for (size_t r = 0; r < t.nrow; r++) {
    const double nu = refdata_get(&t, r, "nu"), tau = refdata_get(&t, r, "tau"), h = refdata_get(&t, r, "h");
    const long n = lrint(refdata_get(&t, r, "n"));
    const double g = vehl_liner_g(n, nu, 1, 1 + tau), gfe = (1 + nu) * h;
    snprintf(name, sizeof name, "FreeFem %s: nu = %.1f, t/R = %.2f, n = %2ld: FE g_n %s vs modal", label, nu, tau, n,
             nu == 0.5 ? "(Taylor-Hood)" : "(P2)");
    if (n == 0 && nu == 0.5)
      check_close(name, gfe, g, 0, 1e-12, "FreeFem++ (incompressible: 0)");
    else {
      check_close(name, gfe, g, 1e-3, 0, "FreeFem++ annulus.edp");
      worst = fmax(worst, fabs(gfe / g - 1));
    }
  }
  check_true("FreeFem table has the 20 cases (nu 0.3/0.5 x t/R 0.02/0.1 x n 0,1,2,5,20)", t.nrow == 20,
             "%s: %zu rows, worst rel. difference %.2e", label, t.nrow, worst);
  refdata_free(&t);
  return 0;
}

static void test_freefem(void)
{
  freefem_compare(refdata_path("freefem_annulus.csv"), "stored");
  const char *fresh = getenv("VEHL_FREEFEM_CSV");
  if (fresh && *fresh) freefem_compare(fresh, "fresh run");
  else printf("  (FreeFem: fresh run not requested; `make check-freefem` re-runs FreeFem++)\n");
}

/* eigenvalues of the liner minus the holed plane, brute force: the mode differences decay
   exponentially, so sum_q converges absolutely */
static void test_alias(void)
{
  char name[200];
  const size_t N = 64;
  const double RB = 0.1, taus[] = {0.005, 0.02, 0.1};
  vehl_material mats[2] = {vehl_material_elastic(3e9, 0.4), vehl_material_sls(1e6, 1e8, 0.8, 0.5)};
  const double oms[2] = {0.0, 1.7};
  vehl_operator *L = vehl_operator_alloc(N), *B = vehl_operator_alloc(N);
  for (int im = 0; im < 2; im++)
    for (int it = 0; it < 3; it++) {
      const vehl_material *m = &mats[im];
      const double Ro = RB * (1 + taus[it]);
      vehl_operator_build_liner(L, m, RB, Ro, oms[im]);
      vehl_operator_build(B, VEHL_KERNEL_BEARING, m, RB, oms[im], 1.0);
      double e = 0, s = 0;
      for (size_t j = 0; j <= N / 2; j++) {
        double complex acc = 0;
        for (long q = -4000; q <= 4000; q++) {
          long n = (long)j + q * (long)N;
          double x = M_PI * (double)n / (double)N, sc = n == 0 ? 1 : sin(x) / x;
          double dg = vehl_liner_g_system(n, m->nu, RB, Ro) - vehl_kernel_g(VEHL_KERNEL_BEARING, n, m->nu, RB, 1.0);
          acc += dg * vehl_material_compliance(m, n, oms[im]) * sc;
        }
        double complex d = vehl_operator_eigenvalue(L, j) - vehl_operator_eigenvalue(B, j);
        e = fmax(e, cabs(d - RB * acc));
        s = fmax(s, fmax(cabs(vehl_operator_eigenvalue(L, j)), cabs(vehl_operator_eigenvalue(B, j))));
      }
      snprintf(name, sizeof name, "liner operator (%s), t/R = %.3f, N = 64: eigenvalues vs holed plane + brute-force alias sum (rel. to the larger spectrum)",
               im ? "viscoelastic, omega tau = 1.36" : "elastic", taus[it]);
      check_close(name, e / s, 0, 0, 1e-13, "absolutely convergent difference series, |q| <= 4000");
    }
  /* edge-difference operator: the same construction in real space */
  vehl_material m = mats[1];
  const double Ro = RB * 1.02;
  vehl_operator_build_liner(L, &m, RB, Ro, 1.7);
  vehl_operator_build(B, VEHL_KERNEL_BEARING, &m, RB, 1.7, 1.0);
  double p[64], dL[64], dB[64];
  srand(5);
  for (size_t i = 0; i < N; i++) p[i] = 1000.0 * rand() / RAND_MAX;
  vehl_operator_apply_edge(L, p, dL);
  vehl_operator_apply_edge(B, p, dB);
  double complex P[64], c[64] = {0};
  for (size_t k = 0; k < N; k++) {
    P[k] = 0;
    for (size_t j = 0; j < N; j++) P[k] += p[j] * cexp(-I * 2 * M_PI * (double)(k * j) / (double)N);
  }
  /* all modes of the difference to twice the operator's cut (the 4x4 system beyond it) */
  const long nmax = 2 * vehl_liner_nfar(RB, Ro);
  double complex dgs[64] = {0};
  for (long n = -nmax; n <= nmax; n++) {
    if (n == 0) continue;
    double dg = vehl_liner_g_system(n, m.nu, RB, Ro) - vehl_kernel_g(VEHL_KERNEL_BEARING, n, m.nu, RB, 1.0);
    double x = M_PI * (double)n / (double)N;
    long k = ((n % (long)N) + (long)N) % (long)N;
    /* element average of e^{i n th} (sinc) times the edge difference 2 i sin(x); on the grid
       e^{i n th_i} = e^{i k th_i} */
    dgs[k] += dg * vehl_material_compliance(&m, n, 1.7) * (sin(x) / x) * 2 * I * sin(x);
  }
  for (size_t k = 0; k < N; k++) c[k] = dgs[k] * P[k] / (double)N;
  double e = 0, s = 0;
  for (size_t i = 0; i < N; i++) {
    double complex acc = 0;
    for (size_t k = 0; k < N; k++) acc += c[k] * cexp(I * 2 * M_PI * (double)(k * i) / (double)N);
    e = fmax(e, fabs(dL[i] - dB[i] - RB * creal(acc)));
    s = fmax(s, fmax(fabs(dL[i]), fabs(dB[i])));
  }
  check_close("liner edge-difference operator (viscoelastic, t/R = 0.02) vs holed plane + brute-force mode sum (rel.)",
              e / s, 0, 0, 1e-13, "absolutely convergent difference series");
  vehl_operator_free(L);
  vehl_operator_free(B);
}

static void test_input(void)
{
  vehl_operator *op = vehl_operator_alloc(16);
  vehl_material m = vehl_material_elastic(1e9, 0.4);
  check_true("liner: R_o <= R_B rejected", vehl_operator_build_liner(op, &m, 0.1, 0.1, 0) == VEHL_EINVAL,
             "%s", vehl_last_error());
  check_true("liner: the generic build refuses the liner kernel (no housing radius)",
             vehl_operator_build(op, VEHL_KERNEL_LINER, &m, 0.1, 0, 1.0) == VEHL_EINVAL, "%s", vehl_last_error());
  check_true("liner mode factor: nu outside [0, 0.5] gives NAN", isnan(vehl_liner_g(2, 0.51, 0.1, 0.11)), "NAN");
  vehl_operator_free(op);
}

void test_liner(void)
{
  test_lame();
  test_far_housing();
  test_thin();
  test_large_n();
  test_freefem();
  test_alias();
  test_input();
}
