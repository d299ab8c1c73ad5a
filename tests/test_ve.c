/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_ve.c: viscoelastic steady state, the three pairings and the paper's statements

Power balance at every Fig. 3 case, the hysteresis of Eq. 19 against the pressure torque on the
deformed contour, the positions of the pressure peaks and film minima stated in the paper's
Section 3, the trends of Fig. 6, the Hunter limit of dry viscoelastic rolling, and a sweep that
crosses zero entrainment.
*/
#include "check.h"
#include "refdata.h"
#include "vehl.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static double deg(double r) { return r * 180 / M_PI; }

/* periodic cubic (Catmull-Rom) value half-way between arcs i and i+1 */
static double mid(const double *u, size_t N, size_t i)
{
  double a = u[(i + N - 1) % N], b = u[i], c = u[(i + 1) % N], d = u[(i + 2) % N];
  return (-a + 9 * b + 9 * c - d) / 16;
}

/* local maxima of p above frac * p_max */
static int count_peaks(const vehl_result *r, double frac, double *ang, int maxn)
{
  int n = 0;
  const size_t N = r->N;
  for (size_t i = 0; i < N; i++) {
    double a = r->p[(i + N - 1) % N], b = r->p[i], c = r->p[(i + 1) % N];
    if (b > a && b >= c && b > frac * r->p_max) {
      if (n < maxn) ang[n] = r->theta[i];
      n++;
    }
  }
  return n;
}

static void test_fig3_cases(void)
{
  const size_t N = 1024;
  const char *nm[3] = {"HS", "SH", "SS"};
  const vehl_pairing pr[3] = {VEHL_PAIR_HS, VEHL_PAIR_SH, VEHL_PAIR_SS};
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  char name[200];
  for (int k = 0; k < 3; k++) {
    vehl_params p = vehl_params_paper(pr[k], 2.2e-3, 0.2, -0.4, N);
    int st = vehl_solve(w, &p, &o, r);
    snprintf(name, sizeof name, "%s: converged", nm[k]);
    check_true(name, st == 0, "status %d, %zu iterations, residual %.2e", st, r->stats.iterations,
               r->stats.residual);
    snprintf(name, sizeof name, "%s: power balance, drive = film + hysteresis (rel.)", nm[k]);
    check_close(name, (r->P_in - r->D_film - r->P_vd_B - r->P_vd_J) / r->P_in, 0, 0, 1e-6,
                "energy identity, MODEL.md s. 5");
    snprintf(name, sizeof name, "%s: hysteresis is dissipation (P_vd >= 0 for each body)", nm[k]);
    check_true(name, r->P_vd_B >= 0 && r->P_vd_J >= 0, "P_vd,B = %.3g, P_vd,J = %.3g W/m",
               r->P_vd_B, r->P_vd_J);
    /* Eq. 19 against the torque of the pressure on the deformed contour: for arc-wise uniform
       pressure the moment about the body's centre is sum p_i (r_{i+1/2}^2 - r_{i-1/2}^2)/2,
       with the contour radius at the arc ends interpolated (cubic) from the centre values */
    double TB = 0, TJ = 0;
    const double RB = p.R_B, RJ = p.R_B - p.c;
    for (size_t i = 0; i < N; i++) {
      double bp = RB + mid(r->uB, N, i), bm = RB + mid(r->uB, N, (i + N - 1) % N);
      double jp = RJ + mid(r->uJ, N, i), jm = RJ + mid(r->uJ, N, (i + N - 1) % N);
      TB += 0.5 * r->p[i] * (bp * bp - bm * bm);
      TJ += 0.5 * r->p[i] * (jp * jp - jm * jm);
    }
    if (p.bearing.kind == VEHL_VISCOELASTIC) {
      snprintf(name, sizeof name, "%s: chi_vB (Eq. 19) vs pressure torque on the deformed bearing", nm[k]);
      check_close(name, r->chi_vB, p.omega_B * TB / (fabs(p.omega_B) * p.W * RB), 1e-2, 0,
                  "geometric moment; tolerance O(u/R + interpolation)");
    }
    if (p.journal.kind == VEHL_VISCOELASTIC) {
      snprintf(name, sizeof name, "%s: chi_vJ (Eq. 19) vs pressure torque on the deformed journal", nm[k]);
      check_close(name, r->chi_vJ, -p.omega_J * TJ / (fabs(p.omega_J) * p.W * RB), 1e-2, 0,
                  "geometric moment; tolerance O(u/R + interpolation)");
    }
    snprintf(name, sizeof name, "%s: Hersey number", nm[k]);
    check_close(name, r->hersey, -4.5e-9, 1e-3, 0, "paper Section 3 (sign typo corrected)");
    /* the film runs clockwise (u_bar < 0): inlet at the high-angle end of the contact */
    double ang[8] = {0};
    int np = count_peaks(r, 0.5, ang, 8);
    double centre = deg(atan2(-r->Fp[1], -r->Fp[0])) + 360; /* where the film pushes the bearing */
    if (pr[k] == VEHL_PAIR_HS) {
      check_true("HS: one pressure peak, at the outlet (bearing's leading edge)",
                 np == 1 && deg(r->theta_p_max) < centre,
                 "%d peak(s), at %.1f deg; load centre %.1f deg; outlet = lower angles", np,
                 deg(r->theta_p_max), centre);
      check_true("HS: film minimum at the outlet", deg(r->theta_h_min) < centre,
                 "h_min at %.1f deg", deg(r->theta_h_min));
    } else if (pr[k] == VEHL_PAIR_SH) {
      check_true("SH: pressure peak at the inlet (journal's leading edge)",
                 np == 1 && deg(r->theta_p_max) > centre, "%d peak(s), at %.1f deg; centre %.1f",
                 np, deg(r->theta_p_max), centre);
    } else {
      check_true("SS: two pressure peaks, one at the outlet and one at the inlet",
                 np == 2 && deg(ang[0]) < centre && deg(ang[1]) > centre,
                 "%d peaks at %.1f and %.1f deg; centre %.1f", np, deg(ang[0]), deg(ang[1]), centre);
    }
  }
  vehl_result_free(r);
  vehl_workspace_free(w);
}

static int monotone(const double *v, size_t a, size_t b, int sign)
{
  for (size_t i = a; i + 1 <= b; i++)
    if (sign * (v[i + 1] - v[i]) <= 0) return 0;
  return 1;
}

static void test_trends(void)
{
  const size_t N = 512;
  const double wJ[] = {-0.6, -1.0, -1.6, -2.5, -4.0, -6.3, -10.0};
  const size_t n = sizeof wJ / sizeof *wJ;
  const double F[3] = {1e-3, 2.2e-3, 4e-3};
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_sweep *s[3];
  for (int k = 0; k < 3; k++) {
    s[k] = vehl_sweep_alloc(n);
    vehl_params base = vehl_params_paper(VEHL_PAIR_HS, F[k], 0.2, wJ[0], N);
    int nf = vehl_sweep_run(w, &base, vehl_sweep_set_wJ, wJ, n, &o, s[k], NULL, NULL);
    char name[160];
    snprintf(name, sizeof name, "sweep F = %g: every point converged", F[k]);
    check_true(name, nf == 0, "%d failed", nf);
    double ratio[16];
    for (size_t i = 0; i < n; i++) ratio[i] = s[k]->q[VEHL_Q_CHI_VB][i] / s[k]->q[VEHL_Q_CHI_B][i];
    snprintf(name, sizeof name, "F = %g: eps falls monotonically with |w_J| (0.6 .. 10)", F[k]);
    check_true(name, monotone(s[k]->q[VEHL_Q_EPS], 0, n - 1, -1), "eps %.4f .. %.4f", s[k]->q[VEHL_Q_EPS][0], s[k]->q[VEHL_Q_EPS][n - 1]);
    snprintf(name, sizeof name, "F = %g: chi_J rises with |w_J| (0.6 .. 10)", F[k]);
    check_true(name, monotone(s[k]->q[VEHL_Q_CHI_J], 0, n - 1, +1), "chi_J %.3e .. %.3e", s[k]->q[VEHL_Q_CHI_J][0], s[k]->q[VEHL_Q_CHI_J][n - 1]);
    snprintf(name, sizeof name, "F = %g: chi_B rises with |w_J| (1.6 .. 10)", F[k]);
    check_true(name, monotone(s[k]->q[VEHL_Q_CHI_B], 2, n - 1, +1), "chi_B %.3e .. %.3e", s[k]->q[VEHL_Q_CHI_B][2], s[k]->q[VEHL_Q_CHI_B][n - 1]);
    snprintf(name, sizeof name, "F = %g: chi_vB/chi_B falls with |w_J| (1.6 .. 10)", F[k]);
    check_true(name, monotone(ratio, 2, n - 1, -1), "%.1f %% .. %.1f %%", 100 * ratio[2], 100 * ratio[n - 1]);
  }
  /* at fixed speed: the hysteretic fraction grows with the load, chi_J falls (Stribeck) */
  for (size_t i = 0; i < n; i += 3) {
    double r0 = s[0]->q[VEHL_Q_CHI_VB][i] / s[0]->q[VEHL_Q_CHI_B][i], r1 = s[1]->q[VEHL_Q_CHI_VB][i] / s[1]->q[VEHL_Q_CHI_B][i],
           r2 = s[2]->q[VEHL_Q_CHI_VB][i] / s[2]->q[VEHL_Q_CHI_B][i];
    char name[160];
    snprintf(name, sizeof name, "|w_J| = %.1f: chi_vB/chi_B grows with the load", -wJ[i]);
    check_true(name, r0 < r1 && r1 < r2, "%.1f %% < %.1f %% < %.1f %%", 100 * r0, 100 * r1, 100 * r2);
    snprintf(name, sizeof name, "|w_J| = %.1f: chi_J falls with the load", -wJ[i]);
    check_true(name, s[0]->q[VEHL_Q_CHI_J][i] > s[1]->q[VEHL_Q_CHI_J][i] && s[1]->q[VEHL_Q_CHI_J][i] > s[2]->q[VEHL_Q_CHI_J][i],
               "%.3e > %.3e > %.3e", s[0]->q[VEHL_Q_CHI_J][i], s[1]->q[VEHL_Q_CHI_J][i], s[2]->q[VEHL_Q_CHI_J][i]);
  }
  for (int k = 0; k < 3; k++) vehl_sweep_free(s[k]);
  vehl_workspace_free(w);
}

static void test_zero_entrainment_sweep(void)
{
  const size_t N = 256;
  /* w_J from -0.3 through the zero-entrainment point -0.201 to -0.15 */
  const double wJ[] = {-0.3, -0.22, -0.2015, -0.15};
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_sweep *s = vehl_sweep_alloc(4);
  vehl_params base = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, wJ[0], N);
  int nf = vehl_sweep_run(w, &base, vehl_sweep_set_wJ, wJ, 4, &o, s, NULL, NULL);
  check_true("sweep across zero entrainment: the point at u_bar ~ 0 is marked with a status",
             s->status[0] == 0 && s->status[2] != 0 && isnan(s->q[VEHL_Q_EPS][2]) && nf >= 1,
             "statuses %d %d %d %d; eps at w_J=-0.2015: %g", s->status[0], s->status[1],
             s->status[2], s->status[3], s->q[VEHL_Q_EPS][2]);
  vehl_sweep_free(s);
  vehl_workspace_free(w);
}

static void test_hunter(void)
{
  refdata t;
  if (refdata_load(&t, refdata_path("hunter_sls_Einf10.csv"))) {
    check_true("Hunter reference", 0, "cannot read");
    return;
  }
  /* rigid journal in a rotating SLS bearing, dry, contact half-width a0 = 0.025 R_B */
  const size_t N = 8192;
  const double E0 = 1e6, Einf = 1e7, nu = 0.5, tau = 1, arel = 0.025;
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  for (size_t k = 0; k < t.nrow; k++) {
    double zeta = refdata_get(&t, k, "zeta");
    if (zeta < 0.25 || zeta > 3.5) continue;
    vehl_params p = vehl_params_default();
    p.mode = VEHL_MODE_DRY;
    p.R_B = 0.1;
    p.c = 1e-4;
    p.N = N;
    p.bearing = vehl_material_sls(E0, Einf, tau, nu);
    p.journal = vehl_material_rigid();
    const double RJ = p.R_B - p.c, Reff = p.R_B * RJ / p.c, a0 = arel * p.R_B;
    p.W = M_PI * E0 / (1 - nu * nu) * a0 * a0 / (4 * Reff);
    p.omega_B = zeta * a0 / (p.R_B * tau); /* material speed V = omega_B R_B */
    p.omega_J = 0;
    int st = vehl_solve(w, &p, &o, r);
    char name[160];
    snprintf(name, sizeof name, "Hunter zeta = %.1f: rolling resistance mu R_eff/a0 (a0 = 0.025 R_B)", zeta);
    if (st) { check_true(name, 0, "status %d %s", st, vehl_last_error()); continue; }
    check_close(name, r->chi_vB * Reff / a0, refdata_get(&t, k, "muR_a0"), 1e-2, 0,
                "independent solution, hunter_sls_Einf10.csv; tolerance 1 % (ring -> half-plane)");
  }
  refdata_free(&t);
  vehl_result_free(r);
  vehl_workspace_free(w);
}

static void test_fig4_edges(void)
{
  /* paper Section 3 / Fig. 4: the deformed contour is closer to the undeformed one at each
     body's leading edge than at its trailing edge (arc ends at 10 % of p_max) */
  const size_t N = 1024;
  vehl_params p = vehl_params_paper(VEHL_PAIR_SS, 2.2e-3, 0.2, -0.4, N);
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_solve(w, &p, &o, r);
  size_t im = 0;
  for (size_t i = 1; i < N; i++) if (r->p[i] > r->p[im]) im = i;
  size_t lo = im, hi = im;
  while (r->p[(lo + N - 1) % N] > 0.1 * r->p_max) lo = (lo + N - 1) % N;
  while (r->p[(hi + 1) % N] > 0.1 * r->p_max) hi = (hi + 1) % N;
  /* bearing turns counter-clockwise: L.E. at lo; journal clockwise: L.E. at hi */
  check_true("SS bearing: |u| smaller at its leading edge (fluid outlet) than at its trailing edge",
             fabs(r->uB[lo]) < fabs(r->uB[hi]), "|u| = %.3g m at L.E. %.1f deg, %.3g m at T.E. %.1f deg",
             fabs(r->uB[lo]), deg(r->theta[lo]), fabs(r->uB[hi]), deg(r->theta[hi]));
  check_true("SS journal: |u| smaller at its leading edge (fluid inlet) than at its trailing edge",
             fabs(r->uJ[hi]) < fabs(r->uJ[lo]), "|u| = %.3g m at L.E. %.1f deg, %.3g m at T.E. %.1f deg",
             fabs(r->uJ[hi]), deg(r->theta[hi]), fabs(r->uJ[lo]), deg(r->theta[lo]));
  vehl_result_free(r);
  vehl_workspace_free(w);
}

/* MODEL.md s. 4: the paper's one-revolution history truncation is harmless at the Fig. 3 speeds
   (|w tau| = 0.2, 0.4) but not in a speed sweep: SS at |w_J| = 4 */
static void test_truncation_departure(void)
{
  const size_t N = 256;
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *a = vehl_result_alloc(N), *b = vehl_result_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  const double wJs[2] = {-0.4, -4.0};
  double dev[2];
  for (int k = 0; k < 2; k++) {
    vehl_params p = vehl_params_paper(VEHL_PAIR_SS, 2.2e-3, 0.2, wJs[k], N);
    vehl_solve(w, &p, &o, a);
    p.bearing.history = p.journal.history = VEHL_HISTORY_TRUNCATED;
    vehl_solve(w, &p, &o, b);
    dev[k] = fabs(b->chi_vJ - a->chi_vJ) / a->chi_vJ;
  }
  printf("     chi_vJ, truncated vs exact history: %.2e at |w_J| = 0.4, %.2e at |w_J| = 4\n", dev[0], dev[1]);
  check_true("truncated history harmless at |w_J| = 0.4 (factor 1 - 5e-7)", dev[0] < 1e-4,
             "relative change of chi_vJ %.2e", dev[0]);
  check_true("truncated history departs at |w_J| = 4 (factor 1 - exp(-pi/2) = 0.79)", dev[1] > 1e-2,
             "relative change of chi_vJ %.2e", dev[1]);
  vehl_result_free(a);
  vehl_result_free(b);
  vehl_workspace_free(w);
}

void test_ve(void)
{
  test_truncation_departure();
  test_fig3_cases();
  test_fig4_edges();
  test_trends();
  test_zero_entrainment_sweep();
  test_hunter();
}
