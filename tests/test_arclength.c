/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_arclength.c: folds, coexisting steady states, branch tracking (issue 11)

HS, w_B = 0.2, w_J = -0.4 at N = 128: the load curve F = 2e-3 .. 4e-3 is an S with two folds.
Checks: the arclength trace finds both folds; every traced point passes the solver's residual
test; the middle branch (between the folds) is unreachable and the outer ones reachable; natural
load sweeps (independent of the arclength code) jump exactly in the intervals that contain the
folds and report it, a smooth sweep reports nothing; a cold solve whose load continuation meets a
fold (F = 4e-3, w_J = -0.25, stalled at 86 % before) converges at the target load.
*/
#include "check.h"
#include "vehl.h"
#include "vehl_arclength.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

#define FW 1e5 /* W = F E0 R_B [N/m] */

void test_arclength(void)
{
  const size_t N = 128;
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_solver_opts opt = vehl_solver_opts_default();
  vehl_params base = vehl_params_paper(VEHL_PAIR_HS, 2e-3, 0.2, -0.4, N);
  vehl_arclength_opts ao = vehl_arclength_opts_default();
  ao.quiet = 1;
  ao.keep_states = 1;
  vehl_trace *t = vehl_trace_alloc(N, ao.max_points);
  int st = vehl_arclength_run(w, &base, vehl_sweep_set_load, 2e-3 * FW, 4e-3 * FW, &opt, &ao, t);
  check_true("arclength trace reaches F = 4e-3", st == 0 && t->reached, "status %d, %zu points", st,
             t->n);
  check_true("arclength: two folds on the S-curve", t->nfold == 2, "%zu folds", t->nfold);
  if (t->nfold == 2) {
    /* own frozen values (this code, N = 128, 2025); the sweeps below bracket them independently */
    check_close("fold 1 (light-load branch ends) F", t->fold[0].lambda / FW, 3.0862946932e-03, 1e-7, 0,
                "own arclength N = 128 (frozen)");
    check_close("fold 2 (heavy-load branch ends) F", t->fold[1].lambda / FW, 2.8571942257e-03, 1e-7, 0,
                "own arclength N = 128 (frozen)");
    check_true("fold 1 located to 1e-8 in F", t->fold[0].lambda_change / FW < 1e-8, "%.1e",
               t->fold[0].lambda_change / FW);
    check_true("fold 2 located to 1e-8 in F", t->fold[1].lambda_change / FW < 1e-8, "%.1e",
               t->fold[1].lambda_change / FW);
  }
  double maxres = 0;
  int reach_ok = 1;
  for (size_t k = 0; k < t->n; k++) {
    maxres = fmax(maxres, t->residual[k]);
    if (!t->is_fold[k]) reach_ok &= t->reachable[k] == (t->branch[k] != 1);
  }
  check_true("every traced point (both branches, the folds) passes the residual test",
             maxres <= opt.tol, "max residual %.2e (tol %.0e)", maxres, opt.tol);
  check_true("middle branch unreachable, outer branches reachable", reach_ok, "%zu points", t->n);
  /* sweeps: up across fold 1, down across fold 2, one smooth */
  enum { NP = 4 };
  double up[NP] = {2.9e-3 * FW, 3.0e-3 * FW, 3.1e-3 * FW, 3.2e-3 * FW};
  double dn[NP] = {3.2e-3 * FW, 2.9e-3 * FW, 2.8e-3 * FW, 2.7e-3 * FW}; /* from the heavy-load branch (a cold solve at 3.0e-3 lands on the light-load one) */
  double sm[NP] = {2.0e-3 * FW, 2.1e-3 * FW, 2.2e-3 * FW, 2.3e-3 * FW};
  vehl_sweep *s = vehl_sweep_alloc(NP);
  s->quiet = 1;
  vehl_result *r = vehl_result_alloc(N);
  vehl_sweep_run(w, &base, vehl_sweep_set_load, up, NP, &opt, s, NULL, NULL);
  check_true("upward sweep reports one jump, between F = 3.0e-3 and 3.1e-3 (fold 1 at 3.086e-3)",
             s->jumps == 1 && s->jumped[2] == 1 && s->branch[3] == 1, "%zu jumps", s->jumps);
  double dist = 0;
  for (int k = 0; k < NP; k++) {
    double best = INFINITY;
    for (size_t j = 0; j + 1 < t->n; j++)
      if ((up[k] - t->lambda[j]) * (up[k] - t->lambda[j + 1]) <= 0 &&
          !vehl_arclength_solve_on(w, &base, vehl_sweep_set_load, t, j, up[k], &opt, r))
        best = fmin(best, fabs(r->h_min - s->q[VEHL_Q_H_MIN][k]) / s->q[VEHL_Q_H_MIN][k]);
    dist = fmax(dist, best);
  }
  check_true("upward sweep points lie on the arclength trace", dist < 1e-8,
             "largest relative h_min distance %.1e", dist);
  vehl_sweep_run(w, &base, vehl_sweep_set_load, dn, NP, &opt, s, NULL, NULL);
  check_true("downward sweep reports one jump, between F = 2.9e-3 and 2.8e-3 (fold 2 at 2.857e-3)",
             s->jumps == 1 && s->jumped[2] == 1, "%zu jumps", s->jumps);
  vehl_sweep_run(w, &base, vehl_sweep_set_load, sm, NP, &opt, s, NULL, NULL);
  check_true("a sweep along one branch reports no jump", s->jumps == 0, "%zu jumps", s->jumps);
  /* coarse steps across the speed fold (F = 2.95e-3: in w_B between 0.205 and 0.215 at N = 128):
     the secant through 0.1 and 0.205 happened to predict the other branch at 0.3, so the
     departure test passed the jump silently (found by an audit, session 9; N = 1024: h_min at
     0.205 1.0585e-5 m going up, 1.2748e-5 going down); the backward check (vehl_sweep.c,
     reverse_check) reports it, both ways, and a fine sweep reports the one fold it crosses */
  {
    vehl_params sb = vehl_params_paper(VEHL_PAIR_HS, 2.95e-3, 0.2, -0.4, N);
    const double tau = vehl_params_tau(&sb);
    double wu[3] = {0.1, 0.205, 0.3}, wd[3] = {0.3, 0.205, 0.1}, wf[41];
    vehl_params pu[3], pd[3], pf[41];
    for (int k = 0; k < 3; k++) {
      pu[k] = pd[k] = sb;
      pu[k].omega_B = wu[k] / tau;
      pd[k].omega_B = wd[k] / tau;
    }
    for (int k = 0; k < 41; k++) { wf[k] = 0.1 + 0.005 * k; pf[k] = sb; pf[k].omega_B = wf[k] / tau; }
    vehl_sweep *s3 = vehl_sweep_alloc(41);
    s3->quiet = 1;
    vehl_sweep_run_points(w, pu, wu, 3, &opt, s3, NULL, NULL);
    const double hu = s3->q[VEHL_Q_H_MIN][1];
    check_true("coarse w_B sweep up 0.1, 0.205, 0.3 across the fold: one jump, at the last point",
               s3->jumps == 1 && s3->jumped[2] == 1 && s3->branch[2] == 1, "%zu jumps", s3->jumps);
    vehl_sweep_run_points(w, pd, wd, 3, &opt, s3, NULL, NULL);
    const double hd = s3->q[VEHL_Q_H_MIN][1];
    check_true("coarse w_B sweep down 0.3, 0.205, 0.1 across the fold: one jump, at the last point",
               s3->jumps == 1 && s3->jumped[2] == 1 && s3->branch[2] == 1, "%zu jumps", s3->jumps);
    check_true("w_B = 0.205 reached up and down: two coexisting states (h_min differs by > 5 %)",
               fabs(hu - hd) > 0.05 * hd, "h_min %.5g up, %.5g down", hu, hd);
    vehl_sweep_run_points(w, pf, wf, 41, &opt, s3, NULL, NULL);
    size_t kj = 0;
    for (size_t k = 0; k < 41; k++) if (s3->jumped[k]) kj = k;
    check_true("fine w_B sweep 0.1 .. 0.3 (41 points): one jump, between 0.205 and 0.215",
               s3->jumps == 1 && wf[kj] >= 0.2075 && wf[kj] <= 0.2175, "%zu jumps, at w_B = %g",
               s3->jumps, wf[kj]);
    vehl_sweep_free(s3);
  }
  /* a point solved afresh after a stopped one is checked back to the last solved point (HS,
     F = 3.22e-3, N = 512, w_J = -0.1 .. -0.5: -0.22 stops, -0.26 was solved cold onto another
     branch with jumped = 0; audit, session 9; the states coexist there: going down -0.26 ->
     -0.22 jumps, h_min 4.65e-6 -> 2.14e-6 m). Now the point after the stop is counted as a
     jump unless the backward solve returns to the last solved state */
  {
    const size_t N5 = 512;
    vehl_params sb = vehl_params_paper(VEHL_PAIR_HS, 3.22e-3, 0.2, -0.4, N5);
    const double tau = vehl_params_tau(&sb);
    double wj[11];
    vehl_params pt[11];
    for (int k = 0; k < 11; k++) { wj[k] = -0.1 - 0.04 * k; pt[k] = sb; pt[k].omega_J = wj[k] / tau; }
    vehl_workspace *w5 = vehl_workspace_alloc(N5);
    vehl_sweep *s5 = vehl_sweep_alloc(11);
    s5->quiet = 1;
    vehl_sweep_run_points(w5, pt, wj, 11, &opt, s5, NULL, NULL);
    int after = -1;
    for (int k = 1; k < 11; k++)
      if (s5->status[k - 1] != 0 && s5->status[k] == 0) { after = k; break; }
    check_true("w_J sweep F = 3.22e-3, N = 512: a point stops, the next solved one is counted as "
               "a jump (its continuity across the stop not verified)",
               after > 0 && s5->jumped[after] == 1, "first point after a stop %d, jumped %d",
               after, after > 0 ? s5->jumped[after] : -1);
    vehl_sweep_free(s5);
    vehl_workspace_free(w5);
  }
  /* a supply-angle sweep (HS at the Fig. 3 point, N = 128, 95 .. 100 deg, 25 points): one state
     at every point, but the discrete state steps where the supply arc moves to the next arc,
     which the slope ratio took for a jump (2 here, 10 at N = 1024; audit, session 9); the
     backward solve returns to the state each step started from: no jump */
  {
    vehl_params sb = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
    double th[25];
    vehl_params pt[25];
    for (int k = 0; k < 25; k++) {
      th[k] = 95 + 5.0 * k / 24;
      pt[k] = sb;
      pt[k].theta_supply = th[k] * M_PI / 180;
    }
    vehl_sweep *s4 = vehl_sweep_alloc(25);
    s4->quiet = 1;
    int nf = vehl_sweep_run_points(w, pt, th, 25, &opt, s4, NULL, NULL);
    check_true("theta_supply sweep 95 .. 100 deg (the supply arc moves twice): no jump reported",
               nf == 0 && s4->jumps == 0, "%d stopped, %zu jumps", nf, s4->jumps);
    vehl_sweep_free(s4);
  }
  /* the cold solve that stalled at a fold */
  vehl_params hard = vehl_params_paper(VEHL_PAIR_HS, 4e-3, 0.2, -0.25, N);
  st = vehl_solve(w, &hard, &opt, r);
  check_true("cold solve F = 4e-3, w_J = -0.25 (stalled at 86 % before) converges at the target",
             st == 0 && r->stats.residual <= opt.tol && r->stats.load_fraction == 1,
             "status %d, residual %.2e, %zu fold(s) gone around", st, r->stats.residual,
             r->stats.folds);
  if (st == 0)
    check_close("cold solve F = 4e-3, w_J = -0.25: chi_B", r->chi_B, 3.32142e-03, 1e-5, 0,
                "own solve N = 128 (frozen; the arclength trace from F = 1e-3 ends at 3.321419e-3)");
  /* the stability map's HS points at |w_J| = 0.25, N = 128 (figures/stability.c): from the
     light load the curve of the 128-arc problem folds back and forth and ends at the film's
     validity limit (F = 4.18e-3); the solution exists at F = 5.62e-3 on another branch, reached
     from the solution on 256 arcs (vehl_solve's start from 2N); at F = 1e-2 neither start gives
     a steady state on 128 arcs: a stop with the reason, not a result */
  if (N == 128) {
    vehl_workspace *w2 = vehl_workspace_alloc(2 * N);
    vehl_result *r2 = vehl_result_alloc(2 * N);
    const double Fm = 1e-4 * pow(100.0, 7 / 8.0);
    vehl_params pm = vehl_params_paper(VEHL_PAIR_HS, Fm, 0.2, -0.25, N);
    vehl_params pm2 = vehl_params_paper(VEHL_PAIR_HS, Fm, 0.2, -0.25, 2 * N);
    st = vehl_solve(w, &pm, &opt, r);
    int st2 = w2 && r2 ? vehl_solve(w2, &pm2, &opt, r2) : VEHL_ENOMEM;
    check_true("stability map HS F = 5.62e-3, |w_J| = 0.25, N = 128 (stopped before) converges",
               st == 0 && st2 == 0 && r->stats.residual <= opt.tol, "status %d (N = 256: %d), "
               "residual %.2e: %s", st, st2, r->stats.residual, st ? vehl_last_error() : "");
    if (st == 0 && st2 == 0)
      check_close("stability map HS F = 5.62e-3, |w_J| = 0.25: eps at N = 128 vs N = 256",
                  r->eps, r2->eps, 5e-3, 0, "in-process cold solve on 256 arcs; tolerance: the "
                  "grid error of 128 arcs");
    vehl_params ph = vehl_params_paper(VEHL_PAIR_HS, 1e-2, 0.2, -0.25, N);
    vehl_clear_error();
    st = vehl_solve(w, &ph, &opt, r);
    check_true("stability map HS F = 1e-2, |w_J| = 0.25, N = 128: stops at the film's validity "
               "limit, and says so", st == VEHL_ENOFILM && strstr(vehl_last_error(),
               "no steady state at W = 1000 N/m within h_min/c >= 0.001 along the traced branch"),
               "status %d: %s", st, vehl_last_error());
    vehl_result_free(r2);
    vehl_workspace_free(w2);
  }
  /* the cold solve that stalled at 99.7 % of the load at N = 512 (issue 11): F = 6.35e-3 lies
     just past the upper fold of a second S-curve (folds at F = 6.3458e-3 and 5.8293e-3 by an
     arclength trace from F = 5e-3 to 7e-3 at N = 512); the load continuation goes around both
     and lands on the heavy-load branch, whose h_min/c the trace brackets at the neighbouring
     points F = 6.2133e-3 (0.0148715) and 6.3864e-3 (0.0146767) */
  {
    const size_t N5 = 512;
    vehl_workspace *w5 = vehl_workspace_alloc(N5);
    vehl_result *r5 = vehl_result_alloc(N5);
    vehl_params p5 = vehl_params_paper(VEHL_PAIR_HS, 6.35e-3, 0.2, -0.4, N5);
    st = w5 && r5 ? vehl_solve(w5, &p5, &opt, r5) : VEHL_ENOMEM;
    check_true("cold solve F = 6.35e-3, w_J = -0.4, N = 512 (stalled at 99.7 % before) converges "
               "around 2 folds", st == 0 && r5->stats.residual <= opt.tol && r5->stats.folds == 2,
               "status %d, residual %.2e, %zu fold(s)", st, st ? NAN : r5->stats.residual,
               st ? 0 : r5->stats.folds);
    if (st == 0)
      check_true("cold solve F = 6.35e-3: on the heavy-load branch (h_min/c within the trace's "
                 "bracket 0.0146767 ... 0.0148715)", r5->h_min / p5.c > 0.0146767 &&
                 r5->h_min / p5.c < 0.0148715, "h_min/c = %.7f", r5->h_min / p5.c);
    vehl_result_free(r5);
    vehl_workspace_free(w5);
  }
  vehl_result_free(r);
  vehl_sweep_free(s);
  vehl_trace_free(t);
  vehl_workspace_free(w);
}
