/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_model.c: the model a target accuracy needs — material reduction, rigid bodies, grid
# and algebraic tolerance, each with an estimate checked on the problem itself (vehl_model.h)

Order of the choices: (1) the full model on the first grid N0; (2) the a-priori Prony reduction
of each body over its excited band, checked against (1) on N0; (3) bodies whose displacement in
(1) is a small fraction of the film made rigid, checked against (1) on N0; (4) grid doubling
from the chosen model's N0 solve, each grid solved only as far as the target needs.
*/
#include "vehl_model.h"
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define NQ VEHL_MODEL_NQ
#define WARM_NMAX 2048  /* up to here a finer grid is warm-started with dense Newton steps; above,
                           the sequenced cold solve (Newton-Krylov, vehl_continuation.c) is faster */
#define TOL_START 1e-6  /* scaled residual at which the algebraic control takes over (the
                           largest tolerance the solver accepts, vehl_solver_opts_check) */
#define FIRST_TRIES 3    /* grids N0, 2 N0, 4 N0 tried for the first solve (see (1) below) */
#define ALG_ITER_MAX 30 /* Newton iterations of the algebraic control per grid */
/* the Richardson estimate is multiplied by this. With 1.25 (Roache's three-grid factor) the
   estimate of the quantity that decides N was measured to be up to 1.34x below its error against
   the fine-grid references (make bench-accuracy: EHL Fig. 2, h_min at 1e-3), i.e. not a bound;
   2 covers the worst measured case with a margin of 1.2 */
#define RICHARDSON_SAFETY 2.0

const char *const vehl_model_qname[NQ] = {"eps", "h_min", "p_max", "chi_B", "chi_J", "chi_vB",
                                          "chi_vJ"};

vehl_accuracy vehl_accuracy_default(void)
{
  vehl_accuracy a;
  memset(&a, 0, sizeof a);
  a.rtol = 1e-3;
  a.N0 = 128;
  a.Nmax = 16384;
  a.reduce_material = 1;
  a.allow_rigid = 1;
  a.share_model = 0.25;
  a.share_alg = 0.1;
  return a;
}

int vehl_accuracy_check(const vehl_accuracy *a)
{
  if (!a) VEHL_ERROR("accuracy: NULL", VEHL_EINVAL);
  if (!(a->rtol > 0 && a->rtol <= 0.5))
    VEHL_ERRORF(VEHL_EINVAL, "accuracy = %g: the relative target must lie in (0, 0.5]", a->rtol);
  for (int q = 0; q < NQ; q++)
    if (!(a->q_rtol[q] >= 0 && a->q_rtol[q] <= 0.5))
      VEHL_ERRORF(VEHL_EINVAL, "accuracy of %s = %g: must lie in (0, 0.5] (0: the common target)",
                  vehl_model_qname[q], a->q_rtol[q]);
  if (a->N0 < 32 || a->Nmax < a->N0)
    VEHL_ERRORF(VEHL_EINVAL, "N0 = %zu, Nmax = %zu: need 32 <= N0 <= Nmax", a->N0, a->Nmax);
  if (!(a->share_model >= 0 && a->share_model < 1) || !(a->share_alg > 0 && a->share_alg < 1) ||
      !(a->share_model + a->share_alg < 1))
    VEHL_ERRORF(VEHL_EINVAL, "share_model = %g, share_alg = %g: need 0 <= share_model, "
                "0 < share_alg and share_model + share_alg < 1", a->share_model, a->share_alg);
  return VEHL_SUCCESS;
}

double vehl_accuracy_target(const vehl_accuracy *a, int q)
{
  return a->q_rtol[q] > 0 ? a->q_rtol[q] : a->rtol;
}

void vehl_model_quantities(const vehl_result *r, double q[NQ])
{
  q[0] = r->eps; q[1] = r->h_min; q[2] = r->p_max; q[3] = r->chi_B; q[4] = r->chi_J;
  q[5] = r->chi_vB; q[6] = r->chi_vJ;
}

void vehl_model_rel_error(const double q[NQ], const double ref[NQ], double e[NQ])
{
  const double torque = fmax(fabs(ref[3]), fabs(ref[4]));
  for (int j = 0; j < NQ; j++) {
    double s = fmax(fabs(ref[j]), j >= 3 ? torque : 0);
    e[j] = s > 0 ? fabs(q[j] - ref[j]) / s : fabs(q[j] - ref[j]) > 0 ? INFINITY : 0;
  }
}

/* ------------------------------------------------------------ the material over its band */

#define NS 161 /* sample frequencies: s = 0 and NS - 1 log-spaced modes 1 .. nmax */
typedef struct { double Jg; size_t n; double C[VEHL_MAX_PRONY], tau[VEHL_MAX_PRONY]; } prony;

static double complex prony_J(const prony *p, double s)
{
  double complex J = p->Jg;
  for (size_t k = 0; k < p->n; k++) J += p->C[k] / (1.0 + I * s * p->tau[k]);
  return J;
}

static double prony_change(const prony *p, const double *s, const double complex *Jf)
{
  double m = 0;
  for (int i = 0; i < NS; i++) m = fmax(m, cabs(prony_J(p, s[i]) - Jf[i]) / cabs(Jf[i]));
  return m;
}

static void prony_remove(prony *p, size_t k)
{
  for (size_t j = k + 1; j < p->n; j++) { p->C[j - 1] = p->C[j]; p->tau[j - 1] = p->tau[j]; }
  p->n--;
}

int vehl_model_reduce_material(const vehl_material *m, double omega, double nmax, double budget,
                               vehl_material *out, double *change, size_t *merged,
                               size_t *dropped)
{
  if (!m || !out) VEHL_ERROR("reduce_material: NULL argument", VEHL_EINVAL);
  *out = *m;
  if (change) *change = 0;
  if (merged) *merged = 0;
  if (dropped) *dropped = 0;
  if (m->kind != VEHL_VISCOELASTIC || m->history != VEHL_HISTORY_EXACT) return VEHL_SUCCESS;
  if (!(nmax >= 1) || !(budget >= 0))
    VEHL_ERRORF(VEHL_EINVAL, "reduce_material: nmax = %g, budget = %g: need nmax >= 1, "
                "budget >= 0", nmax, budget);
  double s[NS];
  double complex Jf[NS];
  s[0] = 0;
  for (int i = 1; i < NS; i++) s[i] = fabs(omega) * pow(nmax, (double)(i - 1) / (NS - 2));
  prony cur = {1.0 / m->E_inf, m->nterms, {0}, {0}};
  memcpy(cur.C, m->C, m->nterms * sizeof(double));
  memcpy(cur.tau, m->tau, m->nterms * sizeof(double));
  for (int i = 0; i < NS; i++) Jf[i] = prony_J(&cur, s[i]);
  size_t nm = 0, nd = 0;
  double reached = 0;
  for (;;) { /* greedy: the cheapest simplification while the bound holds */
    prony best = cur, cand;
    double bestc = INFINITY;
    int bestop = -1;
    for (size_t k = 0; k < cur.n; k++) {
      for (int op = 0; op < 4; op++) {
        cand = cur;
        if (op == 0) { cand.Jg += cand.C[k]; prony_remove(&cand, k); }   /* elastic over the band */
        else if (op == 1) prony_remove(&cand, k);                        /* negligible */
        else { /* with the next term: C summed, tau matching the low (op 2) or high (op 3) end */
          size_t l = k + 1;
          if (l >= cur.n) continue;
          double C = cur.C[k] + cur.C[l];
          cand.tau[k] = op == 2 ? (cur.C[k] * cur.tau[k] + cur.C[l] * cur.tau[l]) / C
                                : C / (cur.C[k] / cur.tau[k] + cur.C[l] / cur.tau[l]);
          cand.C[k] = C;
          prony_remove(&cand, l);
        }
        double c = prony_change(&cand, s, Jf);
        if (c < bestc) { bestc = c; best = cand; bestop = op; }
      }
    }
    if (bestop < 0 || !(bestc <= budget)) break;
    cur = best;
    reached = bestc;
    if (bestop == 1) nd++; else nm++;
  }
  if (cur.n == m->nterms) return VEHL_SUCCESS; /* nothing to simplify */
  out->nterms = cur.n;
  memset(out->C, 0, sizeof out->C);
  memset(out->tau, 0, sizeof out->tau);
  memcpy(out->C, cur.C, cur.n * sizeof(double));
  memcpy(out->tau, cur.tau, cur.n * sizeof(double));
  out->E_inf = 1.0 / cur.Jg;
  if (cur.n == 0) out->kind = VEHL_ELASTIC;
  if (change) *change = reached;
  if (merged) *merged = nm;
  if (dropped) *dropped = nd;
  return VEHL_SUCCESS;
}

/* ------------------------------------------------------------ one grid, solved as far as needed */

typedef struct {
  size_t N;
  vehl_result *r;
  double q[NQ];
  double alg[NQ];   /* estimated algebraic error, relative */
  double resid;     /* scaled residual reached */
  double umax[2];   /* max |u_B|, |u_J| [m] */
} grid;

static void grid_free(grid *g)
{
  if (g) { vehl_result_free(g->r); memset(g, 0, sizeof *g); }
}

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Newton on w until the estimated algebraic error of every quantity is below alg[j]: the change
   of the quantities over an iteration times rho/(1 - rho), rho the residual's contraction. */
static int refine(vehl_workspace *w, vehl_result *r, const double alg_t[NQ], double alg[NQ],
                  size_t *its)
{
  double q0[NQ], q1[NQ], d[NQ];
  int st = vehl_solver_result(w, r);
  if (st) return st;
  vehl_model_quantities(r, q0);
  for (int j = 0; j < NQ; j++) alg[j] = INFINITY;
  vehl_ws_reset_watch(w);
  for (size_t it = 0; it < ALG_ITER_MAX; it++) {
    const double r0 = w->resid;
    st = vehl_solver_iterate(w);
    if (st < 0) return st;
    (*its)++;
    int s2 = vehl_solver_result(w, r);
    if (s2) return s2;
    vehl_model_quantities(r, q1);
    vehl_model_rel_error(q1, q0, d);
    double rho = r0 > 0 ? w->resid / r0 : 0;
    /* at the round-off floor the residual no longer contracts: the change itself is the bound */
    const double factor = w->resid < 1e-13 ? fmax(1.0, rho / (1 - fmin(rho, 0.5)))
                          : rho < 0.9 ? rho / (1 - rho) : INFINITY;
    int done = st == VEHL_SUCCESS && isfinite(factor);
    for (int j = 0; j < NQ; j++) {
      alg[j] = d[j] * factor;
      if (!(alg[j] <= alg_t[j])) done = 0;
    }
    memcpy(q0, q1, sizeof q0);
    if (done) return VEHL_SUCCESS;
    if (st) { /* the line search stalled: at the round-off floor the last change is the bound */
      if (w->resid < 1e-13) {
        int ok = 1;
        for (int j = 0; j < NQ; j++) { alg[j] = d[j]; if (!(alg[j] <= alg_t[j])) ok = 0; }
        if (ok) return VEHL_SUCCESS;
      }
      return st;
    }
  }
  return VEHL_EMAXITER;
}

/* solve par on N (warm from prev when N <= WARM_NMAX), then the algebraic control */
static int solve_grid(const vehl_params *par, const vehl_solver_opts *opt0, size_t N,
                      const grid *prev, const double alg_t[NQ], grid *g, vehl_model_card *card)
{
  vehl_params p = *par;
  p.N = N;
  vehl_solver_opts opt = *opt0;
  opt.tol = fmax(opt.tol, TOL_START);
  memset(g, 0, sizeof *g);
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  if (!w || !r) {
    vehl_workspace_free(w); vehl_result_free(r);
    VEHL_ERROR("accuracy: out of memory", VEHL_ENOMEM);
  }
  size_t its = 0, lin = 0;
  int st = VEHL_CONTINUE;
  if (prev && N <= WARM_NMAX && prev->N * 2 == N) {
    st = vehl_solver_set(w, &p, &opt);
    if (st == VEHL_SUCCESS) {
      double *x = vehl_solver_state(w);
      const double ps = p.W / (2 * p.R_B);
      for (size_t i = 0; i < N; i++) x[i] = prev->r->p[i / 2] / ps; /* each arc splits in two */
      x[N] = prev->r->ex / p.c;
      x[N + 1] = prev->r->ey / p.c;
      vehl_solver_set_load(w, p.W, p.load_angle); /* refresh the residual of the new state */
      st = vehl_ws_newton(w, opt.max_iter);
      if (st == VEHL_SUCCESS) st = vehl_ws_validity(w, 0);
      its += w->stats.iterations;
      lin += w->stats.linear_solves;
      if (st) st = VEHL_CONTINUE;
    }
  }
  int reported = 0; /* a stop of vehl_solve has its own message (kept: not overwritten below) */
  if (st != VEHL_SUCCESS) {
    st = vehl_solve(w, &p, &opt, r);
    reported = st != VEHL_SUCCESS;
    its += r->stats.iterations;
    lin += r->stats.linear_solves;
  }
  if (st == VEHL_SUCCESS) {
    size_t before = w->stats.linear_solves;
    st = refine(w, r, alg_t, g->alg, &its);
    lin += w->stats.linear_solves - before;
  }
  /* the final check: the state passes the solver's test at the tolerance recorded, and the
     validity checks of the model (film, eccentricity) */
  if (st == VEHL_SUCCESS) {
    g->resid = w->resid;
    if (vehl_solver_test(w, g->resid) != VEHL_SUCCESS) st = VEHL_ESTALL;
  }
  if (st == VEHL_SUCCESS) st = vehl_ws_finish(w, st, r, "accuracy-controlled solve");
  else if (st > 0 && !reported) vehl_ws_finish(w, st, NULL, "accuracy-controlled solve");
  if (card) {
    card->solves++;
    card->iterations += its;
    card->linear_solves += lin;
    card->work += (double)N * (double)its;
  }
  vehl_workspace_free(w);
  if (st) { vehl_result_free(r); return st; }
  r->stats.iterations = its;
  r->stats.linear_solves = lin;
  g->N = N;
  g->r = r;
  vehl_model_quantities(r, g->q);
  for (size_t i = 0; i < N; i++) {
    g->umax[0] = fmax(g->umax[0], fabs(r->uB[i]));
    g->umax[1] = fmax(g->umax[1], fabs(r->uJ[i]));
  }
  return VEHL_SUCCESS;
}

/* ------------------------------------------------------------ the driver */

/* all quantities within share x target */
static int within(const double e[NQ], const double t[NQ], double share)
{
  for (int j = 0; j < NQ; j++) if (!(e[j] <= share * t[j])) return 0;
  return 1;
}

/* Richardson: the errors of the finer (ef) grid from the last two or three grids; per quantity,
   its observed order when the two differences are above the algebraic noise and of one sign
   (clamped to [1, 2]), order 1 when they alternate, else 1.2 (convergence study); each order
   into ord, the smallest returned */
static double richardson(const grid *g0, const grid *g1, const grid *g2, double ef[NQ],
                         double fac[NQ], double ord[NQ])
{
  double d21[NQ], d10[NQ];
  vehl_model_rel_error(g2->q, g1->q, d21);
  if (g0) vehl_model_rel_error(g1->q, g0->q, d10);
  double pmin = 3;
  for (int j = 0; j < NQ; j++) {
    double p = 1.2;
    if (g0) {
      const double noise = 3 * (g0->alg[j] + 2 * g1->alg[j] + g2->alg[j]);
      const double s21 = g2->q[j] - g1->q[j], s10 = g1->q[j] - g0->q[j];
      if (d21[j] > noise && d10[j] > noise) {
        if (s21 * s10 > 0) p = fmin(fmax(log2(d10[j] / d21[j]), 1.0), 2.0);
        else p = 1.0;
      }
    }
    const double f = pow(2, p);
    ef[j] = RICHARDSON_SAFETY * d21[j] / (f - 1);
    if (g0) ef[j] = fmax(ef[j], RICHARDSON_SAFETY * d10[j] / (f * (f - 1))); /* a crossing */
    fac[j] = f;
    ord[j] = p;
    pmin = fmin(pmin, p);
  }
  return pmin;
}

/* couette = film: the Couette shear acts on the film's arcs only, so its torque steps by a whole
   arc's share each time a film end moves to the next arc, and chi_B, chi_J converge in steps the
   three grids need not see (audit, session 10: SS, --accuracy=1e-4 took N = 2048 with chi_B
   estimated 2.7e-5 off, while N = 512, 1024, 2048, 4096 gave 2.54116, 2.54059, 2.54046, 2.54258
   e-3 against the limit 2.543914e-3: 9.8e-4 off). Their error is bounded below by one arc's
   Couette torque at each end of the film (the film ends are known only to an arc): that share,
   relative to the torque scale of vehl_model_rel_error, into e[3], e[4]; 0 with couette = 360 */
static void film_end_error(const vehl_params *P, const vehl_result *r, double e[NQ])
{
  for (int j = 0; j < NQ; j++) e[j] = 0;
  if (P->couette_full || P->mode != VEHL_MODE_EHL || !r) return;
  const size_t N = r->N;
  const double dth = 2 * M_PI / (double)N, RB = P->R_B, RJ = P->R_B - P->c;
  const double dv = fabs(P->omega_B * RB - P->omega_J * RJ);
  const size_t sup = vehl_supply_arc(P, N); /* p = 0 there, yet film */
  double s = 0;
  for (size_t i = 0; i < N; i++) {
    const size_t ip = (i + 1) % N;
    const double mi = P->cavitation == VEHL_CAV_JFO ? r->film[i] : (r->p[i] > 0 || i == sup);
    const double mp = P->cavitation == VEHL_CAV_JFO ? r->film[ip] : (r->p[ip] > 0 || ip == sup);
    s += fabs(mp - mi) * P->eta * dv / fmin(r->h[i], r->h[ip]) * RB * dth;
  }
  const double torque = fmax(fabs(r->chi_B), fabs(r->chi_J)) * P->W * RB;
  if (!(torque > 0)) return;
  e[3] = s * RB / torque;
  e[4] = s * RJ / torque;
}

int vehl_solve_accuracy(const vehl_params *par, const vehl_solver_opts *opt0,
                        const vehl_accuracy *acc0, vehl_result **res, vehl_model_card *card_out)
{
  if (!par || !res) VEHL_ERROR("solve_accuracy: NULL argument", VEHL_EINVAL);
  const double t_start = now();
  vehl_accuracy a = acc0 ? *acc0 : vehl_accuracy_default();
  int st = vehl_accuracy_check(&a);
  if (st) return st;
  vehl_params p = *par;
  /* JFO is solved densely up to VEHL_JFO_N_MAX arcs: the grids stop there (a target not met by
     then is refused at that grid; before, the doubling to 4096 returned "invalid argument") */
  const int jfo_cap = p.mode == VEHL_MODE_EHL && p.cavitation == VEHL_CAV_JFO &&
                      a.Nmax > VEHL_JFO_N_MAX;
  if (jfo_cap) a.Nmax = a.N0 <= VEHL_JFO_N_MAX ? VEHL_JFO_N_MAX : a.N0;
  p.N = a.N0;
  if ((st = vehl_params_check(&p))) return st;
  vehl_solver_opts opt = opt0 ? *opt0 : vehl_solver_opts_default();
  if ((st = vehl_solver_opts_check(&opt))) return st;
  vehl_model_card card;
  memset(&card, 0, sizeof card);
  card.kernel = p.bearing_kernel;
  card.order = NAN;
  double t[NQ], alg_t[NQ], tmin = INFINITY;
  for (int j = 0; j < NQ; j++) {
    t[j] = vehl_accuracy_target(&a, j);
    alg_t[j] = a.share_alg * t[j];
    tmin = fmin(tmin, t[j]);
    card.target[j] = t[j];
  }
  vehl_material *mat[2] = {&p.bearing, &p.journal};
  const double omg[2] = {p.omega_B, p.omega_J};
  for (int b = 0; b < 2; b++) {
    card.nterms_full[b] = mat[b]->kind == VEHL_VISCOELASTIC ? mat[b]->nterms : 0;
    card.band[b][0] = fabs(omg[b]);
    card.band[b][1] = 0.5 * (double)a.Nmax * fabs(omg[b]);
  }
  grid full, cur, g[3];
  memset(g, 0, sizeof g);
  double merr[NQ] = {0};
  /* (1) the full model on the first grid that solves. A coarse grid can stop where the problem
     does not (audit, session 10: SS at the Fig. 3 point with w_B = 0.4, u_bar = 1e-4 m/s: N = 128
     collapses the film, h_min/c = 3.3e-4 below the validity limit 1e-3, where N = 256 .. 2048
     give 1.19e-3 .. 1.23e-3, and the choice refused it): a stop on N0 (not an error of the input)
     is tried again on 2 N0 and 4 N0 within Nmax; the last grid's stop is the refusal */
  for (int k = 0;; k++) {
    st = solve_grid(&p, &opt, a.N0, NULL, alg_t, &full, &card);
    if (st) card.N_stopped = a.N0;
    if (st <= 0 || k + 1 >= FIRST_TRIES || 2 * a.N0 > a.Nmax) break;
    vehl_clear_error();
    a.N0 *= 2;
    p.N = a.N0;
  }
  card.N_first = a.N0;
  if (st) goto out;
  cur = full;
  int cur_is_full = 1;
  /* (2) a-priori material reduction over the band, checked on N0 */
  vehl_params pr = p;
  if (a.reduce_material && a.share_model > 0) {
    /* the a-priori budget on |dJ|/|J|; when the check fails, the measured sensitivity of the
       quantities to it sets a smaller budget (at most three attempts) */
    double budget = a.share_model * tmin;
    for (int attempt = 0; attempt < 3 && budget > 0; attempt++) {
      vehl_material *mr[2] = {&pr.bearing, &pr.journal};
      size_t nchg = 0;
      double bound[2];
      size_t nm[2], nd[2];
      for (int b = 0; b < 2; b++) {
        vehl_model_reduce_material(mat[b], omg[b], 0.5 * (double)a.Nmax, budget, mr[b],
                                   &bound[b], &nm[b], &nd[b]);
        nchg += nm[b] + nd[b];
      }
      if (!nchg) break;
      grid red;
      st = solve_grid(&pr, &opt, a.N0, NULL, alg_t, &red, &card);
      card.model_checks++;
      double e[NQ], worst = 0;
      if (st == VEHL_SUCCESS) {
        vehl_model_rel_error(red.q, full.q, e);
        for (int j = 0; j < NQ; j++) worst = fmax(worst, e[j] / (a.share_model * t[j]));
      }
      if (st == VEHL_SUCCESS && worst <= 1) {
        cur = red; cur_is_full = 0;
        memcpy(merr, e, sizeof merr);
        for (int b = 0; b < 2; b++) {
          card.merged[b] = nm[b]; card.dropped[b] = nd[b]; card.compliance_change[b] = bound[b];
          card.reduction_undone[b] = 0;
        }
        break;
      }
      /* undo: the bound held but the quantities moved too much (or the solve failed) */
      if (st == VEHL_SUCCESS) grid_free(&red);
      vehl_clear_error();
      st = VEHL_SUCCESS;
      pr = p;
      for (int b = 0; b < 2; b++) if (nm[b] + nd[b]) card.reduction_undone[b] = 1;
      budget *= worst > 1 && isfinite(worst) ? 0.5 / worst : 0;
    }
  }
  /* (3) bodies that barely deform: rigid, checked against the deformable solve on N0 */
  for (int b = 0; b < 2; b++) card.u_ratio[b] = full.umax[b] / full.r->h_min;
  if (a.allow_rigid && a.share_model > 0) {
    vehl_params pq = pr;
    vehl_material *mq[2] = {&pq.bearing, &pq.journal};
    int cand[2] = {0, 0};
    for (int b = 0; b < 2; b++)
      if (mat[b]->kind != VEHL_RIGID && card.u_ratio[b] <= a.share_model * tmin) {
        cand[b] = 1;
        *mq[b] = vehl_material_rigid();
      }
    if (cand[0] || cand[1]) {
      grid rg;
      st = solve_grid(&pq, &opt, a.N0, NULL, alg_t, &rg, &card);
      card.model_checks++;
      double e[NQ];
      if (st == VEHL_SUCCESS) vehl_model_rel_error(rg.q, full.q, e);
      if (st == VEHL_SUCCESS && within(e, t, a.share_model)) {
        if (!cur_is_full) grid_free(&cur);
        cur = rg; cur_is_full = 0;
        memcpy(merr, e, sizeof merr);
        pr = pq;
        for (int b = 0; b < 2; b++) card.made_rigid[b] = cand[b];
      } else {
        if (st == VEHL_SUCCESS) grid_free(&rg);
        vehl_clear_error();
        st = VEHL_SUCCESS;
        for (int b = 0; b < 2; b++) if (cand[b]) card.reduction_undone[b] = 1;
      }
    }
  }
  if (!cur_is_full) grid_free(&full);
  card.bearing = pr.bearing;
  card.journal = pr.journal;
  memcpy(card.err_model, merr, sizeof merr);
  /* (4) the grid: doubling from the chosen model's N0 solve */
  g[2] = cur;
  int done = 0, chosen = 2;
  double ef[NQ], fac[NQ], dc[NQ], df[NQ];
  for (size_t N = 2 * a.N0; N <= a.Nmax && !done; N *= 2) {
    grid nx;
    st = solve_grid(&pr, &opt, N, &g[2], alg_t, &nx, &card);
    if (st) { card.N_stopped = N; break; }
    grid_free(&g[0]);
    g[0] = g[1]; g[1] = g[2]; g[2] = nx;
    card.order = richardson(g[0].r ? &g[0] : NULL, &g[1], &g[2], ef, fac, card.order_q);
    if (!g[0].r) continue; /* the order is observed, not assumed: three grids first */
    int ok_c = 1, ok_f = 1;
    double ec[NQ], fe1[NQ], fe2[NQ];
    film_end_error(&pr, g[1].r, fe1);
    film_end_error(&pr, g[2].r, fe2);
    for (int j = 0; j < NQ; j++) {
      dc[j] = fmax(fac[j] * ef[j], fe1[j]); /* the coarser grid's error, the finer's */
      df[j] = fmax(ef[j], fe2[j]);
      ec[j] = dc[j] + g[1].alg[j] + merr[j];
      double e2 = df[j] + g[2].alg[j] + merr[j];
      if (!(ec[j] <= t[j])) ok_c = 0;
      if (!(e2 <= t[j])) ok_f = 0;
    }
    chosen = ok_c ? 1 : 2;
    done = ok_c || ok_f;
    for (int j = 0; j < NQ; j++) {
      card.err_disc[j] = chosen == 1 ? dc[j] : df[j];
      card.err_alg[j] = g[chosen].alg[j];
    }
  }
  if (st == VEHL_SUCCESS && !g[0].r && !done) { /* Nmax < 4 N0: no estimate possible */
    for (int j = 0; j < NQ; j++) { card.err_disc[j] = INFINITY; card.err_alg[j] = g[2].alg[j]; }
  }
  if (st == VEHL_SUCCESS) {
    grid *c = &g[chosen];
    card.N = c->N;
    card.tol = c->resid;
    memcpy(card.value, c->q, sizeof card.value);
    card.met = 1;
    for (int j = 0; j < NQ; j++) {
      card.err[j] = card.err_disc[j] + card.err_alg[j] + card.err_model[j];
      if (!(card.err[j] <= t[j])) card.met = 0;
    }
    *res = c->r;
    c->r = NULL;
    if (!done) {
      double worst = 0;
      int jw = 0;
      for (int j = 0; j < NQ; j++) if (card.err[j] / t[j] > worst) { worst = card.err[j] / t[j]; jw = j; }
      vehl_errorf(__FILE__, __LINE__, VEHL_EMAXITER,
                  "accuracy: estimated error of %s %.2g above its target %.2g at Nmax = %zu%s",
                  vehl_model_qname[jw], card.err[jw], t[jw], a.Nmax,
                  jfo_cap ? " (the largest grid of cavitation = jfo, which is solved densely)" : "");
      st = VEHL_EMAXITER;
    }
  }
  for (int k = 0; k < 3; k++) grid_free(&g[k]);
out:
  card.seconds = now() - t_start;
  if (card_out) *card_out = card;
  return st;
}
