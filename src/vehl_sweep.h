/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_sweep: parameter sweeps with continuation

Each point is warm-started from its neighbour (vehl_solve_warm): a step in a speed starts from
the secant through the last two states, a load step from the last state itself (its warm
arclength then reports any fold it passes: a jump). A step whose warm start does not converge
is halved (down to 1/32) before the point is solved cold at the finest sub-step. A point whose solve stops
(film collapse near zero entrainment, no convergence) is recorded with its status and NaN
results, and the sweep carries on from the last good state. Every reported quantity of the
table of vehl_quantity.h is stored per point (`q[VEHL_Q_EPS][i]` ...), and so is every point's
full parameter set (`par[i]`, written by vehl_io_write_sweep).
*/
#ifndef VEHL_SWEEP_H
#define VEHL_SWEEP_H
#include <stddef.h>
#include "vehl_quantity.h"
#include "vehl_solver.h"

typedef struct {
  size_t n;
  double *x;              /* swept values (in the setter's units) */
  int *status;            /* per point; 0 = result */
  double *q[VEHL_NQ];     /* q[k][i]: quantity k (vehl_quantities[k]) at point i; NaN if stopped */
  double *residual;       /* final scaled residual per point [-] */
  double *iterations;     /* Newton iterations per point */
  vehl_params *par;       /* the parameters of each point (filled by the run functions) */
  /* branch tracking (issue 11): a point whose solution departs from the secant predictor of
     its two predecessors by more than the step allows is approached again in sub-steps (down
     to 1/32 of the step); a change that stays concentrated in the finest sub-step is a jump to
     another branch (the branch followed so far ended at a fold): said on stderr and recorded */
  int *branch;            /* branch index: 0 from the first point, +1 at every jump */
  int *jumped;            /* 1: the solution jumped to another branch before this point */
  double *departure;      /* |y - y_pred| / |y_pred - y_prev| of the accepted step [-] */
  size_t jumps;           /* jumps in the whole sweep */
  size_t refined;         /* sub-steps inserted */
  int quiet;              /* 1: no jump lines on stderr */
} vehl_sweep;

/* sets the swept parameter of `p` to `x` */
typedef void vehl_sweep_setter(vehl_params *p, double x);
/* Dimensionless journal speed w_J = omega_J tau [-]: omega_J = w_J / tau with tau =
   vehl_params_tau(p), the material's retardation time (NaN without a viscoelastic body: the
   point is then rejected by vehl_params_check, omega_J not finite). */
void vehl_sweep_set_wJ(vehl_params *p, double wJ);
void vehl_sweep_set_load(vehl_params *p, double W);  /* W [N/m] */
/* The time scale of the dimensionless speeds w = omega tau [s]: the first Prony retardation
   time of the viscoelastic bearing, else of the viscoelastic journal; NaN if neither is
   viscoelastic (paper Section 3: tau = 1 s). */
double vehl_params_tau(const vehl_params *p);

vehl_sweep *vehl_sweep_alloc(size_t n);
void vehl_sweep_free(vehl_sweep *s);
/* Store point i of a sweep from a solve of status st (quantities only if st == 0). */
void vehl_sweep_store(vehl_sweep *s, size_t i, double x, int st, const vehl_result *r);
/* Run the sweep; `progress` (may be NULL) is called after each point. Returns the number of
   points that did not give a result (0: all converged), or a negative status on bad input. */
int vehl_sweep_run(vehl_workspace *ws, const vehl_params *base, vehl_sweep_setter *set,
                   const double *x, size_t n, const vehl_solver_opts *opt, vehl_sweep *out,
                   void (*progress)(size_t i, size_t n, double x, int status, void *ctx),
                   void *ctx);

/* The general form: one full parameter set per point (any parameter, any scaling: loads as F,
   speeds with another tau, materials ...); x[i] is the value recorded for point i. All points
   are checked before the first solve (a negative status names the bad point's parameter). */
int vehl_sweep_run_points(vehl_workspace *ws, const vehl_params *points, const double *x,
                          size_t n, const vehl_solver_opts *opt, vehl_sweep *out,
                          void (*progress)(size_t i, size_t n, double x, int status, void *ctx),
                          void *ctx);

#endif
