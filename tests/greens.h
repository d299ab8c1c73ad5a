/*
# greens.h: the paper's spatial Green's functions, written out independently of the library

Used only by the tests, to assemble dense influence matrices by quadrature of paper Eqs. 8,
10, 12 and 13 and compare them with the library's Fourier/FFT operators.
*/
#ifndef VEHL_GREENS_H
#define VEHL_GREENS_H
typedef enum { GF_BEARING, GF_JOURNAL, GF_JOURNAL_PRINTED_ARG, GF_HALFPLANE } gf_kind;
/* G(theta) * E [m/m per Pa... dimensionless per radian]: outward radial displacement at
   angle theta from a unit line load at 0, divided by 1/E; the journal uses the corrected sign
   and A' = -A, GF_JOURNAL_PRINTED_ARG the printed principal branch of A'. */
double gf_eval(gf_kind k, double theta, double nu, double R);
/* element integral R int_{theta - h/2}^{theta + h/2} G(u) du by adaptive quadrature (GSL) */
double gf_element_quad(gf_kind k, double theta, double h, double nu, double R);
/* the same in closed form (bearing and journal, corrected) */
double gf_element_exact(gf_kind k, double theta, double h, double nu, double R);
#endif
