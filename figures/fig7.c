/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Fig. 7 (not in the paper): folds, coexisting steady states and hysteresis under load control

HS, w_B = 0.2, w_J = -0.4, load F = W/(E_0 R_B) from 2e-3 to 4e-3. The whole curve of steady
states by pseudo-arclength continuation in W (vehl_arclength.h): an S-curve with two turning
points; its middle branch (the load decreases along the path) cannot be reached under load
control. An upward and a downward load sweep (21 points, step 1e-4, vehl_sweep.h) follow the
outer branches and jump at the folds (the hysteresis loop); every sweep point is checked against
the trace (the solution on the traced branch at the same load, by a corrector started on the
trace: vehl_arclength_solve_on). Second panel: the fold loads against |w_J| by one trace per
speed (the fold locus; where the curve has no fold, none is drawn).

Every parameter (operating point, load range, sweep points, the locus' speeds and grid) is in
figures/fig7.ini.
Usage: fig7 fig7.ini OUT.h5 [N]   (N overrides the .ini's grid)
*/
#include "vehl.h"
#include "vehl_arclength.h"
#include "vehl_figini.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static double E0, RB; /* F = W / (E0 R_B): the .ini's reference modulus and radius */

static double on_trace(vehl_workspace *w, const vehl_params *base, const vehl_trace *t,
                       double W, double hmin, vehl_result *r, double *res_out)
{
  /* the closest solution on any traced branch at load W (relative h_min difference) */
  double best = INFINITY;
  for (size_t k = 0; k + 1 < t->n; k++) {
    double a = t->lambda[k], b = t->lambda[k + 1];
    if (!((W - a) * (W - b) <= 0)) continue;
    if (vehl_arclength_solve_on(w, base, vehl_sweep_set_load, t, k, W, NULL, r)) continue;
    double d = fabs(r->h_min - hmin) / hmin;
    if (d < best) { best = d; *res_out = r->stats.residual; }
  }
  return best;
}

int main(int argc, char **argv)
{
  setvbuf(stdout, NULL, _IOLBF, 0);
  if (argc < 3) { fprintf(stderr, "usage: fig7 fig7.ini OUT.h5 [N]\n"); return 2; }
  vehl_run run;
  vehl_figini *ini = vehl_figini_read("fig7", argv[1], "F_from F_to sweep_points locus_abs_w_J "
                                      "locus_F_from locus_F_to locus_N", &run);
  if (!ini) return 2;
  double F0, F1, npd, lF0, lF1, lNd, wl[16];
  size_t NL;
  if (vehl_figini_num(ini, "F_from", &F0) || vehl_figini_num(ini, "F_to", &F1) ||
      vehl_figini_num(ini, "sweep_points", &npd) || vehl_figini_num(ini, "locus_F_from", &lF0) ||
      vehl_figini_num(ini, "locus_F_to", &lF1) || vehl_figini_num(ini, "locus_N", &lNd) ||
      vehl_figini_list(ini, "locus_abs_w_J", wl, NULL, 16, &NL))
    return 2;
  vehl_figini_free(ini);
  const int NP = (int)npd;
  if (!(F1 > F0 && F0 > 0 && npd >= 3 && npd <= 201 && npd == NP && lF1 > lF0 && lF0 > 0 &&
        lNd >= 32 && lNd == floor(lNd))) {
    fprintf(stderr, "fig7: %s: [figure] needs 0 < F_from < F_to, sweep_points an integer in [3, "
            "201], 0 < locus_F_from < locus_F_to, locus_N an integer >= 32\n", argv[1]);
    return 2;
  }
  vehl_params base = run.par;
  const double tau = run.tau;
  E0 = run.E_ref;
  RB = base.R_B;
  const double wJ = base.omega_J * tau, wB = base.omega_B * tau;
  vehl_solver_opts opt = run.opt;
  vehl_run_free(&run);
  if (argc > 3) base.N = (size_t)atol(argv[3]);
  const size_t N = base.N;
  base.W = F0 * E0 * RB;
  vehl_arclength_opts ao = vehl_arclength_opts_default();
  ao.keep_states = 1;
  ao.max_points = 1000;
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_trace *t = vehl_trace_alloc(N, ao.max_points);
  vehl_result *r = vehl_result_alloc(N);
  vehl_file *f = vehl_io_create(argv[2], "fig7");
  if (!w || !t || !r || !f) { fprintf(stderr, "fig7: %s\n", vehl_last_error()); return 1; }
  int st = vehl_arclength_run(w, &base, vehl_sweep_set_load, F0 * E0 * RB, F1 * E0 * RB, &opt,
                              &ao, t);
  if (st) { fprintf(stderr, "fig7: arclength: %s (status %d)\n", vehl_last_error(), st); return 1; }
  printf("fig7: N = %zu, trace of %zu points, %zu corrector iterations, %zu fold(s), %zu change(s) "
         "of the pressurised zones\n", N, t->n, t->corrector_its, t->nfold, t->zone_changes);
  double maxres = 0;
  for (size_t k = 0; k < t->n; k++) maxres = fmax(maxres, t->residual[k]);
  for (size_t j = 0; j < t->nfold; j++) {
    const vehl_fold *fd = &t->fold[j];
    printf("fig7: fold %zu at F = %.10e (located to %.1e in F, %zu corrector solves): h_min/c = %.6f, "
           "p_max/E0 = %.6e, chi_B = %.6e; branch %d (%s) meets branch %d (%s)\n", j + 1,
           fd->lambda / (E0 * RB), fd->lambda_change / (E0 * RB), fd->evaluations,
           fd->h_min / base.c, fd->p_max / E0, fd->chi_B, fd->branch_before,
           t->reachable[fd->index - 1] ? "reachable" : "unreachable", fd->branch_after,
           t->reachable[fd->index + 1] ? "reachable" : "unreachable");
  }
  printf("fig7: largest residual on the trace %.2e (tol %.0e)\n", maxres, opt.tol);
  double *F = malloc(t->n * sizeof(double)), *hc = malloc(t->n * sizeof(double)),
         *pe = malloc(t->n * sizeof(double));
  for (size_t k = 0; k < t->n; k++) {
    F[k] = t->lambda[k] / (E0 * RB);
    hc[k] = t->h_min[k] / base.c;
    pe[k] = t->p_max[k] / E0;
  }
  vehl_io_write_array(f, "/trace", "F", F, t->n, "1");
  vehl_io_write_array(f, "/trace", "h_min_c", hc, t->n, "1");
  vehl_io_write_array(f, "/trace", "p_max_E0", pe, t->n, "1");
  vehl_io_write_array(f, "/trace", "chi_B", t->chi_B, t->n, "1");
  vehl_io_write_array(f, "/trace", "s", t->s, t->n, "1");
  vehl_io_write_array(f, "/trace", "dW_ds", t->dlds, t->n, "N/m");
  vehl_io_write_array(f, "/trace", "residual", t->residual, t->n, "1");
  vehl_io_write_array(f, "/trace", "zones", t->zones, t->n, "1");
  vehl_io_write_int_array(f, "/trace", "reachable", t->reachable, t->n);
  vehl_io_write_int_array(f, "/trace", "branch", t->branch, t->n);
  vehl_io_write_int_array(f, "/trace", "is_fold", t->is_fold, t->n);
  vehl_io_attr_double(f, "/trace", "folds", (double)t->nfold, "1");
  /* the two load sweeps */
  double x[201], Fx[201], hx[201], px[201];
  vehl_sweep *s = vehl_sweep_alloc(NP);
  const char *nm[2] = {"/up", "/down"};
  double worst = 0, worst_res = 0;
  enum { NJ = 8 };
  double jF0[NJ], jF1[NJ], jh0[NJ], jh1[NJ], jp0[NJ], jp1[NJ], jc0[NJ], jc1[NJ];
  size_t nj = 0;
  for (int d = 0; d < 2 && s; d++) {
    for (int k = 0; k < NP; k++) {
      const double step = (F1 - F0) / (NP - 1);
      Fx[k] = d == 0 ? F0 + k * step : F1 - k * step;
      x[k] = Fx[k] * E0 * RB;
    }
    int nf = vehl_sweep_run(w, &base, vehl_sweep_set_load, x, NP, &opt, s, NULL, NULL);
    printf("fig7: %s sweep: %d point(s) stopped, %zu branch jump(s) reported, %zu sub-step(s)\n",
           nm[d] + 1, nf, s->jumps, s->refined);
    for (int k = 0; k < NP; k++) {
      hx[k] = s->q[VEHL_Q_H_MIN][k] / base.c;
      px[k] = s->q[VEHL_Q_P_MAX][k] / E0;
      double res = NAN;
      double dist = s->status[k] ? NAN : on_trace(w, &base, t, x[k], s->q[VEHL_Q_H_MIN][k], r, &res);
      worst = fmax(worst, dist);
      worst_res = fmax(worst_res, res);
      if (s->jumped[k] && k > 0 && nj < NJ) {
        jF0[nj] = Fx[k - 1]; jF1[nj] = Fx[k];
        jh0[nj] = s->q[VEHL_Q_H_MIN][k - 1] / base.c; jh1[nj] = s->q[VEHL_Q_H_MIN][k] / base.c;
        jp0[nj] = s->q[VEHL_Q_P_MAX][k - 1] / E0; jp1[nj] = s->q[VEHL_Q_P_MAX][k] / E0;
        jc0[nj] = s->q[VEHL_Q_CHI_B][k - 1]; jc1[nj] = s->q[VEHL_Q_CHI_B][k];
        nj++;
      }
      if (s->jumped[k])
        printf("fig7: %s sweep jumps between F = %.4g and %.4g: h_min/c %.5f -> %.5f\n", nm[d] + 1,
               Fx[k - 1], Fx[k], hx[k - 1], hx[k]);
    }
    vehl_io_write_sweep(f, nm[d], s, "N/m");
    vehl_io_write_array(f, nm[d], "F", Fx, NP, "1");
    vehl_io_write_array(f, nm[d], "h_min_c", hx, NP, "1");
    vehl_io_write_array(f, nm[d], "p_max_E0", px, NP, "1");
  }
  if (nj) {
    vehl_io_write_array(f, "/jumps", "F_from", jF0, nj, "1");
    vehl_io_write_array(f, "/jumps", "F_to", jF1, nj, "1");
    vehl_io_write_array(f, "/jumps", "h_min_c_from", jh0, nj, "1");
    vehl_io_write_array(f, "/jumps", "h_min_c_to", jh1, nj, "1");
    vehl_io_write_array(f, "/jumps", "p_max_E0_from", jp0, nj, "1");
    vehl_io_write_array(f, "/jumps", "p_max_E0_to", jp1, nj, "1");
    vehl_io_write_array(f, "/jumps", "chi_B_from", jc0, nj, "1");
    vehl_io_write_array(f, "/jumps", "chi_B_to", jc1, nj, "1");
  }
  printf("fig7: every sweep point lies on the trace: largest relative h_min distance %.2e (the "
         "solution on the traced branch at the same load; its residual <= %.1e)\n", worst, worst_res);
  /* the fold locus: folds against |w_J| (one trace per speed, coarser grid) */
  const size_t Nl = (size_t)lNd < N ? (size_t)lNd : N;
  double fl1[16], fl2[16];
  vehl_workspace *wl_ws = vehl_workspace_alloc(Nl);
  vehl_trace *tl = vehl_trace_alloc(Nl, ao.max_points);
  vehl_arclength_opts al = ao;
  al.keep_states = 0;
  al.quiet = 1;
  for (size_t j = 0; j < NL && wl_ws && tl; j++) {
    vehl_params b2 = base;
    b2.N = Nl;
    b2.omega_J = -wl[j] / tau;
    b2.W = lF0 * E0 * RB;
    int s2 = vehl_arclength_run(wl_ws, &b2, vehl_sweep_set_load, lF0 * E0 * RB, lF1 * E0 * RB,
                                &opt, &al, tl);
    fl1[j] = fl2[j] = NAN;
    if (s2 == 0 && tl->nfold >= 2) {
      fl1[j] = tl->fold[0].lambda / (E0 * RB);
      fl2[j] = tl->fold[1].lambda / (E0 * RB);
    }
    printf("fig7: locus N = %zu |w_J| = %.2f: status %d, %zu fold(s), first two at F = %.6e, %.6e\n",
           Nl, wl[j], s2, tl->nfold, fl1[j], fl2[j]);
  }
  vehl_io_write_array(f, "/locus", "abs_wJ", wl, NL, "1");
  vehl_io_write_array(f, "/locus", "F_fold_upper", fl1, NL, "1");
  vehl_io_write_array(f, "/locus", "F_fold_lower", fl2, NL, "1");
  vehl_io_attr_double(f, "/locus", "N", (double)Nl, "1");
  vehl_io_attr_double(f, "/", "N", (double)N, "1");
  vehl_io_attr_double(f, "/", "w_J", wJ, "1");
  vehl_io_attr_double(f, "/", "w_B", wB, "1");
  vehl_io_attr_double(f, "/", "sweep_max_distance", worst, "1");
  int cs = vehl_io_close(f, 1);
  vehl_trace_free(tl);
  vehl_workspace_free(wl_ws);
  vehl_sweep_free(s);
  free(F); free(hc); free(pe);
  vehl_result_free(r);
  vehl_trace_free(t);
  vehl_workspace_free(w);
  return cs ? 1 : 0;
}
