/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# bench_accuracy: the model a target accuracy picks, against the full model on a fine grid

For each case (the four paper points of vehl_params_paper at F = 2.2e-3, w_B = 0.2, w_J = -0.4:
EHL Fig. 2, HS, SH, SS; three off-paper points: a fast point |w_J| = 4, a heavy load F = 5e-3,
a three-term Prony bearing; and the soft bearing on an elastic steel journal) and each target 1e-2, 1e-3, 1e-4: vehl_solve_accuracy chooses the
model; its quantities are compared with the full model solved on N = NREF (default 16384) to
a scaled residual of 1e-12 (vehl_solve, every Prony term, every body deformable). Reported per
run: the chosen N, tolerance reached, terms kept, bodies made rigid, the largest ratio of the
estimated error to the target and of the measured error to the target (over eps, h_min,
p_max, chi_B, chi_J, chi_vB, chi_vJ, in the measure of vehl_model.h) and the cost (Newton
iterations, N x iterations, wall clock); the last column is the wall clock of the existing
grid-only path (vehl_solve_target, Newton tolerance 1e-4 of the target) at the same target,
run side by side. The reference's own error (Richardson between NREF/2 and NREF, order 1.2, the
smallest measured) is printed per case so that a measured error can be read against it.
Timings are wall clock (CLOCK_MONOTONIC), informative only, never asserted.

Usage: bench_accuracy [NREF]   (make bench-accuracy writes data/accuracy.txt)
*/
#include "vehl.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct { const char *name; vehl_params par; } bcase;

static int solve_full(vehl_params p, size_t N, double q[VEHL_MODEL_NQ])
{
  p.N = N;
  vehl_solver_opts o = vehl_solver_opts_default();
  o.tol = 1e-12;
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  int st = vehl_solve(w, &p, &o, r);
  if (!st) vehl_model_quantities(r, q);
  vehl_result_free(r);
  vehl_workspace_free(w);
  return st;
}

int main(int argc, char **argv)
{
  const size_t NREF = argc > 1 ? (size_t)atol(argv[1]) : 16384;
  bcase cs[8];
  const double F = 2.2e-3, wB = 0.2, wJ = -0.4;
  cs[0] = (bcase){"EHL Fig. 2", vehl_params_paper(VEHL_PAIR_EHL, F, wB, wJ, 128)};
  cs[1] = (bcase){"HS", vehl_params_paper(VEHL_PAIR_HS, F, wB, wJ, 128)};
  cs[2] = (bcase){"SH", vehl_params_paper(VEHL_PAIR_SH, F, wB, wJ, 128)};
  cs[3] = (bcase){"SS", vehl_params_paper(VEHL_PAIR_SS, F, wB, wJ, 128)};
  cs[4] = (bcase){"HS w_J=-4", vehl_params_paper(VEHL_PAIR_HS, F, wB, -4.0, 128)};
  cs[5] = (bcase){"HS F=5e-3", vehl_params_paper(VEHL_PAIR_HS, 5e-3, wB, wJ, 128)};
  /* three Prony terms, the same rubbery and glassy moduli as the paper's solid: a fast term
     (tau 1e-8 s, 30 %: elastic over the band), the paper's (tau 1 s) and a slow small one
     (1e3 s, 0.1 %) */
  vehl_params p3 = vehl_params_paper(VEHL_PAIR_HS, F, wB, wJ, 128);
  {
    const double Ct = p3.bearing.C[0];
    p3.bearing.nterms = 3;
    p3.bearing.C[0] = 0.3 * Ct; p3.bearing.tau[0] = 1e-8;
    p3.bearing.C[1] = 0.699 * Ct; p3.bearing.tau[1] = 1.0;
    p3.bearing.C[2] = 0.001 * Ct; p3.bearing.tau[2] = 1e3;
  }
  cs[6] = (bcase){"HS 3-term", p3};
  /* the paper's soft bearing on a steel journal (deformable in the reference): rigid journal */
  vehl_params pst = vehl_params_paper(VEHL_PAIR_HS, F, wB, wJ, 128);
  pst.journal = vehl_material_elastic(2.1e11, 0.3);
  cs[7] = (bcase){"HS steel J", pst};
  const double targets[3] = {1e-2, 1e-3, 1e-4};
  printf("# bench_accuracy: chosen model against the full model at N = %zu, tol 1e-12\n", NREF);
  printf("# est/t, meas/t: largest ratio of the estimated / measured relative error to the target "
         "over eps, h_min, p_max, chi_B, chi_J, chi_vB, chi_vJ\n");
  printf("# cost: Newton iterations, work = sum N x iterations, wall clock; grid-only: "
         "vehl_solve_target at the same target (N doubling, Newton tol 1e-4 target)\n");
  printf("# meas/est: largest ratio of the measured to the estimated error of one quantity (of "
         "those measured above 10x the reference's own error), 'of' that quantity, its/t its "
         "measured error over its target; > 1: that estimate was low\n");
  printf("%-11s %7s %6s %9s %-12s %-6s %7s %7s %-6s %8s %-6s %7s %6s %9s %8s %8s %6s\n", "case",
         "target", "N", "tol", "terms B/J", "rigid", "est/t", "meas/t", "worst", "meas/est", "of",
         "its/t", "its", "work", "time[s]", "grid[s]", "ratio");
  int bad = 0;
  for (int c = 0; c < 8; c++) {
    double ref[VEHL_MODEL_NQ], ref2[VEHL_MODEL_NQ], eref[VEHL_MODEL_NQ];
    if (solve_full(cs[c].par, NREF, ref) || solve_full(cs[c].par, NREF / 2, ref2)) {
      printf("%-11s reference failed: %s\n", cs[c].name, vehl_last_error());
      bad++;
      continue;
    }
    vehl_model_rel_error(ref2, ref, eref);
    double er = 0;
    for (int j = 0; j < VEHL_MODEL_NQ; j++) er = fmax(er, eref[j] / (pow(2, 1.2) - 1));
    printf("# %s: reference error estimate %.1e\n", cs[c].name, er);
    for (int k = 0; k < 3; k++) {
      vehl_accuracy a = vehl_accuracy_default();
      a.rtol = targets[k];
      vehl_result *r = NULL;
      vehl_model_card card;
      int st = vehl_solve_accuracy(&cs[c].par, NULL, &a, &r, &card);
      double q[VEHL_MODEL_NQ], e[VEHL_MODEL_NQ], em = 0, um = 0, hon = 0;
      int jw = 0, jh = 0;
      if (r) {
        vehl_model_quantities(r, q);
        vehl_model_rel_error(q, ref, e);
        for (int j = 0; j < VEHL_MODEL_NQ; j++) {
          if (e[j] / card.target[j] > um) { um = e[j] / card.target[j]; jw = j; }
          em = fmax(em, card.err[j] / card.target[j]);
          /* honesty: measured over estimated, for the quantities whose error is not at the
             reference's own level */
          if (e[j] > 10 * eref[j] && e[j] / card.err[j] > hon) {
            hon = e[j] / card.err[j];
            jh = j;
          }
        }
      }
      vehl_result_free(r);
      /* the existing grid-only path, side by side */
      double t0 = now();
      vehl_result *r2 = NULL;
      vehl_adapt_info info;
      int st2 = vehl_solve_target(&cs[c].par, NULL, 0, targets[k], &r2, &info);
      double tg = now() - t0;
      vehl_result_free(r2);
      char terms[32], rig[8];
      snprintf(terms, sizeof terms, "%zu/%zu->%zu/%zu", card.nterms_full[0], card.nterms_full[1],
               card.bearing.kind == VEHL_VISCOELASTIC ? card.bearing.nterms : 0,
               card.journal.kind == VEHL_VISCOELASTIC ? card.journal.nterms : 0);
      snprintf(rig, sizeof rig, "%s%s", card.made_rigid[0] ? "B" : "", card.made_rigid[1] ? "J" : "");
      /* no quantity measured above 10x the reference's own error: no honesty ratio */
      char hs[16], hq[16], ht[16];
      snprintf(hs, sizeof hs, hon > 0 ? "%.2f" : "-", hon);
      snprintf(hq, sizeof hq, "%s", hon > 0 ? vehl_model_qname[jh] : "-");
      snprintf(ht, sizeof ht, hon > 0 ? "%.3f" : "-", hon > 0 ? e[jh] / card.target[jh] : 0);
      printf("%-11s %7.0e %6zu %9.2e %-12s %-6s %7.3f %7.3f %-6s %8s %-6s %7s %6zu %9.3g "
             "%8.3f %8.3f %6.2f%s\n", cs[c].name, targets[k], card.N, card.tol, terms,
             *rig ? rig : "-", em, um, vehl_model_qname[jw], hs, hq, ht, card.iterations,
             card.work, card.seconds,
             st2 ? NAN : tg, tg / card.seconds, st ? " (status)" : "");
      if (st || um > 1) bad++;
      fflush(stdout);
    }
  }
  printf("# %d run(s) failed or outside the target\n", bad);
  return bad ? 1 : 0;
}
