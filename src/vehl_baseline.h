/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_baseline: the paper's method, implemented competently, for the benchmark (paper Section 2)

The paper's order of operations (Section 2, after Eq. 15): from the film h_n, the pressure by the
Reynolds equation at that film (vehl_reynolds_lcp), the displacement by the dense influence
matrices of Eqs. 12-13 (vehl_dense.h, assembled element by element by quadrature, applied as a
dense O(N^2) product), the new film h_{n+1}; under-relaxed, with Aitken acceleration (Irons-Tuck)
and its standard safeguard (the factor kept in [omega_min, omega_max]). The paper does not say how
it balances the load: a damped Broyden method on the journal centre (initial Jacobian by finite
differences, carried across load steps and grids, step halved while the load residual does not
decrease). Start, load continuation and grid sequencing are the Newton solver's (vehl_solve): the
rigid half-Sommerfeld state at eps = 0.8 (or the rigid eps that carries a light load), geometric
load steps with a secant predictor, the step squared after a success (up to 2) and square-rooted
after a failure, every load clipped to the target; a grid N >= 256 starts from the solution on N/2
arcs. The same discretisation and stopping test as vehl_solve (vehl_solver_test on (p, e)).
Stats: iterations = fixed-point iterations, steps = load-balance steps, linear_solves = Reynolds
solves.
*/
#ifndef VEHL_BASELINE_H
#define VEHL_BASELINE_H
#include "vehl_solver.h"

typedef struct {
  double relax;      /* initial under-relaxation factor of the film update [-] */
  int aitken;        /* 1: Irons-Tuck dynamic relaxation */
  double omega_min;  /* safeguard: Irons-Tuck factor kept in [omega_min, omega_max] [-] */
  double omega_max;
  size_t max_iter;   /* fixed-point iterations per journal position */
  size_t max_outer;  /* load-balance (Broyden) iterations per load step */
  int sequencing;    /* 1: grid sequencing as vehl_solve (N >= 256, even: start from N/2) */
  double tol_step;   /* stopping test of intermediate loads and coarse grids (scaled residual);
                        default 1e-8 (measured best for this method;
                        vehl_solve's own is 1e-6); 0: the final tolerance */
  int warm;          /* 1: start from the workspace's current state (same N), e.g. a sweep;
                        falls back to the cold start if that fails */
} vehl_baseline_opts;

vehl_baseline_opts vehl_baseline_opts_default(void);
/* Solve `par` (EHL, Reynolds cavitation, load balance) by the paper's method into `res`.
   Returns 0 with a result, or a status (vehl_error.h) with the iteration counts and residual. */
int vehl_baseline_solve(vehl_workspace *ws, const vehl_params *par, const vehl_solver_opts *opt,
                        const vehl_baseline_opts *bopt, vehl_result *res);

#endif
