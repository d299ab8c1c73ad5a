/*
# vehl_sweep.c: sweeps in speed or load, warm-started point to point
*/
#include "vehl_sweep.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

double vehl_params_tau(const vehl_params *p)
{
  if (p->bearing.kind == VEHL_VISCOELASTIC && p->bearing.nterms) return p->bearing.tau[0];
  if (p->journal.kind == VEHL_VISCOELASTIC && p->journal.nterms) return p->journal.tau[0];
  return NAN;
}

void vehl_sweep_set_wJ(vehl_params *p, double wJ) { p->omega_J = wJ / vehl_params_tau(p); }
void vehl_sweep_set_load(vehl_params *p, double W) { p->W = W; }

vehl_sweep *vehl_sweep_alloc(size_t n)
{
  vehl_sweep *s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->n = n;
  const size_t m = n ? n : 1;
  /* one block for all quantities */
  double *block = calloc(m * VEHL_NQ, sizeof(double));
  s->x = calloc(m, sizeof(double));
  s->residual = calloc(m, sizeof(double));
  s->iterations = calloc(m, sizeof(double));
  s->status = calloc(m, sizeof(int));
  s->par = calloc(m, sizeof *s->par);
  if (!block || !s->x || !s->residual || !s->iterations || !s->status || !s->par) {
    free(block);
    vehl_sweep_free(s);
    return NULL;
  }
  for (size_t k = 0; k < VEHL_NQ; k++) s->q[k] = block + k * m;
  return s;
}

void vehl_sweep_free(vehl_sweep *s)
{
  if (!s) return;
  free(s->q[0]);
  free(s->x); free(s->residual); free(s->iterations); free(s->status); free(s->par);
  free(s);
}

void vehl_sweep_store(vehl_sweep *s, size_t i, double x, int st, const vehl_result *r)
{
  s->x[i] = x;
  s->status[i] = st;
  s->iterations[i] = (double)r->stats.iterations;
  s->residual[i] = r->stats.residual;
  for (int k = 0; k < VEHL_NQ; k++) s->q[k][i] = st == 0 ? vehl_quantity_get(r, k) : NAN;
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
    out->par[i] = *p;
    vehl_sweep_store(out, i, x[i], st, r);
    /* after a stop the state is not a solution: the next point starts afresh */
    warm = st == 0;
    failed += st != 0;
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
