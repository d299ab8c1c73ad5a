/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_workspace.c: the solver's workspace, its plan and its load

The plan (STYLE.md: plan once, apply many) validates the parameters, builds the compliance
operators of both bodies at their material speeds (vehl_operator.h) and the film operator
L_B - L_J, and sets the Reynolds problem (vehl_reynolds.h: K, flow direction, supply arc). A change
of load only rescales (p_s = W/(2 R_B), K); the operators are kept. A new plan rebuilds a body's
operator only when its inputs (kernel, material, radius, speed, reference length) changed: the
FFT plans are made once, at allocation.
*/
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double vehl_wrap_angle(double a)
{
  a = fmod(a, 2 * M_PI);
  return a < 0 ? a + 2 * M_PI : a;
}


vehl_workspace *vehl_workspace_alloc(size_t N)
{
  if (N < 32 || N > VEHL_N_MAX) { /* the bound also keeps N * sizeof(double) from wrapping */
    vehl_errorf(__FILE__, __LINE__, VEHL_EINVAL, "N = %zu: the number of elements must lie in "
                "[32, %zu]", N, (size_t)VEHL_N_MAX);
    return NULL;
  }
  vehl_workspace *w = calloc(1, sizeof *w);
  if (!w) {
    vehl_errorf(__FILE__, __LINE__, VEHL_ENOMEM, "workspace: out of memory (N = %zu)", N);
    return NULL;
  }
  w->N = N;
  w->opB = vehl_operator_alloc(N);
  w->opJ = vehl_operator_alloc(N);
  w->opM = vehl_operator_alloc(N);
  w->th = malloc(N * sizeof(double));
  w->cs = malloc(N * sizeof(double));
  w->sn = malloc(N * sizeof(double));
  w->x = calloc(N + 2, sizeof(double));
  w->xt = calloc(N + 2, sizeof(double));
  w->dx = calloc(N + 2, sizeof(double));
  w->xbest = calloc(N + 2, sizeof(double));
  /* films carry the rounding error of 1 + delta in [N, 2N) (vehl_ws_film) */
  w->h = malloc(2 * N * sizeof(double));
  w->ht = malloc(2 * N * sizeof(double));
  w->r = malloc(N * sizeof(double));
  w->d = malloc(N * sizeof(double));
  w->phi = malloc((N + 2) * sizeof(double));
  w->phit = malloc((N + 2) * sizeof(double));
  w->Mext = malloc(2 * N * sizeof(double));
  w->tmp = malloc(N * sizeof(double));
  w->tmp2 = malloc(N * sizeof(double));
  w->act = malloc(N * sizeof(int));
  w->act_prev = calloc(N, sizeof(int));
  w->idx = malloc(N * sizeof(size_t));
  w->lcpw = malloc(VEHL_REYNOLDS_WORK(N) * sizeof(double));
  w->jp = malloc(N * sizeof(double));
  if (!w->opB || !w->opJ || !w->opM || !w->th || !w->cs || !w->sn || !w->x || !w->xt || !w->xbest ||
      !w->dx || !w->h || !w->ht || !w->r || !w->d || !w->phi || !w->phit || !w->Mext ||
      !w->tmp || !w->tmp2 || !w->act || !w->act_prev || !w->idx ||
      !w->lcpw || !w->jp) {
    vehl_workspace_free(w);
    vehl_errorf(__FILE__, __LINE__, VEHL_ENOMEM, "workspace: out of memory (N = %zu)", N);
    return NULL;
  }
  w->dth = 2 * M_PI / (double)N;
  w->rey.N = N;
  w->rey.dth = w->dth;
  for (size_t i = 0; i < N; i++) {
    w->th[i] = (i + 0.5) * w->dth;
    w->cs[i] = cos(w->th[i]);
    w->sn[i] = sin(w->th[i]);
  }
  return w;
}

void vehl_workspace_free(vehl_workspace *w)
{
  if (!w) return;
  vehl_operator_free(w->opB);
  vehl_operator_free(w->opJ);
  vehl_operator_free(w->opM);
  free(w->th); free(w->cs); free(w->sn);
  free(w->x); free(w->xt); free(w->dx); free(w->xbest);
  free(w->h); free(w->ht); free(w->r); free(w->d);
  free(w->phi); free(w->phit); free(w->Mext); free(w->tmp); free(w->tmp2);
  free(w->act); free(w->act_prev); free(w->idx); free(w->lcpw); free(w->A); free(w->b); free(w->ipiv);
  vehl_tri_free(w->tri); free(w->tY); free(w->tb);
  free(w->kc); free(w->kz); free(w->kMz); free(w->kV); free(w->cpos);
  free(w->kx); free(w->kw); free(w->kt); free(w->jp); free(w->kB); free(w->kBpiv);
  free(w->wprev); free(w->wlast);
  vehl_workspace_free(w->keep);
  vehl_workspace_free(w->spare);
  vehl_dyn_cache_free(w->dyn);
  vehl_dyn_eigc_free(w->dyneig);
  free(w);
}

void vehl_ws_reset_memory(vehl_workspace *w) { w->nmem = 0; w->imem = 0; }
/* a new problem (load, parameters, state): the watchdog starts over */
void vehl_ws_reset_watch(vehl_workspace *w)
{
  w->watch = 0;
  w->set_resets = 0;
  w->best_merit = w->merit;
  memcpy(w->xbest, w->x, (w->N + 2) * sizeof(double));
}


int vehl_ws_ensure_dense(vehl_workspace *w, size_t n)
{
  if (n <= w->Acap) return VEHL_SUCCESS;
  free(w->A); free(w->b); free(w->ipiv);
  w->A = malloc(n * n * sizeof(double));
  w->b = malloc(n * sizeof(double));
  w->ipiv = malloc(n * sizeof(lapack_int));
  if (!w->A || !w->b || !w->ipiv) {
    w->Acap = 0;
    VEHL_ERROR("dense Newton system: out of memory", VEHL_ENOMEM);
  }
  w->Acap = n;
  return VEHL_SUCCESS;
}

void vehl_ws_set_load(vehl_workspace *w, double W, double angle)
{
  vehl_ws_reset_memory(w);
  w->par.W = W;
  w->par.load_angle = angle;
  w->ps = W / (2 * w->par.R_B);
  w->wx = cos(angle);
  w->wy = sin(angle);
  if (w->par.mode == VEHL_MODE_EHL)
    w->rey.K = w->par.c * w->par.c * w->ps / (12 * w->par.eta * w->ubar * w->par.R_B);
  if (w->par.mode == VEHL_MODE_EHL && w->par.cavitation == VEHL_CAV_JFO) vehl_ws_jfo_groove(w);
}


/* the inputs a body's operator is built from, in a comparable form (zeroed padding) */
static vehl_opkey op_key(int kernel, const vehl_material *m, double radius, double omega,
                         double ref, double outer)
{
  vehl_opkey k;
  memset(&k, 0, sizeof k);
  k.kernel = kernel;
  memcpy(&k.m, m, sizeof k.m);
  k.radius = radius;
  k.omega = omega;
  k.ref = ref;
  k.outer = outer;
  return k;
}

/* build the operators of both bodies and the film operator, each only if its inputs changed
   since the last build (a sweep in the other body's speed or in the load keeps them: the alias
   sums of a viscoelastic body cost about 0.7 ms at N = 1024, the rest of a plan 0.02 ms) */
static int plan_operators(vehl_workspace *w, const vehl_params *par)
{
  const double RJ = par->R_B - par->c;
  const double LrefB = par->n1 == VEHL_N1_PAPER ? 1.0 : par->housing_radius;
  const double LrefJ = par->n1 == VEHL_N1_PAPER ? 1.0 : RJ;
  const int liner = par->liner_thickness > 0; /* issue 15: liner bonded in a rigid housing */
  vehl_opkey kB = liner ? op_key(VEHL_KERNEL_LINER, &par->bearing, par->R_B,
                                 par->omega_B, 0.0, par->R_B + par->liner_thickness)
                        : op_key((int)par->bearing_kernel, &par->bearing, par->R_B, par->omega_B,
                                 LrefB, 0.0);
  vehl_opkey kJ = op_key(VEHL_KERNEL_JOURNAL, &par->journal, RJ, par->omega_J, LrefJ, 0.0);
  int st = VEHL_SUCCESS, built = 0;
  if (!w->ops_ok || memcmp(&kB, &w->keyB, sizeof kB) != 0) {
    w->ops_ok = 0;
    if (liner)
      st = vehl_operator_build_liner(w->opB, &par->bearing, par->R_B,
                                     par->R_B + par->liner_thickness, par->omega_B);
    else
      st = vehl_operator_build(w->opB, par->bearing_kernel, &par->bearing, par->R_B,
                               par->omega_B, LrefB);
    if (st) return st;
    w->keyB = kB;
    built = 1;
  }
  if (!w->ops_ok || memcmp(&kJ, &w->keyJ, sizeof kJ) != 0) {
    w->ops_ok = 0;
    st = vehl_operator_build(w->opJ, VEHL_KERNEL_JOURNAL, &par->journal, RJ, par->omega_J, LrefJ);
    if (st) return st;
    w->keyJ = kJ;
    built = 1;
  }
  if (built || !w->ops_ok) {
    vehl_operator_combine(w->opM, 1.0, w->opB, -1.0, w->opJ);
    /* doubled Mt column for the Jacobian (without p_s/c; applied in assembly) */
    const double *col = vehl_operator_column(w->opM);
    const size_t N = w->N;
    for (size_t j = 0; j < N; j++) { w->Mext[N + j] = col[j]; w->Mext[j] = col[j]; }
    w->ops_ok = 1;
  }
  return VEHL_SUCCESS;
}

int vehl_ws_plan_levels(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                        int keep_levels)
{
  int st = vehl_params_check(par);
  if (st) return st;
  if (par->N != w->N)
    VEHL_ERRORF(VEHL_EINVAL, "N = %zu: the workspace was allocated for N = %zu", par->N, w->N);
  if (opt) {
    st = vehl_solver_opts_check(opt);
    if (st) return st;
  }
  st = plan_operators(w, par);
  if (st) return st;
  const double RJ = par->R_B - par->c;
  w->par = *par;
  w->opt = opt ? *opt : vehl_solver_opts_default();
  w->ubar = 0.5 * (par->omega_B * par->R_B + par->omega_J * RJ);
  w->rey.sg = w->ubar >= 0 ? 1.0 : -1.0;
  w->rey.cavitation = par->cavitation;
  w->rey.supply = vehl_supply_arc(par, w->N);
  w->rey.ngroove = 1;
  w->rey.p_groove = 0;
  vehl_ws_set_load(w, par->W, par->load_angle);
  w->W_target = par->W;
  w->planned = 1;
  w->lcp_predict = 1;
  /* a preconditioner belongs to the sequenced solve that built it (a warm start may keep it:
     vehl_warm.c) */
  if (!keep_levels) {
    vehl_workspace_free(w->keep);
    w->keep = NULL;
    w->pc = NULL;
  }
  memset(&w->stats, 0, sizeof w->stats);
  return VEHL_SUCCESS;
}

size_t vehl_supply_arc(const vehl_params *p, size_t N)
{
  return (size_t)floor(vehl_wrap_angle(vehl_supply_angle(p)) / (2 * M_PI / (double)N)) % N;
}

int vehl_ws_plan(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt)
{
  return vehl_ws_plan_levels(w, par, opt, 0);
}

int vehl_solver_set(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt)
{
  if (!w) VEHL_ERROR("workspace is NULL", VEHL_EINVAL);
  int st = vehl_ws_plan(w, par, opt);
  if (st) return st;
  if (par->mode == VEHL_MODE_EHL) vehl_ws_guess_rigid(w, 0.5);
  else vehl_ws_guess_dry_depth(w, 0.02);
  vehl_ws_refresh(w);
  vehl_ws_reset_watch(w);
  return VEHL_SUCCESS;
}

int vehl_solver_set_load(vehl_workspace *w, double W, double angle)
{
  if (!w || !w->planned) VEHL_ERROR("set_load: workspace not planned", VEHL_EINVAL);
  if (!isfinite(W) || W <= 0) VEHL_ERRORF(VEHL_EINVAL, "W = %g N/m: must be finite and > 0", W);
  if (!isfinite(angle) || fabs(angle) > VEHL_ANGLE_MAX)
    VEHL_ERRORF(VEHL_EINVAL, "load_angle = %g rad: must be finite with |load_angle| <= %g rad",
                angle, VEHL_ANGLE_MAX);
  vehl_ws_set_load(w, W, angle);
  w->W_target = W;
  vehl_ws_refresh(w);
  vehl_ws_reset_watch(w);
  return VEHL_SUCCESS;
}



double vehl_solver_residual(const vehl_workspace *w) { return w->resid; }
const vehl_stats *vehl_solver_stats(const vehl_workspace *w) { return &w->stats; }
double *vehl_solver_state(vehl_workspace *w) { return w->x; }
void vehl_solver_sequencing(vehl_workspace *w, int on) { w->no_sequence = !on; }
void vehl_solver_krylov(vehl_workspace *w, int on) { w->no_krylov = !on; }
size_t vehl_solver_krylov_iterations(const vehl_workspace *w) { return w->krylov_its; }


vehl_result *vehl_result_alloc(size_t N)
{
  if (N < 1 || N > VEHL_N_MAX) {
    vehl_errorf(__FILE__, __LINE__, VEHL_EINVAL, "result: N = %zu must lie in [1, %zu]", N,
                (size_t)VEHL_N_MAX);
    return NULL;
  }
  vehl_result *r = calloc(1, sizeof *r);
  if (!r) { vehl_errorf(__FILE__, __LINE__, VEHL_ENOMEM, "result: out of memory (N = %zu)", N); return NULL; }
  r->N = N;
  double **arr[] = {&r->theta, &r->p, &r->h, &r->uB, &r->uJ, &r->tauB, &r->tauJ, &r->film};
  for (size_t k = 0; k < sizeof arr / sizeof *arr; k++) {
    *arr[k] = calloc(N, sizeof(double));
    if (!*arr[k]) {
      vehl_result_free(r);
      vehl_errorf(__FILE__, __LINE__, VEHL_ENOMEM, "result: out of memory (N = %zu)", N);
      return NULL;
    }
  }
  for (size_t i = 0; i < N; i++) r->film[i] = 1.0;
  r->theta_rupture = r->theta_reform = r->cavitated_fraction = r->film_fraction_min = NAN;
  r->q_through = r->q_groove = NAN;
  return r;
}

void vehl_result_free(vehl_result *r)
{
  if (!r) return;
  free(r->theta); free(r->p); free(r->h); free(r->uB); free(r->uJ); free(r->tauB); free(r->tauJ);
  free(r->film);
  free(r);
}

