/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Fig. 10: cavitation model and inlet convention (issue 14)

HS at the Fig. 3 point. Four solutions on one grid: Reynolds (Swift-Stieber, p = 0 on the supply
arc) and JFO (mass-conserving, flooded groove of [figure] groove_width), each with the supply
opposite the load (+y, the paper's default here) and at the maximum film of its own solution
(vehl_solve_supply_maxfilm: Raimondi-Boyd's feed). Groups /rey_top, /jfo_top, /rey_max, /jfo_max
with p, h, the film fraction (JFO) and the full parameter set (cavitation model and supply).
Usage: fig10 fig10.ini OUT.h5
*/
#include "vehl.h"
#include "vehl_figini.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
  if (argc < 3) { fprintf(stderr, "usage: fig10 fig10.ini OUT.h5\n"); return 2; }
  vehl_run run;
  vehl_figini *ini = vehl_figini_read("fig10", argv[1], "groove_width", &run);
  if (!ini) return 2;
  double gw;
  if (vehl_figini_num(ini, "groove_width", &gw)) return 2;
  vehl_figini_free(ini);
  vehl_file *f = vehl_io_create(argv[2], "fig10");
  if (!f) { fprintf(stderr, "fig10: %s\n", vehl_last_error()); return 1; }
  const size_t N = run.par.N;
  vehl_workspace *ws = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  static const char *group[4] = {"/rey_top", "/rey_max", "/jfo_top", "/jfo_max"};
  int st = ws && r ? 0 : VEHL_ENOMEM;
  for (int k = 0; k < 4 && !st; k++) {
    vehl_params par = run.par;
    par.cavitation = k < 2 ? VEHL_CAV_REYNOLDS : VEHL_CAV_JFO;
    if (k >= 2) par.supply_width = gw * M_PI / 180;
    double ths = NAN;
    size_t rounds = 1;
    if (k % 2) st = vehl_solve_supply_maxfilm(ws, &par, &run.opt, r, &rounds, &ths);
    else st = vehl_solve(ws, &par, &run.opt, r);
    if (st) break;
    par.theta_supply = ths;
    st = vehl_io_write_solution(f, group[k], &par, r);
    if (!st && k < 2) st = vehl_io_write_array(f, group[k], "film_fraction", r->film, N, "1");
    printf("fig10 %-8s eps = %.5f attitude = %6.2f deg h_min/c = %.4f p_max/E0 = %.4e chi_B = "
           "%.4e chi_J = %.4e chi_vB = %.4e supply %.2f deg (%zu solves)", group[k] + 1, r->eps,
           r->attitude * 180 / M_PI, r->h_min / par.c, r->p_max / run.E_ref, r->chi_B, r->chi_J,
           r->chi_vB, isnan(ths) ? 90.0 : ths * 180 / M_PI, rounds);
    if (k >= 2)
      printf(" rupture %.1f reformation %.1f deg cavitated %.3f q_dev/q %.1e",
             r->theta_rupture * 180 / M_PI, r->theta_reform * 180 / M_PI, r->cavitated_fraction,
             r->q_dev / fabs(r->q_film));
    printf("\n");
  }
  vehl_io_attr_double(f, "/", "E0", run.E_ref, "Pa");
  if (st) fprintf(stderr, "fig10: %s (status %d)\n", vehl_last_error(), st);
  int cs = vehl_io_close(f, st == 0);
  vehl_result_free(r);
  vehl_workspace_free(ws);
  vehl_run_free(&run);
  return st || cs ? 1 : 0;
}
