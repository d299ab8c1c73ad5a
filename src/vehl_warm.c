/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_warm.c: a warm start — the next point of a sweep from its neighbour's state

A sweep point's solution is close to its neighbour's: vehl_solve_warm starts Newton from there.

*Predictor.* With two previous solutions (the one this solve starts from, as the previous warm
solve's Newton left it, and the one that solve started from) at parameters on one line with the
new ones (only the load and the speeds differ; coordinates log W and log|omega|, omega where a
speed changes sign), the start is the secant extrapolation of the pressure p (not p/p_s: the load
may change) and of the eccentricity. Otherwise (or when the secant's film is not positive) it is
the previous state, its scaled pressure pt = p/p_s rescaled to the new load. A state left by a
cold solve, an arclength walk or a reset starts no secant (it may lie on another branch).

*Levels kept.* A fine grid's cold solve (vehl_solve, grid sequencing) leaves the coarser levels
whose Newton systems precondition its Newton-Krylov steps (w->keep, w->pc; vehl_krylov.c). The
warm solve keeps them: its plan rebuilds only the operators whose inputs changed (vehl_workspace.c)
and re-plans the levels without solving them, so its Newton steps are Krylov steps (measured at
N = 1024: about 1 ms a step, against 26 ms for the dense reduced LU of the ~600 pressurised arcs).
The levels' systems would be of an earlier point; they are refreshed at the predicted state (each
level's state the restriction of the finer one, one Newton system per level, bottom up) and again
after the first Newton step (newton_levels; measured, HS sweep at N = 1024: 12-17 GMRES
iterations a warm point instead of 27-47 with the previous point's systems). When GMRES does not
converge with them (that step is dense), they are refreshed at the current state and the
Newton-Krylov steps go on.

*Fallbacks.* A warm Newton-Krylov that has not gone below its start residual in
VEHL_WARM_PROGRESS iterations, or does not converge in VEHL_STEP_ITER, stops; a dense warm
Newton has 2 VEHL_STEP_ITER. Then, when only the load changed, the solve goes along the load
curve by arclength from the previous solution (the branch may have ended at a fold between the two
loads), and last to the sequenced cold solve (vehl_solve, vehl_continuation.c).
*/
#include "vehl_solver_impl.h"
#include "vehl_arclength.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VEHL_ARC_WARM_MAX 2048 /* the arclength corrector's dense LU: grids up to here */
#define VEHL_WARM_REFRESH 2 /* level refreshes per warm solve at most */
#define VEHL_WARM_LEVELS 24 /* the deepest chain of kept levels walked */
#define VEHL_SECANT_MAX 4.0 /* the longest secant extrapolation, in previous steps */

/* a coordinate of a sweep parameter: log|v| when the three values share a sign and none is 0,
   else v */
static void coords(double a, double b, double c, double *u)
{
  const int lg = (a > 0 && b > 0 && c > 0) || (a < 0 && b < 0 && c < 0);
  u[0] = lg ? log(fabs(a)) : a;
  u[1] = lg ? log(fabs(b)) : b;
  u[2] = lg ? log(fabs(c)) : c;
}

/* the secant step s: the new parameters c = b + s (b - a) in the coordinates (log W, omega_B,
   omega_J) (coords); 0 when a, b, c differ in another field, are not collinear or s is outside
   (0, VEHL_SECANT_MAX] */
double vehl_ws_secant_step(const vehl_params *a, const vehl_params *b, const vehl_params *c)
{
  vehl_params qb = *b, qc = *c;
  qb.W = qc.W = a->W;
  qb.omega_B = qc.omega_B = a->omega_B;
  qb.omega_J = qc.omega_J = a->omega_J;
  if (memcmp(&qb, a, sizeof qb) != 0 || memcmp(&qc, a, sizeof qc) != 0) return 0.0;
  double u[3][3];
  coords(a->W, b->W, c->W, u[0]);
  coords(a->omega_B, b->omega_B, c->omega_B, u[1]);
  coords(a->omega_J, b->omega_J, c->omega_J, u[2]);
  double d11 = 0, d12 = 0, d22 = 0;
  for (int j = 0; j < 3; j++) {
    const double d1 = u[j][1] - u[j][0], d2 = u[j][2] - u[j][1];
    d11 += d1 * d1;
    d12 += d1 * d2;
    d22 += d2 * d2;
  }
  if (!(d11 > 0) || !(d22 > 0)) return 0.0;
  const double s = d12 / d11;
  double off = 0; /* |d2 - s d1| */
  for (int j = 0; j < 3; j++) {
    const double e = (u[j][2] - u[j][1]) - s * (u[j][1] - u[j][0]);
    off += e * e;
  }
  if (sqrt(off) > 1e-6 * sqrt(d22)) return 0.0;
  return s > 0 && s <= VEHL_SECANT_MAX ? s : 0.0;
}

/* the kept levels below w, finest first; their number */
static size_t levels(vehl_workspace *w, vehl_workspace **lv)
{
  size_t n = 0;
  for (vehl_workspace *c = w->keep; c && n < VEHL_WARM_LEVELS; c = c->keep) lv[n++] = c;
  return n;
}

/* re-plan the kept levels for par (their own N), keeping their Newton systems */
static int plan_levels(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt)
{
  vehl_workspace *lv[VEHL_WARM_LEVELS];
  const size_t n = levels(w, lv);
  for (size_t k = 0; k < n; k++) {
    vehl_params pc = *par;
    pc.N = lv[k]->N;
    int st = vehl_ws_plan_levels(lv[k], &pc, opt, 1);
    if (st) return st;
  }
  return VEHL_SUCCESS;
}

/* refresh the kept levels at the state of w: each level's state the restriction of the finer
   one (a coarse arc's pressure the mean of the fine arcs whose centres it holds), then one Newton
   system per level, bottom up (the dense LU at the bottom, the Krylov systems above it) */
static int refresh_levels(vehl_workspace *w)
{
  vehl_workspace *lv[VEHL_WARM_LEVELS];
  const size_t n = levels(w, lv);
  const vehl_workspace *f = w;
  for (size_t k = 0; k < n; k++) {
    vehl_workspace *c = lv[k];
    const size_t N = f->N, Nc = c->N;
    double *cnt = c->tmp;
    memset(c->x, 0, Nc * sizeof(double));
    memset(cnt, 0, Nc * sizeof(double));
    for (size_t i = 0; i < N; i++) {
      const size_t j = vehl_coarse_arc(i, N, Nc);
      c->x[j] += f->x[i];
      cnt[j] += 1;
    }
    for (size_t j = 0; j < Nc; j++) c->x[j] = cnt[j] > 0 ? c->x[j] / cnt[j] : 0.0;
    c->x[c->rey.supply] = 0;
    c->x[Nc] = f->x[N];
    c->x[Nc + 1] = f->x[N + 1];
    vehl_ws_refresh(c);
    f = c;
  }
  for (size_t k = n; k-- > 0;) {
    vehl_workspace *c = lv[k];
    int st = vehl_ws_newton_direction(c);
    if (st) return st;
    if (k > 0 && !c->pc) return VEHL_EFAILED; /* an inner Krylov level lost its own levels */
  }
  return VEHL_SUCCESS;
}

/* Newton at the current load as vehl_ws_newton, but stops after a step whose GMRES failed (the
   step then went dense, and so would the following ones: w->pc is cleared; *lost = 1 then), and
   when VEHL_WARM_PROGRESS iterations have not brought the residual below the start's (a warm
   start that converges gains orders of magnitude in as many: measured at N = 1024, HS sweep; one
   that does not, diverges: the first step of the sweep, |F| 2.6e-2 -> 8.6). After the first
   step (the one that absorbs the predictor's error: it moves the state, and the active set, the
   most) the levels are refreshed at the new iterate (refresh_levels), so that the coarse systems
   follow the fine one. Measured, HS sweep at N = 1024: GMRES iterations a warm point 27-47 with
   the previous point's levels, 19-22 refreshed at the predicted state only, 12-17 refreshed
   again after the first step; a refresh costs about two GMRES iterations (the dense LU of the
   bottom level, ~80 rows, is half of it), so refreshing after every step that changes the active
   set was no faster. A refresh that fails leaves the step to the fallbacks (GMRES fails:
   *lost). */
#define VEHL_WARM_PROGRESS 4
static int newton_levels(vehl_workspace *w, size_t max_iter, int *lost)
{
  *lost = 0;
  const double r0 = w->resid;
  vehl_ws_reset_watch(w);
  for (size_t it = 0; it < max_iter; it++) {
    if (vehl_solver_test(w, w->opt.tol) == VEHL_SUCCESS) return VEHL_SUCCESS;
    if (it == VEHL_WARM_PROGRESS && !(w->resid < r0)) return VEHL_ESTALL;
    if (it == 1) refresh_levels(w);
    int st = vehl_solver_iterate(w);
    if (st) return st;
    if (!w->pc) { *lost = 1; return VEHL_CONTINUE; }
  }
  return vehl_solver_test(w, w->opt.tol) == VEHL_SUCCESS ? VEHL_SUCCESS : VEHL_EMAXITER;
}


/* the warm start's state in w->x (planned for the new parameters): the secant predictor through
   a (older) and b (the previous solution, at load Wb) with step s > 0, else b rescaled to the new
   load; x < 0 (JFO film fraction) unscaled. 0 if the secant was used. */
int vehl_ws_predict(vehl_workspace *w, const double *a, double Wa, const double *b, double Wb,
                    double s)
{
  const size_t N = w->N;
  const double W = w->par.W;
  if (s > 0) {
    for (size_t i = 0; i < N; i++) {
      const double pb = b[i] * Wb, pa = a[i] * Wa, p = pb + s * (pb - pa);
      w->x[i] = p > 0 ? p / W : 0.0;
    }
    w->x[N] = b[N] + s * (b[N] - a[N]);
    w->x[N + 1] = b[N + 1] + s * (b[N + 1] - a[N + 1]);
    w->x[w->rey.supply] = 0;
    vehl_ws_film(w, w->x, w->h);
    if (vehl_ws_hmin(w->h, N) > 0) return 0;
  }
  memcpy(w->x, b, (N + 2) * sizeof(double));
  /* keep the old pressure scale: pt scales with 1/p_s */
  for (size_t i = 0; i < N; i++)
    if (!vehl_ws_jfo(w) || w->x[i] > 0) w->x[i] *= Wb / W; /* JFO: theta unscaled */
  return 1;
}

/* One warm solve from the state of w (its last solve's) to par: plan (the kept levels too, when
   the Newton-Krylov path applies: *kry = 1; the plan failed: -1), predictor, Newton with a short
   budget (a warm start that converges does so in a handful of iterations). VEHL_SUCCESS: converged
   to a valid state. */
static int warm_step(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                     double *start, int *kry)
{
  const size_t N = w->N;
  memcpy(start, w->x, (N + 2) * sizeof(double));
  const vehl_params prev = w->par;
  /* the state is a solution at its parameters (the last solve converged there) */
  const int solved = w->resid <= w->opt.tol && w->par.W == w->W_target;
  const int ehl = par->mode == VEHL_MODE_EHL && !par->prescribe_e;
  /* the secant through the previous warm solve's start (Reynolds cavitation: p >= 0) */
  const int chain = w->wprev_ok && memcmp(w->x, w->wlast, (N + 2) * sizeof(double)) == 0;
  const double s = solved && ehl && par->cavitation == VEHL_CAV_REYNOLDS && chain &&
                   prev.cavitation == VEHL_CAV_REYNOLDS
                       ? vehl_ws_secant_step(&w->wprev_par, &prev, par) : 0.0;
  /* Newton-Krylov on the kept levels (fine grids after a sequenced solve) */
  vehl_workspace *const pc = w->pc;
  const int lvl = solved && ehl && par->cavitation != VEHL_CAV_JFO && w->keep && pc &&
                  prev.mode == VEHL_MODE_EHL && !prev.prescribe_e &&
                  prev.cavitation != VEHL_CAV_JFO;
  *kry = lvl;
  int st = vehl_ws_plan_levels(w, par, opt, lvl);
  if (!st && lvl) st = plan_levels(w, par, opt);
  if (st) { *kry = -1; return st; }
  const int sec = vehl_ws_predict(w, w->wprev, w->wprev_par.W, start, prev.W, s) == 0;
  /* the start becomes the older point of the next warm solve's secant */
  w->wprev_ok = solved;
  if (solved) { memcpy(w->wprev, start, (N + 2) * sizeof(double)); w->wprev_par = prev; }
  vehl_ws_refresh(w);
  if (w->opt.verbose)
    fprintf(stderr, " warm solve: start |F| = %.3e (%s), %s\n", w->resid,
            sec ? "secant" : "previous state", lvl ? "Newton-Krylov on the kept levels" : "dense");
  if (lvl) {
    w->pc = pc;
    const double r0 = w->resid;
    int lost = 0;
    /* the levels' systems at the predicted state (they were the previous point's, or older) */
    refresh_levels(w);
    w->pc = pc;
    st = newton_levels(w, VEHL_STEP_ITER, &lost);
    for (int k = 0; k < VEHL_WARM_REFRESH && lost && w->resid < r0; k++) {
      /* GMRES did not converge with the previous point's systems (while Newton was on its way):
         refresh them here */
      if (refresh_levels(w) != VEHL_SUCCESS) break;
      w->pc = pc;
      if (w->opt.verbose) fprintf(stderr, " warm solve: levels refreshed\n");
      st = newton_levels(w, VEHL_STEP_ITER, &lost);
    }
    w->pc = pc;
    if (lost) st = VEHL_EMAXITER;
  } else {
    st = vehl_ws_newton(w, 2 * VEHL_STEP_ITER);
  }
  if (st == VEHL_SUCCESS) st = vehl_ws_validity(w, 0);
  return st;
}

int vehl_ws_warm_reset(vehl_workspace *w, const double *x, const vehl_params *par,
                       const vehl_solver_opts *opt)
{
  const int lvl = w->keep && w->pc;
  vehl_workspace *const pc = w->pc;
  int st = vehl_ws_plan_levels(w, par, opt, lvl);
  if (!st && lvl) st = plan_levels(w, par, opt);
  if (st) return st;
  w->pc = pc;
  memcpy(w->x, x, (w->N + 2) * sizeof(double));
  vehl_ws_refresh(w);
  return VEHL_SUCCESS;
}

int vehl_solve_warm(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                    vehl_result *res)
{
  if (!w) VEHL_ERROR("workspace is NULL", VEHL_EINVAL);
  if (!w->planned) return vehl_solve(w, par, opt, res);
  const size_t N = w->N;
  double *save = malloc((N + 2) * sizeof(double)), *start = malloc((N + 2) * sizeof(double));
  if (!w->wprev) {
    w->wprev = malloc((N + 2) * sizeof(double));
    w->wlast = malloc((N + 2) * sizeof(double));
    w->wprev_ok = 0;
  }
  if (!save || !start || !w->wprev || !w->wlast) {
    free(save);
    free(start);
    VEHL_ERROR("warm start: out of memory", VEHL_ENOMEM);
  }
  memcpy(save, w->x, (N + 2) * sizeof(double));
  const double Wprev = w->par.W;
  const vehl_params prev = w->par;
  int kry = 0;
  int st = warm_step(w, par, opt, start, &kry);
  if (kry < 0) { free(save); free(start); return st; } /* the parameters were refused */
  if (st == VEHL_SUCCESS) {
    free(save);
    free(start);
    st = vehl_ws_finish(w, st, res, "warm solve");
    /* the next warm solve's secant: from this solution, if it is still the state then */
    if (st == VEHL_SUCCESS) memcpy(w->wlast, w->x, (N + 2) * sizeof(double));
    else w->wprev_ok = 0;
    return st;
  }
  /* a solution by the fallbacks below may be on another branch: no secant through it */
  w->wprev_ok = 0;
  free(start);
  if (st == VEHL_SUCCESS || st == VEHL_ESING) st = VEHL_ESTALL; /* not a result; a singular
                                                                  step is a failed warm start */
  {
    vehl_params q = *par;
    q.W = Wprev;
    const int arc = par->mode == VEHL_MODE_EHL && !par->prescribe_e && w->N <= VEHL_ARC_WARM_MAX &&
                    memcmp(&q, &prev, sizeof q) == 0;
    /* a sweep halves the step rather than solve cold (vehl_sweep.c): it gets the status, the
       kept levels untouched (no re-plan) unless the arclength below applies */
    if (w->warm_only && !arc) { free(save); return st; }
  }
  if (memcmp(&w->par, par, sizeof *par) != 0) { /* the fallbacks below start from the plan of par */
    st = vehl_ws_plan(w, par, opt);
    if (st) { free(save); return st; }
  }
  /* only the load changed and the previous state was a solution: the branch it is on may have
     ended at a fold between the two loads. Go along the curve from it by arclength to the new
     load (a few dozen corrector steps) before a cold solve (a whole load continuation, which
     meets the same fold: measured ~500 Newton iterations per sub-step of Fig. 7's sweep) */
  if (par->mode == VEHL_MODE_EHL && !par->prescribe_e && par->cavitation != VEHL_CAV_JFO &&
      w->N <= VEHL_ARC_WARM_MAX) {
    vehl_params q = w->par;
    q.W = Wprev;
    if (memcmp(&q, &prev, sizeof q) == 0) {
      memcpy(w->x, save, (N + 2) * sizeof(double));
      vehl_ws_set_load(w, Wprev, par->load_angle);
      vehl_workspace_free(w->keep);
      w->keep = NULL;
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
  if (w->warm_only) return st; /* the caller decides on a cold solve */
  return vehl_solve(w, par, opt, res);
}
