/*
# greens.c: paper Eqs. 8 and 10 in real space, element integrals by quadrature and closed form

Eq. 8 (bearing): G = (1+nu)/(2 pi) [-kappa/(kappa+1) (2 ln R + 1) cos t - (kappa+1)/2 B cos t
                 + (kappa-1) A sin t],  A = arg(1/2 - i/2 cot(t/2)),  B = 2 ln|2 sin(t/2)|.
Eq. 10 (journal, printed positive inward): G = (1+nu)/(2 pi) [(1 - (kappa^2+1) ln R)/(kappa+1)
                 cos t - cos t - (kappa+1)/2 + (kappa-1) A' sin t - (kappa+1)/2 B cos t];
MODEL.md: outward = minus this, with A' = -A (the printed principal branch is kept as a
separate kind to show what it gets wrong).
*/
#include "greens.h"
#include <complex.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>

static double wrap2pi(double t)
{
  t = fmod(t, 2 * M_PI);
  return t < 0 ? t + 2 * M_PI : t;
}

double gf_eval(gf_kind k, double t, double nu, double R)
{
  const double kap = 3 - 4 * nu;
  t = wrap2pi(t);
  const double B = 2 * log(fabs(2 * sin(0.5 * t)));
  const double A = carg(0.5 - 0.5 * I / tan(0.5 * t));
  const double pre = (1 + nu) / (2 * M_PI);
  switch (k) {
  case GF_BEARING:
    return pre * (-kap / (kap + 1) * (2 * log(R) + 1) * cos(t) - 0.5 * (kap + 1) * B * cos(t) +
                  (kap - 1) * A * sin(t));
  case GF_JOURNAL:
  case GF_JOURNAL_PRINTED_ARG: {
    double Ap = k == GF_JOURNAL ? -A : carg(-0.5 - 0.5 * I / tan(0.5 * t));
    double inward = pre * ((1 - (kap * kap + 1) * log(R)) / (kap + 1) * cos(t) - cos(t) -
                           0.5 * (kap + 1) + (kap - 1) * Ap * sin(t) - 0.5 * (kap + 1) * B * cos(t));
    return -inward;
  }
  case GF_HALFPLANE: /* Flamant with chord 2 R |sin(t/2)|, reference length R */
    return -(2 * (1 - nu * nu) / M_PI) * log(fabs(2 * sin(0.5 * t)));
  }
  return NAN;
}

typedef struct { gf_kind k; double nu, R; } gf_ctx;
static double integrand(double t, void *p)
{
  const gf_ctx *c = p;
  return gf_eval(c->k, t, c->nu, c->R);
}

double gf_element_quad(gf_kind k, double theta, double h, double nu, double R)
{
  gf_ctx c = {k, nu, R};
  gsl_function F = {integrand, &c};
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(2000);
  double a = theta - 0.5 * h, b = theta + 0.5 * h, res = 0, err;
  /* break at every multiple of 2 pi inside (log singularity, jump of A) */
  double pts[4];
  size_t np = 0;
  pts[np++] = a;
  for (double m = ceil(a / (2 * M_PI)) * 2 * M_PI; m < b; m += 2 * M_PI)
    if (m > a) pts[np++] = m;
  pts[np++] = b;
  for (size_t s = 0; s + 1 < np; s++) {
    double r;
    gsl_set_error_handler_off();
    gsl_integration_qags(&F, pts[s], pts[s + 1], 1e-16, 1e-13, 2000, ws, &r, &err);
    res += r;
  }
  gsl_integration_workspace_free(ws);
  return R * res;
}

/* antiderivatives on (0, 2 pi) */
static double F_cos(double t) { return sin(t); }
static double F_Bcos(double t)
{
  double s = sin(0.5 * t);
  return (s > 0 ? 2 * sin(t) * log(2 * s) : 0) - t - sin(t);
}
static double F_Asin(double t) { return -0.5 * (t - M_PI) * cos(t) + 0.5 * sin(t); }

static double exact_piece(gf_kind k, double a, double b, double nu, double R)
{
  /* 0 <= a < b <= 2 pi */
  const double kap = 3 - 4 * nu, pre = (1 + nu) / (2 * M_PI);
  double Ic = F_cos(b) - F_cos(a), IB = F_Bcos(b) - F_Bcos(a), IA = F_Asin(b) - F_Asin(a);
  if (k == GF_BEARING)
    return pre * (-kap / (kap + 1) * (2 * log(R) + 1) * Ic - 0.5 * (kap + 1) * IB + (kap - 1) * IA);
  /* journal, outward, A' = -A */
  return -pre * (((1 - (kap * kap + 1) * log(R)) / (kap + 1) - 1) * Ic - 0.5 * (kap + 1) * (b - a) -
                 (kap - 1) * IA - 0.5 * (kap + 1) * IB);
}

double gf_element_exact(gf_kind k, double theta, double h, double nu, double R)
{
  double a = wrap2pi(theta - 0.5 * h), b = a + h;
  double v;
  if (b <= 2 * M_PI) v = exact_piece(k, a, b, nu, R);
  else v = exact_piece(k, a, 2 * M_PI, nu, R) + exact_piece(k, 0, b - 2 * M_PI, nu, R);
  return R * v;
}
