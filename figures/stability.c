/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Stability map: where each method converges, in how many iterations, and why it stops

A grid of load F = 1e-4 ... 1e-2 by journal speed |w_J| = 0.25 ... 10 (w_B = 0.2), for HS, SH
and SS, each point solved cold (from the rigid start) by the Newton solver and by the paper's
method (vehl_baseline_solve: Irons-Tuck fixed point with the factor bounded to [1e-3, 1], the
Newton solver's start and load continuation), at N = 128 (the map is about the methods; the
grid is coarse to keep it cheap). For every point: the status (0 converged; 1 iteration limit;
2 stalled; 3 film collapse, outside the model; 6 diverged) and the iteration count.

Usage: stability OUT.h5 [N]
*/
#include "vehl.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { NF = 9, NW = 9 };

int main(int argc, char **argv)
{
  setvbuf(stdout, NULL, _IOLBF, 0);
  if (argc < 2) { fprintf(stderr, "usage: stability OUT.h5 [N]\n"); return 2; }
  const size_t N = argc > 2 ? (size_t)atol(argv[2]) : 128;
  const vehl_pairing pr[3] = {VEHL_PAIR_HS, VEHL_PAIR_SH, VEHL_PAIR_SS};
  const char *nm[3] = {"HS", "SH", "SS"};
  vehl_file *f = vehl_io_create(argv[1], "stability");
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  if (!f || !w || !r) { fprintf(stderr, "stability: %s\n", vehl_last_error()); return 1; }
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_baseline_opts b = vehl_baseline_opts_default();
  static double F[NF * NW], W[NF * NW], st[2][NF * NW], it[2][NF * NW];
  for (int c = 0; c < 3; c++) {
    int conv[2] = {0, 0};
    for (int i = 0; i < NF; i++)
      for (int j = 0; j < NW; j++) {
        const int k = i * NW + j;
        F[k] = 1e-4 * pow(100.0, i / (NF - 1.0));
        W[k] = 0.25 * pow(40.0, j / (NW - 1.0));
        vehl_params p = vehl_params_paper(pr[c], F[k], 0.2, -W[k], N);
        for (int m = 0; m < 2; m++) {
          int s = m ? vehl_baseline_solve(w, &p, &o, &b, r) : vehl_solve(w, &p, &o, r);
          st[m][k] = s;
          it[m][k] = (double)r->stats.iterations;
          conv[m] += s == 0;
        }
      }
    char g[16];
    snprintf(g, sizeof g, "/%s", nm[c]);
    vehl_io_write_array(f, g, "F", F, NF * NW, "1");
    vehl_io_write_array(f, g, "abs_wJ", W, NF * NW, "1");
    vehl_io_write_array(f, g, "newton_status", st[0], NF * NW, "1");
    vehl_io_write_array(f, g, "newton_iterations", it[0], NF * NW, "1");
    vehl_io_write_array(f, g, "paper_status", st[1], NF * NW, "1");
    vehl_io_write_array(f, g, "paper_iterations", it[1], NF * NW, "1");
    printf("stability %s: Newton converged at %d/%d points, the paper's method at %d/%d\n", nm[c],
           conv[0], NF * NW, conv[1], NF * NW);
    for (int m = 0; m < 2; m++) {
      int n[8] = {0};
      for (int k = 0; k < NF * NW; k++) {
        int s = (int)st[m][k];
        n[s >= 0 && s < 7 ? s : 7]++;
      }
      printf("  %-6s: converged %d, iteration limit %d, stalled %d, film collapse (out of model) %d, "
             "diverged %d, other %d\n", m ? "paper" : "Newton", n[0], n[1], n[2], n[3], n[6], n[7] + n[4] + n[5]);
    }
  }
  vehl_io_attr_double(f, "/", "N", (double)N, "1");
  vehl_result_free(r);
  vehl_workspace_free(w);
  return vehl_io_close(f, 1) ? 1 : 0;
}
