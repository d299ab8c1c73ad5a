/*
# Fig. 5: HS, increasing journal speed |w_J| at fixed load

F = 2.2e-3, w_B = 0.2, rigid journal on the viscoelastic bearing. The paper does not print the
speeds of Fig. 5; we start clear of zero entrainment (w_J = -w_B R_B/R_J = -0.201) and go well
past where the film takes over: |w_J| = 0.25, 0.3, 0.4, 0.6, 1, 2, 4, solved from the fast end
down, each point warm-started from the previous one.

The grid is the one vehl_solve_adaptive picks for a target accuracy TARGET at the paper's
operating point (HS, F = 2.2e-3, w_J = -0.4), stored with its estimate; N on the command line
overrides it.

Usage: fig5 OUT.h5 [N]
*/
#include "vehl.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
  if (argc < 2) { fprintf(stderr, "usage: fig5 OUT.h5 [N]\n"); return 2; }
  const double TARGET = 1e-3;
  const vehl_params paper_point = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, 1024);
  double est;
  const size_t N = vehl_choose_N(&paper_point, argc > 2 ? (size_t)atol(argv[2]) : 0, TARGET, &est);
  if (!N) { fprintf(stderr, "fig5: choosing the grid: %s\n", vehl_last_error()); return 1; }
  fprintf(stderr, "fig5: N = %zu (estimated relative error %.1e at the paper point, target %.0e)\n",
          N, est, TARGET);
  const double wJ[] = {0.25, 0.3, 0.4, 0.6, 1.0, 2.0, 4.0};
  const size_t n = sizeof wJ / sizeof *wJ;
  vehl_solver_opts opt = vehl_solver_opts_default();
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_file *f = vehl_io_create(argv[1], "fig5");
  if (!w || !r || !f) { fprintf(stderr, "fig5: %s\n", vehl_last_error()); return 1; }
  int st = 0;
  char g[64];
  for (size_t kk = 0; kk < n && !st; kk++) {
    const size_t k = n - 1 - kk; /* from the thick film down: warm starts from easier points */
    vehl_params par = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -wJ[k], N);
    st = kk ? vehl_solve_warm(w, &par, &opt, r) : vehl_solve(w, &par, &opt, r);
    if (st) break;
    snprintf(g, sizeof g, "/curve%zu", k);
    st = vehl_io_write_solution(f, g, &par, r);
    vehl_io_attr_double(f, g, "abs_wJ", wJ[k], "1");
    printf("fig5 |w_J| = %.2f: eps = %.4f h_min/c = %.4f p_max/E0 = %.4e at %.1f deg (%zu its)\n",
           wJ[k], r->eps, r->h_min / par.c, r->p_max / 1e6, r->theta_p_max * 180 / M_PI,
           r->stats.iterations);
  }
  vehl_io_attr_double(f, "/", "ncurves", (double)n, "1");
  vehl_io_attr_double(f, "/", "E0", 1e6, "Pa");
  vehl_io_attr_double(f, "/", "target_rtol", TARGET, "1");
  vehl_io_attr_double(f, "/", "estimated_rel_error", est, "1");
  vehl_io_attr_double(f, "/", "N", (double)N, "1");
  if (st) fprintf(stderr, "fig5: %s (status %d)\n", vehl_last_error(), st);
  int cs = vehl_io_close(f, st == 0);
  vehl_result_free(r);
  vehl_workspace_free(w);
  return st || cs ? 1 : 0;
}
