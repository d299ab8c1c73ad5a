/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_dynamics_krylov.c: the perturbed systems on fine grids by GMRES (paper/MODEL.md s. 8)

On fine grids one complex LU of the n pressurised arcs (8/3 n^3 flops) costs many steady Newton
steps. There the system `A(Omega) x = b` is solved by right-preconditioned (flexible) GMRES:
A x costs two complex FFTs (the film compliance is circulant) and the 3-point stencils.

The preconditioner is the steady Newton system, already factorised by the steady solve: A(Omega)
differs from the steady reduced Jacobian A_0 = dr/dpt + (p_s/c) dr/dht M(0) by the squeeze term
`s (p_s/c) M(Omega)` and by `(p_s/c) dr/dht (M(Omega) - M(0))`, both smoothing (the compliance's
eigenvalues fall like 1/|m| and their change with frequency like 1/|m|^3, against the Poiseuille
stencil's |m|^2), so A_0^{-1} A(Omega) is the identity plus a compact part (|mu - 1| falling from
~1 like 1/k^2, measured, SS N = 512, Omega = omega_J) and GMRES converges superlinearly: 14-17
iterations for both right-hand sides at N = 512, 14-16 at N = 1024 (Fig. 3 point; at Omega = 0
the pair is real and goes as one packed right-hand side, vehl_dynamics.c: 7-9). Which factorisation:
- the grid's own dense LU (where the steady Newton steps are dense: N = 128 at the paper's
  points): the bordered
  system [A_0, -dr/de; load rows, 0] of the last Newton step (w->A), its inverse on the arcs
  obtained by a rank-2 correction (A_0^{-1} v = y - Y Z^{-1} z, [y; z] = K^{-1} [v; 0],
  [Y; Z] = K^{-1} [0; I]); arcs pressurised now but not in its active set get a Jacobi step;
- on Newton-Krylov grids (N >= 256 at the paper's points) the LU of the dense level at the bottom of the steady
  multigrid (w->pc, 128 arcs at the paper's points), as a two-grid cycle: restrict (the transpose
  of linear interpolation between the coarse arc centres, as the steady V-cycle's), solve there,
  interpolate linearly, then smooth with the banded part of A(Omega) (half-bandwidth DYN_BW,
  complex band LU). Half-bandwidth 1: 14-16 iterations, 2: 15-17, 0 (Jacobi): 150+; with 2,
  piecewise-constant transfer 17-19, smoothing before the coarse correction 16-19, before and
  after 18-21, damped (0.8, 1.1) 20-24;
- without a usable steady LU (a state set from outside, a stale factorisation): the Galerkin
  aggregate of DYN_AGG consecutive arcs factorised per frequency (one complex LU of n/4).
The preconditioner changes only the iterations, never the answer: the true residual decides.
Kept in the workspace (w->dyn): plans and scratch (per workspace), the stencil rows and the level
LU's rank-2 correction and transfer (rebuilt when a fingerprint of the steady state changes); per
frequency: the eigenvalues, column, diagonal, band LU. Tried and not kept: paper/MODEL.md s. 8.
*/
#include "vehl_dynamics_impl.h"
#include "vehl_error.h"
#include <fftw3.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DYN_AGG 4          /* fallback preconditioner: pressurised arcs per coarse unknown */
#define DYN_BW 1           /* half-bandwidth of the two-grid smoother (2: 15-17 iterations, 1: 14-16) */
#define DYN_M 40           /* GMRES restart length */
#define DYN_RESTARTS 8
#define DYN_FLOOR_MAX 1e-7 /* a stalled true residual accepted as the round-off floor up to this
                              (relative; the coefficients' solve error is at most about 0.4 of
                              it, measured) */

enum { PC_LU, PC_TWOGRID, PC_AGG };

typedef struct {
  const vehl_workspace *w;
  const size_t *idx;
  size_t n, N;
  const double complex *lam1, *lam2; /* eigenvalues for the stencil and the squeeze products */
  double complex s;                  /* squeeze factor of the diagonal */
  int tq;                            /* include the pressure stencil (0: the Omega-derivative) */
  double *row;                       /* per row: tq[3], Dq[3] */
  size_t *nb;                        /* per row: the arcs i + 1, i - 1 */
  double complex *z, *zh, *t, *M1, *M2, *col, *diag, *V, *Zv, *u, *wv;
  fftw_plan fw, bw;
  int pc;
  double rtol;  /* the relative residual at which each solve stops (vehl_dynamics_set_tolerance) */
  double rres; /* the largest relative true residual of the solves since kry_setup */
  /* PC_LU, PC_TWOGRID: the steady level L's LU (m0 rows, n0 arcs), our arc -> its row */
  const vehl_workspace *L;
  size_t m0, n0;
  long *lpos, *lp1; /* linear transfer: the second coarse arc and its weight */
  double *lt;
  size_t *rptr, *rcol; /* the restriction by coarse rows: fine arcs rcol[rptr[p] .. rptr[p+1]) */
  double *rw;          /* and their weights */
  double *Y, *rr, Zi[4];
  double complex *AB; /* PC_TWOGRID: band LU of A(Omega) */
  lapack_int *bpiv;
  /* PC_AGG */
  size_t nc;
  double complex *Ac, *rc;
  lapack_int *pivc;
} kry;

static void kry_matvec(kry *k, const double complex *x, double complex *y)
{
  const size_t N = k->N, n = k->n;
  const double f = k->w->ps / k->w->par.c;
  /* z is zero off the pressurised arcs (kry_setup_state), which alone are written here */
  for (size_t kk = 0; kk < n; kk++) k->z[k->idx[kk]] = x[kk];
  fftw_execute_dft(k->fw, k->z, k->zh);
  vehl_dyn_zmul(N, k->zh, k->lam1, k->t);
  fftw_execute_dft(k->bw, k->t, k->M1);
  const double complex sf = k->s * f;
  const double complex *M1 = k->M1, *z = k->z;
  /* the pressure stencil by its differences, r0 (z_{i+1} - z_i) + r2 (z_{i-1} - z_i) (r1 = -r0 -
     r2): summed directly it cancels to a part in N^2 of its terms (HS, N = 8192: the true
     residual stalled at 1.6e-10, now 8e-11); the film stencil's differences from Fourier space
     (as vehl_krylov.c's product) moved the floor by under 5 % for 15 % more time: not used */
  if (k->lam2 != k->lam1) {
    vehl_dyn_zmul(N, k->zh, k->lam2, k->t);
    fftw_execute_dft(k->bw, k->t, k->M2);
    const double complex *M2 = k->M2;
    for (size_t ii = 0; ii < n; ii++) {
      const size_t i = k->idx[ii], ip = k->nb[2 * ii], im = k->nb[2 * ii + 1];
      const double *r = k->row + 6 * ii;
      double complex v = f * (r[3] * M1[ip] + r[4] * M1[i] + r[5] * M1[im]) +
                         vehl_dyn_cmul(sf, M2[i]);
      if (k->tq) v += r[0] * (z[ip] - z[i]) + r[2] * (z[im] - z[i]);
      y[ii] = v;
    }
  } else /* the squeeze term on the diagonal of the film stencil */
    for (size_t ii = 0; ii < n; ii++) {
      const size_t i = k->idx[ii], ip = k->nb[2 * ii], im = k->nb[2 * ii + 1];
      const double *r = k->row + 6 * ii;
      const double complex c0 = CMPLX(f * r[4] + creal(sf), cimag(sf));
      double complex v = f * (r[3] * M1[ip] + r[5] * M1[im]) + vehl_dyn_cmul(c0, M1[i]);
      if (k->tq) v += r[0] * (z[ip] - z[i]) + r[2] * (z[im] - z[i]);
      y[ii] = v;
    }
}

/* ------------------------------------------------------------ the steady LU as preconditioner */

static int lu_setup(kry *k, const vehl_workspace *L)
{
  const size_t N = k->N, Nc = L->N, n0 = L->N - L->stats.active, m0 = L->last_m;
  k->L = L; k->n0 = n0; k->m0 = m0;
  free(k->lpos); free(k->Y); free(k->rr); free(k->lp1); free(k->lt);
  free(k->rptr); free(k->rcol); free(k->rw);
  k->rptr = malloc((n0 + 1) * sizeof *k->rptr);
  k->rcol = malloc(2 * k->n * sizeof *k->rcol);
  k->rw = malloc(2 * k->n * sizeof *k->rw);
  k->lpos = malloc(k->n * sizeof *k->lpos);
  k->lp1 = malloc(k->n * sizeof *k->lp1);
  k->lt = malloc(k->n * sizeof *k->lt);
  k->Y = malloc(2 * m0 * sizeof *k->Y);
  k->rr = aligned_alloc(32, 4 * m0 * sizeof *k->rr); /* rows of four: 32 bytes (lu_solve4) */
  long *cp = malloc(Nc * sizeof *cp); /* L's arc -> its row in the LU */
  if (!k->lpos || !k->lp1 || !k->lt || !k->rptr || !k->rcol || !k->rw || !k->Y || !k->rr || !cp) {
    free(cp);
    return VEHL_ENOMEM;
  }
  for (size_t j = 0; j < Nc; j++) cp[j] = -1;
  for (size_t jj = 0; jj < n0; jj++) cp[L->idx[jj]] = (long)jj;
  for (size_t ii = 0; ii < k->n; ii++) {
    const size_t i = k->idx[ii];
    k->lp1[ii] = -1; k->lt[ii] = 0;
    if (Nc == N) k->lpos[ii] = cp[i]; /* the grid's own LU */
    else { /* linear: fine arc i at the coarse position (i + 1/2) Nc/N - 1/2 */
      const double sft = ((double)i + 0.5) * (double)Nc / (double)N - 0.5, fl = floor(sft);
      const size_t j0 = (size_t)((long)fl + (long)Nc) % Nc, j1 = (j0 + 1) % Nc;
      k->lpos[ii] = cp[j0]; k->lp1[ii] = cp[j1]; k->lt[ii] = sft - fl;
    }
  }
  /* the transpose: coarse row by coarse row (a gather, no chain of stores to one row) */
  memset(k->rptr, 0, (n0 + 1) * sizeof *k->rptr);
  for (size_t ii = 0; ii < k->n; ii++) {
    if (k->lpos[ii] >= 0) k->rptr[k->lpos[ii] + 1]++;
    if (k->lp1[ii] >= 0) k->rptr[k->lp1[ii] + 1]++;
  }
  for (size_t p = 0; p < n0; p++) k->rptr[p + 1] += k->rptr[p];
  for (size_t ii = 0; ii < k->n; ii++) {
    const long p[2] = {k->lpos[ii], k->lp1[ii]};
    const double wt[2] = {1 - k->lt[ii], k->lt[ii]};
    for (int t = 0; t < 2; t++)
      if (p[t] >= 0) {
        const size_t e = k->rptr[p[t]]++;
        k->rcol[e] = ii;
        k->rw[e] = wt[t];
      }
  }
  for (size_t p = n0; p > 0; p--) k->rptr[p] = k->rptr[p - 1];
  k->rptr[0] = 0;
  free(cp);
  if (m0 == n0) return VEHL_SUCCESS; /* prescribed eccentricity: no load rows */
  double *r = k->rr;
  memset(r, 0, 4 * m0 * sizeof *r);
  r[4 * n0] = r[4 * (n0 + 1) + 1] = 1;
  vehl_dyn_lu_solve4(L->A, L->ipiv, m0, r);
  for (size_t i = 0; i < m0; i++) { k->Y[i] = r[4 * i]; k->Y[m0 + i] = r[4 * i + 1]; }
  const double a = k->Y[n0], b = k->Y[m0 + n0], c = k->Y[n0 + 1], d = k->Y[m0 + n0 + 1];
  const double det = a * d - b * c;
  if (!(fabs(det) > 0) || !isfinite(det)) return VEHL_ESING;
  k->Zi[0] = d / det; k->Zi[1] = -b / det; k->Zi[2] = -c / det; k->Zi[3] = a / det;
  return VEHL_SUCCESS;
}

/* uc = A_0^{-1} rc on L's arcs for four real columns in k->rr (interleaved) */
static void lu_apply(kry *k)
{
  const size_t m0 = k->m0, n0 = k->n0;
  double *r = k->rr;
  vehl_dyn_lu_solve4(k->L->A, k->L->ipiv, m0, r);
  if (m0 == n0) return;
  for (int c = 0; c < 4; c++) {
    const double z0 = r[4 * n0 + c], z1 = r[4 * (n0 + 1) + c];
    const double c0 = k->Zi[0] * z0 + k->Zi[1] * z1, c1 = k->Zi[2] * z0 + k->Zi[3] * z1;
    for (size_t i = 0; i < n0; i++) r[4 * i + c] -= k->Y[i] * c0 + k->Y[m0 + i] * c1;
  }
}

/* the banded part of A(Omega) in the order of idx, factorised (LAPACK band storage) */
static int band_setup(kry *k)
{
  const size_t N = k->N, n = k->n, ld = 3 * DYN_BW + 1;
  const double f = k->w->ps / k->w->par.c;
  if (!k->AB) k->AB = malloc(ld * N * sizeof *k->AB); /* for any n <= N */
  if (!k->bpiv) k->bpiv = malloc(N * sizeof *k->bpiv);
  if (!k->AB || !k->bpiv) return VEHL_ENOMEM;
  memset(k->AB, 0, ld * n * sizeof *k->AB);
  for (size_t ii = 0; ii < n; ii++) {
    const double *r = k->row + 6 * ii;
    const size_t i = k->idx[ii], ip = k->nb[2 * ii], im = k->nb[2 * ii + 1];
    const size_t k0 = ii > DYN_BW ? ii - DYN_BW : 0, k1 = ii + DYN_BW < n ? ii + DYN_BW : n - 1;
    const double complex c0 = CMPLX(r[4] + creal(k->s), cimag(k->s));
    for (size_t kk = k0; kk <= k1; kk++) {
      const size_t j = k->idx[kk];
      const size_t dp = ip + N - j, d0 = i + N - j, dm = im + N - j; /* in (0, 2N) */
      double complex v = f * (r[3] * k->col[dp < N ? dp : dp - N] +
                              vehl_dyn_cmul(c0, k->col[d0 < N ? d0 : d0 - N]) +
                              r[5] * k->col[dm < N ? dm : dm - N]);
      if (j == ip) v += r[0];
      if (j == i) v += r[1];
      if (j == im) v += r[2];
      k->AB[kk * ld + 2 * DYN_BW + ii - kk] = v;
    }
  }
  if (vehl_dyn_band_lu(k->AB, n, DYN_BW, k->bpiv)) return VEHL_ESING;
  vehl_dyn_band_prep(k->AB, n, DYN_BW);
  return VEHL_SUCCESS;
}

/* ------------------------------------------- fallback: the aggregate coarse LU per frequency */
static int agg_setup(kry *k)
{
  const size_t N = k->N, n = k->n, nc = k->nc = (n + DYN_AGG - 1) / DYN_AGG;
  const double f = k->w->ps / k->w->par.c;
  free(k->Ac); free(k->rc); free(k->pivc);
  k->Ac = malloc(nc * nc * sizeof *k->Ac);
  k->rc = malloc(nc * sizeof *k->rc);
  k->pivc = malloc(nc * sizeof *k->pivc);
  if (!k->Ac || !k->rc || !k->pivc) return VEHL_ENOMEM;
  return vehl_dyn_agg_factor(N, n, k->idx, k->row, f, k->s, k->col, DYN_AGG, k->Ac, k->pivc);
}

/* the two-grid cycle for nv vectors: the coarse-grid correction u = P C^{-1} R v, then smoothing
   with the band LU, u += B^{-1} (v - A u) */
static void twogrid(kry *k, const double complex *const *v, double complex **u, int nv)
{
  const size_t n = k->n;
  double *r = k->rr;
  const double complex *w0 = v[0], *w1 = nv == 2 ? v[1] : v[0];
  for (size_t p = 0; p < k->n0; p++) {
    double a0 = 0, a1 = 0, a2 = 0, a3 = 0;
    for (size_t e = k->rptr[p]; e < k->rptr[p + 1]; e++) {
      const size_t ii = k->rcol[e];
      const double t = k->rw[e];
      a0 += t * creal(w0[ii]); a1 += t * cimag(w0[ii]);
      a2 += t * creal(w1[ii]); a3 += t * cimag(w1[ii]);
    }
    r[4 * p] = a0; r[4 * p + 1] = a1; r[4 * p + 2] = nv == 2 ? a2 : 0; r[4 * p + 3] = nv == 2 ? a3 : 0;
  }
  memset(r + 4 * k->n0, 0, 4 * (k->m0 - k->n0) * sizeof *r); /* the load rows */
  lu_apply(k);
  for (int b = 0; b < nv; b++) {
    double complex *wb = k->wv + (size_t)b * n;
    for (size_t ii = 0; ii < n; ii++) {
      const long p = k->lpos[ii], p1 = k->lp1[ii];
      const double t1 = k->lt[ii];
      u[b][ii] = (p >= 0 ? (1 - t1) * CMPLX(r[4 * p + 2 * b], r[4 * p + 2 * b + 1]) : 0) +
                 (p1 >= 0 ? t1 * CMPLX(r[4 * p1 + 2 * b], r[4 * p1 + 2 * b + 1]) : 0);
    }
    kry_matvec(k, u[b], wb);
    for (size_t ii = 0; ii < n; ii++) wb[ii] = v[b][ii] - wb[ii];
  }
  vehl_dyn_band_solve(k->AB, k->bpiv, n, DYN_BW, k->wv, nv == 2 ? k->wv + n : NULL);
  for (int b = 0; b < nv; b++)
    for (size_t ii = 0; ii < n; ii++) u[b][ii] += k->wv[(size_t)b * n + ii];
}

/* u = P^{-1} v for the pair (v0, v1) (v1 may be NULL) */
static void kry_precond(kry *k, const double complex *v0, const double complex *v1,
                        double complex *u0, double complex *u1)
{
  const size_t n = k->n;
  const double complex *v[2] = {v0, v1};
  double complex *u[2] = {u0, u1};
  const double complex *const *vc = v;
  const int nv = v1 ? 2 : 1;
  if (k->pc == PC_AGG) {
    for (int b = 0; b < nv; b++) {
      memset(k->rc, 0, k->nc * sizeof *k->rc);
      for (size_t kk = 0; kk < n; kk++) k->rc[kk / DYN_AGG] += v[b][kk];
      LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)k->nc, 1, k->Ac, (lapack_int)k->nc,
                          k->pivc, k->rc, (lapack_int)k->nc);
      for (size_t kk = 0; kk < n; kk++) u[b][kk] = k->rc[kk / DYN_AGG];
      kry_matvec(k, u[b], k->wv);
      for (size_t kk = 0; kk < n; kk++) u[b][kk] += 0.7 * (v[b][kk] - k->wv[kk]) * k->diag[kk];
    }
    return;
  }
  if (k->pc == PC_TWOGRID) { twogrid(k, vc, u, nv); return; }
  double *r = k->rr;
  memset(r, 0, 4 * k->m0 * sizeof *r);
  for (int b = 0; b < nv; b++)
    for (size_t ii = 0; ii < n; ii++) {
      const long p = k->lpos[ii];
      if (p >= 0) { r[4 * p + 2 * b] += creal(v[b][ii]); r[4 * p + 2 * b + 1] += cimag(v[b][ii]); }
    }
  lu_apply(k);
  for (int b = 0; b < nv; b++)
    for (size_t ii = 0; ii < n; ii++) {
      const long p = k->lpos[ii];
      u[b][ii] = p >= 0 ? CMPLX(r[4 * p + 2 * b], r[4 * p + 2 * b + 1]) : v[b][ii] * k->diag[ii];
    }
}

/* the residuals R = B - A X of nb right-hand sides (n each) into R; their norms */
static void residuals(kry *k, const double complex *B, const double complex *X, int nb,
                      double complex *R, size_t ldr, double *rn)
{
  const size_t n = k->n;
  for (int c = 0; c < nb; c++) {
    kry_matvec(k, X + c * n, R + c * ldr);
    for (size_t i = 0; i < n; i++) R[c * ldr + i] = B[c * n + i] - R[c * ldr + i];
    rn[c] = vehl_dyn_znorm(n, R + c * ldr);
  }
}

/* X = A^{-1} B for nb = 1 or 2 right-hand sides at once (B, X: n x nb) by flexible block GMRES
   from X = 0, in Ruhe's band form: one basis vector per step, each new vector A M^{-1} v_j
   orthogonalised against all before it, the block Hessenberg matrix banded with nb
   sub-diagonals; the preconditioner is applied to v_j, v_{j+1} together (one pass over the LU
   for both). The two solves share their Krylov space: the directions in which A_0 and A(Omega)
   differ are found once (two separate solves took 24 iterations at N = 512, the block 14-17).
   0 or VEHL_EMAXITER (the true residuals decide). */
static int kry_block(kry *k, const double complex *B, double complex *X, int nb, int warm,
                     size_t *its)
{
  const size_t n = k->n, M = DYN_M, ld = DYN_M + 2;
  const size_t nl = n + (n & 1); /* the basis vectors' stride: 32-byte multiples (AVX2) */
  double complex H[(DYN_M + 2) * DYN_M], G[2 * (DYN_M + 2)], sn[2 * DYN_M], Y[2 * DYN_M];
  double cs[2 * DYN_M], bn[2], rn[2], rprev[2] = {INFINITY, INFINITY};
  double complex *R = k->V; /* the residuals become the first basis vectors */
  if (!warm) memset(X, 0, (size_t)nb * n * sizeof *X); /* warm: X holds the start */
  for (int c = 0; c < nb; c++) bn[c] = vehl_dyn_znorm(n, B + c * n);
  for (int rs = 0; rs < DYN_RESTARTS; rs++) {
    if (rs || warm) residuals(k, B, X, nb, R, nl, rn);
    else { /* from X = 0: R = B (no product) */
      for (int c = 0; c < nb; c++) memcpy(R + c * nl, B + c * n, n * sizeof *R);
      for (int c = 0; c < nb; c++) rn[c] = bn[c];
    }
    /* converged: each true residual at the tolerance (10 k->rtol after a restart: the
       recursive estimate runs ahead of the true residual by round-off), or stalled at the
       round-off floor of the products: a whole cycle did not halve it, and it is at most
       DYN_FLOOR_MAX (the floor rises with N: measured at the Fig. 3 point 8e-12 at N = 1024,
       1e-10 at 4096, 3e-10 at 8192, 5e-10 at 16384, 2e-9 at 32768, 1e-8 at 65536, 1.3e-7 at
       2^18, where the solve is refused) */
    int conv = 1;
    double rr = 0;
    for (int c = 0; c < nb; c++) {
      const int ok = rn[c] <= (rs ? 10 : 1) * k->rtol * bn[c] ||
                     (rs >= 2 && rn[c] > 0.5 * rprev[c] && rn[c] <= DYN_FLOOR_MAX * bn[c]);
      conv &= ok;
      rr = fmax(rr, bn[c] > 0 ? rn[c] / bn[c] : 0);
      rprev[c] = rn[c];
    }
    if (conv) { k->rres = fmax(k->rres, rr); return VEHL_SUCCESS; }
    /* QR of the residuals: R = V_0..nb-1 S, G = [S; 0] */
    memset(G, 0, sizeof G);
    int q = nb;
    for (int c = 0; c < nb; c++) {
      double complex *v = k->V + c * nl;
      for (int i = 0; i < c; i++) {
        const double complex h = vehl_dyn_zdotc(n, k->V + i * nl, v);
        vehl_dyn_zaxmy(n, h, k->V + i * nl, v);
        G[c * ld + i] = h;
      }
      const double r = vehl_dyn_znorm(n, v);
      G[c * ld + c] = r;
      if (!(r > 1e-14 * (bn[c] > 0 ? bn[c] : 1))) { q = c; break; } /* dependent: fewer columns */
      for (size_t t = 0; t < n; t++) v[t] /= r;
    }
    if (q < nb) { /* one residual in the span of the other (or zero): solve them one at a time */
      if (nb == 1) return VEHL_SUCCESS;
      for (int c = 0; c < 2; c++) {
        int st = kry_block(k, B + c * n, X + c * n, 1, 1, its);
        if (st) return st;
      }
      return VEHL_SUCCESS;
    }
    size_t j = 0;
    int done = 0;
    for (; j < M && !done; j++) {
      if (j % 2 == 0) /* the preconditioner for v_j and v_{j+1} together */
        kry_precond(k, k->V + j * nl, j + 1 < M && nb == 2 ? k->V + (j + 1) * nl : NULL,
                    k->Zv + j * nl, j + 1 < M ? k->Zv + (j + 1) * nl : NULL);
      else if (nb == 1)
        kry_precond(k, k->V + j * nl, NULL, k->Zv + j * nl, NULL);
      double complex *Vn = k->V + (j + nb) * nl;
      kry_matvec(k, k->Zv + j * nl, Vn);
      (*its)++;
      double complex *h = H + j * ld;
      memset(h, 0, ld * sizeof *h);
      /* modified Gram-Schmidt (each update fused with the next vector's product) */
      const double hn = vehl_dyn_mgs(n, k->V, nl, j + nb, Vn, h);
      h[j + nb] = hn;
      if (hn > 0) {
        const double ri = 1 / hn;
        for (size_t t = 0; t < n; t++) Vn[t] *= ri;
      }
      /* the earlier rotations, then this column's: zero h[j + nb], ..., h[j + 1] */
      for (size_t l = 0; l < j; l++)
        for (int b = nb; b >= 1; b--) {
          const size_t rI = l + (size_t)b - 1;
          const size_t t = l * 2 + (size_t)(nb - b);
          vehl_dyn_rotate(cs[t], sn[t], &h[rI], &h[rI + 1]);
        }
      for (int b = nb; b >= 1; b--) {
        const size_t rI = j + (size_t)b - 1, r = j * 2 + (size_t)(nb - b);
        vehl_dyn_givens(h[rI], h[rI + 1], &cs[r], &sn[r]);
        vehl_dyn_rotate(cs[r], sn[r], &h[rI], &h[rI + 1]);
        h[rI + 1] = 0;
        for (int c = 0; c < nb; c++)
          vehl_dyn_rotate(cs[r], sn[r], &G[c * ld + rI], &G[c * ld + rI + 1]);
      }
      done = 1;
      for (int c = 0; c < nb; c++) {
        double e = 0;
        for (int b = 1; b <= nb; b++) e += creal(G[c * ld + j + b] * conj(G[c * ld + j + b]));
        done &= sqrt(e) <= k->rtol * bn[c];
      }
      if (!(hn > 1e-14 * cabs(h[j]))) { j++; break; } /* the space is exhausted */
    }
    for (int c = 0; c < nb; c++) { /* back-substitution, X += Z Y */
      for (size_t i = j; i-- > 0;) {
        double complex t = G[c * ld + i];
        for (size_t l = i + 1; l < j; l++) t -= H[l * ld + i] * Y[l];
        Y[i] = t / H[i * ld + i];
      }
      for (size_t i = 0; i < j; i++) {
        const double complex *zi = k->Zv + i * nl;
        vehl_dyn_zaxmy(n, -Y[i], zi, X + c * n);
      }
    }
  }
  residuals(k, B, X, nb, R, nl, rn); /* the true residuals decide */
  double rr = 0;
  for (int c = 0; c < nb; c++) rr = fmax(rr, bn[c] > 0 ? rn[c] / bn[c] : 0);
  k->rres = fmax(k->rres, rr);
  for (int c = 0; c < nb; c++)
    if (!(rn[c] <= 10 * k->rtol * bn[c])) return VEHL_EMAXITER;
  return VEHL_SUCCESS;
}

static void kry_free(kry *k)
{
  vehl_fftw_plan_lock(); /* the planner is process-wide (vehl_solver_impl.h) */
  if (k->fw) fftw_destroy_plan(k->fw);
  if (k->bw) fftw_destroy_plan(k->bw);
  vehl_fftw_plan_unlock();
  fftw_free(k->z); fftw_free(k->zh); fftw_free(k->t); fftw_free(k->M1); fftw_free(k->M2);
  fftw_free(k->col);
  free(k->row); free(k->nb); free(k->diag); free(k->V); free(k->Zv); free(k->u); free(k->wv);
  free(k->lpos); free(k->Y); free(k->rr); free(k->AB); free(k->bpiv); free(k->lp1); free(k->lt);
  free(k->rptr); free(k->rcol); free(k->rw);
  free(k->Ac); free(k->rc); free(k->pivc);
}

/* scratch for up to n = N pressurised arcs (a new state with another n reuses it) */
static int kry_alloc(kry *k, const vehl_workspace *w, const size_t *idx)
{
  memset(k, 0, sizeof *k);
  const size_t N = w->N, n = N;
  k->w = w; k->idx = idx; k->N = N;
  k->z = fftw_alloc_complex(N); k->zh = fftw_alloc_complex(N); k->t = fftw_alloc_complex(N);
  k->M1 = fftw_alloc_complex(N); k->M2 = fftw_alloc_complex(N); k->col = fftw_alloc_complex(N);
  k->row = malloc(6 * n * sizeof *k->row);
  k->nb = malloc(2 * n * sizeof *k->nb);
  k->diag = malloc(n * sizeof *k->diag);
  k->V = aligned_alloc(32, (DYN_M + 2) * (n + 1) * sizeof *k->V); /* stride n + (n & 1) */
  k->Zv = aligned_alloc(32, DYN_M * (n + 1) * sizeof *k->Zv);
  k->u = malloc(n * sizeof *k->u);
  k->wv = malloc(2 * n * sizeof *k->wv);
  if (!k->z || !k->zh || !k->t || !k->M1 || !k->M2 || !k->col || !k->row || !k->nb ||
      !k->diag || !k->V || !k->Zv || !k->u || !k->wv)
    return VEHL_ENOMEM;
  vehl_fftw_plan_lock();
  k->fw = fftw_plan_dft_1d((int)N, k->z, k->zh, FFTW_FORWARD, FFTW_ESTIMATE);
  k->bw = fftw_plan_dft_1d((int)N, k->t, k->M1, FFTW_BACKWARD, FFTW_ESTIMATE);
  vehl_fftw_plan_unlock();
  if (!k->fw || !k->bw) return VEHL_EFAILED;
  return VEHL_SUCCESS;
}

/* the steady state's part (rows, the level's LU and its rank-2 correction): once per state */
static int kry_setup_state(kry *k)
{
  const vehl_workspace *w = k->w, *L = w->pc && w->pc != w && w->pc->N < k->N ? w->pc : w;
  memset(k->z, 0, k->N * sizeof *k->z); /* kry_matvec writes the pressurised arcs only */
  for (size_t ii = 0; ii < k->n; ii++) {
    const size_t i = k->idx[ii];
    vehl_reynolds_row(&w->rey, w->h, w->x, i, k->row + 6 * ii, k->row + 6 * ii + 3);
    k->nb[2 * ii] = (i + 1) % k->N, k->nb[2 * ii + 1] = (i + k->N - 1) % k->N;
  }
  if (!vehl_dyn_lu_usable(L)) { k->pc = PC_AGG; return VEHL_SUCCESS; }
  const int st = lu_setup(k, L);
  k->pc = st ? PC_AGG : L == w ? PC_LU : PC_TWOGRID;
  return st == VEHL_ENOMEM ? st : VEHL_SUCCESS;
}

/* the preconditioner for the operator at (lam1 = lam2, s): per frequency */
static int kry_setup(kry *k)
{
  const size_t N = k->N, n = k->n;
  const double f = k->w->ps / k->w->par.c;
  memcpy(k->t, k->lam1, N * sizeof *k->t); /* the compliance column */
  fftw_execute_dft(k->bw, k->t, k->col);
  for (size_t ii = 0; ii < n; ii++) {
    const double *r = k->row + 6 * ii;
    k->diag[ii] = vehl_dyn_crecip(r[1] + f * (r[3] * k->col[1] + (r[4] + k->s) * k->col[0] +
                                   r[5] * k->col[N - 1]));
  }
  int st = k->pc == PC_AGG ? VEHL_EFAILED : VEHL_SUCCESS;
  if (!st && k->pc == PC_TWOGRID) st = band_setup(k);
  if (st == VEHL_ENOMEM) return st;
  if (st) { k->pc = PC_AGG; st = agg_setup(k); }
  return st;
}

/* the per-steady-state setup kept in the workspace, reused while the fingerprint is unchanged */
struct vehl_dyn_cache {
  kry k;
  size_t N, n, *idx;
  unsigned long long key; int ok; /* the fingerprint of the state kept; ok: the setup is built */
};

void vehl_dyn_cache_free(struct vehl_dyn_cache *c)
{
  if (c) { kry_free(&c->k); free(c->idx); free(c); }
}
void vehl_dyn_cache_forget(vehl_workspace *w) { if (w->dyn) w->dyn->ok = 0; }

/* the workspace's kept setup for (idx, n), rebuilt if the state changed */
static int cache_get(vehl_workspace *w, const size_t *idx, size_t n, kry **out)
{
  struct vehl_dyn_cache *c = w->dyn;
  if (c && c->N != w->N) { vehl_dyn_cache_free(c); c = w->dyn = NULL; }
  int st = VEHL_SUCCESS;
  if (!c && (c = w->dyn = calloc(1, sizeof *c))) {
    c->N = w->N;
    c->idx = malloc(w->N * sizeof *c->idx);
    st = c->idx ? kry_alloc(&c->k, w, c->idx) : VEHL_ENOMEM;
  }
  if (!c) return VEHL_ENOMEM;
  const vehl_workspace *L = w->pc && w->pc != w && w->pc->N < w->N ? w->pc : w;
  const unsigned long long key = vehl_dyn_fingerprint(w, L, vehl_dyn_lu_usable(L), idx, n);
  c->k.w = w;
  if (!st && (!c->ok || key != c->key || c->n != n)) {
    memcpy(c->idx, idx, n * sizeof *idx);
    c->n = c->k.n = n;
    c->ok = 0;
    if (!(st = kry_setup_state(&c->k))) { c->key = key; c->ok = 1; }
  }
  if (st) { vehl_dyn_cache_free(c); w->dyn = NULL; return st; }
  *out = &c->k;
  return VEHL_SUCCESS;
}

int vehl_dyn_krylov(vehl_workspace *w, const size_t *idx, size_t n, int nb, double complex s,
                    double complex ds, double complex *lam, double complex *dlam,
                    double complex *B, double complex *dB, const double complex *X0,
                    const double *Xb, double rtol, size_t *its, double *rres)
{
  kry *kp = NULL;
  int st = cache_get(w, idx, n, &kp);
  if (st) return st;
  kry k = *kp; /* the kept setup (its per-frequency parts written back below) */
  const int pc_state = kp->pc; /* a fallback to the aggregate is for this frequency only */
  const size_t N = w->N;
  const double rN = 1.0 / (double)N;
  for (size_t m = 0; m < N; m++) lam[m] *= rN;
  if (dlam) for (size_t m = 0; m < N; m++) dlam[m] *= rN;
  k.lam1 = k.lam2 = lam;
  k.s = s;
  k.tq = 1;
  k.rres = 0;
  k.rtol = rtol;
  if (!st) st = kry_setup(&k);
  const size_t nv = (size_t)nb * n;
  double complex *X = st ? NULL : malloc(nv * sizeof *X);
  if (!st && !X) st = VEHL_ENOMEM;
  if (!st && X0) memcpy(X, X0, nv * sizeof *X);
  if (!st && Xb) { /* the increment from the base: B -= A X_b (vehl_dynamics.c) */
    double complex *y = malloc(2 * n * sizeof *y);
    if (!y) st = VEHL_ENOMEM;
    for (int b = 0; b < nb && !st; b++) {
      for (size_t i = 0; i < n; i++) y[n + i] = Xb[b * n + i];
      kry_matvec(&k, y + n, y);
      for (size_t i = 0; i < n; i++) B[b * n + i] -= y[i];
    }
    free(y);
  }
  if (!st) st = kry_block(&k, B, X, nb, X0 != NULL, its);
  if (!st && Xb) for (size_t i = 0; i < nv; i++) X[i] += Xb[i];
  if (!st && dB) { /* dB - dA X, dA x = f D circ(dlam) x + ds f circ(lam) x */
    double complex *y = malloc(n * sizeof *y);
    k.lam1 = dlam; k.lam2 = lam; k.s = ds; k.tq = 0;
    for (int b = 0; b < nb && y; b++) {
      kry_matvec(&k, X + b * n, y);
      /* packed (nb = 1, vehl_dynamics.c): dA = i R with R real, dB holds -i dB_x + dB_y for
         X = X_x + i X_y, and the right-hand side of the real pair's solve is dB + i dA X */
      if (nb == 1) for (size_t i = 0; i < n; i++) dB[i] += CMPLX(-cimag(y[i]), creal(y[i]));
      else for (size_t i = 0; i < n; i++) dB[b * n + i] -= y[i];
    }
    k.lam1 = k.lam2 = lam; k.s = s; k.tq = 1;
    if (!y) st = VEHL_ENOMEM;
    free(y);
    double complex *D = st ? NULL : malloc(nv * sizeof *D);
    if (!st && !D) st = VEHL_ENOMEM;
    if (!st) { memcpy(D, dB, nv * sizeof *D); st = kry_block(&k, D, dB, nb, 0, its); }
    free(D);
  }
  if (!st) memcpy(B, X, nv * sizeof *X);
  if (rres) *rres = k.rres;
  free(X);
  *kp = k; /* band, aggregate allocations */
  kp->pc = pc_state;
  return st;
}
