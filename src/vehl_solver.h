/*
# vehl_solver: the coupled VEHL problem of the journal bearing (paper Section 2)

Unknowns: the pressure on N equal arcs and the journal centre `(e_x, e_y)`. Equations:

- film (MODEL.md s. 2): `h = c - e_x cos(theta) - e_y sin(theta) + u_B - u_J`, `u = L p` with the
  circulant compliance operators of vehl_operator.h (paper Eqs. 11, 15);
- Reynolds (paper Eq. 14), finite volumes, flux `q = -h^3/(12 eta) dp/ds + u_bar h` at the arc
  ends, with Reynolds (Swift-Stieber) cavitation as a complementarity problem at every arc
  (`p >= 0`, `dq/ds >= 0`, `p dq/ds = 0`) and the supply condition `p = 0` at `theta_supply`;
- load balance: the pressure force of the film on the journal balances the external load.

The complementarity is written with the min-function and solved by a semismooth (active-set)
Newton method on the reduced system of the pressurised arcs, with a watchdog / non-monotone line
search on the residual norm and load continuation from a nearly rigid state (STYLE.md: init /
iterate / test plus a driver). A fine grid starts from the solution on half the arcs (grid
sequencing); from N = 1024 on its Newton systems are solved by GMRES with FFT products and a
two-grid preconditioner (the dense LU of a coarser level), below that by a dense LU. A dry-contact mode replaces Reynolds by the gap complementarity
(`gap >= 0`, `p >= 0`, `p gap = 0`) with the same operators.

All solves report a status (vehl_error.h): 0 with a result, or the reason they stopped with the
iteration count and the residual history.
*/
#ifndef VEHL_SOLVER_H
#define VEHL_SOLVER_H
#include <stddef.h>
#include "vehl_material.h"
#include "vehl_operator.h"

typedef enum { VEHL_MODE_EHL = 0, VEHL_MODE_DRY = 1 } vehl_mode;
typedef enum {
  VEHL_N1_PAPER = 0,   /* n = 1 log terms of Eqs. 8 and 10 with lengths in metres (paper) */
  VEHL_N1_PHYSICAL = 1 /* bearing referred to the housing radius, journal to its own radius */
} vehl_n1;

typedef enum {
  VEHL_CAV_REYNOLDS = 0, /* Reynolds (Swift-Stieber) complementarity (default) */
  VEHL_CAV_NONE = 1,     /* full Sommerfeld: no cavitation, sub-ambient pressure allowed */
  VEHL_CAV_GUMBEL = 2    /* half Sommerfeld: full-Sommerfeld film, negative pressure discarded
                            (rigid bodies with prescribed eccentricity only) */
} vehl_cavitation;

typedef struct {
  double R_B;           /* bearing radius R_B [m] */
  double c;             /* radial clearance c = R_B - R_J [m] */
  double eta;           /* lubricant viscosity eta [Pa s] (isoviscous) */
  double omega_B;       /* bearing angular speed [rad/s], counter-clockwise positive */
  double omega_J;       /* journal angular speed [rad/s], counter-clockwise positive */
  double W;             /* external load on the journal per unit length [N/m] */
  double load_angle;    /* direction of the external load on the journal [rad] (-pi/2: down) */
  double theta_supply;  /* supply groove, p = 0 there [rad]; NAN: opposite the load line */
  vehl_material bearing;
  vehl_material journal;
  vehl_kernel bearing_kernel; /* VEHL_KERNEL_BEARING (ring) or VEHL_KERNEL_HALFPLANE (Fig. 2) */
  vehl_n1 n1;           /* convention for the n = 1 rigid-translation term (MODEL.md s. 3) */
  double housing_radius;/* bearing outer radius for VEHL_N1_PHYSICAL [m] */
  int couette_full;     /* 1: Couette shear over 360 deg (Raimondi-Boyd); 0: full-film zone only */
  vehl_mode mode;       /* EHL (default) or dry contact */
  vehl_cavitation cavitation; /* cavitation model (EHL) */
  int prescribe_e;      /* 1: journal centre given (ex, ey), the load is an output; W is then
                           only the pressure scale; default supply at the maximum film */
  double ex, ey;        /* prescribed journal centre [m] (prescribe_e = 1) */
  size_t N;             /* number of equal arcs (elements) */
} vehl_params;

typedef struct {
  double tol;           /* tolerance on the scaled residual (inf-norm, pressure / (W / 2 R_B)) */
  size_t max_iter;      /* Newton iterations per continuation step */
  size_t max_steps;     /* continuation steps */
  double h_min_valid;   /* minimum film / c below which the lubrication model is left [-] */
  double e_max_valid;   /* maximum eccentricity / R_B of the small-gap film [-] */
  int verbose;          /* 1: one line per Newton iteration on stderr */
} vehl_solver_opts;

#define VEHL_HISTORY_MAX 512

typedef struct {
  int status;              /* 0: converged result; >0 stopped (reason); <0 failure */
  size_t iterations;       /* Newton iterations, all continuation steps */
  size_t steps;            /* continuation steps taken */
  size_t linear_solves;    /* dense LU factorisations */
  double residual;         /* final scaled residual (inf-norm) */
  size_t nhistory;
  double history[VEHL_HISTORY_MAX]; /* scaled residual after each Newton iteration */
  size_t active;           /* cavitated (or out-of-contact) arcs at the end */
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
  vehl_stats stats;
} vehl_result;

typedef struct vehl_workspace vehl_workspace;

vehl_params vehl_params_default(void);      /* the paper's HS case of Fig. 3, N = 1024 */

typedef enum {
  VEHL_PAIR_HS = 0, /* rigid journal, soft (viscoelastic) bearing */
  VEHL_PAIR_SH = 1, /* soft journal, rigid bearing */
  VEHL_PAIR_SS = 2, /* both soft */
  VEHL_PAIR_EHL = 3 /* rigid journal, elastic bearing E = E_0 (Fig. 2) */
} vehl_pairing;
/* The paper's data (Section 3): R_B = 0.1 m, c = 0.5 mm, eta = 1 mPa s, nu = 1/2, one creep
   term E_inf = 100 MPa, E_0 = 1 MPa, tau = 1 s; load F = W/(E_0 R_B) [-], dimensionless speeds
   w = omega tau [-]; downward load, supply at the top. */
vehl_params vehl_params_paper(vehl_pairing pairing, double F, double wB, double wJ, size_t N);
vehl_solver_opts vehl_solver_opts_default(void);
/* Validate every parameter; the message names the parameter, its value and valid range. */
int vehl_params_check(const vehl_params *par);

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

/* The paper's method as a baseline (vehl_solver.c, last section): dense quadrature matrices
   (Eq. 12-13), Reynolds at a given film, Aitken-accelerated under-relaxed fixed point, Broyden
   load balance; the same stopping test as vehl_solve. Stats: iterations = fixed-point
   iterations, steps = load-balance steps, linear_solves = Reynolds solves. */
typedef struct {
  double relax;      /* initial under-relaxation factor of the film update [-] */
  int aitken;        /* 1: Irons-Tuck dynamic relaxation */
  size_t max_iter;   /* fixed-point iterations per journal position */
  size_t max_outer;  /* load-balance iterations */
  int warm;          /* 1: start from the workspace's current state (same N and load) */
} vehl_baseline_opts;
vehl_baseline_opts vehl_baseline_opts_default(void);
int vehl_baseline_solve(vehl_workspace *ws, const vehl_params *par, const vehl_solver_opts *opt,
                        const vehl_baseline_opts *bopt, vehl_result *res);

/* Grid sequencing in vehl_solve (default on): a fine grid starts from the solution on half the
   arcs. Off: the continuation from the rigid state alone (for comparisons). */
void vehl_solver_sequencing(vehl_workspace *ws, int on);
/* Newton-Krylov on grids N >= 4096 (default on): FFT products, two-grid preconditioner from the
   dense LU of a coarser level. Off: the dense reduced LU on every grid. */
void vehl_solver_krylov(vehl_workspace *ws, int on);
size_t vehl_solver_krylov_iterations(const vehl_workspace *ws);

/* Internal access for tests and the baseline: the dimensionless state (p/(W/2R_B), e/c). */
double *vehl_solver_state(vehl_workspace *ws);
/* Fill `res` from the current state (post-processing, Eqs. 16-19). */
int vehl_solver_result(vehl_workspace *ws, vehl_result *res);
/* Test hook: Jacobian consistency of one Newton step of length t (see vehl_solver.c). */
double vehl_solver_jacobian_defect(vehl_workspace *ws, double t);

#endif
