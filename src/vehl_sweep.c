/*
# vehl_sweep.c: sweeps in speed or load, warm-started point to point
*/
#include "vehl_sweep.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

void vehl_sweep_set_wJ(vehl_params *p, double wJ) { p->omega_J = wJ; }
void vehl_sweep_set_load(vehl_params *p, double W) { p->W = W; }

vehl_sweep *vehl_sweep_alloc(size_t n)
{
  vehl_sweep *s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->n = n;
  double **a[] = {&s->x, &s->eps, &s->attitude, &s->h_min, &s->p_max, &s->theta_p_max,
                  &s->theta_h_min, &s->chi_B, &s->chi_J, &s->chi_vB, &s->chi_vJ,
                  &s->chi_vB_no_n1, &s->hersey, &s->residual, &s->iterations};
  for (size_t k = 0; k < sizeof a / sizeof *a; k++)
    if (!(*a[k] = calloc(n ? n : 1, sizeof(double)))) { vehl_sweep_free(s); return NULL; }
  s->status = calloc(n ? n : 1, sizeof(int));
  if (!s->status) { vehl_sweep_free(s); return NULL; }
  return s;
}

void vehl_sweep_free(vehl_sweep *s)
{
  if (!s) return;
  free(s->x); free(s->eps); free(s->attitude); free(s->h_min); free(s->p_max);
  free(s->theta_p_max); free(s->theta_h_min); free(s->chi_B); free(s->chi_J); free(s->chi_vB);
  free(s->chi_vJ); free(s->chi_vB_no_n1); free(s->hersey); free(s->residual);
  free(s->iterations); free(s->status);
  free(s);
}

int vehl_sweep_run_points(vehl_workspace *ws, const vehl_params *pts, const double *x, size_t n,
                          const vehl_solver_opts *opt, vehl_sweep *out,
                          void (*progress)(size_t, size_t, double, int, void *), void *ctx)
{
  if (!ws || !pts || !x || !out) VEHL_ERROR("sweep: NULL argument", VEHL_EINVAL);
  if (n == 0) VEHL_ERROR("sweep: no points (n = 0)", VEHL_EINVAL);
  if (out->n < n) VEHL_ERRORF(VEHL_EINVAL, "sweep: output holds %zu points, %zu asked", out->n, n);
  for (size_t i = 0; i < n; i++) {
    int st = vehl_params_check(&pts[i]);
    if (st < 0) {
      char msg[1024];
      snprintf(msg, sizeof msg, "sweep point %zu (x = %g): %s", i, x[i], vehl_last_error());
      VEHL_ERROR(msg, st);
    }
  }
  vehl_result *r = vehl_result_alloc(pts[0].N);
  if (!r) VEHL_ERROR("sweep: out of memory", VEHL_ENOMEM);
  int failed = 0, warm = 0;
  for (size_t i = 0; i < n; i++) {
    const vehl_params *p = &pts[i];
    int st = warm ? vehl_solve_warm(ws, p, opt, r) : vehl_solve(ws, p, opt, r);
    out->x[i] = x[i];
    out->status[i] = st;
    out->iterations[i] = (double)r->stats.iterations;
    out->residual[i] = r->stats.residual;
    if (st == 0) {
      warm = 1;
      out->eps[i] = r->eps; out->attitude[i] = r->attitude; out->h_min[i] = r->h_min;
      out->p_max[i] = r->p_max; out->theta_p_max[i] = r->theta_p_max;
      out->theta_h_min[i] = r->theta_h_min; out->chi_B[i] = r->chi_B; out->chi_J[i] = r->chi_J;
      out->chi_vB[i] = r->chi_vB; out->chi_vJ[i] = r->chi_vJ;
      out->chi_vB_no_n1[i] = r->chi_vB_no_n1; out->hersey[i] = r->hersey;
    } else {
      failed++;
      warm = 0; /* the state is not a solution: the next point starts afresh */
      double nan = NAN;
      out->eps[i] = out->attitude[i] = out->h_min[i] = out->p_max[i] = nan;
      out->theta_p_max[i] = out->theta_h_min[i] = out->chi_B[i] = out->chi_J[i] = nan;
      out->chi_vB[i] = out->chi_vJ[i] = out->chi_vB_no_n1[i] = out->hersey[i] = nan;
    }
    if (progress) progress(i, n, x[i], st, ctx);
  }
  vehl_result_free(r);
  return failed;
}

int vehl_sweep_run(vehl_workspace *ws, const vehl_params *base, vehl_sweep_setter *set,
                   const double *x, size_t n, const vehl_solver_opts *opt, vehl_sweep *out,
                   void (*progress)(size_t i, size_t n, double x, int status, void *ctx),
                   void *ctx)
{
  if (!ws || !base || !set || !x || !out) VEHL_ERROR("sweep: NULL argument", VEHL_EINVAL);
  if (n == 0) VEHL_ERROR("sweep: no points (n = 0)", VEHL_EINVAL);
  vehl_params *pts = malloc(n * sizeof *pts);
  if (!pts) VEHL_ERROR("sweep: out of memory", VEHL_ENOMEM);
  for (size_t i = 0; i < n; i++) {
    pts[i] = *base;
    set(&pts[i], x[i]);
  }
  int st = vehl_sweep_run_points(ws, pts, x, n, opt, out, progress, ctx);
  free(pts);
  return st;
}
