/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_params: the parameters of a bearing case, the solver options, the paper's cases

Plain structs with `_default()` constructors (STYLE.md). SI units throughout; the paper's
dimensionless groups (F = W/(E_0 R_B), w = omega tau) are formed by `vehl_params_paper`. Every
parameter is validated by `vehl_params_check`, whose message names the parameter, its value and
the valid range.
*/
#ifndef VEHL_PARAMS_H
#define VEHL_PARAMS_H
#include <stddef.h>
#include "vehl_material.h"
#include "vehl_operator.h"
#include "vehl_reynolds.h"

typedef enum { VEHL_MODE_EHL = 0, VEHL_MODE_DRY = 1 } vehl_mode;
typedef enum {
  VEHL_N1_PAPER = 0,   /* n = 1 log terms of Eqs. 8 and 10 with lengths in metres (paper) */
  VEHL_N1_PHYSICAL = 1 /* bearing referred to the housing radius, journal to its own radius */
} vehl_n1;

typedef struct {
  double R_B;           /* bearing radius R_B [m] */
  double c;             /* radial clearance c = R_B - R_J [m] */
  double eta;           /* lubricant viscosity eta [Pa s] (isoviscous) */
  double omega_B;       /* bearing angular speed [rad/s], counter-clockwise positive */
  double omega_J;       /* journal angular speed [rad/s], counter-clockwise positive */
  double W;             /* external load on the journal per unit length [N/m] */
  double load_angle;    /* direction of the external load on the journal [rad] (-pi/2: down);
                           |load_angle| <= VEHL_ANGLE_MAX */
  double theta_supply;  /* supply groove, p = 0 there [rad]; NAN: opposite the load line;
                           |theta_supply| <= VEHL_ANGLE_MAX */
  vehl_material bearing;
  vehl_material journal;
  vehl_kernel bearing_kernel; /* VEHL_KERNEL_BEARING (ring) or VEHL_KERNEL_HALFPLANE (Fig. 2) */
  vehl_n1 n1;           /* convention for the n = 1 rigid-translation term (MODEL.md s. 3) */
  double housing_radius;/* bearing outer radius for VEHL_N1_PHYSICAL [m] */
  double liner_thickness; /* [m], 0 = holed space (the paper's bearing, paper Eq. 8); > 0: the
                             bearing is a liner of this thickness bonded in a rigid housing of
                             radius R_B + liner_thickness (issue 15, vehl_liner_g): its n = 0 and
                             n = 1 modes are physical, n1 applies to the journal only */
  int couette_full;     /* 1: Couette shear over 360 deg (Raimondi-Boyd); 0: full-film zone only */
  vehl_mode mode;       /* EHL (default) or dry contact */
  vehl_cavitation cavitation; /* cavitation model (EHL) */
  int prescribe_e;      /* 1: journal centre given (ex, ey), the load is an output; W is then
                           only the pressure scale; default supply at the maximum film */
  double ex, ey;        /* prescribed journal centre [m] (prescribe_e = 1) */
  size_t N;             /* number of equal arcs (elements) */
  /* ---- supply groove (issue 14; used by cavitation = VEHL_CAV_JFO) ----
     The groove is centred on the arc containing theta_supply and spans round(supply_width / dth)
     arcs (at least one); on it the film is fully flooded (film fraction 1) at the pressure
     supply_pressure. Defaults 0, 0: the one supply arc at p = 0, the Reynolds model's supply
     condition (results bit-identical to the code before the groove existed). The Reynolds model
     accepts only these defaults. */
  double supply_width;  /* angular width of the groove [rad], >= 0 (0: one arc) */
  double supply_pressure; /* groove pressure (gauge, above the cavity pressure 0) [Pa], >= 0 */
  /* ---- how the dimensionless groups are recorded (no effect on the solve) ----
     The output files give F = W/(E_ref R_B) and w = omega tau_ref. NAN (the default): E_ref is
     E_0 of the bearing if it deforms, else of the journal, and tau_ref vehl_params_tau (the
     bearing's first retardation time, else the journal's). The command line sets both to its own
     case.E_ref (default E_0 of the softer body) and case.tau (default 1 s), so that the file's F
     and w are the ones given (before session 10 a file recorded F = 0.0011 for a run at F =
     2.2e-3 with E_ref = 5e5 Pa, and w_B = 2 for w_B = 0.2 with a bearing tau of 10 s; audit). */
  double E_ref;         /* [Pa], > 0 or NAN */
  double tau_ref;       /* [s], > 0 or NAN */
} vehl_params;

/* largest accepted tolerance on the scaled residual [-] and largest |angle| [rad] */
#define VEHL_TOL_MAX 1e-6
#define VEHL_ANGLE_MAX 1e4
#define VEHL_N_MAX (1u << 20) /* most elements (workspace, result, parameter check) */

typedef struct {
  double tol;           /* tolerance on the scaled residual (inf-norm, pressure / (W / 2 R_B)),
                           in (0, VEHL_TOL_MAX]; a result's residual at the target load */
  size_t max_iter;      /* Newton iterations per continuation step */
  size_t max_steps;     /* continuation steps */
  double h_min_valid;   /* minimum film / c below which the lubrication model is left [-] */
  double e_max_valid;   /* maximum eccentricity / R_B of the small-gap film (EHL) and of the
                           linearised contact geometry (dry) [-] */
  int verbose;          /* 1: one line per Newton iteration on stderr */
} vehl_solver_opts;

vehl_params vehl_params_default(void);      /* the paper's HS case of Fig. 3, N = 1024 */

/* JFO is solved by the dense reduced Newton only (no Newton-Krylov path): the largest grid
   accepted with cavitation = VEHL_CAV_JFO (measured: N = 2048 costs about 1 s per dense LU on
   one core; 4096 would cost about 8 s per Newton step). */
#define VEHL_JFO_N_MAX 2048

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
/* The supply angle in force [rad]: theta_supply as given, or by default opposite the load (a
   prescribed eccentricity: opposite the line of centres). */
double vehl_supply_angle(const vehl_params *p);
/* Validate the solver options (same style). */
int vehl_solver_opts_check(const vehl_solver_opts *opt);

#endif
