/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Convergence study: the reported quantities of each figure against the number of elements

For the Fig. 2 case (N = 128 ... 4096) and the Fig. 3 cases and one Fig. 6 point (F = 4e-3,
|w_J| = 1, the heaviest load; N = 128 ... 2048): eps, h_min/c, p_max/E0, chi_B, chi_J,
chi_vB at each N. From the three finest grids: the observed order
p = log2(|q_{N/4} - q_{N/2}| / |q_{N/2} - q_N|), the Richardson estimate of the limit, and the
discretisation error at the default N = 1024 against that limit. Writes the HDF5 file named on
the command line and prints a Markdown table (README, paper).

Usage: convergence OUT.h5 [NMAX_FIG2]
*/
#include "vehl.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NQ 6
static const char *qname[NQ] = {"eps", "h_min/c", "p_max/E0", "chi_B", "chi_J", "chi_vB"};

static int study(vehl_file *f, const char *group, const char *label, vehl_params par, size_t nmax)
{
  size_t Ns[16], nn = 0;
  for (size_t N = 128; N <= nmax; N *= 2) Ns[nn++] = N;
  double q[16][NQ], e_at[NQ], order[NQ], limit[NQ];
  vehl_solver_opts opt = vehl_solver_opts_default();
  for (size_t k = 0; k < nn; k++) {
    par.N = Ns[k];
    vehl_workspace *w = vehl_workspace_alloc(par.N);
    vehl_result *r = vehl_result_alloc(par.N);
    int st = vehl_solve(w, &par, &opt, r);
    if (st) {
      fprintf(stderr, "convergence %s N = %zu: %s\n", label, par.N, vehl_last_error());
      vehl_result_free(r);
      vehl_workspace_free(w);
      return st;
    }
    double v[NQ] = {r->eps, r->h_min / par.c, r->p_max / 1e6, r->chi_B, r->chi_J, r->chi_vB};
    memcpy(q[k], v, sizeof v);
    vehl_result_free(r);
    vehl_workspace_free(w);
  }
  double col[16];
  for (int j = 0; j < NQ; j++) {
    for (size_t k = 0; k < nn; k++) col[k] = q[k][j];
    char nm[64];
    snprintf(nm, sizeof nm, "q%d", j);
    vehl_io_write_array(f, group, nm, col, nn, qname[j]);
    double d1 = q[nn - 2][j] - q[nn - 3][j], d2 = q[nn - 1][j] - q[nn - 2][j];
    order[j] = (d1 != 0 && d2 != 0) ? log2(fabs(d1 / d2)) : NAN;
    double pe = isfinite(order[j]) && order[j] > 0.5 ? order[j] : 1.0; /* conservative */
    limit[j] = q[nn - 1][j] + d2 / (pow(2, pe) - 1);
    size_t kd = 0;
    for (size_t k = 0; k < nn; k++) if (Ns[k] == 1024) kd = k;
    e_at[j] = fabs(q[kd][j] - limit[j]) / fmax(fabs(limit[j]), 1e-300);
  }
  double Nd[16];
  for (size_t k = 0; k < nn; k++) Nd[k] = (double)Ns[k];
  vehl_io_write_array(f, group, "N", Nd, nn, "1");
  vehl_io_write_array(f, group, "order", order, NQ, "1");
  vehl_io_write_array(f, group, "limit", limit, NQ, "");
  vehl_io_write_array(f, group, "rel_error_N1024", e_at, NQ, "1");
  vehl_io_attr_string(f, group, "quantities", "eps h_min/c p_max/E0 chi_B chi_J chi_vB");
  for (int j = 0; j < NQ; j++) {
    if (fabs(q[nn - 1][j]) < 1e-12) continue; /* chi_vB of an elastic body: zero to round-off */
    printf("| %s | %s | %.4g | %.2f | %.1e |\n", label, qname[j], limit[j], order[j], e_at[j]);
  }
  return 0;
}

int main(int argc, char **argv)
{
  if (argc < 2) { fprintf(stderr, "usage: convergence OUT.h5 [NMAX_FIG2]\n"); return 2; }
  size_t nmax2 = argc > 2 ? (size_t)atol(argv[2]) : 4096;
  vehl_file *f = vehl_io_create(argv[1], "convergence");
  if (!f) { fprintf(stderr, "convergence: %s\n", vehl_last_error()); return 1; }
  printf("| case | quantity | limit (Richardson) | observed order | rel. error at N = 1024 |\n");
  printf("|---|---|---|---|---|\n");
  int st = study(f, "/fig2", "Fig. 2 ring", vehl_params_paper(VEHL_PAIR_EHL, 2.2e-3, 0.2, -0.4, 0), nmax2);
  const char *nm[3] = {"Fig. 3 HS", "Fig. 3 SH", "Fig. 3 SS"};
  const char *g[3] = {"/fig3_HS", "/fig3_SH", "/fig3_SS"};
  for (int k = 0; k < 3 && !st; k++)
    st = study(f, g[k], nm[k], vehl_params_paper((vehl_pairing)k, 2.2e-3, 0.2, -0.4, 0), 2048);
  if (!st) st = study(f, "/fig6_F4e-3_w1", "Fig. 6 F=4e-3 w_J=-1", vehl_params_paper(VEHL_PAIR_HS, 4e-3, 0.2, -1.0, 0), 2048);
  int cs = vehl_io_close(f, st == 0);
  return st || cs ? 1 : 0;
}
