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
On fine grids (N >= DYN_KRYLOV_MIN) the same systems are solved by GMRES preconditioned by the
steady Newton system's LU (vehl_dynamics_krylov.c); at Omega = 0, where the pair is real, as one
packed complex right-hand side, with dlambda/dOmega from the differentiated terms. The
compliance's eigenvalues at Omega come from vehl_dynamics_eig.c (a Chebyshev interpolant of the
alias sums; the library's per-mode sums cost more than a Newton step). Small non-zero frequencies
are solved as the increment from Omega = 0 (respond), and refused where round-off would decide
the damping (vehl_dynamics_coefficients).
*/
#include "vehl_dynamics.h"
#include "vehl_dynamics_impl.h"
#include "vehl_error.h"
#include <complex.h>
#include <fftw3.h>
#include <lapacke.h>
#include <cblas.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* the film compliance column at Omega: c_j = (1/N) sum_m lambda_m e^{2 pi i m j/N} [m/Pa] */
static int film_column(const vehl_params *P, size_t N, double Omega, double complex *col,
                       double complex *tmp)
{
  int st = vehl_dyn_film_eigenvalues(P, N, Omega, tmp, col);
  if (st) return st;
  vehl_fftw_plan_lock(); /* the planner is process-wide (vehl_solver_impl.h) */
  fftw_plan pl = fftw_plan_dft_1d((int)N, (fftw_complex *)tmp, (fftw_complex *)col, FFTW_BACKWARD,
                                  FFTW_ESTIMATE);
  vehl_fftw_plan_unlock();
  if (!pl) VEHL_ERROR("dynamics: FFTW plan failed", VEHL_EFAILED);
  fftw_execute(pl);
  vehl_fftw_plan_lock();
  fftw_destroy_plan(pl);
  vehl_fftw_plan_unlock();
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

/* a frequency sweep's last GMRES responses (vehl_dynamics_coefficients): the start of the next
   frequency's solve, extrapolated linearly from the last two (n: their pressurised arcs) */
typedef struct {
  double complex *X[2]; /* 2 N each: the responses at Om[0] (the last), Om[1] */
  double complex *mem;  /* their storage */
  double Om[2];
  size_t n, have;
  double *base; /* 2 N: the responses at Omega = 0 (small frequencies' base, respond), or NULL */
  size_t nbase; /* its pressurised arcs (0: not computed yet) */
} sweep;

#define DYN_INCR 0.05 /* |Omega| / omega_eff below which the response is solved for as the increment
                         from Omega = 0 (below) */
#define DYN_CTOL 4.0 /* |Omega| / omega_eff below which a direct solve's tolerance is tightened
                        by |Omega| / (DYN_CTOL omega_eff) (respond) */
#define DYN_RTOL_MIN 1e-12 /* ... but not below this (the products' round-off floor) */
#define DYN_DAMPING_MIN 1e-8 /* the least share of |Z| the damping term Omega C must hold at a
                               non-zero frequency (round-off leaves C about 1e-17 / share: 1e-9) */
#define DYN_KRYLOV_MIN 128 /* N from which GMRES (vehl_dynamics_krylov.c) replaces the dense LU
                              (512 until session 6: at N = 256 the complex LU of its ~150 arcs took
                              1.1 ms a frequency, GMRES 0.13-0.18 ms; at 128 0.15 -> 0.07 ms; below
                              128 the eigenvalues are the library's per-mode sums) */
#define DYN_DENSE_FALLBACK_MAX 4096 /* pressurised arcs up to which a GMRES that did not converge
                                       falls back to the dense LU (0.27 GB, about 5 s) */

/* a sweep's Omega = 0 responses X (n x 2, real there) become the base of its small frequencies */
static void keep_base(sweep *sw, double Omega, const double complex *X, size_t n)
{
  if (!sw || !sw->base || Omega != 0) return;
  for (size_t i = 0; i < 2 * n; i++) sw->base[i] = creal(X[i]);
  sw->nbase = n;
}

/* Rigid bodies (no compliance at any frequency): A(Omega) = T, the steady pressure stencil,
   real and tridiagonal (vehl_tri.c); B(Omega) = B_D + s (cos, sin), so X = T^{-1} B_D + s
   T^{-1} (cos, sin) from one real factorisation and four real columns: exact to round-off at
   every frequency (C = Im Z / Omega without cancellation, no small-frequency increment), and
   dX/dOmega = ds T^{-1} (cos, sin). O(n), where GMRES on the rigid system used to need the dense
   steady LU as its preconditioner (found session 8). */
static int rigid_respond(vehl_workspace *w, const size_t *idx, size_t n, double Omega,
                         double complex Z[4], double complex dZ[4], double complex *dp,
                         size_t *its, sweep *sw)
{
  const size_t N = w->N, nn = n ? n : 1;
  const vehl_params *P = &w->par;
  double *tq = malloc(3 * nn * sizeof *tq), *R = malloc(4 * nn * sizeof *R);
  double complex *X = malloc(2 * nn * sizeof *X);
  vehl_tri *t = calloc(1, sizeof *t);
  int st = tq && R && X && t ? VEHL_SUCCESS : VEHL_ENOMEM;
  for (size_t ii = 0; ii < n && !st; ii++) {
    const size_t i = idx[ii], ip = (i + 1) % N, im = (i + N - 1) % N;
    double Dq[3];
    vehl_reynolds_row(&w->rey, w->h, w->x, i, tq + 3 * ii, Dq);
    R[ii] = Dq[0] * w->cs[ip] + Dq[1] * w->cs[i] + Dq[2] * w->cs[im];
    R[n + ii] = Dq[0] * w->sn[ip] + Dq[1] * w->sn[i] + Dq[2] * w->sn[im];
    R[2 * n + ii] = w->cs[i];
    R[3 * n + ii] = w->sn[i];
  }
  if (!st) st = vehl_tri_factor(t, N, w->rey.supply, idx, n, tq);
  if (!st) {
    vehl_tri_solve(t, R, 4, n);
    const double complex s = I * Omega * P->R_B * w->dth / fabs(w->ubar);
    const double complex ds = I * P->R_B * w->dth / fabs(w->ubar);
    for (int b = 0; b < 2; b++)
      for (size_t ii = 0; ii < n; ii++) X[b * n + ii] = R[b * n + ii] + s * R[(2 + b) * n + ii];
    keep_base(sw, Omega, X, n);
    impedance_of(w, idx, n, X, Z);
    if (dp) {
      memset(dp, 0, 2 * N * sizeof *dp);
      for (int b = 0; b < 2; b++)
        for (size_t ii = 0; ii < n; ii++) dp[b * N + idx[ii]] = w->ps / P->c * X[b * n + ii];
    }
    if (dZ) {
      for (int b = 0; b < 2; b++)
        for (size_t ii = 0; ii < n; ii++) X[b * n + ii] = ds * R[(2 + b) * n + ii];
      impedance_of(w, idx, n, X, dZ);
    }
    if (its) *its = 0;
    if (sw) sw->have = 0;
  }
  free(tq); free(R); free(X); vehl_tri_free(t);
  if (st == VEHL_ENOMEM) VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
  return st;
}

/* The response at Omega; with dZ != NULL also dZ/dOmega by the same LU (one more pair of
   back-substitutions: A dX = dB - dA X).
   Small frequencies (0 < |Omega| < DYN_INCR omega_eff, omega_eff = 2 |u_bar| / R_B): the damping
   C = Im Z / Omega is a part of Z of order Omega / omega_eff, and a GMRES solve to the relative
   residual rtol leaves it an error of about rtol omega_eff / Omega (SS N = 1024, Omega = 1e-6
   rad/s: 1.8e-6 of max |C| against C(0)). There the response is solved for as the increment
   from the real responses X_0 at Omega = 0: A(Omega) dX = B(Omega) - A(Omega) X_0, X = X_0 + dX,
   whose right-hand side is itself of order Omega, so the solve's relative error stays rtol of
   the damping part (the same: 2e-11); the dense LU likewise (its round-off then scales with the
   increment too). X_0 is one more (packed, real) solve, kept across a sweep. */
static int respond(vehl_workspace *w, double Omega, double complex Z[4], double complex dZ[4],
                   double complex *dp, size_t *its, sweep *sw)
{
  int st = check_state(w, Omega);
  if (st) return st;
  const vehl_params *P = &w->par;
  const size_t N = w->N;
  size_t *idx = malloc(N * sizeof *idx);
  if (!idx) VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
  const size_t n = pressurised(w, idx), nn = n ? n : 1;
  if (vehl_operator_is_zero(w->opM) && !w->no_krylov) { /* rigid bodies: tridiagonal, exact */
    st = rigid_respond(w, idx, n, Omega, Z, dZ, dp, its, sw);
    free(idx);
    return st;
  }
  const double weff = 2 * fabs(w->ubar) / P->R_B;
  double *Xb = NULL; /* the base of a small frequency (2 n, real), owned here or by the sweep */
  if (Omega != 0 && n && !(fabs(Omega) >= DYN_INCR * weff)) {
    if (sw && sw->base && sw->nbase == n) Xb = sw->base;
    else {
      double complex *d0 = malloc(2 * N * sizeof *d0), Z0[4];
      Xb = sw && sw->base ? sw->base : malloc(2 * N * sizeof *Xb);
      st = d0 && Xb ? respond(w, 0.0, Z0, NULL, d0, NULL, NULL) : VEHL_ENOMEM;
      for (int b = 0; b < 2 && !st; b++)
        for (size_t ii = 0; ii < n; ii++) Xb[b * n + ii] = creal(d0[b * N + idx[ii]]) * P->c / w->ps;
      free(d0);
      if (sw && sw->base) sw->nbase = st ? 0 : n;
      if (st) {
        if (!(sw && Xb == sw->base)) free(Xb);
        free(idx);
        if (st == VEHL_ENOMEM) VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
        return st;
      }
    }
  }
  const int own_base = Xb && !(sw && Xb == sw->base);
  /* fine grids: GMRES (falls back to the dense LU if it does not converge); the dense matrix A
     only when it is needed (a 6 MB allocation at N = 1024 that GMRES never touches) */
  const int kry = N >= DYN_KRYLOV_MIN && n >= 16 && !w->no_krylov;
  double complex *col = malloc(5 * N * sizeof *col), *A = kry ? NULL : malloc(nn * nn * sizeof *A);
  double complex *B = malloc(4 * nn * sizeof *B);
  lapack_int *piv = malloc(nn * sizeof *piv);
  if (!col || (!kry && !A) || !B || !piv) {
    free(idx); free(col); free(A); free(B); free(piv);
    if (own_base) free(Xb);
    VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
  }
  /* GMRES needs the eigenvalues only (col + N), the dense solve the column */
  st = kry ? vehl_dyn_film_eigenvalues_kept(&w->dyneig, P, N, Omega, col + N, col)
           : film_column(P, N, Omega, col, col + N);
  const double complex s = I * Omega * P->R_B * w->dth / fabs(w->ubar);
  const double dOm = 1e-6 * fmax(fmax(fabs(P->omega_B), fabs(P->omega_J)), 1e-3);
  const double complex ds = I * P->R_B * w->dth / fabs(w->ubar);
  if (!st && kry) {
    double complex *dlam = NULL;
    int sk = 0;
    if (dZ) { /* dlam/dOmega: differentiated terms, or a central difference of the values */
      dlam = col + 2 * N;
      double complex *lp = col + 4 * N;
      int done = 0;
      sk = vehl_dyn_film_deigenvalues_kept(&w->dyneig, P, N, Omega, dlam, col + 3 * N, &done);
      if (!sk && !done) sk = vehl_dyn_film_eigenvalues(P, N, Omega + dOm, lp, col + 3 * N);
      if (!sk && !done) sk = vehl_dyn_film_eigenvalues(P, N, Omega - dOm, dlam, col + 3 * N);
      if (!sk && !done) for (size_t m = 0; m < N; m++) dlam[m] = (lp[m] - dlam[m]) / (2 * dOm);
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
    size_t kits = 0;
    double complex *X0 = NULL;
    /* Omega = 0: A(0) and B are real, dA/dOmega and dB/dOmega imaginary (lambda_{-m} =
       conj(lambda_m), s = 0), so each pair of real solves packs into one complex right-hand side
       (B_x + i B_y; the derivative's as vehl_dyn_krylov says): one GMRES space instead of a
       block of two (HS, N = 1024: 14 -> 7 iterations) */
    int pack = Omega == 0 && !sk;
    if (pack) { /* the symmetry checked, not assumed (a real kernel has it to round-off) */
      const double complex *lam = col + N;
      double lm = 0, asym = 0;
      for (size_t m = 0; m < N; m++) {
        lm = fmax(lm, cabs(lam[m]));
        asym = fmax(asym, cabs(lam[m] - conj(lam[(N - m) % N])));
      }
      pack = asym <= 1e-13 * lm;
    }
    if (pack) {
      for (size_t ii = 0; ii < n; ii++) {
        B[ii] = CMPLX(creal(B[ii]), creal(B[nn + ii]));
        B[2 * nn + ii] = CMPLX(cimag(B[2 * nn + ii]), cimag(B[3 * nn + ii])); /* ds imaginary */
      }
      memcpy(B + nn, B + 2 * nn, n * sizeof *B); /* the packed derivative next to B */
    }
    if (sw && sw->n != n) sw->have = 0; /* another pressurised set: no start */
    if (!sk && sw && sw->X[0] && sw->have && !pack && !Xb) {
      X0 = col + 3 * N; /* 2 N (free after the derivative's eigenvalues) */
      const double t = sw->have > 1 ? (Omega - sw->Om[0]) / (sw->Om[0] - sw->Om[1]) : 0;
      for (size_t i = 0; i < 2 * n; i++)
        X0[i] = sw->X[0][i] + (t != 0 ? t * (sw->X[0][i] - sw->X[1][i]) : 0);
    }
    double rr = 0;
    /* the damping's share of Z is about |Omega| / omega_eff: a direct solve (no base) below
       DYN_CTOL omega_eff stops at rtol |Omega| / (DYN_CTOL omega_eff) (floored at DYN_RTOL_MIN),
       so that C keeps the solve's relative error rtol (measured before, SS N = 256, rtol 1e-6:
       |dC| / max |C| = 115 rtol at Omega = 0.05 omega_eff, 8 rtol at 0.5 omega_eff, HS) */
    double rtol = vehl_dyn_rtol(w);
    if (!Xb && Omega != 0 && fabs(Omega) < DYN_CTOL * weff)
      rtol = fmax(rtol * fabs(Omega) / (DYN_CTOL * weff), fmin(rtol, DYN_RTOL_MIN));
    if (!sk) sk = vehl_dyn_krylov(w, idx, n, pack ? 1 : 2, s, ds, col + N, dlam, B,
                                  dZ ? B + (pack ? nn : 2 * nn) : NULL, X0, Xb, rtol, &kits, &rr);
    if (pack && !sk) { /* unpack: X_b = Re, Im of B; dX_b = i Re, i Im of the derivative's */
      for (size_t ii = n; ii-- > 0;) {
        const double complex x = B[ii], d = B[nn + ii];
        B[ii] = creal(x); B[nn + ii] = cimag(x);
        B[2 * nn + ii] = CMPLX(0, creal(d)); B[3 * nn + ii] = CMPLX(0, cimag(d));
      }
    }
    if (its) *its = kits;
    if (!sk) w->dyn_rres = fmax(w->dyn_rres, rr);
    if (sw && sw->X[0]) {
      if (!sk) { /* the responses at Omega become the last */
        double complex *t = sw->X[1];
        sw->X[1] = sw->X[0];
        sw->X[0] = t;
        memcpy(t, B, 2 * n * sizeof *t);
        sw->Om[1] = sw->Om[0];
        sw->Om[0] = Omega;
        sw->have = sw->n == n && sw->have ? 2 : 1;
        if (sw->have == 2 && !(sw->Om[0] != sw->Om[1])) sw->have = 1;
        sw->n = n;
      } else sw->have = 0;
    }
    if (!sk) {
      keep_base(sw, Omega, B, n);
      impedance_of(w, idx, n, B, Z);
      if (dZ) impedance_of(w, idx, n, B + 2 * nn, dZ);
      if (dp) {
        memset(dp, 0, 2 * N * sizeof *dp);
        for (int b = 0; b < 2; b++)
          for (size_t ii = 0; ii < n; ii++) dp[b * N + idx[ii]] = w->ps / P->c * B[b * n + ii];
      }
      free(idx); free(col); free(A); free(B); free(piv);
      if (own_base) free(Xb);
      return VEHL_SUCCESS;
    }
    if (sk == VEHL_ENOMEM) st = sk;
    else if (n > DYN_DENSE_FALLBACK_MAX) /* n^2 complex: 0.27 GB at the cap, O(n^3) time */
      vehl_errorf(__FILE__, __LINE__, st = VEHL_EMAXITER, "dynamics: GMRES did not converge at "
                  "Omega = %g rad/s (N = %zu, %zu pressurised arcs; relative residual %.2e after "
                  "%zu iterations, tolerance %g) and the dense fallback is limited to %d arcs",
                  Omega, N, n, rr, kits, rtol, DYN_DENSE_FALLBACK_MAX);
    else st = film_column(P, N, Omega, col, col + N); /* the dense fallback */
    if (!st && !(A = malloc(nn * nn * sizeof *A))) st = VEHL_ENOMEM;
  }
  if (!st) assemble(w, idx, n, col, NULL, s, 0, A, B);
  if (!st && Xb) /* the increment's right-hand side, B - A(Omega) X_0 */
    for (int b = 0; b < 2; b++)
      for (size_t kk = 0; kk < n; kk++) {
        const double xk = Xb[b * n + kk];
        const double complex *a = A + kk * n;
        for (size_t ii = 0; ii < n; ii++) B[b * n + ii] -= a[ii] * xk;
      }
  lapack_int info = 0;
  if (!st && n) {
    info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, A, (lapack_int)n, piv);
    if (!info) LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 2, A, (lapack_int)n, piv, B,
                              (lapack_int)n);
  }
  if (!st && info != 0)
    vehl_errorf(__FILE__, __LINE__, st = VEHL_ESING, "dynamics: perturbed Reynolds system "
                "singular at Omega = %g rad/s (zgetrf info = %d, %zu pressurised arcs)", Omega,
                (int)info, n);
  if (!st && Xb) for (size_t i = 0; i < 2 * n; i++) B[i] += Xb[i];
  if (!st) keep_base(sw, Omega, B, n);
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
  }
  free(idx); free(col); free(A); free(B); free(piv);
  if (own_base) free(Xb);
  if (st == VEHL_ENOMEM) VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
  return st;
}

int vehl_dynamics_impedance(vehl_workspace *w, double Omega, double complex Z[4])
{
  if (!w || !Z) VEHL_ERROR("dynamics: NULL argument", VEHL_EINVAL);
  w->dyn_rres = 0;
  return respond(w, Omega, Z, NULL, NULL, NULL, NULL);
}

int vehl_dyn_impedance_its(vehl_workspace *w, double Omega, double complex Z[4], size_t *its)
{
  if (!w || !Z || !its) VEHL_ERROR("dynamics: NULL argument", VEHL_EINVAL);
  *its = 0;
  w->dyn_rres = 0;
  return respond(w, Omega, Z, NULL, NULL, its, NULL);
}

int vehl_dynamics_response(vehl_workspace *w, double Omega, double complex Z[4],
                           double complex *dp)
{
  if (!w || !Z) VEHL_ERROR("dynamics: NULL argument", VEHL_EINVAL);
  w->dyn_rres = 0;
  return respond(w, Omega, Z, NULL, dp, NULL, NULL);
}

int vehl_dynamics_coefficients(vehl_workspace *w, const double *Omega, size_t n,
                               vehl_coefficients *out)
{
  if (!w || (!Omega && n) || (!out && n)) VEHL_ERROR("dynamics: NULL argument", VEHL_EINVAL);
  w->dyn_rres = 0;
  /* GMRES grids: each frequency's solve starts from the responses extrapolated from the last two
     (the same tolerance on the true residual decides) */
  sweep sw = {{NULL, NULL}, NULL, {0, 0}, 0, 0, NULL, 0};
  if (n > 1 && w->N >= DYN_KRYLOV_MIN) {
    sw.X[0] = sw.mem = malloc(4 * w->N * sizeof *sw.mem);
    sw.X[1] = sw.mem ? sw.mem + 2 * w->N : NULL;
  }
  if (n > 1) sw.base = malloc(2 * w->N * sizeof *sw.base); /* NULL: each small frequency its own */
  /* rigid bodies: Z = K + i Omega C exactly (the squeeze term is the only Omega), and the direct
     solve gives C itself as dZ/dOmega at every frequency: no share of Z to lose to round-off (a
     rigid bearing at Omega = 1e-12 rad/s was refused as "round-off decides C"; audit, session 9) */
  const int rigid = vehl_operator_is_zero(w->opM) && !w->no_krylov;
  for (size_t k = 0; k < n; k++) {
    /* C(0) = d Im Z / d Omega at 0 (Z = K + i Omega C, K even in Omega): from the same LU */
    double complex Z[4], dZ[4];
    const int want_dz = Omega[k] == 0 || rigid;
    int st = respond(w, Omega[k], Z, want_dz ? dZ : NULL, NULL, NULL,
                     sw.X[0] || sw.base ? &sw : NULL);
    if (st) { free(sw.mem); free(sw.base); return st; }
    /* C = Im Z / Omega rests on the digits of Z its damping part occupies: below DYN_DAMPING_MIN
       of |Z| round-off decides it (Fig. 8's SS point: C within 4e-5 of C(0) at Omega = 1e-12
       rad/s, where that part is 3e-13 of |Z|; 0 at 1e-300), so such a frequency is refused and
       Omega = 0 (the limit C(0) by the derivative) offered */
    if (Omega[k] != 0 && !rigid) {
      double zi = 0, zm = 0;
      for (int j = 0; j < 4; j++) { zi = fmax(zi, fabs(cimag(Z[j]))); zm = fmax(zm, cabs(Z[j])); }
      if (!(zi > DYN_DAMPING_MIN * zm)) {
        free(sw.mem); free(sw.base);
        const double weff = 2 * fabs(w->ubar) / w->par.R_B;
        if (fabs(Omega[k]) < weff)
          VEHL_ERRORF(VEHL_EINVAL, "dynamics: Omega = %g rad/s is too small for the damping: Im Z "
                      "is %.1e of |Z|, and C = Im Z / Omega needs at least %g of it (below, "
                      "round-off decides C); Omega = 0 gives the limit C(0)", Omega[k],
                      zm > 0 ? zi / zm : 0, DYN_DAMPING_MIN);
        /* high frequencies: the film in series with the glassy solids is a spring */
        VEHL_ERRORF(VEHL_EINVAL, "dynamics: at Omega = %g rad/s the damping is lost to round-off: "
                    "Im Z is %.1e of |Z|, and C = Im Z / Omega needs at least %g of it (the film "
                    "in series with the solids is a spring there); give a lower frequency",
                    Omega[k], zm > 0 ? zi / zm : 0, DYN_DAMPING_MIN);
      }
    }
    out[k].Omega = Omega[k];
    for (int j = 0; j < 4; j++) {
      out[k].K[j] = creal(Z[j]);
      out[k].C[j] = Omega[k] != 0 && !rigid ? cimag(Z[j]) / Omega[k] : cimag(dZ[j]);
    }
  }
  free(sw.mem); free(sw.base);
  return VEHL_SUCCESS;
}

double vehl_dynamics_residual(const vehl_workspace *w) { return w ? w->dyn_rres : NAN; }

int vehl_dynamics_set_tolerance(vehl_workspace *w, double rtol)
{
  if (!w) VEHL_ERROR("dynamics: NULL workspace", VEHL_EINVAL);
  if (!(rtol >= 1e-12 && rtol <= 1e-3))
    VEHL_ERRORF(VEHL_EINVAL, "dynamics tolerance rtol = %g: must be in [1e-12, 1e-3]", rtol);
  w->dyn_rtol = rtol;
  return VEHL_SUCCESS;
}

/* Lund's two conditions on one set of coefficients: K_eq and the whirl frequency squared nu^2
   (its sign decides whether a whirl solution exists) */
static int lund_terms(const vehl_coefficients *c, double *keq, double *w2)
{
  const double *K = c->K, *C = c->C;
  const double trC = C[0] + C[3], detC = C[0] * C[3] - C[1] * C[2];
  if (!(trC != 0) || !(detC != 0) || !isfinite(trC) || !isfinite(detC))
    VEHL_ERRORF(VEHL_ESING, "lund: the damping matrix at Omega = %g rad/s is singular (tr C = %g, "
                "det C = %g N^2 s^2/m^4)", c->Omega, trC, detC);
  *keq = (K[0] * C[3] + K[3] * C[0] - K[1] * C[2] - K[2] * C[1]) / trC;
  *w2 = ((*keq - K[0]) * (*keq - K[3]) - K[1] * K[2]) / detC;
  return VEHL_SUCCESS;
}

int vehl_dynamics_lund(const vehl_coefficients *c, double omega_ref, double m, double *K_eq,
                       double *gamma, double *omega_th)
{
  if (!c || !K_eq || !gamma || !omega_th) VEHL_ERROR("lund: NULL argument", VEHL_EINVAL);
  if (!(m > 0) || !isfinite(m)) VEHL_ERRORF(VEHL_EINVAL, "rotor mass m = %g kg/m: must be > 0", m);
  if (!(omega_ref != 0) || !isfinite(omega_ref))
    VEHL_ERRORF(VEHL_EINVAL, "omega_ref = %g rad/s: must be finite and non-zero", omega_ref);
  double keq, w2;
  int st = lund_terms(c, &keq, &w2);
  if (st) return st;
  *K_eq = keq;
  *gamma = w2 > 0 ? sqrt(w2) / fabs(omega_ref) : NAN;
  if (!(w2 > 0)) *omega_th = INFINITY;     /* no whirl at the threshold: stable at any mass */
  else if (!(keq > 0)) *omega_th = 0.0;   /* threshold mass K_eq / nu^2 <= 0: unstable at any */
  else *omega_th = sqrt(keq / m) / *gamma;
  return VEHL_SUCCESS;
}

/* ------------------------------------------------- Lund's threshold at its own whirl frequency */

#define WHIRL_SCAN 16      /* intervals of the scan of [0, Omega_hi], at least */
#define WHIRL_SCAN_MAX 256 /* and at most (a step of 1/(4 tau_max) asks for more) */
/* Brent's method (Brent 1973, ch. 4: the algorithm "zero", bisection safeguarding inverse
   quadratic interpolation) on [a, b] with f(a) = fa, f(b) = fb of opposite signs (or one zero),
   until the bracket is narrower than epsabs + epsrel min(|lo|, |hi|) (GSL's
   gsl_root_test_interval). Not GSL's solver: that one re-evaluates both known ends (two more
   frequency solves per whirl root, two more steady solves and whirl searches per threshold
   speed) and reports a bad bracket or a non-finite value only through GSL's process-wide error
   handler, which the library must then switch off and back, a race between threads (found
   session 8). f returns 0 and sets *fail on a failed evaluation: the search stops at once.
   The final bracket [*lo, *hi] with f there into *flo, *fhi; returns the iterations, or -1 if
   maxit were not enough. */
int vehl_dyn_brent(vehl_dyn_brent_fn *f, void *ctx, int *fail, double a, double b, double fa,
                   double fb, double epsabs, double epsrel, int maxit, double *lo, double *hi,
                   double *flo, double *fhi)
{
  double c = a, fc = fa, e = b - a, d = e;
  int it = 0;
  for (;;) {
    if (fabs(fc) < fabs(fb)) { a = b; b = c; c = a; fa = fb; fb = fc; fc = fa; }
    const double l = fmin(b, c), h = fmax(b, c);
    const double want = epsabs + epsrel * fmin(fabs(l), fabs(h));
    if (fb == 0 || h - l < want) { /* b, the better end, and c bracket the root */
      *lo = fb == 0 ? b : l; *hi = fb == 0 ? b : h;
      *flo = fb == 0 ? fb : (l == b ? fb : fc); *fhi = fb == 0 ? fb : (h == b ? fb : fc);
      return it;
    }
    if (it >= maxit || *fail) {
      *lo = l; *hi = h; *flo = l == b ? fb : fc; *fhi = h == b ? fb : fc;
      return -1;
    }
    const double tol = 2 * DBL_EPSILON * fabs(b) + 0.25 * want, m = 0.5 * (c - b);
    if (fabs(e) < tol || fabs(fa) <= fabs(fb)) { e = m; d = e; } /* bisection */
    else {
      double p, q, r, s0 = fb / fa;
      if (a == c) { p = 2 * m * s0; q = 1 - s0; } /* secant */
      else { /* inverse quadratic interpolation */
        q = fa / fc; r = fb / fc;
        p = s0 * (2 * m * q * (q - r) - (b - a) * (r - 1));
        q = (q - 1) * (r - 1) * (s0 - 1);
      }
      if (p > 0) q = -q; else p = -p;
      s0 = e; e = d;
      if (2 * p < 3 * m * q - fabs(tol * q) && p < fabs(0.5 * s0 * q)) d = p / q;
      else { e = m; d = e; }
    }
    a = b; fa = fb;
    b += fabs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b, ctx, fail);
    it++;
    if (*fail) { *lo = fmin(a, b); *hi = fmax(a, b); *flo = *fhi = 0; return -1; }
    if ((fb > 0) == (fc > 0) && fb != 0) { c = a; fc = fa; e = b - a; d = e; }
  }
}

#define WHIRL_RTOL 1e-10 /* Brent's bracket: |dOmega| <= WHIRL_RTOL Omega + 1e-12 Omega_hi */
#define WHIRL_MAXIT 100
#define WHIRL_EXTEND 4   /* doublings of the scan's range while the whirl frequency is above it */
#define WHIRL_DEFECT 1e-6 /* a root: |nu(root) - root| below this share of it (else a pole) */

typedef struct {
  vehl_workspace *w;
  int st;           /* the first failure of an evaluation */
  size_t nev;       /* frequency solves */
  double rres;      /* the largest GMRES residual of them */
} whirl_ctx;

/* g(Omega) = nu^2(K(Omega), C(Omega)) - Omega^2 [rad^2/s^2], the coefficients into c */
static int whirl_g(whirl_ctx *x, double Om, vehl_coefficients *c, double *g, double *keq)
{
  int st = vehl_dynamics_coefficients(x->w, &Om, 1, c);
  x->nev++;
  x->rres = fmax(x->rres, vehl_dynamics_residual(x->w));
  double w2 = NAN;
  if (!st) st = lund_terms(c, keq, &w2);
  *g = w2 - Om * Om;
  return st;
}

static double whirl_f(double Om, void *p, int *fail)
{
  whirl_ctx *x = p;
  vehl_coefficients c;
  double g, keq;
  const int st = whirl_g(x, Om, &c, &g, &keq);
  if (st && !x->st) x->st = st;
  if (st) *fail = 1;
  return st ? 0 : g;
}

int vehl_dynamics_whirl(vehl_workspace *w, double omega_ref, double Omega_hi, vehl_whirl *roots,
                        size_t max_roots, size_t *nroots, vehl_whirl_scan *scan)
{
  if (!w || !nroots || (!roots && max_roots)) VEHL_ERROR("whirl: NULL argument", VEHL_EINVAL);
  if (!(omega_ref != 0) || !isfinite(omega_ref))
    VEHL_ERRORF(VEHL_EINVAL, "whirl: omega_ref = %g rad/s: must be finite and non-zero", omega_ref);
  if (!(Omega_hi >= 0) || !isfinite(Omega_hi))
    VEHL_ERRORF(VEHL_EINVAL, "whirl: Omega_hi = %g rad/s: must be finite and >= 0 (0: the default)",
                Omega_hi);
  *nroots = 0;
  whirl_ctx x = {w, 0, 0, 0};
  vehl_coefficients c0;
  double g0, k0;
  int st = whirl_g(&x, 0.0, &c0, &g0, &k0);
  if (st) return st;
  if (Omega_hi == 0) /* twice the largest of the speeds and the whirl frequency at Omega = 0 */
    Omega_hi = 2 * fmax(fmax(fabs(w->par.omega_J), fabs(w->par.omega_B)), g0 > 0 ? sqrt(g0) : 0);
  if (!(Omega_hi > 0))
    VEHL_ERROR("whirl: no scale for the scan (both speeds 0 and no whirl at Omega = 0): give "
               "Omega_hi", VEHL_EINVAL);
  /* the step: a Prony term's compliance 1/(1 + i nu tau) turns over a frequency band of about
     1/tau, which the scan samples at 4 points at least */
  double tmax = 0;
  const vehl_material *ms[2] = {&w->par.bearing, &w->par.journal};
  for (int b = 0; b < 2; b++)
    if (ms[b]->kind == VEHL_VISCOELASTIC)
      for (size_t k = 0; k < ms[b]->nterms; k++) tmax = fmax(tmax, ms[b]->tau[k]);
  const double want = ceil(4 * Omega_hi * tmax);
  const int ns = want > WHIRL_SCAN_MAX ? WHIRL_SCAN_MAX
                 : want > WHIRL_SCAN  ? (int)want
                                      : WHIRL_SCAN;
  double *Om = malloc(ns * (2 * sizeof(double) + sizeof(vehl_coefficients))), *gs = Om + ns;
  vehl_coefficients *cs = (vehl_coefficients *)(gs + ns);
  if (!Om) VEHL_ERROR("whirl: out of memory", VEHL_ENOMEM);
  size_t nr = 0, npts = 1, npoles = 0;
  double a = 0, ga = g0, lo_seg = 0, hi_seg = Omega_hi;
  /* segments [0, H], then [H, 2H], [2H, 4H], ... while g > 0 at the end: the whirl frequency is
     above the range (a root beyond it, not "stable"), up to WHIRL_EXTEND doublings */
  for (int seg = 0; !st; seg++) {
    /* the segment as one sweep (each frequency started from the last one's responses) */
    for (int j = 0; j < ns; j++) Om[j] = lo_seg + (hi_seg - lo_seg) * (j + 1) / ns;
    st = vehl_dynamics_coefficients(w, Om, (size_t)ns, cs);
    x.nev += (size_t)ns;
    npts += (size_t)ns;
    x.rres = fmax(x.rres, vehl_dynamics_residual(w));
    for (int j = 0; j < ns && !st; j++) {
      double kb, w2;
      st = lund_terms(&cs[j], &kb, &w2);
      gs[j] = w2 - Om[j] * Om[j];
    }
    for (int j = 1; j <= ns && !st; j++) {
      const double b = Om[j - 1], gb = gs[j - 1];
      double root = NAN;
      if (ga == 0 && a == 0) root = 0; /* g(0) = 0: whirl at zero frequency */
      else if (gb == 0) root = b;
      else if ((ga < 0) != (gb < 0) && ga != 0) { /* a sign change: Brent on [a, b] */
        int fail = 0;
        double lo, hi, flo, fhi;
        const int it = vehl_dyn_brent(whirl_f, &x, &fail, a, b, ga, gb, 1e-12 * Omega_hi,
                                      WHIRL_RTOL,
                             WHIRL_MAXIT, &lo, &hi, &flo, &fhi);
        if (it < 0) {
          st = x.st ? x.st : VEHL_EMAXITER;
          if (!x.st)
            vehl_errorf(__FILE__, __LINE__, st, "whirl: Brent's method stopped after %d "
                        "iterations with the root in [%.10g, %.10g] rad/s (width %.2g, wanted "
                        "%.2g)", WHIRL_MAXIT, lo, hi, hi - lo,
                        WHIRL_RTOL * fabs(lo) + 1e-12 * Omega_hi);
          break;
        }
        root = fabs(flo) <= fabs(fhi) ? lo : hi; /* the end with the smaller |g| */
      }
      if (root == root) { /* the coefficients and Lund at the root itself */
        vehl_whirl r;
        double g, keq;
        if ((st = whirl_g(&x, root, &r.c, &g, &keq))) break;
        r.nu = root;
        r.gamma = root / fabs(omega_ref);
        r.K_eq = keq;
        r.m_th = root > 0 ? keq / (root * root) : (keq > 0 ? INFINITY : 0);
        r.defect = fabs(sqrt(fmax(g + root * root, 0)) - root); /* |nu(root) - root| */
        /* g also changes sign through the poles of nu^2 (det C = 0) and K_eq (tr C = 0), where
           Brent's bracket closes on the pole: measured defects 3 .. 1e8 rad/s there (SS at 17-26
           rad/s), 1e-17 .. 1e-15 at the roots */
        if (r.defect <= WHIRL_DEFECT * fmax(root, 1e-3 * Omega_hi)) {
          if (nr < max_roots) roots[nr] = r;
          nr++;
        } else npoles++;
      }
      a = b; ga = gb;
    }
    if (st || !(ga > 0)) break;
    if (seg == WHIRL_EXTEND) {
      st = VEHL_EMAXITER;
      vehl_errorf(__FILE__, __LINE__, st, "whirl: the whirl frequency is still above Omega = "
                  "%.6g rad/s (nu^2 - Omega^2 = %.3g rad^2/s^2 there) after %d doublings of the "
                  "scan: no threshold found, none excluded", hi_seg, ga, WHIRL_EXTEND);
      break;
    }
    lo_seg = hi_seg;
    hi_seg *= 2;
  }
  free(Om);
  if (scan) { scan->Omega_hi = hi_seg; scan->points = npts; scan->solves = x.nev;
              scan->residual = x.rres; scan->poles = npoles; }
  if (st) return st;
  *nroots = nr;
  return VEHL_SUCCESS;
}

size_t vehl_dynamics_whirl_primary(const vehl_whirl *roots, size_t n)
{
  size_t best = n;
  for (size_t i = 0; i < n; i++) /* the smallest positive threshold mass */
    if (roots[i].K_eq > 0 && (best == n || roots[i].m_th < roots[best].m_th)) best = i;
  if (best == n && n) best = 0; /* none positive: K_eq <= 0 at every root, unstable at any mass */
  return best;
}

/* ------------------------------------- the threshold speed, the state re-solved at each speed */

#define THR_DOUBLINGS 12 /* the search for a bracket: up to 2^12 times the speed, or down */
#define THR_RTOL 1e-7    /* the threshold speed's relative tolerance */
#define THR_MAXIT 100
#define THR_UBAR 1.1     /* the search's closest approach to the speed of zero mean film speed */
#define THR_JUMP 1e-4    /* the threshold masses at the final bracket's ends within this share of
                            m: a crossing; else a jump of the threshold mass (reported) */

typedef struct {
  vehl_workspace *w;
  vehl_result *r;
  vehl_params p;
  const vehl_solver_opts *o;
  double m, sign;
  size_t solves, freqs;
  double nu, m_th; /* at the last evaluation */
  size_t nk;       /* the evaluations so far: log speed and threshold mass (the bracket's ends) */
  double key[THR_MAXIT + THR_DOUBLINGS + 8], mk[THR_MAXIT + THR_DOUBLINGS + 8];
} thr_ctx;

/* phi(s) = log(m_th(s) / m) at the journal speed sign * s: > 0 stable, < 0 unstable; +inf with no
   whirl solution (stable at any mass), -inf with K_eq <= 0 (unstable at any mass) */
static int thr_phi(thr_ctx *t, double s, double ls, double *phi) /* ls = log(s), the key */
{
  t->p.omega_J = t->sign * s;
  int st = vehl_solve(t->w, &t->p, t->o, t->r);
  t->solves++;
  if (st) {
    char msg[400];
    snprintf(msg, sizeof msg, "%s", vehl_last_error());
    VEHL_ERRORF(st, "threshold speed: the steady solve at omega_J = %.10g rad/s stopped (status "
                "%d): %s", t->p.omega_J, st, msg);
  }
  vehl_whirl R[8];
  size_t nr = 0;
  vehl_whirl_scan sc;
  st = vehl_dynamics_whirl(t->w, t->p.omega_J, 0, R, 8, &nr, &sc);
  t->freqs += sc.solves;
  if (st) return st;
  const size_t n8 = nr < 8 ? nr : 8, pr = vehl_dynamics_whirl_primary(R, n8);
  const double mt = pr < n8 ? R[pr].m_th : INFINITY, nu = pr < n8 ? R[pr].nu : NAN;
  t->nu = nu;
  t->m_th = mt;
  if (t->nk < sizeof t->key / sizeof t->key[0]) { t->key[t->nk] = ls; t->mk[t->nk++] = mt; }
  *phi = mt == INFINITY ? INFINITY : mt > 0 ? log(mt / t->m) : -INFINITY;
  return VEHL_SUCCESS;
}

/* the threshold mass of an evaluation already made at log speed ls (NAN: none) */
static double thr_known(const thr_ctx *t, double ls)
{
  for (size_t k = t->nk; k-- > 0;)
    if (t->key[k] == ls) return t->mk[k];
  return NAN;
}

/* phi for Brent: an infinite phi (no whirl solution, or K_eq <= 0 at every root) as +-700, only
   its sign counts there */
static double thr_clip(double phi) { return isinf(phi) ? copysign(700.0, phi) : phi; }
static double thr_f(double ls, void *q, int *fail)
{
  double phi;
  if (thr_phi(q, exp(ls), ls, &phi)) { *fail = 1; return 0; }
  return thr_clip(phi);
}

int vehl_dynamics_threshold_speed(const vehl_workspace *ws, const vehl_params *par,
                                  const vehl_solver_opts *opt, double m, vehl_threshold *out)
{
  if (!ws || !par || !opt || !out) VEHL_ERROR("threshold speed: NULL argument", VEHL_EINVAL);
  if (!(m > 0) || !isfinite(m))
    VEHL_ERRORF(VEHL_EINVAL, "threshold speed: rotor mass m = %g kg/m: must be > 0", m);
  if (!(par->omega_J != 0) || !isfinite(par->omega_J))
    VEHL_ERRORF(VEHL_EINVAL, "threshold speed: omega_J = %g rad/s: must be finite and non-zero "
                "(the search varies it)", par->omega_J);
  memset(out, 0, sizeof *out);
  thr_ctx t = {vehl_workspace_alloc(par->N), vehl_result_alloc(par->N), *par, opt, m,
               par->omega_J > 0 ? 1.0 : -1.0, 0, 0, NAN, NAN, 0, {0}, {0}};
  if (!t.w || !t.r) {
    vehl_workspace_free(t.w); vehl_result_free(t.r);
    VEHL_ERROR("threshold speed: out of memory", VEHL_ENOMEM);
  }
  t.w->dyn_rtol = ws->dyn_rtol;
  const double s0 = fabs(par->omega_J);
  double phi0;
  int st = thr_phi(&t, s0, log(s0), &phi0);
  /* a bracket: speeding up from a stable state, slowing down from an unstable one; with the
     surfaces turning opposite ways the mean film speed vanishes at s_z = |omega_B| R_B / R_J
     (no load capacity there): the search stays THR_UBAR away from it on the side of s0 */
  double a = s0, b = s0, fa = phi0, fb = phi0;
  const int up = phi0 > 0;
  double smin = 0, smax = INFINITY;
  if (par->omega_B * par->omega_J < 0) {
    const double sz = fabs(par->omega_B) * par->R_B / (par->R_B - par->c);
    if (s0 > sz) smin = sz * THR_UBAR; else smax = sz / THR_UBAR;
  }
  int limited = 0;
  for (int k = 0; !st && k < THR_DOUBLINGS && (fb > 0) == up && !limited; k++) {
    a = b; fa = fb;
    b = up ? 2 * b : 0.5 * b;
    if (b <= smin || b >= smax) { b = up ? smax : smin; limited = 1; }
    if (a == b) break; /* s0 itself at the limit */
    st = thr_phi(&t, b, log(b), &fb);
  }
  out->direction = up ? 1 : -1;
  out->searched_to = t.sign * b;
  out->entrainment_limit = limited;
  out->m_below = out->m_above = NAN;
  if (!st && (fb > 0) == up) { /* no change of stability over the whole range searched */
    out->omega_J = up ? t.sign * INFINITY : 0.0;
    out->nu = NAN;
    out->m_th = t.m_th;
  } else if (!st) { /* Brent on phi in log speed (the ends' values known) */
    const double la = log(a), lb = log(b);
    double lo, hi, flo, fhi;
    int fail = 0;
    const int it = vehl_dyn_brent(thr_f, &t, &fail, la, lb, thr_clip(fa), thr_clip(fb), THR_RTOL, 0,
                         THR_MAXIT, &lo, &hi, &flo, &fhi);
    if (fail) { /* an evaluation stopped: its message stands */
      char msg[400];
      snprintf(msg, sizeof msg, "%s", vehl_last_error());
      st = VEHL_EFAILED;
      vehl_errorf(__FILE__, __LINE__, st, "threshold speed: Brent's method stopped: %s", msg);
    } else if (it < 0) {
      st = VEHL_EMAXITER;
      vehl_errorf(__FILE__, __LINE__, st, "threshold speed: %d iterations, the speed still in "
                  "[%.10g, %.10g] rad/s", THR_MAXIT, exp(lo), exp(hi));
    }
    /* the threshold mass at both ends of the final bracket (equal to m at a crossing, apart at a
       jump of the threshold mass: both ends were evaluated, kept), then the state and its whirl
       at the speed returned */
    double f;
    if (!st) out->m_below = thr_known(&t, lo);
    if (!st && out->m_below != out->m_below) {
      st = thr_phi(&t, exp(lo), lo, &f);
      out->m_below = t.m_th;
    }
    if (!st) out->m_above = thr_known(&t, hi);
    if (!st && out->m_above != out->m_above) {
      st = thr_phi(&t, exp(hi), hi, &f);
      out->m_above = t.m_th;
    }
    if (!st) st = thr_phi(&t, exp(0.5 * (lo + hi)), 0.5 * (lo + hi), &f);
    if (!st) {
      out->omega_J = t.sign * exp(0.5 * (lo + hi));
      out->nu = t.nu;
      out->m_th = t.m_th;
      out->jump = !(fabs(out->m_below - m) <= THR_JUMP * m && fabs(out->m_above - m) <= THR_JUMP * m);
    }
  }
  out->solves = t.solves;
  out->frequencies = t.freqs;
  vehl_workspace_free(t.w);
  vehl_result_free(t.r);
  return st;
}

/* the largest |a_j - b_j| over the largest |a_j| (j < 4) */
static double rel4(const double *a, const double *b)
{
  double m = 0, dm = 0;
  for (int j = 0; j < 4; j++) { m = fmax(m, fabs(a[j])); dm = fmax(dm, fabs(a[j] - b[j])); }
  return m > 0 ? dm / m : dm;
}

int vehl_dynamics_halving(const vehl_params *par, const vehl_solver_opts *opt, double rtol,
                          const double *Omega, size_t n, const vehl_coefficients *c,
                          double *errK, double *errC)
{
  if (!par || (n && (!Omega || !c || !errK || !errC)))
    VEHL_ERROR("dynamics halving: NULL argument", VEHL_EINVAL);
  const size_t N2 = par->N / 2;
  if (N2 < 32) VEHL_ERRORF(VEHL_EINVAL, "N = %zu: halving needs N >= 64", par->N);
  vehl_params p = *par;
  p.N = N2;
  vehl_solver_opts o = opt ? *opt : vehl_solver_opts_default();
  o.verbose = 0;
  vehl_workspace *w = vehl_workspace_alloc(N2);
  vehl_result *r = vehl_result_alloc(N2);
  vehl_coefficients *ch = malloc((n ? n : 1) * sizeof *ch);
  int st = w && r && ch ? VEHL_SUCCESS : VEHL_ENOMEM;
  const char *what = "the steady solve";
  if (!st) st = vehl_solve(w, &p, &o, r);
  if (!st) { what = "the coefficients"; if (rtol > 0) st = vehl_dynamics_set_tolerance(w, rtol); }
  if (!st) st = vehl_dynamics_coefficients(w, Omega, n, ch);
  for (size_t k = 0; k < n && !st; k++) {
    errK[k] = rel4(c[k].K, ch[k].K);
    errC[k] = rel4(c[k].C, ch[k].C);
  }
  if (st) {
    char inner[512];
    snprintf(inner, sizeof inner, "%s", vehl_last_error());
    vehl_errorf(__FILE__, __LINE__, st, "%s on N/2 = %zu arcs stopped: %s (status %d)%s%s", what,
                N2, vehl_strerror(st), st, inner[0] ? ": " : "", inner);
  }
  free(ch);
  vehl_result_free(r);
  vehl_workspace_free(w);
  return st;
}
