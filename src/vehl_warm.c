/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_warm.c: a warm start — the next point of a sweep from its neighbour's state

vehl_solve_warm re-plans the workspace for the new parameters, starts Newton from the previous
state (pressure rescaled to the new load's scale p_s), and on failure walks along the load curve by
arclength from the previous solution (only the load changed: the branch may have ended at a fold
between the two loads), and last does the sequenced cold solve (vehl_solve, vehl_continuation.c).
*/
#include "vehl_solver_impl.h"
#include "vehl_arclength.h"
#include "vehl_error.h"
#include <stdlib.h>
#include <string.h>

#define VEHL_STEP_ITER 12 /* a continuation step's Newton budget (as in vehl_continuation.c) */
#define VEHL_ARC_WARM_MAX 2048 /* the arclength corrector's dense LU: grids up to here */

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
  return vehl_solve(w, par, opt, res);
}
