/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_quantity: the one table of the reported scalar quantities of a `vehl_result`

Every scalar a solve reports (eccentricity, attitude, minimum film, pressure peak, torque and
hysteresis parameters, powers, forces ...) is listed once, in `VEHL_QUANTITIES` below, with its
name (the HDF5 attribute / sweep dataset name), unit, meaning and paper equation, where it lives
in `vehl_result` (offsetof), how the frozen regression scales its absolute tolerance, and which
outputs show it. The HDF5 writer (solution attributes, sweep arrays), `vehl_sweep` (one array
per quantity), the command line summary, the regression tool and the paper macros all loop over
this table instead of typing the list by hand.
*/
#ifndef VEHL_QUANTITY_H
#define VEHL_QUANTITY_H
#include <stddef.h>
#include "vehl_solver.h"

/* absolute-tolerance scale of the frozen regression (vehl_regress.c): atol = rtol x scale */
typedef enum {
  VEHL_QS_ONE = 0,   /* 1 (eps [-], angles [rad]) */
  VEHL_QS_CLEARANCE, /* the clearance c (films, gaps); in a sweep: max |value| over the sweep */
  VEHL_QS_MAGNITUDE, /* |value| itself (p_max); in a sweep: max |value| */
  VEHL_QS_TORQUE,    /* max(|chi_B|, |chi_J|); in a sweep: max |value| */
  VEHL_QS_POWER      /* |P_in| (powers) */
} vehl_qscale;

/* how the paper macros print a quantity (vehl_macros.c) */
typedef enum {
  VEHL_QD_AS_IS = 0, /* the value in its unit */
  VEHL_QD_DEG,       /* rad -> degrees */
  VEHL_QD_PER_C,     /* divided by the clearance c */
  VEHL_QD_PER_E0     /* divided by the soft body's rubbery modulus E_0 */
} vehl_qdisplay;

enum {
  VEHL_QF_SUMMARY = 1,  /* printed by the command line after a single solve */
  VEHL_QF_ROW = 2,      /* a column of the command line's sweep table */
  VEHL_QF_REG = 4,      /* frozen by the regression for solution groups */
  VEHL_QF_REGSWEEP = 8, /* frozen by the regression for sweep groups */
  VEHL_QF_DRY = 16,     /* defined in dry-contact mode only (written only then) */
  VEHL_QF_EVERYWHERE = 15 /* summary, sweep table, both regressions */
};

/* X(ID, name, member, unit, scale, flags, macro key, display, digits, meaning) */
#define VEHL_QUANTITIES(X)                                                                        \
  X(EX, "ex", ex, "m", VEHL_QS_ONE, 0,                                                            \
    NULL, 0, 0, "journal centre O', x [m]")                                                       \
  X(EY, "ey", ey, "m", VEHL_QS_ONE, 0,                                                            \
    NULL, 0, 0, "journal centre O', y [m]")                                                       \
  X(EPS, "eps", eps, "1", VEHL_QS_ONE, VEHL_QF_EVERYWHERE,                                        \
    "eps", VEHL_QD_AS_IS, 3, "eccentricity ratio |e|/c")                                          \
  X(ATTITUDE, "attitude", attitude, "rad", VEHL_QS_ONE, VEHL_QF_EVERYWHERE,                       \
    "attitude", VEHL_QD_DEG, 3, "attitude angle, load line to line of centres, CCW")              \
  X(H_MIN, "h_min", h_min, "m", VEHL_QS_CLEARANCE, VEHL_QF_EVERYWHERE,                            \
    "hmin", VEHL_QD_PER_C, 3, "minimum film thickness (gap in dry mode)")                         \
  X(THETA_H_MIN, "theta_h_min", theta_h_min, "rad", VEHL_QS_ONE, VEHL_QF_SUMMARY | VEHL_QF_REG,   \
    "thetahmin", VEHL_QD_DEG, 4, "angle of the minimum film")                                     \
  X(P_MAX, "p_max", p_max, "Pa", VEHL_QS_MAGNITUDE, VEHL_QF_EVERYWHERE,                           \
    "pmax", VEHL_QD_PER_E0, 3, "maximum pressure")                                                \
  X(THETA_P_MAX, "theta_p_max", theta_p_max, "rad", VEHL_QS_ONE, VEHL_QF_SUMMARY | VEHL_QF_REG,   \
    "thetapmax", VEHL_QD_DEG, 4, "angle of the maximum pressure")                                 \
  X(U_BAR, "u_bar", u_bar, "m/s", VEHL_QS_ONE, 0,                                                 \
    NULL, 0, 0, "entrainment speed (U_B + U_J)/2")                                                \
  X(HERSEY, "hersey", hersey, "1", VEHL_QS_ONE, 0,                                                \
    "hersey", VEHL_QD_AS_IS, 2, "Hersey number eta u_bar R_B / W")                                \
  X(FP_X, "Fp_x", Fp[0], "N/m", VEHL_QS_ONE, 0,                                                   \
    NULL, 0, 0, "pressure force of the film on the journal, x (Eq. 16)")                          \
  X(FP_Y, "Fp_y", Fp[1], "N/m", VEHL_QS_ONE, 0,                                                   \
    NULL, 0, 0, "pressure force of the film on the journal, y (Eq. 16)")                          \
  X(FT_X, "Ft_x", Ft[0], "N/m", VEHL_QS_ONE, 0,                                                   \
    NULL, 0, 0, "shear force of the film on the journal, x (Eq. 16)")                             \
  X(FT_Y, "Ft_y", Ft[1], "N/m", VEHL_QS_ONE, 0,                                                   \
    NULL, 0, 0, "shear force of the film on the journal, y (Eq. 16)")                             \
  X(T_B, "T_B", T_B, "N m/m", VEHL_QS_ONE, 0,                                                     \
    NULL, 0, 0, "torque of the film on the bearing about O, CCW (Eq. 17)")                        \
  X(T_J, "T_J", T_J, "N m/m", VEHL_QS_ONE, 0,                                                     \
    NULL, 0, 0, "torque of the film on the journal about its centre O'")                          \
  X(T_J_O, "T_J_O", T_J_O, "N m/m", VEHL_QS_ONE, 0,                                               \
    NULL, 0, 0, "torque of the film on the journal about O (Eq. 17 as printed)")                  \
  X(CHI_B, "chi_B", chi_B, "1", VEHL_QS_TORQUE, VEHL_QF_EVERYWHERE,                               \
    "chiB", VEHL_QD_AS_IS, 3, "resisting torque parameter of the bearing T_B/(W R_B)")            \
  X(CHI_J, "chi_J", chi_J, "1", VEHL_QS_TORQUE, VEHL_QF_EVERYWHERE,                               \
    "chiJ", VEHL_QD_AS_IS, 3, "resisting torque parameter of the journal T_J/(W R_B), about O'")  \
  X(CHI_VB, "chi_vB", chi_vB, "1", VEHL_QS_TORQUE, VEHL_QF_EVERYWHERE,                            \
    "chivB", VEHL_QD_AS_IS, 3,                                                                    \
    "hysteretic torque parameter of the bearing P_vd_B/(|omega_B| W R_B) (Eq. 19)")               \
  X(CHI_VB_NO_N1, "chi_vB_no_n1", chi_vB_no_n1, "1", VEHL_QS_TORQUE, VEHL_QF_EVERYWHERE,          \
    "chivBnoone", VEHL_QD_AS_IS, 3, "chi_vB without the n = 1 part (MODEL.md s. 3)")              \
  X(CHI_VJ, "chi_vJ", chi_vJ, "1", VEHL_QS_TORQUE,                                                \
    VEHL_QF_SUMMARY | VEHL_QF_REG | VEHL_QF_REGSWEEP,                                             \
    "chivJ", VEHL_QD_AS_IS, 3,                                                                    \
    "hysteretic torque parameter of the journal P_vd_J/(|omega_J| W R_B) (Eq. 19)")               \
  X(CHI_VJ_NO_N1, "chi_vJ_no_n1", chi_vJ_no_n1, "1", VEHL_QS_TORQUE, VEHL_QF_SUMMARY,             \
    NULL, 0, 0, "chi_vJ without the n = 1 part (MODEL.md s. 3)")                                  \
  X(P_VD_B, "P_vd_B", P_vd_B, "W/m", VEHL_QS_POWER, VEHL_QF_REG,                                  \
    NULL, 0, 0, "viscoelastic dissipation in the bearing (Eq. 19)")                               \
  X(P_VD_J, "P_vd_J", P_vd_J, "W/m", VEHL_QS_POWER, VEHL_QF_REG,                                  \
    NULL, 0, 0, "viscoelastic dissipation in the journal (Eq. 19)")                               \
  X(P_VD_B_N1, "P_vd_B_n1", P_vd_B_n1, "W/m", VEHL_QS_POWER, 0,                                   \
    NULL, 0, 0, "the n = 1 part of P_vd_B")                                                       \
  X(P_VD_J_N1, "P_vd_J_n1", P_vd_J_n1, "W/m", VEHL_QS_POWER, 0,                                   \
    NULL, 0, 0, "the n = 1 part of P_vd_J")                                                       \
  X(P_IN, "P_in", P_in, "W/m", VEHL_QS_POWER, VEHL_QF_REG,                                        \
    NULL, 0, 0, "power put in by the two drives")                                                 \
  X(D_FILM, "D_film", D_film, "W/m", VEHL_QS_POWER, VEHL_QF_REG,                                  \
    NULL, 0, 0, "viscous dissipation in the film")                                                \
  X(THETA_APP, "theta_app", theta_app, "rad", VEHL_QS_ONE, 0,                                     \
    NULL, 0, 0, "angle of the pressure resultant on the bearing")                                 \
  X(ARM, "arm", arm, "m", VEHL_QS_ONE, 0,                                                         \
    NULL, 0, 0, "moment arm of that resultant about O")                                           \
  X(Q_FILM, "q_film", q_film, "m^2/s", VEHL_QS_ONE, 0,                                            \
    NULL, 0, 0, "mass flux per unit length in the full-film zone, mean")                          \
  X(Q_DEV, "q_dev", q_dev, "m^2/s", VEHL_QS_ONE, 0,                                               \
    NULL, 0, 0, "largest deviation of the flux over the full-film arc ends")                      \
  X(THETA_FILM_END, "theta_film_end", theta_film_end, "rad", VEHL_QS_ONE, 0,                      \
    NULL, 0, 0, "angle where the full film ends (NaN without cavitation)")                        \
  X(CONTACT_HALF_ANGLE, "contact_half_angle", contact_half_angle, "rad", VEHL_QS_ONE,             \
    VEHL_QF_DRY,                                                                                  \
    NULL, 0, 0, "dry mode: half-angle of the contact arc")

#define VEHL_Q_ENUM_(ID, name, member, unit, scale, flags, key, disp, sig, meaning) VEHL_Q_##ID,
enum { VEHL_QUANTITIES(VEHL_Q_ENUM_) VEHL_NQ };
#undef VEHL_Q_ENUM_

typedef struct {
  const char *name;    /* HDF5 attribute (solution) / dataset (sweep) name */
  const char *unit;    /* SI unit, "1" for dimensionless */
  const char *meaning; /* one line, with the paper equation */
  size_t offset;       /* offsetof(vehl_result, member): a double */
  vehl_qscale scale;   /* regression tolerance scale */
  int flags;           /* VEHL_QF_* */
  const char *macro;   /* paper macro key (fig/group/<macro>), NULL if none */
  vehl_qdisplay display;
  int digits;          /* significant digits of the macro */
} vehl_quantity;

extern const vehl_quantity vehl_quantities[VEHL_NQ];

/* the value of quantity q (0 <= q < VEHL_NQ) in r */
double vehl_quantity_get(const vehl_result *r, int q);
/* the index of the quantity named `name`, -1 if none */
int vehl_quantity_find(const char *name);

#endif
