/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_kernel.c: the Fourier compliances g_n of the ring, the disk and the half-plane (MODEL.md s. 3)

For |n| >= 2 the ring and the disk are rational in |n| (Michell's solution), the half-plane is
2(1 - nu^2)/|n|: vehl_kernel_g_real evaluates them at a real n, which the operators' alias sums
interpolate in (vehl_operator.c); vehl_kernel_g adds the n = 0 (Lame) and n = 1 (rigid translation,
paper Eqs. 8 and 10) terms at integer n. The liner's g_n is vehl_liner_g (vehl_liner.c).
*/
#include "vehl_operator.h"
#include <math.h>
#include <stdlib.h>

double vehl_kernel_g_real(vehl_kernel kernel, double n, double nu)
{
  const double kappa = 3 - 4 * nu, an = fabs(n);
  switch (kernel) {
  case VEHL_KERNEL_HALFPLANE: return 2 * (1 - nu * nu) / an;
  case VEHL_KERNEL_BEARING: return 0.5 * (1 + nu) * (kappa / (an - 1.0) + 1.0 / (an + 1.0));
  case VEHL_KERNEL_JOURNAL: return -0.5 * (1 + nu) * (kappa / (an + 1.0) + 1.0 / (an - 1.0));
  case VEHL_KERNEL_LINER: return NAN;
  }
  return NAN;
}

double vehl_kernel_g(vehl_kernel kernel, long n, double nu, double radius, double ref_length)
{
  const double kappa = 3 - 4 * nu;
  const long an = labs(n);
  switch (kernel) {
  case VEHL_KERNEL_HALFPLANE:
    return an == 0 ? 0.0 : 2 * (1 - nu * nu) / (double)an;
  case VEHL_KERNEL_BEARING:
    if (an == 0) return 1 + nu; /* Lame: hole under internal pressure */
    if (an == 1)                /* paper Eq. 8, n = 1 (Kelvin log term, rigid translation) */
      return (1 + nu) * (0.25 - kappa * (2 * log(radius / ref_length) + 1) / (2 * (kappa + 1)));
    return vehl_kernel_g_real(kernel, (double)an, nu);
  case VEHL_KERNEL_JOURNAL:
    if (an == 0) return -(1 + nu) * (1 - 2 * nu); /* Lame: disk under external pressure */
    if (an == 1) /* minus the n = 1 term of paper Eq. 10 with A' = -A */
      return -(1 + nu) * ((1 - (kappa * kappa + 1) * log(radius / ref_length)) / (2 * (kappa + 1))
                          - 0.5 + 0.25 * kappa);
    return vehl_kernel_g_real(kernel, (double)an, nu);
  case VEHL_KERNEL_LINER:
    return NAN;
  }
  return 0.0;
}
