/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_post.c: post-processing of a converged state, paper Eqs. 16-19 (MODEL.md s. 5)

Forces and torques on the deformed contours (Eqs. 16-17), the shear of Eq. 18, the viscoelastic
dissipation of Eq. 19 and its n = 1 (rotating net force) part, the power balance, the film's mass
flux and the extrema.
*/
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* vertex of the parabola through (-1, a), (0, b), (1, c): offset and value */
static void parabola(double a, double b, double c, double *off, double *val)
{
  double den = a - 2 * b + c;
  if (den == 0) { *off = 0; *val = b; return; }
  double d = 0.5 * (a - c) / den;
  if (d > 0.5) d = 0.5;
  if (d < -0.5) d = -0.5;
  *off = d;
  *val = b - 0.25 * (a - c) * d;
}

/* Post-processing, paper Eqs. 16-19 (MODEL.md s. 5); all surface integrals use the film arc
   length s = R_B theta of Eq. 14, so that the discrete power balance is exact. */
int vehl_solver_result(vehl_workspace *w, vehl_result *res)
{
  const size_t N = w->N;
  const vehl_params *P = &w->par;
  const double RB = P->R_B, RJ = P->R_B - P->c, c = P->c, dth = w->dth, ds = RB * dth;
  const double vB = P->omega_B * RB, vJ = P->omega_J * RJ;
  const int ehl = P->mode == VEHL_MODE_EHL;
  const int jfo = vehl_ws_jfo(w);
  for (size_t i = 0; i < N; i++) {
    res->theta[i] = w->th[i];
    res->p[i] = w->ps * (jfo ? vehl_jfo_p(w->x[i]) : w->x[i]);
    if (P->cavitation == VEHL_CAV_GUMBEL && res->p[i] < 0) res->p[i] = 0;
    res->h[i] = c * w->h[i];
  }
  vehl_operator_apply(w->opB, res->p, res->uB);
  vehl_operator_apply(w->opJ, res->p, res->uJ);
  res->ex = c * w->x[N];
  res->ey = c * w->x[N + 1];
  res->eps = hypot(w->x[N], w->x[N + 1]);
  res->attitude = remainder(atan2(res->ey, res->ex) - P->load_angle, 2 * M_PI);
  res->u_bar = w->ubar;
  res->hersey = ehl ? P->eta * w->ubar * RB / P->W : 0;
  /* extrema */
  size_t imin = 0, imax = 0;
  for (size_t i = 1; i < N; i++) {
    if (res->h[i] < res->h[imin]) imin = i;
    if (res->p[i] > res->p[imax]) imax = i;
  }
  double off, val;
  parabola(res->h[(imin + N - 1) % N], res->h[imin], res->h[(imin + 1) % N], &off, &val);
  /* dry contact: no parabola through the contact edge's kink (vehl_ws_validity_dry) */
  if (!ehl && (res->p[imin] > 0 || res->p[(imin + N - 1) % N] > 0 || res->p[(imin + 1) % N] > 0)) {
    off = 0;
    val = res->h[imin];
  }
  res->h_min = val;
  res->theta_h_min = vehl_wrap_angle(w->th[imin] + off * dth);
  parabola(res->p[(imax + N - 1) % N], res->p[imax], res->p[(imax + 1) % N], &off, &val);
  res->p_max = val;
  res->theta_p_max = vehl_wrap_angle(w->th[imax] + off * dth);
  /* pressure force on the journal, and on the bearing (opposite) */
  double Fx = 0, Fy = 0;
  for (size_t i = 0; i < N; i++) { Fx -= res->p[i] * w->cs[i] * ds; Fy -= res->p[i] * w->sn[i] * ds; }
  res->Fp[0] = Fx;
  res->Fp[1] = Fy;
  /* shear (Eq. 18), Poiseuille part at the arc ends with the flux's film, Couette at centres */
  double TB = 0, TJ = 0, Dfilm = 0, Ftx = 0, Fty = 0;
  for (size_t i = 0; i < N; i++) {
    size_t ip = (i + 1) % N, im = (i + N - 1) % N;
    double hi = res->h[i];
    int film_here = P->couette_full || !ehl || !w->act[i] || i == w->rey.supply || res->p[i] > 0;
    /* JFO with couette = film: the Couette shear of the liquid fraction theta of the gap */
    double fw = (jfo && !P->couette_full) ? vehl_jfo_theta(w->x[i]) : (film_here ? 1.0 : 0.0);
    double couette = ehl ? fw * P->eta * (vB - vJ) / hi : 0.0;
    double dpp = (res->p[ip] - res->p[i]) / ds, dpm = (res->p[i] - res->p[im]) / ds;
    double hp = 0.5 * (hi + res->h[ip]), hm = 0.5 * (hi + res->h[im]);
    double pois = ehl ? -0.25 * (hp * dpp + hm * dpm) : 0.0; /* -(h/2) dp/ds, mean of the ends */
    res->tauB[i] = pois - couette;
    res->tauJ[i] = pois + couette;
    if (ehl) {
      /* torque: Poiseuille at the end i+1/2 (counted once), Couette at the centre */
      TB += RB * (-0.5 * hp * dpp - couette) * ds;
      TJ += RJ * (-0.5 * hp * dpp + couette) * ds;
      Dfilm += (P->eta * (vB - vJ) * (vB - vJ) / hi * fw +
                hp * hp * hp / (12 * P->eta) * dpp * dpp) * ds;
      Ftx += -res->tauJ[i] * w->sn[i] * ds;
      Fty += res->tauJ[i] * w->cs[i] * ds;
    }
  }
  res->Ft[0] = Ftx;
  res->Ft[1] = Fty;
  /* pressure torques on the deformed contours = hysteresis (Eq. 19, exact for arc-wise p) */
  double sB = 0, sJ = 0;
  if (!vehl_operator_is_zero(w->opB)) {
    vehl_operator_apply_edge(w->opB, res->p, w->tmp);
    for (size_t i = 0; i < N; i++) sB += res->p[i] * w->tmp[i];
  }
  if (!vehl_operator_is_zero(w->opJ)) {
    vehl_operator_apply_edge(w->opJ, res->p, w->tmp);
    for (size_t i = 0; i < N; i++) sJ += res->p[i] * w->tmp[i];
  }
  /* bearing: torque of p on the contour (R + u) e_r is -R int p u' dtheta; journal: +R int p u' */
  TB += -RB * sB;
  TJ += RJ * sJ;
  res->T_B = TB;
  res->T_J = TJ;
  res->T_J_O = TJ + res->ex * (Fy + Fty) - res->ey * (Fx + Ftx);
  res->P_vd_B = P->omega_B * RB * sB;
  res->P_vd_J = -P->omega_J * RJ * sJ; /* Eq. 19 with the inward displacement of the journal */
  res->P_in = -P->omega_B * TB - P->omega_J * TJ;
  res->D_film = Dfilm;
  /* resisting torque parameters: positive when the torque opposes the body's rotation; a body
     at rest is rated against the other body's rotation (Raimondi-Boyd) */
  double sBr = P->omega_B != 0 ? (P->omega_B > 0 ? 1 : -1) : -(P->omega_J >= 0 ? 1 : -1);
  double sJr = P->omega_J != 0 ? (P->omega_J > 0 ? 1 : -1) : -(P->omega_B >= 0 ? 1 : -1);
  res->chi_B = -sBr * TB / (P->W * RB);
  res->chi_J = -sJr * TJ / (P->W * RB);
  res->chi_vB = P->omega_B != 0 ? res->P_vd_B / (fabs(P->omega_B) * P->W * RB) : 0;
  res->chi_vJ = P->omega_J != 0 ? res->P_vd_J / (fabs(P->omega_J) * P->W * RB) : 0;
  /* the n = 1 part of the dissipation: 2 pi R |P_1|^2 (-2 Im gt_1) with P_1 the first Fourier
     coefficient of the arc-wise pressure (MODEL.md s. 3: the hysteresis of the rotating net
     force, a rigid translation of the body that lags the force) */
  {
    double complex P1 = 0;
    for (size_t i = 0; i < N; i++) P1 += res->p[i] * cexp(-I * w->th[i]);
    P1 *= sin(M_PI / N) / M_PI; /* (1/N) sinc(pi/N) */
    const double a2 = creal(P1) * creal(P1) + cimag(P1) * cimag(P1);
    const double LrefB = P->n1 == VEHL_N1_PAPER ? 1.0 : P->housing_radius;
    const double LrefJ = P->n1 == VEHL_N1_PAPER ? 1.0 : RJ;
    /* a liner in its housing (issue 15): the physical n = 1 mode, no length unit */
    const double g1B = P->liner_thickness > 0
                           ? vehl_liner_g(1, P->bearing.nu, RB, RB + P->liner_thickness)
                           : vehl_kernel_g(P->bearing_kernel, 1, P->bearing.nu, RB, LrefB);
    double complex gB = g1B * vehl_material_compliance(&P->bearing, 1, P->omega_B);
    double complex gJ = vehl_kernel_g(VEHL_KERNEL_JOURNAL, 1, P->journal.nu, RJ, LrefJ) *
                        vehl_material_compliance(&P->journal, 1, P->omega_J);
    res->P_vd_B_n1 = P->omega_B * RB * 2 * M_PI * RB * a2 * (-2 * cimag(gB));
    res->P_vd_J_n1 = -P->omega_J * RJ * 2 * M_PI * RJ * a2 * (-2 * cimag(gJ));
    res->chi_vB_no_n1 = P->omega_B != 0 ? (res->P_vd_B - res->P_vd_B_n1) / (fabs(P->omega_B) * P->W * RB) : 0;
    res->chi_vJ_no_n1 = P->omega_J != 0 ? (res->P_vd_J - res->P_vd_J_n1) / (fabs(P->omega_J) * P->W * RB) : 0;
  }
  /* pressure resultant on the bearing and its moment arm about O */
  res->theta_app = vehl_wrap_angle(atan2(-Fy, -Fx));
  res->arm = -RB * sB / hypot(Fx, Fy);
  /* flux in the full film, at arc ends between two pressurised (non-supply) arcs */
  res->q_film = 0;
  res->q_dev = 0;
  res->theta_film_end = NAN;
  if (ehl) {
    double qs = 0, qmin = INFINITY, qmax = -INFINITY;
    size_t nq = 0;
    for (size_t i = 0; i < N; i++) {
      size_t ip = (i + 1) % N;
      if (res->p[i] <= 0 || res->p[ip] <= 0 || i == w->rey.supply || ip == w->rey.supply) continue;
      double hp = 0.5 * (res->h[i] + res->h[ip]);
      double q = -hp * hp * hp / (12 * P->eta) * (res->p[ip] - res->p[i]) / ds + w->ubar * hp;
      qs += q; nq++;
      qmin = fmin(qmin, q); qmax = fmax(qmax, q);
    }
    if (nq) { res->q_film = qs / nq; res->q_dev = fmax(qmax - res->q_film, res->q_film - qmin); }
    /* film end: walk downstream (flow direction) from the peak to the first zero pressure */
    long step = w->rey.sg > 0 ? 1 : -1;
    size_t i = imax;
    for (size_t k = 0; k < N; k++) {
      size_t j = (size_t)(((long)i + step + (long)N) % (long)N);
      if (res->p[j] <= 0) {
        if (j != w->rey.supply && P->cavitation == VEHL_CAV_REYNOLDS)
          res->theta_film_end = vehl_wrap_angle(0.5 * (w->th[i] + w->th[i] + step * dth));
        break;
      }
      i = j;
    }
  }
  /* dry mode: contact half-angle (vehl_dry.c) */
  res->contact_half_angle = ehl ? 0 : vehl_ws_contact_half_angle(w, res, imax);
  /* JFO: film fraction, fronts, fluxes and the mass balance replace the Reynolds ones */
  if (jfo) return vehl_ws_jfo_post(w, res);
  return VEHL_SUCCESS;
}
