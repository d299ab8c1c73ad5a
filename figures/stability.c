/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Stability map: where each method converges, in how many iterations, and why it stops

A grid of load F = 1e-4 ... 1e-2 by journal speed |w_J| = 0.25 ... 10 (w_B = 0.2), for HS, SH
and SS, each point solved cold (from the rigid start) by the Newton solver and by the paper's
method (vehl_baseline_solve: Irons-Tuck fixed point with the factor bounded to [1e-3, 1], the
Newton solver's start and load continuation), at N = 128 (the map is about the methods; the
grid is coarse to keep it cheap). For every point: the status (0 converged; 1 iteration limit;
2 stalled; 3 film collapse, outside the model; 6 diverged) and the iteration count.

Coexisting steady states (issue 11): at each speed of the map, one pseudo-arclength trace in
the load over the map's range (vehl_arclength.h, same N) finds the turning points; between two
consecutive folds the curve has more than one steady state at each load (an S-curve: three), so
a cold solve there may land on either branch. Those load intervals are the group /coexist
(pairing index 0 HS, 1 SH, 2 SS; |w_J|; F_lo, F_hi), drawn over the map.

Usage: stability OUT.h5 [N]
*/
#include "vehl.h"
#include "vehl_arclength.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { NF = 9, NW = 9 };

/* the load intervals of coexisting steady states at each speed, by arclength traces in W */
enum { NCX = 512 };
static size_t coexist(vehl_pairing pr, int c, const double *speeds, int nw, size_t N, double Flo,
                      double Fhi, double *cp, double *cw, double *c0, double *c1, size_t n)
{
  const double E0 = 1e6, RB = 0.1; /* vehl_params_paper: F = W / (E0 R_B) */
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_arclength_opts ao = vehl_arclength_opts_default();
  ao.quiet = 1;
  ao.max_points = 2000;
  vehl_trace *t = vehl_trace_alloc(N, ao.max_points);
  vehl_solver_opts o = vehl_solver_opts_default();
  size_t nint = 0;
  for (int j = 0; j < nw && w && t; j++) {
    vehl_params p = vehl_params_paper(pr, Flo, 0.2, -speeds[j], N);
    const size_t n_j = n;
    int st = vehl_arclength_run(w, &p, vehl_sweep_set_load, Flo * E0 * RB, Fhi * E0 * RB, &o, &ao, t);
    /* the curve is monotone in the load between its ends and folds: a load is covered by
       as many pieces as it has steady states on the traced curve; coexistence where >= 2
       (evaluated between consecutive break points, merged into intervals) */
    double br[VEHL_TRACE_MAX_FOLDS + 2], srt[VEHL_TRACE_MAX_FOLDS + 2];
    size_t nb = 0;
    if (t->n) {
      br[nb++] = t->lambda[0];
      for (size_t k = 0; k < t->nfold; k++) br[nb++] = t->fold[k].lambda;
      br[nb++] = t->lambda[t->n - 1];
    }
    for (size_t k = 0; k < nb; k++) srt[k] = br[k];
    for (size_t k = 1; k < nb; k++) /* insertion sort */
      for (size_t i = k; i > 0 && srt[i] < srt[i - 1]; i--) {
        double tmp = srt[i]; srt[i] = srt[i - 1]; srt[i - 1] = tmp;
      }
    int open = 0;
    for (size_t k = 0; k + 1 < nb; k++) {
      const double mid = 0.5 * (srt[k] + srt[k + 1]);
      int cover = 0;
      for (size_t i = 0; i + 1 < nb; i++) cover += (br[i] - mid) * (br[i + 1] - mid) < 0;
      if (cover >= 2 && srt[k + 1] > srt[k]) {
        if (open && n) c1[n - 1] = srt[k + 1] / (E0 * RB); /* extends the open interval */
        else if (n < NCX) {
          cp[n] = c; cw[n] = speeds[j];
          c0[n] = srt[k] / (E0 * RB); c1[n] = srt[k + 1] / (E0 * RB);
          n++; nint++;
        }
        open = 1;
      } else open = 0;
    }
    if (t->nfold == 0 && st == 0) continue; /* one line per speed with folds or a stop */
    printf("  |w_J| = %.3g: trace status %d (%s F = %.3g), %zu fold(s); coexistence at F in",
           speeds[j], st, t->reached ? "reached" : "stopped at",
           t->n ? t->lambda[t->n - 1] / (E0 * RB) : NAN, t->nfold);
    for (size_t i = n_j; i < n; i++) printf(" [%.4g, %.4g]", c0[i], c1[i]);
    printf("%s\n", n == n_j ? " none" : "");
  }
  vehl_trace_free(t);
  vehl_workspace_free(w);
  (void)nint;
  return n;
}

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
  /* coexisting steady states: an overlay of the map (its own group) */
  {
    static double cp[NCX], cw[NCX], c0[NCX], c1[NCX];
    double speeds[NW];
    for (int j = 0; j < NW; j++) speeds[j] = 0.25 * pow(40.0, j / (NW - 1.0));
    size_t n = 0;
    for (int c = 0; c < 3; c++) {
      size_t n0 = n;
      n = coexist(pr[c], c, speeds, NW, N, 1e-4, 1e-2, cp, cw, c0, c1, n);
      printf("stability %s: coexisting steady states (arclength traces in F at each |w_J|) in %zu "
             "load interval(s)\n", nm[c], n - n0);
    }
    if (n == 0) { cp[0] = cw[0] = c0[0] = c1[0] = NAN; } /* no empty datasets */
    const size_t m = n ? n : 1;
    vehl_io_write_array(f, "/coexist", "pairing", cp, m, "1");
    vehl_io_write_array(f, "/coexist", "abs_wJ", cw, m, "1");
    vehl_io_write_array(f, "/coexist", "F_lo", c0, m, "1");
    vehl_io_write_array(f, "/coexist", "F_hi", c1, m, "1");
  }
  vehl_io_attr_double(f, "/", "N", (double)N, "1");
  vehl_result_free(r);
  vehl_workspace_free(w);
  return vehl_io_close(f, 1) ? 1 : 0;
}
