/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_adapt: the smallest grid that meets a target accuracy

"Model no more than a scene needs": instead of a number of elements the caller gives a target
relative error for the reported quantities (eps, h_min, p_max, chi_B, chi_J, chi_vB). The grid
is doubled from N0, each finer solve warm-started from the coarser one (pressure repeated per
half-arc), until the Richardson estimate of the error of a grid (observed order from three
grids when available, else the measured minimum order 1.2 of the convergence study) meets the
target; that grid's solution is returned with its N and estimated error. The Newton tolerance is
tied to the target (1e-4 of it), not to machine precision; a rigid body gets no operator.
A bonded liner of thickness t (vehl_params.liner_thickness > 0) starts from at least
2 pi R_B / t arcs (N0 doubled up to it, at most Nmax): its thin-layer compliance rises with the
mode number up to n ~ R_B/t, so coarser grids would not see the layer.
*/
#ifndef VEHL_ADAPT_H
#define VEHL_ADAPT_H
#include <stddef.h>
#include "vehl_solver.h"

typedef struct {
  double rtol;   /* target relative error of the reported quantities [-] */
  size_t N0;     /* first grid (>= 32) */
  size_t Nmax;   /* largest grid allowed */
} vehl_adapt_opts;

typedef struct {
  size_t N;          /* grid chosen */
  double est_error;  /* estimated relative error of its quantities [-] */
  double order;      /* order used for the estimate */
  size_t solves;     /* grids solved */
  size_t iterations; /* Newton iterations over all grids */
} vehl_adapt_info;

vehl_adapt_opts vehl_adapt_opts_default(void); /* rtol 1e-3, N0 128, Nmax 8192 */
/* Solve `par` (its N is ignored) to the target accuracy. On success *res is a result of the
   chosen N (free with vehl_result_free). Status as vehl_solve; VEHL_EMAXITER when Nmax is
   reached before the target (the finest result is still returned, with its estimate). */
int vehl_solve_adaptive(const vehl_params *par, const vehl_solver_opts *opt,
                        const vehl_adapt_opts *a, vehl_result **res, vehl_adapt_info *info);

/* Driver convenience: a fixed grid when Nfix > 0 (info->est_error = NaN), else the adaptive
   solve to rtol. *res is allocated on success. */
int vehl_solve_target(const vehl_params *par, const vehl_solver_opts *opt, size_t Nfix,
                      double rtol, vehl_result **res, vehl_adapt_info *info);

/* The grid a sweep should use: Nfix when it is > 0 (*est = NaN), else the N that
   vehl_solve_adaptive picks for rtol at the representative point `par` (0 on failure, with the
   reason in vehl_last_error()); *est receives its estimated relative error. */
size_t vehl_choose_N(const vehl_params *par, size_t Nfix, double rtol, double *est);

#endif
