/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_ehl.c: the lubricated solve (Fig. 2 case and properties)

Conservation and complementarity (MODEL.md s. 2), the supply condition, the elastic power
balance (no hysteresis), plausibility against the dry pin-in-hole pressure at the same load
(Hooke 1997: soft EHL pressure stays close to the dry one), rotation equivariance of the whole
solve, the Newton Jacobian, and the error paths.
*/
#include "check.h"
#include "vehl.h"
#include "vehl_solver_impl.h" /* test hook: vehl_solver_jacobian_defect */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <stdlib.h>
#include <unistd.h>

static vehl_params fig2_params(size_t N)
{
  vehl_params p = vehl_params_default();
  p.N = N;
  p.bearing = vehl_material_elastic(1e6, 0.5);
  p.journal = vehl_material_rigid();
  return p;
}

static void test_fig2_properties(void)
{
  const size_t N = 1024;
  vehl_params p = fig2_params(N);
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N), *d = vehl_result_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  int st = vehl_solve(w, &p, &o, r);
  check_true("Fig. 2 ring: converged", st == 0, "status %d %s; %zu iterations, residual %.2e",
             st, vehl_strerror(st), r->stats.iterations, r->stats.residual);
  double pmin = INFINITY;
  for (size_t i = 0; i < N; i++) pmin = fmin(pmin, r->p[i]);
  check_true("p >= 0 everywhere", pmin >= 0, "min p = %.3g Pa", pmin);
  size_t s = (size_t)floor(fmod(p.load_angle + M_PI + 2 * M_PI, 2 * M_PI) / (2 * M_PI / N));
  check_close("p = 0 at the supply (top)", r->p[s], 0, 0, 0, "supply condition, MODEL.md s. 2");
  check_close("mass flux constant in the full film (max dev / mean)", r->q_dev / fabs(r->q_film),
              0, 0, 1e-8, "conservation; tolerance from the Newton tolerance 1e-10");
  check_close("elastic: no viscoelastic dissipation (P_vd / P_in)", r->P_vd_B / r->P_in, 0, 0,
              1e-12, "exact for an elastic body");
  check_close("elastic power balance: drive power = film dissipation", r->P_in, r->D_film, 1e-9, 0,
              "identity of the thin-film model");
  check_close("Hersey number H = eta u_bar R_B / W", r->hersey, -4.5e-9, 1e-3, 0,
              "paper Section 3 (printed -4.5e9: exponent sign typo, MODEL.md s. 1)");
  check_true("film minimum a few percent of the clearance", r->h_min / p.c > 0.005 && r->h_min / p.c < 0.1,
             "h_min/c = %.4f", r->h_min / p.c);
  /* dry contact at the same load and operators */
  vehl_params pd = p;
  pd.mode = VEHL_MODE_DRY;
  int sd = vehl_solve(w, &pd, &o, d);
  check_true("dry pin-in-hole at the Fig. 2 load: converged", sd == 0, "status %d", sd);
  check_close("dry contact half-angle about 33 deg (pin_in_hole.csv at Pt = 0.33)",
              d->contact_half_angle * 180 / M_PI, 33, 0, 1.0, "closed form, pin_in_hole.csv");
  double num = 0, den = 0;
  for (size_t i = 0; i < N; i++) { num += fabs(r->p[i] - d->p[i]); den += d->p[i]; }
  printf("     EHL vs dry: p_max %.4e vs %.4e E0, L1 difference %.3f\n", r->p_max / 1e6,
         d->p_max / 1e6, num / den);
  check_close("EHL peak pressure close to the dry one (soft EHL, Hooke 1997)", r->p_max, d->p_max,
              0.06, 0, "plausibility bound 6 %");
  check_true("EHL pressure close to dry, inlet/outlet perturbations (L1 rel. difference < 0.2)",
             num / den < 0.2, "%.3f", num / den);
  vehl_result_free(r);
  vehl_result_free(d);
  vehl_workspace_free(w);
}

static void test_equivariance(void)
{
  const size_t N = 256, k = 37;
  const double dth = 2 * M_PI / N;
  vehl_params p = fig2_params(N);
  p.W *= 0.2;
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *a = vehl_result_alloc(N), *b = vehl_result_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_solve(w, &p, &o, a);
  p.load_angle += k * dth; /* the supply follows (opposite the load) */
  vehl_solve(w, &p, &o, b);
  double e = 0, m = 0;
  for (size_t i = 0; i < N; i++) {
    e = fmax(e, fabs(b->p[(i + k) % N] - a->p[i]));
    m = fmax(m, a->p[i]);
  }
  check_close("whole solve rotates with the load (pressure, rel.)", e / m, 0, 0, 1e-8,
              "rotation equivariance on the grid");
  check_close("eccentricity invariant under rotation", b->eps, a->eps, 1e-9, 0, "exact property");
  check_close("attitude invariant under rotation", b->attitude, a->attitude, 0, 1e-9, "exact property");
  vehl_result_free(a);
  vehl_result_free(b);
  vehl_workspace_free(w);
}

static void test_jacobian(void)
{
  const size_t N = 128;
  vehl_params p = fig2_params(N);
  p.W *= 0.05;
  p.bearing = vehl_material_sls(1e6, 1e8, 1.0, 0.45);
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_solver_set(w, &p, &o);
  vehl_solver_iterate(w);
  double d1 = vehl_solver_jacobian_defect(w, 1e-3), d2 = vehl_solver_jacobian_defect(w, 1e-4);
  check_true("Newton Jacobian: defect of a step of length t is O(t^2)",
             d2 < 0.02 * d1 && d1 < 1e-3, "defect(1e-3) = %.3g, defect(1e-4) = %.3g (ratio %.1f)",
             d1, d2, d1 / d2);
  vehl_workspace_free(w);
}

static void expect_einval(const char *name, vehl_params p, const char *needle)
{
  vehl_workspace *w = vehl_workspace_alloc(p.N >= 32 && p.N < 100000 ? p.N : 64);
  vehl_result *r = vehl_result_alloc(p.N >= 32 && p.N < 100000 ? p.N : 64);
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_clear_error();
  int st = vehl_solve(w, &p, &o, r);
  const char *msg = vehl_last_error();
  check_true(name, st == VEHL_EINVAL && strstr(msg, needle) != NULL, "status %d, message \"%s\"",
             st, msg);
  vehl_result_free(r);
  vehl_workspace_free(w);
}

static void test_bad_input(void)
{
  vehl_params b = fig2_params(64), p;
  p = b; p.bearing.E_inf = -2.385e6; expect_einval("bad input: negative modulus", p, "bearing.E_inf");
  p = b; p.bearing.E_inf = 0; expect_einval("bad input: zero modulus", p, "bearing.E_inf");
  p = b; p.c = 0; expect_einval("bad input: zero clearance", p, "c = 0");
  p = b; p.c = -1e-4; expect_einval("bad input: negative clearance", p, "c = ");
  p = b; p.c = 0.02; expect_einval("bad input: clearance not small against R_B", p, "c/R_B");
  p = b; p.bearing.nu = 0.51; expect_einval("bad input: nu > 0.5", p, "nu = 0.51");
  p = b; p.bearing.nu = -0.1; expect_einval("bad input: nu < 0", p, "[0, 0.5]");
  p = b; p.N = 16; expect_einval("bad input: N too small", p, "N = 16");
  p = b; p.R_B = NAN; expect_einval("bad input: non-finite radius", p, "R_B");
  p = b; p.eta = INFINITY; expect_einval("bad input: non-finite viscosity", p, "eta");
  p = b; p.W = NAN; expect_einval("bad input: non-finite load", p, "W = ");
  p = b; p.omega_J = -p.omega_B * p.R_B / (p.R_B - p.c);
  expect_einval("bad input: zero entrainment with a load", p, "zero entrainment");
  p = b; p.bearing = vehl_material_sls(1e6, 1e5, 1.0, 0.5);
  expect_einval("bad input: E_inf < E0 (negative creep coefficient)", p, "bearing.C[0]");
}

static void test_no_film(void)
{
  /* just clear of zero entrainment: u_bar = -5e-6 m/s, the film cannot carry F = 2.2e-3 */
  vehl_params p = fig2_params(256);
  p.omega_J = -(p.omega_B * p.R_B + 2 * 5e-6) / (p.R_B - p.c);
  vehl_workspace *w = vehl_workspace_alloc(256);
  vehl_result *r = vehl_result_alloc(256);
  vehl_solver_opts o = vehl_solver_opts_default();
  int st = vehl_solve(w, &p, &o, r);
  check_true("near zero entrainment: a status, not a number", st == VEHL_ENOFILM,
             "status %d (%s): %s", st, vehl_strerror(st), vehl_last_error());
  vehl_result_free(r);
  vehl_workspace_free(w);
}

static void test_io_atomic(void)
{
  char dir[] = "/tmp/vehl_io_XXXXXX", path[256], tmp[300], bad[300];
  if (!mkdtemp(dir)) { check_true("temporary directory", 0, "mkdtemp failed"); return; }
  snprintf(path, sizeof path, "%s/io_atomic.h5", dir);
  snprintf(bad, sizeof bad, "%s/no/such/dir/x.h5", dir);
  vehl_file *f = vehl_io_create(path, "test");
  snprintf(tmp, sizeof tmp, "%s", vehl_io_tmp_path(f)); /* path.tmp-XXXXXX (mkstemp) */
  double v[3] = {1, 2, 3};
  vehl_io_write_array(f, "/g", "v", v, 3, "m");
  check_true("output written under a temporary name", access(path, F_OK) != 0 &&
             access(tmp, F_OK) == 0, "only %s exists", tmp);
  vehl_io_close(f, 0);
  check_true("failed run leaves no output file", access(path, F_OK) != 0 &&
             access(tmp, F_OK) != 0, "neither %s nor .tmp", path);
  f = vehl_io_create(path, "test");
  vehl_io_write_array(f, "/g", "v", v, 3, "m");
  vehl_io_close(f, 1);
  check_true("committed run renames to the target", access(path, F_OK) == 0, "%s exists", path);
  remove(path);
  vehl_clear_error();
  f = vehl_io_create(bad, "test");
  check_true("unwritable output path: clear error", f == NULL &&
             strstr(vehl_last_error(), "cannot create") != NULL, "%s", vehl_last_error());
  rmdir(dir);
}

/* Light loads: the journal nearly concentric, the film's deviation from c of order eps. The arc
   residual's Couette difference was rounded against ht ~ 1, a floor of 1e-16 dth / |K| in the
   residual with K ~ W: HS, N = 1024, F = 3e-13 (eps = 2e-9) stalled at 2.16e-10 against tol 1e-10,
   F = 3e-14 and 1e-15 ran out of iterations, F = 1e-13 converged by chance. Now each converges, and
   eps / F is the light-load limit (the deformation's share falls like F) */
static void test_light_load(void)
{
  const size_t N = 1024;
  const double F[] = {1e-12, 3e-13, 1e-13, 3e-14, 1e-15, 1e-18};
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  double ref = NAN;
  for (size_t k = 0; k < sizeof F / sizeof *F; k++) {
    vehl_params p = vehl_params_paper(VEHL_PAIR_HS, F[k], 0.2, -0.4, N);
    int st = vehl_solve(w, &p, &o, r);
    char name[96];
    snprintf(name, sizeof name, "light load HS F = %g: converged", F[k]);
    check_true(name, st == 0, "status %d, residual %.2e: %s", st, r->stats.residual,
               st ? vehl_last_error() : "");
    if (st) continue;
    if (k == 0) { ref = r->eps / F[k]; continue; }
    snprintf(name, sizeof name, "light load HS F = %g: eps / F", F[k]);
    check_close(name, r->eps / F[k], ref, 1e-9, 0, "the linear light-load limit (eps / F at F = "
                "1e-12; the deformation's share ~ F; measured 2.9e-10)");
  }
  vehl_result_free(r);
  vehl_workspace_free(w);
}

/* A supply angle whose cold load continuation fails: HS at the Fig. 3 point, supply 230 and 240
   deg (the load at 270). Before session 10 these stopped after the whole cold machinery (N = 1024,
   230 deg: 6 min, 7553 Newton iterations, stalled at 18.6 % of the load with 7 folds); a warm sweep
   from the default supply reached them. The cold solve now continues in theta_supply from the
   default supply when the load continuation fails: the same state as a sweep in 1-degree steps */
static void test_supply_path(void)
{
  const size_t N = 256;
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  const double target[2] = {230, 240};
  double eps_cold[2] = {NAN, NAN};
  for (int k = 0; k < 2; k++) {
    vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
    p.theta_supply = target[k] * M_PI / 180;
    int st = vehl_solve(w, &p, &o, r);
    char name[96];
    snprintf(name, sizeof name, "supply %g deg: the cold solve converges", target[k]);
    check_true(name, st == 0 && r->stats.supply_steps > 0, "status %d, %zu steps in theta_supply "
               "(needed: the load continuation at %g deg fails); %s", st, r->stats.supply_steps,
               target[k], st ? vehl_last_error() : "");
    eps_cold[k] = r->eps;
  }
  /* the reference: warm solves in 1-degree steps from the default supply */
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
  int st = vehl_solve(w, &p, &o, r);
  for (int deg = 91; deg <= 240 && !st; deg++) {
    p.theta_supply = deg * M_PI / 180;
    st = vehl_solve_warm(w, &p, &o, r);
    for (int k = 0; k < 2; k++)
      if (deg == (int)target[k] && !st) {
        char name[96];
        snprintf(name, sizeof name, "supply %g deg: eps against the 1-degree warm sweep",
                 target[k]);
        check_close(name, eps_cold[k], r->eps, 1e-9, 0, "independent path: warm solves from "
                    "90 deg in 1-degree steps (Newton tolerance 1e-10; measured 4e-11)");
      }
  }
  check_true("supply 90 .. 240 deg: the 1-degree warm sweep converges", st == 0, "status %d", st);
  vehl_result_free(r);
  vehl_workspace_free(w);
}

void test_ehl(void)
{
  test_supply_path();
  test_light_load();
  test_fig2_properties();
  test_equivariance();
  test_jacobian();
  test_bad_input();
  test_no_film();
  test_io_atomic();
}
