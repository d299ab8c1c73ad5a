/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_operator: compliance operators of the ring bodies, planned once and applied by FFT

A body's radial displacement (positive outward, away from its own centre) under a pressure
`p(theta) = sum_n P_n e^{i n theta}` is diagonal in Fourier space (MODEL.md section 3):
`u_n = R g_n Jhat_n P_n`, with `g_n` from the Michell solution of the holed plane (bearing,
paper Eq. 8), of the disk (journal, paper Eq. 10 with the corrected sign and A' = -A), or the
Flamant half-plane along the arc (Fig. 2 comparison), and `Jhat_n` the body's complex
compliance at frequency `n omega` (vehl_material.h).

With piecewise-constant pressure on N equal arcs and collocation at the arc centres (paper
Eqs. 11-13) the influence matrix is circulant, `L_ik = l_{(i-k) mod N}`, with eigenvalues

    lambda_m = R sum_q gt_{m+qN} sinc((m+qN) pi/N),   gt_n = g_n Jhat_n,

i.e. exact element integration of the kernel. The alias sum alternates in q; it is summed
with Euler's transform (repeated averaging of partial sums), which is exact to round-off for
these rational tails (tested against brute force). The plan keeps the eigenvalues, the first
column `l_j` for dense use, and the eigenvalues of the edge-difference operator
`u(theta_i + h/2) - u(theta_i - h/2)` used by the dissipation integral (paper Eq. 19).
*/
#ifndef VEHL_OPERATOR_H
#define VEHL_OPERATOR_H
#include <complex.h>
#include <stddef.h>
#include "vehl_material.h"

typedef enum {
  VEHL_KERNEL_BEARING = 0,   /* circular hole in an infinite plane, paper Eq. 8 */
  VEHL_KERNEL_JOURNAL = 1,   /* solid disk, paper Eq. 10 corrected (MODEL.md s. 3) */
  VEHL_KERNEL_HALFPLANE = 2, /* Flamant along the arc, chord distance, reference R (Fig. 2) */
  VEHL_KERNEL_LINER = 3      /* liner of finite thickness bonded in a rigid housing (issue 15):
                                built by vehl_operator_build_liner, modes vehl_liner_g */
} vehl_kernel;

/* Dimensionless Fourier compliance g_n [-] (u_n = R g_n P_n / E). `radius` [m] is the body's
   radius, `ref_length` [m] the length the n = 1 (rigid translation) log term refers to: 1 m
   reproduces the paper's Eqs. 8 and 10 (lengths in metres). VEHL_KERNEL_LINER has a second
   radius instead of a reference length: NAN here, use vehl_liner_g. */
double vehl_kernel_g(vehl_kernel kernel, long n, double nu, double radius, double ref_length);
/* g_n at a real n, |n| >= 2 (the rational kernels; NAN for the liner): vehl_kernel.c */
double vehl_kernel_g_real(vehl_kernel kernel, double n, double nu);

/* Dimensionless Fourier compliance g_n [-] of a liner bonded in a rigid housing (issue 15,
   vehl_liner.c): the annulus R_B <= r <= R_o [m], u = 0 at r = R_o, pressure without shear on
   the bore, plane strain; u_n = R_B g_n P_n / E at the bore, outward. nu in [0, 0.5] (0.5
   exactly allowed), R_o > R_B > 0; NAN otherwise. All n are physical (the housing fixes the
   translation); g_n tends to the holed plane's (MODEL.md s. 3) as b^(-2(n-1)), b = R_o/R_B. */
double vehl_liner_g(long n, double nu, double R_B, double R_o);
/* The same from the 4 x 4 Michell system at every n (vehl_liner_g returns the holed-plane
   closed form where the housing's correction is below 1e-22); for tests. */
double vehl_liner_g_system(long n, double nu, double R_B, double R_o);
/* The smallest n >= 2 from which on vehl_liner_g is the holed plane's closed form:
   2 + floor(30 / ln(R_o/R_B)) (the operator sums the liner's excess over the holed plane
   exactly below it). */
long vehl_liner_nfar(double R_B, double R_o);

typedef struct vehl_operator vehl_operator;

vehl_operator *vehl_operator_alloc(size_t N);
void vehl_operator_free(vehl_operator *op);
/* Build the operator of a body of radius R [m] rotating at omega [rad/s] (its material speed).
   A rigid material gives the zero operator (flagged, applied at no cost). */
int vehl_operator_build(vehl_operator *op, vehl_kernel kernel, const vehl_material *m,
                        double radius, double omega, double ref_length);
/* Build the operator of a liner (VEHL_KERNEL_LINER): bore radius R_B [m], housing radius
   R_o > R_B [m] (liner thickness R_o - R_B), material m of the liner, omega [rad/s] its speed
   (0 for a stationary bearing liner). u = L p is the bore's outward displacement [m]. */
int vehl_operator_build_liner(vehl_operator *op, const vehl_material *m, double R_B, double R_o,
                              double omega);
/* A local (Winkler-foundation) compliance u_i = k p_i, k [m/Pa] >= 0: every eigenvalue k; edge
   values the mean of the adjacent arcs. For comparisons (the thin-liner limit), not a body of
   vehl_params. */
int vehl_operator_build_local(vehl_operator *op, double k);
/* op = a*A + b*B (all of the same N); used for the film operator L_B - L_J. */
int vehl_operator_combine(vehl_operator *op, double a, const vehl_operator *A, double b,
                          const vehl_operator *B);
/* u = L p: p [Pa] at the N arc centres, u [m]. In place allowed. */
void vehl_operator_apply(vehl_operator *op, const double *p, double *u);
/* u = L p and its forward difference du_i = u_{i+1} - u_i (index mod N), the difference formed in
   Fourier space (factor e^{2 pi i m/N} - 1), free of the cancellation of u_{i+1} - u_i for fine
   grids (used by the Newton-Krylov products); on padded grids (N with a prime factor > 7) by
   subtraction. Not in place. */
int vehl_operator_apply_fdiff(vehl_operator *op, const double *p, double *u, double *du);
/* du_i = u(theta_i + pi/N) - u(theta_i - pi/N) [m] (exact for piecewise-constant p); the edge
   eigenvalues are computed on first use. Not available on a combined operator. */
int vehl_operator_apply_edge(vehl_operator *op, const double *p, double *du);
/* first column l_j [m/Pa]: L_ik = l[(i - k) mod N] */
const double *vehl_operator_column(const vehl_operator *op);
/* eigenvalue lambda_m [m/Pa], 0 <= m <= N/2 */
double complex vehl_operator_eigenvalue(const vehl_operator *op, size_t m);
int vehl_operator_is_zero(const vehl_operator *op);
/* All N eigenvalues [m/Pa] of the body's circulant compliance for the perturbation
   e^{i(m theta + Omega t)} (m = j for j <= N/2, j - N above; MODEL.md s. 7: mode m of a body
   moving at omega is seen at m omega + Omega): complex, without the Hermitian symmetry of the
   steady operator. Omega = 0 gives the steady eigenvalues (and their conjugates for m < 0). */
int vehl_operator_eigenvalues_shift(vehl_kernel kernel, const vehl_material *m, double radius,
                                    double omega, double Omega, double ref_length, size_t N,
                                    double complex *lambda);
/* The same for a liner (VEHL_KERNEL_LINER, vehl_operator_build_liner): bore radius R_B [m],
   housing radius R_o > R_B [m], omega [rad/s] the liner's speed; mode m at m omega + Omega. */
int vehl_operator_eigenvalues_shift_liner(const vehl_material *m, double R_B, double R_o,
                                          double omega, double Omega, size_t N,
                                          double complex *lambda);
size_t vehl_operator_size(const vehl_operator *op);

#endif
