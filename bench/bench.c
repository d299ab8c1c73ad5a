/*
# bench: the paper's method against the Newton solver, side by side in one process

Cases: Fig. 2 (elastic EHL), Fig. 3 HS, SH, SS, and the Fig. 6 sweep F = 2.2e-3 (|w_J| from 10
down to 0.5, warm-started point to point). For each case and N in {128 ... 1024} both methods
solve the same discrete problem to the same stopping test (scaled residual <= 1e-10), so the
time ratio at equal N is the ratio at equal accuracy; the error of each against a fine-grid
reference (Newton, N = 4096) is recorded for the work-precision chart. Then the cost of the
Newton solver against N = 128 ... NMAX (default 16384) with the fitted growth exponent.
Timings are wall-clock (CLOCK_MONOTONIC), best of REPEAT runs for the fast solver; they are
benchmarks, printed and stored, never asserted.

Usage: bench OUT.h5 [NMAX]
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
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

#define NQ 5
static void quant(const vehl_result *r, double c, double q[NQ])
{
  q[0] = r->eps; q[1] = r->h_min / c; q[2] = r->p_max; q[3] = r->chi_B; q[4] = r->chi_J;
}
static double relerr(const double a[NQ], const double ref[NQ])
{
  double m = 0;
  for (int j = 0; j < NQ; j++) m = fmax(m, fabs(a[j] - ref[j]) / fabs(ref[j]));
  return m;
}

typedef struct { const char *name; vehl_pairing pair; } bcase;

/* one solve by method (0 Newton, 1 baseline); returns status, time, iterations, quantities */
static int run(int method, vehl_params p, double *t, size_t *its, double q[NQ], int repeat)
{
  vehl_workspace *w = vehl_workspace_alloc(p.N);
  vehl_result *r = vehl_result_alloc(p.N);
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_baseline_opts b = vehl_baseline_opts_default();
  int st = 0;
  double best = INFINITY;
  for (int k = 0; k < (method ? 1 : repeat); k++) {
    double t0 = now();
    st = method ? vehl_baseline_solve(w, &p, &o, &b, r) : vehl_solve(w, &p, &o, r);
    best = fmin(best, now() - t0);
  }
  *t = best;
  *its = r->stats.iterations;
  if (st == 0) quant(r, p.c, q);
  vehl_result_free(r);
  vehl_workspace_free(w);
  return st;
}

int main(int argc, char **argv)
{
  setvbuf(stdout, NULL, _IOLBF, 0);
  if (argc < 2) { fprintf(stderr, "usage: bench OUT.h5 [NMAX]\n"); return 2; }
  const size_t NMAX = argc > 2 ? (size_t)atol(argv[2]) : 16384;
  const bcase cases[4] = {{"fig2", VEHL_PAIR_EHL}, {"fig3_HS", VEHL_PAIR_HS},
                          {"fig3_SH", VEHL_PAIR_SH}, {"fig3_SS", VEHL_PAIR_SS}};
  const size_t Ns[] = {128, 256, 512, 1024};
  const size_t nN = sizeof Ns / sizeof *Ns;
  vehl_file *f = vehl_io_create(argv[1], "bench");
  if (!f) { fprintf(stderr, "bench: %s\n", vehl_last_error()); return 1; }
  printf("# bench, revision %s: Newton (vehl_solve) vs the paper's method (vehl_baseline_solve)\n",
         vehl_revision());
  printf("# same N, same stopping test (scaled residual <= 1e-10); error = max relative error of\n"
         "# eps, h_min, p_max, chi_B, chi_J against Newton at N = 4096\n");
  printf("%-8s %6s | %9s %6s %9s | %9s %6s %9s %-28s | %8s\n", "case", "N", "newton s", "its",
         "error", "paper s", "its", "error", "paper status", "ratio");
  for (int c = 0; c < 4; c++) {
    vehl_params p = vehl_params_paper(cases[c].pair, 2.2e-3, 0.2, -0.4, 4096);
    double tref, qref[NQ];
    size_t iref;
    if (run(0, p, &tref, &iref, qref, 1)) { fprintf(stderr, "bench: reference failed\n"); return 1; }
    double tn[8], tb[8], en[8], eb[8], itn[8], itb[8], stb[8];
    for (size_t k = 0; k < nN; k++) {
      p.N = Ns[k];
      double q[NQ];
      size_t it;
      int s0 = run(0, p, &tn[k], &it, q, 3);
      itn[k] = (double)it;
      en[k] = s0 ? NAN : relerr(q, qref);
      int s1 = run(1, p, &tb[k], &it, q, 1);
      itb[k] = (double)it;
      stb[k] = s1;
      eb[k] = s1 ? NAN : relerr(q, qref);
      printf("%-8s %6zu | %9.4f %6.0f %9.2e | %9.4f %6.0f %9.2e %-28.28s | %8.1f\n", cases[c].name,
             Ns[k], tn[k], itn[k], en[k], tb[k], itb[k], eb[k], s1 ? vehl_strerror(s1) : "converged",
             s1 ? NAN : tb[k] / tn[k]);
    }
    char g[64];
    snprintf(g, sizeof g, "/%s", cases[c].name);
    double Nd[8];
    for (size_t k = 0; k < nN; k++) Nd[k] = (double)Ns[k];
    vehl_io_write_array(f, g, "N", Nd, nN, "1");
    vehl_io_write_array(f, g, "newton_time", tn, nN, "s");
    vehl_io_write_array(f, g, "newton_error", en, nN, "1");
    vehl_io_write_array(f, g, "newton_iterations", itn, nN, "1");
    vehl_io_write_array(f, g, "paper_time", tb, nN, "s");
    vehl_io_write_array(f, g, "paper_error", eb, nN, "1");
    vehl_io_write_array(f, g, "paper_iterations", itb, nN, "1");
    vehl_io_write_array(f, g, "paper_status", stb, nN, "1");
  }
  /* the Fig. 6 sweep, both methods warm-started point to point at N = 512 */
  {
    const size_t N = 512;
    enum { NP = 9 };
    double wJ[NP], tnew = 0, tpap = 0;
    for (int k = 0; k < NP; k++) wJ[k] = -10.0 * pow(20.0, -k / (NP - 1.0));
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    vehl_solver_opts o = vehl_solver_opts_default();
    int fn = 0, fp = 0;
    double t0 = now();
    for (int k = 0; k < NP; k++) {
      vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, wJ[k], N);
      fn += (k ? vehl_solve_warm(w, &p, &o, r) : vehl_solve(w, &p, &o, r)) != 0;
    }
    tnew = now() - t0;
    vehl_baseline_opts b = vehl_baseline_opts_default();
    t0 = now();
    for (int k = 0; k < NP; k++) {
      vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, wJ[k], N);
      b.warm = k > 0 && fp == 0;
      fp += vehl_baseline_solve(w, &p, &o, &b, r) != 0;
    }
    tpap = now() - t0;
    printf("fig6 sweep F = 2.2e-3, %d points |w_J| 10 .. 0.5, N = %zu: Newton %.3f s (%d failed), "
           "paper %.3f s (%d failed), ratio %.1f\n", NP, N, tnew, fn, tpap, fp, tpap / tnew);
    vehl_io_attr_double(f, "/fig6_sweep", "newton_time", tnew, "s");
    vehl_io_attr_double(f, "/fig6_sweep", "paper_time", tpap, "s");
    vehl_io_attr_double(f, "/fig6_sweep", "newton_failed", fn, "1");
    vehl_io_attr_double(f, "/fig6_sweep", "paper_failed", fp, "1");
    vehl_result_free(r);
    vehl_workspace_free(w);
  }
  /* cost of the Newton solver against N (HS, Fig. 3): the fast path (Newton-Krylov on
     N >= 1024) and the dense reduced Newton, side by side */
  {
    double Nd[16], t[16], td[16], its[16], sx = 0, sy = 0, sxx = 0, sxy = 0;
    size_t n = 0, nf = 0;
    printf("# Newton solver cost against N (Fig. 3 HS, grid sequencing from N = 128):\n"
           "# fast path (Newton-Krylov, FFT products, two-grid preconditioner) vs dense reduced LU\n");
    for (size_t N = 128; N <= NMAX; N *= 2, n++) {
      vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
      double best[2] = {INFINITY, INFINITY};
      size_t it = 0, gm = 0;
      int st = 0;
      for (int mode = 0; mode < 2; mode++)
        for (int k = 0; k < (N <= 2048 ? 3 : 1); k++) {
          vehl_workspace *w = vehl_workspace_alloc(N);
          vehl_result *r = vehl_result_alloc(N);
          vehl_solver_opts o = vehl_solver_opts_default();
          vehl_solver_krylov(w, mode == 0);
          double t0 = now();
          int s0 = vehl_solve(w, &p, &o, r);
          best[mode] = fmin(best[mode], now() - t0);
          if (mode == 0) { st = s0; it = r->stats.iterations; gm = vehl_solver_krylov_iterations(w); }
          vehl_result_free(r);
          vehl_workspace_free(w);
        }
      Nd[n] = (double)N;
      t[n] = best[0];
      td[n] = best[1];
      its[n] = (double)it;
      printf("N %6zu: fast %9.4f s (%3zu Newton its all levels, %4zu GMRES its), dense %9.4f s, "
             "dense/fast %6.1f, status %d\n", N, t[n], it, gm, td[n], td[n] / t[n], st);
      if (N >= 1024) { /* fit the growth on the large grids */
        double x = log(Nd[n]), y = log(t[n]);
        sx += x; sy += y; sxx += x * x; sxy += x * y; nf++;
      }
    }
    double slope = (nf * sxy - sx * sy) / (nf * sxx - sx * sx);
    printf("fitted growth exponent of the fast path t ~ N^%.2f over N = 1024 .. %zu "
           "(N log N over that range: ~1.1)\n", slope, NMAX);
    vehl_io_write_array(f, "/growth", "N", Nd, n, "1");
    vehl_io_write_array(f, "/growth", "time", t, n, "s");
    vehl_io_write_array(f, "/growth", "dense_time", td, n, "s");
    vehl_io_write_array(f, "/growth", "iterations", its, n, "1");
    vehl_io_attr_double(f, "/growth", "exponent", slope, "1");
  }
  return vehl_io_close(f, 1) ? 1 : 0;
}
