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
  VEHL_KERNEL_HALFPLANE = 2  /* Flamant along the arc, chord distance, reference R (Fig. 2) */
} vehl_kernel;

/* Dimensionless Fourier compliance g_n [-] (u_n = R g_n P_n / E). `radius` [m] is the body's
   radius, `ref_length` [m] the length the n = 1 (rigid translation) log term refers to: 1 m
   reproduces the paper's Eqs. 8 and 10 (lengths in metres). */
double vehl_kernel_g(vehl_kernel kernel, long n, double nu, double radius, double ref_length);

typedef struct vehl_operator vehl_operator;

vehl_operator *vehl_operator_alloc(size_t N);
void vehl_operator_free(vehl_operator *op);
/* Build the operator of a body of radius R [m] rotating at omega [rad/s] (its material speed).
   A rigid material gives the zero operator (flagged, applied at no cost). */
int vehl_operator_build(vehl_operator *op, vehl_kernel kernel, const vehl_material *m,
                        double radius, double omega, double ref_length);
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
size_t vehl_operator_size(const vehl_operator *op);

#endif
