/*
# vehl_baseline.c: the paper's method (Section 2), for the benchmark

Dense influence matrices assembled element by element by quadrature of Eqs. 12-13
(vehl_dense_column, the material's history as printed or exact), the Reynolds equation solved
for the pressure at a given film (vehl_reynolds_lcp), and the under-relaxed fixed point between
film and pressure with Aitken acceleration (Irons-Tuck), inside a load balance on the journal
centre (Broyden's method on the two load equations, the initial Jacobian by finite differences;
the paper does not say how it balances the load). Same discretisation and the same stopping
test as the Newton solver (vehl_solver_test on the state (p, e)), so that differences are the
method's.
*/
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include "vehl_baseline.h"
#include "vehl_dense.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

vehl_baseline_opts vehl_baseline_opts_default(void)
{
  vehl_baseline_opts b;
  b.relax = 0.2;
  b.aitken = 1;
  b.max_iter = 2000;
  b.max_outer = 60;
  b.warm = 0;
  return b;
}

typedef struct {
  double *colM;   /* dense film compliance column (L_B - L_J) [m/Pa] */
  double *h, *hn, *r, *rp, *p, *u;
  size_t fp_iter, reynolds;
} bl_state;

/* dense circulant product u = C p (O(N^2), as the paper's matrix) */
static void dense_apply(const double *col, const double *p, double *u, size_t N)
{
  for (size_t i = 0; i < N; i++) {
    double s = 0;
    for (size_t k = 0; k <= i; k++) s += col[i - k] * p[k];
    for (size_t k = i + 1; k < N; k++) s += col[N + i - k] * p[k];
    u[i] = s;
  }
}

/* fixed point on the film at the journal centre e (scaled); leaves p (scaled) in b->p and the
   load residual in F[2] */
static int bl_inner(vehl_workspace *w, const vehl_baseline_opts *o, bl_state *b, const double e[2],
                    double F[2], double tol)
{
  const size_t N = w->N;
  const double f = w->ps / w->par.c;
  double om = o->relax, r0 = 0;
  /* start from the film of the current pressure */
  dense_apply(b->colM, b->p, b->u, N);
  for (size_t i = 0; i < N; i++) b->h[i] = 1 - e[0] * w->cs[i] - e[1] * w->sn[i] + f * b->u[i];
  for (size_t it = 0; it < o->max_iter; it++) {
    for (size_t i = 0; i < N; i++) if (!(b->h[i] > 0)) return VEHL_EDIVERGE;
    vehl_reynolds_lcp(&w->rey, b->h, w->act, b->p, w->lcpw);
    b->reynolds++;
    b->fp_iter++;
    w->stats.iterations++;
    dense_apply(b->colM, b->p, b->u, N);
    double rn = 0, num = 0, den = 0;
    for (size_t i = 0; i < N; i++) {
      double ht = 1 - e[0] * w->cs[i] - e[1] * w->sn[i] + f * b->u[i];
      b->r[i] = ht - b->h[i];
      rn = fmax(rn, fabs(b->r[i]));
    }
    if (!isfinite(rn)) return VEHL_EDIVERGE;
    if (it == 0) r0 = rn;
    if (rn > 1e3 * r0 && rn > 1) return VEHL_EDIVERGE;
    if (rn <= tol) break;
    if (it + 1 == o->max_iter) return VEHL_EMAXITER;
    if (o->aitken && it > 0) { /* Irons-Tuck: om = -om (r_{n-1} . (r_n - r_{n-1})) / |r_n - r_{n-1}|^2 */
      for (size_t i = 0; i < N; i++) {
        double d = b->r[i] - b->rp[i];
        num += b->rp[i] * d;
        den += d * d;
      }
      if (den > 0) om = -om * num / den;
      if (!(fabs(om) < 10) || om == 0) om = o->relax;
    }
    memcpy(b->rp, b->r, N * sizeof(double));
    /* under-relaxed update, halved while it would close the film */
    double a = om;
    for (int k = 0; k < 40; k++, a *= 0.5) {
      int ok = 1;
      for (size_t i = 0; i < N && ok; i++) ok = b->h[i] + a * b->r[i] > 0;
      if (ok) break;
    }
    for (size_t i = 0; i < N; i++) b->h[i] += a * b->r[i];
  }
  double Lx = 0, Ly = 0;
  for (size_t i = 0; i < N; i++) { Lx += b->p[i] * w->cs[i]; Ly += b->p[i] * w->sn[i]; }
  F[0] = 0.5 * w->dth * Lx - w->wx;
  F[1] = 0.5 * w->dth * Ly - w->wy;
  return VEHL_SUCCESS;
}

/* load balance at the current load by Broyden on e, the inner fixed point at each e; on
   success the state (p, e) is in w->x */
static int bl_at_load(vehl_workspace *w, const vehl_baseline_opts *o, bl_state *b, double ex,
                      double ey, size_t *outer_total)
{
  const size_t N = w->N;
  double e[2] = {ex, ey}, F[2], B[4];
  const double itol = 1e-2 * w->opt.tol, de = 1e-6;
  int st = bl_inner(w, o, b, e, F, itol);
  double *psave = malloc(N * sizeof(double));
  if (!psave) VEHL_ERROR("baseline: out of memory", VEHL_ENOMEM);
  memcpy(psave, b->p, N * sizeof(double));
  for (int k = 0; k < 2 && !st; k++) { /* finite-difference Jacobian of the load residual */
    double e1[2] = {e[0], e[1]}, F1[2];
    e1[k] += de;
    st = bl_inner(w, o, b, e1, F1, itol);
    memcpy(b->p, psave, N * sizeof(double));
    B[0 + k] = (F1[0] - F[0]) / de;
    B[2 + k] = (F1[1] - F[1]) / de;
  }
  free(psave);
  size_t outer = 0;
  for (; !st; outer++) {
    w->stats.steps++;
    /* the Newton solver's stopping test at (p, e) */
    memcpy(w->x, b->p, N * sizeof(double));
    w->x[N] = e[0];
    w->x[N + 1] = e[1];
    vehl_ws_refresh(w);
    if (w->stats.nhistory < VEHL_HISTORY_MAX) w->stats.history[w->stats.nhistory++] = w->resid;
    if (vehl_solver_test(w, w->opt.tol) == VEHL_SUCCESS) break;
    if (outer >= o->max_outer) { st = VEHL_EMAXITER; break; }
    double det = B[0] * B[3] - B[1] * B[2];
    if (!(fabs(det) > 0)) { st = VEHL_ESING; break; }
    double s0 = -(B[3] * F[0] - B[1] * F[1]) / det, s1 = -(-B[2] * F[0] + B[0] * F[1]) / det;
    double en[2] = {e[0] + s0, e[1] + s1}, Fn[2];
    st = bl_inner(w, o, b, en, Fn, itol);
    if (st) break;
    /* Broyden update of B with the step s and the change y = Fn - F */
    double y0 = Fn[0] - F[0], y1 = Fn[1] - F[1], ss = s0 * s0 + s1 * s1;
    double q0 = y0 - (B[0] * s0 + B[1] * s1), q1 = y1 - (B[2] * s0 + B[3] * s1);
    B[0] += q0 * s0 / ss; B[1] += q0 * s1 / ss; B[2] += q1 * s0 / ss; B[3] += q1 * s1 / ss;
    e[0] = en[0]; e[1] = en[1]; F[0] = Fn[0]; F[1] = Fn[1];
  }
  *outer_total += outer;
  return st;
}

int vehl_baseline_solve(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                        const vehl_baseline_opts *bo, vehl_result *res)
{
  if (!w || !par) VEHL_ERROR("baseline: NULL argument", VEHL_EINVAL);
  if (par->mode != VEHL_MODE_EHL || par->cavitation != VEHL_CAV_REYNOLDS || par->prescribe_e)
    VEHL_ERROR("baseline: EHL with Reynolds cavitation and load balance only", VEHL_EINVAL);
  vehl_baseline_opts o = bo ? *bo : vehl_baseline_opts_default();
  int st = vehl_ws_plan(w, par, opt);
  if (st) return st;
  if (par->liner_thickness > 0)
    VEHL_ERROR("baseline: the paper's method has the holed-space bearing only "
               "(liner_thickness must be 0)", VEHL_EINVAL);
  const size_t N = w->N;
  bl_state b = {0};
  double *buf = calloc(8 * N, sizeof(double));
  if (!buf) VEHL_ERROR("baseline: out of memory", VEHL_ENOMEM);
  b.colM = buf; b.h = buf + N; b.hn = buf + 2 * N; b.r = buf + 3 * N; b.rp = buf + 4 * N;
  b.p = buf + 5 * N; b.u = buf + 6 * N;
  double *colJ = buf + 7 * N;
  const double RJ = par->R_B - par->c;
  const double LrefB = par->n1 == VEHL_N1_PAPER ? 1.0 : par->housing_radius;
  const double LrefJ = par->n1 == VEHL_N1_PAPER ? 1.0 : RJ;
  st = vehl_dense_column(par->bearing_kernel, &par->bearing, par->R_B, par->omega_B, LrefB, N, b.colM);
  if (!st) st = vehl_dense_column(VEHL_KERNEL_JOURNAL, &par->journal, RJ, par->omega_J, LrefJ, N, colJ);
  if (st) { free(buf); return st; }
  for (size_t j = 0; j < N; j++) b.colM[j] -= colJ[j];
  /* the same start and load continuation as the Newton solver: the rigid half-Sommerfeld state
     at eps = 0.8, then doubling loads (halved on failure); or the workspace's current state */
  const double Wt = par->W;
  double Wc = Wt;
  if (!o.warm) {
    Wc = fmin(Wt, vehl_ws_rigid_capacity(w, 0.8));
    vehl_ws_set_load(w, Wc, par->load_angle);
    vehl_ws_guess_rigid(w, 0.8);
  }
  for (size_t i = 0; i < N; i++) w->act[i] = 0;
  w->act[w->rey.supply] = 1;
  double *save = malloc((N + 2) * sizeof(double));
  if (!save) { free(buf); VEHL_ERROR("baseline: out of memory", VEHL_ENOMEM); }
  double rho = 2.0, Wn = Wc;
  size_t outer = 0;
  for (;;) {
    memcpy(save, w->x, (N + 2) * sizeof(double));
    const double Wprev = w->par.W;
    vehl_ws_set_load(w, Wn, par->load_angle);
    for (size_t i = 0; i < N; i++) b.p[i] = save[i] * Wprev / Wn;
    st = bl_at_load(w, &o, &b, save[N], save[N + 1], &outer);
    if (st == VEHL_SUCCESS && Wn >= Wt) break;
    if (st == VEHL_SUCCESS) {
      Wc = Wn;
      Wn = fmin(Wc * rho, Wt);
      continue;
    }
    if (st < 0 && st != VEHL_ESING) break;
    /* failed: back to the last good load with a smaller step */
    memcpy(w->x, save, (N + 2) * sizeof(double));
    vehl_ws_set_load(w, Wc, par->load_angle);
    rho = sqrt(rho);
    if (Wn == Wc || rho < 1 + 1e-3 || w->stats.steps > w->opt.max_steps * o.max_outer) break;
    Wn = Wc * rho;
  }
  free(save);
  w->stats.linear_solves = b.reynolds;
  free(buf);
  if (st) {
    vehl_errorf(__FILE__, __LINE__, st, "baseline (Aitken fixed point): %s after %zu fixed-point "
                "iterations, %zu load-balance steps (residual %.3e)", vehl_strerror(st),
                w->stats.iterations, w->stats.steps, w->resid);
    w->stats.status = st;
    if (res) res->stats = w->stats;
    return st;
  }
  return vehl_ws_finish(w, VEHL_SUCCESS, res, "baseline");
}
