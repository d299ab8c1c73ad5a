/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_study.c: grid expansion, path ordering, one path by continuation, result arrays

A path starts from a workspace of its own and a cold first point: its results are a function
of the path alone, the property that lets a distributed study write the same bits for any
process count and any order of arrival (vehl_study.h).
*/
#include "vehl_study.h"
#include "vehl_error.h"
#include "vehl_sweep.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct { const char *name, *unit; } quantities[VEHL_STUDY_NQ] = {
  [VEHL_STUDY_EPS] = {"eps", "1"},               /* eccentricity ratio |e|/c */
  [VEHL_STUDY_ATTITUDE] = {"attitude", "rad"},   /* from the load line to the line of centres */
  [VEHL_STUDY_H_MIN] = {"h_min", "m"},           /* minimum film */
  [VEHL_STUDY_H_MIN_C] = {"h_min_c", "1"},       /* h_min / c */
  [VEHL_STUDY_THETA_H_MIN] = {"theta_h_min", "rad"},
  [VEHL_STUDY_P_MAX] = {"p_max", "Pa"},
  [VEHL_STUDY_THETA_P_MAX] = {"theta_p_max", "rad"},
  [VEHL_STUDY_CHI_B] = {"chi_B", "1"},           /* resisting torque C_B / (W R_B), Eq. 17 */
  [VEHL_STUDY_CHI_J] = {"chi_J", "1"},
  [VEHL_STUDY_CHI_VB] = {"chi_vB", "1"},         /* hysteretic torque, Eq. 19 */
  [VEHL_STUDY_CHI_VJ] = {"chi_vJ", "1"},
  [VEHL_STUDY_CHI_VB_NO_N1] = {"chi_vB_no_n1", "1"},
  [VEHL_STUDY_HERSEY] = {"hersey", "1"},         /* eta u_bar R_B / W */
  [VEHL_STUDY_RESIDUAL] = {"residual", "1"},     /* final scaled residual */
  [VEHL_STUDY_ITERATIONS] = {"iterations", "1"}, /* Newton iterations of the point */
  /* branch tracking along the path (vehl_sweep.h): the branch number from the path's start (0),
     and 1 where the path jumped to another branch at this point (a turning point passed since
     the previous point; the jump was on stderr only, session 9) */
  [VEHL_STUDY_BRANCH] = {"branch", "1"},
  [VEHL_STUDY_JUMPED] = {"jumped", "1"},
};

const char *vehl_study_quantity(size_t k, const char **unit)
{
  if (k >= VEHL_STUDY_NQ) return NULL;
  if (unit) *unit = quantities[k].unit;
  return quantities[k].name;
}

vehl_study *vehl_study_alloc(size_t naxes, const size_t *n)
{
  if (naxes == 0 || naxes > VEHL_STUDY_MAX_AXES || !n) {
    vehl_errorf(__FILE__, __LINE__, VEHL_EINVAL, "study: %zu axes (1 to %d)", naxes,
                VEHL_STUDY_MAX_AXES);
    return NULL;
  }
  size_t np = 1;
  for (size_t k = 0; k < naxes; k++) {
    if (n[k] == 0 || n[k] > VEHL_STUDY_MAX_POINTS || np > VEHL_STUDY_MAX_POINTS / n[k]) {
      vehl_errorf(__FILE__, __LINE__, VEHL_EINVAL, "study: axis %zu has %zu values: the grid "
                  "must have 1 to %d points", k, n[k], VEHL_STUDY_MAX_POINTS);
      return NULL;
    }
    np *= n[k];
  }
  vehl_study *s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->naxes = naxes;
  s->npoints = np;
  s->path_len = n[0];
  s->npaths = np / n[0];
  int ok = 1;
  for (size_t k = 0; k < naxes; k++) {
    s->axis[k].n = n[k];
    ok &= (s->axis[k].x = calloc(n[k], sizeof(double))) != NULL;
  }
  s->q = malloc(np * VEHL_STUDY_NQ * sizeof *s->q);
  s->status = malloc(np * sizeof *s->status);
  s->done = calloc(s->npaths, 1);
  if (!ok || !s->q || !s->status || !s->done) {
    vehl_study_free(s);
    vehl_error("study: out of memory for the result arrays", __FILE__, __LINE__, VEHL_ENOMEM);
    return NULL;
  }
  for (size_t i = 0; i < np * VEHL_STUDY_NQ; i++) s->q[i] = NAN;
  for (size_t i = 0; i < np; i++) s->status[i] = VEHL_CONTINUE;
  return s;
}

void vehl_study_free(vehl_study *s)
{
  if (!s) return;
  for (size_t k = 0; k < s->naxes; k++) free(s->axis[k].x);
  free(s->q);
  free(s->status);
  free(s->done);
  free(s);
}

void vehl_study_point_coords(const vehl_study *s, size_t i, double *x)
{
  for (size_t k = 0; k < s->naxes; k++) {
    x[k] = s->axis[k].x[i % s->axis[k].n];
    i /= s->axis[k].n;
  }
}

size_t vehl_study_point_index(const vehl_study *s, size_t path, size_t j)
{
  return path * s->path_len + j;
}

int vehl_study_run_path(const vehl_study *s, size_t path, vehl_study_point_fn *fn, void *ctx,
                        const vehl_solver_opts *opt, double *q, int *status,
                        void (*progress)(size_t, size_t, double, int, void *), void *pctx)
{
  if (!s || !fn || !opt || !q || !status) VEHL_ERROR("study: NULL argument", VEHL_EINVAL);
  if (path >= s->npaths)
    VEHL_ERRORF(VEHL_EINVAL, "study: path %zu of %zu", path, s->npaths);
  const size_t n = s->path_len;
  vehl_params *pts = malloc(n * sizeof *pts);
  double *x = malloc(n * sizeof *x);
  vehl_sweep *sw = vehl_sweep_alloc(n);
  int st = pts && x && sw ? 0 : VEHL_ENOMEM;
  if (st) vehl_error("study: out of memory", __FILE__, __LINE__, st);
  for (size_t j = 0; j < n && !st; j++) {
    double c[VEHL_STUDY_MAX_AXES];
    vehl_study_point_coords(s, vehl_study_point_index(s, path, j), c);
    x[j] = c[0];
    st = fn(ctx, c, &pts[j]);
    if (st > 0) st = VEHL_EINVAL;
    if (!st && j && pts[j].N != pts[0].N) {
      vehl_errorf(__FILE__, __LINE__, VEHL_EINVAL, "study: point %zu has N = %zu, the path "
                  "started with N = %zu (N cannot vary along a path)", j, pts[j].N, pts[0].N);
      st = VEHL_EINVAL;
    }
  }
  vehl_workspace *ws = st ? NULL : vehl_workspace_alloc(pts[0].N);
  if (!st && !ws) {
    st = VEHL_ENOMEM;
    vehl_error("study: out of memory for the workspace", __FILE__, __LINE__, st);
  }
  if (!st) st = vehl_sweep_run_points(ws, pts, x, n, opt, sw, progress, pctx);
  if (st >= 0) {
    for (size_t j = 0; j < n; j++) {
      double *r = q + j * VEHL_STUDY_NQ;
      r[VEHL_STUDY_EPS] = sw->q[VEHL_Q_EPS][j];
      r[VEHL_STUDY_ATTITUDE] = sw->q[VEHL_Q_ATTITUDE][j];
      r[VEHL_STUDY_H_MIN] = sw->q[VEHL_Q_H_MIN][j];
      r[VEHL_STUDY_H_MIN_C] = sw->q[VEHL_Q_H_MIN][j] / pts[j].c; /* NaN stays NaN */
      r[VEHL_STUDY_THETA_H_MIN] = sw->q[VEHL_Q_THETA_H_MIN][j];
      r[VEHL_STUDY_P_MAX] = sw->q[VEHL_Q_P_MAX][j];
      r[VEHL_STUDY_THETA_P_MAX] = sw->q[VEHL_Q_THETA_P_MAX][j];
      r[VEHL_STUDY_CHI_B] = sw->q[VEHL_Q_CHI_B][j];
      r[VEHL_STUDY_CHI_J] = sw->q[VEHL_Q_CHI_J][j];
      r[VEHL_STUDY_CHI_VB] = sw->q[VEHL_Q_CHI_VB][j];
      r[VEHL_STUDY_CHI_VJ] = sw->q[VEHL_Q_CHI_VJ][j];
      r[VEHL_STUDY_CHI_VB_NO_N1] = sw->q[VEHL_Q_CHI_VB_NO_N1][j];
      r[VEHL_STUDY_HERSEY] = sw->q[VEHL_Q_HERSEY][j];
      r[VEHL_STUDY_RESIDUAL] = sw->residual[j];
      r[VEHL_STUDY_ITERATIONS] = sw->iterations[j];
      r[VEHL_STUDY_BRANCH] = sw->branch[j];
      r[VEHL_STUDY_JUMPED] = sw->jumped[j];
      status[j] = sw->status[j];
    }
  }
  vehl_workspace_free(ws);
  vehl_sweep_free(sw);
  free(x);
  free(pts);
  return st;
}

int vehl_study_store_path(vehl_study *s, size_t path, const double *q, const int *status)
{
  if (!s || !q || !status) VEHL_ERROR("study: NULL argument", VEHL_EINVAL);
  if (path >= s->npaths) VEHL_ERRORF(VEHL_EINVAL, "study: path %zu of %zu", path, s->npaths);
  if (s->done[path]) VEHL_ERRORF(VEHL_EINVAL, "study: path %zu stored twice", path);
  size_t i0 = vehl_study_point_index(s, path, 0);
  memcpy(s->q + i0 * VEHL_STUDY_NQ, q, s->path_len * VEHL_STUDY_NQ * sizeof *q);
  memcpy(s->status + i0, status, s->path_len * sizeof *status);
  s->done[path] = 1;
  s->ndone++;
  return VEHL_SUCCESS;
}

size_t vehl_study_stopped(const vehl_study *s)
{
  size_t k = 0;
  for (size_t p = 0; p < s->npaths; p++)
    if (s->done[p])
      for (size_t j = 0; j < s->path_len; j++) k += s->status[p * s->path_len + j] != 0;
  return k;
}
