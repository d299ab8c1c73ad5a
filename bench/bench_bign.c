/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# bench_bign.c: the cold solve of the Fig. 3 HS point on large grids (issue 12)

The grow_run loop of bench/bench.c (vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N), a
fresh workspace, vehl_solve, Newton-Krylov on), one solve per process (so the peak RSS is that
N's); fit t ~ N^a over the lines of the loop below. Not built by the Makefile (a measuring tool
of issue 12):

    cc -O2 -D_GNU_SOURCE -I. -Isrc -I/usr/include/hdf5/serial bench/bench_bign.c build/libvehl.a \
       $(pkg-config --libs gsl fftw3 hdf5 lapacke) -lopenblas -lhdf5_hl -lm -o build/bench_bign
    for k in 10 11 12 13 14 15 16 17 18 19 20; do build/bench_bign $((1 << k)); done

Arguments: N [verbose]. Output: one line, N, status, wall time [s], CPU time [s], Newton
iterations (all levels), GMRES iterations (top grid), eps, h_min [m], p_max [Pa], residual, peak
RSS [MB]. Timings are benchmarks (noisy on a shared machine: compare CPU times, interleaved).
*/
#include "vehl.h"
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <time.h>

void openblas_set_num_threads(int);

static double now(int clk)
{
  struct timespec t;
  clock_gettime(clk, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
  if (argc < 2) { fprintf(stderr, "usage: bench_bign N [verbose]\n"); return 2; }
  openblas_set_num_threads(1);
  const size_t N = (size_t)atol(argv[1]);
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  if (!w || !r) { fprintf(stderr, "bench_bign: %s\n", vehl_last_error()); return 1; }
  vehl_solver_opts o = vehl_solver_opts_default();
  o.verbose = argc > 2 ? atoi(argv[2]) : 0;
  vehl_solver_krylov(w, 1);
  const double t0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
  const int st = vehl_solve(w, &p, &o, r);
  const double t = now(CLOCK_MONOTONIC) - t0, c = now(CLOCK_PROCESS_CPUTIME_ID) - c0;
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  printf("N %zu status %d wall %.3f cpu %.3f newton %zu gmres %zu eps %.15g h_min %.15g "
         "p_max %.15g residual %.3e rss %.0f MB\n", N, st, t, c, r->stats.iterations,
         vehl_solver_krylov_iterations(w), r->eps, r->h_min, r->p_max, r->stats.residual,
         (double)ru.ru_maxrss / 1024.0);
  vehl_result_free(r);
  vehl_workspace_free(w);
  return st ? 1 : 0;
}
