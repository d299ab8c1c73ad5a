/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_reynolds: the Reynolds equation on a prescribed film (paper Eqs. 14-15, MODEL.md s. 2)

Usable on its own (a 1-D slider or a rigid bearing with a given film) and by the coupled solver.
N equal arcs of angle `dth` on the ring `s = R_B theta`, scaled pressure `pt = p / p_s`, scaled film
`ht = h / c`. Finite-volume flux at the arc end i+1/2:

    qt_{i+1/2} = -K ht_f^3 (pt_{i+1} - pt_i)/dth + ht_f,   ht_f = (ht_i + ht_{i+1})/2,
    K = c^2 p_s / (12 eta u_bar R_B)   (signed with u_bar),

and the arc residual `r_i = sgn(u_bar) (qt_{i+1/2} - qt_{i-1/2})`, which is `dq/ds` up to a positive
factor (mass conservation: `r_i = 0` in the full film). Cavitation (MODEL.md s. 2):

- Reynolds (Swift-Stieber): `min(pt_i, r_i / d_i) = 0` with `d_i = |K| (ht_{i+1/2}^3 + ht_{i-1/2}^3)/dth`
  (the stencil's diagonal, so that both arguments are pressures);
- none (full Sommerfeld): `r_i / d_i = 0`, sub-ambient pressure allowed.

The supply arc carries `pt = 0` (the supply condition that makes the 360-degree problem unique).
Opened at the supply arc the ring is a 1-D domain with `p = 0` at both ends: a slider bearing whose
film is `ht` on the arcs 1 .. N-1.

The stencil functions are inline: the coupled Newton solver evaluates them in its inner loops.
*/
#ifndef VEHL_REYNOLDS_H
#define VEHL_REYNOLDS_H
#include <math.h>
#include <stddef.h>

typedef enum {
  VEHL_CAV_REYNOLDS = 0, /* Reynolds (Swift-Stieber) complementarity (default) */
  VEHL_CAV_NONE = 1,     /* full Sommerfeld: no cavitation, sub-ambient pressure allowed */
  VEHL_CAV_GUMBEL = 2,   /* half Sommerfeld: full-Sommerfeld film, negative pressure discarded
                            (rigid bodies with prescribed eccentricity only) */
  VEHL_CAV_JFO = 3       /* Jakobsson-Floberg-Olsson mass-conserving cavitation (below) */
} vehl_cavitation;

typedef struct {
  size_t N;                   /* number of equal arcs */
  double dth;                 /* arc angle 2 pi / N [rad] */
  double K;                   /* c^2 p_s / (12 eta u_bar R_B) [-], signed with u_bar */
  double sg;                  /* sgn(u_bar): +1 or -1 (flow direction) */
  size_t supply;              /* supply arc: pt = 0 there */
  vehl_cavitation cavitation; /* VEHL_CAV_REYNOLDS or VEHL_CAV_NONE (GUMBEL: as NONE here) */
  /* JFO only: the flooded groove is the arcs supply, supply+1, .., supply+ngroove-1 (mod N),
     where pt = p_groove and the film fraction is 1 (0 counts as 1 arc) */
  size_t ngroove;             /* arcs of the groove (JFO) */
  double p_groove;            /* groove (supply) pressure / p_s [-], >= 0 (JFO) */
} vehl_reynolds;

/* The problem of arcs N, scaled by the pressure scale p_s [Pa], for a clearance c [m], radius R_B
   [m], viscosity eta [Pa s] and entrainment speed u_bar [m/s] (!= 0); supply arc `supply`. */
vehl_reynolds vehl_reynolds_make(size_t N, double c, double R_B, double eta, double u_bar,
                                 double p_s, size_t supply, vehl_cavitation cav);

/* Arc residual r_i and its scale d_i (above) for film h and pressure p (scaled, length N), with
   the film's rounding errors lo (vehl_ws_film: h_j = 1 + delta_j rounded, lo_j = delta_j - (h_j -
   1)), or NULL (a film given as it is). The Couette part hp - hm = (h_{i+1} - h_{i-1}) / 2 is taken
   apart from the Poiseuille fluxes (the difference of the rounded h is exact, Sterbenz), and with
   lo r_i is exact to the rounding of delta rather than of h ~ 1 (light loads, vehl_system.c). */
static inline void vehl_reynolds_arc_lo(const vehl_reynolds *R, const double *h, const double *lo,
                                        const double *p, size_t i, double *r, double *d)
{
  const size_t N = R->N, ip = i + 1 == N ? 0 : i + 1, im = i == 0 ? N - 1 : i - 1;
  const double K = R->K, dth = R->dth;
  const double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
  const double qp = -K * hp * hp * hp * (p[ip] - p[i]) / dth;
  const double qm = -K * hm * hm * hm * (p[i] - p[im]) / dth;
  const double dh = (h[ip] - h[im]) + (lo ? lo[ip] - lo[im] : 0.0);
  *r = R->sg * ((qp - qm) + 0.5 * dh);
  *d = fabs(K) * (hp * hp * hp + hm * hm * hm) / dth;
}

static inline void vehl_reynolds_arc(const vehl_reynolds *R, const double *h, const double *p,
                                     size_t i, double *r, double *d)
{
  vehl_reynolds_arc_lo(R, h, NULL, p, i, r, d);
}

/* The complementarity residual of arc i (a pressure): pt on the supply arc, else
   min(pt, r/d) (Reynolds) or r/d (no cavitation). */
static inline double vehl_reynolds_phi(const vehl_reynolds *R, size_t i, double p, double r,
                                       double d)
{
  return i == R->supply ? p : (R->cavitation == VEHL_CAV_REYNOLDS ? fmin(p, r / d) : r / d);
}

/* Jacobian row of r_i: dp[k] = dr_i/dpt_j and dh[k] = dr_i/dht_j for j = i+1, i, i-1 (k = 0, 1,
   2). */
static inline void vehl_reynolds_row(const vehl_reynolds *R, const double *h, const double *p,
                                     size_t i, double dp[3], double dh[3])
{
  const size_t N = R->N, ip = i + 1 == N ? 0 : i + 1, im = i == 0 ? N - 1 : i - 1;
  const double K = R->K, sg = R->sg, dth = R->dth;
  double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
  double cp = sg * K * hp * hp * hp / dth, cm = sg * K * hm * hm * hm / dth; /* > 0 */
  double ap = 0.5 * (-3 * K * hp * hp * (p[ip] - p[i]) / dth + 1);
  double am = 0.5 * (-3 * K * hm * hm * (p[i] - p[im]) / dth + 1);
  dp[0] = -cp; dp[1] = cp + cm; dp[2] = -cm;
  dh[0] = sg * ap; dh[1] = sg * (ap - am); dh[2] = -sg * am;
}

/* ---- JFO: Jakobsson-Floberg-Olsson mass-conserving cavitation (VEHL_CAV_JFO) ----
   Complementarity form (Giacopini et al. 2010; Bertocchi et al. 2013; Almqvist et al. 2014):
   pressure pt >= 0, film fraction 0 <= theta <= 1, pt (1 - theta) = 0, and on every arc outside
   the groove the mass balance r_i = sgn(u_bar) (qt_{i+1/2} - qt_{i-1/2}) = 0 with the flux

       qt_{i+1/2} = -K ht_f^3 (pt_{i+1} - pt_i)/dth + ht_f theta_up,

   theta_up the film fraction of the upstream arc of that end (i for u_bar > 0, i+1 otherwise).
   One unknown per arc, the complementarity pair eliminated: x_i with pt_i = max(x_i, 0) and
   theta_i = 1 + min(x_i, 0) (so min(pt, 1 - theta) = 0 holds identically; x is the pressure on
   a full-film arc and theta - 1 on a cavitated one). The semismooth Newton step on the min-form
   with its active set {pt <= 1 - theta} is exactly the Newton step in x with the column of each
   arc taken from the side of its sign. Full film (x > 0 everywhere) is the Reynolds stencil
   above, term by term. Groove arcs: x = p_groove (pt = p_groove, theta = 1). */
static inline double vehl_jfo_p(double x) { return x > 0 ? x : 0.0; }
static inline double vehl_jfo_theta(double x) { return x < 0 ? 1.0 + x : 1.0; }
/* 1 if arc i is in the groove (JFO; a Reynolds problem's groove is its supply arc) */
static inline int vehl_reynolds_in_groove(const vehl_reynolds *R, size_t i)
{
  const size_t ng = R->ngroove ? R->ngroove : 1;
  return (i + R->N - R->supply) % R->N < ng;
}

/* JFO arc residual r_i (mass balance, units of qt) and its scale d_i for the film h and the
   unknowns x (above). */
static inline void vehl_reynolds_jfo_arc(const vehl_reynolds *R, const double *h, const double *x,
                                         size_t i, double *r, double *d)
{
  const size_t N = R->N, ip = i + 1 == N ? 0 : i + 1, im = i == 0 ? N - 1 : i - 1;
  const double K = R->K, dth = R->dth;
  double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
  double pp = vehl_jfo_p(x[ip]), p0 = vehl_jfo_p(x[i]), pm = vehl_jfo_p(x[im]);
  double tp = vehl_jfo_theta(R->sg > 0 ? x[i] : x[ip]);
  double tm = vehl_jfo_theta(R->sg > 0 ? x[im] : x[i]);
  double qp = -K * hp * hp * hp * (pp - p0) / dth + hp * tp;
  double qm = -K * hm * hm * hm * (p0 - pm) / dth + hm * tm;
  *r = R->sg * (qp - qm);
  *d = fabs(K) * (hp * hp * hp + hm * hm * hm) / dth;
}

/* JFO residual of arc i: x_i - p_groove in the groove, else r_i / d_i (a pressure). */
static inline double vehl_reynolds_jfo_phi(const vehl_reynolds *R, size_t i, double x, double r,
                                           double d)
{
  return vehl_reynolds_in_groove(R, i) ? x - R->p_groove : r / d;
}

/* JFO Jacobian row of r_i: dx[k] = dr_i/dx_j and dh[k] = dr_i/dht_j for j = i+1, i, i-1
   (k = 0, 1, 2); the column of arc j is its pressure's (x_j > 0) or its film fraction's. */
static inline void vehl_reynolds_jfo_row(const vehl_reynolds *R, const double *h, const double *x,
                                         size_t i, double dx[3], double dh[3])
{
  const size_t N = R->N, ip = i + 1 == N ? 0 : i + 1, im = i == 0 ? N - 1 : i - 1;
  const double K = R->K, sg = R->sg, dth = R->dth;
  double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
  double pp = vehl_jfo_p(x[ip]), p0 = vehl_jfo_p(x[i]), pm = vehl_jfo_p(x[im]);
  double tp = vehl_jfo_theta(sg > 0 ? x[i] : x[ip]);
  double tm = vehl_jfo_theta(sg > 0 ? x[im] : x[i]);
  double cp = sg * K * hp * hp * hp / dth, cm = sg * K * hm * hm * hm / dth; /* > 0 */
  /* pressure parts */
  double gp = -cp, g0 = cp + cm, gm = -cm;
  /* film-fraction parts: theta_up of the end i+1/2 is arc i (sg > 0) or i+1; of i-1/2, i-1 or i */
  double fp = sg > 0 ? 0.0 : sg * hp, f0 = sg > 0 ? hp : -sg * hm, fm = sg > 0 ? -hm : 0.0;
  dx[0] = x[ip] > 0 ? gp : fp;
  dx[1] = x[i] > 0 ? g0 : f0;
  dx[2] = x[im] > 0 ? gm : fm;
  double ap = 0.5 * (-3 * K * hp * hp * (pp - p0) / dth + tp);
  double am = 0.5 * (-3 * K * hm * hm * (p0 - pm) / dth + tm);
  dh[0] = sg * ap; dh[1] = sg * (ap - am); dh[2] = -sg * am;
}

/* The JFO flux qt of the arc end i+1/2 (units of u_bar c, as above). */
static inline double vehl_reynolds_jfo_flux(const vehl_reynolds *R, const double *h,
                                            const double *x, size_t i)
{
  const size_t ip = (i + 1) % R->N;
  double hp = 0.5 * (h[i] + h[ip]);
  return -R->K * hp * hp * hp * (vehl_jfo_p(x[ip]) - vehl_jfo_p(x[i])) / R->dth +
         hp * vehl_jfo_theta(R->sg > 0 ? x[i] : x[ip]);
}

/* The fixed-film JFO problem on the ring (standalone: a slider, a pocket or a rigid bearing on
   a prescribed film): semismooth Newton in x (above), each step one Thomas solve on the ring
   opened at the groove, with backtracking on |phi|_2. `x` (length N) is the start and receives
   the solution (pt = max(x, 0), theta = 1 + min(x, 0)); tol on max |phi|. Returns VEHL_SUCCESS,
   VEHL_EMAXITER (not converged in max_iter steps, residual in *resid), or VEHL_EINVAL. Scratch:
   VEHL_REYNOLDS_WORK(N) doubles. `iters` (may be NULL) receives the Newton steps. */
int vehl_reynolds_jfo_solve(const vehl_reynolds *R, const double *h, double *x, double tol,
                            size_t max_iter, double *work, size_t *iters, double *resid);
/* max |phi| of the JFO problem (phi may be NULL) */
double vehl_reynolds_jfo_residual(const vehl_reynolds *R, const double *h, const double *x,
                                  double *phi);

/* Residuals of the whole ring: r, d (may be NULL) and phi (length N); returns max |phi|. */
double vehl_reynolds_residual(const vehl_reynolds *R, const double *h, const double *p,
                              double *r, double *d, double *phi);

/* Size (in doubles) of the scratch `work` that vehl_reynolds_lcp needs. */
#define VEHL_REYNOLDS_WORK(N) (8 * (size_t)(N))

/* The fixed-film problem: the pressure on the film h (Reynolds cavitation: the linear
   complementarity problem, an M-matrix one, by primal-dual active-set sweeps, each a tridiagonal
   solve on the ring opened at the supply arc; no cavitation: one linear solve). `act` (length N,
   1 = cavitated, pt = 0) is the starting set and receives the final one; the pressure goes to
   p_out when it is not NULL. Returns the number of sweeps (at most 4 N + 1). */
size_t vehl_reynolds_lcp(const vehl_reynolds *R, const double *h, int *act, double *p_out,
                         double *work);

/* The same with a source: the arc balance is r_i + src_i = 0 (src in the units of r, e.g. the
   squeeze term (R_B dth/|u_bar|) d ht_i/dt of a moving journal, vehl_dynamics.h); src may be
   NULL. */
size_t vehl_reynolds_lcp_source(const vehl_reynolds *R, const double *h, const double *src,
                                int *act, double *p_out, double *work);

/* Convenience: the pressure on a prescribed film from an empty cavitated set (supply arc
   only). Returns VEHL_SUCCESS, or VEHL_EINVAL for a non-positive film or bad sizes. */
int vehl_reynolds_solve(const vehl_reynolds *R, const double *h, double *p, int *act,
                        double *work);

#endif
