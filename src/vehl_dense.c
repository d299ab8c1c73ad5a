/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_dense.c: paper Eqs. 8, 10, 12, 13 in real space

Eq. 8 (bearing): G = (1+nu)/(2 pi) [-kappa/(kappa+1) (2 ln(R/L) + 1) cos t - (kappa+1)/2 B cos t
                 + (kappa-1) A sin t],  A = arg(1/2 - i/2 cot(t/2)) = (t - pi)/2 on (0, 2 pi),
                 B = 2 ln|2 sin(t/2)|, L the reference length of the log term (1 m: the paper).
Eq. 10 (journal, printed positive inward): G = (1+nu)/(2 pi) [(1 - (kappa^2+1) ln(R/L))/(kappa+1)
                 cos t - cos t - (kappa+1)/2 + (kappa-1) A' sin t - (kappa+1)/2 B cos t];
outward = minus this with A' = -A (MODEL.md s. 3).
Element integrals use the antiderivatives on (0, 2 pi): int B cos = 2 sin t ln(2 sin(t/2)) - t - sin t,
int A sin = -(t - pi)/2 cos t + sin t / 2; the half-plane's int ln(2 sin(t/2)) = -Cl_2(t).
*/
#include "vehl_dense.h"
#include "vehl_error.h"
#include <complex.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_clausen.h>
#include <math.h>

static double wrap2pi(double t)
{
  t = fmod(t, 2 * M_PI);
  return t < 0 ? t + 2 * M_PI : t;
}

double vehl_dense_green(vehl_kernel k, double t, double nu, double R, double L, int printed)
{
  const double kap = 3 - 4 * nu, pre = (1 + nu) / (2 * M_PI);
  t = wrap2pi(t);
  const double B = 2 * log(fabs(2 * sin(0.5 * t)));
  const double A = carg(0.5 - 0.5 * I / tan(0.5 * t));
  switch (k) {
  case VEHL_KERNEL_BEARING:
    return pre * (-kap / (kap + 1) * (2 * log(R / L) + 1) * cos(t) - 0.5 * (kap + 1) * B * cos(t) +
                  (kap - 1) * A * sin(t));
  case VEHL_KERNEL_JOURNAL: {
    double Ap = printed ? carg(-0.5 - 0.5 * I / tan(0.5 * t)) : -A;
    return -pre * ((1 - (kap * kap + 1) * log(R / L)) / (kap + 1) * cos(t) - cos(t) -
                   0.5 * (kap + 1) + (kap - 1) * Ap * sin(t) - 0.5 * (kap + 1) * B * cos(t));
  }
  case VEHL_KERNEL_HALFPLANE:
    return -(2 * (1 - nu * nu) / M_PI) * log(fabs(2 * sin(0.5 * t)));
  case VEHL_KERNEL_LINER: /* no real-space closed form (tests/test_liner.c sums its modes) */
    break;
  }
  return NAN;
}

static double F_Bcos(double t)
{
  double s = sin(0.5 * t);
  return (s > 0 ? 2 * sin(t) * log(2 * s) : 0) - t - sin(t);
}
static double F_Asin(double t) { return -0.5 * (t - M_PI) * cos(t) + 0.5 * sin(t); }

/* 0 <= a < b <= 2 pi */
static double piece(vehl_kernel k, double a, double b, double nu, double R, double L)
{
  const double kap = 3 - 4 * nu, pre = (1 + nu) / (2 * M_PI);
  const double Ic = sin(b) - sin(a), IB = F_Bcos(b) - F_Bcos(a), IA = F_Asin(b) - F_Asin(a);
  switch (k) {
  case VEHL_KERNEL_BEARING:
    return pre * (-kap / (kap + 1) * (2 * log(R / L) + 1) * Ic - 0.5 * (kap + 1) * IB + (kap - 1) * IA);
  case VEHL_KERNEL_JOURNAL:
    return -pre * (((1 - (kap * kap + 1) * log(R / L)) / (kap + 1) - 1) * Ic - 0.5 * (kap + 1) * (b - a) -
                   (kap - 1) * IA - 0.5 * (kap + 1) * IB);
  case VEHL_KERNEL_HALFPLANE:
    return (2 * (1 - nu * nu) / M_PI) * (gsl_sf_clausen(b) - gsl_sf_clausen(a));
  case VEHL_KERNEL_LINER:
    break;
  }
  return NAN;
}

double vehl_dense_element(vehl_kernel k, double theta, double h, double nu, double R, double L)
{
  double a = wrap2pi(theta - 0.5 * h), b = a + h;
  double v = b <= 2 * M_PI ? piece(k, a, b, nu, R, L)
                           : piece(k, a, 2 * M_PI, nu, R, L) + piece(k, 0, b - 2 * M_PI, nu, R, L);
  return R * v;
}

typedef struct { vehl_kernel k; double nu, R, L; int printed; } gctx;
static double g_integrand(double t, void *p)
{
  const gctx *c = p;
  return vehl_dense_green(c->k, t, c->nu, c->R, c->L, c->printed);
}

double vehl_dense_element_quad(vehl_kernel k, double theta, double h, double nu, double R,
                               double L, int printed)
{
  gctx c = {k, nu, R, L, printed};
  gsl_function F = {g_integrand, &c};
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(2000);
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  double a = theta - 0.5 * h, b = theta + 0.5 * h, res = 0, err;
  double pts[4];
  size_t np = 0;
  pts[np++] = a;
  for (double m = ceil(a / (2 * M_PI)) * 2 * M_PI; m < b; m += 2 * M_PI)
    if (m > a) pts[np++] = m;
  pts[np++] = b;
  for (size_t s = 0; s + 1 < np; s++) {
    double r;
    gsl_integration_qags(&F, pts[s], pts[s + 1], 1e-16, 1e-13, 2000, ws, &r, &err);
    res += r;
  }
  gsl_set_error_handler(old);
  gsl_integration_workspace_free(ws);
  return R * res;
}

typedef struct { vehl_kernel k; double theta, wt, h, nu, R, L; } hctx;
static double h_integrand(double z, void *p)
{
  const hctx *c = p;
  return exp(-z) * vehl_dense_element(c->k, c->theta - c->wt * z, c->h, c->nu, c->R, c->L);
}

int vehl_dense_column(vehl_kernel k, const vehl_material *m, double R, double omega, double L,
                      size_t N, double *col)
{
  int st = vehl_material_check(m, "material");
  if (st) return st;
  if (N < 8) VEHL_ERRORF(VEHL_EINVAL, "N = %zu: at least 8 elements", N);
  const double h = 2 * M_PI / N;
  if (m->kind == VEHL_RIGID) {
    for (size_t j = 0; j < N; j++) col[j] = 0;
    return VEHL_SUCCESS;
  }
  for (size_t j = 0; j < N; j++) col[j] = vehl_dense_element(k, j * h, h, m->nu, R, L) / m->E_inf;
  if (m->kind != VEHL_VISCOELASTIC) return VEHL_SUCCESS;
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(4000);
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  for (size_t q = 0; q < m->nterms; q++) {
    const double wt = omega * m->tau[q];
    if (wt == 0) { /* no motion: the delayed part has relaxed fully */
      for (size_t j = 0; j < N; j++) col[j] += m->C[q] * vehl_dense_element(k, j * h, h, m->nu, R, L);
      continue;
    }
    const double Z = 2 * M_PI / fabs(wt); /* one revolution of history (paper Eq. 12) */
    const double fac = m->history == VEHL_HISTORY_EXACT ? 1 / -expm1(-Z) : 1.0;
    for (size_t j = 0; j < N; j++) {
      hctx c = {k, j * h, wt, h, m->nu, R, L};
      gsl_function F = {h_integrand, &c};
      /* break where theta_j - w z crosses an element edge (+-h/2 mod 2 pi): log kinks */
      double pts[8];
      size_t np = 0;
      pts[np++] = 0;
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        double z = (j * h - sgn * 0.5 * h) / wt;
        z = fmod(z, Z);
        if (z < 0) z += Z;
        if (z > 0 && z < Z) pts[np++] = z;
      }
      pts[np++] = Z;
      for (size_t a = 1; a + 1 < np; a++) /* sort the (at most two) interior points */
        for (size_t b = a + 1; b + 1 < np; b++)
          if (pts[b] < pts[a]) { double t = pts[a]; pts[a] = pts[b]; pts[b] = t; }
      double acc = 0, r, err;
      for (size_t s = 0; s + 1 < np; s++) {
        gsl_integration_qags(&F, pts[s], pts[s + 1], 1e-18, 1e-12, 4000, ws, &r, &err);
        acc += r;
      }
      col[j] += m->C[q] * fac * acc;
    }
  }
  gsl_set_error_handler(old);
  gsl_integration_workspace_free(ws);
  return VEHL_SUCCESS;
}
