/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_system.c: the coupled equations of the state x = (pt, et) (paper Eqs. 11, 14, 15)

Film `ht = 1 - et_x cos(theta) - et_y sin(theta) + Mt pt` (MODEL.md s. 2; Mt the film compliance
L_B - L_J scaled by p_s/c), the complementarity residual of every arc (Reynolds on the film,
vehl_reynolds.h; or in dry mode the gap complementarity `min(pt, gap/d0)`), and the two load rows.
The merit is half the squared 2-norm of the residual, the reported residual its inf-norm
(a NaN anywhere makes it NaN, which no test passes).

`vehl_ws_validity_model` is the last gate before a state becomes a result: a finite state and
film, the residual at the target load within tol (and within VEHL_TOL_MAX whatever the residual
floor), and in dry mode the checks of vehl_dry.c (eccentricity, resolved contact, no gap below
zero). Every refusal is a status with a message, never a result.
*/
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* film ht of the state x (into hout[0, N)), and in hout[N, 2N) the rounding error of each
   ht_i = 1 + delta_i: delta_i - (ht_i - 1), exact (Fast2Sum, |delta_i| < 1). The Reynolds
   residual's Couette difference ht_{i+1} - ht_{i-1} is otherwise rounded against ht ~ 1: an
   error of 1e-16 in r_i, 1e-16 dth / (|K| ht^2) in the residual r/d, and K ~ W, so at light loads
   that floor passed the tolerance (HS, F = 3e-13: stalled at 2.16e-10 against tol 1e-10, eps = 2e-9;
   F = 1e-13 converged by chance). With the error kept the difference is exact to the rounding of
   delta itself (vehl_reynolds_arc_lo). */
void vehl_ws_film(vehl_workspace *w, const double *x, double *hout)
{
  const size_t N = w->N;
  vehl_operator_apply(w->opM, vehl_ws_pressure(w, x), hout); /* Mt without the p_s/c factor */
  const double f = w->ps / w->par.c;
  for (size_t i = 0; i < N; i++) {
    const double delta = -x[N] * w->cs[i] - x[N + 1] * w->sn[i] + f * hout[i];
    const double h = 1.0 + delta;
    hout[i] = h;
    hout[N + i] = fabs(delta) < 1 ? delta - (h - 1.0) : 0.0;
  }
}

double vehl_ws_hmin(const double *h, size_t N)
{
  double m = h[0];
  for (size_t i = 1; i < N; i++) m = h[i] < m ? h[i] : m;
  return m;
}

/* residuals of state x with film hf: r, d (into w->r, w->d when store), phi, merit */
double vehl_ws_residual(vehl_workspace *w, const double *x, const double *hf, double *phi,
                       int store, double *resid_inf)
{
  const size_t N = w->N;
  double merit = 0, rinf = 0;
  if (vehl_ws_jfo(w)) { /* JFO: mass balance r/d off the groove, x - p_groove on it */
    for (size_t i = 0; i < N; i++) {
      double ri, di;
      vehl_reynolds_jfo_arc(&w->rey, hf, x, i, &ri, &di);
      if (store) { w->r[i] = ri; w->d[i] = di; }
      phi[i] = vehl_reynolds_jfo_phi(&w->rey, i, x[i], ri, di);
    }
  } else if (w->par.mode == VEHL_MODE_EHL) {
    for (size_t i = 0; i < N; i++) {
      double ri, di;
      vehl_reynolds_arc_lo(&w->rey, hf, hf + N, x, i, &ri, &di);
      if (store) { w->r[i] = ri; w->d[i] = di; }
      phi[i] = vehl_reynolds_phi(&w->rey, i, x[i], ri, di);
    }
  } else {
    const double d0 = w->ps / w->par.c * vehl_operator_column(w->opM)[0];
    for (size_t i = 0; i < N; i++) {
      if (store) { w->r[i] = hf[i]; w->d[i] = d0; }
      phi[i] = fmin(x[i], hf[i] / d0);
    }
  }
  double Lx = 0, Ly = 0;
  const double *pt = vehl_ws_pressure(w, x);
  for (size_t i = 0; i < N; i++) { Lx += pt[i] * w->cs[i]; Ly += pt[i] * w->sn[i]; }
  phi[N] = w->par.prescribe_e ? 0.0 : 0.5 * w->dth * Lx - w->wx;
  phi[N + 1] = w->par.prescribe_e ? 0.0 : 0.5 * w->dth * Ly - w->wy;
  for (size_t i = 0; i < N + 2; i++) {
    merit += phi[i] * phi[i];
    double a = fabs(phi[i]);
    rinf = (a > rinf || isnan(a)) ? a : rinf; /* a NaN must never pass a residual test: it
                                                  sticks (a > NaN is false) */
  }
  if (resid_inf) *resid_inf = rinf;
  return 0.5 * merit;
}

void vehl_ws_refresh(vehl_workspace *w)
{
  vehl_ws_film(w, w->x, w->h);
  w->merit = vehl_ws_residual(w, w->x, w->h, w->phi, 1, &w->resid);
}

/* The model's own checks, after the EHL film checks (vehl_ws_validity): see the header. With
   `report` (the final state, not a continuation step) the load must be the target load. */
int vehl_ws_validity_model(vehl_workspace *w, int report)
{
  const size_t N = w->N;
  for (size_t i = 0; i < N + 2; i++)
    if (!isfinite(w->x[i]) || (i < N && !isfinite(w->h[i]))) {
      if (report)
        vehl_errorf(__FILE__, __LINE__, VEHL_EDIVERGE, "the state is not finite (%s %zu = %g): "
                    "no result", i < N ? "arc" : "eccentricity row", i < N ? i : i - N,
                    i < N && isfinite(w->x[i]) ? w->h[i] : w->x[i]);
      return VEHL_EDIVERGE;
    }
  const int pass = vehl_solver_test(w, w->opt.tol) == VEHL_SUCCESS;
  if (!pass) {
    if (report)
      vehl_errorf(__FILE__, __LINE__, VEHL_EMAXITER, "the residual %.3e at W = %g N/m is above "
                  "the tolerance %.1e: no result", w->resid, w->par.W, w->opt.tol);
    return VEHL_EMAXITER;
  }
  if (w->par.mode == VEHL_MODE_DRY) { /* the contact first: an unresolved one explains a floor */
    int st = vehl_ws_validity_dry(w, report);
    if (st) return st;
  }
  if (!(w->resid <= VEHL_TOL_MAX)) { /* passed on the dry round-off floor alone */
    if (report)
      vehl_errorf(__FILE__, __LINE__, VEHL_EOUTOFMODEL, "the residual %.3e at W = %g N/m is at "
                  "its round-off floor but above the largest tolerance %g: the one-arc compliance "
                  "is too small against the clearance (load too light for N = %zu): no result",
                  w->resid, w->par.W, VEHL_TOL_MAX, N);
    return VEHL_EOUTOFMODEL;
  }
  if (w->par.mode == VEHL_MODE_EHL && !(vehl_ws_hmin(w->h, N) > 0)) {
    if (report)
      vehl_errorf(__FILE__, __LINE__, VEHL_ENOFILM, "the film cannot carry the load: h_min/c = "
                  "%.3g <= 0 at W = %g N/m", vehl_ws_hmin(w->h, N), w->par.W);
    return VEHL_ENOFILM;
  }
  if (report && !w->par.prescribe_e && w->par.W != w->W_target) {
    vehl_errorf(__FILE__, __LINE__, VEHL_ESTALL, "stopped at W = %g N/m, %.1f %% of the target "
                "load %g N/m: no result", w->par.W, 100 * w->par.W / w->W_target, w->W_target);
    return VEHL_ESTALL;
  }
  return VEHL_SUCCESS;
}
