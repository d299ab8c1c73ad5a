/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Fig. 5: HS, increasing journal speed |w_J| at fixed load

F = 2.2e-3, w_B = 0.2, rigid journal on the viscoelastic bearing. The paper does not print the
speeds of Fig. 5; we start clear of zero entrainment (w_J = -w_B R_B/R_J = -0.201) and go well
past where the film takes over: |w_J| = 0.25, 0.3, 0.4, 0.6, 1, 2, 4, solved from the fast end
down, each point warm-started from the previous one: one sweep (vehl_sweep_run_points) whose
branch tracking is stored in /tracking (branch, jumped, departure; issue 11).

The grid is the one vehl_solve_adaptive picks for a target accuracy TARGET at the paper's
operating point (HS, F = 2.2e-3, w_J = -0.4), stored with its estimate; N on the command line
overrides it.

Every parameter (load, speeds, materials, target) is in figures/fig5.ini.
Usage: fig5 fig5.ini OUT.h5 [N]
*/
#include "vehl.h"
#include "vehl_figini.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* after each sweep point: its solution group /curveK (K: the index of |w_J| in the .ini) */
typedef struct {
  vehl_workspace *w;
  vehl_result *r;
  vehl_file *f;
  const vehl_params *pts;
  const double *aw;
  double E0;
  size_t n;
  int st;
  const vehl_sweep *s;
} point_ctx;

static void point_done(size_t i, size_t n, double x, int status, void *ctx)
{
  point_ctx *c = ctx;
  (void)x;
  if (status || c->st) { if (!c->st) c->st = status; return; }
  const size_t k = n - 1 - i;
  char g[64];
  snprintf(g, sizeof g, "/curve%zu", k);
  int st = vehl_solver_result(c->w, c->r);
  if (!st) st = vehl_io_write_solution(c->f, g, &c->pts[i], c->r);
  vehl_io_attr_double(c->f, g, "abs_wJ", c->aw[i], "1");
  c->st = st;
  printf("fig5 |w_J| = %.2f: eps = %.4f h_min/c = %.4f p_max/E0 = %.4e at %.1f deg (%.0f its)\n",
         c->aw[i], c->r->eps, c->r->h_min / c->pts[i].c, c->r->p_max / c->E0,
         c->r->theta_p_max * 180 / M_PI, c->s->iterations[i]);
}

int main(int argc, char **argv)
{
  if (argc < 3) { fprintf(stderr, "usage: fig5 fig5.ini OUT.h5 [N]\n"); return 2; }
  /* the parameters: figures/fig5.ini; its [case] is the paper point where the grid is chosen */
  vehl_run run;
  vehl_figini *ini = vehl_figini_read("fig5", argv[1], "target abs_w_J", &run);
  if (!ini) return 2;
  double TARGET, wJ[64];
  size_t n;
  if (vehl_figini_num(ini, "target", &TARGET) || vehl_figini_list(ini, "abs_w_J", wJ, NULL, 64, &n))
    return 2;
  vehl_figini_free(ini);
  const vehl_params paper_point = run.par;
  const double tau = run.tau, E0 = run.E_ref;
  vehl_solver_opts opt = run.opt;
  vehl_run_free(&run);
  double est;
  const size_t N = vehl_choose_N(&paper_point, argc > 3 ? (size_t)atol(argv[3]) : 0, TARGET, &est);
  if (!N) { fprintf(stderr, "fig5: choosing the grid: %s\n", vehl_last_error()); return 1; }
  fprintf(stderr, "fig5: N = %zu (estimated relative error %.1e at the paper point, target %.0e)\n",
          N, est, TARGET);
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_file *f = vehl_io_create(argv[2], "fig5");
  vehl_sweep *s = vehl_sweep_alloc(n);
  vehl_params *pts = malloc(n * sizeof *pts);
  double x[64], aw[64];
  if (!w || !r || !f || !s || !pts) { fprintf(stderr, "fig5: %s\n", vehl_last_error()); return 1; }
  /* from the thick film down (warm starts from easier points), as one sweep: branch tracking
     (vehl_sweep.h) says whether a step jumped to another branch (issue 11) */
  for (size_t kk = 0; kk < n; kk++) {
    const size_t k = n - 1 - kk;
    pts[kk] = paper_point;
    pts[kk].N = N;
    pts[kk].omega_J = -wJ[k] / tau;
    x[kk] = -wJ[k];
    aw[kk] = wJ[k];
  }
  point_ctx pc = {w, r, f, pts, aw, E0, n, 0, s};
  int st = vehl_sweep_run_points(w, pts, x, n, &opt, s, point_done, &pc);
  if (st == 0) st = pc.st;
  /* the branch tracking of the sweep (no `x` dataset: not a sweep group for the regression) */
  vehl_io_write_array(f, "/tracking", "abs_wJ", aw, n, "1");
  vehl_io_write_int_array(f, "/tracking", "branch", s->branch, n);
  vehl_io_write_int_array(f, "/tracking", "jumped", s->jumped, n);
  vehl_io_write_array(f, "/tracking", "departure", s->departure, n, "1");
  vehl_io_attr_double(f, "/tracking", "branch_jumps", (double)s->jumps, "1");
  vehl_io_attr_double(f, "/tracking", "sub_steps", (double)s->refined, "1");
  printf("fig5: %zu branch jump(s) in the sweep of %zu points (%zu sub-step(s) inserted)\n",
         s->jumps, n, s->refined);
  vehl_io_attr_double(f, "/", "ncurves", (double)n, "1");
  vehl_io_attr_double(f, "/", "E0", E0, "Pa");
  vehl_io_attr_double(f, "/", "target_rtol", TARGET, "1");
  vehl_io_attr_double(f, "/", "estimated_rel_error", est, "1");
  vehl_io_attr_double(f, "/", "N", (double)N, "1");
  if (st) fprintf(stderr, "fig5: %s (status %d)\n", vehl_last_error(), st);
  int cs = vehl_io_close(f, st == 0);
  vehl_sweep_free(s);
  free(pts);
  vehl_result_free(r);
  vehl_workspace_free(w);
  return st || cs ? 1 : 0;
}
