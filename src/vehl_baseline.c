/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_baseline.c: the paper's method (Section 2), implemented competently, for the benchmark

Inner loop, the paper's order (after Eq. 15): film h_n -> pressure by Reynolds at that film
(vehl_reynolds_lcp) -> displacement by the dense influence matrices (Eqs. 12-13, vehl_dense_column,
the material's history as printed or exact; a dense O(N^2) product, one dot product per row)
-> film h_{n+1}; the update h <- h + omega (h_{n+1} - h_n) with the Irons-Tuck factor
    omega_n = -omega_{n-1} r_{n-1}.(r_n - r_{n-1}) / |r_n - r_{n-1}|^2,
kept in [omega_min, omega_max] (the standard safeguard: unbounded, it collapses to 1e-5 or changes
sign and the iteration stalls), carried from one journal position to the next.
Outer loop: the load balance on the journal centre by Broyden's method (finite-difference initial
Jacobian, carried across loads and grids, refreshed after a failure; the step halved while the
load residual does not decrease or the film would close).
Driver: the Newton solver's start (vehl_ws_start_eps), its final stopping test (tol; intermediate
loads and coarse grids to tol_step, this method's best, 1e-8), its warm-start secant
(vehl_ws_predict);
the load continuation (geometric steps with a secant predictor, clipped to the target) and the
grid sequencing (a halving chain from N/2, piecewise-constant prolongation) are the strategy the
Newton solver had before its tangent predictor and its jump from the coarsest level (which need
the Jacobian this method does not form).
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
  b.omega_min = 1e-3;
  b.omega_max = 1.0;
  b.max_iter = 2000;
  b.max_outer = 40;
  b.sequencing = 1;
  /* intermediate loads and coarse grids: Newton's VEHL_STEP_TOL (1e-6) was measured 9 times
     slower for this method at Fig. 2, N = 1024 (4.9 s against 0.54 s: the fine grid's fixed
     point from a looser coarse start); 1e-8 is its best at the four paper points (within 10 %
     of 1e-6 at HS, SH, SS, faster than the final tol everywhere) */
  b.tol_step = 1e-8;
  b.warm = 0;
  return b;
}

typedef struct {
  double *colx;   /* the dense film compliance (L_B - L_J) [m/Pa], row windows: A_ik = colx[i + N-1-k] */
  double *h, *r, *rp, *p, *u, *prev;
  double omega;   /* the last Irons-Tuck factor */
  double B[4];    /* Broyden matrix of the load residual in e (scaled) */
  int Bok;
  size_t reynolds;
} bl_state;

/* contiguous dot product, eight partial sums (vectorisable, independent of the BLAS linked) */
static double dot(const double *a, const double *b, size_t n)
{
  double s[8] = {0};
  size_t k = 0;
  for (; k + 8 <= n; k += 8)
    for (int j = 0; j < 8; j++) s[j] += a[k + j] * b[k + j];
  for (; k < n; k++) s[0] += a[k] * b[k];
  return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

/* dense product u = A p with A_ik = l_{(i-k) mod N} (the paper's matrix, O(N^2)): with p reversed
   into the scratch, row i is the dot product of colx[i ..] with it */
static void dense_apply(const bl_state *b, const double *p, double *u, double *scratch, size_t N)
{
  for (size_t k = 0; k < N; k++) scratch[k] = p[N - 1 - k];
  for (size_t i = 0; i < N; i++) u[i] = dot(b->colx + i, scratch, N);
}

/* Fixed point on the film at the journal centre e (scaled), from the film of the pressure in b->p;
   leaves the pressure (scaled) in b->p and the load residual in F[2] */
static int bl_inner(vehl_workspace *w, const vehl_baseline_opts *o, bl_state *b, const double e[2],
                    double F[2], double tol)
{
  const size_t N = w->N;
  const double f = w->ps / w->par.c;
  double om = b->omega, r0 = 0;
  double *scr = w->tmp;
  dense_apply(b, b->p, b->u, scr, N);
  for (size_t i = 0; i < N; i++) b->h[i] = 1 - e[0] * w->cs[i] - e[1] * w->sn[i] + f * b->u[i];
  for (size_t it = 0;; it++) {
    for (size_t i = 0; i < N; i++) if (!(b->h[i] > 0)) return VEHL_EDIVERGE;
    vehl_reynolds_lcp(&w->rey, b->h, w->act, b->p, w->lcpw);
    b->reynolds++;
    w->stats.iterations++;
    dense_apply(b, b->p, b->u, scr, N);
    double rn = 0;
    for (size_t i = 0; i < N; i++) {
      double ht = 1 - e[0] * w->cs[i] - e[1] * w->sn[i] + f * b->u[i];
      b->r[i] = ht - b->h[i];
      rn = fmax(rn, fabs(b->r[i]));
    }
    if (!isfinite(rn)) return VEHL_EDIVERGE;
    if (it == 0) r0 = rn;
    if (rn > 1e3 * r0 && rn > 1) return VEHL_EDIVERGE;
    if (rn <= tol) break;
    if (it + 1 >= o->max_iter) return VEHL_EMAXITER;
    if (o->aitken && it > 0) {
      double num = 0, den = 0;
      for (size_t i = 0; i < N; i++) {
        double d = b->r[i] - b->rp[i];
        num += b->rp[i] * d;
        den += d * d;
      }
      if (den > 0) om = -om * num / den;
      if (!isfinite(om)) om = o->relax;
      om = fmin(fmax(om, o->omega_min), o->omega_max);
    }
    memcpy(b->rp, b->r, N * sizeof(double));
    /* the update, halved while it would close the film */
    double a = om;
    for (int k = 0; k < 40; k++, a *= 0.5) {
      int ok = 1;
      for (size_t i = 0; i < N && ok; i++) ok = b->h[i] + a * b->r[i] > 0;
      if (ok) break;
    }
    for (size_t i = 0; i < N; i++) b->h[i] += a * b->r[i];
  }
  b->omega = om;
  double Lx = 0, Ly = 0;
  for (size_t i = 0; i < N; i++) { Lx += b->p[i] * w->cs[i]; Ly += b->p[i] * w->sn[i]; }
  F[0] = 0.5 * w->dth * Lx - w->wx;
  F[1] = 0.5 * w->dth * Ly - w->wy;
  return VEHL_SUCCESS;
}

/* the Newton solver's stopping test at (p, e) */
static int bl_test(vehl_workspace *w, const bl_state *b, const double e[2], double tol)
{
  const size_t N = w->N;
  memcpy(w->x, b->p, N * sizeof(double));
  w->x[N] = e[0];
  w->x[N + 1] = e[1];
  vehl_ws_refresh(w);
  if (w->stats.nhistory < VEHL_HISTORY_MAX) w->stats.history[w->stats.nhistory++] = w->resid;
  return vehl_solver_test(w, tol);
}

/* Load balance at the current load from the state (p, e) in w->x by damped Broyden on e, the
   inner fixed point at each e; on success the state is in w->x */
static int bl_at_load(vehl_workspace *w, const vehl_baseline_opts *o, bl_state *b, double tol)
{
  const size_t N = w->N;
  double e[2] = {w->x[N], w->x[N + 1]}, F[2];
  const double itol = 1e-2 * tol, de = 1e-6;
  memcpy(b->p, w->x, N * sizeof(double));
  int st = bl_inner(w, o, b, e, F, itol);
  if (!st && !b->Bok) { /* finite-difference Jacobian of the load residual */
    memcpy(b->prev, b->p, N * sizeof(double));
    for (int k = 0; k < 2 && !st; k++) {
      double e1[2] = {e[0], e[1]}, F1[2];
      e1[k] += de;
      st = bl_inner(w, o, b, e1, F1, itol);
      memcpy(b->p, b->prev, N * sizeof(double));
      b->B[0 + k] = (F1[0] - F[0]) / de;
      b->B[2 + k] = (F1[1] - F[1]) / de;
    }
    b->Bok = !st;
  }
  double *B = b->B;
  for (size_t outer = 0; !st; outer++) {
    w->stats.steps++;
    if (bl_test(w, b, e, tol) == VEHL_SUCCESS) return VEHL_SUCCESS;
    if (outer >= o->max_outer) { st = VEHL_EMAXITER; break; }
    double det = B[0] * B[3] - B[1] * B[2];
    if (!(fabs(det) > 0)) { st = VEHL_ESING; break; }
    double s0 = -(B[3] * F[0] - B[1] * F[1]) / det, s1 = -(-B[2] * F[0] + B[0] * F[1]) / det;
    const double fn = hypot(F[0], F[1]);
    memcpy(b->prev, b->p, N * sizeof(double));
    double en[2], Fn[2], lam = 1, used = 1;
    int sk = VEHL_EDIVERGE;
    for (int ls = 0; ls < 6; ls++, lam *= 0.5) { /* damping: the smallest step if none decreases */
      used = lam;
      en[0] = e[0] + lam * s0;
      en[1] = e[1] + lam * s1;
      memcpy(b->p, b->prev, N * sizeof(double));
      sk = bl_inner(w, o, b, en, Fn, itol);
      if (sk == VEHL_SUCCESS && hypot(Fn[0], Fn[1]) < (1 - 1e-4 * lam) * fn) break;
      if (sk == VEHL_SUCCESS && fn < 1e3 * tol) break; /* at round-off: take it */
    }
    if (sk) { st = sk; break; }
    s0 *= used; s1 *= used;
    /* Broyden update with the step taken and the change of F */
    double y0 = Fn[0] - F[0], y1 = Fn[1] - F[1], ss = s0 * s0 + s1 * s1;
    if (ss > 0) {
      double q0 = y0 - (B[0] * s0 + B[1] * s1), q1 = y1 - (B[2] * s0 + B[3] * s1);
      B[0] += q0 * s0 / ss; B[1] += q0 * s1 / ss; B[2] += q1 * s0 / ss; B[3] += q1 * s1 / ss;
    }
    e[0] = en[0]; e[1] = en[1]; F[0] = Fn[0]; F[1] = Fn[1];
  }
  b->Bok = 0; /* a failure: a fresh Jacobian next time */
  return st;
}

/* the validity gate at the stopping test tol of this load (an intermediate load's tol_step: the
   gate's residual test uses w->opt.tol, the final one) */
static int bl_valid(vehl_workspace *w, double tol)
{
  const double keep = w->opt.tol;
  w->opt.tol = fmax(keep, tol);
  const int st = vehl_ws_validity(w, 0);
  w->opt.tol = keep;
  return st;
}

/* load continuation W0 -> W1 from the state in w->x (converged at W0): vehl_continuation.c's
   strategy (secant predictor in log W, step squared after a success up to 2, square-rooted after
   a failure, every load clipped to the target) */
static int bl_continuation(vehl_workspace *w, const vehl_baseline_opts *o, bl_state *b, double W0,
                           double W1, double tol_step, double tol_final)
{
  const size_t N = w->N;
  double *save = malloc((N + 2) * sizeof(double)), *prev = malloc((N + 2) * sizeof(double));
  if (!save || !prev) { free(save); free(prev); VEHL_ERROR("baseline: out of memory", VEHL_ENOMEM); }
  double Wc = W0, Wp = 0, rho = 2.0; /* the first step: vehl_solve's sqrt(2) was measured slower
                                        here (paper points, N = 512: 1-19 %) */
  int st = VEHL_SUCCESS;
  const double angle = w->par.load_angle;
  size_t nsteps = 0;
  while (Wc < W1 * (1 - 1e-14)) {
    if (nsteps++ >= w->opt.max_steps) { st = VEHL_EMAXITER; break; }
    memcpy(save, w->x, (N + 2) * sizeof(double));
    const double Wn = fmin(Wc * rho, W1), Wold = w->par.W;
    if (Wp > 0) { /* secant predictor (on the physical pressure) */
      double s = log(Wn / Wc) / log(Wc / Wp);
      for (size_t i = 0; i < N + 2; i++) w->x[i] += s * (w->x[i] - prev[i]);
      for (size_t i = 0; i < N; i++) if (w->x[i] < 0) w->x[i] = 0;
    }
    vehl_ws_set_load(w, Wn, angle);
    for (size_t i = 0; i < N; i++) w->x[i] *= Wold / Wn; /* pt scales with 1/p_s */
    const double tol_n = Wn >= W1 ? tol_final : tol_step;
    st = bl_at_load(w, o, b, tol_n);
    if (st == VEHL_SUCCESS) st = bl_valid(w, tol_n);
    if (w->opt.verbose)
      fprintf(stderr, " baseline continuation W %.6g -> %.6g: status %d\n", Wc, Wn, st);
    if (st == VEHL_SUCCESS) {
      memcpy(prev, save, (N + 2) * sizeof(double));
      for (size_t i = 0; i < N; i++) prev[i] *= Wc / Wn; /* prev, save on the scale of Wn */
      Wp = Wc;
      Wc = Wn;
      rho = fmin(rho * rho, 2.0);
      continue;
    }
    if (st < 0 && st != VEHL_ESING && st != VEHL_EDIVERGE) break;
    memcpy(w->x, save, (N + 2) * sizeof(double));
    vehl_ws_set_load(w, Wc, angle);
    rho = sqrt(rho);
    if (rho < 1.0 + 1e-3) break;
    st = VEHL_CONTINUE;
  }
  free(save);
  free(prev);
  return st == VEHL_CONTINUE ? VEHL_SUCCESS : st;
}

/* One grid: plan, dense matrices, (sequencing from N/2), start, continuation. State in w->x. */
static int bl_solve(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                    const vehl_baseline_opts *o, double Bc[4], int *Bok, int inner)
{
  const size_t N = par->N;
  double *xw = NULL, Wprev = w->par.W;
  const vehl_params prevpar = w->par;
  int solved = 0;
  if (o->warm && w->planned) {
    xw = malloc((N + 2) * sizeof(double));
    if (!w->wprev) {
      w->wprev = malloc((N + 2) * sizeof(double));
      w->wlast = malloc((N + 2) * sizeof(double));
      w->wprev_ok = 0;
    }
    if (!xw || !w->wprev || !w->wlast) { free(xw); VEHL_ERROR("baseline: out of memory", VEHL_ENOMEM); }
    memcpy(xw, w->x, (N + 2) * sizeof(double));
    solved = w->resid <= w->opt.tol && w->par.W == w->W_target;
  } else if (!inner) {
    w->wprev_ok = 0; /* a cold solve: no secant through it (as vehl_solve_warm) */
  }
  int st = vehl_ws_plan(w, par, opt);
  if (st) { free(xw); return st; }
  const double tol_step = o->tol_step > 0 ? fmax(o->tol_step, w->opt.tol) : w->opt.tol;
  const double tol_here = inner ? tol_step : w->opt.tol;
  bl_state b = {0};
  double *buf = calloc(9 * N, sizeof(double));
  if (!buf) { free(xw); VEHL_ERROR("baseline: out of memory", VEHL_ENOMEM); }
  b.colx = buf; b.h = buf + 2 * N; b.r = buf + 3 * N; b.rp = buf + 4 * N;
  b.p = buf + 5 * N; b.u = buf + 6 * N; b.prev = buf + 7 * N;
  double *colB = buf + 8 * N, *colJ = w->tmp2;
  b.omega = o->relax;
  memcpy(b.B, Bc, sizeof b.B);
  b.Bok = *Bok;
  const double RJ = par->R_B - par->c;
  const double LrefB = par->n1 == VEHL_N1_PAPER ? 1.0 : par->housing_radius;
  const double LrefJ = par->n1 == VEHL_N1_PAPER ? 1.0 : RJ;
  st = vehl_dense_column(par->bearing_kernel, &par->bearing, par->R_B, par->omega_B, LrefB, N, colB);
  if (!st) st = vehl_dense_column(VEHL_KERNEL_JOURNAL, &par->journal, RJ, par->omega_J, LrefJ, N, colJ);
  if (st) { free(buf); free(xw); return st; }
  for (size_t t = 0; t + 1 < 2 * N; t++) { /* colx[t] = l_{(t - N + 1) mod N} */
    size_t j = (t + 1) % N;
    b.colx[t] = colB[j] - colJ[j];
  }
  for (size_t i = 0; i < N; i++) w->act[i] = 0;
  w->act[w->rey.supply] = 1;
  int done = 0;
  if (xw) { /* warm: Newton's warm start (vehl_warm.c): the secant through the last two warm
               solutions, else the previous state rescaled to the new load */
    const int chain = w->wprev_ok && memcmp(xw, w->wlast, (N + 2) * sizeof(double)) == 0;
    const double s = solved && chain && par->cavitation == VEHL_CAV_REYNOLDS &&
                     prevpar.cavitation == VEHL_CAV_REYNOLDS && !par->prescribe_e
                         ? vehl_ws_secant_step(&w->wprev_par, &prevpar, par) : 0.0;
    vehl_ws_predict(w, w->wprev, w->wprev_par.W, xw, Wprev, s);
    w->wprev_ok = solved;
    if (solved) { memcpy(w->wprev, xw, (N + 2) * sizeof(double)); w->wprev_par = prevpar; }
    st = bl_at_load(w, o, &b, tol_here);
    if (st == VEHL_SUCCESS) st = vehl_ws_validity(w, 0);
    done = st == VEHL_SUCCESS;
    if (done) memcpy(w->wlast, w->x, (N + 2) * sizeof(double));
    else w->wprev_ok = 0;
    free(xw);
  }
  /* the halving chain down to 128 arcs, and on to the floor level (the Newton solver's
     VEHL_SEQ_FLOOR; measured for this method at the paper points, interleaved: N = 128 -39 .. +10
     %, N = 256 -22 .. +1 %, N = 512 -7 .. +1 %, at the full load; to a part of the load, as the
     Newton solver does, slower) */
  if (!done && o->sequencing && (N >= 256 || N == 2 * VEHL_SEQ_FLOOR) && N % 2 == 0) {
    vehl_params pc = *par;
    pc.N = N / 2;
    vehl_workspace *wc = vehl_workspace_alloc(N / 2);
    vehl_baseline_opts oc = *o;
    oc.warm = 0;
    int sc = wc ? bl_solve(wc, &pc, &w->opt, &oc, b.B, &b.Bok, 1) : VEHL_ENOMEM;
    if (sc == VEHL_SUCCESS) {
      for (size_t i = 0; i < N; i++) w->x[i] = wc->x[i / 2];
      w->x[N] = wc->x[N / 2];
      w->x[N + 1] = wc->x[N / 2 + 1];
      w->stats.iterations += wc->stats.iterations;
      w->stats.steps += wc->stats.steps;
      b.reynolds += wc->stats.linear_solves;
      st = bl_at_load(w, o, &b, tol_here);
      if (st == VEHL_SUCCESS) st = bl_valid(w, tol_here);
      done = st == VEHL_SUCCESS;
    }
    vehl_workspace_free(wc);
    if (!done && inner) st = VEHL_ESTALL;
    if (!done && inner) goto out; /* the finest grid runs the one continuation */
  }
  if (!done) { /* the Newton solver's start (vehl_solve) and continuation */
    const double eps0 = inner && N == VEHL_SEQ_FLOOR ? VEHL_FLOOR_EPS : VEHL_START_EPS;
    double W0 = fmin(par->W, vehl_ws_rigid_capacity(w, eps0));
    for (int attempt = 0; attempt < 6; attempt++, W0 *= 0.25) {
      vehl_ws_set_load(w, W0, par->load_angle);
      vehl_ws_guess_rigid(w, vehl_ws_start_eps(w, W0, eps0));
      b.Bok = 0;
      st = bl_at_load(w, o, &b, W0 < par->W ? tol_step : tol_here);
      if (st == VEHL_SUCCESS || (st < 0 && st != VEHL_EDIVERGE && st != VEHL_ESING)) break;
    }
    if (st == VEHL_SUCCESS && W0 < par->W) st = bl_continuation(w, o, &b, W0, par->W, tol_step, tol_here);
  }
out:
  memcpy(Bc, b.B, sizeof b.B);
  *Bok = b.Bok;
  w->stats.linear_solves = b.reynolds;
  free(buf);
  return st;
}

int vehl_baseline_solve(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                        const vehl_baseline_opts *bo, vehl_result *res)
{
  if (!w || !par) VEHL_ERROR("baseline: NULL argument", VEHL_EINVAL);
  if (res && res->N != w->N) VEHL_ERROR("baseline: result allocated for another N", VEHL_EINVAL);
  if (par->mode != VEHL_MODE_EHL || par->cavitation != VEHL_CAV_REYNOLDS || par->prescribe_e)
    VEHL_ERROR("baseline: EHL with Reynolds cavitation and load balance only", VEHL_EINVAL);
  vehl_baseline_opts o = bo ? *bo : vehl_baseline_opts_default();
  if (par->liner_thickness > 0)
    VEHL_ERROR("baseline: the paper's method has the holed-space bearing only "
               "(liner_thickness must be 0)", VEHL_EINVAL);
  if (!(o.omega_min > 0) || !(o.omega_max >= o.omega_min) || !(o.relax > 0))
    VEHL_ERRORF(VEHL_EINVAL, "baseline: need 0 < omega_min <= omega_max and relax > 0 (got %g, %g, %g)",
                o.omega_min, o.omega_max, o.relax);
  double B[4] = {0};
  int Bok = 0;
  int st = bl_solve(w, par, opt, &o, B, &Bok, 0);
  if (st == VEHL_EINVAL || st == VEHL_ENOMEM) return st;
  if (st) {
    vehl_errorf(__FILE__, __LINE__, st, "baseline (Aitken fixed point): %s after %zu fixed-point "
                "iterations, %zu load-balance steps (residual %.3e) at W = %g N/m",
                vehl_strerror(st), w->stats.iterations, w->stats.steps, w->resid, w->par.W);
    w->stats.status = st;
    w->stats.residual = w->resid;
    if (res) res->stats = w->stats;
    return st;
  }
  return vehl_ws_finish(w, VEHL_SUCCESS, res, "baseline");
}
