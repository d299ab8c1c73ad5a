/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Fig. 3: HS, SH and SS at the paper's operating point

F = W/(E_0 R_B) = 2.2e-3, w_B = omega_B tau = 0.2, w_J = -0.4 (Hersey H = -4.5e-9), one-term
viscoelastic solid E_inf = 100 MPa, E_inf/E_0 = 100, tau = 1 s (paper Section 3). For each
pairing: the deformed contour with the pressure and the net force (left), h/c and p/E_0 against
the angle (right). The entrainment u_bar = (U_B + U_J)/2 < 0: the film runs clockwise, its inlet
is at the high-angle end of the contact, its outlet at the low-angle end.

The figure asks for an accuracy, not a grid: each case is solved on the smallest N whose
estimated relative error of eps, h_min, p_max, chi_B, chi_J, chi_v is below TARGET
(vehl_solve_adaptive; the chosen N and the estimate are stored). A fixed N on the command line
overrides it. With `accuracy = ...` in [case] of fig3.ini (and no N there) the package picks the
whole model for that target instead (vehl_solve_accuracy: N, Newton tolerance, Prony terms, rigid
bodies) and each group carries its model card (model_* attributes); without it the path above
is unchanged.

Every parameter (load, speeds, the soft solid, pairings, target) is in figures/fig3.ini.
Usage: fig3 fig3.ini OUT.h5 [N]
*/
#include "vehl.h"
#include "vehl_figini.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
  if (argc < 3) { fprintf(stderr, "usage: fig3 fig3.ini OUT.h5 [N]\n"); return 2; }
  /* the parameters: figures/fig3.ini; its [bearing] and [journal] are the soft solid S */
  vehl_run run;
  vehl_figini *ini = vehl_figini_read("fig3", argv[1], "target pairings", &run);
  if (!ini) return 2;
  double TARGET; /* relative error of the reported quantities */
  char pname[3][32], group[3][34];
  size_t npair;
  if (vehl_figini_num(ini, "target", &TARGET) ||
      vehl_figini_list(ini, "pairings", NULL, pname, 3, &npair))
    return 2;
  vehl_figini_free(ini);
  for (size_t k = 0; k < npair; k++) {
    if (strlen(pname[k]) != 2 || !strchr("HS", pname[k][0]) || !strchr("HS", pname[k][1]) ||
        !strcmp(pname[k], "HH")) {
      fprintf(stderr, "fig3: %s: pairings: '%s' must be HS, SH or SS\n", argv[1], pname[k]);
      return 2;
    }
    snprintf(group[k], sizeof group[k], "/%s", pname[k]);
  }
  const size_t Nfix = argc > 3 ? (size_t)atol(argv[3]) : 0;

  vehl_solver_opts opt = run.opt;
  vehl_file *f = vehl_io_create(argv[2], "fig3");
  if (!f) { fprintf(stderr, "fig3: %s\n", vehl_last_error()); return 1; }
  int st = 0;
  for (size_t k = 0; k < npair && !st; k++) {
    /* first letter the journal, second the bearing: H rigid, S the file's soft solid */
    vehl_params par = run.par;
    if (pname[k][0] == 'H') par.journal = vehl_material_rigid();
    if (pname[k][1] == 'H') par.bearing = vehl_material_rigid();
    if (Nfix) par.N = Nfix;
    vehl_result *r = NULL;
    vehl_adapt_info info;
    vehl_model_card card;
    if (run.accuracy > 0 && !Nfix) { /* [case] accuracy: the package picks the model (issue 18) */
      vehl_accuracy a = vehl_accuracy_default();
      a.rtol = run.accuracy;
      for (int q = 0; q < VEHL_MODEL_NQ; q++) a.q_rtol[q] = run.accuracy_q[q];
      st = vehl_solve_accuracy(&par, &opt, &a, &r, &card);
      info.N = card.N;
      info.est_error = 0;
      for (int q = 0; q < VEHL_MODEL_NQ; q++) info.est_error = fmax(info.est_error, card.err[q]);
    } else
      st = vehl_solve_target(&par, &opt, Nfix, TARGET, &r, &info);
    par.N = info.N;
    if (!st) st = vehl_io_write_solution(f, group[k], &par, r);
    if (!st && run.accuracy > 0 && !Nfix) st = vehl_model_card_write(f, group[k], &card);
    if (!st && !Nfix) {
      vehl_io_attr_double(f, group[k], "target_rtol", TARGET, "1");
      vehl_io_attr_double(f, group[k], "estimated_rel_error", info.est_error, "1");
      vehl_io_attr_double(f, group[k], "N_chosen", (double)info.N, "1");
    }
    if (st) break;
    printf("fig3 %s: eps = %.4f attitude = %6.2f deg h_min/c = %.4f p_max/E0 = %.4e at %.1f deg "
           "chi_B = %.4e chi_J = %.4e chi_vB = %.4e (%.4e without n=1) chi_vJ = %.4e\n",
           group[k] + 1, r->eps, r->attitude * 180 / M_PI, r->h_min / par.c, r->p_max / run.E_ref,
           r->theta_p_max * 180 / M_PI, r->chi_B, r->chi_J, r->chi_vB, r->chi_vB_no_n1, r->chi_vJ);
    printf("fig3 %s: N = %zu (estimated relative error %.1e, target %.0e)\n", group[k] + 1, par.N,
           Nfix ? NAN : info.est_error, run.accuracy > 0 && !Nfix ? run.accuracy : TARGET);
    vehl_result_free(r);
  }
  vehl_io_attr_double(f, "/", "E0", run.E_ref, "Pa");
  if (st) fprintf(stderr, "fig3: %s (status %d)\n", vehl_last_error(), st);
  int cs = vehl_io_close(f, st == 0);
  vehl_run_free(&run);
  return st || cs ? 1 : 0;
}
