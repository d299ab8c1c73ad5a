/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_adapt.c: grid doubling with warm starts and Richardson error estimates
*/
#include "vehl_adapt.h"
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NQ 6

vehl_adapt_opts vehl_adapt_opts_default(void)
{
  vehl_adapt_opts a = {1e-3, 128, 8192};
  return a;
}

static void quantities(const vehl_result *r, double c, double q[NQ])
{
  q[0] = r->eps; q[1] = r->h_min / c; q[2] = r->p_max; q[3] = r->chi_B; q[4] = r->chi_J;
  q[5] = r->chi_vB + r->chi_vJ;
}

/* largest relative change between two grids, over the quantities that are not zero */
static double rel_change(const double a[NQ], const double b[NQ])
{
  double m = 0;
  for (int j = 0; j < NQ; j++) {
    double s = fmax(fabs(a[j]), fabs(b[j]));
    if (s < 1e-12) continue; /* e.g. chi_v of elastic bodies */
    m = fmax(m, fabs(a[j] - b[j]) / s);
  }
  return m;
}

/* the warm start below takes dense Newton steps: up to here they beat a sequenced solve
   (measured, fig9 points: N = 512 warm 0.008 s, sequenced 0.016 s; N = 1024 0.027 s against
   0.020 s; N = 8192 3.1 s against 0.08 s, where vehl_solve's own grid sequencing and
   Newton-Krylov steps start from the coarser levels anyway) */
#define VEHL_ADAPT_WARM_MAX 512
/* solve on N, warm-started from the coarser solution `prev` (N/2) when given */
static int solve_on(const vehl_params *par, const vehl_solver_opts *opt, size_t N,
                    const vehl_result *prev, vehl_result **out)
{
  vehl_params p = *par;
  p.N = N;
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  if (!w || !r) { vehl_workspace_free(w); vehl_result_free(r); VEHL_ERROR("adapt: out of memory", VEHL_ENOMEM); }
  int st = VEHL_CONTINUE;
  if (prev && N <= VEHL_ADAPT_WARM_MAX) {
    st = vehl_solver_set(w, &p, opt);
    if (st == VEHL_SUCCESS) {
      double *x = vehl_solver_state(w);
      const double ps = p.W / (2 * p.R_B);
      for (size_t i = 0; i < N; i++) x[i] = prev->p[i / 2] / ps; /* each arc splits in two */
      x[N] = prev->ex / p.c;
      x[N + 1] = prev->ey / p.c;
      vehl_solver_set_load(w, p.W, p.load_angle); /* refresh the residual of the new state */
      st = VEHL_CONTINUE;
      for (size_t it = 0; it < opt->max_iter && st == VEHL_CONTINUE; it++) {
        if (vehl_solver_test(w, opt->tol) == VEHL_SUCCESS) st = VEHL_SUCCESS;
        else if (vehl_solver_iterate(w)) break;
      }
      /* the same gate as every driver's result (film, eccentricity, load, residual, dry
         contact: vehl_ws_validity); a state that fails it goes to the full driver, which
         decides and reports */
      if (st == VEHL_SUCCESS && vehl_ws_validity(w, 0) != VEHL_SUCCESS) st = VEHL_CONTINUE;
      if (st == VEHL_SUCCESS) st = vehl_solver_result(w, r);
      if (st == VEHL_SUCCESS) r->stats = *vehl_solver_stats(w);
    }
  }
  if (st != VEHL_SUCCESS) st = vehl_solve(w, &p, opt, r);
  vehl_workspace_free(w);
  if (st) { vehl_result_free(r); return st; }
  *out = r;
  return VEHL_SUCCESS;
}

int vehl_solve_adaptive(const vehl_params *par, const vehl_solver_opts *opt0,
                        const vehl_adapt_opts *a0, vehl_result **res, vehl_adapt_info *info)
{
  if (!par || !res) VEHL_ERROR("adapt: NULL argument", VEHL_EINVAL);
  vehl_adapt_opts a = a0 ? *a0 : vehl_adapt_opts_default();
  if (!(a.rtol > 0) || !isfinite(a.rtol))
    VEHL_ERRORF(VEHL_EINVAL, "rtol = %g: the target accuracy must be finite and > 0", a.rtol);
  if (a.N0 < 32 || a.Nmax < a.N0)
    VEHL_ERRORF(VEHL_EINVAL, "N0 = %zu, Nmax = %zu: need 32 <= N0 <= Nmax", a.N0, a.Nmax);
  /* a thin liner (issue 15): its compliance grows like n^2 (t/R_B)^3 up to n ~ R_B/t, so the
     grid must resolve the layer: the first grid has at least 2 pi R_B / t arcs (one per liner
     thickness, Nyquist mode pi R_B/t), reached by doubling N0 */
  if (par->liner_thickness > 0) {
    const double nmin = 2 * M_PI * par->R_B / par->liner_thickness;
    while ((double)a.N0 < nmin && 2 * a.N0 <= a.Nmax) a.N0 *= 2;
  }
  vehl_solver_opts opt = opt0 ? *opt0 : vehl_solver_opts_default();
  opt.tol = fmax(fmin(opt.tol, 1e-4 * a.rtol), 1e-12); /* iterate to the accuracy needed */
  vehl_result *r[3] = {NULL, NULL, NULL};
  double q[3][NQ];
  size_t Ns[3] = {0};
  vehl_adapt_info inf = {0, INFINITY, 1.2, 0, 0};
  int st = VEHL_SUCCESS, done = 0;
  for (size_t N = a.N0; N <= a.Nmax && !done; N *= 2) {
    vehl_result *nr = NULL;
    st = solve_on(par, &opt, N, r[2], &nr);
    if (st) break;
    inf.solves++;
    inf.iterations += nr->stats.iterations;
    vehl_result_free(r[0]);
    r[0] = r[1]; r[1] = r[2]; r[2] = nr;
    memmove(q[0], q[1], 2 * sizeof q[0]);
    memmove(Ns, Ns + 1, 2 * sizeof Ns[0]);
    quantities(nr, par->c, q[2]);
    Ns[2] = N;
    if (!r[1]) continue;
    double d21 = rel_change(q[2], q[1]);
    double p = 1.2; /* the smallest order measured in the convergence study */
    if (r[0]) {
      double d10 = rel_change(q[1], q[0]);
      if (d10 > 0 && d21 > 0) p = fmin(fmax(log2(d10 / d21), 1.0), 3.0);
    }
    const double f = pow(2, p);
    double e_coarse = d21 * f / (f - 1), e_fine = d21 / (f - 1);
    inf.order = p;
    if (e_coarse <= a.rtol) { /* the coarser grid already meets the target */
      inf.N = Ns[1]; inf.est_error = e_coarse; done = 1;
      vehl_result_free(r[2]); r[2] = r[1]; r[1] = NULL;
    } else if (e_fine <= a.rtol) {
      inf.N = Ns[2]; inf.est_error = e_fine; done = 1;
    } else {
      inf.N = Ns[2]; inf.est_error = e_fine;
    }
  }
  vehl_result_free(r[0]);
  vehl_result_free(r[1]);
  if (st) { vehl_result_free(r[2]); if (info) *info = inf; return st; }
  *res = r[2];
  if (info) *info = inf;
  if (!done) {
    vehl_errorf(__FILE__, __LINE__, VEHL_EMAXITER,
                "adapt: estimated error %.2g still above rtol = %.2g at Nmax = %zu", inf.est_error,
                a.rtol, a.Nmax);
    return VEHL_EMAXITER;
  }
  return VEHL_SUCCESS;
}

int vehl_solve_target(const vehl_params *par, const vehl_solver_opts *opt, size_t Nfix,
                      double rtol, vehl_result **res, vehl_adapt_info *info)
{
  if (!par || !res) VEHL_ERROR("solve_target: NULL argument", VEHL_EINVAL);
  vehl_adapt_info inf = {0, NAN, NAN, 0, 0};
  vehl_solver_opts o = opt ? *opt : vehl_solver_opts_default();
  int st;
  if (Nfix) {
    vehl_params p = *par;
    p.N = Nfix;
    vehl_workspace *w = vehl_workspace_alloc(Nfix);
    vehl_result *r = vehl_result_alloc(Nfix);
    if (!w || !r) { vehl_workspace_free(w); vehl_result_free(r); VEHL_ERROR("solve_target: out of memory", VEHL_ENOMEM); }
    st = vehl_solve(w, &p, &o, r);
    vehl_workspace_free(w);
    inf.N = Nfix;
    inf.solves = 1;
    inf.iterations = r->stats.iterations;
    if (st) vehl_result_free(r);
    else *res = r;
  } else {
    vehl_adapt_opts a = vehl_adapt_opts_default();
    a.rtol = rtol;
    st = vehl_solve_adaptive(par, &o, &a, res, &inf);
  }
  if (info) *info = inf;
  return st;
}

size_t vehl_choose_N(const vehl_params *par, size_t Nfix, double rtol, double *est)
{
  if (est) *est = NAN;
  if (Nfix) return Nfix;
  vehl_result *r = NULL;
  vehl_adapt_info info;
  if (vehl_solve_target(par, NULL, 0, rtol, &r, &info)) return 0;
  vehl_result_free(r);
  if (est) *est = info.est_error;
  return info.N;
}
