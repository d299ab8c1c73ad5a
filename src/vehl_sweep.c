/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_sweep.c: sweeps in speed or load, warm-started point to point, with branch tracking

Warm starts: vehl_solve_warm (its secant predictor; where Newton fails after a load step it goes
along the branch by arclength, and a fold it passes is a jump); a step whose warm start fails is
halved before anything is solved cold (vehl_workspace.warm_only), the cold solve only at the
finest sub-step.
Branch tracking: the state y = (p / p_ref, e / c) of each converged point is compared with the
secant predictor through the two previous states (weighted norm of vehl_arclength.h); when the
departure exceeds half the step, the interval is bisected (parameters interpolated linearly in
the load and the speeds; other differing fields: detection only) and walked again, down to 1/32
of the step. A change that stays concentrated in the finest sub-step is a jump between branches
(the followed branch ended at a turning point, see vehl_arclength.h): reported, not silent.
*/
#include "vehl_sweep.h"
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
  s->branch = calloc(m, sizeof(int));
  s->jumped = calloc(m, sizeof(int));
  s->departure = calloc(m, sizeof(double));
  if (!s->branch || !s->jumped || !s->departure) { vehl_sweep_free(s); return NULL; }
  return s;
}

void vehl_sweep_free(vehl_sweep *s)
{
  if (!s) return;
  free(s->q[0]);
  free(s->x); free(s->residual); free(s->iterations); free(s->status); free(s->par);
  free(s->branch); free(s->jumped); free(s->departure);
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

/* ---------------------------------------------------------------- branch tracking */
typedef struct {
  size_t N, n1, have;   /* states held: 0, 1 or 2 */
  double *y0, *y1, *y; /* previous-but-one, previous, current (y units) */
  double t0, t1;        /* their sweep coordinates */
  double Wref;
} tracker;

static void state_y(const tracker *T, const vehl_workspace *ws, double *y)
{
  for (size_t i = 0; i < T->n1; i++) y[i] = ws->x[i] * (i < T->N ? ws->par.W / T->Wref : 1.0);
}

/* departure of the current state (T->y at t) from the secant predictor, relative to the step
   (t is the sweep's own coordinate x, in which the parameters are affine: linear in W, omega);
   0 with fewer than two previous states. Also |y - y1| / |y1 - y0| scaled: *share */
static double departure(const tracker *T, double t)
{
  if (T->have < 2 || T->t1 == T->t0) return 0.0;
  const double a = (t - T->t1) / (T->t1 - T->t0);
  double num = 0, den = 0;
  for (size_t i = 0; i < T->n1; i++) {
    double pred = T->y1[i] + a * (T->y1[i] - T->y0[i]);
    double e = T->y[i] - pred, st = pred - T->y1[i];
    double w = i < T->N ? 1.0 / (double)T->N : 1.0;
    num += w * e * e;
    den += w * st * st;
  }
  return sqrt(num) / fmax(sqrt(den), 1e-14);
}

/* |dy/dt| of the current step over |dy/dt| of the previous one (both with the weights above) */
static double slope_ratio(const tracker *T, double t)
{
  if (T->have < 2 || T->t1 == T->t0 || t == T->t1) return 0.0;
  double a = 0, b = 0;
  for (size_t i = 0; i < T->n1; i++) {
    double w = i < T->N ? 1.0 / (double)T->N : 1.0;
    double d1 = T->y[i] - T->y1[i], d0 = T->y1[i] - T->y0[i];
    a += w * d1 * d1;
    b += w * d0 * d0;
  }
  return (sqrt(a) / fabs(t - T->t1)) / fmax(sqrt(b) / fabs(T->t1 - T->t0), 1e-300);
}

static void push(tracker *T, double t)
{
  double *tmp = T->y0; T->y0 = T->y1; T->y1 = T->y; T->y = tmp;
  T->t0 = T->t1; T->t1 = t;
  if (T->have < 2) T->have++;
}

/* params at u in [0, 1] between a and b: W, omega_B, omega_J interpolated; 0 if a and b differ
   in any other field */
static int interpolate(const vehl_params *a, const vehl_params *b, double u, vehl_params *out)
{
  vehl_params q = *b;
  q.W = a->W; q.omega_B = a->omega_B; q.omega_J = a->omega_J;
  /* the supply angle too (a step of a theta_supply sweep went straight to a cold solve: HS, N =
     1024, 90 .. 240 deg in 10-degree steps stopped at 240 after 1498 iterations, while 1-degree
     steps reach it; session 10) */
  const int ts = isfinite(a->theta_supply) && isfinite(b->theta_supply);
  if (ts) q.theta_supply = a->theta_supply;
  if (memcmp(&q, a, sizeof q) != 0) return 0;
  *out = *a;
  out->W = a->W + u * (b->W - a->W);
  out->omega_B = a->omega_B + u * (b->omega_B - a->omega_B);
  out->omega_J = a->omega_J + u * (b->omega_J - a->omega_J);
  if (ts) out->theta_supply = a->theta_supply + u * (b->theta_supply - a->theta_supply);
  return 1;
}

/* The continuity of a step, checked backwards: from the converged state B at pb (loaded in ws) a
   warm solve at pa. On the branch that connects them it returns the state A the step started
   from (xa); another state there means the step crossed a turning point, where the branch it
   followed ended, and B lies on another branch: 1 (a jump). The secant departure alone cannot
   see that when the step is coarse: HS, F = 2.95e-3, w_B = 0.1, 0.205, 0.3 went from one branch
   to the other with the departure below its threshold (the secant happened to predict the other
   branch; h_min at 0.205 is 1.0585e-5 m going up, 1.2748e-5 going down; found by an audit,
   session 9). 0: the same state (within 1e-6 of |A| or 1 % of |B - A|); -1: the backward solve
   did not converge (not decided). The workspace is left at B as it was (state, secant memory,
   statistics); the result `r` is not touched. */
static int reverse_check(vehl_workspace *ws, const tracker *T, const double *xa,
                         const vehl_params *pa, const vehl_solver_opts *opt)
{
  const size_t n1 = T->n1, N = T->N;
  double *xb = malloc(n1 * sizeof(double)), *wp = malloc(2 * n1 * sizeof(double));
  vehl_result *r2 = vehl_result_alloc(N);
  if (!xb || !wp || !r2) { free(xb); free(wp); vehl_result_free(r2); return -1; }
  memcpy(xb, ws->x, n1 * sizeof(double));
  const vehl_params pb = ws->par;
  const vehl_stats stb = ws->stats;
  const int ok = ws->wprev_ok;
  const vehl_params wpp = ws->wprev_par;
  const int have_w = ws->wprev && ws->wlast;
  if (have_w) {
    memcpy(wp, ws->wprev, n1 * sizeof(double));
    memcpy(wp + n1, ws->wlast, n1 * sizeof(double));
  }
  ws->warm_only = 1;
  int st = vehl_solve_warm(ws, pa, opt, r2);
  ws->warm_only = 0;
  int out = -1;
  if (st == VEHL_SUCCESS) {
    double d = 0, a = 0, s = 0;
    for (size_t i = 0; i < n1; i++) {
      const double w = i < N ? 1.0 / (double)N : 1.0;
      const double yb = xb[i] * (i < N ? pb.W / pa->W : 1.0); /* B in A's pressure scale */
      d += w * (ws->x[i] - xa[i]) * (ws->x[i] - xa[i]);
      a += w * xa[i] * xa[i];
      s += w * (yb - xa[i]) * (yb - xa[i]);
    }
    out = sqrt(d) > fmax(1e-6 * sqrt(a), 0.01 * sqrt(s));
  }
  if (vehl_ws_warm_reset(ws, xb, &pb, opt)) out = -1;
  ws->stats = stb;
  ws->wprev_ok = ok;
  ws->wprev_par = wpp;
  if (have_w && ws->wprev && ws->wlast) {
    memcpy(ws->wprev, wp, n1 * sizeof(double));
    memcpy(ws->wlast, wp + n1, n1 * sizeof(double));
  }
  free(xb); free(wp); vehl_result_free(r2);
  return out;
}

#define VEHL_SWEEP_DEPARTURE 0.5
#define VEHL_SWEEP_DEPTH 5
#define VEHL_SWEEP_JUMP 8.0 /* slope ratio of a jump at the finest sub-step */
/* from the converged state at `pa` (coordinate 0) to `pb` (coordinate 1), in sub-steps when the
   departure asks for it. Returns the solve status at pb; *jump = 1 when a jump was found. */
static int advance(vehl_workspace *ws, tracker *T, const vehl_params *pa, const vehl_params *pb,
                   double ta, double tb, int depth, const vehl_solver_opts *opt, vehl_result *r,
                   vehl_sweep *out, int *jump, double *dep)
{
  const size_t n1 = T->n1;
  double *save = malloc(n1 * sizeof(double));
  if (!save) return VEHL_ENOMEM;
  memcpy(save, ws->x, n1 * sizeof(double));
  vehl_params psave = ws->par;
  vehl_params pm;
  /* the warm start (Newton, or arclength along the branch when only the load changed) first;
     where it does not converge, the step is halved before anything is solved cold: a cold
     solve (a whole load continuation) costs more than the sub-steps, and its solution would be
     solved again at the end of the sub-steps (measured: Fig. 6, F = 4e-3, |w_J| 0.315 -> 0.25,
     four cold solves of the same point) */
  /* the start is vehl_solve_warm's (the secant through its last two solutions, in log W and
     the speeds, on the kept grid levels). A sweep-level secant through the tracker's states was
     tried (figs branch): it made the start a non-solution, so the warm solve took dense steps
     instead of Newton-Krylov on the kept levels (Fig. 6: 8 s against 0.85 s) */
  ws->warm_only = 1;
  int st = vehl_solve_warm(ws, pb, opt, r);
  ws->warm_only = 0;
  int cold = 0;
  if (st > 0) {
    int sp = vehl_ws_warm_reset(ws, save, &psave, opt); /* back to pa (levels kept) */
    if (sp) { free(save); return sp; }
    if (depth < VEHL_SWEEP_DEPTH && interpolate(pa, pb, 0.5, &pm)) {
      st = VEHL_SUCCESS;
      goto halve;
    }
    st = vehl_solve(ws, pb, opt, r); /* the finest step: a cold solve at pb */
    cold = 1;
  }
  if (st) { free(save); return st; }
  state_y(T, ws, T->y);
  *dep = departure(T, tb);
  /* the arclength of the warm start passed a turning point between pa and pb: the branch
     followed so far ends there, the solution is on another one (a jump, no need to halve) */
  if (!cold && r->stats.folds > 0 && T->have >= 1) { *jump = 1; free(save); return st; }
  if (*dep <= VEHL_SWEEP_DEPARTURE || T->have < 2) {
    /* a step the predictor accepts: its continuity checked backwards (reverse_check) */
    if (reverse_check(ws, T, save, pa, opt) == 1) *jump = 1;
    free(save);
    return st;
  }
  if (depth >= VEHL_SWEEP_DEPTH || !interpolate(pa, pb, 0.5, &pm)) {
    /* the finest step still departs from the predictor. A jump to another branch is a change
       concentrated in this step: its difference quotient is many times the previous step's (a
       smooth but strongly curved path, or a kink where the cavitated set changes, keeps the
       ratio near 1), or a backward solve that finds another state. The backward solve decides
       when it converges: a step of the discrete problem itself (the supply angle crossing an
       arc boundary moves the supply arc: a theta_supply sweep reported 10 "jumps" in 25 points
       with one state at every point; audit, session 9) has a large slope ratio but returns to
       the state it started from. Otherwise the step is accepted as it is (its departure is
       recorded). */
    const int rv = reverse_check(ws, T, save, pa, opt);
    if (rv == 1 || (rv < 0 && slope_ratio(T, tb) > VEHL_SWEEP_JUMP)) *jump = 1;
    free(save);
    return st;
  }
  /* back to pa, then two half steps */
  st = vehl_ws_warm_reset(ws, save, &psave, opt); /* keeps the levels of a fine grid */
halve:;
  const double tm = 0.5 * (ta + tb);
  out->refined++;
  if (!st) st = advance(ws, T, pa, &pm, ta, tm, depth + 1, opt, r, out, jump, dep);
  if (!st) {
    push(T, tm);
    st = advance(ws, T, &pm, pb, tm, tb, depth + 1, opt, r, out, jump, dep);
  }
  free(save);
  return st;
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
  int failed = 0, warm = 0, branch = 0;
  tracker T = {ws->N, ws->N + 2, 0, NULL, NULL, NULL, 0, 0, pts[0].W};
  T.y0 = malloc(T.n1 * sizeof(double));
  T.y1 = malloc(T.n1 * sizeof(double));
  T.y = malloc(T.n1 * sizeof(double));
  if (!T.y0 || !T.y1 || !T.y) {
    free(T.y0); free(T.y1); free(T.y); vehl_result_free(r);
    VEHL_ERROR("sweep: out of memory", VEHL_ENOMEM);
  }
  out->jumps = out->refined = 0;
  /* the last converged point's state: a point solved cold after stopped ones is checked back
     to it (its branch relation was not checked: a w_J sweep at F = 3.22e-3, N = 512 landed on
     another branch after a stop unmarked; audit, session 9) */
  double *xlast = malloc(T.n1 * sizeof(double));
  size_t ilast = SIZE_MAX;
  for (size_t i = 0; i < n; i++) {
    const vehl_params *p = &pts[i];
    int jump = 0, unverified = 0;
    double dep = 0;
    int st;
    if (warm && T.have == 1) {
      /* a first step: a sub-point halfway gives the secant predictor */
      vehl_params pm;
      st = xlast && interpolate(&pts[i - 1], p, 0.5, &pm) ? vehl_solve_warm(ws, &pm, opt, r) : 1;
      if (st == 0) { state_y(&T, ws, T.y); push(&T, 0.5 * (x[i - 1] + x[i])); out->refined++; }
      /* the half step's continuity too, back to point i - 1 (xlast: warm, so it was solved);
         the advance below checks the other half */
      if (st == 0 && reverse_check(ws, &T, xlast, &pts[i - 1], opt) == 1) jump = 1;
      st = advance(ws, &T, st == 0 ? &pm : &pts[i - 1], p, st == 0 ? 0.5 * (x[i - 1] + x[i]) : x[i - 1],
                   x[i], 0, opt, r, out, &jump, &dep);
    } else if (warm) {
      st = advance(ws, &T, &pts[i - 1], p, x[i - 1], x[i], 0, opt, r, out, &jump, &dep);
    } else {
      st = vehl_solve(ws, p, opt, r);
      T.have = 0;
      if (st == 0) state_y(&T, ws, T.y);
      if (st == 0 && xlast && ilast != SIZE_MAX) { /* across the stopped point(s) */
        const int rv = reverse_check(ws, &T, xlast, &pts[ilast], opt);
        jump = rv != 0;
        unverified = rv < 0;
      }
    }
    /* after a jump the secant through the previous points spans two branches: the predictor
       starts afresh on the new one */
    if (jump) T.have = 0;
    if (st == 0) push(&T, x[i]);
    else T.have = 0;
    if (jump) {
      branch++;
      out->jumps++;
      if (!out->quiet)
      {
        if (unverified)
          fprintf(stderr, "sweep: point %zu/%zu (x = %g), solved afresh after a stop: its "
                  "continuity with the last solved point (x = %g) not verified (a warm solve back "
                  "there did not converge): counted as a jump (branch %d)\n", i + 1, n, x[i],
                  x[ilast], branch);
        else
          fprintf(stderr, "sweep: point %zu/%zu (x = %g): the branch followed so far ends (a "
                  "turning point between x = %g and %g); the solution jumped to another branch "
                  "(branch %d; h_min %.4g -> %.4g m)\n", i + 1, n, x[i],
                  ilast != SIZE_MAX ? x[ilast] : x[i], x[i], branch,
                  ilast != SIZE_MAX ? out->q[VEHL_Q_H_MIN][ilast] : NAN,
                  st == 0 ? r->h_min : NAN);
      }
    }
    out->branch[i] = branch;
    out->jumped[i] = jump;
    out->departure[i] = dep;
    out->par[i] = *p;
    vehl_sweep_store(out, i, x[i], st, r);
    if (st == 0 && xlast) { memcpy(xlast, ws->x, T.n1 * sizeof(double)); ilast = i; }
    /* after a stop the state is not a solution: the next point starts afresh */
    warm = st == 0;
    failed += st != 0;
    if (progress) progress(i, n, x[i], st, ctx);
  }
  free(T.y0); free(T.y1); free(T.y); free(xlast);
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
