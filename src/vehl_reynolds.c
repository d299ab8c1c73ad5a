/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_reynolds.c: Reynolds with cavitation on a prescribed film (paper Eqs. 14-15)

The fixed-film problem is the linear, tridiagonal M-matrix complementarity problem of the
Swift-Stieber conditions. It is solved by primal-dual active-set sweeps, each a tridiagonal solve
on the ring opened at the supply arc (a twisted factorisation: a sweep re-eliminates only the rows
whose set changed, see vehl_reynolds_lcp_source). The coupled Newton solver predicts its active
set from it: the plain semismooth step moves a cavitation front by one arc per iteration (the arc
beyond the front only sees the pressure once its neighbour has it), which costs O(front travel)
coupled solves; here the front travel costs O(N) per sweep.
*/
#include "vehl_reynolds.h"
#include "vehl_error.h"
#include <math.h>
#include <string.h>
#include <lapacke.h>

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

/* The sweeps' linear solves. The opened ring (row j = 0 the supply, p = 0; a cavitated row is
   p_j = 0; the others r_j + src_j = 0, the tridiagonal rows lo p_{j-1} + di p_j + up p_{j+1} = b_j
   of the face conductances cf) is solved by a twisted factorisation: a forward elimination
   (p_j + fc_j p_{j+1} = fg_j, from row 0 up) and a backward one (p_j + be_j p_{j-1} = bh_j, from
   row N - 1 down) meet at a row k, where p_k follows from its own row, and the pressure is
   substituted outwards. A forward coefficient depends only on the rows above it, a backward one on
   the rows below: a sweep that changed the set in rows jmin .. jmax keeps the forward ones below
   jmin and the backward ones beyond jmax and meets at k = jmin, so the eliminations cost the rows
   between the old meeting row and the changed ones (a front moving an arc a sweep: one or two),
   the substitution O(N). (Before: a whole Thomas solve a sweep, and the sweeps are as many as the
   arcs the front travels: measured 1-68 a Newton step of the HS warm sweep at N = 1024.) */
typedef struct {
  const double *cf, *b;
  const int *act;
  size_t N, s;
} lcp_rows;

static inline void lcp_row(const lcp_rows *L, size_t j, double *lo, double *di, double *up,
                           double *rhs)
{
  const size_t N = L->N, i = L->s + j < N ? L->s + j : L->s + j - N;
  if (j == 0 || L->act[i]) { *lo = 0; *di = 1; *up = 0; *rhs = 0; return; }
  *lo = j == 1 ? 0.0 : -L->cf[j - 1];
  *di = L->cf[j] + L->cf[j - 1];
  *up = j == N - 1 ? 0.0 : -L->cf[j];
  *rhs = L->b[j];
}

/* the eliminations up to the meeting row k (forward rows fv .. k - 1, backward bv .. k + 1; then
   both are valid up to k: *fv = *bv = k) and p_k from row k */
static double lcp_meet(const lcp_rows *L, double *fc, double *fg, double *be, double *bh,
                       size_t *fv, size_t *bv, size_t k)
{
  const size_t N = L->N;
  double lo, di, up, rhs;
  for (size_t j = *fv; j < k; j++) { /* forward elimination */
    lcp_row(L, j, &lo, &di, &up, &rhs);
    const double cprev = j ? fc[j - 1] : 0.0, gprev = j ? fg[j - 1] : 0.0;
    const double m = di - lo * cprev;
    fc[j] = up / m;
    fg[j] = (rhs - lo * gprev) / m;
  }
  for (size_t j = *bv; j > k; j--) { /* backward elimination */
    lcp_row(L, j, &lo, &di, &up, &rhs);
    const double enext = j + 1 < N ? be[j + 1] : 0.0, hnext = j + 1 < N ? bh[j + 1] : 0.0;
    const double m = di - up * enext;
    be[j] = lo / m;
    bh[j] = (rhs - up * hnext) / m;
  }
  *fv = *bv = k;
  lcp_row(L, k, &lo, &di, &up, &rhs);
  const double cprev = k ? fc[k - 1] : 0.0, gprev = k ? fg[k - 1] : 0.0;
  const double enext = k + 1 < N ? be[k + 1] : 0.0, hnext = k + 1 < N ? bh[k + 1] : 0.0;
  return (rhs - lo * gprev - up * hnext) / (di - lo * cprev - up * enext);
}

size_t vehl_reynolds_lcp_source(const vehl_reynolds *R, const double *h, const double *src,
                                int *act, double *p_out, double *work)
{
  const size_t N = R->N, s = R->supply;
  const double aK = fabs(R->K), dth = R->dth, sg = R->sg;
  const int update = R->cavitation == VEHL_CAV_REYNOLDS;
  /* cf_j: the conductance of the face between opened rows j and j + 1 (j = N - 1: the face to
     the supply); b_j the right-hand side of row j */
  double *cf = work, *b = work + N, *fc = work + 2 * N, *fg = work + 3 * N;
  double *be = work + 4 * N, *bh = work + 5 * N, *p = work + 6 * N;
  /* arc indices stepped, not taken modulo N (three integer divisions an arc cost more than
     its arithmetic: measured 13 % of a 1024-arc cold solve) */
  for (size_t j = 0, i = s; j < N; j++, i = i + 1 == N ? 0 : i + 1) {
    const size_t ip = i + 1 == N ? 0 : i + 1, im = i == 0 ? N - 1 : i - 1;
    const double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
    cf[j] = aK * hp * hp * hp / dth;
    b[j] = -sg * (hp - hm) - (src ? src[i] : 0.0);
  }
  const lcp_rows L = {cf, b, act, N, s};
  size_t fv = 0, bv = N - 1, k = N - 1; /* forward valid below fv, backward beyond bv */
  size_t sweeps = 0;
  for (; sweeps < 4 * N; sweeps++) {
    p[k] = lcp_meet(&L, fc, fg, be, bh, &fv, &bv, k);
    for (size_t j = k; j-- > 0;) p[j] = fg[j] - fc[j] * p[j + 1];
    for (size_t j = k + 1; j < N; j++) p[j] = bh[j] - be[j] * p[j - 1];
    if (!update) break;
    /* update the set: inactive arcs with p < 0 become active, active arcs with r < 0 inactive */
    size_t jmin = N, jmax = 0;
    for (size_t j = 1, i = s + 1 == N ? 0 : s + 1; j < N; j++, i = i + 1 == N ? 0 : i + 1) {
      const double pi = p[j], pp = j + 1 < N ? p[j + 1] : 0.0, pm = p[j - 1];
      int flip;
      if (!act[i]) flip = pi < 0;
      else flip = -(cf[j] * pp + cf[j - 1] * pm) - b[j] < 0; /* r < 0 */
      if (flip) {
        act[i] = !act[i];
        if (j < jmin) jmin = j;
        jmax = j;
      }
    }
    if (jmin == N) break;
    if (jmin < fv) fv = jmin;
    if (jmax > bv) bv = jmax;
    k = jmin;
    /* one arc joined the pressurised set (a front moving, the common case): march the front
       while the cavitated arc next to it has r < 0, each step O(1) (the meeting row at the
       front: p there, and its neighbours', from the eliminations); the full sweep that follows
       checks every arc, so the set at the end is the same fixed point of the update rule */
    while (jmin == jmax && !act[s + k < N ? s + k : s + k - N] && sweeps + 1 < 4 * N) {
      const double pk = lcp_meet(&L, fc, fg, be, bh, &fv, &bv, k);
      if (!(pk >= 0)) break;
      size_t c = N; /* the next arc in: a cavitated neighbour with r < 0 */
      if (k >= 2 && act[s + k - 1 < N ? s + k - 1 : s + k - 1 - N]) {
        const double pm = fg[k - 2]; /* p_{k-2}, its neighbour p_{k-1} being 0 */
        if (-(cf[k - 1] * pk + cf[k - 2] * pm) - b[k - 1] < 0) c = k - 1;
      }
      if (c == N && k + 1 < N && act[s + k + 1 < N ? s + k + 1 : s + k + 1 - N]) {
        const double pp = k + 2 < N ? bh[k + 2] : 0.0; /* p_{k+2} */
        if (-(cf[k + 1] * pp + cf[k] * pk) - b[k + 1] < 0) c = k + 1;
      }
      if (c == N) break;
      act[s + c < N ? s + c : s + c - N] = 0;
      if (c < fv) fv = c;
      if (c > bv) bv = c;
      k = c;
      sweeps++;
    }
  }
  if (p_out)
    for (size_t j = 0, i = s; j < N; j++, i = i + 1 == N ? 0 : i + 1) p_out[i] = p[j];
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

/* ---- JFO (mass-conserving cavitation) on a prescribed film, vehl_reynolds.h ---- */

double vehl_reynolds_jfo_residual(const vehl_reynolds *R, const double *h, const double *x,
                                  double *phi)
{
  double rinf = 0;
  for (size_t i = 0; i < R->N; i++) {
    double ri, di;
    vehl_reynolds_jfo_arc(R, h, x, i, &ri, &di);
    double v = vehl_reynolds_jfo_phi(R, i, x[i], ri, di);
    if (phi) phi[i] = v;
    rinf = (fabs(v) > rinf || isnan(v)) ? fabs(v) : rinf;
  }
  return rinf;
}

/* The Newton step: J dx = -F on the ring opened at the groove (groove rows: dx = p_groove - x).
   The opened system is tridiagonal (the groove's rows are known and move to the right-hand
   side); LAPACK dgtsv (partial pivoting: a film-fraction column has no diagonal dominance). */
static int jfo_step(const vehl_reynolds *R, const double *h, const double *x, double *dx,
                    double *work)
{
  const size_t N = R->N, s = R->supply, ng = R->ngroove ? R->ngroove : 1;
  double *dl = work, *dg = work + N, *du = work + 2 * N, *b = work + 3 * N;
  for (size_t j = 0; j < ng; j++) dx[(s + j) % N] = R->p_groove - x[(s + j) % N];
  const size_t m = N - ng; /* unknowns j = ng .. N-1 */
  for (size_t k = 0; k < m; k++) {
    const size_t j = ng + k, i = (s + j) % N, ip = (i + 1) % N, im = (i + N - 1) % N;
    double r, d, cx[3], chh[3];
    vehl_reynolds_jfo_arc(R, h, x, i, &r, &d);
    vehl_reynolds_jfo_row(R, h, x, i, cx, chh);
    b[k] = -r;
    dg[k] = cx[1];
    if (k + 1 < m) du[k] = cx[0];
    else b[k] -= cx[0] * dx[ip]; /* the next arc is the groove's first */
    if (k > 0) dl[k - 1] = cx[2];
    else b[k] -= cx[2] * dx[im]; /* the previous arc is the groove's last */
  }
  lapack_int info = m ? LAPACKE_dgtsv(LAPACK_COL_MAJOR, (lapack_int)m, 1, dl, dg, du, b,
                                      (lapack_int)m) : 0;
  if (info != 0) return VEHL_ESING;
  for (size_t k = 0; k < m; k++) dx[(s + ng + k) % N] = b[k];
  return VEHL_SUCCESS;
}

int vehl_reynolds_jfo_solve(const vehl_reynolds *R, const double *h, double *x, double tol,
                            size_t max_iter, double *work, size_t *iters, double *resid)
{
  if (!R || !h || !x || !work) VEHL_ERROR("reynolds_jfo: NULL argument", VEHL_EINVAL);
  const size_t N = R->N, ng = R->ngroove ? R->ngroove : 1;
  if (N < 3) VEHL_ERRORF(VEHL_EINVAL, "reynolds_jfo: N = %zu arcs, need at least 3", N);
  if (ng >= N) VEHL_ERRORF(VEHL_EINVAL, "reynolds_jfo: groove of %zu arcs leaves no film (N = %zu)",
                           ng, N);
  if (!(isfinite(R->K) && R->K != 0))
    VEHL_ERRORF(VEHL_EINVAL, "reynolds_jfo: K = %g must be finite and non-zero", R->K);
  if (!(R->p_groove >= 0) || !isfinite(R->p_groove))
    VEHL_ERRORF(VEHL_EINVAL, "reynolds_jfo: groove pressure %g must be finite and >= 0",
                R->p_groove);
  if (!(tol > 0)) VEHL_ERRORF(VEHL_EINVAL, "reynolds_jfo: tol = %g must be > 0", tol);
  for (size_t i = 0; i < N; i++)
    if (!(h[i] > 0) || !isfinite(h[i]))
      VEHL_ERRORF(VEHL_EINVAL, "reynolds_jfo: film h[%zu] = %g must be finite and > 0", i, h[i]);
  double *dx = work + 4 * N, *xt = work + 5 * N, *phi = work + 6 * N;
  /* Full Newton steps (F is piecewise linear in x on a fixed film: a step lands on the exact
     solution of its piece, and the sign pattern then settles); backtracking on |phi|_2 only when
     a full step raises it (a front that would move past the kinks of max/min). */
  double res = vehl_reynolds_jfo_residual(R, h, x, phi), m0 = 0;
  for (size_t i = 0; i < N; i++) m0 += phi[i] * phi[i];
  size_t it = 0;
  for (; it < max_iter && !(res <= tol); it++) {
    if (jfo_step(R, h, x, dx, work))
      VEHL_ERRORF(VEHL_ESING, "reynolds_jfo: singular Newton system at step %zu", it);
    double alpha = 1, mt = 0, rt = 0;
    for (int ls = 0; ls < 20; ls++, alpha *= 0.5) {
      for (size_t i = 0; i < N; i++) xt[i] = x[i] + alpha * dx[i];
      rt = vehl_reynolds_jfo_residual(R, h, xt, phi);
      mt = 0;
      for (size_t i = 0; i < N; i++) mt += phi[i] * phi[i];
      if (mt < m0 || ls == 0) break; /* full steps first; backtrack only below */
    }
    if (!(mt < m0) && it % 4 == 3) { /* every fourth step must decrease: backtrack */
      alpha = 0.5;
      for (int ls = 0; ls < 30 && !(mt < m0); ls++, alpha *= 0.5) {
        for (size_t i = 0; i < N; i++) xt[i] = x[i] + alpha * dx[i];
        rt = vehl_reynolds_jfo_residual(R, h, xt, phi);
        mt = 0;
        for (size_t i = 0; i < N; i++) mt += phi[i] * phi[i];
      }
    }
    memcpy(x, xt, N * sizeof(double));
    res = rt;
    m0 = mt;
  }
  if (iters) *iters = it;
  if (resid) *resid = res;
  if (!(res <= tol))
    VEHL_ERRORF(VEHL_EMAXITER, "reynolds_jfo: residual %.3e > tol %.1e after %zu Newton steps",
                res, tol, it);
  return VEHL_SUCCESS;
}
