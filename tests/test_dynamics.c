/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_dynamics.c: dynamic coefficients K(Omega), C(Omega) (vehl_dynamics.h)

1. Omega -> 0: K equals the finite-difference Jacobian of the steady film force with respect to
   (e_x, e_y) at fixed speeds (HS and SS, viscoelastic; HS with a liner bonded in a rigid
   housing, issue 15).
2. Rigid bearing, full Sommerfeld: the closed-form long-bearing coefficients (MODEL.md s. 7;
   Childs, Turbomachinery Rotordynamics, long-bearing solution): frame invariants of K and C, and
   the whirl frequency ratio 1/2.
3. Rigid bearing, Reynolds cavitation: K against finite differences of steady solutions, C against
   finite differences of quasi-static squeeze solutions (the fixed-film LCP with a squeeze source);
   for rigid bodies Z(Omega) is exactly K + i Omega C (C the same at every Omega). Against the
   continuous problem's independent solution (no grid): test `longdyn`.
4. Elastic limit: a viscoelastic body with tau -> 0 has the elastic (E_0) body's impedance at every
   frequency.
5. The perturbed solution satisfies the perturbed equations applied by complex FFT (independent of
   the dense assembly); Z is continuous at Omega = 0; C(0) from the LU derivative equals the
   central difference of two solves.
6. On GMRES grids (N >= 128; tested at 128 ... 1024) the GMRES solve equals the dense LU's.
8. The GMRES tolerance (vehl_dynamics_set_tolerance): out of range refused, unchanged; at 1e-6
   fewer iterations, the residual within 10 rtol, the coefficients within 0.5 rtol of max |Z| of
   the default 1e-11's (make bench-dynamics: 0.003-0.39 rtol over HS, SH, SS, N = 512, 1024).
7. Very fine grids (N = 16384): GMRES converges (its true residual stalls at the products'
   round-off floor, ~5e-10, above the 1e-11 tolerance: the floor is accepted up to 1e-7, and the
   dense fallback, 10^4 arcs here, 1.6 GB and a minute, is not run), and its impedance equals the
   dense LU's, frozen from one run of that LU at revision c288c90 (the fallback then ran).
9. The compliance eigenvalues' Omega-derivative (the damping at 0 on GMRES grids) against
   Richardson-extrapolated differences of the values.
10. Small frequencies: K, C at 1e-6 and 1e-4 |omega_J| against K(0), C(0) (the increment from
   Omega = 0), GMRES and dense; a frequency too small for the damping is refused.
11. Frame covariance: with the load (and the supply) turned by 90 degrees, K and C turn as
   tensors, R K R^T, and Lund's whirl frequency and threshold mass stay (N = 64 dense, 256 GMRES).
*/
#include "check.h"
#include "vehl.h"
#include "vehl_dynamics.h"
#include "vehl_dynamics_impl.h"
#include "vehl_solver_impl.h"
#include <complex.h>
#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* steady film force on the journal [N/m] with the journal centre moved by (dex, dey) [m], the
   speeds and the plan kept (prescribed-eccentricity Newton from the converged state) */
static int force_at(vehl_workspace *w, double dex, double dey, double F[2])
{
  const size_t N = w->N;
  double *save = malloc((N + 2) * sizeof(double));
  memcpy(save, w->x, (N + 2) * sizeof(double));
  const int pe = w->par.prescribe_e;
  const double tol = w->opt.tol;
  w->par.prescribe_e = 1;
  w->opt.tol = 1e-13;
  w->x[N] += dex / w->par.c;
  w->x[N + 1] += dey / w->par.c;
  vehl_ws_refresh(w);
  int st = vehl_ws_newton(w, 60);
  F[0] = F[1] = 0;
  for (size_t i = 0; i < N; i++) {
    F[0] -= w->ps * w->x[i] * w->cs[i] * w->par.R_B * w->dth;
    F[1] -= w->ps * w->x[i] * w->sn[i] * w->par.R_B * w->dth;
  }
  memcpy(w->x, save, (N + 2) * sizeof(double));
  w->par.prescribe_e = pe;
  w->opt.tol = tol;
  vehl_ws_refresh(w);
  free(save);
  return st;
}

static double kmax(const double K[4])
{
  double m = 0;
  for (int j = 0; j < 4; j++) m = fmax(m, fabs(K[j]));
  return m;
}

/* the largest deviation of a's K, C from b's, each relative to b's largest entry */
static double coef_dev(const vehl_coefficients *a, const vehl_coefficients *b)
{
  double dk = 0, dc = 0;
  for (int j = 0; j < 4; j++) {
    dk = fmax(dk, fabs(a->K[j] - b->K[j]));
    dc = fmax(dc, fabs(a->C[j] - b->C[j]));
  }
  return fmax(dk / kmax(b->K), dc / kmax(b->C));
}

static void check_fd_stiffness(const char *name, vehl_workspace *w, const vehl_coefficients *c0)
{
  const double d = 1e-7 * w->par.c;
  double Fp[2], Fm[2], Kfd[4];
  int st = 0;
  for (int b = 0; b < 2; b++) {
    st |= force_at(w, b == 0 ? d : 0, b == 1 ? d : 0, Fp);
    st |= force_at(w, b == 0 ? -d : 0, b == 1 ? -d : 0, Fm);
    Kfd[0 + b] = -(Fp[0] - Fm[0]) / (2 * d);
    Kfd[2 + b] = -(Fp[1] - Fm[1]) / (2 * d);
  }
  double err = 0;
  for (int j = 0; j < 4; j++) err = fmax(err, fabs(c0->K[j] - Kfd[j]));
  char buf[256];
  snprintf(buf, sizeof buf, "%s: K(0) vs finite-difference Jacobian of the steady force (rel. to max|K|)",
           name);
  check_true(buf, st == 0, "steady re-solves: status %d", st);
  check_close(buf, err / kmax(Kfd), 0, 0, 1e-6,
              "central differences of steady solutions, de = 1e-7 c (O(de^2) + round-off)");
}

/* the closed form of MODEL.md s. 7 in the (r, t) frame of the line of centres, turned to (x, y) */
static void sommerfeld_coefficients(double eta, double R, double c, double weff, double eps,
                                    double K[4], double C[4], double *W)
{
  const double A = 12 * M_PI * eta * R * R * R / (c * c);
  const double s = sqrt(1 - eps * eps), f = eps / ((2 + eps * eps) * s);
  /* f'(eps) = d/de [e (2 + e^2)^-1 (1 - e^2)^-1/2] */
  const double dfe = 1 / ((2 + eps * eps) * s) - 2 * eps * eps / ((2 + eps * eps) * (2 + eps * eps) * s) +
                     eps * eps / ((2 + eps * eps) * s * s * s);
  *W = A * weff * f;
  K[0] = 0; K[1] = *W / (c * eps); K[2] = -(*W / c) * dfe / f; K[3] = 0;  /* rr, rt, tr, tt */
  C[0] = A / (c * s * s * s); C[1] = 0; C[2] = 0; C[3] = 2 * A * f / (c * eps);
}

static void invariants(const double M[4], double *tr, double *det)
{
  *tr = M[0] + M[3];
  *det = M[0] * M[3] - M[1] * M[2];
}

void test_dynamics(void)
{
  vehl_solver_opts o = vehl_solver_opts_default();
  o.tol = 1e-12;
  /* 1. viscoelastic HS and SS at the Fig. 3 point: K(0) vs finite differences */
  const vehl_pairing pairs[2] = {VEHL_PAIR_HS, VEHL_PAIR_SS};
  const char *pname[2] = {"HS", "SS"};
  for (int q = 0; q < 2; q++) {
    const size_t N = 256;
    vehl_params p = vehl_params_paper(pairs[q], 2.2e-3, 0.2, -0.4, N);
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    int st = vehl_solve(w, &p, &o, r);
    check_true("dynamics: steady state for the coefficients", st == 0, "%s status %d", pname[q], st);
    double Om[3] = {0, 0.3 * fabs(p.omega_J), -0.7 * fabs(p.omega_J)};
    vehl_coefficients c[3];
    st = vehl_dynamics_coefficients(w, Om, 3, c);
    check_true("dynamics: coefficients computed", st == 0, "%s status %d", pname[q], st);
    if (st == 0) check_fd_stiffness(pname[q], w, &c[0]);
    if (st == 0 && q == 0) {
      /* 5. the perturbed equations, applied by complex FFT (not the dense assembly) */
      const double Omg = 0.3 * fabs(p.omega_J);
      double complex Z[4], *dp = malloc(2 * N * sizeof *dp), *lam = malloc(N * sizeof *lam);
      double complex *lamJ = malloc(N * sizeof *lamJ), *a = fftw_alloc_complex(N), *b = fftw_alloc_complex(N);
      vehl_dynamics_response(w, Omg, Z, dp);
      const double RJ = p.R_B - p.c;
      vehl_operator_eigenvalues_shift(p.bearing_kernel, &p.bearing, p.R_B, p.omega_B, Omg, 1.0, N, lam);
      vehl_operator_eigenvalues_shift(VEHL_KERNEL_JOURNAL, &p.journal, RJ, p.omega_J, Omg, 1.0, N, lamJ);
      fftw_plan fw = fftw_plan_dft_1d((int)N, a, b, FFTW_FORWARD, FFTW_ESTIMATE);
      fftw_plan bw = fftw_plan_dft_1d((int)N, b, a, FFTW_BACKWARD, FFTW_ESTIMATE);
      for (size_t i = 0; i < N; i++) a[i] = dp[i]; /* response to de_x = 1 m */
      fftw_execute(fw);
      for (size_t j = 0; j < N; j++) b[j] *= (lam[j] - lamJ[j]) / (double)N;
      fftw_execute(bw); /* a = (L_B - L_J)(Omega) dp [m per m of de_x] */
      const double complex s = I * Omg * p.R_B * w->dth / fabs(w->ubar);
      double res = 0, ref = 0;
      for (size_t i = 0; i < N; i++) {
        if (cabs(dp[i]) == 0) continue;
        size_t ip = (i + 1) % N, im = (i + N - 1) % N, jj[3] = {ip, i, im};
        double tq[3], Dq[3];
        vehl_reynolds_row(&w->rey, w->h, w->x, i, tq, Dq);
        double complex e = 0;
        for (int k = 0; k < 3; k++) {
          size_t j = jj[k];
          double complex dh = (-w->cs[j] + a[j]) / p.c;          /* d ht per m of de_x */
          double complex dpt = dp[j] / w->ps;                   /* d pt per m of de_x */
          e += tq[k] * dpt + (Dq[k] + (k == 1 ? s : 0)) * dh;
          ref = fmax(ref, cabs(tq[k] * dpt));
        }
        res = fmax(res, cabs(e));
      }
      check_close("dynamics HS: perturbed Reynolds residual by complex FFT (rel.)", res / ref, 0, 0,
                  1e-10, "the linearised equations applied independently of the dense assembly");
      fftw_destroy_plan(fw); fftw_destroy_plan(bw); fftw_free(a); fftw_free(b);
      free(dp); free(lam); free(lamJ);
      double Osm = 1e-3 * fabs(p.omega_J);
      vehl_coefficients cs;
      vehl_dynamics_coefficients(w, &Osm, 1, &cs);
      double e2 = 0;
      for (int j = 0; j < 4; j++) e2 = fmax(e2, fabs(cs.C[j] - c[0].C[j]));
      check_close("dynamics HS: C(0) (dZ/dOmega by the same LU) vs C at Omega = 1e-3 |w_J|",
                  e2 / kmax(c[0].C), 0, 0, 1e-5, "Z analytic in Omega: C(Omega) = C(0) + O(Omega^2)");
      /* the derivative solve against a central difference of two independent solves */
      const double dO = 1e-6 * fabs(p.omega_J);
      double complex Zp[4], Zm[4];
      vehl_dynamics_impedance(w, dO, Zp);
      vehl_dynamics_impedance(w, -dO, Zm);
      double e3 = 0;
      for (int j = 0; j < 4; j++) e3 = fmax(e3, fabs(cimag(Zp[j] - Zm[j]) / (2 * dO) - c[0].C[j]));
      check_close("dynamics HS: C(0) by the LU derivative vs (Im Z(+d) - Im Z(-d)) / 2d, d = 1e-6 |w_J|",
                  e3 / kmax(c[0].C), 0, 0, 1e-9, "two independent solves; O(d^2) + round-off / d ~ 1e-10");
    }
    vehl_result_free(r);
    vehl_workspace_free(w);
  }

  /* 1b. a liner bonded in a rigid housing (issue 15; t/R_B = 0.05, the grid resolves the layer:
     N >= 2 pi R_B / t): K(0) from the shifted liner eigenvalues vs finite differences */
  {
    const size_t N = 256;
    vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
    p.liner_thickness = 0.05 * p.R_B;
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    int st = vehl_solve(w, &p, &o, r);
    vehl_coefficients c0;
    const double Om0 = 0;
    if (st == 0) st = vehl_dynamics_coefficients(w, &Om0, 1, &c0);
    check_true("dynamics HS liner t/R_B = 0.05: steady state and coefficients", st == 0,
               "status %d: %s", st, vehl_last_error());
    if (st == 0) check_fd_stiffness("HS liner t/R_B = 0.05", w, &c0);
    vehl_result_free(r);
    vehl_workspace_free(w);
  }
  /* the liner on a GMRES grid (N = 512): K, C at Omega = 0 (the packed real pair, the eigenvalues'
     derivative by differences: no written-out liner kernel) and omega_J against the dense LU */
  {
    const size_t N = 512;
    vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
    p.liner_thickness = 0.05 * p.R_B;
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    int st = vehl_solve(w, &p, &o, r);
    const double Om[2] = {0, p.omega_J};
    vehl_coefficients ck[2], cd[2];
    if (st == 0) st = vehl_dynamics_coefficients(w, Om, 2, ck);
    vehl_solver_krylov(w, 0);
    if (st == 0) st = vehl_dynamics_coefficients(w, Om, 2, cd);
    double e = 0;
    for (int k = 0; k < 2 && st == 0; k++) e = fmax(e, coef_dev(&ck[k], &cd[k]));
    check_true("dynamics HS liner N = 512: GMRES and dense solves", st == 0, "status %d: %s", st,
               vehl_last_error());
    check_close("dynamics HS liner N = 512: GMRES vs dense LU, Omega = 0, omega_J (rel.)", e, 0, 0,
                1e-9, "the same system solved directly (zgetrf); GMRES relative residual 1e-11");
    vehl_result_free(r);
    vehl_workspace_free(w);
  }

  /* 2. rigid, full Sommerfeld: closed form */
  {
    const size_t N = 512;
    vehl_params p = vehl_params_default();
    p.bearing = vehl_material_rigid();
    p.journal = vehl_material_rigid();
    p.cavitation = VEHL_CAV_NONE;
    p.prescribe_e = 1;
    const double eps = 0.6, phi = -1.2;
    p.ex = eps * p.c * cos(phi);
    p.ey = eps * p.c * sin(phi);
    p.N = N;
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    int st = vehl_solve(w, &p, &o, r);
    const double weff = 2 * fabs(r->u_bar) / p.R_B;
    double Kc[4], Cc[4], W;
    sommerfeld_coefficients(p.eta, p.R_B, p.c, weff, eps, Kc, Cc, &W);
    double Om[2] = {0, 0.37 * weff};
    vehl_coefficients c[2];
    st |= vehl_dynamics_coefficients(w, Om, 2, c);
    check_true("dynamics rigid full Sommerfeld: solved", st == 0, "status %d", st);
    check_close("rigid full Sommerfeld: steady load |F|", hypot(r->Fp[0], r->Fp[1]), W, 1e-4, 0,
                "closed form W = A omega_eff f(eps) (long bearing)");
    double trK, dK, trKc, dKc, trC, dC, trCc, dCc;
    invariants(c[1].K, &trK, &dK); invariants(Kc, &trKc, &dKc);
    invariants(c[1].C, &trC, &dC); invariants(Cc, &trCc, &dCc);
    check_close("rigid full Sommerfeld: trace K / max|K|", trK / kmax(Kc), 0, 0, 1e-4,
                "closed form K_rr = K_tt = 0 (MODEL.md s. 7)");
    check_close("rigid full Sommerfeld: det K", dK, dKc, 1e-4, 0, "closed form -K_rt K_tr");
    check_close("rigid full Sommerfeld: trace C", trC, trCc, 1e-4, 0, "closed form C_rr + C_tt");
    check_close("rigid full Sommerfeld: det C", dC, dCc, 1e-4, 0, "closed form C_rr C_tt");
    /* in the frame of the line of centres (r along O O', t normal): the cross-coupled stiffness
       over the direct tangential damping is omega_eff / 2 (the "omega - 2 phi_dot" of the
       tangential force), the direct stiffnesses and the cross damping vanish */
    const double er[2] = {cos(phi), sin(phi)}, et[2] = {-sin(phi), cos(phi)};
#define PROJ(M, a, b) (a[0] * (M[0] * b[0] + M[1] * b[1]) + a[1] * (M[2] * b[0] + M[3] * b[1]))
    const double Krt = PROJ(c[1].K, er, et), Ctt = PROJ(c[1].C, et, et);
    const double Krr = PROJ(c[1].K, er, er), Crt = PROJ(c[1].C, er, et);
    check_close("rigid full Sommerfeld: |K_rt| / (C_tt omega_eff) (whirl ratio, isotropic form)",
                fabs(Krt) / (Ctt * weff), 0.5, 0, 1e-4, "closed form: exactly 1/2 (MODEL.md s. 7)");
    check_close("rigid full Sommerfeld: K_rr / max|K|, C_rt / max|C|", fmax(fabs(Krr) / kmax(Kc), fabs(Crt) / kmax(Cc)),
                0, 0, 1e-4, "closed form: 0");
    /* Lund's whirl ratio of the anisotropic bearing: K_eq = 0 (unstable for any rotor mass) and
       gamma^2 = det K / (det C omega^2) = f'(eps) (1 - eps^2)^{3/2} / 2, which tends to 1/4 as
       eps -> 0 only */
    double Keq, gam, wth;
    int sl = vehl_dynamics_lund(&c[1], weff, 1.0, &Keq, &gam, &wth);
    const double s3 = pow(1 - eps * eps, 1.5);
    const double f = eps / ((2 + eps * eps) * sqrt(1 - eps * eps));
    check_close("rigid full Sommerfeld: Lund's whirl frequency ratio gamma", gam,
                sqrt(dKc / dCc) / weff, 1e-4, 0, "closed form sqrt(det K / det C) / omega_eff");
    check_close("rigid full Sommerfeld: Lund's K_eq / max|K|", Keq / kmax(Kc), 0, 0, 1e-4,
                "closed form: 0 (the full-Sommerfeld bearing is unstable at any speed)");
    check_true("rigid full Sommerfeld: Lund: unstable at every rotor mass (threshold ~ 0)",
               sl == VEHL_SUCCESS && wth < 1e-2 * weff, "status %d, omega_th = %g rad/s (omega_eff "
               "%g), gamma^2 = %.6f, f' (1 - eps^2)^1.5 / 2 = %.6f", sl, wth, weff, gam * gam,
               0.5 * s3 * (-Kc[2] * p.c * f / W) /* f' from K_tr = -(W/c) f'/f */);
    double e = 0;
    for (int j = 0; j < 4; j++) e = fmax(e, fabs(c[1].C[j] - c[0].C[j]));
    check_close("rigid: C(Omega) independent of Omega (Z = K + i Omega C exactly)", e / kmax(c[0].C),
                0, 0, 1e-9, "rigid bodies: the perturbed system is linear in Omega");
    vehl_result_free(r);
    vehl_workspace_free(w);
  }

  /* 3. rigid, Reynolds cavitation: stiffness vs steady FD, damping vs quasi-static squeeze FD */
  {
    const size_t N = 512;
    vehl_params p = vehl_params_default();
    p.bearing = vehl_material_rigid();
    p.journal = vehl_material_rigid();
    p.prescribe_e = 1;
    p.ex = 0.31 * p.c;
    p.ey = -0.42 * p.c;
    p.N = N;
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    int st = vehl_solve(w, &p, &o, r);
    double Om = 0;
    vehl_coefficients c0;
    st |= vehl_dynamics_coefficients(w, &Om, 1, &c0);
    check_true("dynamics rigid Reynolds: solved", st == 0, "status %d", st);
    check_fd_stiffness("rigid Reynolds", w, &c0);
    double *src = malloc(N * sizeof(double)), *pp = malloc(N * sizeof(double));
    double *wk = malloc(VEHL_REYNOLDS_WORK(N) * sizeof(double));
    int *act = malloc(N * sizeof(int));
    const double de = 1e-9 * p.c / fabs(w->ubar) * p.R_B; /* a small squeeze velocity [m/s] */
    double Cfd[4];
    for (int b = 0; b < 2; b++) {
      double F[2][2];
      for (int sgn = 0; sgn < 2; sgn++) {
        const double v = sgn ? -de : de;
        for (size_t i = 0; i < N; i++) /* (R_B dth/|u_bar|) d ht/dt, d ht/dt = -(v . n)/c */
          src[i] = p.R_B * w->dth / fabs(w->ubar) * -(b == 0 ? v * w->cs[i] : v * w->sn[i]) / p.c;
        for (size_t i = 0; i < N; i++) act[i] = 0;
        act[w->rey.supply] = 1;
        vehl_reynolds_lcp_source(&w->rey, w->h, src, act, pp, wk);
        F[sgn][0] = F[sgn][1] = 0;
        for (size_t i = 0; i < N; i++) {
          F[sgn][0] -= w->ps * pp[i] * w->cs[i] * p.R_B * w->dth;
          F[sgn][1] -= w->ps * pp[i] * w->sn[i] * p.R_B * w->dth;
        }
      }
      Cfd[0 + b] = -(F[0][0] - F[1][0]) / (2 * de);
      Cfd[2 + b] = -(F[0][1] - F[1][1]) / (2 * de);
    }
    double e = 0;
    for (int j = 0; j < 4; j++) e = fmax(e, fabs(c0.C[j] - Cfd[j]));
    check_close("rigid Reynolds: C vs finite differences of quasi-static squeeze solutions",
                e / kmax(Cfd), 0, 0, 1e-6, "fixed-film LCP with the squeeze source, +-de");
    free(src); free(pp); free(wk); free(act);
    vehl_result_free(r);
    vehl_workspace_free(w);
  }

  /* 6. GMRES grids (N >= 128) against the dense complex LU, same state: N = 128 (preconditioned
     by the grid's own steady LU: its steady Newton steps are dense) and N = 256, 512, 1024 (the
     two-grid cycle on the 128-arc level's LU) */
  for (size_t N = 128; N <= 1024; N *= 2) {
    vehl_params p = vehl_params_paper(VEHL_PAIR_SS, 2.2e-3, 0.2, -0.4, N);
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    int st = vehl_solve(w, &p, &o, r);
    const double Om[3] = {0, p.omega_J, -2 * p.omega_J};
    vehl_coefficients ck[3], cd[3], ca[3];
    st |= vehl_dynamics_coefficients(w, Om, 3, ck);
    /* the fallback preconditioner (the per-frequency aggregate LU): the steady LU hidden */
    vehl_workspace *L = w->pc && w->pc != w && w->pc->N < N ? w->pc : w;
    const size_t lm = L->last_m;
    L->last_m = 0;
    st |= vehl_dynamics_coefficients(w, Om, 3, ca);
    L->last_m = lm;
    vehl_solver_krylov(w, 0);
    st |= vehl_dynamics_coefficients(w, Om, 3, cd);
    vehl_solver_krylov(w, 1);
    double e = 0, ea = 0;
    for (int k = 0; k < 3; k++) {
      e = fmax(e, coef_dev(&ck[k], &cd[k]));
      ea = fmax(ea, coef_dev(&ca[k], &cd[k]));
    }
    char nm[128];
    snprintf(nm, sizeof nm, "dynamics N = %zu: GMRES and dense solves", N);
    check_true(nm, st == 0, "status %d", st);
    snprintf(nm, sizeof nm, "dynamics SS N = %zu: GMRES vs dense LU, Omega = 0, omega_J, -2 omega_J (rel.)", N);
    check_close(nm, e, 0, 0, 1e-9, "the same system solved directly (zgetrf); GMRES relative residual 1e-11");
    snprintf(nm, sizeof nm, "dynamics SS N = %zu: GMRES, fallback preconditioner (no steady LU), vs dense LU", N);
    check_close(nm, ea, 0, 0, 1e-9, "the same system solved directly (zgetrf); GMRES relative residual 1e-11");
    /* a dense fallback (GMRES not converged) would reproduce the dense answers bit for bit */
    snprintf(nm, sizeof nm, "dynamics SS N = %zu: the fallback's answers are GMRES's", N);
    check_true(nm, ea > 0, "max deviation from the dense LU %.2e (0: the dense fallback ran)", ea);
    vehl_result_free(r);
    vehl_workspace_free(w);
  }

  /* 7. N = 16384, HS, the Fig. 3 point: GMRES at its round-off floor against the dense LU */
  {
    const size_t N = 16384;
    vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    int st = vehl_solve(w, &p, &o, r);
    double complex Z[4] = {0, 0, 0, 0};
    if (!st) st = vehl_dynamics_impedance(w, p.omega_J, Z);
    const double rres = vehl_dynamics_residual(w);
    check_true("dynamics N = 16384: GMRES converged (no dense fallback)", st == 0 && rres > 0,
               "status %d, relative residual %.2e", st, rres);
    check_true("dynamics N = 16384: GMRES relative residual at most 1e-7 (the floor's limit)",
               rres <= 1e-7, "%.2e (tolerance 1e-11; measured 4.6-5.0e-10, the products' round-off "
               "floor)", rres);
    /* the dense LU (zgetrf, 9.8e3 arcs, 60 s), revision c288c90: Re, Im Z_xx, Re Z_yy, Im Z_xy */
    const double ref[4] = {2.8635782762e+05, -1.0308854664e+05, 8.7969787228e+05, 4.1285050637e+04};
    const double got[4] = {creal(Z[0]), cimag(Z[0]), creal(Z[3]), cimag(Z[1])};
    double e = 0;
    for (int j = 0; j < 4; j++) e = fmax(e, fabs(got[j] - ref[j]) / ref[2]);
    check_close("dynamics N = 16384: impedance vs the dense LU (rel. to max |Z|)", e, 0, 0, 1e-8,
                "independent solution: dense zgetrf of the same system (frozen, 11 digits)");
    vehl_coefficients c0;
    const double zero = 0;
    st = vehl_dynamics_coefficients(w, &zero, 1, &c0);
    check_true("dynamics N = 16384: K(0), C(0) (the derivative solve too) converged", st == 0,
               "status %d, relative residual %.2e", st, vehl_dynamics_residual(w));
    vehl_result_free(r);
    vehl_workspace_free(w);
  }

  /* 8. the tolerance: SS, N = 1024, Omega = omega_J */
  {
    const size_t N = 1024;
    vehl_params p = vehl_params_paper(VEHL_PAIR_SS, 2.2e-3, 0.2, -0.4, N);
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    int st = vehl_solve(w, &p, &o, r);
    const double badv[4] = {0, 2e-3, NAN, 1e-13};
    int refused = 0;
    for (int j = 0; j < 4; j++) refused += vehl_dynamics_set_tolerance(w, badv[j]) == VEHL_EINVAL;
    vehl_clear_error();
    check_true("dynamics tolerance: 0, 2e-3, nan, 1e-13 refused (range [1e-12, 1e-3])",
               refused == 4 && w->dyn_rtol == 0, "%d of 4 refused, tolerance kept %g", refused,
               w->dyn_rtol);
    double complex Z0[4], Z1[4];
    size_t i0 = 0, i1 = 0;
    st |= vehl_dyn_impedance_its(w, p.omega_J, Z0, &i0);
    const double r0 = vehl_dynamics_residual(w);
    st |= vehl_dynamics_set_tolerance(w, 1e-6);
    st |= vehl_dyn_impedance_its(w, p.omega_J, Z1, &i1);
    const double r1 = vehl_dynamics_residual(w);
    double m = 0, d = 0;
    for (int j = 0; j < 4; j++) { m = fmax(m, cabs(Z0[j])); d = fmax(d, cabs(Z1[j] - Z0[j])); }
    check_true("dynamics tolerance 1e-6 vs 1e-11: solved, fewer iterations, residual <= 1e-5",
               st == 0 && i1 < i0 && r1 <= 1e-5 && r0 <= 1e-10,
               "status %d, iterations %zu vs %zu, residuals %.2e vs %.2e", st, i1, i0, r1, r0);
    check_close("dynamics tolerance 1e-6: impedance vs 1e-11's (rel. to max |Z|)", d / m, 0, 0,
                5e-7, "the same system at the default tolerance; bound 0.5 rtol (bench-dynamics: 0.003-0.39)");
    vehl_result_free(r);
    vehl_workspace_free(w);
  }

  /* 8b. the damping at a user tolerance, just above the increment's range (0.05 omega_eff):
     C = Im Z / Omega is a share |Omega| / omega_eff of Z, so a direct solve to rtol left C an
     error of about 5 rtol omega_eff / |Omega| (measured before the fix: 115 rtol at SS, N = 256,
     Omega = 0.0101 rad/s, rtol 1e-6; HS 8 rtol at 0.5 omega_eff). Now the solve's tolerance is
     tightened below 4 omega_eff: C within 1.4 rtol of max |C| (measured over HS, SH, SS, N = 256,
     512, rtol 1e-3 .. 1e-6, Omega = 0.002 .. 2 rad/s); the bound here 3 rtol. */
  {
    const size_t N = 256;
    const vehl_pairing pr[2] = {VEHL_PAIR_SS, VEHL_PAIR_HS};
    double worst = 0;
    int st = 0;
    for (int q = 0; q < 2; q++) {
      vehl_params p = vehl_params_paper(pr[q], 2.2e-3, 0.2, -0.4, N);
      vehl_workspace *w = vehl_workspace_alloc(N);
      vehl_result *r = vehl_result_alloc(N);
      st |= vehl_solve(w, &p, &o, r);
      const double weff = 2 * fabs(w->ubar) / p.R_B;
      const double Om[4] = {0.0505 * weff, 0.1 * weff, 0.5 * weff, 2 * weff};
      vehl_coefficients c0[4], c1[4];
      st |= vehl_dynamics_coefficients(w, Om, 4, c0);
      st |= vehl_dynamics_set_tolerance(w, 1e-6);
      st |= vehl_dynamics_coefficients(w, Om, 4, c1);
      for (int k = 0; k < 4; k++) {
        double m = 0, d = 0;
        for (int j = 0; j < 4; j++) { m = fmax(m, fabs(c0[k].C[j])); d = fmax(d, fabs(c1[k].C[j] - c0[k].C[j])); }
        worst = fmax(worst, d / m);
      }
      vehl_result_free(r);
      vehl_workspace_free(w);
    }
    check_true("dynamics tolerance 1e-6, Omega = 0.05 .. 2 omega_eff: solved", st == 0,
               "status %d", st);
    check_close("dynamics tolerance 1e-6: C vs 1e-11's at small frequencies (rel. to max |C|)",
                worst, 0, 0, 3e-6, "the same system at the default tolerance; SS and HS, N = 256; "
                "bound 3 rtol (measured 1.4; 115 before the tolerance was tightened)");
  }

  /* 9. the compliance eigenvalues' Omega-derivative (the damping at Omega = 0 on GMRES grids),
     differentiated term by term, against a Richardson-extrapolated central difference of the
     values: SS at the Fig. 3 point (both bodies rotate), N = 512, Omega = 0 and omega_J, exact
     and truncated history; a liner (no written-out kernel) reports that the caller differences */
  {
    const size_t N = 512;
    double worst = 0, conv = 0;
    int st = 0, done_all = 1;
    double complex *l = malloc(6 * N * sizeof *l), *t = l + 5 * N;
    for (int hist = 0; hist < 2; hist++)
      for (int k = 0; k < 2; k++) {
        vehl_params p = vehl_params_paper(VEHL_PAIR_SS, 2.2e-3, 0.2, -0.4, N);
        p.bearing.history = p.journal.history = hist ? VEHL_HISTORY_TRUNCATED : VEHL_HISTORY_EXACT;
        const double Om = k ? p.omega_J : 0, h = 1e-3 * fabs(p.omega_J);
        int done = 0;
        st |= vehl_dyn_film_deigenvalues(&p, N, Om, l, t, &done);
        done_all &= done;
        double complex *D[2] = {l + N, l + 2 * N}; /* central differences at h, h/2 */
        for (int r = 0; r < 2; r++) {
          const double hr = r ? h / 2 : h;
          st |= vehl_dyn_film_eigenvalues(&p, N, Om + hr, l + 3 * N, t);
          st |= vehl_dyn_film_eigenvalues(&p, N, Om - hr, l + 4 * N, t);
          for (size_t m = 0; m < N; m++) D[r][m] = (l[3 * N + m] - l[4 * N + m]) / (2 * hr);
        }
        double mx = 0, e = 0, c = 0;
        for (size_t m = 0; m < N; m++) mx = fmax(mx, cabs(l[m]));
        for (size_t m = 0; m < N; m++) {
          const double complex rich = (4 * D[1][m] - D[0][m]) / 3;
          e = fmax(e, cabs(l[m] - rich));
          c = fmax(c, cabs(D[1][m] - D[0][m])); /* the differences' own step dependence */
        }
        worst = fmax(worst, mx > 0 ? e / mx : INFINITY);
        conv = fmax(conv, mx > 0 ? c / mx : INFINITY);
      }
    check_true("dynamics d lambda/d Omega: differentiated terms used (SS, N = 512)",
               st == 0 && done_all, "status %d, written-out path %d", st, done_all);
    char src[160];
    snprintf(src, sizeof src, "(4 D(h/2) - D(h))/3, h = 1e-3 |omega_J|; D(h) and D(h/2) differ by "
             "%.1e: the differences resolve the derivative", conv);
    /* measured 1.1e-12: the differences' round-off */
    check_close("dynamics d lambda/d Omega vs Richardson differences (rel. to max |d lambda|)",
                worst, 0, 0, 1e-10, src);
    vehl_params pl = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
    pl.liner_thickness = 0.05 * pl.R_B;
    int done = 1;
    st = vehl_dyn_film_deigenvalues(&pl, N, 0, l, t, &done);
    check_true("dynamics d lambda/d Omega: a liner falls back to differences", st == 0 && !done,
               "status %d, done %d", st, done);
    free(l);
  }

  /* 9b. a body that does not rotate: its eigenvalues at Omega are Jhat(Omega) times those of a
     unit compliance, kept by the workspace (vehl_dyn_film_eigenvalues_kept), against the
     interpolant of every body (vehl_dyn_film_eigenvalues): HS and SS with the bearing at rest,
     N = 512, Omega = 0, omega_J, 3 omega_J, both history laws, values and Omega-derivatives; then
     the bearing's nu and radius changed under the same cache (the kept values must follow) */
  {
    const size_t N = 512;
    double worst = 0;
    int st = 0, unit_used = 0;
    double complex *l = malloc(3 * N * sizeof *l), *t = l + 2 * N;
    struct vehl_dyn_eigc *kc = NULL;
    for (int q = 0; q < 2; q++)
      for (int hist = 0; hist < 2; hist++)
        for (int chg = 0; chg < 3; chg++)
          for (int k = 0; k < 3; k++)
            for (int der = 0; der < 2; der++) {
              vehl_params p = vehl_params_paper(q ? VEHL_PAIR_SS : VEHL_PAIR_HS, 2.2e-3, 0.2,
                                                -0.4, N);
              p.omega_B = 0;
              p.bearing.history = p.journal.history = hist ? VEHL_HISTORY_TRUNCATED
                                                           : VEHL_HISTORY_EXACT;
              if (chg >= 1) p.bearing.nu = 0.3;
              if (chg == 2) p.R_B *= 1.1, p.c *= 1.1;
              const double Om = k * fabs(p.omega_J) * (k == 2 ? 1.5 : 1.0);
              int d1 = 1, d2 = 1;
              if (der) {
                st |= vehl_dyn_film_deigenvalues(&p, N, Om, l, t, &d1);
                st |= vehl_dyn_film_deigenvalues_kept(&kc, &p, N, Om, l + N, t, &d2);
              } else {
                st |= vehl_dyn_film_eigenvalues(&p, N, Om, l, t);
                st |= vehl_dyn_film_eigenvalues_kept(&kc, &p, N, Om, l + N, t);
              }
              st |= !d1 || !d2;
              double mx = 0, e = 0;
              for (size_t m = 0; m < N; m++) {
                mx = fmax(mx, cabs(l[m]));
                e = fmax(e, cabs(l[m] - l[N + m]));
              }
              unit_used |= e > 0; /* the two paths round differently */
              worst = fmax(worst, mx > 0 ? e / mx : INFINITY);
            }
    vehl_dyn_eigc_free(kc);
    free(l);
    check_true("dynamics eigenvalues of a body at rest: kept unit eigenvalues used (HS, SS)",
               st == 0 && unit_used, "status %d, paths differ %d", st, unit_used);
    /* measured 2.4e-16 */
    check_close("dynamics eigenvalues of a body at rest: Jhat(Omega) x unit vs the interpolant "
                "(rel. to max |lambda|)", worst, 0, 0, 1e-14,
                "the interpolant of each body at every frequency; nu and R_B changed under one "
                "cache; round-off");
  }

  /* 10. small frequencies: the damping C = Im Z / Omega is a part Omega / omega_eff of Z, so a
     solve to a relative residual leaves it an error of rtol omega_eff / Omega; solved as the
     increment from Omega = 0 it keeps rtol. SS at the Fig. 3 point, GMRES (N = 1024) and the
     dense LU (N = 256, vehl_solver_krylov(w, 0)): K, C at 1e-6 and 1e-4 |omega_J| against K(0), C(0) (their difference O(Omega^2):
     2.0 (Omega / rad/s)^2 of max |C| here, measured 2.0e-4 at 1e-2 rad/s, so 3e-13 and 3.3e-9);
     before the increment, 1.8e-6 at 1e-6 |omega_J|, N = 1024. Too small a frequency (Omega C
     below 1e-8 of |Z|: round-off decides C) is refused. */
  for (size_t N = 256; N <= 1024; N *= 4) {
    vehl_params p = vehl_params_paper(VEHL_PAIR_SS, 2.2e-3, 0.2, -0.4, N);
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    vehl_clear_error();
    int st = vehl_solve(w, &p, &o, r);
    if (N == 256) vehl_solver_krylov(w, 0); /* the dense path (GMRES from N = 128 otherwise) */
    const double wj = fabs(p.omega_J), Om[3] = {0, 1e-6 * wj, 1e-4 * wj};
    vehl_coefficients c[3], c1;
    if (st == 0) st = vehl_dynamics_coefficients(w, Om, 3, c);
    if (st == 0) st = vehl_dynamics_coefficients(w, Om + 1, 1, &c1); /* alone: its own base */
    double e[3] = {0, 0, 0}, e1 = 0;
    for (int k = 1; k < 3 && st == 0; k++) e[k] = coef_dev(&c[k], &c[0]);
    for (int j = 0; j < 4 && st == 0; j++)
      e1 = fmax(e1, fabs(c1.C[j] - c[1].C[j]) / kmax(c[0].C));
    char nm[160];
    snprintf(nm, sizeof nm, "dynamics SS N = %zu: small Omega solved", N);
    check_true(nm, st == 0, "status %d: %s", st, vehl_last_error());
    snprintf(nm, sizeof nm, "dynamics SS N = %zu: K, C at 1e-6 |omega_J| vs K(0), C(0) (rel.)", N);
    check_close(nm, e[1], 0, 0, 1e-9, "the limit Omega -> 0 (C(0) by the derivative solve; "
                "O(Omega^2) 3e-13)");
    snprintf(nm, sizeof nm, "dynamics SS N = %zu: K, C at 1e-4 |omega_J| vs K(0), C(0) (rel.)", N);
    check_close(nm, e[2], 0, 0, 1e-8, "the limit Omega -> 0, O(Omega^2) 3.3e-9 of it");
    snprintf(nm, sizeof nm, "dynamics SS N = %zu: C at 1e-6 |omega_J| alone vs in the sweep", N);
    check_close(nm, e1, 0, 0, 1e-9, "the same increment from its own Omega = 0 solve");
    const double tiny[2] = {1e-300, 1e-12 * wj};
    for (int t = 0; t < 2; t++) {
      vehl_coefficients ct;
      vehl_clear_error();
      int sr = vehl_dynamics_coefficients(w, tiny + t, 1, &ct);
      snprintf(nm, sizeof nm, "dynamics SS N = %zu: Omega = %g rad/s refused (the damping below "
               "round-off)", N, tiny[t]);
      check_true(nm, sr == VEHL_EINVAL && strstr(vehl_last_error(), "too small for the damping"),
                 "status %d: %s", sr, vehl_last_error());
    }
    vehl_result_free(r);
    vehl_workspace_free(w);
  }

  /* 11. frame covariance: the load turned by 90 degrees (N/4 arcs, the supply with it) turns
     the state by the same angle, so K and C must turn as tensors, K' = R K R^T, and Lund's
     whirl frequency and threshold mass, frame invariants, must not change. A property check
     without a reference: the angles of the right-hand sides and of the force (cos, sin of
     theta at each arc), the shifted compliances and the dense and GMRES paths all enter it (N =
     64 dense, 256 GMRES); a reflection of y would pass it (R S = -S R for S = diag(1, -1)),
     which tests 1-3 catch */
  for (int g = 0; g < 2; g++) {
    const size_t N = g ? 256 : 64;
    double dev = 0, dw = 0;
    int st = 0;
    vehl_coefficients cc[2][2];
    vehl_whirl wr[2][2];
    size_t nw[2] = {0, 0};
    for (int t = 0; t < 2; t++) {
      vehl_params p = vehl_params_paper(VEHL_PAIR_SS, 2e-5, 0.2, -0.4, N);
      p.load_angle = t ? 0.0 : -M_PI / 2;
      vehl_workspace *w = vehl_workspace_alloc(N);
      vehl_result *r = vehl_result_alloc(N);
      const double Om[2] = {0, p.omega_J};
      st |= vehl_solve(w, &p, &o, r);
      if (!st) st |= vehl_dynamics_coefficients(w, Om, 2, cc[t]);
      if (!st) st |= vehl_dynamics_whirl(w, p.omega_J, 0, wr[t], 2, &nw[t], NULL);
      vehl_result_free(r);
      vehl_workspace_free(w);
    }
    for (int k = 0; k < 2 && !st; k++) {
      /* R = [0 -1; 1 0]: (R A R^T) = [a11 -a10; -a01 a00] */
      const double *K = cc[0][k].K, *C = cc[0][k].C, *K2 = cc[1][k].K, *C2 = cc[1][k].C;
      const double RK[4] = {K[3], -K[2], -K[1], K[0]}, RC[4] = {C[3], -C[2], -C[1], C[0]};
      double mk = 0, mc = 0, ek = 0, ec = 0;
      for (int j = 0; j < 4; j++) {
        mk = fmax(mk, fabs(K2[j])); mc = fmax(mc, fabs(C2[j]));
        ek = fmax(ek, fabs(RK[j] - K2[j])); ec = fmax(ec, fabs(RC[j] - C2[j]));
      }
      dev = fmax(dev, fmax(ek / mk, ec / mc));
    }
    if (!st && nw[0] == 1 && nw[1] == 1)
      dw = fmax(fabs(wr[0][0].nu - wr[1][0].nu) / wr[1][0].nu,
                fabs(wr[0][0].m_th - wr[1][0].m_th) / wr[1][0].m_th);
    char nm[200];
    snprintf(nm, sizeof nm, "dynamics frame covariance, SS F = 2e-5, N = %zu (%s): K, C at Omega = "
             "0, omega_J with the load turned 90 deg vs R K R^T (rel.)", N, g ? "GMRES" : "dense");
    check_close(nm, st ? INFINITY : dev, 0, 0, 1e-9, "tensors under a rotation of the frame");
    snprintf(nm, sizeof nm, "dynamics frame covariance, N = %zu: Lund's whirl frequency and "
             "threshold mass unchanged (rel.)", N);
    check_close(nm, st || nw[0] != 1 || nw[1] != 1 ? INFINITY : dw, 0, 0, 1e-9,
                "frame invariants (one whirl root each)");
  }

  /* 4. elastic limit: tau -> 0 gives the elastic E_0 body's impedance at every frequency */
  {
    const size_t N = 256;
    vehl_params pe = vehl_params_paper(VEHL_PAIR_EHL, 2.2e-3, 0.2, -0.4, N);
    vehl_params pv = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
    pv.bearing.tau[0] = 1e-9;
    vehl_workspace *we = vehl_workspace_alloc(N), *wv = vehl_workspace_alloc(N);
    vehl_result *re = vehl_result_alloc(N), *rv = vehl_result_alloc(N);
    int st = vehl_solve(we, &pe, &o, re) | vehl_solve(wv, &pv, &o, rv);
    double worst = 0;
    const double Om[3] = {0, 0.4, 2.0};
    for (int k = 0; k < 3 && st == 0; k++) {
      double complex Ze[4], Zv[4];
      st |= vehl_dynamics_impedance(we, Om[k], Ze) | vehl_dynamics_impedance(wv, Om[k], Zv);
      double m = 0, d = 0;
      for (int j = 0; j < 4; j++) { m = fmax(m, cabs(Ze[j])); d = fmax(d, cabs(Ze[j] - Zv[j])); }
      worst = fmax(worst, d / m);
    }
    check_true("dynamics elastic limit: solved", st == 0, "status %d", st);
    check_close("elastic limit: VE (tau = 1e-9 s) impedance vs elastic E_0, Omega = 0, 0.4, 2 rad/s",
                worst, 0, 0, 1e-5, "correspondence principle: Jhat -> 1/E_0 as tau -> 0 (deviation ~ N omega tau)");
    vehl_result_free(re); vehl_result_free(rv);
    vehl_workspace_free(we); vehl_workspace_free(wv);
  }
}
