/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_newton.c: one semismooth Newton step of the coupled problem, and its globalisation

A Newton step fixes the active set A (`pt_i <= r_i/d_i`: cavitated, pt = 0; predicted from the
fixed-film LCP of vehl_reynolds.h) and solves the reduced system on the pressurised arcs I plus the
two eccentricities. The film's dependence on pressure is the dense circulant Mt; its Jacobian
block is the 3-point stencil of dr/dh (vehl_reynolds_row) times Mt, assembled row by row (no
N x N product). Large grids solve the same system by GMRES (vehl_krylov.c).
*/
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The step's part on the active (cavitated) arcs, delta_A = -x there (0 elsewhere), into dA, and
   the film change it makes, f M delta_A (f = p_s / c), into MdA: 0 without a soft body or without a
   cavitated arc off pt = 0 (no product then). Both Newton paths (dense, Krylov) move it to their
   right-hand sides. */
void vehl_ws_active_shift(vehl_workspace *w, double *dA, double *MdA)
{
  const size_t N = w->N;
  const double f = w->ps / w->par.c;
  int any = 0;
  for (size_t i = 0; i < N; i++) {
    dA[i] = w->act[i] ? -w->x[i] : 0.0;
    any |= dA[i] != 0.0;
  }
  if (any && !vehl_operator_is_zero(w->opM)) {
    vehl_operator_apply(w->opM, dA, MdA);
    for (size_t i = 0; i < N; i++) MdA[i] *= f;
  } else memset(MdA, 0, N * sizeof(double));
}

/* the load rows' right-hand side: -phi (the scaled force balance) less the active shift dA */
static void load_rhs(const vehl_workspace *w, const double *dA, double bl[2])
{
  const size_t N = w->N;
  bl[0] = -w->phi[N];
  bl[1] = -w->phi[N + 1];
  for (size_t i = 0; i < N; i++)
    if (w->act[i]) {
      bl[0] -= 0.5 * w->dth * w->cs[i] * dA[i];
      bl[1] -= 0.5 * w->dth * w->sn[i] * dA[i];
    }
}

/* the bordered system's load unknowns: b holds T^{-1} b_top (n) and the load rows' right-hand
   side (b[n], b[n + 1]); de = S^{-1} (C T^{-1} b_top - b_load), b_top -= T^{-1} B de */
static void tri_border(vehl_workspace *w, size_t n, double *b)
{
  double cx = 0, cy = 0;
  for (size_t kk = 0; kk < n; kk++) {
    const size_t k = w->idx[kk];
    cx += 0.5 * w->dth * w->cs[k] * b[kk];
    cy += 0.5 * w->dth * w->sn[k] * b[kk];
  }
  const double r0 = cx - b[n], r1 = cy - b[n + 1];
  const double l0 = w->tS[0] * r0 + w->tS[1] * r1, l1 = w->tS[2] * r0 + w->tS[3] * r1;
  for (size_t kk = 0; kk < n; kk++) b[kk] -= w->tY[kk] * l0 + w->tY[n + kk] * l1;
  b[n] = l0;
  b[n + 1] = l1;
}

/* rigid bodies: the Newton system [T, B; C, 0] (T the pressure stencil on the pressurised arcs,
   B the film's dependence on e, C the load rows) by the tridiagonal T (vehl_tri.c) and the 2 x 2
   Schur complement C T^{-1} B; the same rows, right-hand side and unknowns as the dense path */
static int tri_direction(vehl_workspace *w, size_t n, int pe)
{
  const size_t N = w->N;
  if (!w->tri && !(w->tri = calloc(1, sizeof *w->tri)))
    VEHL_ERROR("tridiagonal Newton system: out of memory", VEHL_ENOMEM);
  if (!w->tY) {
    w->tY = malloc(2 * N * sizeof *w->tY);
    w->tb = malloc((N + 2) * sizeof *w->tb);
    if (!w->tY || !w->tb) {
      free(w->tY); free(w->tb); w->tY = w->tb = NULL;
      VEHL_ERROR("tridiagonal Newton system: out of memory", VEHL_ENOMEM);
    }
  }
  double *dA = w->tmp, *MdA = w->tmp2, *b = w->tb, *Y = w->tY, *tq = w->lcpw;
  vehl_ws_active_shift(w, dA, MdA);
  for (size_t ii = 0; ii < n; ii++) {
    const size_t i = w->idx[ii], ip = (i + 1) % N, im = (i + N - 1) % N;
    double Dq[3], *t = tq + 3 * ii;
    vehl_reynolds_row(&w->rey, w->h, w->x, i, t, Dq);
    b[ii] = -w->r[i] - (t[0] * dA[ip] + t[1] * dA[i] + t[2] * dA[im] + Dq[0] * MdA[ip] +
                        Dq[1] * MdA[i] + Dq[2] * MdA[im]);
    if (pe) continue;
    Y[ii] = -(Dq[0] * w->cs[ip] + Dq[1] * w->cs[i] + Dq[2] * w->cs[im]);
    Y[n + ii] = -(Dq[0] * w->sn[ip] + Dq[1] * w->sn[i] + Dq[2] * w->sn[im]);
  }
  w->last_m = 0;
  int st = vehl_tri_factor(w->tri, N, w->rey.supply, w->idx, n, tq);
  if (st) return st;
  w->stats.linear_solves++;
  vehl_tri_solve(w->tri, b, 1, n);
  if (!pe) {
    double bl[2];
    load_rhs(w, dA, bl);
    vehl_tri_solve(w->tri, Y, 2, n);
    double S[4] = {0, 0, 0, 0};
    for (size_t kk = 0; kk < n; kk++) {
      const size_t k = w->idx[kk];
      const double cx = 0.5 * w->dth * w->cs[k], cy = 0.5 * w->dth * w->sn[k];
      S[0] += cx * Y[kk]; S[1] += cx * Y[n + kk];
      S[2] += cy * Y[kk]; S[3] += cy * Y[n + kk];
    }
    const double det = S[0] * S[3] - S[1] * S[2];
    if (!(fabs(det) > 0) || !isfinite(det))
      VEHL_ERRORF(VEHL_ESING, "Newton system singular (the load rows' Schur complement, det = "
                  "%g, %zu pressurised arcs, rigid bodies)", det, n);
    w->tS[0] = S[3] / det; w->tS[1] = -S[1] / det; w->tS[2] = -S[2] / det; w->tS[3] = S[0] / det;
    b[n] = bl[0];
    b[n + 1] = bl[1];
  }
  w->last_m = pe ? n : n + 2;
  w->tri_last = 1;
  if (!pe) tri_border(w, n, b);
  for (size_t i = 0; i < N; i++) w->dx[i] = dA[i];
  vehl_ws_scatter_step(w, n, b, pe);
  return VEHL_SUCCESS;
}

int vehl_ws_last_solve(vehl_workspace *w, double *b)
{
  const size_t m = w->last_m;
  if (!m) VEHL_ERROR("no factorised Newton system at hand", VEHL_EFAILED);
  if (!w->tri_last) {
    lapack_int info = LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)m, 1, w->A,
                                          (lapack_int)m, w->ipiv, b, (lapack_int)m);
    return info ? VEHL_ESING : VEHL_SUCCESS;
  }
  const size_t n = w->tri->n;
  vehl_tri_solve(w->tri, b, 1, n);
  if (m > n) tri_border(w, n, b);
  return VEHL_SUCCESS;
}

/* Assemble and solve the reduced Newton system at w->x; the full step goes to w->dx. */
int vehl_ws_newton_direction(vehl_workspace *w)
{
  const size_t N = w->N;
  const int ehl = w->par.mode == VEHL_MODE_EHL;
  const double f = w->ps / w->par.c; /* Mt = f * Mext */
  const int soft = !vehl_operator_is_zero(w->opM);
  w->tri_last = 0; /* set again by the rigid bodies' tridiagonal path */
  if (vehl_ws_jfo(w)) return vehl_ws_jfo_direction(w); /* film-fraction unknowns, dense only */
  size_t n = 0;
  for (size_t i = 0; i < N; i++) {
    if (ehl && i == w->rey.supply) w->act[i] = 1;
    else if (ehl && w->par.cavitation != VEHL_CAV_REYNOLDS) w->act[i] = 0;
    else w->act[i] = w->x[i] <= w->r[i] / w->d[i];
  }
  if (ehl && w->lcp_predict && w->par.cavitation == VEHL_CAV_REYNOLDS) {
    vehl_reynolds_lcp(&w->rey, w->h, w->act, NULL, w->lcpw);
    w->act[w->rey.supply] = 1;
  }
  w->set_changed = 0;
  for (size_t i = 0; i < N; i++) {
    if (!w->act[i]) w->idx[n++] = i;
    if (w->act[i] != w->act_prev[i]) w->set_changed = 1;
    w->act_prev[i] = w->act[i];
  }
  w->stats.active = N - n;
  const int pe = w->par.prescribe_e;
  const size_t m = pe ? n : n + 2;
  if (ehl && !soft && !w->no_krylov) return tri_direction(w, n, pe); /* rigid: tridiagonal */
  if (ehl && !pe && w->pc && soft) {
    int sk = vehl_ws_krylov_direction(w, n);
    if (sk == VEHL_SUCCESS || sk == VEHL_ENOMEM) return sk;
    /* GMRES did not reach its tolerance: this and the following steps go dense */
    w->pc = NULL;
  }
  int st = vehl_ws_ensure_dense(w, m);
  if (st) return st;
  double *A = w->A, *b = w->b;
  /* every entry is assigned below but the 2 x 2 block of the load rows and columns */
  if (!pe) A[n * m + n] = A[n * m + n + 1] = A[(n + 1) * m + n] = A[(n + 1) * m + n + 1] = 0;
  /* delta_A = -x on active arcs: its effect goes to the right-hand side */
  double *dA = w->tmp, *MdA = w->tmp2;
  vehl_ws_active_shift(w, dA, MdA);

  if (ehl) {
    const double *h = w->h, *x = w->x;
    /* the rows' stencils first (scratch: the LCP's, free until the next step), then the block
       column by column: contiguous stores, and the film term f (Dp M_{ip-k} + D0 M_{i-k} +
       Dm M_{im-k}) read from the doubled column at N + i - 1 - k .. N + i + 1 - k (the same
       values as the wrapped indices, but the entry i = N - 1, k = 0, which would read past it) */
    double *Tq = w->lcpw, *Dr = w->lcpw + 3 * n; /* 3 per row: (ip, i, im) */
    for (size_t ii = 0; ii < n; ii++) {
      size_t i = w->idx[ii];
      size_t ip = (i + 1) % N, im = (i + N - 1) % N;
      double *tq = Tq + 3 * ii, *Dq = Dr + 3 * ii; /* dr_i/dp and dr_i/dh at ip, i, im */
      vehl_reynolds_row(&w->rey, h, x, i, tq, Dq);
      const double tp = tq[0], t0 = tq[1], tm = tq[2], Dp = Dq[0], D0 = Dq[1], Dm = Dq[2];
      /* rhs: -r_i - J_i . delta_A */
      double Jd = tp * dA[ip] + t0 * dA[i] + tm * dA[im] + Dp * MdA[ip] + D0 * MdA[i] +
                  Dm * MdA[im];
      b[ii] = -w->r[i] - Jd;
      if (pe) continue;
      A[n * m + ii] = -(Dp * w->cs[ip] + D0 * w->cs[i] + Dm * w->cs[im]);
      A[(n + 1) * m + ii] = -(Dp * w->sn[ip] + D0 * w->sn[i] + Dm * w->sn[im]);
    }
    const int wrap = n > 0 && w->idx[n - 1] == N - 1; /* the last row's ip is arc 0 */
    for (size_t kk = 0; kk < n; kk++) {
      const size_t k = w->idx[kk];
      double *col = A + kk * m;
      if (!soft) { memset(col, 0, n * sizeof(double)); continue; }
      const double *Mk = w->Mext + N - 1 - k; /* Mk[i] = M_{i-1-k}, Mk[i + 2] = M_{i+1-k} */
      const size_t nn = wrap && k == 0 ? n - 1 : n;
      for (size_t ii = 0; ii < nn; ii++) {
        const size_t i = w->idx[ii];
        const double *Dq = Dr + 3 * ii;
        col[ii] = f * (Dq[0] * Mk[i + 2] + Dq[1] * Mk[i + 1] + Dq[2] * Mk[i]);
      }
      if (nn < n) { /* i = N - 1, k = 0: ip = 0 */
        const double *Dq = Dr + 3 * (n - 1);
        col[n - 1] = f * (Dq[0] * w->Mext[N] + Dq[1] * w->Mext[2 * N - 1] +
                          Dq[2] * w->Mext[2 * N - 2]);
      }
    }
    /* the stencil of dr_i/dp: columns ip, i, im of row i, where pressurised (idx ascending) */
    for (size_t ii = 0; ii < n; ii++) {
      const size_t i = w->idx[ii], ip = (i + 1) % N, im = (i + N - 1) % N;
      const size_t kp = (ii + 1) % n, km = (ii + n - 1) % n;
      const double *tq = Tq + 3 * ii;
      if (w->idx[kp] == ip) A[kp * m + ii] += tq[0];
      A[ii * m + ii] += tq[1];
      if (w->idx[km] == im) A[km * m + ii] += tq[2];
    }
  } else {
    for (size_t ii = 0; ii < n; ii++) {
      size_t i = w->idx[ii];
      b[ii] = -w->h[i] - MdA[i];
      for (size_t kk = 0; kk < n; kk++) A[kk * m + ii] = f * w->Mext[N + i - w->idx[kk]];
      if (pe) continue;
      A[n * m + ii] = -w->cs[i];
      A[(n + 1) * m + ii] = -w->sn[i];
    }
  }
  /* load rows */
  if (pe) goto solve;
  double bl[2];
  load_rhs(w, dA, bl);
  for (size_t kk = 0; kk < n; kk++) {
    size_t k = w->idx[kk];
    A[kk * m + n] = 0.5 * w->dth * w->cs[k];
    A[kk * m + n + 1] = 0.5 * w->dth * w->sn[k];
  }
  b[n] = bl[0];
  b[n + 1] = bl[1];
solve:;
  /* _work: no NaN scan of the matrix (the residual test catches non-finite states) */
  lapack_int info = LAPACKE_dgesv_work(LAPACK_COL_MAJOR, (lapack_int)m, 1, A, (lapack_int)m,
                                       w->ipiv, b, (lapack_int)m);
  w->stats.linear_solves++;
  w->last_m = info == 0 ? m : 0;
  if (info != 0)
    VEHL_ERRORF(VEHL_ESING, "Newton system singular (LAPACK dgesv info = %d, %zu pressurised arcs)",
                (int)info, n);
  for (size_t i = 0; i < N; i++) w->dx[i] = dA[i];
  vehl_ws_scatter_step(w, n, b, pe);
  return VEHL_SUCCESS;
}


#define VEHL_WATCHDOG 8
#define VEHL_ALPHA_COLLAPSE (1.0 / 16)
/* the trial state xt, its film ht computed (vehl_ws_film), becomes the state */
static void accept_trial(vehl_workspace *w, double alpha)
{
  w->ls_collapsed = alpha < VEHL_ALPHA_COLLAPSE ? w->ls_collapsed + 1 : 0;
  double *t = w->x; w->x = w->xt; w->xt = t;
  t = w->h; w->h = w->ht; w->ht = t; /* the trial's film (line_search) is the new state's */
  w->mem[w->imem] = w->merit;
  w->imem = (w->imem + 1) % VEHL_NM_MEMORY;
  if (w->nmem < VEHL_NM_MEMORY) w->nmem++;
  w->merit = vehl_ws_residual(w, w->x, w->h, w->phi, 1, &w->resid);
  w->stats.iterations++;
  if (w->stats.nhistory < VEHL_HISTORY_MAX) w->stats.history[w->stats.nhistory++] = w->resid;
  w->stats.residual = w->resid;
  if (w->merit < w->best_merit) {
    w->best_merit = w->merit;
    memcpy(w->xbest, w->x, (w->N + 2) * sizeof(double));
    w->watch = 0;
  } else if (w->set_changed && w->watch < VEHL_WATCHDOG && w->set_resets < 4 * VEHL_WATCHDOG) {
    /* a step that changed the active set is combinatorial progress (the active-set iteration
       of an M-matrix complementarity problem terminates), even when the merit rose; capped,
       because the coupled problem is not an M-matrix one and its sets can cycle */
    w->watch = 0;
    w->set_resets++;
  }
  if (w->opt.verbose)
    fprintf(stderr, "  newton %zu (N = %zu): |F| = %.3e alpha = %g active = %zu%s\n",
            w->stats.iterations, w->N, w->resid, alpha, w->stats.active,
            w->lcp_predict ? "" : " (plain active set)");
}

/* Globalisation. Semismooth Newton on the min-function converges fast with full steps, but a
   full step that moves a cavitation front raises the min-residual at the front for one
   iteration, so a monotone line search cuts such steps to nothing (measured: thousands of
   iterations instead of tens). A watchdog therefore takes full steps while the best merit keeps
   improving within VEHL_WATCHDOG iterations; otherwise it returns to the best state and uses a
   non-monotone backtracking search (reference: the largest of the last merits). */
static int line_search(vehl_workspace *w)
{
  const size_t N = w->N;
  const int ehl = w->par.mode == VEHL_MODE_EHL;
  if (w->watch < VEHL_WATCHDOG) {
    for (size_t i = 0; i < N + 2; i++) w->xt[i] = w->x[i] + w->dx[i];
    vehl_ws_film(w, w->xt, w->ht);
    if (!ehl || vehl_ws_hmin(w->ht, N) > 0) {
      double mt = vehl_ws_residual(w, w->xt, w->ht, w->phit, 0, NULL);
      if (isfinite(mt)) {
        w->watch++;
        accept_trial(w, 1.0);
        return VEHL_SUCCESS;
      }
    }
  } else if (w->watch == VEHL_WATCHDOG && w->best_merit < w->merit) {
    /* the full steps went nowhere: back to the best state, then monotone-ish steps */
    memcpy(w->x, w->xbest, (N + 2) * sizeof(double));
    vehl_ws_refresh(w);
    vehl_ws_reset_memory(w);
    w->watch++;
    return vehl_ws_newton_direction(w) ? VEHL_ESTALL : line_search(w);
  }
  double alpha = 1.0;
  for (int ls = 0; ls < 30; ls++, alpha *= 0.5) {
    for (size_t i = 0; i < N + 2; i++) w->xt[i] = w->x[i] + alpha * w->dx[i];
    vehl_ws_film(w, w->xt, w->ht);
    if (ehl && !(vehl_ws_hmin(w->ht, N) > 0)) continue;
    double mt = vehl_ws_residual(w, w->xt, w->ht, w->phit, 0, NULL);
    double mref = w->merit;
    for (size_t k = 0; k < w->nmem; k++) mref = fmax(mref, w->mem[k]);
    if (isfinite(mt) && (mt <= (1 - 1e-4 * alpha) * mref || mt < 1e-30)) {
      accept_trial(w, alpha);
      return VEHL_SUCCESS;
    }
  }
  return VEHL_ESTALL;
}

int vehl_solver_iterate(vehl_workspace *w)
{
  if (!w || !w->planned) VEHL_ERROR("iterate: workspace not planned", VEHL_EINVAL);
  /* first with the active set predicted by the fixed-film LCP, then (if the merit does not
     decrease along it) with the plain semismooth (min-rule) set */
  int st = VEHL_ESTALL;
  for (int pass = 0; pass < 2 && st == VEHL_ESTALL; pass++) {
    w->lcp_predict = pass == 0;
    st = vehl_ws_newton_direction(w);
    if (st) break;
    st = line_search(w);
  }
  w->lcp_predict = 1;
  w->stats.residual = w->resid;
  return st;
}

/* The scaled residual cannot go below round-off: in dry mode the gap (in units of c, terms of
   size 1 + |e|/c) is divided by the one-arc compliance d0, which is tiny for light loads or
   fine grids; the test accepts 64 eps (1 + |e|/c) / d0 as the floor (reported in the stats). */
static double residual_floor(const vehl_workspace *w)
{
  if (w->par.mode != VEHL_MODE_DRY) return 0.0;
  const size_t N = w->N;
  const double d0 = w->ps / w->par.c * vehl_operator_column(w->opM)[0];
  return 64 * DBL_EPSILON * (1 + hypot(w->x[N], w->x[N + 1])) / d0;
}

int vehl_solver_test(const vehl_workspace *w, double tol)
{
  return w->resid <= fmax(tol, residual_floor(w)) ? VEHL_SUCCESS : VEHL_CONTINUE;
}
/* a continuation step (w->ls_giveup set) whose residual rose this far above its start has left
   the basin: it gives up, to be halved (measured: SS, N = 128, the step 155 -> 220 N/m went 0.22
   -> 19 -> 29 and failed after its 12 iterations anyway; the steps that converged at the paper
   points rose at most 5.3x, SH 28 -> 56 N/m; 10 and 20 cost iterations at HS and SH) */
#define VEHL_STEP_DIVERGE 50.0
/* Newton to tolerance at the current load; returns 0, VEHL_EMAXITER or VEHL_ESTALL. */
int vehl_ws_newton(vehl_workspace *w, size_t max_iter)
{
  vehl_ws_reset_watch(w);
  w->ls_collapsed = 0;
  const double r0 = w->resid;
  for (size_t it = 0; it < max_iter; it++) {
    if (vehl_solver_test(w, w->opt.tol) == VEHL_SUCCESS) return VEHL_SUCCESS;
    int st = vehl_solver_iterate(w);
    if (st) return st;
    if (w->ls_giveup && w->ls_collapsed >= w->ls_giveup) return VEHL_ESTALL;
    if (w->ls_giveup && w->resid > VEHL_STEP_DIVERGE * r0) return VEHL_ESTALL;
  }
  return vehl_solver_test(w, w->opt.tol) == VEHL_SUCCESS ? VEHL_SUCCESS : VEHL_EMAXITER;
}

/* Test hook: with the active set of the current state fixed, the Newton step dx solves
   J dx = -G(x) for the smooth residual G (p on active arcs, r on the others, load rows).
   Returns max_i |G_i(x + t dx) - (1 - t) G_i(x)| / max_i |G_i(x)|, which is O(t) when the
   assembled Jacobian is the derivative of G. */
double vehl_solver_jacobian_defect(vehl_workspace *w, double t)
{
  const size_t N = w->N;
  w->lcp_predict = 0;
  if (vehl_ws_newton_direction(w)) return NAN;
  w->lcp_predict = 1;
  double *G0 = malloc((N + 2) * sizeof(double)), *G1 = malloc((N + 2) * sizeof(double));
  double *x1 = malloc((N + 2) * sizeof(double)), *h1 = malloc(2 * N * sizeof(double));
  double *phi = malloc((N + 2) * sizeof(double));
  double *rs = malloc(N * sizeof(double)), *dsave = malloc(N * sizeof(double));
  memcpy(rs, w->r, N * sizeof(double));
  memcpy(dsave, w->d, N * sizeof(double));
  const double g0 = vehl_ws_jfo(w) ? w->rey.p_groove : 0.0; /* JFO groove: x - p_groove */
  for (size_t i = 0; i < N; i++) G0[i] = w->act[i] ? w->x[i] - g0 : w->r[i];
  G0[N] = w->phi[N];
  G0[N + 1] = w->phi[N + 1];
  for (size_t i = 0; i < N + 2; i++) x1[i] = w->x[i] + t * w->dx[i];
  vehl_ws_film(w, x1, h1);
  vehl_ws_residual(w, x1, h1, phi, 1, NULL);
  for (size_t i = 0; i < N; i++) G1[i] = w->act[i] ? x1[i] - g0 : w->r[i];
  G1[N] = phi[N];
  G1[N + 1] = phi[N + 1];
  double num = 0, den = 0;
  for (size_t i = 0; i < N + 2; i++) {
    num = fmax(num, fabs(G1[i] - (1 - t) * G0[i]));
    den = fmax(den, fabs(G0[i]));
  }
  memcpy(w->r, rs, N * sizeof(double));
  memcpy(w->d, dsave, N * sizeof(double));
  free(G0); free(G1); free(x1); free(h1); free(phi); free(rs); free(dsave);
  return num / den;
}

