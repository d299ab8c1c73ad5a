/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Fig. 4: SS, undeformed and deformed contours of journal and bearing (magnification K = 50)

Soft journal on a soft bearing at the Fig. 3 point (F = 2.2e-3, w_B = 0.2, w_J = -0.4). Each
body's leading edge (L.E.) is where its material enters the contact, the trailing edge (T.E.)
where it leaves: the bearing turns counter-clockwise (material moves to larger angles), the
journal clockwise. The contact arc is taken where p > 10 % of p_max around the peak (the inlet tail of the film
is long and carries little load). The driver
stores the four edge angles and the displacement there, so the plot and the checks read them.

The grid is chosen for a target accuracy (TARGET, vehl_solve_adaptive) unless N is given; with
`accuracy = ...` in [case] of fig4.ini (and no N there) vehl_solve_accuracy picks the whole model
(issue 18) and /SS carries its model card.

Every parameter (load, speeds, materials, target, contact threshold, K) is in figures/fig4.ini.
Usage: fig4 fig4.ini OUT.h5 [N]
*/
#include "vehl.h"
#include "vehl_figini.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
  if (argc < 3) { fprintf(stderr, "usage: fig4 fig4.ini OUT.h5 [N]\n"); return 2; }
  /* the parameters: figures/fig4.ini */
  vehl_run run;
  vehl_figini *ini = vehl_figini_read("fig4", argv[1], "target contact_fraction K", &run);
  if (!ini) return 2;
  double TARGET, FRAC, K;
  if (vehl_figini_num(ini, "target", &TARGET) || vehl_figini_num(ini, "contact_fraction", &FRAC) ||
      vehl_figini_num(ini, "K", &K))
    return 2;
  vehl_figini_free(ini);
  const size_t Nfix = argc > 3 ? (size_t)atol(argv[3]) : 0;
  vehl_params par = run.par;
  if (Nfix) par.N = Nfix;
  vehl_solver_opts opt = run.opt;
  const double run_accuracy = run.accuracy;
  double run_accuracy_q[VEHL_MODEL_NQ];
  memcpy(run_accuracy_q, run.accuracy_q, sizeof run_accuracy_q);
  vehl_run_free(&run);
  vehl_result *r = NULL;
  vehl_adapt_info info;
  vehl_file *f = vehl_io_create(argv[2], "fig4");
  if (!f) { fprintf(stderr, "fig4: %s\n", vehl_last_error()); return 1; }
  vehl_model_card card;
  int st;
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
  const size_t N = info.N;
  par.N = N;
  if (!st) st = vehl_io_write_solution(f, "/SS", &par, r);
  if (!st && run_accuracy > 0 && !Nfix) st = vehl_model_card_write(f, "/SS", &card);
  if (!st) {
    vehl_io_attr_double(f, "/SS", "target_rtol", TARGET, "1");
    vehl_io_attr_double(f, "/SS", "estimated_rel_error", info.est_error, "1");
  }
  if (!st) {
    /* contact arc: contiguous p > FRAC p_max around the peak */
    size_t im = 0;
    for (size_t i = 1; i < N; i++) if (r->p[i] > r->p[im]) im = i;
    size_t lo = im, hi = im;
    while (r->p[(lo + N - 1) % N] > FRAC * r->p_max) lo = (lo + N - 1) % N;
    while (r->p[(hi + 1) % N] > FRAC * r->p_max) hi = (hi + 1) % N;
    const double tlo = r->theta[lo], thi = r->theta[hi];
    /* leading edge: upstream end in the body's material motion */
    double bLE = par.omega_B > 0 ? tlo : thi, bTE = par.omega_B > 0 ? thi : tlo;
    double jLE = par.omega_J > 0 ? tlo : thi, jTE = par.omega_J > 0 ? thi : tlo;
    vehl_io_attr_double(f, "/SS", "bearing_LE", bLE, "rad");
    vehl_io_attr_double(f, "/SS", "bearing_TE", bTE, "rad");
    vehl_io_attr_double(f, "/SS", "journal_LE", jLE, "rad");
    vehl_io_attr_double(f, "/SS", "journal_TE", jTE, "rad");
    vehl_io_attr_double(f, "/SS", "K", K, "1");
    printf("fig4 SS: contact %.1f..%.1f deg; bearing L.E. %.1f (u = %.3g m) T.E. %.1f (u = %.3g m); "
           "journal L.E. %.1f (u = %.3g m) T.E. %.1f (u = %.3g m)\n", tlo * 180 / M_PI,
           thi * 180 / M_PI, bLE * 180 / M_PI, r->uB[par.omega_B > 0 ? lo : hi],
           bTE * 180 / M_PI, r->uB[par.omega_B > 0 ? hi : lo], jLE * 180 / M_PI,
           r->uJ[par.omega_J > 0 ? lo : hi], jTE * 180 / M_PI, r->uJ[par.omega_J > 0 ? hi : lo]);
  }
  if (st) fprintf(stderr, "fig4: %s (status %d)\n", vehl_last_error(), st);
  int cs = vehl_io_close(f, st == 0);
  if (!st) vehl_result_free(r);
  return st || cs ? 1 : 0;
}
