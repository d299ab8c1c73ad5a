/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_jfo.c: mass-conserving (Jakobsson-Floberg-Olsson) cavitation in the coupled problem

The JFO model in its complementarity form (Giacopini et al. 2010, Bertocchi et al. 2013,
Almqvist et al. 2014): pressure p >= 0, film fraction 0 <= theta <= 1, p (1 - theta) = 0, and the
mass flux `q = -h^3/(12 eta) dp/ds + u_bar h theta` conserved on every arc outside the supply
groove (scheme and unknown in vehl_reynolds.h: one unknown x_i per arc, pt = max(x, 0),
theta = 1 + min(x, 0); the Couette term upwinded in theta). The groove (vehl_params: centred on
theta_supply, supply_width, supply_pressure) is fully flooded: theta = 1, p = supply_pressure.

The Newton step is the one of vehl_newton.c with the film-fraction unknowns added: the reduced
dense system has a column per arc outside the groove (its pressure's on full-film arcs, with the
film's compliance Mt; its film fraction's on cavitated arcs, only the 3-point stencil) plus the
two eccentricities; the load rows see the pressure columns only. No Newton-Krylov path: JFO is
solved densely (N <= VEHL_JFO_N_MAX, vehl_params.h).

The start (vehl_ws_jfo_solve): the Reynolds solution (supply arc at the groove's centre), then
this Newton from it; with a supply pressure, if that fails, JFO at 0 Pa from it and warm steps
in the supply pressure (pressure_path); last, the load continuation with JFO throughout.

Post-processing: the film fraction, the rupture and reformation angles (arc ends where the film
leaves / regains the full state, walking with the flow from the groove), the cavitated fraction of
the circumference, the flux through the film and its spread (the mass balance: constant on every
arc end outside the groove), and the net flow drawn through the groove. The infinitely long
bearing has no side leakage: in a steady state the film carries the same flux into the groove as
out of it, so the net flow drawn through the groove is zero up to round-off (reported as the
mass balance); the flux passing through the groove is the film's circulating flow.
*/
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int vehl_ws_jfo(const vehl_workspace *w)
{
  return w->par.mode == VEHL_MODE_EHL && w->par.cavitation == VEHL_CAV_JFO;
}

const double *vehl_ws_pressure(vehl_workspace *w, const double *x)
{
  if (!vehl_ws_jfo(w)) return x;
  for (size_t i = 0; i < w->N; i++) w->jp[i] = vehl_jfo_p(x[i]);
  return w->jp;
}

void vehl_ws_jfo_groove(vehl_workspace *w)
{
  const size_t N = w->N;
  const vehl_params *P = &w->par;
  const size_t centre = vehl_supply_arc(P, N);
  size_t ng = (size_t)lround(P->supply_width / w->dth);
  if (ng < 1) ng = 1;
  if (ng > N - 4) ng = N - 4; /* vehl_params_check refuses wider grooves */
  w->rey.ngroove = ng;
  w->rey.supply = (centre + N - (ng - 1) / 2) % N;
  w->rey.p_groove = P->supply_pressure / w->ps;
}

int vehl_ws_jfo_direction(vehl_workspace *w)
{
  const size_t N = w->N;
  const double f = w->ps / w->par.c; /* Mt = f * Mext */
  const int soft = !vehl_operator_is_zero(w->opM);
  const vehl_reynolds *R = &w->rey;
  const double pg = R->p_groove;
  const double *x = w->x, *h = w->h;
  size_t n = 0, ncav = 0;
  w->set_changed = 0;
  for (size_t i = 0; i < N; i++) {
    int g = vehl_reynolds_in_groove(R, i);
    int code = g ? 2 : (x[i] > 0 ? 0 : 1); /* column kind: pressure, film fraction, groove */
    w->act[i] = g;
    if (!g) w->idx[n++] = i;
    if (code == 1) ncav++;
    if (code != w->act_prev[i]) w->set_changed = 1;
    w->act_prev[i] = code;
  }
  w->stats.active = ncav;
  const int pe = w->par.prescribe_e;
  const size_t m = pe ? n : n + 2;
  int st = vehl_ws_ensure_dense(w, m);
  if (st) return st;
  double *A = w->A, *b = w->b;
  memset(A, 0, m * m * sizeof(double));
  /* the groove's values are imposed (x = pg): the state with them, xg, enters the right-hand
     side exactly in the stencil (linear in p and theta at a fixed film) and linearly in the film
     (pressure change dP on the groove through Mt) */
  double *xg = w->tmp, *MdP = w->tmp2;
  int any = 0;
  memcpy(xg, x, N * sizeof(double));
  for (size_t i = 0; i < N; i++) {
    if (!w->act[i]) { MdP[i] = 0; continue; }
    xg[i] = pg;
    MdP[i] = vehl_jfo_p(pg) - vehl_jfo_p(x[i]);
    any |= MdP[i] != 0.0;
  }
  double dPx = 0, dPy = 0;
  for (size_t i = 0; i < N; i++)
    if (w->act[i]) { dPx += w->cs[i] * MdP[i]; dPy += w->sn[i] * MdP[i]; }
  if (any && soft) {
    vehl_operator_apply(w->opM, MdP, w->jp);
    for (size_t i = 0; i < N; i++) MdP[i] = f * w->jp[i];
  } else {
    memset(MdP, 0, N * sizeof(double));
  }
  for (size_t ii = 0; ii < n; ii++) {
    const size_t i = w->idx[ii], ip = (i + 1) % N, im = (i + N - 1) % N;
    double cx[3], Dq[3], rg, dg;
    vehl_reynolds_jfo_row(R, h, x, i, cx, Dq);
    vehl_reynolds_jfo_arc(R, h, xg, i, &rg, &dg);
    b[ii] = -rg - (Dq[0] * MdP[ip] + Dq[1] * MdP[i] + Dq[2] * MdP[im]);
    for (size_t kk = 0; kk < n; kk++) {
      const size_t k = w->idx[kk];
      double v = 0;
      if (soft && x[k] > 0)
        v = f * (Dq[0] * w->Mext[N + ip - k] + Dq[1] * w->Mext[N + i - k] +
                 Dq[2] * w->Mext[N + im - k]);
      if (k == ip) v += cx[0];
      if (k == i) v += cx[1];
      if (k == im) v += cx[2];
      A[kk * m + ii] = v;
    }
    if (pe) continue;
    A[n * m + ii] = -(Dq[0] * w->cs[ip] + Dq[1] * w->cs[i] + Dq[2] * w->cs[im]);
    A[(n + 1) * m + ii] = -(Dq[0] * w->sn[ip] + Dq[1] * w->sn[i] + Dq[2] * w->sn[im]);
  }
  if (!pe) {
    for (size_t kk = 0; kk < n; kk++) {
      const size_t k = w->idx[kk];
      if (!(x[k] > 0)) continue; /* a film-fraction unknown carries no load */
      A[kk * m + n] = 0.5 * w->dth * w->cs[k];
      A[kk * m + n + 1] = 0.5 * w->dth * w->sn[k];
    }
    b[n] = -w->phi[N] - 0.5 * w->dth * dPx;
    b[n + 1] = -w->phi[N + 1] - 0.5 * w->dth * dPy;
  }
  lapack_int info = LAPACKE_dgesv_work(LAPACK_COL_MAJOR, (lapack_int)m, 1, A, (lapack_int)m,
                                       w->ipiv, b, (lapack_int)m);
  w->stats.linear_solves++;
  w->last_m = info == 0 ? m : 0;
  if (info != 0)
    VEHL_ERRORF(VEHL_ESING, "JFO Newton system singular (LAPACK dgesv info = %d, %zu unknown "
                "arcs of which %zu cavitated)", (int)info, n, ncav);
  for (size_t i = 0; i < N; i++) w->dx[i] = w->act[i] ? pg - x[i] : 0.0;
  vehl_ws_scatter_step(w, n, b, pe);
  return VEHL_SUCCESS;
}

int vehl_ws_jfo_post(vehl_workspace *w, vehl_result *res)
{
  const size_t N = w->N;
  const vehl_reynolds *R = &w->rey;
  const double *x = w->x, qs = w->ubar * w->par.c; /* q = u_bar c qt */
  double tmin = 1;
  size_t ncav = 0;
  for (size_t i = 0; i < N; i++) {
    res->film[i] = vehl_jfo_theta(x[i]);
    tmin = fmin(tmin, res->film[i]);
    if (x[i] < 0) ncav++;
  }
  res->cavitated_fraction = (double)ncav / (double)N;
  res->film_fraction_min = tmin;
  /* fluxes at the arc ends: every end but those inside the groove carries the same flux */
  const size_t s = R->supply, ng = R->ngroove ? R->ngroove : 1;
  double qsum = 0, qmin = INFINITY, qmax = -INFINITY;
  size_t nq = 0;
  for (size_t j = ng - 1; j < N; j++) { /* end after the arc s + j: from the groove's last arc on */
    const size_t i = (s + j) % N;
    double q = qs * vehl_reynolds_jfo_flux(R, w->h, x, i);
    qsum += q; nq++;
    qmin = fmin(qmin, q); qmax = fmax(qmax, q);
  }
  res->q_film = qsum / (double)nq;
  res->q_dev = fmax(qmax - res->q_film, res->q_film - qmin);
  /* net outflow of the groove: the flux leaving through its CCW end minus the flux entering at
     its CW end (zero in a steady state without side leakage) */
  const double q_plus = qs * vehl_reynolds_jfo_flux(R, w->h, x, (s + ng - 1) % N);
  const double q_minus = qs * vehl_reynolds_jfo_flux(R, w->h, x, (s + N - 1) % N);
  res->q_groove = q_plus - q_minus;
  res->q_through = 0.5 * (q_plus + q_minus);
  /* fronts, walking with the flow from the groove's downstream end */
  res->theta_rupture = NAN;
  res->theta_reform = NAN;
  res->cavities = 0;
  const long step = R->sg > 0 ? 1 : -1;
  long i0 = step > 0 ? (long)((s + ng - 1) % N) : (long)s; /* last groove arc in flow order */
  int cav = 0;
  for (size_t k = 1; k <= N - ng + 1; k++) {
    const size_t i = (size_t)((i0 + step * (long)k) % (long)N + (long)N) % N;
    const size_t iprev = (size_t)(((long)i - step) % (long)N + (long)N) % N;
    /* the arc end between iprev and i (upstream -> downstream) */
    const double ang = vehl_wrap_angle((step > 0 ? (double)i : (double)iprev) * w->dth);
    const int g = vehl_reynolds_in_groove(R, i);
    const int c_here = !g && x[i] < 0;
    if (c_here && !cav) {
      if (!res->cavities) res->theta_rupture = ang;
      res->cavities++;
      cav = 1;
    } else if (!c_here && cav) {
      if (res->cavities == 1) res->theta_reform = ang;
      cav = 0;
    }
    if (g) break;
  }
  res->theta_film_end = res->theta_rupture;
  if (tmin < 0)
    VEHL_ERRORF(VEHL_EOUTOFMODEL, "JFO: film fraction %.3g < 0 (the state is not physical; "
                "residual %.3e)", tmin, w->resid);
  return VEHL_SUCCESS;
}

/* The supply pressure's path (audit, session 10: rigid bodies, W = 50 N/m, a one-arc groove at
   2000 Pa, N = 512: the Newton from the Reynolds solution crawled, one arc changing state an
   iteration at steps of 1/1024, since the Reynolds film is cavitated on 212 arcs and this one on
   about 48; the load continuation then stalled at 95 % of the load on the coarse levels, where
   the film starts to rupture, and the solve stopped although a sweep in W reaches the point).
   From the Reynolds solution xr (on the JFO plan): JFO at supply pressure 0, whose cavitated set
   is the Reynolds one's but for the reformation, then warm steps in the supply pressure to P1
   (the whole way first, halved on a failed step down to P1/4096, doubled after a success; at
   most PATH_STEPS); each step's Newton at most PATH_ITER iterations. The state of the last
   pressure reached is left in w on failure; why it stopped into said. */
#define PATH_STEPS 200
#define PATH_ITER 30
static int pressure_path(vehl_workspace *w, const double *xr, double P1, char *said, size_t ns)
{
  const size_t N = w->N;
  double *xs = malloc((N + 2) * sizeof *xs);
  if (!xs) VEHL_ERROR("JFO solve: out of memory", VEHL_ENOMEM);
  const size_t cap = w->opt.max_iter < PATH_ITER ? w->opt.max_iter : PATH_ITER;
  double Pc = 0, dP = P1;
  size_t k = 0;
  int st = VEHL_EMAXITER;
  memcpy(xs, xr, (N + 2) * sizeof *xs);
  for (int first = 1; k < PATH_STEPS; k++, first = 0) {
    const double Pn = first ? 0 : fmin(P1, Pc + dP);
    w->par.supply_pressure = Pn;
    vehl_ws_jfo_groove(w);
    memcpy(w->x, xs, (N + 2) * sizeof *xs);
    for (size_t i = 0; i < N; i++)
      if (vehl_reynolds_in_groove(&w->rey, i)) w->x[i] = w->rey.p_groove;
    vehl_ws_refresh(w);
    st = vehl_ws_newton(w, first ? w->opt.max_iter : cap);
    if (st == VEHL_SUCCESS) st = vehl_ws_validity(w, 0);
    if (st < 0) break;
    if (st == VEHL_SUCCESS) {
      memcpy(xs, w->x, (N + 2) * sizeof *xs);
      if (!first) { Pc = Pn; dP *= 2; }
      if (Pc >= P1) break;
    } else if (first || (dP *= 0.5) < P1 / 4096) break;
  }
  if (w->opt.verbose)
    fprintf(stderr, " JFO supply pressure's path: status %d at %g of %g Pa after %zu steps\n", st,
            Pc, P1, k + 1);
  if (st != VEHL_SUCCESS) {
    snprintf(said, ns, "the supply pressure's path from the Reynolds solution stopped at %g of "
             "%g Pa (status %d after %zu steps)", Pc, P1, st, k + 1);
    w->par.supply_pressure = P1; /* the plan as asked, for the fallback */
    vehl_ws_jfo_groove(w);
    if (st > 0) st = VEHL_ESTALL;
  }
  free(xs);
  return st;
}

/* The JFO driver (called by vehl_solve): the Reynolds problem with the supply at the groove's
   centre is solved first (its full-film zone is JFO's wherever the film diverges over the whole
   cavity, and its solver has the robust start and continuation); JFO's Newton starts from it
   (cavitated arcs at theta = 1, the first step finds their film fraction). If that Newton fails,
   with a supply pressure the pressure's path above; last, the JFO problem is solved by the
   driver's own continuation from the rigid start. */
int vehl_ws_jfo_solve(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                      vehl_result *res)
{
  int st = vehl_params_check(par);
  if (st) return st;
  if (opt && (st = vehl_solver_opts_check(opt))) return st;
  const size_t N = w->N;
  if (par->N != N)
    VEHL_ERRORF(VEHL_EINVAL, "N = %zu: the workspace was allocated for N = %zu", par->N, N);
  char said[256] = "";
  vehl_params pr = *par;
  pr.cavitation = VEHL_CAV_REYNOLDS;
  pr.supply_width = 0;
  pr.supply_pressure = 0;
  /* the Reynolds supply arc: the groove's centre arc (same rule as vehl_ws_jfo_groove) */
  w->jfo_inner = 1;
  st = vehl_solve(w, &pr, opt, NULL);
  w->jfo_inner = 0;
  vehl_stats rs = w->stats;
  if (st == VEHL_SUCCESS) {
    double *save = malloc((N + 2) * sizeof(double));
    if (!save) VEHL_ERROR("JFO solve: out of memory", VEHL_ENOMEM);
    memcpy(save, w->x, (N + 2) * sizeof(double));
    st = vehl_ws_plan(w, par, opt);
    if (st) { free(save); return st; }
    memcpy(w->x, save, (N + 2) * sizeof(double));
    free(save);
    for (size_t i = 0; i < N; i++)
      if (vehl_reynolds_in_groove(&w->rey, i)) w->x[i] = w->rey.p_groove;
    w->stats.iterations = rs.iterations;
    w->stats.linear_solves = rs.linear_solves;
    w->stats.steps = rs.steps;
    double *xr = malloc((N + 2) * sizeof *xr);
    if (!xr) VEHL_ERROR("JFO solve: out of memory", VEHL_ENOMEM);
    memcpy(xr, w->x, (N + 2) * sizeof *xr);
    vehl_ws_refresh(w);
    st = vehl_ws_newton(w, w->opt.max_iter);
    if (st == VEHL_SUCCESS && vehl_ws_validity(w, 0) == VEHL_SUCCESS) {
      free(xr);
      return vehl_ws_finish(w, st, res, "JFO solve (from the Reynolds solution)");
    }
    if (w->opt.verbose)
      fprintf(stderr, " JFO from the Reynolds solution: status %d, residual %.3e\n", st, w->resid);
    if (par->supply_pressure > 0) {
      st = pressure_path(w, xr, par->supply_pressure, said, sizeof said);
      if (st == VEHL_SUCCESS) {
        free(xr);
        return vehl_ws_finish(w, st, res, "JFO solve (from the Reynolds solution, then the "
                              "supply pressure's path)");
      }
    }
    free(xr);
  }
  w->jfo_inner = 1;
  st = vehl_solve(w, par, opt, res);
  w->jfo_inner = 0;
  if (st > 0 && said[0]) /* the path's stop with the continuation's */
    vehl_errorf(__FILE__, __LINE__, st, "%s; %s", vehl_last_error(), said);
  return st;
}

int vehl_solve_supply_maxfilm(vehl_workspace *w, const vehl_params *par,
                              const vehl_solver_opts *opt, vehl_result *res, size_t *rounds,
                              double *theta_s)
{
  if (!w || !par || !res) VEHL_ERROR("supply_maxfilm: NULL argument", VEHL_EINVAL);
  if (par->mode != VEHL_MODE_EHL)
    VEHL_ERROR("supply_maxfilm: EHL mode only (the supply of a lubricated bearing)", VEHL_EINVAL);
  vehl_params p = *par;
  const size_t N = par->N;
  const double dth = 2 * M_PI / (double)N;
  long prev = -1, prev2 = -2;
  int st = VEHL_SUCCESS;
  size_t k = 0;
  for (; k < 20; k++) {
    st = k ? vehl_solve_warm(w, &p, opt, res) : vehl_solve(w, &p, opt, res);
    if (st) return st;
    size_t imax = 0;
    for (size_t i = 1; i < N; i++) if (res->h[i] > res->h[imax]) imax = i;
    const long cur = (long)floor(vehl_wrap_angle(p.theta_supply) / dth);
    if (!isnan(p.theta_supply) && (long)imax == cur) break; /* the supply sits at the maximum */
    if ((long)imax == prev2 && cur == prev) break; /* two adjacent arcs alternate: keep this */
    prev2 = prev;
    prev = cur;
    p.theta_supply = ((double)imax + 0.5) * dth;
  }
  if (rounds) *rounds = k + 1;
  if (theta_s) *theta_s = p.theta_supply;
  if (k == 20)
    VEHL_ERRORF(VEHL_EMAXITER, "supply_maxfilm: the maximum film did not settle on the supply "
                "arc in 20 solves (last supply %.2f deg)", p.theta_supply * 180 / M_PI);
  return st;
}
