/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_arclength: pseudo-arclength continuation (Keller) of the coupled VEHL problem in one
scalar parameter; turning points (folds), coexisting steady states, reachability

The steady states of a case form curves in (state, parameter) space. A sweep in the parameter
(natural continuation) follows a curve only while the parameter increases along it: at a turning
point (fold) the branch turns back, and a sweep jumps to another branch (hysteresis). This module
traces the whole curve through its folds.

Unknowns `y = (p / p_ref, e_x / c, e_y / c)` with a fixed pressure reference p_ref (the pressure
scale W/(2 R_B) at the start), parameter `mu = lambda / Lambda` (Lambda: the parameter's scale).
The curve is parametrised by its arclength s in the weighted norm

    |(dy, dmu)|^2 = (1/N) sum_i dy_i^2 + dy_ex^2 + dy_ey^2 + dmu^2 .

- predictor: the unit tangent t = (dy/ds, dmu/ds), from `J t_y = -G_mu t_mu` (J the Jacobian of
  the semismooth residual G of the active set at the point, G_mu by central differences);
- corrector: semismooth Newton on the bordered system `G(y, mu) = 0`, `<t, (y, mu) - (y_k, mu_k)>
  = ds`; each step is the existing reduced Newton step (the dense LU of vehl_newton.c) solved for
  two right-hand sides (-G and -G_mu) and combined by the border row;
- step control: the step is halved when the corrector fails, when the solution departs from the
  predictor by more than `max_departure * ds`, or when the active set (cavitated arcs) changes on
  more than `max_set_change` arcs in one step; it grows after easy steps;
- turning points: a sign change of d(lambda)/ds between two points; the fold is located by the
  Illinois (modified regula falsi) iteration on the root of d(lambda)/ds(sigma) along the step,
  each evaluation a corrector and a tangent, until lambda is fixed to `fold_rtol` (relative);
- active-set changes: the number of cavitated arcs and of pressurised zones (maximal runs of
  pressurised arcs) at every point; a change of the zone count (a second pressure peak appearing
  or going) is reported.

Under load (parameter) control a point is reachable when lambda moves along the path in the
direction of the trace (from -> to): a branch between two folds on which lambda moves backwards
(the middle of an S-curve) cannot be reached by varying the parameter, only by arclength.

The corrector and the tangent use the dense reduced LU: the grids of the traces (N <= 2048).
*/
#ifndef VEHL_ARCLENGTH_H
#define VEHL_ARCLENGTH_H
#include <stddef.h>
#include "vehl_solver.h"
#include "vehl_sweep.h"

typedef struct {
  double ds;            /* first step in the scaled arclength s [-] (default 0.02) */
  double ds_min, ds_max;/* step bounds [-] (1e-6, 0.1) */
  double scale;         /* parameter scale Lambda [parameter units]; 0: |to - from| */
  size_t max_points;    /* points of the trace (400) */
  size_t max_corrector; /* corrector iterations per step (15) */
  double fold_rtol;     /* relative tolerance of a fold's parameter (1e-9) */
  double max_departure; /* allowed distance of the corrected point from the predictor, as a
                           fraction of ds (0.5) */
  size_t max_set_change;/* cavitated arcs allowed to change per step (0: max(8, N/16)) */
  int keep_states;      /* 1: store the state of every point (vehl_arclength_solve_on) */
  int verbose;          /* 1: one line per step on stderr */
  int quiet;            /* 1: no fold / active-set lines on stderr */
} vehl_arclength_opts;

vehl_arclength_opts vehl_arclength_opts_default(void);

#define VEHL_TRACE_MAX_FOLDS 32
typedef struct {
  double lambda;        /* parameter at the fold [parameter units] */
  size_t index;         /* its point in the trace */
  int branch_before, branch_after; /* the two branches that meet there */
  double h_min, p_max, chi_B; /* at the fold [m], [Pa], [-] */
  size_t evaluations;   /* corrector solves spent locating it */
  double lambda_change; /* last change of the parameter estimate (its accuracy) */
} vehl_fold;

typedef struct {
  size_t n, cap, N;
  double *lambda;       /* parameter [parameter units] */
  double *s;            /* arclength [-] */
  double *dlds;         /* d(lambda)/ds [parameter units]: 0 at a fold */
  int *reachable;       /* 1: reachable under parameter control (see above) */
  int *branch;          /* branch index: 0 from the start, +1 at every fold */
  int *is_fold;         /* 1: a located turning point */
  double *h_min, *theta_h_min, *p_max, *theta_p_max, *chi_B, *chi_J, *eps, *attitude;
  double *residual;     /* scaled residual of the point (the solver's test, tol) */
  double *cavitated;    /* cavitated arcs */
  double *zones;        /* pressurised zones */
  double *iterations;   /* corrector iterations of the step */
  double *state;        /* keep_states: n x (N + 2), x = (p/p_s(lambda), e/c) */
  double *q[VEHL_NQ];   /* q[k][i]: quantity k of the table vehl_quantity.h at point i */
  size_t nfold;
  vehl_fold fold[VEHL_TRACE_MAX_FOLDS];
  size_t zone_changes;  /* points where the number of pressurised zones changed */
  int reached;          /* 1: the trace reached `to` */
  size_t corrector_its; /* all corrector iterations */
} vehl_trace;

vehl_trace *vehl_trace_alloc(size_t N, size_t cap);
void vehl_trace_free(vehl_trace *t);

/* Trace the curve of steady states from lambda = from (a cold solve, vehl_solve) to lambda = to
   with `set` (vehl_sweep.h: sets the parameter of a copy of `base`). Returns VEHL_SUCCESS when
   the trace reached `to`; a positive status when it stopped before (film collapse, step below
   ds_min, max_points; the points so far are valid), a negative one on bad input. One line per
   fold ("fold ...") goes to stderr unless ao->quiet. */
int vehl_arclength_run(vehl_workspace *ws, const vehl_params *base, vehl_sweep_setter *set,
                       double from, double to, const vehl_solver_opts *opt,
                       const vehl_arclength_opts *ao, vehl_trace *tr);

/* The solution on the trace's branch through segment k (points k, k+1; keep_states) at the
   parameter `lambda`: a corrector at fixed lambda from the interpolated state. Fills `res`. */
int vehl_arclength_solve_on(vehl_workspace *ws, const vehl_params *base, vehl_sweep_setter *set,
                            const vehl_trace *tr, size_t k, double lambda,
                            const vehl_solver_opts *opt, vehl_result *res);

/* Internal (the load continuation of vehl_solve, vehl_continuation.c): from the converged state
   of `ws` at load W0 along the curve to the load W1 (through any folds); on success the state
   is the solution at W1 (residual below tol there). `folds` receives the folds passed, `W_end`
   (may be NULL) the load of the last point traced [N/m] (W1 on success). A trace that stops with
   VEHL_ENOFILM / VEHL_EOUTOFMODEL followed the curve to the model's validity limit (h_min_valid,
   e_max_valid) before W1: the branch carries no steady state at W1 within the model. */
int vehl_arclength_reach_load(vehl_workspace *ws, double W0, double W1, size_t *folds,
                              double *W_end);

#endif
