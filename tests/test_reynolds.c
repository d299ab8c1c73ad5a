/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_reynolds.c: the Reynolds module on its own, on a prescribed film (vehl_reynolds.h)

- Full Sommerfeld on the rigid film `ht = 1 + eps cos(theta - theta_s)` with p = 0 at the film's
  maximum theta_s: the closed form `pt = f(theta)/K`, f = eps sin (2 + eps cos)/((2 + eps^2)(1 + eps
  cos)^2) (Hamrock, Fundamentals of Fluid Film Lubrication, long bearing), and its observed order.
- Reynolds cavitation: the fixed-film LCP equals the coupled semismooth Newton solve of the same
  discrete problem (rigid bodies, prescribed eccentricity): two independent solution paths.
- Mass conservation: the flux is constant over the full film to round-off.
- The fixed-film LCP from any start set (the Newton solver's active-set predictor starts from the
  min-rule set of its state, and vehl_reynolds.c re-eliminates only the rows a sweep changed, a
  joining arc marching the front): 300 random films (three Fourier modes, h >= 0.05, random flow
  direction and supply arc) from random start sets give the set and pressures of the empty start
  (an M-matrix LCP has one solution) and satisfy complementarity to round-off; a perturbed pressure
  fails that test.
- Bad input is refused.
*/
#include "check.h"
#include "vehl.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double sommerfeld_error(size_t N, double eps, double *qdev)
{
  const double K = 0.37; /* any positive K: pt = f/K */
  const size_t s = N / 3;
  vehl_reynolds R = {N, 2 * M_PI / N, K, 1.0, s, VEHL_CAV_NONE, 1, 0.0};
  double *h = calloc(N, sizeof(double)), *p = malloc(N * sizeof(double));
  double *w = malloc(VEHL_REYNOLDS_WORK(N) * sizeof(double));
  int *act = malloc(N * sizeof(int));
  if (!h || !p || !w || !act) { free(h); free(p); free(w); free(act); *qdev = NAN; return NAN; }
  const double ths = (s + 0.5) * R.dth;
  for (size_t i = 0; i < N; i++) h[i] = 1 + eps * cos((i + 0.5) * R.dth - ths);
  vehl_reynolds_solve(&R, h, p, act, w);
  double err = 0, pmax = 0;
  for (size_t i = 0; i < N; i++) {
    double t = (i + 0.5) * R.dth - ths, c = cos(t);
    double f = eps * sin(t) * (2 + eps * c) / ((2 + eps * eps) * (1 + eps * c) * (1 + eps * c)) / K;
    err = fmax(err, fabs(p[i] - f));
    pmax = fmax(pmax, fabs(f));
  }
  /* flux at every arc end: constant (full film everywhere, no cavitation) */
  double qmin = INFINITY, qmax = -INFINITY;
  for (size_t i = 0; i < N; i++) {
    size_t ip = (i + 1) % N;
    double hf = 0.5 * (h[i] + h[ip]), q = -K * hf * hf * hf * (p[ip] - p[i]) / R.dth + hf;
    qmin = fmin(qmin, q);
    qmax = fmax(qmax, q);
  }
  *qdev = (qmax - qmin) / fabs(qmax);
  free(h); free(p); free(w); free(act);
  return err / pmax;
}

static double urand(unsigned long long *s)
{
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*s >> 11) / 9007199254740992.0;
}

static void lcp_random(void)
{
  const size_t Ns[3] = {64, 257, 1024};
  unsigned long long seed = 20261219;
  double worst_dp = 0, worst_res = 0, neg_res = INFINITY;
  size_t set_diff = 0, unconverged = 0, cases = 0, cav = 0;
  for (int a = 0; a < 3; a++) {
    const size_t N = Ns[a];
    double *h = malloc(N * sizeof(double)), *p0 = malloc(N * sizeof(double));
    double *p1 = malloc(N * sizeof(double)), *phi = malloc(N * sizeof(double));
    double *wk = malloc(VEHL_REYNOLDS_WORK(N) * sizeof(double));
    int *a0 = malloc(N * sizeof(int)), *a1 = malloc(N * sizeof(int));
    if (!h || !p0 || !p1 || !phi || !wk || !a0 || !a1) {
      check_true("LCP from random start sets: allocation", 0, "out of memory");
      free(h); free(p0); free(p1); free(phi); free(wk); free(a0); free(a1);
      return;
    }
    for (int k = 0; k < 100; k++, cases++) {
      const double sg = urand(&seed) < 0.5 ? -1.0 : 1.0;
      const size_t sup = (size_t)(urand(&seed) * N) % N;
      vehl_reynolds R = {N, 2 * M_PI / N, sg * (0.05 + urand(&seed)), sg, sup, VEHL_CAV_REYNOLDS,
                         1, 0.0};
      double amp[3], ph[3], tot = 0;
      for (int m = 0; m < 3; m++) { amp[m] = urand(&seed); ph[m] = 2 * M_PI * urand(&seed); tot += amp[m]; }
      const double scale = 0.95 * urand(&seed) / tot; /* h >= 0.05 */
      for (size_t i = 0; i < N; i++) {
        const double t = (i + 0.5) * R.dth;
        h[i] = 1 + scale * (amp[0] * cos(t - ph[0]) + amp[1] * cos(2 * t - ph[1]) +
                            amp[2] * cos(5 * t - ph[2]));
      }
      for (size_t i = 0; i < N; i++) { a0[i] = 0; a1[i] = urand(&seed) < 0.5; }
      a0[sup] = a1[sup] = 1;
      const size_t s0 = vehl_reynolds_lcp(&R, h, a0, p0, wk);
      const size_t s1 = vehl_reynolds_lcp(&R, h, a1, p1, wk);
      if (s0 > 4 * N || s1 > 4 * N) unconverged++;
      double pm = 0, dp = 0;
      for (size_t i = 0; i < N; i++) {
        pm = fmax(pm, fabs(p0[i]));
        dp = fmax(dp, fabs(p0[i] - p1[i]));
        if (i != sup && a0[i] != a1[i]) { set_diff++; break; }
      }
      for (size_t i = 0; i < N; i++) cav += a0[i] && i != sup;
      worst_dp = fmax(worst_dp, dp / pm);
      worst_res = fmax(worst_res, vehl_reynolds_residual(&R, h, p1, NULL, NULL, phi) / pm);
      /* negative: one pressurised arc off by 1e-6 of p_max */
      size_t imax = 0;
      for (size_t i = 0; i < N; i++) if (p1[i] > p1[imax]) imax = i;
      p1[imax] += 1e-6 * pm;
      neg_res = fmin(neg_res, vehl_reynolds_residual(&R, h, p1, NULL, NULL, phi) / pm);
    }
    free(h); free(p0); free(p1); free(phi); free(wk); free(a0); free(a1);
  }
  check_true("LCP from random start sets: every solve ends within its 4N sweeps, and films "
             "cavitate", unconverged == 0 && cav > 0, "%zu of %zu not converged, %zu cavitated "
             "arcs in all", unconverged, 2 * cases, cav);
  check_true("LCP from random start sets: the same cavitated set as from the empty start",
             set_diff == 0, "%zu of %zu films end on another set", set_diff, cases);
  /* the two starts end on the same set but eliminate in other orders: round-off of tridiagonal
     systems whose conductances span (1.95/0.05)^3 = 6e4 (measured 8.5e-13; tol 1e-11) */
  check_close("LCP from random start sets: max |p - p(empty start)| / p_max", worst_dp, 0, 0,
              1e-11, "the unique solution of the M-matrix LCP; 300 random films, N = 64, 257, 1024");
  check_close("LCP from random start sets: complementarity residual / p_max", worst_res, 0, 0,
              1e-12, "exact solution of the discrete problem (round-off)");
  check_true("LCP from random start sets (negative): a pressure off by 1e-6 p_max fails the "
             "complementarity test", neg_res > 1e-12, "smallest residual / p_max %.2e", neg_res);
}

void test_reynolds(void)
{
  lcp_random();
  /* 1. full Sommerfeld closed form, second order */
  double q1, q2;
  double e1 = sommerfeld_error(256, 0.6, &q1), e2 = sommerfeld_error(512, 0.6, &q2);
  check_close("Reynolds alone, full Sommerfeld eps = 0.6, N = 512: max |p - closed form| / max p",
              e2, 0, 0, 5e-4, "closed form (long bearing, Sommerfeld); 2nd-order scheme");
  check_close("Reynolds alone, full Sommerfeld: observed order (N = 256 -> 512)", log2(e1 / e2), 2.0,
              0, 0.15, "finite volumes with face-averaged film: 2");
  check_close("Reynolds alone, full Sommerfeld: flux spread / flux", q2, 0, 0, 1e-12,
              "mass conservation (exact for the discrete scheme)");

  /* 2. Reynolds cavitation: LCP on the film of a prescribed eccentricity vs the coupled Newton */
  const size_t N = 512;
  vehl_params par = vehl_params_default();
  par.bearing = vehl_material_rigid();
  par.journal = vehl_material_rigid();
  par.prescribe_e = 1;
  par.ex = 0.31 * par.c;
  par.ey = -0.52 * par.c;
  par.N = N;
  vehl_solver_opts o = vehl_solver_opts_default();
  o.tol = 1e-12;
  vehl_workspace *ws = vehl_workspace_alloc(N);
  vehl_result *res = vehl_result_alloc(N);
  int st = vehl_solve(ws, &par, &o, res);
  check_true("coupled Newton solve of the rigid prescribed-eccentricity case", st == 0,
             "status %d", st);
  const double RJ = par.R_B - par.c, ubar = 0.5 * (par.omega_B * par.R_B + par.omega_J * RJ);
  const double ps = 2.385e5; /* any pressure scale: the fixed-film problem is linear in p/p_s */
  double ths = atan2(par.ey, par.ex) + M_PI;
  ths = fmod(ths, 2 * M_PI);
  if (ths < 0) ths += 2 * M_PI;
  size_t sup = (size_t)floor(ths / (2 * M_PI / N)) % N;
  vehl_reynolds R = vehl_reynolds_make(N, par.c, par.R_B, par.eta, ubar, ps, sup, VEHL_CAV_REYNOLDS);
  double *h = malloc(N * sizeof(double)), *p = malloc(N * sizeof(double));
  double *wk = malloc(VEHL_REYNOLDS_WORK(N) * sizeof(double));
  int *act = malloc(N * sizeof(int));
  if (!h || !p || !wk || !act) {
    check_true("Reynolds alone: allocation", 0, "out of memory");
    free(h); free(p); free(wk); free(act); vehl_result_free(res); vehl_workspace_free(ws);
    return;
  }
  for (size_t i = 0; i < N; i++) {
    double t = (i + 0.5) * R.dth;
    h[i] = 1 - par.ex / par.c * cos(t) - par.ey / par.c * sin(t);
  }
  st = vehl_reynolds_solve(&R, h, p, act, wk);
  double err = 0, pm = 0;
  size_t ncav = 0;
  double pmin = INFINITY;
  for (size_t i = 0; i < N; i++) {
    pmin = fmin(pmin, p[i]);
    err = fmax(err, fabs(p[i] * ps - res->p[i]));
    pm = fmax(pm, res->p[i]);
    ncav += act[i];
  }
  check_close("Reynolds alone (fixed-film LCP) vs coupled semismooth Newton: max |dp| / p_max", err / pm,
              0, 0, 1e-9, "the same discrete problem by two methods");
  check_true("Reynolds alone: a cavitated zone exists and p >= 0", ncav > N / 4 && ncav < N &&
             pmin >= 0, "%zu of %zu arcs cavitated, min p/p_s = %g", ncav, N, pmin);
  double phi[512];
  double rinf = vehl_reynolds_residual(&R, h, p, NULL, NULL, phi);
  check_close("Reynolds alone: complementarity residual of the LCP solution", rinf, 0, 0, 1e-12,
              "exact solution of the discrete problem");

  /* 3. bad input */
  h[7] = -1e-3;
  vehl_error_handler_t *old = vehl_set_error_handler(NULL);
  st = vehl_reynolds_solve(&R, h, p, act, wk);
  check_true("Reynolds alone: a negative film is refused with EINVAL naming h[7]",
             st == VEHL_EINVAL && strstr(vehl_last_error(), "h[7]") != NULL, "status %d: %s", st,
             vehl_last_error());
  vehl_set_error_handler(old);
  free(h); free(p); free(wk); free(act);
  vehl_result_free(res);
  vehl_workspace_free(ws);
}
