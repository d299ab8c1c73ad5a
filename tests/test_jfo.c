/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_jfo.c: mass-conserving (JFO) cavitation and the supply groove (issue 14)

- The 1-D pocket bearing with cavitation and reformation on a prescribed film (standalone
  vehl_reynolds_jfo_solve): closed form derived here (data/reference/jfo_pocket_1d.md), error and
  observed order; the flux is constant across rupture and reformation to round-off.
- Coupled solver, rigid bodies at a prescribed eccentricity: JFO with the groove at the maximum
  film equals the Reynolds solution (the limit in which they must agree); the coupled JFO equals
  the standalone fixed-film JFO on the same film (two solution paths); a groove in the diverging
  gap gives a reformation inside the film and differs from Reynolds.
- Coupled solver, HS at the Fig. 3 point: JFO and Reynolds with the groove found at the maximum
  film agree; mass balance and net groove flow; power balance; supply pressure imposed.
- Bad input (groove with the Reynolds model, N above the dense limit, negative pressure).
*/
#include "check.h"
#include "vehl.h"
#include "vehl_arclength.h"
#include "vehl_solver_impl.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the closed form of data/reference/jfo_pocket_1d.md: x from the groove centre, lands h1
   (0 < x < a) and h3 (b < x < L), pocket h2, groove pressure pg at x = 0 and x = L */
static double pocket_exact(double x, double a, double b, double L, double K, double pg,
                           double h1, double h2, double h3, double *theta, double *xr)
{
  const double q1 = h1 + K * h1 * h1 * h1 * pg / a;
  const double s2 = (h2 - q1) / (K * h2 * h2 * h2), s3 = (h3 - q1) / (K * h3 * h3 * h3);
  const double Pb = pg - s3 * (L - b);
  *xr = b - Pb / s2;
  *theta = 1;
  if (x < a) return pg * (1 - x / a);
  if (x < *xr) { *theta = q1 / h2; return 0; }
  if (x < b) return s2 * (x - *xr);
  return Pb + s3 * (x - b);
}

static double pocket_error(size_t N, double *qspread, double *terr, double *xr_err, int *st)
{
  const double K = 1, pg = 0.1, h1 = 1, h2 = 2, h3 = 1;
  vehl_reynolds R = {N, 2 * M_PI / N, K, 1.0, 0, VEHL_CAV_JFO, 1, pg};
  double *h = malloc(N * sizeof(double)), *x = calloc(N, sizeof(double));
  double *w = malloc(VEHL_REYNOLDS_WORK(N) * sizeof(double));
  if (!h || !x || !w) { free(h); free(x); free(w); *st = VEHL_ENOMEM; return NAN; }
  const size_t jA = (size_t)lround(0.3 * N), jB = (size_t)lround(0.7 * N);
  for (size_t i = 0; i < N; i++) h[i] = i < jA ? h1 : i < jB ? h2 : h3;
  size_t it;
  double res;
  *st = vehl_reynolds_jfo_solve(&R, h, x, 1e-13, 10 * N, w, &it, &res);
  /* the 1-D domain runs from the groove arc's centre (x = 0) once round (x = L = 2 pi); the
     steps sit on the arc ends jA, jB */
  const double dth = R.dth, a = jA * dth - dth / 2, b = jB * dth - dth / 2, L = 2 * M_PI;
  double ep = 0, pm = 0, et = 0, xr = 0, xrn = NAN;
  for (size_t i = 0; i < N; i++) {
    double th, pe = pocket_exact(i * dth, a, b, L, K, pg, h1, h2, h3, &th, &xr);
    ep = fmax(ep, fabs(vehl_jfo_p(x[i]) - pe));
    pm = fmax(pm, pe);
    et += fabs(vehl_jfo_theta(x[i]) - th) * dth / L;
    if (i > 0 && x[i - 1] < 0 && x[i] > 0) xrn = i * dth - dth / 2; /* reformation arc end */
  }
  double qmin = INFINITY, qmax = -INFINITY;
  for (size_t i = 0; i < N; i++) { /* every arc end (the groove is arc 0: ends 0+1/2 .. N-1/2) */
    double q = vehl_reynolds_jfo_flux(&R, h, x, i);
    qmin = fmin(qmin, q);
    qmax = fmax(qmax, q);
  }
  *qspread = (qmax - qmin) / fabs(qmax);
  *terr = et;
  *xr_err = fabs(xrn - xr);
  free(h); free(x); free(w);
  return ep / pm;
}

static int solve(vehl_params *par, vehl_result **r, double tol)
{
  vehl_solver_opts o = vehl_solver_opts_default();
  o.tol = tol;
  vehl_workspace *ws = vehl_workspace_alloc(par->N);
  *r = vehl_result_alloc(par->N);
  int st = vehl_solve(ws, par, &o, *r);
  vehl_workspace_free(ws);
  return st;
}

static double pdiff(const vehl_result *a, const vehl_result *b)
{
  double d = 0, m = 0;
  for (size_t i = 0; i < a->N; i++) { d = fmax(d, fabs(a->p[i] - b->p[i])); m = fmax(m, a->p[i]); }
  return d / m;
}

void test_jfo(void)
{
  /* 1. the 1-D pocket bearing, closed form */
  double q1, q2, t1, t2, x1, x2;
  int s1, s2;
  double e1 = pocket_error(1600, &q1, &t1, &x1, &s1), e2 = pocket_error(3200, &q2, &t2, &x2, &s2);
  check_true("JFO alone, 1-D pocket: fixed-film Newton converges (N = 1600, 3200)", !s1 && !s2,
             "status %d, %d", s1, s2);
  check_close("JFO alone, 1-D pocket, N = 3200: max |p - closed form| / max p", e2, 0, 0, 1e-3,
              "closed form, data/reference/jfo_pocket_1d.md (derived; first-order front)");
  check_close("JFO alone, 1-D pocket: observed order of p (N = 1600 -> 3200)", log2(e1 / e2), 1.0,
              0, 0.1, "first order: the reformation front is located to one arc");
  check_close("JFO alone, 1-D pocket, N = 3200: mean |theta - closed form|", t2, 0, 0, 3e-4,
              "closed form theta = q1/h2 in the cavity (measured 1.1e-4)");
  check_close("JFO alone, 1-D pocket, N = 3200: reformation front error [rad]", x2, 0, 0,
              2 * 2 * M_PI / 3200, "closed form x_r; within two arcs");
  check_close("JFO alone, 1-D pocket, N = 3200: flux spread / flux over all arc ends", q2, 0, 0,
              1e-12, "mass conservation across rupture and reformation (exact for the scheme)");

  /* 2. rigid bodies at a prescribed eccentricity (groove default: opposite the line of centres,
     the maximum film) */
  const size_t N = 256;
  vehl_params par = vehl_params_default();
  par.bearing = vehl_material_rigid();
  par.prescribe_e = 1;
  par.ex = 0.31 * par.c;
  par.ey = -0.52 * par.c;
  par.N = N;
  vehl_result *rr = NULL, *rj = NULL, *rd = NULL, *rdr = NULL;
  int st = solve(&par, &rr, 1e-12);
  par.cavitation = VEHL_CAV_JFO;
  st |= solve(&par, &rj, 1e-12);
  check_true("rigid, prescribed e: Reynolds and JFO solves converge", st == 0, "status %d", st);
  check_close("rigid, groove at the maximum film: max |p_JFO - p_Reynolds| / p_max", pdiff(rr, rj),
              0, 0, 1e-10, "the limit in which JFO and Reynolds agree (same discrete problem "
              "when the cavity ends at the groove in a diverging film)");
  check_close("rigid, JFO: flux spread / flux across rupture and reformation",
              rj->q_dev / fabs(rj->q_film), 0, 0, 1e-12, "mass conservation (exact for the scheme)");
  check_close("rigid, JFO: net flow drawn through the groove / flux", rj->q_groove / rj->q_through,
              0, 0, 1e-12, "no side leakage: what enters the groove leaves it");
  check_true("rigid, JFO: one cavity, reformation at the groove, film fraction in (0, 1]",
             rj->cavities == 1 && rj->film_fraction_min > 0 && rj->film_fraction_min < 1,
             "cavities %d, theta_min %g, rupture %g deg, reformation %g deg", rj->cavities,
             rj->film_fraction_min, rj->theta_rupture * 180 / M_PI, rj->theta_reform * 180 / M_PI);
  /* the same film through the standalone fixed-film JFO */
  {
    const double RJ = par.R_B - par.c, ubar = 0.5 * (par.omega_B * par.R_B + par.omega_J * RJ);
    const double ps = 1e3;
    const double ths = atan2(par.ey, par.ex) + M_PI;
    size_t sup = (size_t)floor(fmod(ths + 4 * M_PI, 2 * M_PI) / (2 * M_PI / N)) % N;
    vehl_reynolds R = vehl_reynolds_make(N, par.c, par.R_B, par.eta, ubar, ps, sup, VEHL_CAV_JFO);
    double *h = malloc(N * sizeof(double)), *x = calloc(N, sizeof(double));
    double *wk = malloc(VEHL_REYNOLDS_WORK(N) * sizeof(double));
    for (size_t i = 0; i < N; i++) h[i] = rj->h[i] / par.c;
    size_t it;
    double res;
    int s3 = vehl_reynolds_jfo_solve(&R, h, x, 1e-13, 20 * N, wk, &it, &res);
    double d = 0, m = 0, dt = 0;
    for (size_t i = 0; i < N; i++) {
      d = fmax(d, fabs(ps * vehl_jfo_p(x[i]) - rj->p[i]));
      m = fmax(m, rj->p[i]);
      dt = fmax(dt, fabs(vehl_jfo_theta(x[i]) - rj->film[i]));
    }
    check_true("rigid: standalone fixed-film JFO converges", s3 == 0, "status %d, %zu steps", s3, it);
    check_close("rigid: coupled JFO vs standalone fixed-film JFO, max |dp| / p_max", d / m, 0, 0,
                1e-9, "two solution paths of one discrete problem");
    check_close("rigid: coupled JFO vs standalone fixed-film JFO, max |d theta|", dt, 0, 0, 1e-9,
                "two solution paths of one discrete problem");
    free(h); free(x); free(wk);
  }
  /* a groove in the diverging gap, 20 deg past the minimum film (u_bar < 0: clockwise): JFO's film
     ruptures just after the groove and reforms inside the film (measured: p_max 14 Pa against
     Reynolds' 81 Pa, whose full film starts at the supply); Reynolds cannot represent it */
  {
    const double thmin = atan2(par.ey, par.ex); /* minimum film */
    par.theta_supply = thmin - 20 * M_PI / 180;
    par.cavitation = VEHL_CAV_JFO;
    st = solve(&par, &rd, 1e-12);
    par.cavitation = VEHL_CAV_REYNOLDS;
    st |= solve(&par, &rdr, 1e-12);
    check_true("rigid, groove in the diverging gap: JFO and Reynolds converge", st == 0,
               "status %d", st);
    const double gdist = fabs(remainder(rd->theta_reform - par.theta_supply, 2 * M_PI));
    check_true("rigid, groove in the diverging gap: JFO reforms inside the film (> 30 deg from "
               "the groove)", rd->cavities >= 1 && gdist > 30 * M_PI / 180,
               "reformation at %.1f deg, groove at %.1f deg", rd->theta_reform * 180 / M_PI,
               fmod(par.theta_supply + 4 * M_PI, 2 * M_PI) * 180 / M_PI);
    check_close("rigid, groove in the diverging gap: JFO flux spread / flux",
                rd->q_dev / fabs(rd->q_film), 0, 0, 1e-12, "mass conservation");
    check_true("rigid, groove in the diverging gap: JFO and Reynolds differ (> 10 % in p_max)",
               fabs(rd->p_max - rdr->p_max) > 0.1 * rdr->p_max, "p_max JFO %g, Reynolds %g Pa",
               rd->p_max, rdr->p_max);
    par.theta_supply = NAN;
  }
  vehl_result_free(rr); vehl_result_free(rj); vehl_result_free(rd); vehl_result_free(rdr);

  /* 3. HS at the Fig. 3 point, groove at the maximum film of the solution (fixed point) */
  {
    vehl_params hp = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
    vehl_solver_opts o = vehl_solver_opts_default();
    o.tol = 1e-12; /* the flux is checked to 1e-12 below: the arc residual is the flux difference,
                      so the state is solved to that level (at tol 1e-10 the spread is up to 2e-12) */
    vehl_workspace *ws = vehl_workspace_alloc(N);
    vehl_result *a = vehl_result_alloc(N), *b = vehl_result_alloc(N);
    double tha, thb;
    size_t ra, rb;
    int sa = vehl_solve_supply_maxfilm(ws, &hp, &o, a, &ra, &tha);
    hp.cavitation = VEHL_CAV_JFO;
    int sb = vehl_solve_supply_maxfilm(ws, &hp, &o, b, &rb, &thb);
    check_true("HS Fig. 3 point, supply at the maximum film: Reynolds and JFO converge",
               !sa && !sb, "status %d (%zu solves), %d (%zu solves)", sa, ra, sb, rb);
    check_close("HS, groove at the maximum film: JFO supply angle = Reynolds' [deg]",
                thb * 180 / M_PI, tha * 180 / M_PI, 0, 1e-9, "same fixed point");
    check_close("HS, groove at the maximum film: eps JFO vs Reynolds", b->eps, a->eps, 1e-9, 0,
                "the limit in which JFO and Reynolds agree");
    check_close("HS, groove at the maximum film: chi_B JFO vs Reynolds", b->chi_B, a->chi_B, 1e-9,
                0, "the limit in which JFO and Reynolds agree");
    check_close("HS, JFO: flux spread / flux across rupture and reformation",
                b->q_dev / fabs(b->q_film), 0, 0, 1e-12, "mass conservation");
    check_close("HS, JFO: power balance (P_in - D_film - P_vd) / P_in",
                (b->P_in - b->D_film - b->P_vd_B - b->P_vd_J) / b->P_in, 0, 0, 1e-10,
                "power balance, MODEL.md s. 5");
    /* a supply pressure: imposed on the groove, still mass-conserving */
    hp.theta_supply = thb;
    hp.supply_pressure = 50;    /* Pa, 4.5 % of p_s */
    hp.supply_width = 10 * M_PI / 180;
    int sc = vehl_solve(ws, &hp, &o, b);
    size_t ig = (size_t)floor(thb / (2 * M_PI / N)) % N;
    check_true("HS, JFO, 10 deg groove at 50 Pa: converges", sc == 0, "status %d", sc);
    check_close("HS, JFO, 10 deg groove at 50 Pa: pressure at the groove centre [Pa]", b->p[ig], 50,
                1e-12, 0, "imposed (flooded groove)");
    /* here the flux (-2e-7 m^2/s) is a difference of Poiseuille and Couette terms of up to
       |u_bar| h_max (5e-6 m^2/s): its round-off is relative to that scale (measured spread
       1.7e-12 of the flux itself, 3e-14 of the scale) */
    double hmax = 0;
    for (size_t i = 0; i < N; i++) hmax = fmax(hmax, b->h[i]);
    check_close("HS, JFO, 10 deg groove at 50 Pa: flux spread / (|u_bar| h_max)",
                b->q_dev / (fabs(b->u_bar) * hmax), 0, 0, 1e-12,
                "mass conservation, to the round-off of the flux's terms");
    /* bad input */
    vehl_error_handler_t *old = vehl_set_error_handler(NULL);
    /* the arclength continuation works on the Reynolds complementarity problem: with JFO it
       corrupted the heap (its active-set count wrapped; found by an audit, session 9, hs.ini
       with supply.pressure = 1000 Pa: SIGSEGV, a temporary file left); refused now */
    {
      vehl_trace *tr = vehl_trace_alloc(N, 10);
      vehl_arclength_opts ao = vehl_arclength_opts_default();
      ao.quiet = 1;
      int sa = tr ? vehl_arclength_run(ws, &hp, vehl_sweep_set_load, hp.W, 1.1 * hp.W, &o, &ao, tr)
                  : VEHL_ENOMEM;
      check_true("JFO: the arclength continuation refused (Reynolds or no cavitation only)",
                 sa == VEHL_EINVAL && strstr(vehl_last_error(), "cavitation = jfo has no "
                                             "arclength"), "status %d: %s", sa, vehl_last_error());
      vehl_trace_free(tr);
    }
    vehl_set_error_handler(old);
    {
      const size_t NJ = 256;
      double eps[3];
      int sj = 0;
      const double pg[3] = {990, 1000, 1010};
      vehl_workspace *wj = vehl_workspace_alloc(NJ);
      vehl_result *rj = vehl_result_alloc(NJ);
      for (int k = 0; k < 3; k++) {
        vehl_params q = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, NJ);
        q.cavitation = VEHL_CAV_JFO;
        q.supply_pressure = pg[k];
        int sk = vehl_solve(wj, &q, &o, rj);
        sj |= sk;
        eps[k] = sk ? NAN : rj->eps;
      }
      check_true("HS, JFO, groove at 990, 1000, 1010 Pa (the continuation stalls there): solved",
                 sj == 0, "status %d", sj);
      check_close("HS, JFO at 1000 Pa: eps vs the mean of 990 and 1010 Pa", eps[1],
                  0.5 * (eps[0] + eps[2]), 0, 1e-5, "smooth in the supply pressure (measured 7e-7 "
                  "here; the eps step per 10 Pa is 3.2e-3, a jump of state would be larger: "
                  "1.7766, 1.7798, 1.7830 at N = 1024)");
      vehl_result_free(rj);
      vehl_workspace_free(wj);
    }
    old = vehl_set_error_handler(NULL);
    hp.N = 4096;
    check_true("JFO on N = 4096 is refused (dense path only)", vehl_params_check(&hp) == VEHL_EINVAL,
               "%s", vehl_last_error());
    hp.N = N;
    hp.supply_pressure = -1;
    check_true("negative supply pressure is refused", vehl_params_check(&hp) == VEHL_EINVAL, "%s",
               vehl_last_error());
    hp.supply_pressure = 50;
    hp.cavitation = VEHL_CAV_REYNOLDS;
    check_true("a groove of finite width with Reynolds cavitation is refused",
               vehl_params_check(&hp) == VEHL_EINVAL, "%s", vehl_last_error());
    vehl_set_error_handler(old);
    vehl_result_free(a); vehl_result_free(b);
    vehl_workspace_free(ws);
  }

  /* 6. the supply pressure's path (audit, session 10): rigid bodies, W = 50 N/m, a one-arc
     groove at 2000 Pa, N = 256. The Newton from the Reynolds solution crawls (one arc changing
     state an iteration: the Reynolds film is cavitated on far more arcs than this one) and the
     load continuation stalls at 95 % of the load where the film starts to rupture: the solve
     stopped (status 2; at N = 512 too). Now it goes from the Reynolds solution through JFO at
     supply pressure 0 and steps in the supply pressure; against an independent path, warm steps
     in the load from a full film at 40 N/m to 50 N/m at 2000 Pa (0.25 N/m each, warm only: no
     cold fallback; steps of 1 N/m fail near 50, where the cavitated set alternates between 3 and
     4 arcs from one load to the next; from above, 60 -> 50 N/m, the same state) */
  {
    const size_t N = 256;
    vehl_params q = vehl_params_default();
    q.N = N;
    q.bearing = vehl_material_rigid();
    q.journal = vehl_material_rigid();
    q.cavitation = VEHL_CAV_JFO;
    q.supply_pressure = 2000;
    q.W = 50;
    vehl_workspace *wc = vehl_workspace_alloc(N), *wsw = vehl_workspace_alloc(N);
    vehl_result *rc = vehl_result_alloc(N), *rs = vehl_result_alloc(N);
    const vehl_solver_opts o = vehl_solver_opts_default();
    int sc = vehl_solve(wc, &q, &o, rc);
    int ss = 0;
    double Wstop = 40;
    for (int k = 0; k <= 40 && !ss; k++) {
      q.W = 40 + 0.25 * k;
      ss = k ? vehl_solve_warm(wsw, &q, &o, rs) : vehl_solve(wsw, &q, &o, rs);
      if (!k) wsw->warm_only = 1; /* from here warm steps only */
      if (!ss) Wstop = q.W;
    }
    check_true("JFO, rigid, W = 50 N/m, groove at 2000 Pa: the cold solve and the warm load steps "
               "converge", sc == 0 && ss == 0, "cold %d, steps %d (last W reached %g N/m)", sc, ss,
               Wstop);
    if (sc == 0 && ss == 0) {
      const double de = hypot(rc->ex - rs->ex, rc->ey - rs->ey) / hypot(rs->ex, rs->ey);
      /* measured 7.3e-12 */
      check_close("JFO, rigid, W = 50 N/m, 2000 Pa: cold solve vs warm load steps, |de| / e", de,
                  0, 0, 1e-9, "warm steps in W from a full film at 40 N/m (their own path); the "
                  "film ruptures near 46 N/m (attitude -77.4 deg at 50)");
    }
    vehl_result_free(rc); vehl_result_free(rs);
    vehl_workspace_free(wc); vehl_workspace_free(wsw);
  }
}
