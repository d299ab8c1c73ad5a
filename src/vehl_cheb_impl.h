/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vehl_cheb_impl.h: Chebyshev series evaluation (private, not installed) */
#ifndef VEHL_CHEB_IMPL_H
#define VEHL_CHEB_IMPL_H
#include <complex.h>

/* Clenshaw: sum'_j a_j T_j(t) of a Chebyshev series (the alias sums' interpolants,
   vehl_operator.c and vehl_dynamics_eig.c) */
static inline double complex vehl_cheb_eval(const double complex *a, int K, double t)
{
  double complex b1 = 0, b2 = 0, b0;
  for (int j = K - 1; j >= 1; j--) { b0 = a[j] + 2 * t * b1 - b2; b2 = b1; b1 = b0; }
  return a[0] + t * b1 - b2;
}

#endif
