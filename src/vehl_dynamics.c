/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_dynamics.c: linearised film forces of a converged steady state (paper/MODEL.md s. 8)

Scaled as the steady solver (vehl_solver_impl.h): `pt = p/p_s`, `ht = h/c`, `et = e/c`. The
unsteady arc balance is `r_i + (R_B dth/|u_bar|) d ht_i/dt = 0` (`r_i` the steady arc residual of
vehl_reynolds.h, a flux difference in units of u_bar c, signed with u_bar). For `x = x0 + dx
e^{i Omega t}` on the pressurised arcs I of the steady state (cavitated and supply arcs held at dp
= 0):

    sum_j dr_i/dpt_j dpt_j + sum_j (dr_i/dht_j + s delta_ij) dht_j = 0,   s = i Omega R_B dth/|u_bar|,
    dht = -cos(theta) det_x - sin(theta) det_y + (p_s/c) M(Omega) dpt,

with M(Omega) = L_B(Omega) - L_J(Omega) the film compliance at the shifted frequencies. The dense
complex system on I (LAPACK zgesv, two right-hand sides) gives dpt per unit det; the force on the
journal is `F = -R_B dth p_s sum_i pt_i (cos, sin)(theta_i)`, so `Z_ab = -dF_a/de_b`. At Omega = 0
the damping is `C = Im dZ/dOmega`, from the same LU: `A dX/dOmega = dB/dOmega - (dA/dOmega) X`.
On fine grids (N >= DYN_KRYLOV_MIN) the same systems are solved by GMRES (below).
*/
#include "vehl_dynamics.h"
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <complex.h>
#include <fftw3.h>
#include <lapacke.h>
#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* the film compliance column at Omega: c_j = (1/N) sum_m lambda_m e^{2 pi i m j/N} [m/Pa] */
static int film_column(const vehl_params *P, size_t N, double Omega, double complex *col,
                       double complex *tmp)
{
  const double RJ = P->R_B - P->c;
  const double LrefB = P->n1 == VEHL_N1_PAPER ? 1.0 : P->housing_radius;
  const double LrefJ = P->n1 == VEHL_N1_PAPER ? 1.0 : RJ;
  int st = P->liner_thickness > 0 /* issue 15: liner bonded in a rigid housing */
               ? vehl_operator_eigenvalues_shift_liner(&P->bearing, P->R_B,
                                                       P->R_B + P->liner_thickness, P->omega_B,
                                                       Omega, N, col)
               : vehl_operator_eigenvalues_shift(P->bearing_kernel, &P->bearing, P->R_B,
                                                 P->omega_B, Omega, LrefB, N, col);
  if (st) return st;
  st = vehl_operator_eigenvalues_shift(VEHL_KERNEL_JOURNAL, &P->journal, RJ, P->omega_J, Omega,
                                       LrefJ, N, tmp);
  if (st) return st;
  for (size_t j = 0; j < N; j++) tmp[j] = col[j] - tmp[j];
  fftw_plan pl = fftw_plan_dft_1d((int)N, (fftw_complex *)tmp, (fftw_complex *)col, FFTW_BACKWARD,
                                  FFTW_ESTIMATE);
  if (!pl) VEHL_ERROR("dynamics: FFTW plan failed", VEHL_EFAILED);
  fftw_execute(pl);
  fftw_destroy_plan(pl);
  for (size_t j = 0; j < N; j++) col[j] /= (double)N;
  return VEHL_SUCCESS;
}

/* the pressurised arcs of the steady state (the min-rule set at the converged state) */
static size_t pressurised(const vehl_workspace *w, size_t *idx)
{
  size_t n = 0;
  for (size_t i = 0; i < w->N; i++) {
    int act = i == w->rey.supply ||
              (w->par.cavitation == VEHL_CAV_REYNOLDS && w->x[i] <= w->r[i] / w->d[i]);
    if (!act) idx[n++] = i;
  }
  return n;
}

/* The perturbed system on the arcs idx (n): A (n x n, column-major) and the two right-hand sides
   B (n x 2: per unit det_x, det_y) for the film column `col` and the squeeze factor `s`.
   deriv = 1 assembles the derivative in Omega instead: `col` is then dcol/dOmega, `col0` the
   column at Omega, `s` ds/dOmega (the pressure stencil tq does not depend on Omega). */
static void assemble(const vehl_workspace *w, const size_t *idx, size_t n,
                     const double complex *col, const double complex *col0, double complex s,
                     int deriv, double complex *A, double complex *B)
{
  const size_t N = w->N;
  const double f = w->ps / w->par.c;
  for (size_t ii = 0; ii < n; ii++) {
    const size_t i = idx[ii], ip = (i + 1) % N, im = (i + N - 1) % N;
    double tq[3], Dq[3];
    vehl_reynolds_row(&w->rey, w->h, w->x, i, tq, Dq);
    const double complex Dp = Dq[0], D0 = Dq[1] + (deriv ? 0 : s), Dm = Dq[2];
    for (size_t kk = 0; kk < n; kk++) {
      const size_t k = idx[kk];
      double complex v = f * (Dp * col[(ip + N - k) % N] + D0 * col[(i + N - k) % N] +
                              Dm * col[(im + N - k) % N]);
      if (deriv) v += s * f * col0[(i + N - k) % N];
      else {
        if (k == ip) v += tq[0];
        if (k == i) v += tq[1];
        if (k == im) v += tq[2];
      }
      A[kk * n + ii] = v;
    }
    if (deriv) {
      B[ii] = s * w->cs[i];
      B[n + ii] = s * w->sn[i];
    } else {
      B[ii] = Dp * w->cs[ip] + D0 * w->cs[i] + Dm * w->cs[im];
      B[n + ii] = Dp * w->sn[ip] + D0 * w->sn[i] + Dm * w->sn[im];
    }
  }
}

/* Z_ab = -dF_a/de_b from the scaled pressure responses X (n x 2) */
static void impedance_of(const vehl_workspace *w, const size_t *idx, size_t n,
                         const double complex *X, double complex Z[4])
{
  const double scale = w->ps * w->par.R_B * w->dth / w->par.c;
  for (int b = 0; b < 2; b++) {
    double complex zx = 0, zy = 0;
    for (size_t ii = 0; ii < n; ii++) {
      zx += X[b * n + ii] * w->cs[idx[ii]];
      zy += X[b * n + ii] * w->sn[idx[ii]];
    }
    Z[0 + b] = scale * zx; /* Z_xb */
    Z[2 + b] = scale * zy; /* Z_yb */
  }
}

static int check_state(const vehl_workspace *w, double Omega)
{
  if (!w->planned || w->stats.status != VEHL_SUCCESS || w->stats.iterations == 0)
    VEHL_ERROR("dynamics: the workspace holds no converged steady state (solve it first)",
               VEHL_EINVAL);
  const vehl_params *P = &w->par;
  if (P->mode != VEHL_MODE_EHL || P->cavitation == VEHL_CAV_GUMBEL ||
      P->cavitation == VEHL_CAV_JFO) /* JFO: no linearisation of the film fraction (issue 14) */
    VEHL_ERROR("dynamics: EHL with Reynolds or no cavitation only", VEHL_EINVAL);
  if (!isfinite(Omega))
    VEHL_ERRORF(VEHL_EINVAL, "Omega = %g rad/s: the frequency must be finite", Omega);
  return VEHL_SUCCESS;
}

/* ------------------------------------------------------------------ GMRES (fine grids)
   On fine grids one complex LU of the n pressurised arcs (8/3 n^3 flops) costs several times
   the steady Newton step. There the system is solved by right-preconditioned GMRES: A x costs
   two complex FFTs (the film compliance is circulant) and the 3-point stencils; the
   preconditioner is two-level: the Galerkin aggregate A_c = R A P of DYN_AGG consecutive
   pressurised arcs (R sums, P repeats; assembled from block sums of the compliance column in
   O(n^2 / DYN_AGG)), factorised by one small complex LU, then one damped Jacobi sweep. */
#define DYN_KRYLOV_MIN 512 /* N from which GMRES replaces the dense LU */
#define DYN_AGG 4          /* pressurised arcs per coarse unknown (measured: 2 -> 13 GMRES its
                              per solve, 4 -> 27, 8 -> 60, independent of N) */
#define DYN_M 50           /* GMRES restart length */
#define DYN_RESTARTS 8
#define DYN_RTOL 1e-11     /* relative residual of each solve (round-off stalls near 1e-13) */

typedef struct {
  const vehl_workspace *w;
  const size_t *idx;
  size_t n, N, nc;
  const double complex *lam1, *lam2; /* eigenvalues for the stencil and the squeeze products */
  double complex s;                  /* squeeze factor of the diagonal */
  int tq;                            /* include the pressure stencil (0: the Omega-derivative) */
  double *row;                       /* per row: tq[3], Dq[3] */
  double complex *z, *zh, *t, *M1, *M2, *diag, *Ac, *rc, *V, *u, *wv;
  lapack_int *pivc;
  fftw_plan fw, bw;
} kry;

static void kry_matvec(kry *k, const double complex *x, double complex *y)
{
  const size_t N = k->N, n = k->n;
  const double f = k->w->ps / k->w->par.c;
  memset(k->z, 0, N * sizeof *k->z);
  for (size_t kk = 0; kk < n; kk++) k->z[k->idx[kk]] = x[kk];
  fftw_execute_dft(k->fw, k->z, k->zh);
  for (size_t m = 0; m < N; m++) k->t[m] = k->zh[m] * k->lam1[m];
  fftw_execute_dft(k->bw, k->t, k->M1);
  double complex *M2 = k->M1;
  if (k->lam2 != k->lam1) {
    for (size_t m = 0; m < N; m++) k->t[m] = k->zh[m] * k->lam2[m];
    fftw_execute_dft(k->bw, k->t, k->M2);
    M2 = k->M2;
  }
  for (size_t ii = 0; ii < n; ii++) {
    const size_t i = k->idx[ii], ip = (i + 1) % N, im = (i + N - 1) % N;
    const double *r = k->row + 6 * ii;
    double complex v = f * (r[3] * k->M1[ip] + r[4] * k->M1[i] + r[5] * k->M1[im]) +
                       k->s * f * M2[i];
    if (k->tq) v += r[0] * k->z[ip] + r[1] * k->z[i] + r[2] * k->z[im];
    y[ii] = v;
  }
}

static void kry_precond(kry *k, const double complex *v, double complex *u)
{
  const size_t n = k->n;
  memset(k->rc, 0, k->nc * sizeof *k->rc);
  for (size_t kk = 0; kk < n; kk++) k->rc[kk / DYN_AGG] += v[kk];
  LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)k->nc, 1, k->Ac, (lapack_int)k->nc,
                      k->pivc, k->rc, (lapack_int)k->nc);
  for (size_t kk = 0; kk < n; kk++) u[kk] = k->rc[kk / DYN_AGG];
  kry_matvec(k, u, k->wv);
  for (size_t kk = 0; kk < n; kk++) u[kk] += 0.7 * (v[kk] - k->wv[kk]) * k->diag[kk]; /* diag: the inverse */
}

/* the coarse matrix and the diagonal from the column `col` at the operating frequency */
static int kry_setup(kry *k, const double complex *col)
{
  const size_t N = k->N, n = k->n, nc = k->nc;
  const double f = k->w->ps / k->w->par.c;
  /* colR[N + d] = sum_{r < DYN_AGG} col[d - r], d in (-N, N): no modulo in the loop below */
  double complex *colR = k->V, *colx = k->V + 2 * N;
  for (size_t d = 0; d < N; d++) {
    double complex a = 0;
    for (size_t r = 0; r < DYN_AGG; r++) a += col[(d + N - r) % N];
    colR[d] = colR[N + d] = a;
    colx[d] = colx[N + d] = col[d];
  }
  long *pos = (long *)k->u, *a0 = pos + N; /* position of each arc in idx (-1: none); block starts */
  for (size_t i = 0; i < N; i++) pos[i] = -1;
  for (size_t kk = 0; kk < n; kk++) pos[k->idx[kk]] = (long)kk;
  for (size_t bk = 0; bk < nc; bk++) {
    const size_t k0 = bk * DYN_AGG, k1 = k0 + DYN_AGG < n ? k0 + DYN_AGG : n;
    a0[bk] = k1 - k0 == DYN_AGG && (k->idx[k1 - 1] + N - k->idx[k0]) % N == DYN_AGG - 1
             ? (long)k->idx[k0] : -1; /* consecutive arcs a0 .. a0 + DYN_AGG - 1 */
  }
  memset(k->Ac, 0, nc * nc * sizeof *k->Ac);
  for (size_t ii = 0; ii < n; ii++) {
    const size_t i = k->idx[ii], ip = (i + 1) % N, im = (i + N - 1) % N, bi = ii / DYN_AGG;
    const double *r = k->row + 6 * ii;
    const double complex D0 = r[4] + k->s, Dp = f * r[3], Dc = f * D0, Dm = f * r[5];
    k->diag[ii] = 1 / (r[1] + f * (r[3] * col[1] + D0 * col[0] + r[5] * col[N - 1]));
    double complex *Arow = k->Ac + bi;
    for (size_t bk = 0; bk < nc; bk++) {
      double complex v = 0;
      if (a0[bk] >= 0) {
        const long a = a0[bk];
        v = Dp * colR[(long)N + (long)ip - a] + Dc * colR[(long)N + (long)i - a] +
            Dm * colR[(long)N + (long)im - a];
      } else {
        const size_t k0 = bk * DYN_AGG, k1 = k0 + DYN_AGG < n ? k0 + DYN_AGG : n;
        for (size_t kk = k0; kk < k1; kk++) {
          const long q = (long)k->idx[kk];
          v += Dp * colx[(long)N + (long)ip - q] + Dc * colx[(long)N + (long)i - q] +
               Dm * colx[(long)N + (long)im - q];
        }
      }
      Arow[bk * nc] += v;
    }
    const size_t nb[3] = {ip, i, im};
    for (int t = 0; t < 3; t++)
      if (pos[nb[t]] >= 0) Arow[(size_t)pos[nb[t]] / DYN_AGG * nc] += r[t];
  }
  lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)nc, (lapack_int)nc, k->Ac,
                                   (lapack_int)nc, k->pivc);
  return info == 0 ? VEHL_SUCCESS : VEHL_ESING;
}

/* x = A^{-1} b by GMRES(DYN_M); 0 or VEHL_EMAXITER */
static int kry_solve(kry *k, const double complex *b, double complex *x, size_t *its)
{
  const size_t n = k->n, M = DYN_M;
  double complex H[(DYN_M + 1) * DYN_M], g[DYN_M + 1], sn[DYN_M], y[DYN_M];
  double cs[DYN_M], bn = 0;
  for (size_t i = 0; i < n; i++) bn += creal(b[i] * conj(b[i]));
  bn = sqrt(bn);
  memset(x, 0, n * sizeof *x);
  if (bn == 0) return VEHL_SUCCESS;
  for (int rs = 0; rs < DYN_RESTARTS; rs++) {
    double complex *V0 = k->V;
    kry_matvec(k, x, k->u);
    double beta = 0;
    for (size_t i = 0; i < n; i++) { V0[i] = b[i] - k->u[i]; beta += creal(V0[i] * conj(V0[i])); }
    beta = sqrt(beta);
    if (beta <= DYN_RTOL * bn) return VEHL_SUCCESS;
    for (size_t i = 0; i < n; i++) V0[i] /= beta;
    memset(g, 0, sizeof g);
    g[0] = beta;
    size_t j = 0;
    int done = 0;
    for (; j < M && !done; j++) {
      double complex *Vj = k->V + j * n, *Vn = k->V + (j + 1) * n, *zj = k->V + (M + 1 + j) * n;
      kry_precond(k, Vj, zj); /* flexible: keep each preconditioned vector */
      kry_matvec(k, zj, Vn);
      (*its)++;
      for (size_t i = 0; i <= j; i++) { /* modified Gram-Schmidt */
        const double complex *Vi = k->V + i * n;
        double complex h, mh;
        cblas_zdotc_sub((blasint)n, Vi, 1, Vn, 1, &h);
        H[i * M + j] = h;
        mh = -h;
        cblas_zaxpy((blasint)n, &mh, Vi, 1, Vn, 1);
      }
      const double hn = cblas_dznrm2((blasint)n, Vn, 1);
      H[(j + 1) * M + j] = hn;
      if (hn > 0) cblas_zdscal((blasint)n, 1 / hn, Vn, 1);
      for (size_t i = 0; i < j; i++) { /* the previous rotations */
        const double complex a = H[i * M + j], c = H[(i + 1) * M + j];
        H[i * M + j] = cs[i] * a + sn[i] * c;
        H[(i + 1) * M + j] = -conj(sn[i]) * a + cs[i] * c;
      }
      const double complex a = H[j * M + j], c = H[(j + 1) * M + j];
      const double r = sqrt(creal(a * conj(a)) + creal(c * conj(c))), aa = cabs(a);
      cs[j] = r > 0 ? aa / r : 1;
      sn[j] = r > 0 ? (aa > 0 ? a / aa : 1) * conj(c) / r : 0;
      H[j * M + j] = cs[j] * a + sn[j] * c;
      H[(j + 1) * M + j] = 0;
      g[j + 1] = -conj(sn[j]) * g[j];
      g[j] = cs[j] * g[j];
      done = cabs(g[j + 1]) <= DYN_RTOL * bn;
    }
    for (size_t i = j; i-- > 0;) {
      double complex t = g[i];
      for (size_t q = i + 1; q < j; q++) t -= H[i * M + q] * y[q];
      y[i] = t / H[i * M + i];
    }
    for (size_t i = 0; i < j; i++) cblas_zaxpy((blasint)n, &y[i], k->V + (M + 1 + i) * n, 1, x, 1);
  }
  kry_matvec(k, x, k->u); /* the true residual decides */
  double rr = 0;
  for (size_t i = 0; i < n; i++) rr += creal((b[i] - k->u[i]) * conj(b[i] - k->u[i]));
  return sqrt(rr) <= 10 * DYN_RTOL * bn ? VEHL_SUCCESS : VEHL_EMAXITER;
}

static void kry_free(kry *k)
{
  if (k->fw) fftw_destroy_plan(k->fw);
  if (k->bw) fftw_destroy_plan(k->bw);
  fftw_free(k->z); fftw_free(k->zh); fftw_free(k->t); fftw_free(k->M1); fftw_free(k->M2);
  free(k->row); free(k->diag); free(k->Ac); free(k->rc); free(k->V); free(k->u); free(k->wv);
  free(k->pivc);
}

static int kry_alloc(kry *k, const vehl_workspace *w, const size_t *idx, size_t n)
{
  memset(k, 0, sizeof *k);
  const size_t N = w->N;
  k->w = w; k->idx = idx; k->n = n; k->N = N; k->nc = (n + DYN_AGG - 1) / DYN_AGG;
  k->z = fftw_alloc_complex(N); k->zh = fftw_alloc_complex(N); k->t = fftw_alloc_complex(N);
  k->M1 = fftw_alloc_complex(N); k->M2 = fftw_alloc_complex(N);
  k->row = malloc(6 * n * sizeof *k->row);
  k->diag = malloc(n * sizeof *k->diag);
  k->Ac = malloc(k->nc * k->nc * sizeof *k->Ac);
  k->rc = malloc(k->nc * sizeof *k->rc);
  k->pivc = malloc(k->nc * sizeof *k->pivc);
  k->V = malloc(((2 * DYN_M + 1) * n > 4 * N ? (2 * DYN_M + 1) * n : 4 * N) * sizeof *k->V);
  k->u = malloc((2 * N > n ? 2 * N : n) * sizeof *k->u); /* also the setup's 2N longs */
  k->wv = malloc(n * sizeof *k->wv);
  if (!k->z || !k->zh || !k->t || !k->M1 || !k->M2 || !k->row || !k->diag || !k->Ac || !k->rc ||
      !k->pivc || !k->V || !k->u || !k->wv) { kry_free(k); return VEHL_ENOMEM; }
  k->fw = fftw_plan_dft_1d((int)N, k->z, k->zh, FFTW_FORWARD, FFTW_ESTIMATE);
  k->bw = fftw_plan_dft_1d((int)N, k->t, k->M1, FFTW_BACKWARD, FFTW_ESTIMATE);
  if (!k->fw || !k->bw) { kry_free(k); return VEHL_EFAILED; }
  for (size_t ii = 0; ii < n; ii++)
    vehl_reynolds_row(&w->rey, w->h, w->x, idx[ii], k->row + 6 * ii, k->row + 6 * ii + 3);
  return VEHL_SUCCESS;
}

/* the solves of `respond` by GMRES: X (n x 2) from B; with dX also the Omega-derivative solve
   (dB holds dB/dOmega on entry). lam: eigenvalues at Omega (unnormalised), dlam their
   derivative. Returns 0, or non-zero for the dense fallback. */
static int kry_respond(const vehl_workspace *w, const size_t *idx, size_t n, double complex s,
                       double complex ds, const double complex *col, double complex *lam,
                       double complex *dlam, double complex *B, double complex *dB)
{
  kry k;
  if (kry_alloc(&k, w, idx, n)) return VEHL_ENOMEM;
  const size_t N = w->N;
  for (size_t m = 0; m < N; m++) lam[m] /= (double)N;
  if (dlam) for (size_t m = 0; m < N; m++) dlam[m] /= (double)N;
  k.lam1 = k.lam2 = lam;
  k.s = s;
  k.tq = 1;
  size_t its = 0;
  int st = kry_setup(&k, col);
  double complex *X = malloc(2 * n * sizeof *X);
  if (!X) st = VEHL_ENOMEM;
  for (int b = 0; b < 2 && !st; b++) st = kry_solve(&k, B + b * n, X + b * n, &its);
  if (!st && dB) { /* dB - dA X, dA x = f D circ(dlam) x + ds f circ(lam) x */
    double complex *y = malloc(n * sizeof *y);
    k.lam1 = dlam; k.lam2 = lam; k.s = ds; k.tq = 0;
    for (int b = 0; b < 2 && y; b++) {
      kry_matvec(&k, X + b * n, y);
      for (size_t i = 0; i < n; i++) dB[b * n + i] -= y[i];
    }
    k.lam1 = k.lam2 = lam; k.s = s; k.tq = 1;
    if (!y) st = VEHL_ENOMEM;
    for (int b = 0; b < 2 && !st; b++) {
      memcpy(y, dB + b * n, n * sizeof *y);
      st = kry_solve(&k, y, dB + b * n, &its);
    }
    free(y);
  }
  if (!st) memcpy(B, X, 2 * n * sizeof *X);
  free(X);
  kry_free(&k);
  return st;
}

/* The response at Omega; with dZ != NULL also dZ/dOmega by the same LU (one more pair of
   back-substitutions: A dX = dB - dA X). */
static int respond(vehl_workspace *w, double Omega, double complex Z[4], double complex dZ[4],
                   double complex *dp)
{
  int st = check_state(w, Omega);
  if (st) return st;
  const vehl_params *P = &w->par;
  const size_t N = w->N;
  size_t *idx = malloc(N * sizeof *idx);
  if (!idx) VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
  const size_t n = pressurised(w, idx), nn = n ? n : 1;
  double complex *col = malloc(5 * N * sizeof *col), *A = malloc(nn * nn * sizeof *A);
  double complex *B = malloc(4 * nn * sizeof *B);
  lapack_int *piv = malloc(nn * sizeof *piv);
  if (!col || !A || !B || !piv) {
    free(idx); free(col); free(A); free(B); free(piv);
    VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
  }
  st = film_column(P, N, Omega, col, col + N);
  const double complex s = I * Omega * P->R_B * w->dth / fabs(w->ubar);
  const double dOm = 1e-6 * fmax(fmax(fabs(P->omega_B), fabs(P->omega_J)), 1e-3);
  const double complex ds = I * P->R_B * w->dth / fabs(w->ubar);
  /* fine grids: GMRES (falls back to the dense LU if it does not converge) */
  if (!st && N >= DYN_KRYLOV_MIN && n >= 4 * DYN_AGG && !w->no_krylov) {
    double complex *dlam = NULL;
    int sk = 0;
    if (dZ) { /* dlam/dOmega by a central difference of the eigenvalues */
      dlam = col + 2 * N;
      double complex *lp = col + 4 * N;
      sk = film_column(P, N, Omega + dOm, col + 3 * N, lp);
      if (!sk) sk = film_column(P, N, Omega - dOm, col + 3 * N, dlam);
      if (!sk) for (size_t m = 0; m < N; m++) dlam[m] = (lp[m] - dlam[m]) / (2 * dOm);
    }
    for (size_t ii = 0; ii < n && !sk; ii++) {
      const size_t i = idx[ii], ip = (i + 1) % N, im = (i + N - 1) % N;
      double tq[3], Dq[3];
      vehl_reynolds_row(&w->rey, w->h, w->x, i, tq, Dq);
      B[ii] = Dq[0] * w->cs[ip] + (Dq[1] + s) * w->cs[i] + Dq[2] * w->cs[im];
      B[nn + ii] = Dq[0] * w->sn[ip] + (Dq[1] + s) * w->sn[i] + Dq[2] * w->sn[im];
      B[2 * nn + ii] = ds * w->cs[i];
      B[3 * nn + ii] = ds * w->sn[i];
    }
    if (!sk && !st) sk = kry_respond(w, idx, n, s, ds, col, col + N, dlam, B, dZ ? B + 2 * nn : NULL);
    if (!sk && !st) {
      impedance_of(w, idx, n, B, Z);
      if (dZ) impedance_of(w, idx, n, B + 2 * nn, dZ);
      if (dp) {
        memset(dp, 0, 2 * N * sizeof *dp);
        for (int b = 0; b < 2; b++)
          for (size_t ii = 0; ii < n; ii++) dp[b * N + idx[ii]] = w->ps / P->c * B[b * n + ii];
      }
      free(idx); free(col); free(A); free(B); free(piv);
      return VEHL_SUCCESS;
    }
    if (!st) st = film_column(P, N, Omega, col, col + N); /* the dense fallback */
  }
  if (!st) assemble(w, idx, n, col, NULL, s, 0, A, B);
  lapack_int info = 0;
  if (!st && n) {
    info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, A, (lapack_int)n, piv);
    if (!info) LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 2, A, (lapack_int)n, piv, B,
                              (lapack_int)n);
  }
  if (!st && info != 0)
    VEHL_ERRORF(st = VEHL_ESING, "dynamics: perturbed Reynolds system singular at Omega = %g "
                "rad/s (zgetrf info = %d, %zu pressurised arcs)", Omega, (int)info, n);
  if (!st) impedance_of(w, idx, n, B, Z);
  if (!st && dp) {
    memset(dp, 0, 2 * N * sizeof *dp);
    for (int b = 0; b < 2; b++)
      for (size_t ii = 0; ii < n; ii++) dp[b * N + idx[ii]] = w->ps / P->c * B[b * n + ii];
  }
  if (!st && dZ) {
    /* dcol/dOmega by a central difference of the compliance eigenvalues (no solve): Jhat is
       analytic in the frequency, so the O(dOm^2) truncation is far below round-off */
    double complex *cp = col + 2 * N, *cm = col + 3 * N, *Ad = malloc(nn * nn * sizeof *Ad);
    if (!Ad) st = VEHL_ENOMEM;
    if (!st) st = film_column(P, N, Omega + dOm, cp, cm);
    if (!st) {
      memcpy(col + N, cp, N * sizeof *cp);
      st = film_column(P, N, Omega - dOm, cp, cm);
    }
    if (!st) {
      for (size_t j = 0; j < N; j++) cp[j] = (col[N + j] - cp[j]) / (2 * dOm);
      double complex *Bd = B + 2 * nn;
      assemble(w, idx, n, cp, col, ds, 1, Ad, Bd);
      for (int b = 0; b < 2; b++) /* dB - dA X */
        for (size_t kk = 0; kk < n; kk++) {
          const double complex xk = B[b * n + kk];
          const double complex *a = Ad + kk * n;
          for (size_t ii = 0; ii < n; ii++) Bd[b * n + ii] -= a[ii] * xk;
        }
      if (n) LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 2, A, (lapack_int)n, piv, Bd,
                            (lapack_int)n);
      impedance_of(w, idx, n, Bd, dZ);
    }
    free(Ad);
    if (st == VEHL_ENOMEM) VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
  }
  free(idx); free(col); free(A); free(B); free(piv);
  return st;
}

int vehl_dynamics_impedance(vehl_workspace *w, double Omega, double complex Z[4])
{
  if (!w || !Z) VEHL_ERROR("dynamics: NULL argument", VEHL_EINVAL);
  return respond(w, Omega, Z, NULL, NULL);
}

int vehl_dynamics_response(vehl_workspace *w, double Omega, double complex Z[4],
                           double complex *dp)
{
  if (!w || !Z) VEHL_ERROR("dynamics: NULL argument", VEHL_EINVAL);
  return respond(w, Omega, Z, NULL, dp);
}

int vehl_dynamics_coefficients(vehl_workspace *w, const double *Omega, size_t n,
                               vehl_coefficients *out)
{
  if (!w || (!Omega && n) || (!out && n)) VEHL_ERROR("dynamics: NULL argument", VEHL_EINVAL);
  for (size_t k = 0; k < n; k++) {
    /* C(0) = d Im Z / d Omega at 0 (Z = K + i Omega C, K even in Omega): from the same LU */
    double complex Z[4], dZ[4];
    int st = respond(w, Omega[k], Z, Omega[k] == 0 ? dZ : NULL, NULL);
    if (st) return st;
    out[k].Omega = Omega[k];
    for (int j = 0; j < 4; j++) {
      out[k].K[j] = creal(Z[j]);
      out[k].C[j] = Omega[k] != 0 ? cimag(Z[j]) / Omega[k] : cimag(dZ[j]);
    }
  }
  return VEHL_SUCCESS;
}

int vehl_dynamics_lund(const vehl_coefficients *c, double omega_ref, double m, double *K_eq,
                       double *gamma, double *omega_th)
{
  if (!c || !K_eq || !gamma || !omega_th) VEHL_ERROR("lund: NULL argument", VEHL_EINVAL);
  if (!(m > 0) || !isfinite(m)) VEHL_ERRORF(VEHL_EINVAL, "rotor mass m = %g kg/m: must be > 0", m);
  if (!(omega_ref != 0) || !isfinite(omega_ref))
    VEHL_ERRORF(VEHL_EINVAL, "omega_ref = %g rad/s: must be finite and non-zero", omega_ref);
  const double *K = c->K, *C = c->C;
  const double trC = C[0] + C[3], detC = C[0] * C[3] - C[1] * C[2];
  if (!(trC != 0) || !(detC != 0))
    VEHL_ERROR("lund: the damping matrix is singular", VEHL_ESING);
  const double keq = (K[0] * C[3] + K[3] * C[0] - K[1] * C[2] - K[2] * C[1]) / trC;
  const double w2 = ((keq - K[0]) * (keq - K[3]) - K[1] * K[2]) / detC; /* whirl frequency^2 */
  *K_eq = keq;
  *gamma = w2 > 0 ? sqrt(w2) / fabs(omega_ref) : NAN;
  if (!(w2 > 0)) *omega_th = INFINITY;     /* no whirl at the threshold: stable at any mass */
  else if (!(keq > 0)) *omega_th = 0.0;   /* threshold mass K_eq / nu^2 <= 0: unstable at any */
  else *omega_th = sqrt(keq / m) / *gamma;
  return VEHL_SUCCESS;
}
