/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_liner.c: Fourier compliance of a polymer liner bonded in a rigid housing (issue 15)

An annulus `R_B <= r <= R_o` (plane strain, shear modulus G, kappa = 3 - 4 nu) is bonded to a
rigid housing at `r = R_o` (u_r = u_theta = 0) and loaded on its bore by the film pressure
`p cos(n theta)` without shear (`sigma_rr = -p cos(n theta)`, `sigma_rtheta = 0` at r = R_B).
The bore's outward radial displacement `u cos(n theta)` defines the mode factor

    g_n = E u / (R_B p) = (1 + nu) h_n(kappa, R_o/R_B),   h_n = 2 G u / (R_B p),

so g_n is 1/E-scalable with a factor that depends on nu only: the existing product
`g_n Jhat_n` (vehl_material_compliance) is the correspondence-principle compliance whenever
nu is constant in time (G(t) and the bulk modulus share one relaxation spectrum).

Michell's general solution per mode, written in displacements (each term verified to satisfy
Navier's equations and to give the listed tractions, plane strain, symbolic check):

    n >= 2, Airy r^n:      2G(u_r, u_t) = (-n, n) r^(n-1),          (s_rr, s_rt) = (-n(n-1), n(n-1)) r^(n-2)
            Airy r^(n+2):  2G(u_r, u_t) = (kappa-n-1, kappa+n+1) r^(n+1), (s_rr, s_rt) = (-(n+1)(n-2), n(n+1)) r^n
            Airy r^-n:     2G(u_r, u_t) = (n, n) r^(-n-1),          (s_rr, s_rt) = (-n(n+1), -n(n+1)) r^(-n-2)
            Airy r^(2-n):  2G(u_r, u_t) = (kappa+n-1, -(kappa-n+1)) r^(1-n), (s_rr, s_rt) = (-(n+2)(n-1), -n(n-1)) r^-n
    n = 1:  r^3, r^-1 (the n = 3-term and r^-n rows at n = 1), the single-valued Kelvin term
            2G(u_r, u_t) = (1 - 2 kappa ln r, 1 + 2 kappa ln r), (s_rr, s_rt) = (-(kappa+3), kappa-1)/r,
            and the rigid translation (u_r, u_t) = (1, -1) (fixed by the housing: no length unit);
    n = 0:  Lame, 2G u_r = -A/r + (kappa-1) B r, s_rr = A/r^2 + 2B; closed form
            h_0 = (kappa-1)(b^2-1)/((kappa-1) b^2 + 2) with b = R_o/R_B.

Every coefficient is a polynomial in kappa: the formulation is regular at nu = 1/2 (kappa = 1).
Lengths are scaled by R_B and the growing terms by powers of b = R_o/R_B so that every matrix
entry is O(n^2) for any n: for large n the growing terms underflow and h_n tends to the
holed-plane value (1/2)[kappa/(n-1) + 1/(n+1)] with a correction of order b^(-2(n-1)).
The 4 x 4 system (two traction conditions at the bore, two displacement conditions at the
housing) is solved by LAPACKE_dgesv_work (partial pivoting, no allocation). Round-off, measured
against the same system in 80-digit arithmetic: about 1e-13 relative for nu = 0.3 at any
thickness; for nu = 1/2 thin layers cancel (g ~ n^2 (t/R_B)^3): 2e-10 at t/R_B = 5e-3, 5e-8 at
1e-3, 2e-5 at 1e-4.
*/
#include "vehl_operator.h"
#include <lapacke.h>
#include <math.h>

/* h_n = 2 G u(R_B) / (R_B p) for b = R_o/R_B > 1; NAN if the system is singular */
static double liner_h(long n, double kappa, double b)
{
  if (n == 0) return (kappa - 1) * (b * b - 1) / ((kappa - 1) * b * b + 2);
  double M[16], x[4] = {-1, 0, 0, 0}, ur[4];
  const double nn = (double)n;
  if (n == 1) {
    const double L = log(b), ib2 = 1 / (b * b);
    /* unknowns: r^3 (scaled by b^-2), r^-1, Kelvin, translation */
    const double A[16] = {2 * ib2, -2, -(kappa + 3), 0,            /* s_rr(R_B) = -p */
                          2 * ib2, -2, kappa - 1, 0,               /* s_rt(R_B) = 0 */
                          kappa - 2, ib2, 1 - 2 * kappa * L, 1,    /* u_r(R_o) = 0 */
                          kappa + 2, ib2, 1 + 2 * kappa * L, -1};  /* u_t(R_o) = 0 */
    for (int i = 0; i < 16; i++) M[(i % 4) * 4 + i / 4] = A[i]; /* column-major */
    ur[0] = (kappa - 2) * ib2; ur[1] = 1; ur[2] = 1; ur[3] = 1;
  } else {
    /* unknowns: r^n (scaled by b^-(n-1)), r^(n+2) (scaled by b^-(n+1)), r^-n, r^(2-n) */
    const double s1 = pow(b, -(nn - 1)), s3 = pow(b, -(nn + 1));
    const double d2 = pow(b, -(nn + 1)), d4 = pow(b, -(nn - 1));
    const double A[16] = {
        -nn * (nn - 1) * s1, -(nn + 1) * (nn - 2) * s3, -nn * (nn + 1), -(nn + 2) * (nn - 1),
        nn * (nn - 1) * s1, nn * (nn + 1) * s3, -nn * (nn + 1), -nn * (nn - 1),
        -nn, kappa - nn - 1, nn * d2, (kappa + nn - 1) * d4,
        nn, kappa + nn + 1, nn * d2, -(kappa - nn + 1) * d4};
    for (int i = 0; i < 16; i++) M[(i % 4) * 4 + i / 4] = A[i]; /* column-major */
    ur[0] = -nn * s1; ur[1] = (kappa - nn - 1) * s3; ur[2] = nn; ur[3] = kappa + nn - 1;
  }
  lapack_int ipiv[4];
  if (LAPACKE_dgesv_work(LAPACK_COL_MAJOR, 4, 1, M, 4, ipiv, x, 4) != 0) return NAN;
  return ur[0] * x[0] + ur[1] * x[1] + ur[2] * x[2] + ur[3] * x[3];
}

/* Beyond x = 2 (n - 1) ln(R_o/R_B) = 60 the housing's correction to the holed-plane mode,
   measured as about x^2 exp(-x) relative, is below 1e-22: the closed form is returned (the
   linear system would give the same to round-off, tested across the switch). */
#define LINER_FAR 60.0

double vehl_liner_g(long n, double nu, double R_B, double R_o)
{
  if (!(nu >= 0 && nu <= 0.5) || !(R_B > 0) || !(R_o > R_B) || !isfinite(R_o)) return NAN;
  const long an = labs(n);
  const double kappa = 3 - 4 * nu, b = R_o / R_B;
  if (an >= vehl_liner_nfar(R_B, R_o))
    return 0.5 * (1 + nu) * (kappa / (an - 1.0) + 1.0 / (an + 1.0));
  return (1 + nu) * liner_h(an, kappa, b);
}

long vehl_liner_nfar(double R_B, double R_o)
{
  const double L = log(R_o / R_B), n = 2 + floor(LINER_FAR / (2 * L));
  return n < 1e15 ? (long)n : (long)1e15;
}

double vehl_liner_g_system(long n, double nu, double R_B, double R_o)
{
  if (!(nu >= 0 && nu <= 0.5) || !(R_B > 0) || !(R_o > R_B) || !isfinite(R_o)) return NAN;
  return (1 + nu) * liner_h(labs(n), 3 - 4 * nu, R_o / R_B);
}
