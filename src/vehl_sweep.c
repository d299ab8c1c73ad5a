/*
# vehl_sweep.c: sweeps in speed or load, warm-started point to point, with branch tracking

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
  s->branch = calloc(n ? n : 1, sizeof(int));
  s->jumped = calloc(n ? n : 1, sizeof(int));
  s->departure = calloc(n ? n : 1, sizeof(double));
  if (!s->status || !s->branch || !s->jumped || !s->departure) { vehl_sweep_free(s); return NULL; }
  return s;
}

void vehl_sweep_free(vehl_sweep *s)
{
  if (!s) return;
  free(s->x); free(s->eps); free(s->attitude); free(s->h_min); free(s->p_max);
  free(s->theta_p_max); free(s->theta_h_min); free(s->chi_B); free(s->chi_J); free(s->chi_vB);
  free(s->chi_vJ); free(s->chi_vB_no_n1); free(s->hersey); free(s->residual);
  free(s->iterations); free(s->status);
  free(s->branch); free(s->jumped); free(s->departure);
  free(s);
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

/* departure of the current state (T->y at t) from the secant predictor, relative to the step;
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
  if (memcmp(&q, a, sizeof q) != 0) return 0;
  *out = *a;
  out->W = a->W + u * (b->W - a->W);
  out->omega_B = a->omega_B + u * (b->omega_B - a->omega_B);
  out->omega_J = a->omega_J + u * (b->omega_J - a->omega_J);
  return 1;
}

#define VEHL_SWEEP_DEPARTURE 0.5
#define VEHL_SWEEP_DEPTH 5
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
  int st = vehl_solve_warm(ws, pb, opt, r);
  if (st) { free(save); return st; }
  state_y(T, ws, T->y);
  *dep = departure(T, tb);
  vehl_params pm;
  if (*dep <= VEHL_SWEEP_DEPARTURE || T->have < 2) { free(save); return st; }
  if (depth >= VEHL_SWEEP_DEPTH || !interpolate(pa, pb, 0.5, &pm)) {
    /* the change stays concentrated in this (finest) step: a jump */
    *jump = 1;
    free(save);
    return st;
  }
  /* back to pa, then two half steps */
  memcpy(ws->x, save, n1 * sizeof(double));
  st = vehl_ws_plan(ws, &psave, opt);
  if (!st) { vehl_ws_refresh(ws); ws->planned = 1; }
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
  for (size_t i = 0; i < n; i++) {
    const vehl_params *p = &pts[i];
    int jump = 0;
    double dep = 0;
    int st;
    if (warm && T.have == 1) {
      /* a first step: a sub-point halfway gives the secant predictor */
      vehl_params pm;
      st = interpolate(&pts[i - 1], p, 0.5, &pm) ? vehl_solve_warm(ws, &pm, opt, r) : 1;
      if (st == 0) { state_y(&T, ws, T.y); push(&T, (double)i - 0.5); out->refined++; }
      st = advance(ws, &T, st == 0 ? &pm : &pts[i - 1], p, st == 0 ? (double)i - 0.5 : (double)i - 1,
                   (double)i, 0, opt, r, out, &jump, &dep);
    } else if (warm) {
      st = advance(ws, &T, &pts[i - 1], p, (double)i - 1, (double)i, 0, opt, r, out, &jump, &dep);
    } else {
      st = vehl_solve(ws, p, opt, r);
      T.have = 0;
      if (st == 0) state_y(&T, ws, T.y);
    }
    if (st == 0) push(&T, (double)i);
    else T.have = 0;
    if (jump) {
      branch++;
      out->jumps++;
      if (!out->quiet)
        fprintf(stderr, "sweep: point %zu (x = %g): the branch followed so far ends (a turning point "
                "between x = %g and %g); the solution jumped to another branch (branch %d; h_min "
                "%.4g -> %.4g m)\n", i, x[i], i ? x[i - 1] : x[i], x[i], branch,
                i ? out->h_min[i - 1] : NAN, st == 0 ? r->h_min : NAN);
    }
    out->branch[i] = branch;
    out->jumped[i] = jump;
    out->departure[i] = dep;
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
  free(T.y0); free(T.y1); free(T.y);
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
