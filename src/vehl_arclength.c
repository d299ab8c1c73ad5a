/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_arclength.c: pseudo-arclength continuation, fold location, reachability (vehl_arclength.h)

The bordered Newton step reuses the reduced semismooth step of vehl_newton.c as a black box: the
dense LU it leaves in the workspace solves `J a = -G` (its step) and `J z = -G_mu` (one more
back substitution); with the border row `<c, d(y, mu)> = -n_res` the step is
`d mu = -(n_res + <c_y, a>) / (<c_y, z> + c_mu)`, `dy = a + d mu z` (Keller's bordering).
*/
#include "vehl_arclength.h"
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

vehl_arclength_opts vehl_arclength_opts_default(void)
{
  vehl_arclength_opts o = {0.02, 1e-6, 0.1, 0.0, 400, 15, 1e-9, 0.5, 0, 0, 0, 0};
  return o;
}

vehl_trace *vehl_trace_alloc(size_t N, size_t cap)
{
  vehl_trace *t = calloc(1, sizeof *t);
  if (!t) return NULL;
  t->N = N;
  t->cap = cap ? cap : 1;
  double **a[] = {&t->lambda, &t->s, &t->dlds, &t->h_min, &t->theta_h_min, &t->p_max,
                  &t->theta_p_max, &t->chi_B, &t->chi_J, &t->eps, &t->attitude, &t->residual,
                  &t->cavitated, &t->zones, &t->iterations};
  for (size_t k = 0; k < sizeof a / sizeof *a; k++)
    if (!(*a[k] = calloc(t->cap, sizeof(double)))) { vehl_trace_free(t); return NULL; }
  t->reachable = calloc(t->cap, sizeof(int));
  t->branch = calloc(t->cap, sizeof(int));
  t->is_fold = calloc(t->cap, sizeof(int));
  if (!t->reachable || !t->branch || !t->is_fold) { vehl_trace_free(t); return NULL; }
  double *block = calloc(t->cap * VEHL_NQ, sizeof(double)); /* one block for the quantities */
  if (!block) { vehl_trace_free(t); return NULL; }
  for (size_t k = 0; k < VEHL_NQ; k++) t->q[k] = block + k * t->cap;
  return t;
}

void vehl_trace_free(vehl_trace *t)
{
  if (!t) return;
  free(t->lambda); free(t->s); free(t->dlds); free(t->h_min); free(t->theta_h_min);
  free(t->p_max); free(t->theta_p_max); free(t->chi_B); free(t->chi_J); free(t->eps);
  free(t->attitude); free(t->residual); free(t->cavitated); free(t->zones); free(t->iterations);
  free(t->reachable); free(t->branch); free(t->is_fold); free(t->state); free(t->q[0]);
  free(t);
}

/* ------------------------------------------------------------------ the continuation engine */
typedef struct {
  vehl_workspace *w;
  vehl_params base;
  vehl_sweep_setter *set;
  vehl_solver_opts opt;
  double Lam, pref;   /* parameter scale, pressure reference (scaled units: p_s of the start) */
  size_t N, n1;
  double *y, *yk, *tk, *tn, *a, *z, *G0, *G1, *xs, *hs, *cy, *yp, *ys, *dv; /* n1 each */
  double mu, muk, tmuk, tmun, cmu;
  size_t its;         /* corrector iterations of the last call */
  size_t total_its;
  int pass_folds;     /* 1: a fold is counted and passed, not located (vehl_arclength_reach_load) */
} arc;

static int arc_init(arc *A, vehl_workspace *w, const vehl_params *base, vehl_sweep_setter *set,
                    const vehl_solver_opts *opt, double Lam)
{
  memset(A, 0, sizeof *A);
  /* the corrector works on the Reynolds complementarity problem (its active set, w->idx); JFO's
     unknowns include the film fraction (its arcs counted otherwise: n = N - active wrapped and
     corrupted the heap, hs.ini with supply.pressure = 1000 Pa, session 9) */
  if (base->mode == VEHL_MODE_EHL && base->cavitation == VEHL_CAV_JFO)
    VEHL_ERROR("arclength: Reynolds or no cavitation only (cavitation = jfo has no arclength "
               "continuation)", VEHL_EINVAL);
  A->w = w; A->base = *base; A->set = set; A->Lam = Lam;
  A->opt = opt ? *opt : vehl_solver_opts_default();
  A->N = w->N; A->n1 = w->N + 2;
  double **v[] = {&A->y, &A->yk, &A->tk, &A->tn, &A->a, &A->z, &A->G0, &A->G1, &A->xs, &A->hs,
                  &A->cy, &A->yp, &A->ys, &A->dv};
  for (size_t k = 0; k < sizeof v / sizeof *v; k++)
    if (!(*v[k] = calloc(v[k] == &A->hs ? 2 * A->N : A->n1, sizeof(double)))) /* hs: a film */
      return VEHL_ENOMEM;
  return VEHL_SUCCESS;
}

static void arc_free(arc *A)
{
  free(A->y); free(A->yk); free(A->tk); free(A->tn); free(A->a); free(A->z); free(A->G0);
  free(A->G1); free(A->xs); free(A->hs); free(A->cy);
  free(A->yp); free(A->ys); free(A->dv);
}

/* plan the workspace at parameter lambda (only the load changed: rescale, keep the operators) */
static int arc_plan(arc *A, double lambda)
{
  vehl_workspace *w = A->w;
  vehl_params p = A->base;
  A->set(&p, lambda);
  vehl_params q = w->par;
  q.W = p.W;
  if (w->planned && memcmp(&q, &p, sizeof p) == 0) {
    vehl_ws_set_load(w, p.W, p.load_angle);
    return VEHL_SUCCESS;
  }
  int st = vehl_ws_plan(w, &p, &A->opt);
  w->pc = NULL; /* dense steps: the bordered solve needs the LU */
  return st;
}

/* x (scaled by p_s of the current plan) from y */
static void arc_x(const arc *A, const double *y, double *x)
{
  const double s = A->pref / A->w->ps;
  for (size_t i = 0; i < A->N; i++) x[i] = y[i] * s;
  x[A->N] = y[A->N];
  x[A->N + 1] = y[A->N + 1];
}

/* the workspace at (y, mu): plan, state, residuals */
static int arc_load(arc *A, const double *y, double mu)
{
  int st = arc_plan(A, mu * A->Lam);
  if (st) return st;
  arc_x(A, y, A->w->x);
  vehl_ws_refresh(A->w);
  return VEHL_SUCCESS;
}

/* the smooth residual G (r_i on every arc, the two load rows) at y for the current plan */
static void arc_smooth(arc *A, const double *y, double *G)
{
  vehl_workspace *w = A->w;
  const size_t N = A->N;
  arc_x(A, y, A->xs);
  vehl_ws_film(w, A->xs, A->hs);
  double Lx = 0, Ly = 0, d;
  for (size_t i = 0; i < N; i++) {
    vehl_reynolds_arc_lo(&w->rey, A->hs, A->hs + N, A->xs, i, &G[i], &d);
    Lx += A->xs[i] * w->cs[i];
    Ly += A->xs[i] * w->sn[i];
  }
  G[N] = 0.5 * w->dth * Lx - w->wx;
  G[N + 1] = 0.5 * w->dth * Ly - w->wy;
}

/* Newton direction at the loaded state: a = the step (x units), z = dx/dmu (x units) at fixed
   active set; both converted to y units. The workspace is left loaded at (y, mu). */
static int arc_direction(arc *A, const double *y, double mu)
{
  vehl_workspace *w = A->w;
  const size_t N = A->N;
  w->pc = NULL;
  w->lcp_predict = 1;
  int st = vehl_ws_newton_direction(w);
  if (st) return st;
  const size_t n = N - w->stats.active, m = n + 2;
  memcpy(A->a, w->dx, A->n1 * sizeof(double));
  /* G_mu by central differences at fixed y */
  const double h = 1e-6;
  if ((st = arc_plan(A, (mu + h) * A->Lam))) return st;
  arc_smooth(A, y, A->G1);
  if ((st = arc_plan(A, (mu - h) * A->Lam))) return st;
  arc_smooth(A, y, A->G0);
  if ((st = arc_plan(A, mu * A->Lam))) return st;
  double *b = w->tri_last ? w->tb : w->b;
  for (size_t ii = 0; ii < n; ii++) {
    size_t i = w->idx[ii];
    b[ii] = -(A->G1[i] - A->G0[i]) / (2 * h);
  }
  b[n] = -(A->G1[N] - A->G0[N]) / (2 * h);
  b[n + 1] = -(A->G1[N + 1] - A->G0[N + 1]) / (2 * h);
  if (w->last_m != m || vehl_ws_last_solve(w, b))
    VEHL_ERROR("arclength: back substitution failed", VEHL_ESING);
  memset(A->z, 0, A->n1 * sizeof(double));
  for (size_t ii = 0; ii < n; ii++) A->z[w->idx[ii]] = b[ii];
  A->z[N] = b[n];
  A->z[N + 1] = b[n + 1];
  const double s = A->pref / w->ps; /* x = s y */
  for (size_t i = 0; i < N; i++) { A->a[i] /= s; A->z[i] /= s; }
  return VEHL_SUCCESS;
}

static double wdot(const arc *A, const double *u, const double *v)
{
  double d = 0;
  for (size_t i = 0; i < A->N; i++) d += u[i] * v[i];
  return d / (double)A->N + u[A->N] * v[A->N] + u[A->N + 1] * v[A->N + 1];
}

/* unit tangent at the loaded converged point (y, mu) into (t, *tmu), oriented along (ref, rmu)
   (or with sign(tmu) = orient when ref is NULL) */
static int arc_tangent(arc *A, const double *y, double mu, double *t, double *tmu,
                       const double *ref, double rmu, double orient)
{
  int st = arc_direction(A, y, mu);
  if (st) return st;
  double nrm = sqrt(wdot(A, A->z, A->z) + 1.0);
  for (size_t i = 0; i < A->n1; i++) t[i] = A->z[i] / nrm;
  *tmu = 1.0 / nrm;
  double sg = ref ? wdot(A, t, ref) + *tmu * rmu : orient;
  if (sg < 0) {
    for (size_t i = 0; i < A->n1; i++) t[i] = -t[i];
    *tmu = -*tmu;
  }
  return VEHL_SUCCESS;
}

/* Corrector from the predictor (A->y, A->mu): G = 0 and <(cy, cmu), (y, mu) - (yk, muk)> = sig.
   Returns 0 when converged (validity included), the workspace loaded at the solution. */
static int arc_correct(arc *A, double sig, size_t max_it)
{
  vehl_workspace *w = A->w;
  const size_t N = A->N;
  A->its = 0;
  for (size_t it = 0;; it++) {
    int st = arc_load(A, A->y, A->mu);
    if (st) return st;
    if (!(vehl_ws_hmin(w->h, N) > 0) || !isfinite(w->resid)) return VEHL_ESTALL;
    double nres = (A->mu - A->muk) * A->cmu - sig;
    for (size_t i = 0; i < A->n1; i++) A->dv[i] = A->y[i] - A->yk[i];
    nres += wdot(A, A->cy, A->dv);
    if (w->resid <= A->opt.tol && fabs(nres) <= 1e-10) return vehl_ws_validity(w, 0);
    if (it >= max_it) return VEHL_EMAXITER;
    if ((st = arc_direction(A, A->y, A->mu))) return st;
    A->its++;
    A->total_its++;
    double den = wdot(A, A->cy, A->z) + A->cmu;
    if (!(fabs(den) > 1e-300)) return VEHL_ESING;
    double dmu = -(nres + wdot(A, A->cy, A->a)) / den;
    /* damped when the full step would close the film */
    double alpha = 1.0;
    for (int ls = 0; ls < 20; ls++, alpha *= 0.5) {
      for (size_t i = 0; i < A->n1; i++) A->G1[i] = A->y[i] + alpha * (A->a[i] + dmu * A->z[i]);
      arc_x(A, A->G1, A->xs);
      vehl_ws_film(w, A->xs, A->hs);
      if (vehl_ws_hmin(A->hs, N) > 0) break;
    }
    memcpy(A->y, A->G1, A->n1 * sizeof(double));
    A->mu += alpha * dmu;
  }
}

static size_t count_zones(const vehl_workspace *w)
{
  size_t z = 0;
  for (size_t i = 0; i < w->N; i++) {
    size_t im = (i + w->N - 1) % w->N;
    if (!w->act[i] && w->act[im]) z++;
  }
  return z;
}

/* record the loaded point of the workspace */
static int record(arc *A, vehl_trace *tr, vehl_result *res, double s, double dlds, int fold)
{
  if (tr->n >= tr->cap) return VEHL_EMAXITER;
  vehl_workspace *w = A->w;
  const size_t k = tr->n;
  int st = vehl_solver_result(w, res);
  if (st) return st;
  tr->lambda[k] = A->mu * A->Lam;
  tr->s[k] = s;
  tr->dlds[k] = dlds;
  tr->is_fold[k] = fold;
  tr->h_min[k] = res->h_min; tr->theta_h_min[k] = res->theta_h_min;
  tr->p_max[k] = res->p_max; tr->theta_p_max[k] = res->theta_p_max;
  tr->chi_B[k] = res->chi_B; tr->chi_J[k] = res->chi_J;
  tr->eps[k] = res->eps; tr->attitude[k] = res->attitude;
  tr->residual[k] = w->resid;
  size_t cav = 0; /* from the active set itself: a re-plan (a speed trace) clears the stats */
  for (size_t i = 0; i < w->N; i++) cav += w->act[i] != 0;
  tr->cavitated[k] = (double)cav;
  tr->zones[k] = (double)count_zones(w);
  tr->iterations[k] = (double)A->its;
  for (int q = 0; q < VEHL_NQ; q++) tr->q[q][k] = vehl_quantity_get(res, q);
  if (tr->state) memcpy(tr->state + k * A->n1, w->x, A->n1 * sizeof(double));
  tr->n++;
  return VEHL_SUCCESS;
}

/* Locate the fold between the point (yk, muk, tk) and the next one at sigma = ds (Illinois on
   g(sigma) = dmu/ds). Leaves the workspace loaded at the fold; returns its lambda change. */
static int locate_fold(arc *A, double ds, double g_lo, double g_hi, const vehl_arclength_opts *o,
                       size_t *evals, double *dlam)
{
  double s_lo = 0, s_hi = ds, lam_prev = NAN;
  int side = 0;
  *evals = 0;
  *dlam = INFINITY;
  double best = INFINITY;
  for (int it = 0; it < 60; it++) {
    double sig = (s_lo * g_hi - s_hi * g_lo) / (g_hi - g_lo);
    if (!(sig > s_lo && sig < s_hi)) sig = 0.5 * (s_lo + s_hi);
    for (size_t i = 0; i < A->n1; i++) A->y[i] = A->yk[i] + sig * A->tk[i];
    A->mu = A->muk + sig * A->tmuk;
    int st = arc_correct(A, sig, o->max_corrector);
    (*evals)++;
    if (st) return st;
    double g;
    st = arc_tangent(A, A->y, A->mu, A->tn, &g, A->tk, A->tmuk, 0);
    if (st) return st;
    double lam = A->mu * A->Lam;
    if (isfinite(lam_prev)) *dlam = fabs(lam - lam_prev);
    best = fmin(best, *dlam);
    lam_prev = lam;
    if ((*dlam <= o->fold_rtol * fabs(lam) && fabs(g) < 1e-3) || g == 0) break;
    if ((g > 0) == (g_lo > 0)) {
      s_lo = sig; g_lo = g;
      if (side == -1) g_hi *= 0.5;
      side = -1;
    } else {
      s_hi = sig; g_hi = g;
      if (side == 1) g_lo *= 0.5;
      side = 1;
    }
    if (s_hi - s_lo < 1e-15 * ds) break;
  }
  /* leave the workspace at the last corrected point */
  return arc_load(A, A->y, A->mu);
}

static void finish_trace(vehl_trace *tr, double dir)
{
  for (size_t k = 0; k < tr->n; k++)
    tr->reachable[k] = tr->is_fold[k] || tr->dlds[k] * dir > 0;
}

/* the trace proper, from the converged point loaded in the workspace (A->y, A->mu) */
static int trace(arc *A, double to, double floor_, const vehl_arclength_opts *o,
                 vehl_trace *tr, vehl_result *res)
{
  vehl_workspace *w = A->w;
  const double dir = to * 1.0 >= A->mu * A->Lam ? 1.0 : -1.0;
  const double mu_to = to / A->Lam, mu_floor = floor_ / A->Lam;
  const size_t set_cap = o->max_set_change ? o->max_set_change
                         : (A->N / 16 > 8 ? A->N / 16 : 8);
  int *act_k = malloc(A->N * sizeof(int)), *act_n = malloc(A->N * sizeof(int));
  if (!act_k || !act_n) { free(act_k); free(act_n); return VEHL_ENOMEM; }
  int st = arc_tangent(A, A->y, A->mu, A->tk, &A->tmuk, NULL, 0, dir);
  if (!st) st = arc_load(A, A->y, A->mu);
  if (!st) st = record(A, tr, res, 0.0, A->tmuk * A->Lam, 0);
  memcpy(act_k, w->act, A->N * sizeof(int));
  double s = 0, ds = o->ds;
  int branch = 0;
  size_t zones_k = tr->n ? (size_t)tr->zones[0] : 0;
  tr->reached = 0;
  while (!st) {
    memcpy(A->yk, A->y, A->n1 * sizeof(double));
    A->muk = A->mu;
    /* past the end along the tangent: land on lambda = to at fixed parameter */
    int last = dir * (A->muk + ds * A->tmuk - mu_to) >= 0 && dir * A->tmuk > 0;
    double sig;
    if (last) {
      double dm = mu_to - A->muk;
      for (size_t i = 0; i < A->n1; i++) { A->y[i] = A->yk[i] + dm / A->tmuk * A->tk[i]; A->cy[i] = 0; }
      A->mu = mu_to;
      A->cmu = 1.0;
      sig = dm;
    } else {
      for (size_t i = 0; i < A->n1; i++) A->y[i] = A->yk[i] + ds * A->tk[i];
      A->mu = A->muk + ds * A->tmuk;
      memcpy(A->cy, A->tk, A->n1 * sizeof(double));
      A->cmu = A->tmuk;
      sig = ds;
    }
    memcpy(A->yp, A->y, A->n1 * sizeof(double));
    double mu_pred = A->mu;
    int sc = arc_correct(A, sig, o->max_corrector);
    double dep = INFINITY;
    size_t changed = 0;
    if (!sc) {
      for (size_t i = 0; i < A->n1; i++) A->dv[i] = A->y[i] - A->yp[i];
      dep = sqrt(wdot(A, A->dv, A->dv) + (A->mu - mu_pred) * (A->mu - mu_pred));
      for (size_t i = 0; i < A->N; i++) changed += act_k[i] != w->act[i];
    }
    double step = last ? fabs(sig / A->tmuk) : ds;
    int refine = sc || dep > o->max_departure * step || changed > set_cap;
    if (refine && ds > o->ds_min) {
      if (o->verbose)
        fprintf(stderr, " arclength: step %.3g refined (status %d, departure %.3g, %zu arcs "
                "changed)\n", ds, sc, dep / step, changed);
      ds *= 0.5;
      memcpy(A->y, A->yk, A->n1 * sizeof(double));
      A->mu = A->muk;
      continue;
    }
    if (sc) { st = sc; break; }
    /* accepted: the tangent at the new point, oriented along the old one */
    double tmun;
    st = arc_tangent(A, A->y, A->mu, A->tn, &tmun, A->tk, A->tmuk, 0);
    if (st) break;
    if ((st = arc_load(A, A->y, A->mu))) break;
    memcpy(act_n, w->act, A->N * sizeof(int));
    s += step;
    if (!last && tmun * A->tmuk < 0 && A->pass_folds) {
      /* the load continuation passes the fold: only its count is reported (w->stats.folds);
         the point after it is the accepted one either way */
      tr->nfold++;
      branch++;
    } else if (!last && tmun * A->tmuk < 0 && tr->nfold < VEHL_TRACE_MAX_FOLDS) {
      /* a turning point between k and k + 1: locate it, record it, then the new point */
      double *ysave = malloc(A->n1 * sizeof(double)), musave = A->mu;
      size_t its = A->its;
      if (!ysave) { st = VEHL_ENOMEM; break; }
      memcpy(ysave, A->y, A->n1 * sizeof(double));
      size_t ev = 0;
      double dlam = NAN;
      int sf = locate_fold(A, ds, A->tmuk, tmun, o, &ev, &dlam);
      if (!sf) {
        vehl_fold *f = &tr->fold[tr->nfold];
        double sfold = 0;
        for (size_t i = 0; i < A->n1; i++) A->dv[i] = A->y[i] - A->yk[i];
        sfold = wdot(A, A->tk, A->dv) + A->tmuk * (A->mu - A->muk);
        sf = record(A, tr, res, s - step + sfold, 0.0, 1);
        if (!sf) {
          f->lambda = A->mu * A->Lam;
          f->index = tr->n - 1;
          f->branch_before = branch;
          f->branch_after = branch + 1;
          f->h_min = res->h_min; f->p_max = res->p_max; f->chi_B = res->chi_B;
          f->evaluations = ev;
          f->lambda_change = dlam;
          tr->branch[f->index] = branch;
          tr->nfold++;
          if (!o->quiet)
            fprintf(stderr, "arclength: fold %zu at lambda = %.10g (located to %.1e; h_min = %.6g "
                    "m, p_max = %.6g Pa, chi_B = %.6g): branch %d turns into branch %d\n",
                    tr->nfold, f->lambda, dlam, f->h_min, f->p_max, f->chi_B, branch, branch + 1);
        }
      }
      if (sf && !o->quiet)
        fprintf(stderr, "arclength: a fold between lambda = %.8g and %.8g could not be located "
                "(status %d)\n", A->muk * A->Lam, musave * A->Lam, sf);
      branch++;
      memcpy(A->y, ysave, A->n1 * sizeof(double));
      A->mu = musave;
      free(ysave);
      if ((st = arc_load(A, A->y, A->mu))) break;
      w->lcp_predict = 1;
      vehl_ws_newton_direction(w); /* restore the active set of the new point */
      A->its = its;
    }
    if ((st = record(A, tr, res, s, tmun * A->Lam, 0))) break;
    tr->branch[tr->n - 1] = branch;
    size_t zn = (size_t)tr->zones[tr->n - 1];
    if (zn != zones_k) {
      tr->zone_changes++;
      if (!o->quiet)
        fprintf(stderr, "arclength: pressurised zones %zu -> %zu between lambda = %.6g and %.6g "
                "(the active set changed on %zu arcs)\n", zones_k, zn, A->muk * A->Lam,
                A->mu * A->Lam, changed);
    }
    zones_k = zn;
    memcpy(act_k, act_n, A->N * sizeof(int));
    if (o->verbose)
      fprintf(stderr, " arclength: lambda %.8g ds %.3g its %zu dlambda/ds %.3g\n",
              A->mu * A->Lam, step, A->its, tmun * A->Lam);
    memcpy(A->tk, A->tn, A->n1 * sizeof(double));
    A->tmuk = tmun;
    if (last) { tr->reached = 1; break; }
    if (dir * (A->mu - mu_floor) < -1e-12 * fabs(mu_floor)) { st = VEHL_ESTALL; break; } /* back */
    if (A->its <= 3) ds = fmin(ds * 1.6, o->ds_max);
    else if (A->its >= 7) ds *= 0.6;
  }
  free(act_k);
  free(act_n);
  finish_trace(tr, dir);
  return st;
}

int vehl_arclength_run(vehl_workspace *ws, const vehl_params *base, vehl_sweep_setter *set,
                       double from, double to, const vehl_solver_opts *opt,
                       const vehl_arclength_opts *ao, vehl_trace *tr)
{
  if (!ws || !base || !set || !tr) VEHL_ERROR("arclength: NULL argument", VEHL_EINVAL);
  if (!isfinite(from) || !isfinite(to) || from == to)
    VEHL_ERRORF(VEHL_EINVAL, "arclength: from = %g, to = %g: finite and different", from, to);
  if (tr->N != ws->N || base->N != ws->N)
    VEHL_ERROR("arclength: trace, parameters and workspace must have the same N", VEHL_EINVAL);
  if (base->mode != VEHL_MODE_EHL || base->prescribe_e)
    VEHL_ERROR("arclength: EHL mode with the load given (prescribe_e = 0)", VEHL_EINVAL);
  vehl_arclength_opts o = ao ? *ao : vehl_arclength_opts_default();
  if (!(o.ds > 0 && o.ds_min > 0 && o.ds_max >= o.ds && o.max_departure > 0))
    VEHL_ERROR("arclength: ds, ds_min, ds_max (>= ds) and max_departure must be > 0", VEHL_EINVAL);
  tr->n = 0; tr->nfold = 0; tr->zone_changes = 0; tr->reached = 0;
  free(tr->state);
  tr->state = NULL;
  if (o.keep_states && !(tr->state = malloc(tr->cap * (ws->N + 2) * sizeof(double))))
    VEHL_ERROR("arclength: out of memory", VEHL_ENOMEM);
  vehl_params p0 = *base;
  set(&p0, from);
  vehl_result *res = vehl_result_alloc(ws->N);
  if (!res) VEHL_ERROR("arclength: out of memory", VEHL_ENOMEM);
  int st = vehl_solve(ws, &p0, opt, res);
  if (st) { vehl_result_free(res); return st; }
  arc A;
  double Lam = o.scale > 0 ? o.scale : fabs(to - from);
  st = arc_init(&A, ws, base, set, opt, Lam);
  if (!st) {
    A.pref = ws->ps;
    memcpy(A.y, ws->x, A.n1 * sizeof(double));
    A.mu = from / Lam;
    ws->pc = NULL;
    st = trace(&A, to, from, &o, tr, res);
    tr->corrector_its = A.total_its;
  }
  arc_free(&A);
  vehl_result_free(res);
  if (!st && !tr->reached) st = VEHL_ESTALL;
  return st;
}

int vehl_arclength_solve_on(vehl_workspace *ws, const vehl_params *base, vehl_sweep_setter *set,
                            const vehl_trace *tr, size_t k, double lambda,
                            const vehl_solver_opts *opt, vehl_result *res)
{
  if (!ws || !tr || !tr->state || k + 1 >= tr->n || !res)
    VEHL_ERROR("arclength_solve_on: needs a trace with states and a segment k < n - 1",
               VEHL_EINVAL);
  const size_t N = ws->N, n1 = N + 2;
  double l0 = tr->lambda[k], l1 = tr->lambda[k + 1];
  double u = l1 != l0 ? (lambda - l0) / (l1 - l0) : 0.0;
  vehl_params p = *base;
  set(&p, lambda);
  /* only the load differs from the current plan: rescale it, keep the operators (a re-plan
     rebuilds the compliance operator: the cost of a point checked against a load trace) */
  vehl_params q = ws->par;
  q.W = p.W;
  int st = VEHL_SUCCESS;
  if (ws->planned && memcmp(&q, &p, sizeof p) == 0) {
    if (opt && (st = vehl_solver_opts_check(opt))) return st; /* as vehl_ws_plan would */
    ws->opt = opt ? *opt : vehl_solver_opts_default();
    vehl_ws_set_load(ws, p.W, p.load_angle);
    ws->W_target = p.W; /* the load asked for: a result is checked at it (vehl_ws_validity_model) */
    memset(&ws->stats, 0, sizeof ws->stats);
    ws->lcp_predict = 1;
  } else if ((st = vehl_ws_plan(ws, &p, opt))) return st;
  /* the stored states are scaled by p_s of their own load */
  vehl_params p0 = *base, p1 = *base;
  set(&p0, l0);
  set(&p1, l1);
  const double s0 = p0.W / p.W, s1 = p1.W / p.W;
  for (size_t i = 0; i < n1; i++) {
    double a = tr->state[k * n1 + i], b = tr->state[(k + 1) * n1 + i];
    if (i < N) { a *= s0; b *= s1; }
    ws->x[i] = (1 - u) * a + u * b;
  }
  ws->pc = NULL;
  vehl_ws_refresh(ws);
  vehl_ws_reset_watch(ws);
  st = vehl_ws_newton(ws, ws->opt.max_iter);
  return vehl_ws_finish(ws, st, res, "solve on a traced branch");
}

int vehl_arclength_reach_load(vehl_workspace *w, double W0, double W1, size_t *folds,
                              double *W_end)
{
  if (W_end) *W_end = W0;
  vehl_arclength_opts o = vehl_arclength_opts_default();
  o.quiet = !w->opt.verbose;
  o.verbose = w->opt.verbose;
  o.max_points = 2000;
  /* the folds are passed, not located (pass_folds below) */
  vehl_trace *tr = vehl_trace_alloc(w->N, o.max_points);
  vehl_result *res = vehl_result_alloc(w->N);
  arc A;
  vehl_params base = w->par;
  int st = tr && res ? arc_init(&A, w, &base, vehl_sweep_set_load, &w->opt, W1) : VEHL_ENOMEM;
  if (!st) {
    vehl_ws_set_load(w, W0, base.load_angle);
    vehl_ws_refresh(w);
    A.pref = w->ps;
    memcpy(A.y, w->x, A.n1 * sizeof(double));
    A.mu = W0 / W1;
    A.pass_folds = 1;
    w->pc = NULL;
    /* how far the curve may go back on its way around folds: to 5 % of the start going up,
       to 20 times it going down */
    st = trace(&A, W1, W1 > W0 ? 0.05 * W0 : 20 * W0, &o, tr, res);
    if (!st && !tr->reached) st = VEHL_ESTALL;
    if (folds) *folds = tr->nfold;
    if (W_end && tr->n) *W_end = tr->lambda[tr->n - 1];
    w->stats.iterations += A.total_its;
    w->stats.linear_solves += A.total_its;
  }
  if (tr && res) arc_free(&A);
  vehl_trace_free(tr);
  vehl_result_free(res);
  return st;
}
