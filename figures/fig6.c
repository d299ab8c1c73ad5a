/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Fig. 6: HS, torques, eccentricity and hysteresis against the journal speed, three loads

w_B = 0.2, F = 1e-3, 2.2e-3, 4e-3. Speed range (not printed in the paper): 17 log-spaced
|w_J| from 0.25 (clear of zero entrainment at 0.201) to 10, where the film has taken over,
solved from the fast end down.
chi_J = C_J/(W R_B) about the journal's centre (its drive), chi_B = C_B/(W R_B) about O,
chi_vB = P_vd,B/(omega_B W R_B) (paper Eq. 19) with the paper's n = 1 term, and without it
(MODEL.md s. 3). Each sweep is warm-started point to point; a point that stops is stored with
its status and NaN values.

The grid is the one vehl_solve_adaptive picks for a target accuracy TARGET at the paper's
operating point (HS, F = 2.2e-3, w_J = -0.4), stored with its estimate; N on the command line
overrides it.

Every parameter (loads, speeds, materials, target) is in figures/fig6.ini.
Usage: fig6 fig6.ini OUT.h5 [N]
*/
#include "vehl.h"
#include "vehl_figini.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static void progress(size_t i, size_t n, double x, int st, void *ctx)
{
  fprintf(stderr, "fig6 F = %s: point %zu/%zu w_J = %.3f status %d\n", (const char *)ctx, i + 1, n,
          x, st);
}

int main(int argc, char **argv)
{
  if (argc < 3) { fprintf(stderr, "usage: fig6 fig6.ini OUT.h5 [N]\n"); return 2; }
  /* the parameters: figures/fig6.ini; its [case] is the paper point where the grid is chosen */
  vehl_run run;
  vehl_figini *ini = vehl_figini_read("fig6", argv[1], "target loads w_J_from w_J_to w_J_points", &run);
  if (!ini) return 2;
  double TARGET, F[8], wJ_from, wJ_to, npts;
  char Fs[8][32];
  size_t nF;
  if (vehl_figini_num(ini, "target", &TARGET) || vehl_figini_list(ini, "loads", F, Fs, 8, &nF) ||
      vehl_figini_num(ini, "w_J_from", &wJ_from) || vehl_figini_num(ini, "w_J_to", &wJ_to) ||
      vehl_figini_num(ini, "w_J_points", &npts))
    return 2;
  vehl_figini_free(ini);
  if (!(npts >= 2 && npts <= 1000 && npts == floor(npts)) || !(wJ_from * wJ_to > 0)) {
    fprintf(stderr, "fig6: %s: w_J_points must be an integer in [2, 1000], w_J_from and w_J_to "
            "non-zero of one sign\n", argv[1]);
    return 2;
  }
  const vehl_params paper_point = run.par;
  const double E0 = run.E_ref, tau = run.tau;
  vehl_solver_opts opt = run.opt;
  vehl_run_free(&run);
  double est;
  const size_t N = vehl_choose_N(&paper_point, argc > 3 ? (size_t)atol(argv[3]) : 0, TARGET, &est);
  if (!N) { fprintf(stderr, "fig6: choosing the grid: %s\n", vehl_last_error()); return 1; }
  fprintf(stderr, "fig6: N = %zu (estimated relative error %.1e at the paper point, target %.0e)\n",
          N, est, TARGET);
  const int NP = (int)npts;
  double wJ[1000];
  /* from the thick film (|w_J| = 10) down to the thin one (0.25): each point warm-starts from
     an easier neighbour */
  for (int k = 0; k < NP; k++) wJ[k] = wJ_from * pow(wJ_from / wJ_to, -k / (NP - 1.0));
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_sweep *s = vehl_sweep_alloc(NP);
  vehl_file *f = vehl_io_create(argv[2], "fig6");
  if (!w || !s || !f) { fprintf(stderr, "fig6: %s\n", vehl_last_error()); return 1; }
  int st = 0;
  char g[32];
  for (size_t k = 0; k < nF && st >= 0; k++) {
    vehl_params base = paper_point;
    base.N = N;
    base.omega_J = wJ[0] / tau;
    base.W = F[k] * E0 * base.R_B; /* F = W/(E_0 R_B), as vehl_config and vehl_params_paper */
    int nf = vehl_sweep_run(w, &base, vehl_sweep_set_wJ, wJ, NP, &opt, s, progress, (void *)Fs[k]);
    if (nf < 0) { st = nf; break; }
    snprintf(g, sizeof g, "/F%zu", k);
    vehl_io_write_sweep(f, g, s, "1 (w_J = omega_J tau)");
    vehl_io_attr_double(f, g, "F", F[k], "1");
    /* branch tracking (issue 11): the sweep group holds branch, jumped, departure */
    printf("fig6 F = %s: %zu branch jump(s) in %d points (%zu sub-step(s) inserted)\n", Fs[k],
           s->jumps, NP, s->refined);
    const double *eps = s->q[VEHL_Q_EPS], *cJ = s->q[VEHL_Q_CHI_J], *cB = s->q[VEHL_Q_CHI_B],
                 *vB = s->q[VEHL_Q_CHI_VB], *vB1 = s->q[VEHL_Q_CHI_VB_NO_N1];
    for (int i = 0; i < NP; i++)
      printf("fig6 F = %-6s |w_J| = %6.3f status %d eps = %.4f chi_J = %.4e chi_B = %.4e chi_vB = %.4e "
             "(%.4e without n=1) chi_vB/chi_B = %5.1f %%\n", Fs[k], -wJ[i], s->status[i], eps[i],
             cJ[i], cB[i], vB[i], vB1[i], 100 * vB[i] / cB[i]);
  }
  vehl_io_attr_double(f, "/", "w_B", paper_point.omega_B * tau, "1");
  vehl_io_attr_double(f, "/", "target_rtol", TARGET, "1");
  vehl_io_attr_double(f, "/", "estimated_rel_error", est, "1");
  vehl_io_attr_double(f, "/", "N", (double)N, "1");
  if (st) fprintf(stderr, "fig6: %s (status %d)\n", vehl_last_error(), st);
  int cs = vehl_io_close(f, st == 0);
  vehl_sweep_free(s);
  vehl_workspace_free(w);
  return st || cs ? 1 : 0;
}
