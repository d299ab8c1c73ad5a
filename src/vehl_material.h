/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_material: rigid, elastic and linear viscoelastic solids

Paper Eq. 3: creep function `J(t) = 1/E_inf + sum_k C_k (1 - exp(-t/tau_k))` (Prony series,
any number of terms). In steady rotation at `omega` a body sees Fourier mode n of the stationary
pressure at frequency `n omega`; its complex compliance (MODEL.md section 4) is

    Jhat_n = 1/E_inf + sum_k C_k f_k / (1 + i n omega tau_k)

for the `e^{i n theta}` coefficient in the laboratory frame, with `f_k = 1` for the exact
periodic history and `f_k = 1 - exp(-2 pi / (|omega| tau_k))` for the paper's one-revolution
truncation of Eqs. 6 and 12 (kept as an option, `VEHL_HISTORY_TRUNCATED`).
*/
#ifndef VEHL_MATERIAL_H
#define VEHL_MATERIAL_H
#include <complex.h>
#include <stddef.h>

#define VEHL_MAX_PRONY 32

typedef enum { VEHL_RIGID = 0, VEHL_ELASTIC = 1, VEHL_VISCOELASTIC = 2 } vehl_material_kind;
typedef enum { VEHL_HISTORY_EXACT = 0, VEHL_HISTORY_TRUNCATED = 1 } vehl_history;

typedef struct {
  vehl_material_kind kind;
  double E_inf;              /* glassy modulus E_inf [Pa]; the modulus E for an elastic body */
  double nu;                 /* Poisson's ratio [-], plane strain, in [0, 0.5] */
  size_t nterms;             /* number of Prony terms (viscoelastic only) */
  double C[VEHL_MAX_PRONY];  /* creep coefficients C_k [1/Pa], paper Eq. 3 */
  double tau[VEHL_MAX_PRONY];/* retardation (creep) times tau_k [s], paper Eq. 3 */
  vehl_history history;      /* exact periodic history (default) or paper's truncation */
} vehl_material;

vehl_material vehl_material_rigid(void);
/* Elastic body: modulus E [Pa], Poisson nu [-] */
vehl_material vehl_material_elastic(double E, double nu);
/* One-term (standard linear solid) viscoelastic body: rubbery E0 [Pa], glassy E_inf [Pa],
   retardation time tau [s], Poisson nu; C = 1/E0 - 1/E_inf (paper Eq. 3). */
vehl_material vehl_material_sls(double E0, double E_inf, double tau, double nu);
/* Rubbery (zero-frequency) modulus E0 = 1/(1/E_inf + sum C_k) [Pa]; E for elastic; inf for rigid */
double vehl_material_E0(const vehl_material *m);
/* Check every field; `name` ("bearing", "journal") prefixes the error message. */
int vehl_material_check(const vehl_material *m, const char *name);
/* Compliance Jhat_n [1/Pa] of mode n for a body rotating at omega [rad/s]. 0 for rigid. */
double complex vehl_material_compliance(const vehl_material *m, long n, double omega);
/* The same for a perturbation e^{i(n theta + Omega t)} in the laboratory frame (MODEL.md s. 7): the
   material, moving at omega, sees it at frequency n omega + Omega [rad/s]; Omega = 0 is the steady
   compliance above (the history factor of VEHL_HISTORY_TRUNCATED stays that of omega). */
double complex vehl_material_compliance_shift(const vehl_material *m, long n, double omega,
                                              double Omega);

#endif
