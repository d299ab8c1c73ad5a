/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Fig. 5: HS, increasing journal speed |w_J| at fixed load

F = 2.2e-3, w_B = 0.2, rigid journal on the viscoelastic bearing. The paper does not print the
speeds of Fig. 5; we start clear of zero entrainment (w_J = -w_B R_B/R_J = -0.201) and go well
past where the film takes over: |w_J| = 0.25, 0.3, 0.4, 0.6, 1, 2, 4, solved from the fast end
down, each point warm-started from the previous one.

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
  if (!w || !r || !f) { fprintf(stderr, "fig5: %s\n", vehl_last_error()); return 1; }
  int st = 0;
  char g[64];
  for (size_t kk = 0; kk < n && !st; kk++) {
    const size_t k = n - 1 - kk; /* from the thick film down: warm starts from easier points */
    vehl_params par = paper_point;
    par.N = N;
    par.omega_J = -wJ[k] / tau;
    st = kk ? vehl_solve_warm(w, &par, &opt, r) : vehl_solve(w, &par, &opt, r);
    if (st) break;
    snprintf(g, sizeof g, "/curve%zu", k);
    st = vehl_io_write_solution(f, g, &par, r);
    vehl_io_attr_double(f, g, "abs_wJ", wJ[k], "1");
    printf("fig5 |w_J| = %.2f: eps = %.4f h_min/c = %.4f p_max/E0 = %.4e at %.1f deg (%zu its)\n",
           wJ[k], r->eps, r->h_min / par.c, r->p_max / E0, r->theta_p_max * 180 / M_PI,
           r->stats.iterations);
  }
  vehl_io_attr_double(f, "/", "ncurves", (double)n, "1");
  vehl_io_attr_double(f, "/", "E0", E0, "Pa");
  vehl_io_attr_double(f, "/", "target_rtol", TARGET, "1");
  vehl_io_attr_double(f, "/", "estimated_rel_error", est, "1");
  vehl_io_attr_double(f, "/", "N", (double)N, "1");
  if (st) fprintf(stderr, "fig5: %s (status %d)\n", vehl_last_error(), st);
  int cs = vehl_io_close(f, st == 0);
  vehl_result_free(r);
  vehl_workspace_free(w);
  return st || cs ? 1 : 0;
}
