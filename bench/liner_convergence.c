/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# liner_convergence: grid-doubling study of the liner bonded in a rigid housing (issue 15)

HS (and SS) at the Fig. 3 point with the paper's solid as a liner of thickness t/R_B = 0.005,
0.02, 0.1: h_min/c, p_max/E_0, chi_B and eps on N = 256 ... 16384 (fixed grids, Newton tolerance
1e-11), the observed order log2(|q_{N/2} - q_{N/4}| / |q_N - q_{N/2}|) from three consecutive
grids, and the relative change against the finest grid. A thin incompressible liner's compliance
grows like n^2 (t/R_B)^3 up to n ~ R_B/t, so the layer must be resolved (vehl_adapt.c starts at
N >= 2 pi R_B / t). Markdown on stdout (make liner-convergence -> data/liner_convergence.md).
*/
#include "vehl.h"
#include <math.h>
#include <stdio.h>

int main(void)
{
  const struct { vehl_pairing pr; const char *name; double tR; size_t N1; } cs[] = {
      {VEHL_PAIR_HS, "HS", 0.005, 16384}, {VEHL_PAIR_HS, "HS", 0.02, 8192},
      {VEHL_PAIR_HS, "HS", 0.1, 8192}, {VEHL_PAIR_SS, "SS", 0.02, 8192}};
  printf("# Grid doubling, liner bonded in a rigid housing (issue 15; bench/liner_convergence.c)\n\n"
         "Fig. 3 point (F = 2.2e-3, w_B = 0.2, w_J = -0.4), the paper's solid as the liner; fixed "
         "N, Newton tol 1e-11. `rel` = |q_N / q_finest - 1|; `p` = observed order from N/4, N/2, N.\n");
  for (size_t k = 0; k < sizeof cs / sizeof *cs; k++) {
    double q[16][4];
    size_t Ns[16], n = 0;
    for (size_t N = 256; N <= cs[k].N1; N *= 2, n++) {
      vehl_params p = vehl_params_paper(cs[k].pr, 2.2e-3, 0.2, -0.4, N);
      p.liner_thickness = cs[k].tR * p.R_B;
      vehl_solver_opts o = vehl_solver_opts_default();
      o.tol = 1e-11;
      vehl_workspace *w = vehl_workspace_alloc(N);
      vehl_result *r = vehl_result_alloc(N);
      int st = vehl_solve(w, &p, &o, r);
      if (st) { fprintf(stderr, "N = %zu: %s\n", N, vehl_last_error()); return 1; }
      q[n][0] = r->h_min / p.c; q[n][1] = r->p_max / 1e6; q[n][2] = r->chi_B; q[n][3] = r->eps;
      Ns[n] = N;
      vehl_workspace_free(w);
      vehl_result_free(r);
    }
    printf("\n## %s, t/R_B = %g (2 pi R_B / t = %.0f)\n\n| N | h_min/c | rel | p | p_max/E0 | rel | p "
           "| chi_B | rel | p | eps | rel | p |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
           cs[k].name, cs[k].tR, 2 * M_PI / cs[k].tR);
    for (size_t i = 0; i < n; i++) {
      printf("| %zu |", Ns[i]);
      for (int j = 0; j < 4; j++) {
        printf(" %.8g | %.1e |", q[i][j], fabs(q[i][j] / q[n - 1][j] - 1));
        if (i >= 2) printf(" %.2f |", log2(fabs((q[i - 2][j] - q[i - 1][j]) / (q[i - 1][j] - q[i][j]))));
        else printf(" |");
      }
      printf("\n");
    }
  }
  return 0;
}
