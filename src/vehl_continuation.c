/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_continuation.c: the driver — start, load continuation, grid sequencing, warm starts

A cold solve starts where the rigid bearing would run (half-Sommerfeld estimate) and continues in
load; a fine grid starts from the solution on half the arcs (grid sequencing), whose last dense LU
preconditions the fine grid's Newton-Krylov steps (vehl_krylov.c); a sweep point starts from its
neighbour's state (vehl_solve_warm). Every answer passes the validity checks (film, eccentricity)
before it is a result (vehl_ws_finish).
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

/* the eccentricity ratio of the start at load W0 [N/m]: 0.8, or at a lighter load the rigid
   half-Sommerfeld eps that carries W0 (bisection); the Newton solver and the baseline share it */
double vehl_ws_start_eps(const vehl_workspace *w, double W0)
{
  double EPS0 = 0.8;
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
#define VEHL_SEQ_CONT_MAX 512 /* inner sequencing levels up to here may run their own continuation */
#define VEHL_NK_MIN 1024 /* from here on Newton-Krylov beats the dense reduced LU (measured: equal at
                            512, 1.7x faster at 1024, 40x at 16384) */
#define VEHL_STEP_ITER 12
/* the smallest load ratio step - 1 before the continuation goes on by arclength: near a fold
   each failed step costs up to 3 VEHL_STEP_ITER iterations, and creeping to within 1e-3 of the
   fold buys nothing the arclength continuation does not do (measured: the sweep step across
   the fold of Fig. 7, N = 512: 16 s with 1e-3) */
#define VEHL_RHO_MIN 1e-2
#define VEHL_ARC_WARM_MAX 2048 /* the arclength corrector's dense LU: grids up to here */
int vehl_ws_validity(vehl_workspace *w, int report)
{
  const size_t N = w->N;
  if (w->par.mode != VEHL_MODE_EHL) return vehl_ws_validity_model(w, report);
  double hm = vehl_ws_hmin(w->h, N);
  double e = hypot(w->x[N], w->x[N + 1]) * w->par.c;
  if (hm < w->opt.h_min_valid) {
    if (report)
      vehl_errorf(__FILE__, __LINE__, VEHL_ENOFILM,
                  "the film cannot carry the load: h_min/c = %.3g < h_min_valid = %.3g at W = %g "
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
  if (w->stats.load_fraction > 0 && w->stats.load_fraction < 1) return; /* the stall, above */
  vehl_errorf(__FILE__, __LINE__, st,
              "%s: %s after %zu Newton iterations, %zu continuation steps, residual %.3e "
              "(tol %.1e) at W = %g N/m", where, vehl_strerror(st), w->stats.iterations,
              w->stats.steps, w->resid, w->opt.tol, w->par.W);
}

/* Load continuation from the current state at load W0 up to W1: geometric steps, adaptive,
   with a secant predictor in log W (the state is extrapolated from the last two converged
   loads), halving the log-step on failure. */
static int continuation(vehl_workspace *w, double W0, double W1)
{
  const size_t N = w->N;
  double *save = malloc((N + 2) * sizeof(double)), *prev = malloc((N + 2) * sizeof(double));
  if (!save || !prev) { free(save); free(prev); VEHL_ERROR("continuation: out of memory", VEHL_ENOMEM); }
  double Wc = W0, Wp = 0, rho = 2.0;
  int st = VEHL_SUCCESS;
  const double angle = w->par.load_angle;
  while (Wc < W1 * (1 - 1e-14)) {
    if (w->stats.steps >= w->opt.max_steps) { st = VEHL_EMAXITER; break; }
    memcpy(save, w->x, (N + 2) * sizeof(double));
    double Wn = fmin(Wc * rho, W1);
    if (Wp > 0) { /* secant predictor */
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
    st = vehl_ws_newton(w, rho < 1.1 ? 3 * VEHL_STEP_ITER : VEHL_STEP_ITER); /* hard steps: more */
    if (st == VEHL_SUCCESS) st = vehl_ws_validity(w, 0);
    if (w->opt.verbose)
      fprintf(stderr, " continuation W %.6g -> %.6g: status %d, h_min/c %.3g\n", Wc, Wn, st,
              vehl_ws_hmin(w->h, N));
    if (st == VEHL_SUCCESS) {
      memcpy(prev, save, (N + 2) * sizeof(double));
      Wp = Wc;
      Wc = Wn;
      rho = fmin(rho * rho, 2.0);
      continue;
    }
    if (st < 0 && st != VEHL_ESING) break;
    /* failed: back to the last good state with a smaller step */
    memcpy(w->x, save, (N + 2) * sizeof(double));
    vehl_ws_set_load(w, Wc, angle);
    vehl_ws_refresh(w);
    rho = sqrt(rho);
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
      size_t folds = 0;
      double Wend = Wc;
      int sa = vehl_arclength_reach_load(w, Wc, W1, &folds, &Wend);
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
      vehl_errorf(__FILE__, __LINE__, VEHL_ESTALL,
                  "the load continuation stalled at %.1f %% of the target load (W = %g of %g N/m; "
                  "residual %.3e there, tol %.1e; the arclength continuation from there stopped "
                  "with status %d after %zu fold(s)); no solution at the target load",
                  100 * Wc / W1, Wc, W1, w->resid, w->opt.tol, sa, folds);
      st = VEHL_ESTALL;
      break;
    }
    st = VEHL_CONTINUE;
  }
  free(save);
  free(prev);
  if (st == VEHL_CONTINUE) st = VEHL_SUCCESS;
  return st;
}

int vehl_ws_finish(vehl_workspace *w, int st, vehl_result *res, const char *where)
{
  if (st == VEHL_SUCCESS) st = vehl_ws_validity(w, 1);
  if (st != VEHL_SUCCESS) report_stop(w, st, where);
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

int vehl_solve(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
               vehl_result *res)
{
  if (!w) VEHL_ERROR("workspace is NULL", VEHL_EINVAL);
  if (res && res->N != w->N) VEHL_ERROR("result allocated for another N", VEHL_EINVAL);
  if (par && par->mode == VEHL_MODE_EHL && par->cavitation == VEHL_CAV_JFO && !w->jfo_inner &&
      !w->seq_inner)
    return vehl_ws_jfo_solve(w, par, opt, res); /* issue 14: JFO starts from Reynolds */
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
  /* grid sequencing: on a fine grid, solve on half the arcs first (recursively, down to
     VEHL_SEQ_MIN) and start from that solution, each arc's pressure repeated on its two
     halves; the fine Newton then needs a few iterations instead of a whole continuation
     (measured: N = 4096, Fig. 2 case, 26 s cold, about 1 s sequenced). Falls back to the
     continuation below if the fine Newton does not converge. */
  if (w->N >= 2 * VEHL_SEQ_MIN && !w->no_sequence) {
    const size_t N = w->N, Nc = (N + 1) / 2; /* any N: the levels need not nest */
    vehl_params pc = *par;
    pc.N = Nc;
    /* the finest level decides where the dense LU at the bottom of the Krylov levels' multigrid
       preconditioner sits (vehl_krylov.c) */
    const size_t dense_max = w->dense_max ? w->dense_max
                             : VEHL_NK_MIN / 2; /* the V-cycle (vehl_krylov.c) spans any ratio */
    vehl_workspace *wc = vehl_workspace_alloc(Nc);
    if (wc) { wc->seq_inner = 1; wc->dense_max = dense_max; wc->no_krylov = w->no_krylov; }
    int sc = wc ? vehl_solve(wc, &pc, &w->opt, NULL) : VEHL_ENOMEM;
    if (sc == VEHL_SUCCESS) {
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
      if (N > dense_max && !w->no_krylov && lu->last_m > 2) {
        w->keep = wc;
        w->pc = (vehl_workspace *)lu;
      }
      vehl_ws_refresh(w);
      st = vehl_ws_newton(w, w->opt.max_iter);
      if (st == VEHL_SUCCESS && vehl_ws_validity(w, 0) == VEHL_SUCCESS) {
        if (!w->keep) vehl_workspace_free(wc);
        return vehl_ws_finish(w, st, res, "EHL solve");
      }
      if (w->keep) { w->keep = NULL; w->pc = NULL; }
    }
    vehl_workspace_free(wc);
    /* the finest level runs the one continuation; but an inner level up to VEHL_SEQ_CONT_MAX
       arcs runs its own when the Newton from its coarser level fails (the two grids' solutions on
       different sides of a fold): the continuation (and the arclength around folds) then costs a
       coarse grid's dense steps, not the top grid's (measured: Fig. 6, F = 4e-3, |w_J| = 0.25,
       N = 1024) */
    if (w->seq_inner && w->N > VEHL_SEQ_CONT_MAX) return VEHL_ESTALL;
    if (w->opt.verbose) fprintf(stderr, " grid sequencing from N = %zu failed: continuation\n", Nc);
    memset(&w->stats, 0, sizeof w->stats);
  }
  /* start where the rigid bearing would run at eps = EPS0 (half-Sommerfeld estimate; the rigid
     Newton converges from the Gumbel guess in a few steps at any eps), then continue in load.
     A larger EPS0 skips light-load steps whose pressurised arc (dense system) is largest. */
  double W0 = fmin(par->W, vehl_ws_rigid_capacity(w, 0.8));
  /* a soft body already deforms at the starting load: if the rigid start fails there, start
     again at a quarter of the load (a stiffer-looking problem) */
  for (int attempt = 0; attempt < 6; attempt++, W0 *= 0.25) {
    vehl_ws_set_load(w, W0, par->load_angle);
    vehl_ws_guess_rigid(w, vehl_ws_start_eps(w, W0));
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
  return vehl_ws_finish(w, st, res, "EHL solve");
}

int vehl_solve_warm(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                    vehl_result *res)
{
  if (!w) VEHL_ERROR("workspace is NULL", VEHL_EINVAL);
  if (!w->planned) return vehl_solve(w, par, opt, res);
  const size_t N = w->N;
  double *save = malloc((N + 2) * sizeof(double));
  if (!save) VEHL_ERROR("warm start: out of memory", VEHL_ENOMEM);
  memcpy(save, w->x, (N + 2) * sizeof(double));
  const double Wprev = w->par.W;
  const vehl_params prev = w->par;
  int st = vehl_ws_plan(w, par, opt);
  if (st) { free(save); return st; }
  memcpy(w->x, save, (N + 2) * sizeof(double));
  /* keep the old pressure scale: pt scales with 1/p_s */
  for (size_t i = 0; i < N; i++)
    if (!vehl_ws_jfo(w) || w->x[i] > 0) w->x[i] *= Wprev / par->W; /* JFO: theta unscaled */
  vehl_ws_refresh(w);
  /* a warm start that converges does so in a handful of iterations: a short budget, then the
     sequenced cold solve */
  st = vehl_ws_newton(w, 2 * VEHL_STEP_ITER);
  if (st == VEHL_SUCCESS && vehl_ws_validity(w, 0) == VEHL_SUCCESS) {
    free(save);
    return vehl_ws_finish(w, st, res, "warm solve");
  }
  /* only the load changed and the previous state was a solution: the branch it is on may have
     ended at a fold between the two loads. Go along the curve from it by arclength to the new
     load (a few dozen corrector steps) before a cold solve (a whole load continuation, which
     meets the same fold: measured ~500 Newton iterations per sub-step of Fig. 7's sweep) */
  if (par->mode == VEHL_MODE_EHL && !par->prescribe_e && w->N <= VEHL_ARC_WARM_MAX) {
    vehl_params q = w->par;
    q.W = Wprev;
    if (memcmp(&q, &prev, sizeof q) == 0) {
      memcpy(w->x, save, (N + 2) * sizeof(double));
      vehl_ws_set_load(w, Wprev, par->load_angle);
      w->pc = NULL;
      vehl_ws_refresh(w);
      if (w->resid <= w->opt.tol) {
        size_t folds = 0;
        memset(&w->stats, 0, sizeof w->stats);
        int sa = vehl_arclength_reach_load(w, Wprev, par->W, &folds, NULL);
        if (sa == VEHL_SUCCESS && vehl_ws_validity(w, 0) == VEHL_SUCCESS) {
          w->stats.folds = folds;
          w->stats.load_fraction = 1;
          free(save);
          return vehl_ws_finish(w, sa, res, "warm solve (arclength)");
        }
      }
    }
  }
  free(save);
  if (w->warm_only) return st ? st : VEHL_ESTALL; /* the caller decides on a cold solve */
  return vehl_solve(w, par, opt, res);
}
