/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Fig. 2: elastic EHL of the journal bearing, ring Green's function against the half-plane

Rigid journal in an elastic bearing of modulus E = E_0 = 1 MPa, nu = 1/2, isoviscous lubricant,
load F = W/(E_0 R_B) = 2.2e-3 (paper Section 3). The paper does not print the speeds of Fig. 2;
we use those of Fig. 3, w_B = omega_B tau = 0.2 and w_J = -0.4 with tau = 1 s (MODEL.md s. 6).
Solid: the ring (holed-plane) kernel of paper Eq. 8. Dashed: the same gap, Reynolds equation
and load balance with the bearing kernel swapped for Flamant's half-plane along the arc
(chord distance, reference length R_B; g_n = 2(1-nu^2)/|n|, g_0 = 0; MODEL.md s. 3).

The figure asks for an accuracy (TARGET, relative error of eps, h_min, p_max, chi_B, chi_J),
not a grid: each kernel's solve picks the smallest N that meets it (vehl_solve_adaptive; with
`accuracy = ...` in [case] of fig2.ini and no N there, vehl_solve_accuracy picks the whole model
and each group carries its model card); the
chosen N and the estimate are stored. A fixed N on the command line overrides it.

Every parameter (load, speeds, materials, kernels, target) is in figures/fig2.ini.
Output: the HDF5 file named on the command line, groups /ring and /halfplane.
Usage: fig2 fig2.ini OUT.h5 [N]
*/
#include "vehl.h"
#include "vehl_figini.h"
#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
  if (argc < 3) { fprintf(stderr, "usage: fig2 fig2.ini OUT.h5 [N]\n"); return 2; }
  /* the parameters: figures/fig2.ini (R_B, c, eta: the defaults of vehl --help) */
  vehl_run run;
  vehl_figini *ini = vehl_figini_read("fig2", argv[1], "target kernels", &run);
  if (!ini) return 2;
  vehl_params par = run.par;
  const double E0 = run.E_ref, F = strtod(vehl_figini_text(ini, "case.F"), NULL);
  double TARGET;
  char kname[2][32];
  size_t nk;
  if (vehl_figini_num(ini, "target", &TARGET) ||
      vehl_figini_list(ini, "kernels", NULL, kname, 2, &nk))
    return 2;
  const size_t Nfix = argc > 3 ? (size_t)atol(argv[3]) : 0;
  if (Nfix) par.N = Nfix;
  vehl_kernel kernel[2];
  const char *group[2];
  for (size_t k = 0; k < nk; k++) {
    int ring = !strcmp(kname[k], "ring"), hp = !strcmp(kname[k], "half-plane");
    if (!ring && !hp) {
      fprintf(stderr, "fig2: %s: kernels = %s: must be ring | half-plane\n", argv[1], kname[k]);
      return 2;
    }
    kernel[k] = ring ? VEHL_KERNEL_BEARING : VEHL_KERNEL_HALFPLANE;
    group[k] = ring ? "/ring" : "/halfplane";
  }
  vehl_solver_opts opt = run.opt;
  const double run_accuracy = run.accuracy;
  double run_accuracy_q[VEHL_MODEL_NQ];
  memcpy(run_accuracy_q, run.accuracy_q, sizeof run_accuracy_q);
  vehl_run_free(&run);
  vehl_figini_free(ini);

  vehl_file *f = vehl_io_create(argv[2], "fig2");
  if (!f) { fprintf(stderr, "fig2: %s\n", vehl_last_error()); return 1; }
  int st = 0;
  for (size_t k = 0; k < nk && !st; k++) {
    par.bearing_kernel = kernel[k];
    vehl_result *r = NULL;
    vehl_adapt_info info;
    vehl_model_card card;
    if (run_accuracy > 0 && !Nfix) { /* [case] accuracy: the package picks the model (issue 18) */
      vehl_accuracy a = vehl_accuracy_default();
      a.rtol = run_accuracy;
      for (int q = 0; q < VEHL_MODEL_NQ; q++) a.q_rtol[q] = run_accuracy_q[q];
      st = vehl_solve_accuracy(&par, &opt, &a, &r, &card);
      info.N = card.N;
      info.est_error = 0;
      for (int q = 0; q < VEHL_MODEL_NQ; q++) info.est_error = fmax(info.est_error, card.err[q]);
    } else
      st = vehl_solve_target(&par, &opt, Nfix, TARGET, &r, &info);
    if (st) break;
    par.N = info.N;
    st = vehl_io_write_solution(f, group[k], &par, r);
    if (!st && run_accuracy > 0 && !Nfix) st = vehl_model_card_write(f, group[k], &card);
    vehl_io_attr_double(f, group[k], "target_rtol", TARGET, "1");
    vehl_io_attr_double(f, group[k], "estimated_rel_error", info.est_error, "1");
    printf("fig2 %-10s eps = %.4f  attitude = %6.2f deg  h_min/c = %.4f  p_max/E0 = %.4e  "
           "(%zu Newton iterations)\n", group[k] + 1, r->eps, r->attitude * 180 / M_PI,
           r->h_min / par.c, r->p_max / E0, r->stats.iterations);
    printf("fig2 %-10s N = %zu (estimated relative error %.1e, target %.0e)\n", group[k] + 1,
           par.N, info.est_error, run_accuracy > 0 && !Nfix ? run_accuracy : TARGET);
    vehl_result_free(r);
  }
  vehl_io_attr_double(f, "/", "E0", E0, "Pa");
  vehl_io_attr_double(f, "/", "F", F, "1");
  if (st) fprintf(stderr, "fig2: %s (status %d)\n", vehl_last_error(), st);
  int cs = vehl_io_close(f, st == 0);
  return st || cs ? 1 : 0;
}
