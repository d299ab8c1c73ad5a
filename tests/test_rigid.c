/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_rigid.c: the rigid long bearing (Reynolds BC, Sommerfeld forms, Raimondi-Boyd)

Rigid journal rotating in a fixed rigid bearing, prescribed eccentricity, film start (supply,
p = 0) at the maximum film as in the references. The clearance ratio c/R_B = 1e-4 makes the
O(c/R) ambiguity of the long-bearing normalisation (R_B against R_J) negligible.
References: data/reference/long_bearing_reynolds_bc.csv (independent 30-digit solution),
raimondi_boyd_Linf.csv (published, 3 digits), closed forms of data/reference/README.md.
*/
#include "check.h"
#include "refdata.h"
#include "vehl.h"
#include <math.h>
#include <stdio.h>

typedef struct {
  double S, phi_deg, Rcf_J, Rcf_B, Q, P_pmax, th2_deg, thp_deg, Wbar;
  double qdev_rel;
  int status;
} rigid_out;

static rigid_out rigid_point(double eps, size_t N, vehl_cavitation cav)
{
  rigid_out o = {0};
  vehl_params p = vehl_params_default();
  p.bearing = vehl_material_rigid();
  p.journal = vehl_material_rigid();
  p.R_B = 0.1;
  p.c = 1e-5;
  p.eta = 0.01;
  p.omega_B = 0;
  p.omega_J = 100;
  p.W = 1e3; /* pressure scale only */
  p.N = N;
  p.cavitation = cav;
  p.prescribe_e = 1;
  const double dth = 2 * M_PI / N, thmax = (N / 4 + 0.5) * dth; /* h_max on an arc centre */
  p.ex = eps * p.c * cos(thmax + M_PI);
  p.ey = eps * p.c * sin(thmax + M_PI);
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_solver_opts opt = vehl_solver_opts_default();
  o.status = vehl_solve(w, &p, &opt, r);
  if (o.status == 0) {
    const double W = hypot(r->Fp[0], r->Fp[1]);
    o.Wbar = W * p.c * p.c / (2 * p.eta * r->u_bar * p.R_B * p.R_B);
    o.S = 1 / (M_PI * o.Wbar);
    /* the load on the journal is -Fp; attitude: from it to the line of centres */
    double aW = atan2(-r->Fp[1], -r->Fp[0]), ae = atan2(p.ey, p.ex);
    o.phi_deg = fabs(remainder(ae - aW, 2 * M_PI)) * 180 / M_PI;
    o.Rcf_J = p.R_B / p.c * (-r->T_J) / (W * p.R_B);
    o.Rcf_B = p.R_B / p.c * r->T_B / (W * p.R_B);
    o.Q = M_PI * r->q_film / (r->u_bar * p.c);
    o.qdev_rel = r->q_dev / fabs(r->q_film);
    o.P_pmax = W / (2 * p.R_B * r->p_max);
    o.th2_deg = fmod(r->theta_film_end - thmax + 4 * M_PI, 2 * M_PI) * 180 / M_PI;
    o.thp_deg = fmod(r->theta_p_max - thmax + 4 * M_PI, 2 * M_PI) * 180 / M_PI;
  }
  vehl_result_free(r);
  vehl_workspace_free(w);
  return o;
}

static void test_long_bearing(void)
{
  refdata t;
  if (refdata_load(&t, refdata_path("long_bearing_reynolds_bc.csv"))) {
    check_true("long bearing reference", 0, "cannot read %s", refdata_path("long_bearing_reynolds_bc.csv"));
    return;
  }
  const char *prov = "independent 30-digit solution, long_bearing_reynolds_bc.csv";
  const size_t N = 2048;
  char name[128];
  for (size_t k = 0; k < t.nrow; k++) {
    double eps = refdata_get(&t, k, "eps");
    if (eps > 0.9 + 1e-12) continue; /* the issue asks for 0.1 .. 0.9 */
    rigid_out o = rigid_point(eps, N, VEHL_CAV_REYNOLDS);
    snprintf(name, sizeof name, "eps=%.2f status", eps);
    check_true(name, o.status == 0, "status %d (%s)", o.status, vehl_strerror(o.status));
    snprintf(name, sizeof name, "eps=%.2f Sommerfeld S", eps);
    check_close(name, o.S, refdata_get(&t, k, "S"), 2e-3, 0, prov);
    snprintf(name, sizeof name, "eps=%.2f attitude [deg]", eps);
    check_close(name, o.phi_deg, refdata_get(&t, k, "phi_deg"), 0, 0.1, prov);
    snprintf(name, sizeof name, "eps=%.2f (R/c) f journal, 360 deg Couette", eps);
    check_close(name, o.Rcf_J, refdata_get(&t, k, "Rcf_J_360"), 5e-3, 0, prov);
    snprintf(name, sizeof name, "eps=%.2f (R/c) f bearing, 360 deg Couette", eps);
    check_close(name, o.Rcf_B, refdata_get(&t, k, "Rcf_B_360"), 5e-3, 0, prov);
    snprintf(name, sizeof name, "eps=%.2f flow variable Q", eps);
    check_close(name, o.Q, refdata_get(&t, k, "Q"), 2e-3, 0, prov);
    snprintf(name, sizeof name, "eps=%.2f W/(2 R p_max)", eps);
    check_close(name, o.P_pmax, refdata_get(&t, k, "P_pmax"), 5e-3, 0, prov);
    snprintf(name, sizeof name, "eps=%.2f film end angle [deg] (arc resolution %.2f deg)", eps,
             360.0 / N);
    check_close(name, o.th2_deg, refdata_get(&t, k, "th2_deg"), 0, 360.0 / N, prov);
    snprintf(name, sizeof name, "eps=%.2f mass flux constant in the full film", eps);
    check_true(name, o.qdev_rel < 1e-9, "max deviation / mean = %.2e (< 1e-9)", o.qdev_rel);
  }
  refdata_free(&t);
}

static void test_raimondi_boyd(void)
{
  refdata t;
  if (refdata_load(&t, refdata_path("raimondi_boyd_Linf.csv"))) {
    check_true("Raimondi-Boyd reference", 0, "cannot read file");
    return;
  }
  const char *prov = "Raimondi & Boyd 1958, published 3 digits";
  char name[128];
  for (size_t k = 0; k < t.nrow; k++) {
    double eps = refdata_get(&t, k, "eps");
    rigid_out o = rigid_point(eps, 1024, VEHL_CAV_REYNOLDS);
    snprintf(name, sizeof name, "RB eps=%.1f S", eps);
    check_close(name, o.S, refdata_get(&t, k, "S"), 1e-2, 0, prov);
    snprintf(name, sizeof name, "RB eps=%.1f attitude [deg]", eps);
    check_close(name, o.phi_deg, refdata_get(&t, k, "phi_deg"), 1e-2, 0, prov);
    snprintf(name, sizeof name, "RB eps=%.1f (R/c) f", eps);
    check_close(name, o.Rcf_J, refdata_get(&t, k, "Rcf"), 1e-2, 0, prov);
    snprintf(name, sizeof name, "RB eps=%.1f P/p_max", eps);
    check_close(name, o.P_pmax, refdata_get(&t, k, "P_pmax"), 1e-2, 0, prov);
  }
  refdata_free(&t);
}

static void test_sommerfeld(void)
{
  const double epss[] = {0.2, 0.5, 0.8};
  char name[128];
  for (size_t k = 0; k < 3; k++) {
    double e = epss[k];
    rigid_out o = rigid_point(e, 1024, VEHL_CAV_NONE);
    double Wf = 12 * M_PI * e / ((2 + e * e) * sqrt(1 - e * e));
    snprintf(name, sizeof name, "full Sommerfeld eps=%.1f Wbar", e);
    check_close(name, o.Wbar, Wf, 1e-3, 0, "closed form");
    snprintf(name, sizeof name, "full Sommerfeld eps=%.1f attitude [deg]", e);
    check_close(name, o.phi_deg, 90, 0, 0.05, "closed form");
    snprintf(name, sizeof name, "full Sommerfeld eps=%.1f (R/c) f journal", e);
    check_close(name, o.Rcf_J, (1 + 2 * e * e) / (3 * e), 1e-3, 0, "closed form");
    o = rigid_point(e, 1024, VEHL_CAV_GUMBEL);
    double Wg = 6 * e * sqrt(M_PI * M_PI - e * e * (M_PI * M_PI - 4)) / ((2 + e * e) * (1 - e * e));
    snprintf(name, sizeof name, "half Sommerfeld eps=%.1f Wbar", e);
    check_close(name, o.Wbar, Wg, 1e-3, 0, "closed form (Gumbel)");
    snprintf(name, sizeof name, "half Sommerfeld eps=%.1f attitude [deg]", e);
    check_close(name, o.phi_deg, atan(M_PI * sqrt(1 - e * e) / (2 * e)) * 180 / M_PI, 0, 0.05,
                "closed form (Gumbel)");
  }
}

void test_rigid(void)
{
  test_long_bearing();
  test_raimondi_boyd();
  test_sommerfeld();
}
