/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_dry.c: dry contact (the gap complementarity gap >= 0, p >= 0, p gap = 0)

The same compliance operators as the lubricated problem, with the gap in place of Reynolds
(vehl_system.c); here the start (the pin-in-hole closed form of data/reference/pin_in_hole.csv,
then rigid interference), the validity of a dry answer (eccentricity, resolved contact, no
negative gap) and the contact edge of the result.
*/
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VEHL_DRY_GAP_TOL 1e-6 /* most negative gap accepted, in units of c (round-off) */

/* dry guess: no pressure, the journal pushed into the bearing by `depth` (fraction of c) */
void vehl_ws_guess_dry_depth(vehl_workspace *w, double depth)
{
  const size_t N = w->N;
  memset(w->x, 0, N * sizeof(double));
  w->x[N] = (1 + depth) * w->wx;
  w->x[N + 1] = (1 + depth) * w->wy;
}

/* dry guess from the pin-in-hole closed form (MODEL.md; data/reference/pin_in_hole.csv):
   Pt = W/(E_c c) = pi b^2 (1 + b^2), b = tan(a/2), with 1/E_c the sum of the bodies'
   (1 - nu^2)/E_0; an elliptic pressure on the arc +-a, and the eccentricity that closes the gap
   at the arc centre */
static void guess_dry_hertz(vehl_workspace *w)
{
  const size_t N = w->N;
  const vehl_params *P = &w->par;
  double iEc = 0;
  if (P->bearing.kind != VEHL_RIGID)
    iEc += (1 - P->bearing.nu * P->bearing.nu) / vehl_material_E0(&P->bearing);
  if (P->journal.kind != VEHL_RIGID)
    iEc += (1 - P->journal.nu * P->journal.nu) / vehl_material_E0(&P->journal);
  const double Pt = P->W * iEc / P->c;
  const double b2 = 0.5 * (-1 + sqrt(1 + 4 * Pt / M_PI));
  const double a = 2 * atan(sqrt(b2));
  double Lx = 0, Ly = 0;
  for (size_t i = 0; i < N; i++) {
    double psi = remainder(w->th[i] - P->load_angle, 2 * M_PI);
    w->x[i] = fabs(psi) < a ? sqrt(1 - (psi / a) * (psi / a)) : 0.0;
    Lx += w->x[i] * w->cs[i];
    Ly += w->x[i] * w->sn[i];
  }
  double proj = 0.5 * w->dth * (Lx * w->wx + Ly * w->wy);
  if (proj > 0)
    for (size_t i = 0; i < N; i++) w->x[i] /= proj;
  w->x[N] = w->x[N + 1] = 0;
  vehl_ws_film(w, w->x, w->h); /* = 1 + Mt p at e = 0 */
  size_t ic = (size_t)floor(vehl_wrap_angle(P->load_angle) / w->dth) % N;
  double depth = w->h[ic] - 1; /* closes the gap at the centre: 1 - |e| + (Mt p)_c = 0 */
  w->x[N] = (1 + depth) * w->wx;
  w->x[N + 1] = (1 + depth) * w->wy;
}

/* The dry solve: a guess from the closed form, then (if that fails) from deep to shallow rigid
   interference: the active-set iteration shrinks an oversized contact arc only slowly. */
int vehl_ws_solve_dry(vehl_workspace *w, vehl_result *res)
{
  int st;
  guess_dry_hertz(w);
  vehl_ws_refresh(w);
  st = vehl_ws_newton(w, w->opt.max_iter);
  for (double depth = 0.02; st != VEHL_SUCCESS && depth > 1e-7; depth *= 0.1) {
    vehl_ws_guess_dry_depth(w, depth);
    vehl_ws_refresh(w);
    st = vehl_ws_newton(w, w->opt.max_iter);
  }
  return vehl_ws_finish(w, st, res, "dry contact");
}

/* A dry answer the linearised contact model can stand behind: the journal centre within
   e_max_valid R_B (the small-gap geometry), a contact arc of at least VEHL_DRY_MIN_ARCS loaded
   arcs (the edge fit and the peak need them; measured: F = 1e-12 gave one loaded arc and an
   interpolated gap of -3e-4 c), and no gap below zero, at the arcs or at the parabolic minimum
   that post-processing reports. */
int vehl_ws_validity_dry(vehl_workspace *w, int report)
{
  const size_t N = w->N;
  const vehl_params *P = &w->par;
  const double e = hypot(w->x[N], w->x[N + 1]) * P->c;
  if (!(e <= w->opt.e_max_valid * P->R_B)) {
    if (report)
      vehl_errorf(__FILE__, __LINE__, VEHL_EOUTOFMODEL,
                  "dry contact: eccentricity e/R_B = %.3g (%.3g clearances) exceeds the "
                  "linearised contact model's e_max_valid = %.3g at W = %g N/m: no result",
                  e / P->R_B, e / P->c, w->opt.e_max_valid, P->W);
    return VEHL_EOUTOFMODEL;
  }
  size_t loaded = 0, imin = 0;
  for (size_t i = 0; i < N; i++) {
    loaded += w->x[i] > 0;
    if (w->h[i] < w->h[imin]) imin = i;
  }
  if (loaded < VEHL_DRY_MIN_ARCS) {
    if (report)
      vehl_errorf(__FILE__, __LINE__, VEHL_EOUTOFMODEL,
                  "dry contact: the contact spans %zu arc%s of N = %zu, fewer than %d: not "
                  "resolved by the grid (refine N about %zu-fold or raise the load W = %g N/m): "
                  "no result", loaded, loaded == 1 ? "" : "s", N, VEHL_DRY_MIN_ARCS,
                  loaded ? (VEHL_DRY_MIN_ARCS + loaded - 1) / loaded : (size_t)VEHL_DRY_MIN_ARCS,
                  P->W);
    return VEHL_EOUTOFMODEL;
  }
  /* the smallest gap: at the arcs, and between arcs at the parabolic minimum through a separated
     local minimum (as vehl_post.c reports h_min). Not through an arc next to the contact: the
     gap has a (theta - a)^(3/2) kink at the edge, and the parabola through (g_out, 0, 0) dips to
     about -g_out/8 (measured: -4.4e-6 c at the edge of the SS, a = 20 deg contact, N = 4096,
     which the arc at the edge or one inside the contact became the smallest gap by round-off,
     depending on the BLAS thread count) */
  double gmin = w->h[imin];
  for (size_t i = 0; i < N; i++) {
    const size_t im = (i + N - 1) % N, ip = (i + 1) % N;
    if (w->x[i] > 0 || w->x[im] > 0 || w->x[ip] > 0) continue;
    const double a = w->h[im], b = w->h[i], c = w->h[ip];
    if (!(b <= a && b <= c)) continue;
    const double den = a - 2 * b + c;
    double d = den != 0 ? 0.5 * (a - c) / den : 0;
    d = d > 0.5 ? 0.5 : d < -0.5 ? -0.5 : d;
    const double g = b - 0.25 * (a - c) * d;
    if (g < gmin) { gmin = g; imin = i; }
  }
  if (gmin < -VEHL_DRY_GAP_TOL) {
    if (report)
      vehl_errorf(__FILE__, __LINE__, VEHL_EOUTOFMODEL,
                  "dry contact: negative gap %.3g c at %.4g deg (bodies interpenetrate beyond "
                  "%.0e c): no result", gmin, w->th[imin] * 180 / M_PI, VEHL_DRY_GAP_TOL);
    return VEHL_EOUTOFMODEL;
  }
  return VEHL_SUCCESS;
}

/* Half-angle of the contact arc [rad], from the contiguous loaded arcs lo..hi around the
   pressure peak imax. */
double vehl_ws_contact_half_angle(const vehl_workspace *w, const vehl_result *res, size_t imax)
{
  const size_t N = w->N;
  const double dth = w->dth;
  size_t ic = imax, lo = ic, hi = ic;
  while (res->p[(lo + N - 1) % N] > 0 && (ic + N - lo) % N < N / 2) lo = (lo + N - 1) % N;
  while (res->p[(hi + 1) % N] > 0 && (hi + N - ic) % N < N / 2) hi = (hi + 1) % N;
  /* the gap outside grows like (theta - a)^(3/2): a linear fit of g^(2/3) on the arcs 2..5
     beyond the edge, extrapolated to zero. Measured against the closed form (tests/test_dry.c)
     it scatters by about Delta/50 with the grid position of the edge; a quadratic fit of p^2
     inside (tried first) scattered by Delta/6. */
  double gedge[2];
  for (int side = 0; side < 2; side++) {
    size_t e0 = side ? hi : lo;
    long dir = side ? 1 : -1; /* outward */
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int np = 0;
    for (long k = 2; k <= 5; k++) {
      size_t j = (size_t)(((long)e0 + dir * k + (long)N) % (long)N);
      double g = res->h[j];
      if (!(g > 0)) continue;
      double y = cbrt(g * g), x = (double)k;
      sx += x; sy += y; sxx += x * x; sxy += x * y; np++;
    }
    double t0 = 0.5;
    if (np >= 3) {
      double b = (np * sxy - sx * sy) / (np * sxx - sx * sx), a = (sy - b * sx) / np;
      if (b > 0) t0 = -a / b;
      if (!(t0 > -0.5 && t0 < 1.5)) t0 = 0.5;
    }
    gedge[side] = t0; /* arcs outward from the outermost contact arc */
  }
  /* width: centres lo..hi span (hi - lo) arcs; each edge lies t0 arcs beyond its end arc */
  return 0.5 * ((double)((hi + N - lo) % N) + gedge[0] + gedge[1]) * dth;
}
