/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_dynamics_impl.h: the pieces of the dynamic coefficients shared by their files (private)

vehl_dynamics.c (the public functions, the dense solve), vehl_dynamics_eig.c (the compliance's
eigenvalues at a frequency), vehl_dynamics_krylov.c (the GMRES solves on fine grids).
*/
#ifndef VEHL_DYNAMICS_IMPL_H
#define VEHL_DYNAMICS_IMPL_H
#include "vehl_solver_impl.h"
#include "vehl_operator.h"
#include "vehl_dynamics.h"
#include <complex.h>
/* C11's CMPLX: glibc defines it for GCC only; clang (the fuzzing build) gets the builtin */
#ifndef CMPLX
#if defined(__clang__)
#define CMPLX(x, y) __builtin_complex((double)(x), (double)(y))
#else
#define CMPLX(x, y) ((double complex)((double)(x) + I * (double)(y)))
#endif
#endif

/* The film compliance's eigenvalues at Omega, lambda = lambda^B - lambda^J [m/Pa] (unnormalised,
   the order of vehl_operator_eigenvalues_shift); tmp: N of scratch. */
int vehl_dyn_film_eigenvalues(const vehl_params *P, size_t N, double Omega, double complex *lam,
                              double complex *tmp);
/* their derivative in Omega [m/(Pa rad/s)], the same sums of the differentiated Prony terms
   (a central difference of the values loses ~1e-10 to round-off); *done = 0 where only the
   library's per-mode sums apply (a liner, N < 128, another law): the caller differences values */
int vehl_dyn_film_deigenvalues(const vehl_params *P, size_t N, double Omega, double complex *dlam,
                               double complex *tmp, int *done);

/* the same through what a workspace keeps between frequencies (w->dyneig: the modes' tables, the
   unit eigenvalues of a body that does not rotate; vehl_dynamics_eig.c) */
struct vehl_dyn_eigc;
int vehl_dyn_film_eigenvalues_kept(struct vehl_dyn_eigc **kept, const vehl_params *P, size_t N,
                                   double Omega, double complex *lam, double complex *tmp);
int vehl_dyn_film_deigenvalues_kept(struct vehl_dyn_eigc **kept, const vehl_params *P, size_t N,
                                    double Omega, double complex *dlam, double complex *tmp,
                                    int *done);

/* the GMRES tolerance in force on w (vehl_dynamics_set_tolerance; 0: the default) */
static inline double vehl_dyn_rtol(const vehl_workspace *w)
{
  return w->dyn_rtol > 0 ? w->dyn_rtol : VEHL_DYNAMICS_RTOL;
}

/* The perturbed systems on the pressurised arcs idx (n) by GMRES: B (n x nb) holds the right-hand
   sides on entry, the scaled pressure responses on return; with dB (n x nb, dB/dOmega on entry)
   also the Omega-derivative solve. nb = 2: the responses to det_x, det_y; nb = 1 (Omega = 0, a
   real operator): the pair packed as one complex vector, B = B_x + i B_y, dB = -i dB_x + dB_y
   (dB/dOmega is imaginary there), returning X_x + i X_y and dX_x/i + i dX_y/i. lam: the
   eigenvalues at Omega (vehl_dyn_film_eigenvalues), dlam their derivative (or NULL); s, ds the
   squeeze factor and its derivative; X0 (n x nb) a start for the solve (a nearby frequency's
   responses) or NULL (zero); Xb (n x nb, real) a base: the solve is for the increment, A dX = B
   - A Xb, and X = Xb + dX returned (small frequencies, vehl_dynamics.c), or NULL. rtol: the
   relative residual at which the solves stop (vehl_dynamics.c: tightened at small frequencies,
   below DYN_CTOL omega_eff). *its counts
   the GMRES iterations. Returns 0, or non-zero for the dense fallback (lam, dlam are scaled). */
int vehl_dyn_krylov(vehl_workspace *w, const size_t *idx, size_t n, int nb, double complex s,
                    double complex ds, double complex *lam, double complex *dlam,
                    double complex *B, double complex *dB, const double complex *X0,
                    const double *Xb, double rtol, size_t *its, double *rres);

/* vehl_dynamics_la.c: sum_t conj(a_t) b_t; y -= d x; the 2-norm; LU x = P b (dgetrf's factors,
   m x m) for four right-hand sides stored row by row, r[4 i + c], r 32-byte aligned */
double complex vehl_dyn_zdotc(size_t n, const double complex *a, const double complex *b);
void vehl_dyn_zaxmy(size_t n, double complex d, const double complex *x, double complex *y);
double vehl_dyn_znorm(size_t n, const double complex *a);
/* modified Gram-Schmidt of y against the columns 0..q-1 of V (n each, stride ldv): h_i = V_i^H y, y -= h_i V_i
   in turn (each update fused with the next product, the same arithmetic); returns |y| after */
double vehl_dyn_mgs(size_t n, const double complex *V, size_t ldv, size_t q, double complex *y,
                    double complex *h);
void vehl_dyn_lu_solve4(const double *LU, const lapack_int *ipiv, size_t m, double *r);
/* complex band LU with partial pivoting (kl = ku = bw, LAPACK band storage, ld = 3 bw + 1, the
   fill-in rows zero; returns 0 or the first zero pivot's column + 1), the preparation of its
   factors for the solve (U's columns scaled by the reciprocal pivots), and the solve with the
   prepared factors for b0 and (non-NULL) b1 */
size_t vehl_dyn_band_lu(double complex *AB, size_t n, size_t bw, lapack_int *ipiv);
void vehl_dyn_band_prep(double complex *AB, size_t n, size_t bw);
void vehl_dyn_band_solve(const double complex *AB, const lapack_int *ipiv, size_t n, size_t bw,
                         double complex *b0, double complex *b1);
/* the level L's dense LU is usable as the preconditioner (its last Newton step factorised the
   system of its current active set, EHL) */
int vehl_dyn_lu_usable(const vehl_workspace *L);
/* the Galerkin aggregate of the perturbed operator, factorised (the fallback preconditioner) */
int vehl_dyn_agg_factor(size_t N, size_t n, const size_t *idx, const double *row, double f,
                        double complex s, const double complex *col, size_t agg,
                        double complex *Ac, lapack_int *pivc);
/* complex Givens rotation zeroing b against a ([c, s; -conj(s), c]) and its application */
void vehl_dyn_givens(double complex a, double complex b, double *c, double complex *s);
void vehl_dyn_rotate(double c, double complex s, double complex *a, double complex *b);
/* the fingerprint of the state the kept GMRES setup belongs to (L: the preconditioner's level,
   lu: its LU is used) */
unsigned long long vehl_dyn_fingerprint(const vehl_workspace *w, const vehl_workspace *L, int lu,
                                        const size_t *idx, size_t n);
/* a complex product without the C99 Annex G inf/nan recovery (a library call otherwise) */
static inline double complex vehl_dyn_cmul(double complex a, double complex b)
{
  return CMPLX(creal(a) * creal(b) - cimag(a) * cimag(b), creal(a) * cimag(b) + cimag(a) * creal(b));
}

/* 1/a without the Annex G recovery (a library call); a tiny or huge |a| takes the library's */
static inline double complex vehl_dyn_crecip(double complex a)
{
  const double d = creal(a) * creal(a) + cimag(a) * cimag(a);
  if (!(d > 1e-280 && d < 1e280)) return 1.0 / a;
  return CMPLX(creal(a) / d, -cimag(a) / d);
}
/* out_m = a_m b_m, m < n (vehl_dynamics_la.c) */
void vehl_dyn_zmul(size_t n, const double complex *a, const double complex *b, double complex *out);

/* the kept GMRES setup is rebuilt at the next frequency (its memory is kept; the benchmark) */
void vehl_dyn_cache_forget(vehl_workspace *w);

/* vehl_dynamics_impedance that also counts the GMRES iterations (0: dense; the benchmark) */
int vehl_dyn_impedance_its(vehl_workspace *w, double Omega, double complex Z[4], size_t *its);

/* Brent's method on [a, b], f(a) = fa, f(b) = fb of opposite signs (or one zero), until the
   bracket is narrower than epsabs + epsrel min(|lo|, |hi|); f sets *fail to stop the search. The
   final bracket and f there; the iterations, or -1 (maxit reached, or an evaluation failed:
   *fail). vehl_dynamics.c, for the whirl search and the threshold speed. */
typedef double vehl_dyn_brent_fn(double x, void *ctx, int *fail);
int vehl_dyn_brent(vehl_dyn_brent_fn *f, void *ctx, int *fail, double a, double b, double fa,
                   double fb, double epsabs, double epsrel, int maxit, double *lo, double *hi,
                   double *flo, double *fhi);

#endif
