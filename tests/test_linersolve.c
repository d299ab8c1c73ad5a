/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_linersolve.c: the EHL solver with a liner bonded in a rigid housing (issue 15, phase 2)

(a) Thick liner, R_o = 4 R_B and 8 R_B (nu = 0.3): the shape quantities (p_max, h_min and chi_B
    without its n = 1 hysteresis; the n = 1 mode is a rigid translation that moves eps only, and
    its convention differs) approach the holed space's. Reference: the operator-level R_o ->
    infinity difference measured at the holed-space pressure (n = 1 removed), delta(b); the
    solution's difference must lie within delta(4), and shrink between b = 4 and 8 like
    delta (linear response).
(b) Thin compressible liner (nu = 0.3, t/R_B = 0.02, elastic) against an independent EHL solve in
    which the bearing is a Winkler foundation u = t (1+nu)(1-2nu) / ((1-nu) E) p (the
    constrained-layer limit; vehl_operator_build_local in place of the bearing operator). The
    tolerance is the measured Winkler error of the operator at the Winkler pressure, times the
    deformation's effect on each quantity (Winkler vs rigid bearing).
(c) Power balance (drive = film + hysteresis) and chi_vB of Eq. 19 against the pressure torque
    on the deformed contour (as tests/test_ve.c does for the holed space), HS and SS with the
    paper's solid as a 2 mm liner.
(d) The shifted eigenvalues of the liner (dynamics): at Omega = 0 the steady operator's; for a
    stationary viscoelastic liner every mode sees Jhat(Omega), i.e. the elastic liner's
    eigenvalues times Jhat(Omega) E.
(e) Input checks: liner_thickness out of range, with the half-plane kernel.
*/
#include "check.h"
#include "vehl.h"
#include "vehl_solver_impl.h"
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int solve(const vehl_params *p, vehl_result **r)
{
  vehl_solver_opts o = vehl_solver_opts_default();
  o.tol = 1e-11;
  vehl_workspace *w = vehl_workspace_alloc(p->N);
  *r = vehl_result_alloc(p->N);
  int st = vehl_solve(w, p, &o, *r);
  vehl_workspace_free(w);
  return st;
}

/* the shape quantities: p_max, h_min, chi_B without the n = 1 hysteresis */
static void shape(const vehl_result *r, double q[3])
{
  q[0] = r->p_max;
  q[1] = r->h_min;
  q[2] = r->chi_B - (r->chi_vB - r->chi_vB_no_n1);
}
static const char *qname[3] = {"p_max", "h_min", "chi_B (no n = 1)"};

/* remove the n = 1 Fourier component (a translation) of u on the grid */
static void drop_n1(double *u, const double *th, size_t N)
{
  double a = 0, b = 0;
  for (size_t i = 0; i < N; i++) { a += u[i] * cos(th[i]); b += u[i] * sin(th[i]); }
  a *= 2.0 / N; b *= 2.0 / N;
  for (size_t i = 0; i < N; i++) u[i] -= a * cos(th[i]) + b * sin(th[i]);
}

static double norm_inf(const double *u, size_t N)
{
  double m = 0;
  for (size_t i = 0; i < N; i++) m = fmax(m, fabs(u[i]));
  return m;
}

/* ||(L_liner - L_holed) p|| / ||L_holed p||, both without their n = 1 parts */
static double op_difference(const vehl_params *p, double Ro, const vehl_result *r)
{
  const size_t N = p->N;
  vehl_operator *A = vehl_operator_alloc(N), *B = vehl_operator_alloc(N);
  double *ua = malloc(N * sizeof *ua), *ub = malloc(N * sizeof *ub);
  vehl_operator_build_liner(A, &p->bearing, p->R_B, Ro, p->omega_B);
  vehl_operator_build(B, VEHL_KERNEL_BEARING, &p->bearing, p->R_B, p->omega_B, 1.0);
  vehl_operator_apply(A, r->p, ua);
  vehl_operator_apply(B, r->p, ub);
  for (size_t i = 0; i < N; i++) ua[i] -= ub[i];
  drop_n1(ua, r->theta, N);
  drop_n1(ub, r->theta, N);
  const double d = norm_inf(ua, N) / norm_inf(ub, N);
  free(ua); free(ub);
  vehl_operator_free(A); vehl_operator_free(B);
  return d;
}

static void test_thick(void)
{
  char name[200];
  const size_t N = 256;
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
  p.bearing.nu = 0.3;
  vehl_result *r0 = NULL, *r4 = NULL, *r8 = NULL;
  int s0 = solve(&p, &r0);
  p.liner_thickness = 3 * p.R_B;
  int s4 = solve(&p, &r4);
  p.liner_thickness = 7 * p.R_B;
  int s8 = solve(&p, &r8);
  check_true("liner (a): holed space, R_o = 4 R_B and 8 R_B solved (HS, nu = 0.3)",
             s0 == 0 && s4 == 0 && s8 == 0, "status %d %d %d", s0, s4, s8);
  if (s0 || s4 || s8) goto done;
  p.liner_thickness = 0;
  const double d4 = op_difference(&p, 4 * p.R_B, r0), d8 = op_difference(&p, 8 * p.R_B, r0);
  double q0[3], q4[3], q8[3];
  shape(r0, q0); shape(r4, q4); shape(r8, q8);
  for (int k = 0; k < 3; k++) {
    const double e4 = fabs(q4[k] / q0[k] - 1), e8 = fabs(q8[k] / q0[k] - 1);
    snprintf(name, sizeof name, "liner (a): R_o = 4 R_B, %s within the holed space's (rel.)", qname[k]);
    check_close(name, e4, 0, 0, d4,
                "holed-space solution; tolerance the operator's R_o -> inf difference delta(4) at its pressure");
    snprintf(name, sizeof name, "liner (a): %s difference shrinks like the operator's, R_o = 4 -> 8 R_B", qname[k]);
    check_close(name, e4 / e8, d4 / d8, 0.2, 0,
                "linear response: ratio of the operator differences delta(4)/delta(8); 20 %");
  }
  printf("# liner (a): delta(4) = %.3g, delta(8) = %.3g; eps holed %.4f, R_o = 4 R_B %.4f, 8 R_B %.4f\n",
         d4, d8, r0->eps, r4->eps, r8->eps);
done:
  vehl_result_free(r0); vehl_result_free(r4); vehl_result_free(r8);
}

static void test_winkler(void)
{
  char name[200];
  const size_t N = 512;
  const double E = 1e5, nu = 0.3, t = 0.002;
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
  p.bearing = vehl_material_elastic(E, nu);
  p.liner_thickness = t;
  vehl_solver_opts o = vehl_solver_opts_default();
  o.tol = 1e-11;
  vehl_result *rl = NULL, *rr = NULL;
  int sl = solve(&p, &rl);
  vehl_params pr = p;
  pr.bearing = vehl_material_rigid();
  int sr = solve(&pr, &rr);
  /* the Winkler solve: the plan of the liner case with the bearing operator replaced */
  const double k = t * (1 + nu) * (1 - 2 * nu) / ((1 - nu) * E);
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *rw = vehl_result_alloc(N);
  int sw = vehl_solver_set(w, &p, &o);
  if (!sw) sw = vehl_operator_build_local(w->opB, k);
  if (!sw) {
    vehl_operator_combine(w->opM, 1.0, w->opB, -1.0, w->opJ);
    const double *col = vehl_operator_column(w->opM);
    for (size_t j = 0; j < N; j++) { w->Mext[N + j] = col[j]; w->Mext[j] = col[j]; }
    if (!sl) { /* start from the liner's solution (close by) */
      for (size_t i = 0; i < N; i++) w->x[i] = rl->p[i] / w->ps;
      w->x[N] = rl->ex / p.c;
      w->x[N + 1] = rl->ey / p.c;
    }
    vehl_ws_refresh(w);
    vehl_ws_reset_watch(w);
    sw = vehl_ws_newton(w, 60);
    sw = vehl_ws_finish(w, sw, rw, "Winkler solve");
  }
  check_true("liner (b): thin liner, Winkler foundation and rigid bearing solved", !sl && !sr && !sw,
             "status %d %d %d", sl, sr, sw);
  if (!sl && !sr && !sw) {
    /* the operator's Winkler error at the Winkler pressure */
    vehl_operator *A = vehl_operator_alloc(N);
    double *u = malloc(N * sizeof *u);
    vehl_operator_build_liner(A, &p.bearing, p.R_B, p.R_B + t, 0.0);
    vehl_operator_apply(A, rw->p, u);
    double num = 0, den = 0;
    for (size_t i = 0; i < N; i++) { num = fmax(num, fabs(u[i] - k * rw->p[i])); den = fmax(den, k * rw->p[i]); }
    const double ew = num / den;
    free(u);
    vehl_operator_free(A);
    double ql[3], qw[3], qr[3];
    shape(rl, ql); shape(rw, qw); shape(rr, qr);
    for (int j = 0; j < 3; j++) {
      snprintf(name, sizeof name, "liner (b): Winkler's deformation changes %s by > 5 %% (a real test)", qname[j]);
      check_true(name, fabs(qw[j] / qr[j] - 1) > 0.05, "Winkler %.5g, rigid %.5g", qw[j], qr[j]);
      if (j == 1) continue; /* the film: below */
      snprintf(name, sizeof name, "liner (b): t/R_B = 0.02, nu = 0.3: %s vs the Winkler-foundation EHL solve", qname[j]);
      check_close(name, ql[j], qw[j], 0, ew * fabs(qw[j] - qr[j]),
                  "independent solve, local compliance t(1+nu)(1-2nu)/((1-nu)E); tolerance: operator's "
                  "Winkler error x the deformation's effect");
    }
    /* the film moves by the displacement error, and the journal (load balance) by as much */
    double dh = 0;
    for (size_t i = 0; i < N; i++) dh = fmax(dh, fabs(rl->h[i] - rw->h[i]));
    check_close("liner (b): t/R_B = 0.02, nu = 0.3: h_min vs the Winkler-foundation EHL solve [m]",
                rl->h_min, rw->h_min, 0, 2 * num,
                "independent solve (Winkler); tolerance 2 max|u_liner - u_Winkler| at its pressure "
                "(film + journal shift)");
    check_close("liner (b): film profile max|h_liner - h_Winkler| [m]", dh, 0, 0, 2 * num,
                "independent solve (Winkler); tolerance 2 max|u_liner - u_Winkler| at its pressure");
    printf("# liner (b): Winkler error of the operator %.3g; h_min/c liner %.5f Winkler %.5f rigid %.5f\n",
           ew, rl->h_min / p.c, rw->h_min / p.c, rr->h_min / p.c);
  }
  vehl_workspace_free(w);
  vehl_result_free(rw); vehl_result_free(rl); vehl_result_free(rr);
}

/* periodic cubic value half-way between arcs i and i+1 (as tests/test_ve.c) */
static double mid(const double *u, size_t N, size_t i)
{
  double a = u[(i + N - 1) % N], b = u[i], c = u[(i + 1) % N], d = u[(i + 2) % N];
  return (-a + 9 * b + 9 * c - d) / 16;
}

static void test_power(void)
{
  char name[200];
  const size_t N = 2048;
  const vehl_pairing pr[2] = {VEHL_PAIR_HS, VEHL_PAIR_SS};
  const char *nm[2] = {"HS", "SS"};
  for (int k = 0; k < 2; k++) {
    vehl_params p = vehl_params_paper(pr[k], 2.2e-3, 0.2, -0.4, N);
    p.liner_thickness = 0.002;
    vehl_result *r = NULL;
    int st = solve(&p, &r);
    snprintf(name, sizeof name, "liner (c) %s, 2 mm liner: converged", nm[k]);
    check_true(name, st == 0, "status %d: %s", st, vehl_last_error());
    if (st) { vehl_result_free(r); continue; }
    snprintf(name, sizeof name, "liner (c) %s: power balance, drive = film + hysteresis (rel.)", nm[k]);
    check_close(name, (r->P_in - r->D_film - r->P_vd_B - r->P_vd_J) / r->P_in, 0, 0, 1e-6,
                "energy identity, MODEL.md s. 5");
    snprintf(name, sizeof name, "liner (c) %s: hysteresis is dissipation, n = 1 part too", nm[k]);
    check_true(name, r->P_vd_B >= 0 && r->P_vd_B_n1 >= 0 && r->P_vd_J >= 0,
               "P_vd,B = %.3g (n = 1: %.3g), P_vd,J = %.3g W/m", r->P_vd_B, r->P_vd_B_n1, r->P_vd_J);
    double TB = 0;
    const double RB = p.R_B;
    for (size_t i = 0; i < N; i++) {
      double bp = RB + mid(r->uB, N, i), bm = RB + mid(r->uB, N, (i + N - 1) % N);
      TB += 0.5 * r->p[i] * (bp * bp - bm * bm);
    }
    snprintf(name, sizeof name, "liner (c) %s: chi_vB (Eq. 19) vs pressure torque on the deformed liner", nm[k]);
    check_close(name, r->chi_vB, p.omega_B * TB / (fabs(p.omega_B) * p.W * RB), 1e-2, 0,
                "geometric moment; tolerance O(u/R + interpolation), as test_ve.c");
    vehl_result_free(r);
  }
}

static void test_shift(void)
{
  char name[200];
  const size_t N = 64;
  const double RB = 0.1, Ro = 0.102;
  vehl_material m = vehl_material_sls(1e6, 1e8, 1.0, 0.5);
  double complex *lam = malloc(N * sizeof *lam);
  vehl_operator *op = vehl_operator_alloc(N);
  vehl_operator_build_liner(op, &m, RB, Ro, 0.2);
  int st = vehl_operator_eigenvalues_shift_liner(&m, RB, Ro, 0.2, 0.0, N, lam);
  double err = 0, sc = 0;
  for (size_t j = 0; j < N; j++) {
    double complex ref = j <= N / 2 ? vehl_operator_eigenvalue(op, j) : conj(vehl_operator_eigenvalue(op, N - j));
    err = fmax(err, cabs(lam[j] - ref));
    sc = fmax(sc, cabs(ref));
  }
  check_true("liner (d): shifted eigenvalues computed", st == 0, "status %d", st);
  check_close("liner (d): Omega = 0 shifted eigenvalues = steady operator's (and conjugates)", err / sc,
              0, 0, 1e-14, "the steady operator (vehl_operator_build_liner); round-off");
  /* a stationary liner (omega = 0): every mode at Omega */
  const double Om = 0.7;
  vehl_material el = vehl_material_elastic(1.0, 0.5);
  vehl_operator_build_liner(op, &el, RB, Ro, 0.0);
  st = vehl_operator_eigenvalues_shift_liner(&m, RB, Ro, 0.0, Om, N, lam);
  const double complex J = vehl_material_compliance_shift(&m, 0, 0.0, Om);
  err = 0; sc = 0;
  for (size_t j = 0; j < N; j++) {
    double complex ref = J * (j <= N / 2 ? vehl_operator_eigenvalue(op, j) : vehl_operator_eigenvalue(op, N - j));
    err = fmax(err, cabs(lam[j] - ref));
    sc = fmax(sc, cabs(ref));
  }
  snprintf(name, sizeof name, "liner (d): stationary liner at Omega = %.1f: elastic eigenvalues x Jhat(Omega)", Om);
  check_close(name, err / sc, 0, 0, 1e-13, "correspondence principle, one frequency for every mode");
  vehl_operator_free(op);
  free(lam);
}

static void test_input(void)
{
  vehl_params p = vehl_params_default();
  const double bad[] = {-1e-3, 1e-5, 11.0, NAN, INFINITY};
  int all = 1;
  for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
    p.liner_thickness = bad[k];
    vehl_clear_error();
    all &= vehl_params_check(&p) == VEHL_EINVAL && strstr(vehl_last_error(), "liner_thickness") &&
           strstr(vehl_last_error(), "100 R_B");
  }
  check_true("liner (e): liner_thickness < 0, < 1e-3 R_B, > 100 R_B, NaN, inf rejected, naming the range",
             all, "%s", vehl_last_error());
  p.liner_thickness = 0.002;
  p.bearing_kernel = VEHL_KERNEL_HALFPLANE;
  vehl_clear_error();
  check_true("liner (e): a liner with the half-plane kernel is rejected",
             vehl_params_check(&p) == VEHL_EINVAL && strstr(vehl_last_error(), "half-plane"), "%s",
             vehl_last_error());
  p.bearing_kernel = VEHL_KERNEL_BEARING;
  const int ok = vehl_params_check(&p);
  check_true("liner (e): a 2 mm liner is valid", ok == 0, "status %d", ok);
}

void test_linersolve(void)
{
  test_input();
  test_shift();
  test_thick();
  test_winkler();
  test_power();
}
