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
  VEHL_CAV_GUMBEL = 2    /* half Sommerfeld: full-Sommerfeld film, negative pressure discarded
                            (rigid bodies with prescribed eccentricity only) */
} vehl_cavitation;

typedef struct {
  size_t N;                   /* number of equal arcs */
  double dth;                 /* arc angle 2 pi / N [rad] */
  double K;                   /* c^2 p_s / (12 eta u_bar R_B) [-], signed with u_bar */
  double sg;                  /* sgn(u_bar): +1 or -1 (flow direction) */
  size_t supply;              /* supply arc: pt = 0 there */
  vehl_cavitation cavitation; /* VEHL_CAV_REYNOLDS or VEHL_CAV_NONE (GUMBEL: as NONE here) */
} vehl_reynolds;

/* The problem of arcs N, scaled by the pressure scale p_s [Pa], for a clearance c [m], radius R_B
   [m], viscosity eta [Pa s] and entrainment speed u_bar [m/s] (!= 0); supply arc `supply`. */
vehl_reynolds vehl_reynolds_make(size_t N, double c, double R_B, double eta, double u_bar,
                                 double p_s, size_t supply, vehl_cavitation cav);

/* Arc residual r_i and its scale d_i (above) for film h and pressure p (scaled, length N). */
static inline void vehl_reynolds_arc(const vehl_reynolds *R, const double *h, const double *p,
                                     size_t i, double *r, double *d)
{
  const size_t N = R->N, ip = (i + 1) % N, im = (i + N - 1) % N;
  const double K = R->K, dth = R->dth;
  double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
  double qp = -K * hp * hp * hp * (p[ip] - p[i]) / dth + hp;
  double qm = -K * hm * hm * hm * (p[i] - p[im]) / dth + hm;
  *r = R->sg * (qp - qm);
  *d = fabs(K) * (hp * hp * hp + hm * hm * hm) / dth;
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
  const size_t N = R->N, ip = (i + 1) % N, im = (i + N - 1) % N;
  const double K = R->K, sg = R->sg, dth = R->dth;
  double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
  double cp = sg * K * hp * hp * hp / dth, cm = sg * K * hm * hm * hm / dth; /* > 0 */
  double ap = 0.5 * (-3 * K * hp * hp * (p[ip] - p[i]) / dth + 1);
  double am = 0.5 * (-3 * K * hm * hm * (p[i] - p[im]) / dth + 1);
  dp[0] = -cp; dp[1] = cp + cm; dp[2] = -cm;
  dh[0] = sg * ap; dh[1] = sg * (ap - am); dh[2] = -sg * am;
}

/* Residuals of the whole ring: r, d (may be NULL) and phi (length N); returns max |phi|. */
double vehl_reynolds_residual(const vehl_reynolds *R, const double *h, const double *p,
                              double *r, double *d, double *phi);

/* Size (in doubles) of the scratch `work` that vehl_reynolds_lcp needs. */
#define VEHL_REYNOLDS_WORK(N) (6 * (size_t)(N))

/* The fixed-film problem: the pressure on the film h (Reynolds cavitation: the linear
   complementarity problem, an M-matrix one, by primal-dual active-set sweeps, each a Thomas solve
   on the ring opened at the supply arc; no cavitation: one linear solve). `act` (length N, 1 =
   cavitated, pt = 0) is the starting set and receives the final one; the pressure goes to p_out
   when it is not NULL. Returns the number of sweeps (at most 4 N + 1). */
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
