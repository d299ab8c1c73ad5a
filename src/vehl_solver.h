/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_solver: the coupled VEHL problem of the journal bearing (paper Section 2)

Unknowns: the pressure on N equal arcs and the journal centre `(e_x, e_y)`. Equations:

- film (MODEL.md s. 2): `h = c - e_x cos(theta) - e_y sin(theta) + u_B - u_J`, `u = L p` with the
  circulant compliance operators of vehl_operator.h (paper Eqs. 11, 15);
- Reynolds (paper Eq. 14) with Reynolds (Swift-Stieber) cavitation and the supply condition
  (vehl_reynolds.h);
- load balance: the pressure force of the film on the journal balances the external load.

The complementarity is written with the min-function and solved by a semismooth (active-set)
Newton method on the reduced system of the pressurised arcs, with a watchdog / non-monotone line
search on the residual norm and load continuation from a nearly rigid state (STYLE.md: init /
iterate / test plus a driver). A fine grid starts from the solution on a coarser grid (grid
sequencing: up to N = 1024 from the coarsest level, 128 to 255 arcs, beyond that from half the
arcs); from N = 1024 on its Newton systems are solved by GMRES with FFT products and a multigrid
preconditioner over the sequencing levels (the dense LU of the coarsest level at the bottom),
below that by a dense LU. Any N (odd, prime): the levels need not nest. A dry-contact
mode replaces Reynolds by the gap complementarity (`gap >= 0`, `p >= 0`, `p gap = 0`) with the
same operators.

One file per method (GSL multiroots style); the workspace internals are in the private header
vehl_solver_impl.h:

| file | what |
|---|---|
| vehl_params.c | parameters, their checks, the paper's cases |
| vehl_workspace.c | workspace, plan (operators at the bodies' speeds), load, state, getters |
| vehl_system.c | the coupled residual: film, Reynolds or gap complementarity, load rows |
| vehl_reynolds.c | Reynolds on a prescribed film (residual, Jacobian rows, fixed-film LCP) |
| vehl_newton.c | semismooth Newton step (dense reduced system), watchdog line search |
| vehl_krylov.c | Newton-Krylov step: GMRES with FFT products, multigrid V-cycle preconditioner |
| vehl_continuation.c | the driver: start, load continuation, grid sequencing, warm starts |
| vehl_post.c | post-processing, paper Eqs. 16-19 |
| vehl_dry.c | dry contact: start and contact edge |
| vehl_baseline.c | the paper's method (vehl_baseline.h) |

All solves report a status (vehl_error.h): 0 with a result, or the reason they stopped with the
iteration count and the residual history.
*/
#ifndef VEHL_SOLVER_H
#define VEHL_SOLVER_H
#include <stddef.h>
#include "vehl_params.h"

#define VEHL_HISTORY_MAX 512

typedef struct {
  int status;              /* 0: converged result; >0 stopped (reason); <0 failure */
  size_t iterations;       /* Newton iterations, all continuation steps */
  size_t steps;            /* continuation steps taken */
  size_t linear_solves;    /* linear systems solved for a Newton step (dense LU or GMRES); the
                              baseline: Reynolds solves at a given film */
  double residual;         /* final scaled residual (inf-norm) */
  size_t nhistory;
  double history[VEHL_HISTORY_MAX]; /* scaled residual after each Newton iteration */
  size_t active;           /* cavitated (or out-of-contact) arcs at the end */
  size_t folds;            /* turning points the load continuation went around by arclength
                              (vehl_arclength.h); 0: the load increased along the whole path */
  double load_fraction;    /* fraction of the target load at which the last converged state
                              of the continuation sits (1: the target) */
  size_t supply_steps;     /* warm steps in theta_supply from the supply opposite the load by
                              which a cold solve reached its supply angle when the load
                              continuation at that angle failed (vehl_continuation.c); 0: none */
} vehl_stats;

typedef struct {
  size_t N;
  double *theta;   /* arc centres [rad] */
  double *p;       /* pressure [Pa] */
  double *h;       /* film thickness (gap in dry mode) [m] */
  double *uB;      /* bearing radial displacement, outward [m] */
  double *uJ;      /* journal radial displacement, outward [m] */
  double *tauB;    /* shear stress on the bearing, +theta direction [Pa], paper Eq. 18a */
  double *tauJ;    /* shear stress on the journal, +theta direction [Pa], paper Eq. 18b */
  double ex, ey;   /* journal centre O' [m] */
  double eps;      /* eccentricity ratio |e|/c [-] */
  double attitude; /* angle from the load line to the line of centres, CCW [rad] */
  double h_min, theta_h_min; /* minimum film [m] and its angle [rad] (parabolic interpolation) */
  double p_max, theta_p_max; /* maximum pressure [Pa] and its angle [rad] */
  double u_bar;    /* entrainment speed (U_B + U_J)/2 [m/s] */
  double hersey;   /* H = eta u_bar R_B / W [-] */
  double Fp[2];    /* pressure force of the film on the journal [N/m] (Eq. 16) */
  double Ft[2];    /* shear force of the film on the journal [N/m] (Eq. 16) */
  double T_B;      /* torque of the film on the bearing about O, CCW [N m/m] (Eq. 17) */
  double T_J;      /* torque of the film on the journal about its centre O' [N m/m] */
  double T_J_O;    /* torque of the film on the journal about O [N m/m] (Eq. 17 as printed) */
  double chi_B, chi_J; /* resisting torque parameters C/(W R_B) [-], positive when resisting */
  double P_vd_B, P_vd_J; /* viscoelastic dissipation [W/m] (Eq. 19) */
  double chi_vB, chi_vJ; /* hysteretic torque parameters P_vd/(|omega| W R_B) [-] */
  double P_vd_B_n1, P_vd_J_n1; /* the n = 1 (far-field, rotating net force) part of P_vd [W/m] */
  double chi_vB_no_n1, chi_vJ_no_n1; /* chi_v without the n = 1 part (MODEL.md s. 3) [-] */
  double P_in;     /* power put in by the two drives [W/m] */
  double D_film;   /* viscous dissipation in the film [W/m] */
  double theta_app;/* angle of the pressure resultant on the bearing [rad] */
  double arm;      /* moment arm of that resultant about O [m] */
  double q_film;   /* mass flux per unit length in the full-film zone, mean [m^2/s] */
  double q_dev;    /* its largest deviation over the full-film arc ends [m^2/s] */
  double theta_film_end; /* angle where the full film ends (first cavitated arc downstream of
                            the pressure peak) [rad]; NAN if there is no cavitation */
  double contact_half_angle; /* dry mode: half-angle of the contact arc [rad] (edge fit) */
  /* ---- JFO cavitation (cavitation = VEHL_CAV_JFO, vehl_jfo.c); other models: film = 1,
     the scalars NAN ---- */
  double *film;    /* film fraction theta per arc [-], 0 <= theta <= 1 (1: full film) */
  double theta_rupture; /* arc end where the full film ruptures (first cavity downstream of
                           the groove, walking with the flow) [rad]; NAN: no cavity */
  double theta_reform;  /* arc end where that cavity reforms (the groove's edge if it reaches
                           it) [rad]; NAN: no cavity */
  double cavitated_fraction; /* fraction of the circumference with theta < 1 [-] */
  double film_fraction_min;  /* smallest film fraction [-] */
  int cavities;         /* number of cavitated zones */
  double q_through;     /* flux through the groove, the film's circulating flow [m^2/s] */
  double q_groove;      /* net flow drawn from the groove, out minus in [m^2/s]: zero in a
                           steady infinitely long bearing (no side leakage); the mass balance */
  vehl_stats stats;
} vehl_result;

typedef struct vehl_workspace vehl_workspace;

vehl_workspace *vehl_workspace_alloc(size_t N);
void vehl_workspace_free(vehl_workspace *ws);

/* Plan: validate, build the operators of both bodies at their speeds (reused while only the
   load changes), set the initial guess. */
int vehl_solver_set(vehl_workspace *ws, const vehl_params *par, const vehl_solver_opts *opt);
/* Change only the load (magnitude W [N/m] and direction [rad]) keeping the plan and state. */
int vehl_solver_set_load(vehl_workspace *ws, double W, double load_angle);
/* One damped semismooth Newton step. */
int vehl_solver_iterate(vehl_workspace *ws);
/* VEHL_SUCCESS when the scaled residual is below tol, VEHL_CONTINUE otherwise. */
int vehl_solver_test(const vehl_workspace *ws, double tol);
double vehl_solver_residual(const vehl_workspace *ws);
const vehl_stats *vehl_solver_stats(const vehl_workspace *ws);

/* Driver: plan, continuation in load from a nearly rigid state, Newton to tol, validity checks.
   `res` must come from vehl_result_alloc(par->N). On a non-zero status `res` holds only stats. */
int vehl_solve(vehl_workspace *ws, const vehl_params *par, const vehl_solver_opts *opt,
               vehl_result *res);
/* Warm start: solve for new parameters from the state left by the previous solve (sweeps);
   falls back to the full driver if the warm Newton fails. */
int vehl_solve_warm(vehl_workspace *ws, const vehl_params *par, const vehl_solver_opts *opt,
                    vehl_result *res);

vehl_result *vehl_result_alloc(size_t N);
void vehl_result_free(vehl_result *r);

/* Grid sequencing in vehl_solve (default on): a fine grid starts from the solution on a coarser
   grid (vehl_continuation.c). Off: the continuation from the rigid state alone (comparisons). */
void vehl_solver_sequencing(vehl_workspace *ws, int on);
/* Newton-Krylov on grids N >= 1024 (default on): FFT products, multigrid preconditioner over the
   sequencing levels (vehl_krylov.c); with both bodies rigid, the tridiagonal Newton system
   (vehl_tri.c) and, for the dynamic coefficients, its direct solve. Off: the dense reduced LU on
   every grid (comparisons). */
void vehl_solver_krylov(vehl_workspace *ws, int on);
size_t vehl_solver_krylov_iterations(const vehl_workspace *ws);

/* The supply at the maximum film (Raimondi-Boyd's feed; issue 14): solve, move theta_supply to
   the arc of the largest film, solve again (warm) until the supply sits on that arc (or two
   adjacent arcs alternate: the last solution is kept). Any cavitation model; `rounds` (may be
   NULL) receives the number of solves, `theta_s` (may be NULL) the supply angle of the last
   solution (its arc's centre) [rad]. */
int vehl_solve_supply_maxfilm(vehl_workspace *ws, const vehl_params *par,
                              const vehl_solver_opts *opt, vehl_result *res, size_t *rounds,
                              double *theta_s);

/* Fill `res` from the current state (post-processing, Eqs. 16-19). */
int vehl_solver_result(vehl_workspace *ws, vehl_result *res);

#endif
