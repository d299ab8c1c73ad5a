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
#include "vehl_dynamics.h"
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

/* Rigid bodies' tridiagonal Newton system (src/vehl_tri.c, session 8) against the dense reduced
   LU it replaced (vehl_solver_krylov(w, 0)), the same problem from the same start: the load
   balanced film with the default supply (its pressurised arcs run through arc 0: the ring's
   order from the supply), a prescribed eccentricity, the supply on the last arc, a full film
   (cavitation none) and a load sweep (the continuation's tangent predictor solves with the
   last Newton system). Equal to round-off; the time is `make bench-dynamics`'s. */
static double field_dev(const vehl_result *a, const vehl_result *b, size_t N)
{
  double d = 0, m = 0;
  for (size_t i = 0; i < N; i++) {
    d = fmax(d, fabs(a->p[i] - b->p[i]));
    m = fmax(m, fabs(b->p[i]));
  }
  return d / m;
}

static void test_tridiagonal(void)
{
  const size_t N = 512;
  char name[160];
  for (int c = 0; c < 4; c++) {
    vehl_params p = vehl_params_default();
    p.bearing = vehl_material_rigid();
    p.journal = vehl_material_rigid();
    p.N = N;
    p.W = 5;
    const char *what[4] = {"load balanced", "prescribed e", "supply on the last arc",
                           "full film (cavitation none)"};
    if (c == 1) { p.prescribe_e = 1; p.ex = 0.31 * p.c; p.ey = -0.42 * p.c; }
    if (c == 2) p.theta_supply = 2 * M_PI * (N - 1) / N - 1e-9;
    if (c == 3) p.cavitation = VEHL_CAV_NONE;
    vehl_solver_opts o = vehl_solver_opts_default();
    o.tol = 1e-12;
    vehl_workspace *wt = vehl_workspace_alloc(N), *wd = vehl_workspace_alloc(N);
    vehl_result *rt = vehl_result_alloc(N), *rd = vehl_result_alloc(N);
    vehl_solver_krylov(wd, 0);
    int st = vehl_solve(wt, &p, &o, rt), sd = vehl_solve(wd, &p, &o, rd);
    if (c < 2) { /* the dynamic coefficients: the direct tridiagonal solve vs the dense one */
      const double Om[3] = {0, p.omega_J, 1e-6 * p.omega_J};
      vehl_coefficients ct[3], cd[3];
      int s1 = st || sd ? -1 : vehl_dynamics_coefficients(wt, Om, 3, ct);
      int s2 = st || sd ? -1 : vehl_dynamics_coefficients(wd, Om, 3, cd);
      double dk = 0, dc = 0, mk = 0, mc = 0;
      for (int f = 0; f < 3; f++)
        for (int j = 0; j < 4; j++) {
          dk = fmax(dk, fabs(ct[f].K[j] - cd[f].K[j])); mk = fmax(mk, fabs(cd[f].K[j]));
          dc = fmax(dc, fabs(ct[f].C[j] - cd[f].C[j])); mc = fmax(mc, fabs(cd[f].C[j]));
        }
      snprintf(name, sizeof name, "rigid, %s: K, C at Omega = 0, omega_J, 1e-6 omega_J, "
               "tridiagonal vs dense complex LU (rel. to max)", what[c]);
      check_true(name, !s1 && !s2 && dk <= 1e-10 * mk && dc <= 1e-10 * mc,
                 "status %d %d; K %.2e, C %.2e", s1, s2, dk / mk, dc / mc);
      /* rigid: Z = K + i Omega C exactly, C solved for itself at every frequency, so no
         frequency is too small or too large for it (1e-12 rad/s was refused as "round-off
         decides C"; audit, session 9): K and C the same at all of them, to round-off */
      const double Ox[4] = {1e-300, 1e-12, 1e6, p.omega_J};
      vehl_coefficients cx[4];
      int s3 = st ? -1 : vehl_dynamics_coefficients(wt, Ox, 4, cx);
      double dx = 0;
      for (int f = 0; f < 4 && !s3; f++)
        for (int j = 0; j < 4; j++)
          dx = fmax(dx, fmax(fabs(cx[f].K[j] - ct[1].K[j]) / mk, fabs(cx[f].C[j] - ct[1].C[j]) / mc));
      snprintf(name, sizeof name, "rigid, %s: K, C at Omega = 1e-300, 1e-12, 1e6 rad/s as at "
               "omega_J (no frequency refused)", what[c]);
      check_true(name, s3 == 0 && dx <= 1e-14, "status %d: %s; largest difference %.2e", s3,
                 s3 ? vehl_last_error() : "", dx);
    }
    snprintf(name, sizeof name, "rigid, tridiagonal vs dense LU, %s: both converged", what[c]);
    check_true(name, st == 0 && sd == 0, "status %d %d", st, sd);
    snprintf(name, sizeof name, "rigid, tridiagonal vs dense LU, %s: pressure field (rel. to max)",
             what[c]);
    check_close(name, field_dev(rt, rd, N), 0, 0, 1e-9, "the dense reduced LU, same start");
    snprintf(name, sizeof name, "rigid, tridiagonal vs dense LU, %s: eccentricity", what[c]);
    check_close(name, hypot(rt->ex - rd->ex, rt->ey - rd->ey) / p.c, 0, 0, 1e-9,
                "the dense reduced LU, same start");
    vehl_result_free(rt); vehl_result_free(rd);
    vehl_workspace_free(wt); vehl_workspace_free(wd);
  }
  /* a load sweep, 1 .. 20 N/m: each point against a cold solve at its load */
  {
    vehl_params p = vehl_params_default();
    p.bearing = vehl_material_rigid();
    p.journal = vehl_material_rigid();
    p.N = N;
    double W[6] = {1, 2, 4, 8, 14, 20};
    vehl_solver_opts o = vehl_solver_opts_default();
    o.tol = 1e-12;
    vehl_workspace *w = vehl_workspace_alloc(N), *wc = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    vehl_sweep *sw = vehl_sweep_alloc(6);
    sw->quiet = 1;
    int st = vehl_sweep_run(w, &p, vehl_sweep_set_load, W, 6, &o, sw, NULL, NULL);
    double d = 0;
    for (int k = 0; k < 6 && !st; k++) {
      vehl_params q = p;
      q.W = W[k];
      st |= vehl_solve(wc, &q, &o, r);
      d = fmax(d, fabs(sw->q[VEHL_Q_EPS][k] - r->eps) / r->eps);
    }
    check_true("rigid load sweep (tangent predictor on the tridiagonal system): converged",
               st == 0, "status %d", st);
    check_close("rigid load sweep: eps at each load vs a cold solve (rel.)", d, 0, 0, 1e-9,
                "cold solves at the same loads");
    vehl_sweep_free(sw);
    vehl_result_free(r);
    vehl_workspace_free(w); vehl_workspace_free(wc);
  }
}

/* the same, over 60 random rigid problems (a fixed-seed generator: N 32 .. 431, loads 0.1 .. 30
   N/m in any direction, supply anywhere or by default, Reynolds / none / Gumbel, a third at a
   prescribed eccentricity up to 0.95 c, either journal direction): the same status, and where
   both converge the same pressure field and centre (a harness run of 300 such: 219 converged,
   81 refused by both, none apart) */
static double lcg(unsigned long long *s)
{
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*s >> 11) / 9007199254740992.0;
}

static void test_tridiagonal_random(void)
{
  unsigned long long seed = 20261220;
  int agree = 0, conv = 0, apart = 0;
  double worst = 0;
  for (int k = 0; k < 60; k++) {
    const size_t N = 32 + (size_t)(400 * lcg(&seed));
    vehl_params p = vehl_params_default();
    p.bearing = vehl_material_rigid();
    p.journal = vehl_material_rigid();
    p.N = N;
    p.W = pow(10, -1 + 2.5 * lcg(&seed));
    p.load_angle = 2 * M_PI * lcg(&seed);
    if (lcg(&seed) < 0.5) p.theta_supply = 2 * M_PI * lcg(&seed);
    const double cv = lcg(&seed);
    p.cavitation = cv < 1.0 / 3 ? VEHL_CAV_REYNOLDS : cv < 2.0 / 3 ? VEHL_CAV_NONE : VEHL_CAV_GUMBEL;
    if (lcg(&seed) < 1.0 / 3) {
      const double e = 0.95 * lcg(&seed), a = 2 * M_PI * lcg(&seed);
      p.prescribe_e = 1;
      p.ex = e * p.c * cos(a);
      p.ey = e * p.c * sin(a);
    }
    if (lcg(&seed) < 0.25) p.omega_J = -p.omega_J;
    vehl_solver_opts o = vehl_solver_opts_default();
    vehl_workspace *wt = vehl_workspace_alloc(N), *wd = vehl_workspace_alloc(N);
    vehl_result *rt = vehl_result_alloc(N), *rd = vehl_result_alloc(N);
    vehl_solver_krylov(wd, 0);
    const int st = vehl_solve(wt, &p, &o, rt), sd = vehl_solve(wd, &p, &o, rd);
    if (st != sd) apart++;
    else if (!st) {
      conv++;
      const double d = fmax(field_dev(rt, rd, N), hypot(rt->ex - rd->ex, rt->ey - rd->ey) / p.c);
      worst = fmax(worst, d);
      agree += d <= 1e-8;
    }
    vehl_result_free(rt); vehl_result_free(rd);
    vehl_workspace_free(wt); vehl_workspace_free(wd);
  }
  check_true("rigid, tridiagonal vs dense LU, 60 random problems: the same status, the same "
             "answers (p field, centre) to 1e-8 where converged",
             apart == 0 && agree == conv && conv >= 20, "%d converged (%d agree, worst %.2e), %d "
             "statuses apart", conv, agree, worst, apart);
}

void test_rigid(void)
{
  test_long_bearing();
  test_raimondi_boyd();
  test_sommerfeld();
  test_tridiagonal();
  test_tridiagonal_random();
}
