/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_dense: influence matrices in real space, by quadrature of the paper's Eqs. 8, 10, 12, 13

The paper's own route to the compliance, kept as the baseline of the benchmark and as the
independent check of the FFT operators: the spatial Green's function of the holed plane (Eq. 8)
and of the disk (Eq. 10, outward, A' = -A: MODEL.md s. 3), integrated over an element in closed
form (Eq. 13), and the viscoelastic hereditary integral (Eq. 12) by adaptive quadrature in the
history variable z, either as printed (truncated after one revolution) or with the exact periodic
factor 1/(1 - exp(-2 pi/(|omega| tau))) (MODEL.md s. 4), chosen by the material's `history`.
*/
#ifndef VEHL_DENSE_H
#define VEHL_DENSE_H
#include <stddef.h>
#include "vehl_material.h"
#include "vehl_operator.h"

/* G(theta) E / R-free [-]: outward radial displacement per unit line load and unit 1/E at angle
   theta (Eqs. 8, 10 corrected; Flamant with chord 2R|sin(theta/2)| for the half-plane);
   `printed_branch` = 1 evaluates Eq. 10 with the printed principal branch of A' (wrong for
   nu != 1/2, kept to show it). */
double vehl_dense_green(vehl_kernel k, double theta, double nu, double R, double ref_length,
                        int printed_branch);
/* element integral R int_{theta-h/2}^{theta+h/2} G(u) du [m per unit 1/E], closed form */
double vehl_dense_element(vehl_kernel k, double theta, double h, double nu, double R,
                          double ref_length);
/* the same by adaptive quadrature (GSL QAGS), for the tests */
double vehl_dense_element_quad(vehl_kernel k, double theta, double h, double nu, double R,
                               double ref_length, int printed_branch);
/* First column l_j [m/Pa] of the dense influence matrix of a body rotating at omega [rad/s]
   (paper Eq. 12 element by element, history per m->history). 0 for a rigid body. */
int vehl_dense_column(vehl_kernel k, const vehl_material *m, double R, double omega,
                      double ref_length, size_t N, double *col);

#endif
