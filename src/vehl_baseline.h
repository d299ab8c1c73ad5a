/*
# vehl_baseline: the paper's method, for the benchmark (paper Section 2)

Dense influence matrices assembled element by element by quadrature of Eqs. 12-13
(vehl_dense.h), the Reynolds equation solved for the pressure at a given film
(vehl_reynolds_lcp), an Aitken-accelerated (Irons-Tuck) under-relaxed fixed point between film
and pressure, and a Broyden load balance on the journal centre; the same discretisation and the
same stopping test as vehl_solve (vehl_solver_test on the state (p, e)).
Stats: iterations = fixed-point iterations, steps = load-balance steps, linear_solves = Reynolds
solves.
*/
#ifndef VEHL_BASELINE_H
#define VEHL_BASELINE_H
#include "vehl_solver.h"

typedef struct {
  double relax;      /* initial under-relaxation factor of the film update [-] */
  int aitken;        /* 1: Irons-Tuck dynamic relaxation */
  size_t max_iter;   /* fixed-point iterations per journal position */
  size_t max_outer;  /* load-balance iterations */
  int warm;          /* 1: start from the workspace's current state (same N and load) */
} vehl_baseline_opts;

vehl_baseline_opts vehl_baseline_opts_default(void);
/* Solve `par` (EHL, Reynolds cavitation, load balance) by the paper's method into `res`. */
int vehl_baseline_solve(vehl_workspace *ws, const vehl_params *par, const vehl_solver_opts *opt,
                        const vehl_baseline_opts *bopt, vehl_result *res);

#endif
