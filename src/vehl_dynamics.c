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
journal is `F = -R_B dth p_s sum_i pt_i (cos, sin)(theta_i)`, so `Z_ab = -dF_a/de_b`.
*/
#include "vehl_dynamics.h"
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <complex.h>
#include <fftw3.h>
#include <lapacke.h>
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

int vehl_dynamics_impedance(vehl_workspace *w, double Omega, double complex Z[4])
{
  return vehl_dynamics_response(w, Omega, Z, NULL);
}

int vehl_dynamics_response(vehl_workspace *w, double Omega, double complex Z[4],
                           double complex *dp)
{
  if (!w || !Z) VEHL_ERROR("dynamics: NULL argument", VEHL_EINVAL);
  if (!w->planned || w->stats.status != VEHL_SUCCESS || w->stats.iterations == 0)
    VEHL_ERROR("dynamics: the workspace holds no converged steady state (solve it first)",
               VEHL_EINVAL);
  const vehl_params *P = &w->par;
  if (P->mode != VEHL_MODE_EHL || P->cavitation == VEHL_CAV_GUMBEL ||
      P->cavitation == VEHL_CAV_JFO) /* JFO: no linearisation of the film fraction (issue 14) */
    VEHL_ERROR("dynamics: EHL with Reynolds or no cavitation only", VEHL_EINVAL);
  if (!isfinite(Omega))
    VEHL_ERRORF(VEHL_EINVAL, "Omega = %g rad/s: the frequency must be finite", Omega);
  const size_t N = w->N;
  /* the pressurised arcs of the steady state (the min-rule set at the converged state) */
  size_t n = 0;
  for (size_t i = 0; i < N; i++) {
    int act = i == w->rey.supply || (P->cavitation == VEHL_CAV_REYNOLDS && w->x[i] <= w->r[i] / w->d[i]);
    if (!act) w->idx[n++] = i;
  }
  double complex *col = malloc(2 * N * sizeof *col), *A = malloc(n * n * sizeof *A);
  double complex *B = malloc(2 * (n ? n : 1) * sizeof *B);
  lapack_int *piv = malloc((n ? n : 1) * sizeof *piv);
  if (!col || !A || !B || !piv) {
    free(col); free(A); free(B); free(piv);
    VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
  }
  int st = film_column(P, N, Omega, col, col + N);
  if (st) { free(col); free(A); free(B); free(piv); return st; }
  const double f = w->ps / P->c;
  const double complex s = I * Omega * P->R_B * w->dth / fabs(w->ubar);
  for (size_t ii = 0; ii < n; ii++) {
    const size_t i = w->idx[ii], ip = (i + 1) % N, im = (i + N - 1) % N;
    double tq[3], Dq[3];
    vehl_reynolds_row(&w->rey, w->h, w->x, i, tq, Dq);
    const double complex Dp = Dq[0], D0 = Dq[1] + s, Dm = Dq[2];
    for (size_t kk = 0; kk < n; kk++) {
      const size_t k = w->idx[kk];
      double complex v = f * (Dp * col[(ip + N - k) % N] + D0 * col[(i + N - k) % N] +
                              Dm * col[(im + N - k) % N]);
      if (k == ip) v += tq[0];
      if (k == i) v += tq[1];
      if (k == im) v += tq[2];
      A[kk * n + ii] = v;
    }
    B[ii] = Dp * w->cs[ip] + D0 * w->cs[i] + Dm * w->cs[im];
    B[n + ii] = Dp * w->sn[ip] + D0 * w->sn[i] + Dm * w->sn[im];
  }
  lapack_int info = n ? LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)n, 2, A, (lapack_int)n, piv, B,
                                      (lapack_int)n)
                      : 0;
  if (info != 0) {
    free(col); free(A); free(B); free(piv);
    VEHL_ERRORF(VEHL_ESING, "dynamics: perturbed Reynolds system singular at Omega = %g rad/s "
                "(zgesv info = %d, %zu pressurised arcs)", Omega, (int)info, n);
  }
  if (dp) {
    memset(dp, 0, 2 * N * sizeof *dp);
    for (int b = 0; b < 2; b++)
      for (size_t ii = 0; ii < n; ii++) dp[b * N + w->idx[ii]] = w->ps / P->c * B[b * n + ii];
  }
  const double scale = w->ps * P->R_B * w->dth / P->c;
  for (int b = 0; b < 2; b++) {
    double complex zx = 0, zy = 0;
    for (size_t ii = 0; ii < n; ii++) {
      zx += B[b * n + ii] * w->cs[w->idx[ii]];
      zy += B[b * n + ii] * w->sn[w->idx[ii]];
    }
    Z[0 + b] = scale * zx; /* Z_xb */
    Z[2 + b] = scale * zy; /* Z_yb */
  }
  free(col); free(A); free(B); free(piv);
  return VEHL_SUCCESS;
}

int vehl_dynamics_coefficients(vehl_workspace *w, const double *Omega, size_t n,
                               vehl_coefficients *out)
{
  if (!w || (!Omega && n) || (!out && n)) VEHL_ERROR("dynamics: NULL argument", VEHL_EINVAL);
  for (size_t k = 0; k < n; k++) {
    double complex Z[4];
    int st = vehl_dynamics_impedance(w, Omega[k], Z);
    if (st) return st;
    out[k].Omega = Omega[k];
    double complex Zd[4];
    double dOm = 0;
    if (Omega[k] == 0) {
      /* C(0) = d Im Z / d Omega at 0: Z is analytic in Omega, Im Z odd to first order; a central
         difference at a small frequency (relative to the body speeds) is exact to O(dOm^2) */
      const vehl_params *P = &w->par;
      dOm = 1e-6 * fmax(fmax(fabs(P->omega_B), fabs(P->omega_J)), 1e-3);
      st = vehl_dynamics_impedance(w, dOm, Zd);
      if (st) return st;
      double complex Zm[4];
      st = vehl_dynamics_impedance(w, -dOm, Zm);
      if (st) return st;
      for (int j = 0; j < 4; j++) Zd[j] = (Zd[j] - Zm[j]) / 2;
    }
    for (int j = 0; j < 4; j++) {
      out[k].K[j] = creal(Z[j]);
      out[k].C[j] = Omega[k] != 0 ? cimag(Z[j]) / Omega[k] : cimag(Zd[j]) / dOm;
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
