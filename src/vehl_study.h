/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_study: parameter studies over grids of several parameters (design maps)

A study is the tensor grid of K axes (one swept parameter each, K <= VEHL_STUDY_MAX_AXES).
Point index i = i_0 + n_0 (i_1 + n_1 (i_2 + ...)): axis 0 varies fastest. The grid is cut
into *continuation paths*: path p is the line of the n_0 points along axis 0 with the other
axes fixed (points p n_0 ... p n_0 + n_0 - 1). A path is solved point to point, warm-started
(vehl_sweep_run_points: vehl_solve_warm from the last converged point, cold after a stop), from
a fresh workspace and a cold first point, so a path's results depend only on the path: any
order of paths, on any number of processes, gives the same bits.

Results are stored by point index: per point, the quantities of vehl_study_quantity() (NaN for
a stopped point) and its status (vehl_error.h: 0 result, > 0 stopped for that reason).

The module knows nothing about configuration files or processes: the caller maps a point's
axis values to parameters (vehl_study_point_fn; the command line resolves its configuration
there, so that a swept F or w_J means what it means in the file), and distributes paths
(src/tools/vehl_mpi.c) or runs them in order (the `vehl` command line).
*/
#ifndef VEHL_STUDY_H
#define VEHL_STUDY_H
#include <stddef.h>
#include "vehl_solver.h"

#define VEHL_STUDY_MAX_AXES 8
#define VEHL_STUDY_MAX_POINTS 100000000 /* 1e8: the result arrays take 136 bytes a point */

/* the stored quantities, one double each per point (vehl_study_quantity gives name and unit) */
enum {
  VEHL_STUDY_EPS, VEHL_STUDY_ATTITUDE, VEHL_STUDY_H_MIN, VEHL_STUDY_H_MIN_C,
  VEHL_STUDY_THETA_H_MIN, VEHL_STUDY_P_MAX, VEHL_STUDY_THETA_P_MAX, VEHL_STUDY_CHI_B,
  VEHL_STUDY_CHI_J, VEHL_STUDY_CHI_VB, VEHL_STUDY_CHI_VJ, VEHL_STUDY_CHI_VB_NO_N1,
  VEHL_STUDY_HERSEY, VEHL_STUDY_RESIDUAL, VEHL_STUDY_ITERATIONS, VEHL_STUDY_BRANCH,
  VEHL_STUDY_JUMPED,
  VEHL_STUDY_NQ
};

typedef struct {
  char key[96];     /* the swept parameter, e.g. "case.F" (caller's naming) */
  char unit[16];    /* its unit ("1": dimensionless) */
  size_t n;         /* number of values (>= 1) */
  double *x;        /* the values, in path order along axis 0 */
} vehl_study_axis;

typedef struct {
  size_t naxes;
  vehl_study_axis axis[VEHL_STUDY_MAX_AXES]; /* axis 0: the path (continuation) direction */
  size_t npoints;   /* prod n_k */
  size_t npaths;    /* npoints / n_0 */
  size_t path_len;  /* n_0 */
  double *q;        /* results, q[i VEHL_STUDY_NQ + k] for point i, quantity k */
  int *status;      /* status of point i; VEHL_CONTINUE until its path is stored */
  unsigned char *done; /* path p stored */
  size_t ndone;     /* paths stored */
} vehl_study;

/* parameters of the point with axis values x[0..naxes-1]; 0 or a negative status with the
   message through vehl_error (it names the point) */
typedef int vehl_study_point_fn(void *ctx, const double *x, vehl_params *par);

/* A study of naxes axes with n[k] values each (axis values to be filled in axis[k].x).
   NULL on bad sizes (0 axes, an empty axis, more than VEHL_STUDY_MAX_POINTS) or no memory. */
vehl_study *vehl_study_alloc(size_t naxes, const size_t *n);
void vehl_study_free(vehl_study *s);
/* name and unit of stored quantity k (< VEHL_STUDY_NQ) */
const char *vehl_study_quantity(size_t k, const char **unit);
/* axis values of point i into x (naxes values) */
void vehl_study_point_coords(const vehl_study *s, size_t i, double *x);
/* the global index of the j-th point of path p */
size_t vehl_study_point_index(const vehl_study *s, size_t path, size_t j);

/* Solve path p: the parameters of each point from fn (all checked before the first solve),
   solved with continuation along axis 0 (vehl_sweep_run_points) in a workspace of its own.
   q (path_len VEHL_STUDY_NQ) and status (path_len) receive the results. `progress` (may be
   NULL) is called after each point. Returns the number of stopped points, or a negative
   status (bad point: nothing solved; no memory). */
int vehl_study_run_path(const vehl_study *s, size_t path, vehl_study_point_fn *fn, void *ctx,
                        const vehl_solver_opts *opt, double *q, int *status,
                        void (*progress)(size_t j, size_t n, double x, int st, void *pctx),
                        void *pctx);
/* Store path p's results (as from vehl_study_run_path) by point index; a path stored twice
   is an error (VEHL_EINVAL). */
int vehl_study_store_path(vehl_study *s, size_t path, const double *q, const int *status);
/* number of stored points with a non-zero status */
size_t vehl_study_stopped(const vehl_study *s);

#endif
