/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_dynamics_la.c: the small linear-algebra kernels of the GMRES solves (vehl_dynamics_krylov.c)

Complex dot products and updates written out (C99 complex products call a recovery routine for
inf/nan operands; OpenBLAS's are not the cblas symbols the link resolves), and the LU solve for
four right-hand sides at once (the real and imaginary parts of two complex vectors): LAPACK's
dgetrs packs the whole matrix on every call, which costs more than its arithmetic for so few
columns.
*/
#include "vehl_dynamics_impl.h"
#include <math.h>

/* sum_t conj(a_t) b_t */
double complex vehl_dyn_zdotc(size_t n, const double complex *a, const double complex *b)
{
  double re = 0, im = 0;
  for (size_t t = 0; t < n; t++) {
    re += creal(a[t]) * creal(b[t]) + cimag(a[t]) * cimag(b[t]);
    im += creal(a[t]) * cimag(b[t]) - cimag(a[t]) * creal(b[t]);
  }
  return CMPLX(re, im);
}
/* y -= d x */
void vehl_dyn_zaxmy(size_t n, double complex d, const double complex *x, double complex *y)
{
  const double dr = creal(d), di = cimag(d);
  for (size_t t = 0; t < n; t++)
    y[t] = CMPLX(creal(y[t]) - (dr * creal(x[t]) - di * cimag(x[t])),
                 cimag(y[t]) - (dr * cimag(x[t]) + di * creal(x[t])));
}

double vehl_dyn_znorm(size_t n, const double complex *a)
{
  double s = 0;
  for (size_t i = 0; i < n; i++) s += creal(a[i]) * creal(a[i]) + cimag(a[i]) * cimag(a[i]);
  return sqrt(s);
}

/* LU x = P b for four right-hand sides, row-interleaved (r[4 i + c]): dgetrs's algorithm
   written out; the matrix is streamed once for all four (LAPACK's dtrsm packs it on every call,
   which costs more than the arithmetic for so few columns) */
typedef double v4d __attribute__((vector_size(32))); /* the four columns of a row */
/* four columns of L (U) at a time: one load and store of r[i] per four matrix entries */
#define LU_SOLVE4(NAME, ATTR)                                                                    \
  ATTR static void NAME(const double *restrict LU, const lapack_int *restrict ipiv, size_t m,   \
                        v4d *restrict r)                                                        \
  {                                                                                              \
    for (size_t i = 0; i < m; i++) {                                                             \
      const size_t l = (size_t)ipiv[i] - 1;                                                      \
      if (l != i) { const v4d t = r[i]; r[i] = r[l]; r[l] = t; }                                 \
    }                                                                                            \
    size_t j = 0;                                                                                \
    for (; j + 4 <= m; j += 4) { /* L: unit lower */                                             \
      const double *c0 = LU + j * m, *c1 = c0 + m, *c2 = c1 + m, *c3 = c2 + m;                   \
      r[j + 1] -= c0[j + 1] * r[j];                                                              \
      r[j + 2] -= c0[j + 2] * r[j] + c1[j + 2] * r[j + 1];                                       \
      r[j + 3] -= c0[j + 3] * r[j] + c1[j + 3] * r[j + 1] + c2[j + 3] * r[j + 2];                \
      const v4d x0 = r[j], x1 = r[j + 1], x2 = r[j + 2], x3 = r[j + 3];                          \
      for (size_t i = j + 4; i < m; i++)                                                         \
        r[i] -= (c0[i] * x0 + c1[i] * x1) + (c2[i] * x2 + c3[i] * x3);                           \
    }                                                                                            \
    for (; j < m; j++) {                                                                         \
      const double *c0 = LU + j * m;                                                             \
      for (size_t i = j + 1; i < m; i++) r[i] -= c0[i] * r[j];                                   \
    }                                                                                            \
    j = m;                                                                                       \
    for (; j >= 4; j -= 4) { /* U: columns j-4 .. j-1 */                                         \
      const double *c0 = LU + (j - 4) * m, *c1 = c0 + m, *c2 = c1 + m, *c3 = c2 + m;             \
      r[j - 1] /= c3[j - 1];                                                                     \
      r[j - 2] = (r[j - 2] - c3[j - 2] * r[j - 1]) / c2[j - 2];                                  \
      r[j - 3] = (r[j - 3] - c3[j - 3] * r[j - 1] - c2[j - 3] * r[j - 2]) / c1[j - 3];           \
      r[j - 4] = (r[j - 4] - c3[j - 4] * r[j - 1] - c2[j - 4] * r[j - 2] -                       \
                  c1[j - 4] * r[j - 3]) / c0[j - 4];                                             \
      const v4d x0 = r[j - 4], x1 = r[j - 3], x2 = r[j - 2], x3 = r[j - 1];                      \
      for (size_t i = 0; i + 4 < j; i++)                                                         \
        r[i] -= (c0[i] * x0 + c1[i] * x1) + (c2[i] * x2 + c3[i] * x3);                           \
    }                                                                                            \
    for (; j-- > 0;) {                                                                           \
      const double *c0 = LU + j * m;                                                             \
      r[j] /= c0[j];                                                                             \
      for (size_t i = 0; i < j; i++) r[i] -= c0[i] * r[j];                                       \
    }                                                                                            \
  }
LU_SOLVE4(lu_solve4_generic, )
#if defined(__GNUC__) && defined(__x86_64__)
LU_SOLVE4(lu_solve4_avx2, __attribute__((target("avx2"))))
#endif
void vehl_dyn_lu_solve4(const double *LU, const lapack_int *ipiv, size_t m, double *r)
{
#if defined(__GNUC__) && defined(__x86_64__)
  if (__builtin_cpu_supports("avx2")) { lu_solve4_avx2(LU, ipiv, m, (v4d *)r); return; }
#endif
  lu_solve4_generic(LU, ipiv, m, (v4d *)r);
}

