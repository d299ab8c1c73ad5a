/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_material.c: Prony-series creep compliance in steady rotation (paper Eq. 3, MODEL.md s. 4)
*/
#include "vehl_material.h"
#include "vehl_error.h"
#include <math.h>
#include <string.h>

vehl_material vehl_material_rigid(void)
{
  vehl_material m;
  memset(&m, 0, sizeof m);
  m.kind = VEHL_RIGID;
  m.nu = 0.3;
  return m;
}

vehl_material vehl_material_elastic(double E, double nu)
{
  vehl_material m = vehl_material_rigid();
  m.kind = VEHL_ELASTIC;
  m.E_inf = E;
  m.nu = nu;
  return m;
}

vehl_material vehl_material_sls(double E0, double E_inf, double tau, double nu)
{
  vehl_material m = vehl_material_elastic(E_inf, nu);
  m.kind = VEHL_VISCOELASTIC;
  m.nterms = 1;
  m.C[0] = 1.0 / E0 - 1.0 / E_inf;
  m.tau[0] = tau;
  return m;
}

double vehl_material_E0(const vehl_material *m)
{
  if (m->kind == VEHL_RIGID) return INFINITY;
  double J0 = 1.0 / m->E_inf;
  if (m->kind == VEHL_VISCOELASTIC)
    for (size_t k = 0; k < m->nterms; k++) J0 += m->C[k];
  return 1.0 / J0;
}

int vehl_material_check(const vehl_material *m, const char *name)
{
  if (!m) VEHL_ERRORF(VEHL_EINVAL, "%s: material is NULL", name);
  if (m->kind == VEHL_RIGID) return VEHL_SUCCESS;
  if (m->kind != VEHL_ELASTIC && m->kind != VEHL_VISCOELASTIC)
    VEHL_ERRORF(VEHL_EINVAL, "%s.kind = %d: must be rigid (0), elastic (1) or viscoelastic (2)",
                name, (int)m->kind);
  if (!isfinite(m->E_inf) || m->E_inf <= 0)
    VEHL_ERRORF(VEHL_EINVAL, "%s.E_inf = %g Pa: the (glassy) modulus must be finite and > 0",
                name, m->E_inf);
  if (!isfinite(m->nu) || m->nu < 0 || m->nu > 0.5)
    VEHL_ERRORF(VEHL_EINVAL, "%s.nu = %g: Poisson's ratio must lie in [0, 0.5]", name, m->nu);
  if (m->kind == VEHL_VISCOELASTIC) {
    if (m->nterms < 1 || m->nterms > VEHL_MAX_PRONY)
      VEHL_ERRORF(VEHL_EINVAL, "%s.nterms = %zu: a viscoelastic body needs 1 to %d Prony terms",
                  name, m->nterms, VEHL_MAX_PRONY);
    for (size_t k = 0; k < m->nterms; k++) {
      if (!isfinite(m->C[k]) || m->C[k] < 0)
        VEHL_ERRORF(VEHL_EINVAL,
                    "%s.C[%zu] = %g 1/Pa: creep coefficients must be finite and >= 0 "
                    "(E_inf >= E0 in a one-term solid)", name, k, m->C[k]);
      if (!isfinite(m->tau[k]) || m->tau[k] <= 0)
        VEHL_ERRORF(VEHL_EINVAL, "%s.tau[%zu] = %g s: retardation times must be finite and > 0",
                    name, k, m->tau[k]);
    }
    if (m->history != VEHL_HISTORY_EXACT && m->history != VEHL_HISTORY_TRUNCATED)
      VEHL_ERRORF(VEHL_EINVAL, "%s.history = %d: must be exact (0) or truncated (1)", name,
                  (int)m->history);
  }
  return VEHL_SUCCESS;
}

double complex vehl_material_compliance(const vehl_material *m, long n, double omega)
{
  return vehl_material_compliance_shift(m, n, omega, 0.0);
}

double complex vehl_material_compliance_shift(const vehl_material *m, long n, double omega,
                                              double Omega)
{
  if (m->kind == VEHL_RIGID) return 0.0;
  double complex J = 1.0 / m->E_inf;
  if (m->kind == VEHL_ELASTIC) return J;
  for (size_t k = 0; k < m->nterms; k++) {
    double f = 1.0;
    /* paper Eq. 6/12: history cut after one revolution, zeta < 2 pi/(|omega| tau) */
    if (m->history == VEHL_HISTORY_TRUNCATED && omega != 0)
      f = -expm1(-2 * M_PI / (fabs(omega) * m->tau[k]));
    J += m->C[k] * f / (1.0 + I * ((double)n * omega + Omega) * m->tau[k]);
  }
  return J;
}
