/*
# vehl_reynolds.c: Reynolds with cavitation on a prescribed film (paper Eqs. 14-15)

The fixed-film problem is the linear, tridiagonal M-matrix complementarity problem of the
Swift-Stieber conditions. It is solved by primal-dual active-set sweeps, each one Thomas solve on
the ring opened at the supply arc. The coupled Newton solver predicts its active set from it: the
plain semismooth step moves a cavitation front by one arc per iteration (the arc beyond the front
only sees the pressure once its neighbour has it), which costs O(front travel) coupled solves;
here the front travel costs O(N) per sweep.
*/
#include "vehl_reynolds.h"
#include "vehl_error.h"
#include <math.h>
#include <string.h>

vehl_reynolds vehl_reynolds_make(size_t N, double c, double R_B, double eta, double u_bar,
                                 double p_s, size_t supply, vehl_cavitation cav)
{
  vehl_reynolds R;
  R.N = N;
  R.dth = 2 * M_PI / (double)N;
  R.K = c * c * p_s / (12 * eta * u_bar * R_B);
  R.sg = u_bar >= 0 ? 1.0 : -1.0;
  R.supply = N ? supply % N : 0;
  R.cavitation = cav;
  return R;
}

double vehl_reynolds_residual(const vehl_reynolds *R, const double *h, const double *p,
                              double *r, double *d, double *phi)
{
  double rinf = 0;
  for (size_t i = 0; i < R->N; i++) {
    double ri, di;
    vehl_reynolds_arc(R, h, p, i, &ri, &di);
    if (r) r[i] = ri;
    if (d) d[i] = di;
    double v = vehl_reynolds_phi(R, i, p[i], ri, di);
    if (phi) phi[i] = v;
    /* a NaN must never pass a residual test */
    rinf = (fabs(v) > rinf || isnan(v)) ? fabs(v) : rinf;
  }
  return rinf;
}

size_t vehl_reynolds_lcp(const vehl_reynolds *R, const double *h, int *act, double *p_out,
                         double *work)
{
  return vehl_reynolds_lcp_source(R, h, NULL, act, p_out, work);
}

size_t vehl_reynolds_lcp_source(const vehl_reynolds *R, const double *h, const double *src,
                                int *act, double *p_out, double *work)
{
  const size_t N = R->N, s = R->supply;
  const double aK = fabs(R->K), dth = R->dth, sg = R->sg;
  const int update = R->cavitation == VEHL_CAV_REYNOLDS;
  double *lo = work, *di = work + N, *up = work + 2 * N, *rhs = work + 3 * N, *p = work + 4 * N;
  double *cpr = work + 5 * N; /* Thomas scratch */
  size_t sweeps = 0;
  for (; sweeps < 4 * N; sweeps++) {
    /* system in the opened order j = 0..N-1, i = (s + j) % N; j = 0 is the supply (p = 0) */
    for (size_t j = 0; j < N; j++) {
      size_t i = (s + j) % N, ip = (i + 1) % N, im = (i + N - 1) % N;
      if (j == 0 || act[i]) { lo[j] = 0; di[j] = 1; up[j] = 0; rhs[j] = 0; continue; }
      double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
      double cp = aK * hp * hp * hp / dth, cm = aK * hm * hm * hm / dth;
      lo[j] = -cm; di[j] = cp + cm; up[j] = -cp;
      rhs[j] = -sg * (hp - hm) - (src ? src[i] : 0.0);
      if (j == N - 1) up[j] = 0; /* neighbour j+1 is the supply, p = 0 */
      if (j == 1) lo[j] = 0;
    }
    /* Thomas */
    cpr[0] = up[0] / di[0];
    rhs[0] = rhs[0] / di[0];
    for (size_t j = 1; j < N; j++) {
      double m = di[j] - lo[j] * cpr[j - 1];
      cpr[j] = up[j] / m;
      rhs[j] = (rhs[j] - lo[j] * rhs[j - 1]) / m;
    }
    p[N - 1] = rhs[N - 1];
    for (size_t j = N - 1; j-- > 0;) p[j] = rhs[j] - cpr[j] * p[j + 1];
    if (!update) break;
    /* update the set: inactive arcs with p < 0 become active, active arcs with r < 0 inactive */
    int changed = 0;
    for (size_t j = 1; j < N; j++) {
      size_t i = (s + j) % N, ip = (i + 1) % N, im = (i + N - 1) % N;
      double pi = p[j], pp = j + 1 < N ? p[j + 1] : 0.0, pm = p[j - 1];
      if (!act[i]) {
        if (pi < 0) { act[i] = 1; changed = 1; }
      } else {
        double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
        double r = aK / dth * (-hp * hp * hp * pp - hm * hm * hm * pm) + sg * (hp - hm) +
                   (src ? src[i] : 0.0);
        if (r < 0) { act[i] = 0; changed = 1; }
      }
    }
    if (!changed) break;
  }
  if (p_out)
    for (size_t j = 0; j < N; j++) p_out[(s + j) % N] = p[j];
  return sweeps + 1;
}

int vehl_reynolds_solve(const vehl_reynolds *R, const double *h, double *p, int *act,
                        double *work)
{
  if (!R || !h || !p || !act || !work) VEHL_ERROR("reynolds: NULL argument", VEHL_EINVAL);
  if (R->N < 3) VEHL_ERRORF(VEHL_EINVAL, "reynolds: N = %zu arcs, need at least 3", R->N);
  if (!(isfinite(R->K) && R->K != 0))
    VEHL_ERRORF(VEHL_EINVAL, "reynolds: K = %g must be finite and non-zero", R->K);
  for (size_t i = 0; i < R->N; i++)
    if (!(h[i] > 0) || !isfinite(h[i]))
      VEHL_ERRORF(VEHL_EINVAL, "reynolds: film h[%zu] = %g must be finite and > 0", i, h[i]);
  for (size_t i = 0; i < R->N; i++) act[i] = 0;
  act[R->supply] = 1;
  vehl_reynolds_lcp(R, h, act, p, work);
  return VEHL_SUCCESS;
}
