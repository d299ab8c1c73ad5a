/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_dynamics: dynamic stiffness and damping of the bearing, K(Omega) and C(Omega)

For a small motion of the journal centre `delta_e e^{i Omega t}` about a converged steady state the
film force on the journal changes by `delta_F = -(K + i Omega C) delta_e` (x, y as in MODEL.md s. 1,
SI units per unit length: K [N/m^2], C [N s/m^2]). The linearised problem (paper/MODEL.md s. 8):

- Reynolds with its squeeze term, `dq/ds + dh/dt = 0`, linearised about the steady film, on the
  pressurised arcs of the steady state (the cavitation boundary and the supply arc are held: delta p
  = 0 there);
- each viscoelastic body deforms through its compliance at the frequency its material sees: a
  lab-frame perturbation `e^{i(n theta + Omega t)}` on a body moving at omega_b is seen at
  `n omega_b + Omega` (MODEL.md s. 7; vehl_operator_eigenvalues_shift);
- the load balance is dropped: the journal centre is the input.

One complex linear system (two right-hand sides, delta e_x and delta e_y) per frequency, with the
steady Newton matrix's structure: the 3-point Reynolds stencils (vehl_reynolds_row) and the film
compliance circulant at the shifted frequencies. N < 128: one dense complex LU; N >= 128: block
GMRES with FFT products, preconditioned by the steady solve's own Newton LU (its grid's, or on
Newton-Krylov grids the kept coarse level's in a two-grid cycle; falls back to the LU if it does
not converge; vehl_solver_krylov(ws, 0) makes it dense, as for the steady solver). The
preconditioner is read from the workspace as the steady solve left it. At Omega = 0 the damping
C(0) = Im dZ/dOmega comes from the same factorisation or preconditioner.
*/
#ifndef VEHL_DYNAMICS_H
#define VEHL_DYNAMICS_H
#include <stddef.h>
#include "vehl_solver.h"

typedef struct {
  double Omega;  /* perturbation (whirl) frequency [rad/s] */
  double K[4];   /* stiffness K_xx, K_xy, K_yx, K_yy [N/m^2] (per unit length): K_ab = -dF_a/de_b */
  double C[4];   /* damping C_xx, C_xy, C_yx, C_yy [N s/m^2]; at Omega = 0 the limit dIm Z/dOmega */
} vehl_coefficients;

/* The coefficients at the n frequencies Omega[] [rad/s] about the steady state held by `ws` (the
   last vehl_solve / vehl_solve_warm on it must have returned VEHL_SUCCESS; EHL with Reynolds or no
   cavitation). Returns a status. C = Im Z / Omega at Omega != 0 (at 0 the limit dIm Z/dOmega):
   below |Omega| = 0.05 omega_eff (omega_eff = 2 |u_bar| / R_B) the response is solved for as the
   increment from Omega = 0, which keeps C's relative error at the solve's (a direct solve would
   leave it rtol omega_eff / |Omega|); a frequency where max |Im Z| is below 1e-8 of max |Z| is
   refused with VEHL_EINVAL (round-off, about 1e-16 / that share, would decide C). Rigid bodies:
   Z = K + i Omega C exactly, C is solved for itself, no frequency is refused. */
int vehl_dynamics_coefficients(vehl_workspace *ws, const double *Omega, size_t n,
                               vehl_coefficients *out);

/* The complex impedance Z = K + i Omega C [N/m^2] at one frequency, row-major Z_xx, Z_xy, Z_yx,
   Z_yy (for tests and analysis). */
int vehl_dynamics_impedance(vehl_workspace *ws, double Omega, double complex Z[4]);

/* The same with the perturbed pressure: dp[b N + i] [Pa/m] is the pressure at arc i per unit
   displacement of the journal centre in x (b = 0) or y (b = 1) (may be NULL). */
int vehl_dynamics_response(vehl_workspace *ws, double Omega, double complex Z[4],
                           double complex *dp);

/* The relative residual at which each GMRES solve (N >= 128) stops, rtol in [1e-12, 1e-3]
   (default VEHL_DYNAMICS_RTOL; kept by the workspace for its later calls): the solve ends when
   GMRES's estimate is below rtol and the true residual below 10 rtol (or at the round-off floor,
   below). The coefficients' error from the solve: Z within about 1 rtol of max |Z|, C within
   1.5 rtol of max |C| (C(0) 4 rtol) (measured over HS, SH, SS, N = 256, 512, rtol 1e-3 .. 1e-6,
   Omega = 0.002 .. 10 omega_eff; below 4 omega_eff, where the damping is a small share of Z,
   each solve is held to rtol |Omega| / (4 omega_eff), at least 1e-12, for that; in the
   increment's range far below, C's error reached 7-14 rtol, SH-like, Omega = 1e-8 .. 1e-6
   rad/s, rtol 1e-4 .. 1e-3; at the default rtol up to 2e-9 of max |C| there); the dense LU
   (N < 128) is exact and ignores it. Returns
   VEHL_EINVAL (and changes nothing) outside that range. */
#define VEHL_DYNAMICS_RTOL 1e-11
int vehl_dynamics_set_tolerance(vehl_workspace *ws, double rtol);

/* The largest relative residual ||b - A x|| / ||b|| of the GMRES solves of the last
   vehl_dynamics_coefficients / _impedance / _response call on `ws` (0: all by the dense LU:
   N < 128, or the fallback of a GMRES solve that did not converge, up to 4096 pressurised arcs).
   Each solve stops at its tolerance, or where its residual stalls at the round-off floor of the
   FFT products, if that is at most 1e-7 (the floor rises with N: at the Fig. 3 point ~1e-10 at
   N = 4096, 5e-10 at 16384, 1e-8 at 65536, above 1e-7 at 2^18, refused there); the coefficients'
   error from the solve is at most about 1 of it relative to max |Z| (above). */
double vehl_dynamics_residual(const vehl_workspace *ws);

/* The coefficients' grid error by halving: the steady state of `par` and the coefficients at
   the n frequencies Omega[] solved again on par->N / 2 arcs (a workspace of its own, cold;
   GMRES tolerance rtol, 0: the default), and per frequency errK[k] = max_ab |K_ab - K'_ab| /
   max_ab |K_ab|, errC likewise, against the coefficients c[] on par->N. The coefficients converge
   at first order and oscillate with N: an estimate of the error on N, not a bound (against
   N = 8192: 0.80-2.4 times it at N = 512; paper/MODEL.md s. 8). Returns a status: VEHL_EINVAL
   if N / 2 < 32, else that of the solve on N / 2 (the message says which stopped). */
int vehl_dynamics_halving(const vehl_params *par, const vehl_solver_opts *opt, double rtol,
                          const double *Omega, size_t n, const vehl_coefficients *c,
                          double *errK, double *errC);

/* Lund's stability analysis of a rigid rotor of mass m per unit length [kg/m] on this bearing's
   coefficients (one set, taken at one frequency): the equivalent stiffness K_eq [N/m^2], the whirl
   frequency ratio gamma [-] (whirl frequency at the threshold / omega_ref) and the threshold speed
   omega_th [rad/s] above which the rotor whirls unstably, omega_th = sqrt(K_eq / m) / gamma
   (assuming the coefficients at the threshold equal these: exact for a rigid bearing whose K and C
   scale with speed at fixed Sommerfeld number). omega_th = 0 when K_eq <= 0 (unstable for any
   mass: the full-Sommerfeld bearing), INFINITY when no whirl solution exists (stable). */
int vehl_dynamics_lund(const vehl_coefficients *c, double omega_ref, double m, double *K_eq,
                       double *gamma, double *omega_th);

/* Lund's threshold at its own whirl frequency. The rotor at the threshold whirls at nu, and with
   frequency-dependent coefficients (a viscoelastic body) those that decide it are the ones at
   Omega = nu: the thresholds are the roots of g(Omega) = nu^2(K(Omega), C(Omega)) - Omega^2 (nu^2
   of vehl_dynamics_lund's formula; K, C are even in Omega, so Omega >= 0). They are bracketed by
   a scan of [0, Omega_hi] at equally spaced frequencies (Omega_hi = 0: twice the largest of
   |omega_J|, |omega_B| and the whirl frequency at Omega = 0), 16 intervals or more, the step at
   most 1/(4 tau_max) (tau_max the longest retardation time of a viscoelastic body: a Prony
   term's compliance turns over a band of about 1/tau), at most 256 (which wins: above Omega_hi =
   64/tau_max the step is coarser than 1/(4 tau_max)); each sign change is refined
   by Brent's method to |dOmega| <= 1e-10 Omega + 1e-12 Omega_hi. Where g > 0 at the end
   (the whirl frequency above the range) the range doubles, up to 4 times, then VEHL_EMAXITER
   (neither a threshold found nor one excluded); scan->Omega_hi is the range's final end. Two
   roots within one scan step of each other can be missed. 17 + about 8
   per root frequency solves at the paper's points (3-10 cold steady solves, make bench-dynamics).
   Up to max_roots of the *nroots roots into roots[] in increasing nu; none: stable at any rotor
   mass in that range. A coefficient solve's failure is returned with its message. For a rigid
   bearing (coefficients independent of Omega) the root is vehl_dynamics_lund's nu. */
typedef struct {
  double nu;      /* the whirl frequency at the threshold [rad/s] (the coefficients' Omega) */
  double gamma;   /* nu / |omega_ref| */
  double K_eq;    /* [N/m^2] at Omega = nu */
  double m_th;    /* threshold rotor mass per unit length K_eq / nu^2 [kg/m] (<= 0: unstable at
                     any mass); the threshold speed of a rotor of mass m: sqrt(K_eq / m) / gamma */
  double defect;  /* |nu(K(nu), C(nu)) - nu| [rad/s]: how exactly the root is one */
  vehl_coefficients c; /* the coefficients at Omega = nu */
} vehl_whirl;
typedef struct {
  double Omega_hi;  /* the upper end of the scan [rad/s] */
  size_t points;    /* scan points */
  size_t solves;    /* frequency solves in all */
  double residual;  /* the largest relative GMRES residual of them (0: dense LU) */
  size_t poles;     /* sign changes of g through a pole of nu^2 or K_eq (det C = 0, tr C = 0):
                       not roots, rejected by their defect (above 1e-6 of Omega) */
} vehl_whirl_scan;
int vehl_dynamics_whirl(vehl_workspace *ws, double omega_ref, double Omega_hi, vehl_whirl *roots,
                        size_t max_roots, size_t *nroots, vehl_whirl_scan *scan);
/* The root that decides the stability of a rigid rotor: the smallest positive threshold mass (a
   lighter rotor is taken to be stable, the classical assumption behind a positive threshold; a
   root with K_eq <= 0 marks no crossing for a positive mass), or, when every root has K_eq <= 0,
   the first (Lund's reading: unstable at any mass). n when n = 0. */
size_t vehl_dynamics_whirl_primary(const vehl_whirl *roots, size_t n);

/* The threshold speed of a rigid rotor of mass m per unit length [kg/m] on the bearing of par:
   the journal speed omega_J (its sign kept; the load W, the bearing speed omega_B and everything
   else held) at which the rotor's threshold mass (vehl_dynamics_whirl: the smallest of its roots)
   equals m, with the steady state solved afresh at every speed (vehl_solve from cold, in a
   workspace of its own; ws gives only the dynamics tolerance). Lund's sqrt(K_eq/m)/gamma at one
   state assumes the coefficients unchanged at that speed; this does not. From the speed of par
   the search doubles the speed (from a stable state) or halves it (from an unstable one), up to
   12 times (not closer than 10 % to the speed where the mean film speed vanishes, if omega_B
   and omega_J have opposite signs), then refines the bracket in log speed by Brent's method to
   1e-7 relative, and reports the threshold masses at its ends (a jump if they are not both m to
   1e-4). No change of stability in the range: omega_J =
   +-INFINITY (stable up to searched_to) or 0 (unstable down to it), VEHL_SUCCESS. A steady solve
   or whirl search that stops is returned with its reason. */
typedef struct {
  double omega_J;     /* the threshold journal speed [rad/s] (see above for +-inf and 0) */
  double nu;          /* the whirl frequency there [rad/s] */
  double m_th;        /* the threshold mass there [kg/m] (= m at a threshold) */
  double searched_to; /* the last speed of the bracket search [rad/s] */
  int entrainment_limit; /* 1: the search stopped 10 % short of the speed where the mean film
                            speed vanishes (omega_B and omega_J of opposite signs) */
  double m_below, m_above; /* the threshold masses at the final bracket's ends (1e-7 apart in
                              speed): both m at a crossing */
  int jump;           /* 1: they are not (the threshold mass jumps across m there: a change of
                         the steady state or of the deciding root, not a smooth crossing) */
  int direction;      /* +1: stable at par's speed, unstable above the threshold; -1: unstable,
                         stable below it */
  size_t solves;      /* steady solves */
  size_t frequencies; /* frequency solves */
} vehl_threshold;
int vehl_dynamics_threshold_speed(const vehl_workspace *ws, const vehl_params *par,
                                  const vehl_solver_opts *opt, double m, vehl_threshold *out);

#endif
