/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_continuation.c: the driver — start, load continuation, grid sequencing, warm starts

A cold solve starts where the rigid bearing would run (half-Sommerfeld estimate) and continues in
load (tangent predictor; an intermediate load is solved to VEHL_STEP_TOL only); a fine grid starts
from the solution on a coarser grid (grid sequencing: up to 1024 arcs straight from the coarsest
level, else from half the arcs), whose last dense LU preconditions the fine grid's Newton-Krylov
steps (vehl_krylov.c); a sweep point starts from its neighbour's state (vehl_solve_warm). Every
answer passes the validity checks (film, eccentricity) before it is a result (vehl_ws_finish).
*/
#include "vehl_solver_impl.h"
#include "vehl_arclength.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* half-Sommerfeld (Gumbel) guess at eccentricity ratio eps (rigid, EHL) */
void vehl_ws_guess_rigid(vehl_workspace *w, double eps)
{
  const size_t N = w->N;
  const double a = w->par.load_angle;
  const double tanphi = M_PI * sqrt(1 - eps * eps) / (2 * eps);
  const double phi = atan(tanphi);
  const double be = a + w->rey.sg * phi; /* direction of e: minimum film */
  w->x[N] = eps * cos(be);
  w->x[N + 1] = eps * sin(be);
  double Lx = 0, Ly = 0;
  for (size_t i = 0; i < N; i++) {
    /* psi from the maximum film, in the flow direction */
    double psi = w->rey.sg * (w->th[i] - (be + M_PI));
    double pv = eps * sin(psi) * (2 + eps * cos(psi)) / pow(1 + eps * cos(psi), 2);
    w->x[i] = pv > 0 ? pv : 0;
    Lx += w->x[i] * w->cs[i];
    Ly += w->x[i] * w->sn[i];
  }
  double proj = 0.5 * w->dth * (Lx * w->wx + Ly * w->wy);
  if (proj > 0)
    for (size_t i = 0; i < N; i++) w->x[i] /= proj;
  w->x[w->rey.supply] = 0;
}


/* Gumbel half-Sommerfeld load capacity of the rigid bearing at eps [N/m] */
double vehl_ws_rigid_capacity(const vehl_workspace *w, double eps)
{
  const double Wbar = 6 * eps * sqrt(M_PI * M_PI - eps * eps * (M_PI * M_PI - 4)) /
                      ((2 + eps * eps) * (1 - eps * eps));
  return Wbar * 2 * w->par.eta * fabs(w->ubar) * w->par.R_B * w->par.R_B /
         (w->par.c * w->par.c);
}

/* the eccentricity ratio of the start at load W0 [N/m]: eps0, or at a lighter load the rigid
   half-Sommerfeld eps that carries W0 (bisection); the Newton solver and the baseline share it */
double vehl_ws_start_eps(const vehl_workspace *w, double W0, double eps0)
{
  double EPS0 = eps0;
  if (W0 < vehl_ws_rigid_capacity(w, EPS0)) {
    double lo = 1e-3, hi = EPS0;
    for (int k = 0; k < 60; k++) {
      double mid = 0.5 * (lo + hi);
      if (vehl_ws_rigid_capacity(w, mid) < W0) lo = mid; else hi = mid;
    }
    EPS0 = 0.5 * (lo + hi);
  }
  return EPS0;
}

#define VEHL_SEQ_MIN 128
/* the continuation of the VEHL_SEQ_MIN level (the coarsest level of a sequenced solve, or the
   target grid) runs on VEHL_SEQ_FLOOR arcs up to VEHL_FLOOR_FRAC of the load, then on its own
   arcs: a dense step on half the arcs costs a third (measured: 17 against 50 us). Not up to the
   full load: the 64-arc film at the full load of a soft bearing starts the 128-arc Newton at |F| =
   9, and it fails (HS, SS); from 0.35, 0.5, 0.6, 0.71, 0.8 of the load the 128-arc level took
   15-22, 11-17, 10-12, 8-9, 8-9 Newton iterations at the paper points (N = 724) */
#define VEHL_FLOOR_FRAC M_SQRT1_2
#define VEHL_SEQ_CONT_MAX 512 /* inner sequencing levels up to here may run their own continuation */
#define VEHL_NK_MIN 1024 /* grids up to here start straight from the coarsest level */
/* the largest grid solved by the dense reduced LU when a finer one is sequenced: from twice the
   coarsest level on, Newton-Krylov with the multigrid preconditioner beats it (measured, paper
   points, cold, after the V-cycle of v0.2: N = 512 2.1-3.2 ms against 4.8-6.6 ms dense; N = 256
   1.8-2.9 against 2.3-3.5 ms) */
#define VEHL_DENSE_MAX VEHL_SEQ_MIN
#define VEHL_FINE_CONT_MAX 4096 /* the largest target grid whose own continuation (the last
                                   fallback of a cold solve) is run: its steps are dense */
/* a continuation step gives up after this many consecutive line searches that cut the step below
   1/16 (vehl_newton.c): such a step creeps (measured: 9 iterations at alpha 1e-3 .. 4e-6 before
   the budget ran out, HS, N = 128, 111 -> 220 N/m); the halved step converges in a few */
#define VEHL_STEP_GIVEUP 2
/* the smallest load ratio step - 1 before the continuation goes on by arclength: near a fold
   each failed step costs up to 3 VEHL_STEP_ITER iterations, and creeping to within 1e-3 of the
   fold buys nothing the arclength continuation does not do (measured: the sweep step across
   the fold of Fig. 7, N = 512: 16 s with 1e-3) */
#define VEHL_RHO_MIN 1e-2
/* Tried for the continuation and dropped (measured, paper points and tests/test_arclength.c):
   intermediate loads to 1e-3 with a film-only check and a budget of 8 (12 % fewer iterations at
   N = 128, but the fold cases at N = 128 then land on the other branch or stall, and the N = 512
   S-curve goes around 4 folds instead of 2); a step control by the last step's Newton count (no
   gain at VEHL_STEP_TOL). */
int vehl_ws_validity(vehl_workspace *w, int report)
{
  const size_t N = w->N;
  if (w->par.mode != VEHL_MODE_EHL) return vehl_ws_validity_model(w, report);
  double hm = vehl_ws_hmin(w->h, N);
  double e = hypot(w->x[N], w->x[N + 1]) * w->par.c;
  if (hm < w->opt.h_min_valid) {
    if (report)
      vehl_errorf(__FILE__, __LINE__, VEHL_ENOFILM,
                  "the film cannot carry the load: h_min/c = %.6g < h_min_valid = %.6g at W = %g "
                  "N/m (Hersey H = %.3g, u_bar = %.3g m/s)", hm, w->opt.h_min_valid, w->par.W,
                  w->par.eta * w->ubar * w->par.R_B / w->par.W, w->ubar);
    return VEHL_ENOFILM;
  }
  if (e > w->opt.e_max_valid * w->par.R_B) {
    if (report)
      vehl_errorf(__FILE__, __LINE__, VEHL_EOUTOFMODEL,
                  "eccentricity e/R_B = %.3g exceeds the small-gap model's e_max_valid = %.3g",
                  e / w->par.R_B, w->opt.e_max_valid);
    return VEHL_EOUTOFMODEL;
  }
  return vehl_ws_validity_model(w, report);
}

static void report_stop(vehl_workspace *w, int st, const char *where)
{
  if (st == VEHL_ENOFILM || st == VEHL_EOUTOFMODEL || st < 0) return; /* already reported */
  if (w->stop_said) return; /* the supply path's, with the cold solve's */
  if (w->stats.load_fraction > 0 && w->stats.load_fraction < 1) return; /* the stall, above */
  vehl_errorf(__FILE__, __LINE__, st,
              "%s: %s after %zu Newton iterations, %zu continuation steps, residual %.3e "
              "(tol %.1e) at W = %g N/m", where, vehl_strerror(st), w->stats.iterations,
              w->stats.steps, w->resid, w->opt.tol, w->par.W);
}

/* The tangent dx/dln W of the solution curve at the converged state w->x: J t = -dF/dln W with
   the LU of the last dense Newton step (its active set is the state's) and dF/dln W by a forward
   difference of the arc residuals (the scaled load rows do not depend on W). 0 when no LU of
   this state's system is at hand (Krylov steps, JFO unknowns). */
static int tangent(vehl_workspace *w, double *t)
{
  const size_t N = w->N, m = w->last_m;
  if (w->par.mode != VEHL_MODE_EHL || vehl_ws_jfo(w) || w->pc || m < 3 ||
      (!w->tri_last && m > w->Acap))
    return 0;
  const size_t n = m - 2;
  const double W = w->par.W, a = w->par.load_angle, dl = 1e-6;
  double *r0 = w->tmp, *b = w->tri_last ? w->tb : w->b;
  for (size_t ii = 0; ii < n; ii++) r0[ii] = w->r[w->idx[ii]];
  vehl_ws_set_load(w, W * exp(dl), a);
  vehl_ws_refresh(w);
  for (size_t ii = 0; ii < n; ii++) b[ii] = -(w->r[w->idx[ii]] - r0[ii]) / dl;
  b[n] = b[n + 1] = 0;
  vehl_ws_set_load(w, W, a);
  vehl_ws_refresh(w);
  if (vehl_ws_last_solve(w, b)) return 0;
  memset(t, 0, N * sizeof(double));
  for (size_t ii = 0; ii < n; ii++) t[w->idx[ii]] = b[ii];
  t[N] = b[n];
  t[N + 1] = b[n + 1];
  for (size_t i = 0; i < N + 2; i++) if (!isfinite(t[i])) return 0;
  return 1;
}

/* Load continuation from the current state at load W0 up to W1: geometric steps, adaptive,
   with a tangent predictor in log W (the state moves along dx/dln W of the last converged state;
   a secant through the last two converged loads where no dense LU is at hand), halving the
   log-step on failure. The first step is sqrt(2) (a doubling from the rigid start failed for
   each paper point), later ones up to 2. Measured (paper points, N = 128): the tangent predictor
   takes 159 iterations over the four where the secant took 204. */
static int continuation(vehl_workspace *w, double W0, double W1)
{
  const size_t N = w->N;
  double *save = malloc((N + 2) * sizeof(double)), *prev = malloc((N + 2) * sizeof(double));
  double *tan = malloc((N + 2) * sizeof(double));
  if (!save || !prev || !tan) {
    free(save); free(prev); free(tan);
    VEHL_ERROR("continuation: out of memory", VEHL_ENOMEM);
  }
  double Wc = W0, Wp = 0, rho = M_SQRT2;
  int have_tan = tangent(w, tan);
  int st = VEHL_SUCCESS;
  const double angle = w->par.load_angle;
  while (Wc < W1 * (1 - 1e-14)) {
    if (w->stats.steps >= w->opt.max_steps) { st = VEHL_EMAXITER; break; }
    memcpy(save, w->x, (N + 2) * sizeof(double));
    double Wn = Wc * rho < W1 * (1 - 1e-12) ? Wc * rho : W1; /* no sliver of a last step */
    if (have_tan) { /* tangent predictor */
      double s = log(Wn / Wc);
      for (size_t i = 0; i < N + 2; i++) w->x[i] += s * tan[i];
      for (size_t i = 0; i < N; i++) if (w->x[i] < 0) w->x[i] = 0;
    } else if (Wp > 0) { /* secant predictor */
      double s = log(Wn / Wc) / log(Wc / Wp);
      for (size_t i = 0; i < N + 2; i++) w->x[i] += s * (w->x[i] - prev[i]);
      if (!vehl_ws_jfo(w)) /* JFO: x < 0 is a film fraction, kept */
        for (size_t i = 0; i < N; i++) if (w->x[i] < 0) w->x[i] = 0;
    }
    vehl_ws_set_load(w, Wn, angle);
    vehl_ws_refresh(w);
    if (w->par.mode == VEHL_MODE_EHL && !(vehl_ws_hmin(w->h, N) > 0)) { /* predictor overshot */
      memcpy(w->x, save, (N + 2) * sizeof(double));
      vehl_ws_refresh(w);
    }
    w->stats.steps++;
    /* an intermediate load only has to be good enough to start the next one: a short Newton
       budget, and a failed step is halved rather than fought for (a step that converges takes
       5-10 iterations; one that does not can burn the whole budget) */
    const double tol = w->opt.tol;
    if (Wn < W1) w->opt.tol = fmax(tol, VEHL_STEP_TOL);
    w->ls_giveup = VEHL_STEP_GIVEUP;
    st = vehl_ws_newton(w, rho < 1.1 ? 3 * VEHL_STEP_ITER : VEHL_STEP_ITER); /* hard steps: more */
    if (st == VEHL_SUCCESS) st = vehl_ws_validity(w, 0);
    w->opt.tol = tol;
    w->ls_giveup = 0;
    if (w->opt.verbose)
      fprintf(stderr, " continuation W %.6g -> %.6g: status %d, h_min/c %.3g\n", Wc, Wn, st,
              vehl_ws_hmin(w->h, N));
    if (st == VEHL_SUCCESS) {
      memcpy(prev, save, (N + 2) * sizeof(double));
      Wp = Wc;
      Wc = Wn;
      rho = fmin(rho * rho, 2.0);
      have_tan = tangent(w, tan);
      continue;
    }
    if (st < 0 && st != VEHL_ESING) break;
    /* failed: back to the last good state with a smaller step */
    memcpy(w->x, save, (N + 2) * sizeof(double));
    vehl_ws_set_load(w, Wc, angle);
    vehl_ws_refresh(w);
    /* the ratio is halved in log, even when the step was capped at W1 (then the same step is
       tried again): halving the step actually taken instead creeps up to a fold and may jump
       it, onto another branch (measured: HS, F = 4e-3, w_J = -0.25, N = 128 lands at chi_B =
       2.87e-3 instead of the light-load branch's 3.32e-3, tests/test_arclength.c) */
    rho = sqrt(rho);
    /* a step capped at W1 would be tried again unchanged while the halved ratio still reaches
       W1 (the same state, predictor and load: the same failure, measured): halve on to the
       first ratio that does not, the same next attempt as the halvings would reach */
    while (Wn == W1 && Wc * rho >= W1 * (1 - 1e-12) && rho >= 1.0 + VEHL_RHO_MIN) rho = sqrt(rho);
    if (rho < 1.0 + VEHL_RHO_MIN) {
      if (st == VEHL_ENOFILM || st == VEHL_EOUTOFMODEL) {
        vehl_ws_set_load(w, Wn, angle);
        vehl_ws_refresh(w);
        vehl_ws_newton(w, w->opt.max_iter);
        vehl_ws_validity(w, 1);
        break;
      }
      /* the load cannot be raised from here: a turning point of the load curve (the branch
         folds back) or a hard active-set change. Go along the curve by pseudo-arclength
         continuation in W (vehl_arclength.c) to the target load. */
      vehl_ws_newton(w, w->opt.max_iter); /* the state at Wc to tol (steps: VEHL_STEP_TOL) */
      size_t folds = 0;
      double Wend = Wc;
      const int jfo = vehl_ws_jfo(w); /* no arclength for JFO (vehl_arclength.c) */
      int sa = jfo ? VEHL_ESTALL : vehl_arclength_reach_load(w, Wc, W1, &folds, &Wend);
      w->stats.folds += folds;
      if (sa == VEHL_SUCCESS) {
        if (w->opt.verbose)
          fprintf(stderr, " continuation: arclength from W = %g around %zu fold(s) to W = %g\n",
                  Wc, folds, W1);
        Wc = W1;
        st = VEHL_SUCCESS;
        break;
      }
      /* back to the last converged state, and say where the continuation stalled */
      memcpy(w->x, save, (N + 2) * sizeof(double));
      vehl_ws_set_load(w, Wc, angle);
      vehl_ws_refresh(w);
      w->stats.load_fraction = Wc / W1;
      if (sa == VEHL_ENOFILM || sa == VEHL_EOUTOFMODEL) {
        /* the traced curve reached the model's validity limit below the target load (the film
           collapses or the journal leaves the small-gap range along it): no steady state at
           this load on the branch, within the model. A correct stop, not a failure to converge. */
        vehl_errorf(__FILE__, __LINE__, sa,
                    "no steady state at W = %g N/m within %s %g along the traced branch: the "
                    "arclength continuation from W = %g N/m (%.1f %% of the load) passed %zu "
                    "fold(s) and reached the validity limit at W = %g N/m (%.1f %% of the load)",
                    W1, sa == VEHL_ENOFILM ? "h_min/c >=" : "e/R_B <=",
                    sa == VEHL_ENOFILM ? w->opt.h_min_valid : w->opt.e_max_valid,
                    Wc, 100 * Wc / W1, folds, Wend, 100 * Wend / W1);
        st = sa;
        break;
      }
      if (jfo)
        vehl_errorf(__FILE__, __LINE__, VEHL_ESTALL,
                    "the load continuation stalled at %.1f %% of the target load (W = %g of %g "
                    "N/m; residual %.3e there, tol %.1e): a turning point or a change of the "
                    "cavitated set, which cavitation = jfo cannot pass (no arclength "
                    "continuation); the target load was not reached from this start, which does "
                    "not show that no solution exists there", 100 * Wc / W1, Wc, W1, w->resid,
                    w->opt.tol);
      else
        vehl_errorf(__FILE__, __LINE__, VEHL_ESTALL,
                    "the load continuation stalled at %.1f %% of the target load (W = %g of %g "
                    "N/m; residual %.3e there, tol %.1e; the arclength continuation from there "
                    "stopped with status %d after %zu fold(s)); the target load was not reached "
                    "from this start, which does not show that no solution exists there (a warm "
                    "start from a nearby solved state may reach it)",
                    100 * Wc / W1, Wc, W1, w->resid, w->opt.tol, sa, folds);
      st = VEHL_ESTALL;
      break;
    }
    st = VEHL_CONTINUE;
  }
  free(save);
  free(prev);
  free(tan);
  if (st == VEHL_CONTINUE) st = VEHL_SUCCESS;
  return st;
}

int vehl_ws_finish(vehl_workspace *w, int st, vehl_result *res, const char *where)
{
  if (st == VEHL_SUCCESS) st = vehl_ws_validity(w, 1);
  if (st != VEHL_SUCCESS) report_stop(w, st, where);
  w->stop_said = 0;
  w->stats.status = st;
  w->stats.residual = w->resid;
  if (res) {
    res->stats = w->stats;
    if (st == VEHL_SUCCESS) {
      int s2 = vehl_solver_result(w, res);
      if (s2) return s2;
    }
  }
  return st;
}

/* the solution on 2N arcs (its own cold solve), averaged onto the N arcs of w, then Newton on N
   (the inverse of grid sequencing); 0 when it converged to a valid solution */
static int finer_start(vehl_workspace *w, const vehl_params *par)
{
  const size_t N = w->N;
  vehl_params pf = *par;
  pf.N = 2 * N;
  vehl_workspace *wf = vehl_workspace_alloc(2 * N);
  if (!wf) return VEHL_ENOMEM;
  wf->no_krylov = w->no_krylov;
  int st = vehl_solve(wf, &pf, &w->opt, NULL);
  if (st == VEHL_SUCCESS) {
    for (size_t i = 0; i < N; i++) w->x[i] = 0.5 * (wf->x[2 * i] + wf->x[2 * i + 1]);
    w->x[N] = wf->x[2 * N];
    w->x[N + 1] = wf->x[2 * N + 1];
    w->stats.iterations += wf->stats.iterations;
    w->stats.linear_solves += wf->stats.linear_solves;
    w->stats.steps += wf->stats.steps;
    vehl_ws_set_load(w, par->W, par->load_angle);
    w->pc = NULL;
    vehl_ws_refresh(w);
    st = vehl_ws_newton(w, w->opt.max_iter);
    if (st == VEHL_SUCCESS) st = vehl_ws_validity(w, 0);
    if (w->opt.verbose)
      fprintf(stderr, " start from the solution on N = %zu: status %d\n", 2 * N, st);
  }
  vehl_workspace_free(wf);
  return st;
}

/* One grid-sequencing attempt: solve on Nc arcs (halve: its levels halve, main chain), start the
   Newton on w's N arcs from that solution; VEHL_SUCCESS when w holds a valid solution. The
   coarse levels only start the fine one: they stop at VEHL_STEP_TOL, the fine one at tol. */
static int sequenced(vehl_workspace *w, const vehl_params *par, size_t Nc, int halve)
{
  const size_t N = w->N;
  vehl_params pc = *par;
  pc.N = Nc;
  /* the finest level decides where the dense LU at the bottom of the Krylov levels' multigrid
     preconditioner sits (vehl_krylov.c) */
  const size_t dense_max = w->dense_max ? w->dense_max
                           : VEHL_DENSE_MAX; /* the V-cycle (vehl_krylov.c) spans any ratio */
  /* the coarse level of the last solve on w, when it fits: no allocation, and its operators are
     kept by its plan (measured: 0.2-0.3 ms of a 1024-arc solve) */
  const int reuse = w->spare && w->spare->N == Nc;
  vehl_workspace *wc = reuse ? w->spare : vehl_workspace_alloc(Nc);
  if (reuse) {
    w->spare = NULL;
    memset(wc->act_prev, 0, Nc * sizeof(int)); /* as allocated: the same iterations */
    wc->last_m = 0;
    wc->kn = 0;
  }
  if (wc) {
    wc->seq_inner = 1;
    wc->seq_halve = halve || w->seq_halve;
    wc->dense_max = dense_max;
    wc->no_krylov = w->no_krylov;
  }
  vehl_solver_opts oc = w->opt;
  oc.tol = fmax(oc.tol, VEHL_STEP_TOL);
  int st = wc ? vehl_solve(wc, &pc, &oc, NULL) : VEHL_ENOMEM;
  if (st == VEHL_SUCCESS) {
    for (size_t i = 0; i < N; i++) { /* linear interpolation between the coarse centres */
      double s = ((double)i + 0.5) * (double)Nc / (double)N - 0.5, fl = floor(s);
      size_t j0 = (size_t)((long)fl + (long)Nc) % Nc, j1 = (j0 + 1) % Nc;
      double v = (1 - (s - fl)) * wc->x[j0] + (s - fl) * wc->x[j1];
      w->x[i] = wc->x[j0] > 0 && wc->x[j1] > 0 ? v : 0.0; /* cavitated next to a cavitated arc */
    }
    w->x[N] = wc->x[Nc];
    w->x[N + 1] = wc->x[Nc + 1];
    w->stats.iterations += wc->stats.iterations;
    w->stats.linear_solves += wc->stats.linear_solves;
    w->stats.steps += wc->stats.steps;
    /* large grids: Newton-Krylov, preconditioned by the LU of the nearest coarser level that
       solved densely (kept alive with its chain) */
    vehl_workspace_free(w->keep);
    w->keep = NULL;
    w->pc = NULL;
    const vehl_workspace *lu = wc->pc ? wc->pc : wc;
    if (N > dense_max && !w->no_krylov && lu->last_m > 2 && !lu->tri_last) {
      w->keep = wc;
      w->pc = (vehl_workspace *)lu;
    }
    vehl_ws_refresh(w);
    const size_t it0 = w->stats.iterations;
    st = vehl_ws_newton(w, w->opt.max_iter);
    if (w->opt.verbose) fprintf(stderr, " level N = %zu (from N = %zu): status %d, %zu Newton "
                                "iterations, |F| = %.3e\n", N, Nc, st, w->stats.iterations - it0,
                                w->resid);
    if (st == VEHL_SUCCESS) st = vehl_ws_validity(w, 0);
    if (st == VEHL_SUCCESS) {
      if (!w->keep && !w->spare) w->spare = wc; /* the next solve's coarse level */
      else if (!w->keep) vehl_workspace_free(wc);
      return VEHL_SUCCESS;
    }
    if (w->keep) { w->keep = NULL; w->pc = NULL; }
  }
  vehl_workspace_free(wc);
  return st ? st : VEHL_ESTALL;
}

/* The supply-angle path: when the load continuation at a supply angle fails, the same load
   with the supply opposite the load (the default), then warm steps in theta_supply to the angle
   asked (the shorter way round; VEHL_SUPPLY_STEP at first, halved where a warm solve does not
   converge, down to VEHL_SUPPLY_STEP_MIN, at most VEHL_SUPPLY_STEPS). Found by an audit (session
   9, measured session 10): HS at the Fig. 3 point, N = 1024, theta_supply = 230 deg ran the whole
   cold machinery for 6 min 14 s (7553 Newton iterations, the load continuation stalled at 18.6 %
   of the load with 7 folds) and stopped, while a warm sweep from 90 deg reached it in 10-degree
   steps, and 240 deg in 1-degree ones. The steady state so found is a solution of the problem
   asked (the same residual test), on the branch connected to the default supply's; which branch
   a failed cold solve would have found is not known. 0 with w at the solution of par. */
#define VEHL_SUPPLY_STEP (5 * M_PI / 180)
#define VEHL_SUPPLY_STEP_MAX (10 * M_PI / 180)
#define VEHL_SUPPLY_STEP_MIN (0.01 * M_PI / 180)
#define VEHL_SUPPLY_STEPS 400
static int supply_path(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                       char *said, size_t nsaid)
{
  if (w->supply_inner || w->seq_inner || par->mode != VEHL_MODE_EHL || par->prescribe_e ||
      par->cavitation == VEHL_CAV_JFO || !isfinite(par->theta_supply))
    return VEHL_ESTALL;
  const size_t N = w->N;
  const double t0 = par->load_angle + M_PI; /* the default supply */
  const double d = remainder(par->theta_supply - t0, 2 * M_PI);
  vehl_params q = *par;
  q.theta_supply = NAN;
  if (vehl_supply_arc(par, N) == vehl_supply_arc(&q, N)) return VEHL_ESTALL; /* the same problem */
  char why[1024];
  snprintf(why, sizeof why, "%s", vehl_last_error());
  const vehl_stats keep = w->stats; /* the cold solve's, reported if this fails too */
  double *x0 = malloc((N + 2) * sizeof(double)); /* and its last state */
  if (!x0) return VEHL_ENOMEM;
  memcpy(x0, w->x, (N + 2) * sizeof(double));
  const double W0 = w->par.W; /* the load it is at (a stalled continuation's) */
  w->supply_inner = 1;
  int st = vehl_solve(w, &q, opt, NULL);
  size_t its = w->stats.iterations, steps = 0, lin = w->stats.linear_solves;
  double *save = st ? NULL : malloc((N + 2) * sizeof(double));
  if (!st && !save) st = VEHL_ENOMEM;
  if (w->opt.verbose)
    fprintf(stderr, " supply path: the load at the supply opposite it (%.6g deg): status %d\n",
                t0 * 180 / M_PI, st);
  q.theta_supply = t0;
  double done = 0, step = copysign(fmin(fabs(d), VEHL_SUPPLY_STEP), d);
  while (!st && done != d) {
    if (++steps > VEHL_SUPPLY_STEPS) { st = VEHL_EMAXITER; break; }
    const double next = fabs(done + step) >= fabs(d) ? d : done + step;
    vehl_params qn = q;
    qn.theta_supply = next == d ? par->theta_supply : t0 + next; /* the angle asked, exactly */
    memcpy(save, w->x, (N + 2) * sizeof(double));
    w->warm_only = 1;
    int sw = vehl_solve_warm(w, &qn, opt, NULL);
    w->warm_only = 0;
    if (sw < 0) { st = sw; break; }
    if (sw == VEHL_SUCCESS) {
      its += w->stats.iterations;
      lin += w->stats.linear_solves;
      done = next;
      q = qn;
      step = copysign(fmin(1.5 * fabs(step), VEHL_SUPPLY_STEP_MAX), d);
      continue;
    }
    its += w->stats.iterations;
    if ((st = vehl_ws_warm_reset(w, save, &q, opt))) break;
    step *= 0.5;
    if (fabs(step) < VEHL_SUPPLY_STEP_MIN) st = VEHL_ESTALL;
  }
  if (w->opt.verbose)
    fprintf(stderr, " supply path: %zu warm steps to %.6g deg: status %d\n", steps,
            (t0 + done) * 180 / M_PI, st);
  free(save);
  w->supply_inner = 0;
  if (st == VEHL_SUCCESS) {
    free(x0);
    w->stats.iterations = its;
    w->stats.linear_solves = lin;
    w->stats.supply_steps = steps;
    w->stats.load_fraction = 1;
    return VEHL_SUCCESS;
  }
  /* back to the plan of par (the caller's later fallbacks start from it); the cold solve's
     reason stands, with this attempt's */
  if (vehl_ws_plan(w, par, opt) < 0) { free(x0); return VEHL_ENOMEM; }
  memcpy(w->x, x0, (N + 2) * sizeof(double));
  free(x0);
  vehl_ws_set_load(w, W0, par->load_angle);
  vehl_ws_refresh(w);
  w->stats = keep;
  w->stop_said = 1;
  snprintf(said, nsaid, "a continuation in theta_supply from the supply opposite the load (%.6g "
           "deg) stopped at %.6g deg (status %d after %zu warm steps)", t0 * 180 / M_PI,
           (t0 + done) * 180 / M_PI, st, steps);
  vehl_errorf(__FILE__, __LINE__, VEHL_ESTALL, "%s; %s", why, said);
  return VEHL_ESTALL;
}

int vehl_solve(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
               vehl_result *res)
{
  if (!w) VEHL_ERROR("workspace is NULL", VEHL_EINVAL);
  if (res && res->N != w->N) VEHL_ERROR("result allocated for another N", VEHL_EINVAL);
  if (par && par->mode == VEHL_MODE_EHL && par->cavitation == VEHL_CAV_JFO && !w->jfo_inner &&
      !w->seq_inner)
    return vehl_ws_jfo_solve(w, par, opt, res); /* issue 14: JFO starts from Reynolds */
  if (w->keep) { /* the last solve's coarse level: the spare for this one's sequencing */
    vehl_workspace_free(w->spare);
    w->spare = w->keep;
    w->keep = NULL;
    w->pc = NULL;
  }
  int st = vehl_ws_plan(w, par, opt);
  if (st) return st;
  if (par->prescribe_e) {
    if (par->mode == VEHL_MODE_DRY) vehl_ws_guess_dry_depth(w, 0.02);
    else vehl_ws_guess_rigid(w, 0.5);
    w->x[w->N] = par->ex / par->c;
    w->x[w->N + 1] = par->ey / par->c;
    vehl_ws_refresh(w);
    st = vehl_ws_newton(w, w->opt.max_iter);
    return vehl_ws_finish(w, st, res, "prescribed-eccentricity solve");
  }
  if (par->mode == VEHL_MODE_DRY) return vehl_ws_solve_dry(w, res);
  /* grid sequencing: on a fine grid, solve on a coarser grid first and start from that
     solution (linear interpolation); the fine Newton then needs a few iterations instead of a
     whole continuation (measured: N = 4096, Fig. 2 case, 26 s cold, about 1 s sequenced). A grid
     above 9/8 VEHL_SEQ_MIN and up to VEHL_NK_MIN arcs starts straight from VEHL_SEQ_MIN (N = 152
     .. 216 solved on their own arcs cost 2-5x N = 256, measured), the rest from half their arcs
     (recursively; up to 9/8 VEHL_NK_MIN straight, so that 2^k + 1 arcs have the levels of 2^k).
     If the fine Newton from the coarsest level fails, the chain of halvings is tried (its levels
     on the sides of a fold resolve it on the coarsest grid that sees it); if that fails too, the
     continuation below. */
  int supply_tried = 0; /* the supply-angle path, once a solve; why it stopped */
  char supply_said[256] = "";
  if (w->N > VEHL_SEQ_MIN + VEHL_SEQ_MIN / 8 && !w->no_sequence) {
    const size_t N = w->N;
    size_t Nc = (N + 1) / 2; /* any N: the levels need not nest */
    /* up to VEHL_NK_MIN arcs straight from VEHL_SEQ_MIN itself (not from the halving chain's
       last level, up to twice as fine: N = 362 from 181 cost 5.3-8.8 ms, from 128 2.1-3.4) */
    if (!w->seq_halve && N <= VEHL_NK_MIN + VEHL_NK_MIN / 8) Nc = VEHL_SEQ_MIN;
    if (sequenced(w, par, Nc, 0) == VEHL_SUCCESS)
      return vehl_ws_finish(w, VEHL_SUCCESS, res, "EHL solve");
    if (Nc != (N + 1) / 2) {
      if (w->opt.verbose)
        fprintf(stderr, " grid sequencing from N = %zu failed: from N = %zu\n", Nc, (N + 1) / 2);
      Nc = (N + 1) / 2;
      if (sequenced(w, par, Nc, 1) == VEHL_SUCCESS)
        return vehl_ws_finish(w, VEHL_SUCCESS, res, "EHL solve");
    }
    /* the finest level runs the one continuation; but an inner level up to VEHL_SEQ_CONT_MAX
       arcs runs its own when the Newton from its coarser level fails (the two grids' solutions on
       different sides of a fold): the continuation (and the arclength around folds) then costs a
       coarse grid's dense steps, not the top grid's (measured: Fig. 6, F = 4e-3, |w_J| = 0.25,
       N = 1024) */
    if (w->seq_inner && w->N > VEHL_SEQ_CONT_MAX) return VEHL_ESTALL;
    /* before the target grid's own continuation (minutes at N = 1024 when it meets folds): the
       load at the default supply, then warm steps to the supply angle asked */
    supply_tried = 1;
    if (supply_path(w, par, opt, supply_said, sizeof supply_said) == VEHL_SUCCESS)
      return vehl_ws_finish(w, VEHL_SUCCESS, res, "EHL solve");
    w->stop_said = 0; /* the fallbacks below say why they stop */
    /* the continuation on the target grid itself takes dense Newton steps, O(N^3) each:
       measured 96 s at N = 4096 (HS, theta_supply = 250 deg, 174 iterations; an --accuracy run
       went on past 11 minutes towards N = 16384, found by an audit, session 9): above
       VEHL_FINE_CONT_MAX the solve stops and says so */
    if (w->N > VEHL_FINE_CONT_MAX) {
      vehl_errorf(__FILE__, __LINE__, VEHL_ESTALL,
                  "grid sequencing failed (the Newton on N = %zu arcs from the coarser levels' "
                  "solutions did not converge), and the continuation on the %zu arcs themselves "
                  "(dense Newton steps, about 100 s at 4096 and 8x that per doubling) is limited "
                  "to N <= %d: solve on a coarser grid, or reach this point by a sweep from a "
                  "nearby solved state (a warm start)%s%s", w->N, w->N, VEHL_FINE_CONT_MAX,
                  supply_said[0] ? "; " : "", supply_said);
      w->stats.status = VEHL_ESTALL; /* the message above stands (not vehl_ws_finish's) */
      w->stats.residual = w->resid;
      if (res) res->stats = w->stats;
      return VEHL_ESTALL;
    }
    if (w->opt.verbose) fprintf(stderr, " grid sequencing from N = %zu failed: continuation\n", Nc);
    memset(&w->stats, 0, sizeof w->stats);
  }
  /* the coarsest level (of a sequenced solve, or the target grid itself): its continuation on
     VEHL_SEQ_FLOOR arcs up to VEHL_FLOOR_FRAC of the load, on its own arcs from there; if that
     fails, all on its own (measured as the target grid, N = 128: the paper points 2.2-4x faster,
     the 243-point map the same answers and statuses, 8 % fewer iterations, median point 0.99x:
     light loads start above VEHL_FLOOR_FRAC W and take no floor) */
  if (!w->no_sequence && !w->seq_halve && w->N >= VEHL_SEQ_MIN &&
      w->N <= VEHL_SEQ_MIN + VEHL_SEQ_MIN / 8 &&
      par->W * VEHL_FLOOR_FRAC > vehl_ws_rigid_capacity(w, VEHL_FLOOR_EPS)) {
    vehl_params pq = *par;
    pq.W = par->W * VEHL_FLOOR_FRAC;
    vehl_ws_set_load(w, pq.W, par->load_angle);
    st = sequenced(w, &pq, VEHL_SEQ_FLOOR, 0);
    if (st == VEHL_SUCCESS) st = continuation(w, pq.W, par->W);
    if (st == VEHL_SUCCESS && w->par.W == par->W)
      return vehl_ws_finish(w, VEHL_SUCCESS, res, "EHL solve");
    if (w->opt.verbose)
      fprintf(stderr, " continuation from N = %d failed (status %d): on N = %zu\n",
              VEHL_SEQ_FLOOR, st, w->N);
    memset(&w->stats, 0, sizeof w->stats);
    vehl_ws_set_load(w, par->W, par->load_angle);
    w->stats.load_fraction = 0;
  }
  /* start where the rigid bearing would run at eps = EPS0 (half-Sommerfeld estimate; the rigid
     Newton converges from the Gumbel guess in a few steps at any eps), then continue in load.
     A larger EPS0 skips light-load steps whose pressurised arc (dense system) is largest. */
  const double eps0 = w->seq_inner && w->N == VEHL_SEQ_FLOOR ? VEHL_FLOOR_EPS : VEHL_START_EPS;
  /* (the floor level is always an inner level: VEHL_SEQ_FLOOR < VEHL_SEQ_MIN) */
  double W0 = fmin(par->W, vehl_ws_rigid_capacity(w, eps0));
  /* a soft body already deforms at the starting load: if the rigid start fails there, start
     again at a quarter of the load (a stiffer-looking problem) */
  for (int attempt = 0; attempt < 6; attempt++, W0 *= 0.25) {
    vehl_ws_set_load(w, W0, par->load_angle);
    vehl_ws_guess_rigid(w, vehl_ws_start_eps(w, W0, eps0));
    vehl_ws_refresh(w);
    w->stats.steps++;
    st = vehl_ws_newton(w, w->opt.max_iter);
    if (st == VEHL_SUCCESS || st < 0 || vehl_operator_is_zero(w->opM)) break;
  }
  if (st == VEHL_SUCCESS && W0 < par->W) st = continuation(w, W0, par->W);
  /* a result is the solution at the target load, nothing less */
  if (st == VEHL_SUCCESS && w->par.W != par->W) {
    w->stats.load_fraction = w->par.W / par->W;
    vehl_errorf(__FILE__, __LINE__, VEHL_ESTALL, "the load continuation ended at %.1f %% of the "
                "target load (residual %.3e there)", 100 * w->stats.load_fraction, w->resid);
    st = VEHL_ESTALL;
  }
  if (st == VEHL_SUCCESS) w->stats.load_fraction = 1;
  /* A coarse grid (below the sequencing threshold) may have no steady state on the branch
     traced from the light load although one exists at the target: at N = 128 the light-load
     curve of HS, |w_J| = 0.25 folds back and forth and ends at the film's validity limit (F =
     4.18e-3) while the solution on twice the arcs, averaged onto N, converges at F = 5.6e-3
     (the stability map). So a stopped coarse solve starts once more from the solution on 2N. */
  if (st > 0 && !w->seq_inner && !w->no_sequence && w->N < 2 * VEHL_SEQ_MIN) {
    char why[1024];
    snprintf(why, sizeof why, "%s", vehl_last_error());
    vehl_stats keep = w->stats;
    int sf = finer_start(w, par);
    if (sf == VEHL_SUCCESS) {
      w->stats.load_fraction = 1;
      st = VEHL_SUCCESS;
    } else {
      w->stats = keep;
      vehl_errorf(__FILE__, __LINE__, st, "%s (a start from the solution on N = %zu did not "
                  "converge either)", why, 2 * w->N);
    }
  }
  /* grids without sequencing: the supply path last (sequenced grids tried it above) */
  if (st > 0 && !supply_tried &&
      supply_path(w, par, opt, supply_said, sizeof supply_said) == VEHL_SUCCESS)
    st = VEHL_SUCCESS;
  st = vehl_ws_finish(w, st, res, "EHL solve");
  if (st > 0 && supply_said[0] && !strstr(vehl_last_error(), supply_said)) {
    char why[1024]; /* the supply path's stop, tried above, said with the final one */
    snprintf(why, sizeof why, "%s", vehl_last_error());
    vehl_errorf(__FILE__, __LINE__, st, "%s; %s", why, supply_said);
  }
  return st;
}
