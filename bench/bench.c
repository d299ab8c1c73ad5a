/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# bench: the Newton solver against the paper's method, side by side in one process

Both methods solve the same discrete problem (same N, same start, load continuation and grid
sequencing, same stopping test: scaled residual <= 1e-10); the paper's method is
vehl_baseline_solve (dense quadrature matrices of Eqs. 12-13, Reynolds at a given film, Aitken /
Irons-Tuck fixed point with the factor bounded to [1e-3, 1], damped Broyden load balance).
Errors are against the Richardson limit of each quantity (eps, h_min, p_max, chi_B, chi_J) from
Newton at N = 2048, 4096, 8192; the error of a solve is the largest relative error.

1. The paper's four points at N = 128 ... 1024: time (median of repeats), iterations, error, both.
2. Equal accuracy: for target errors 1e-2, 1e-3, 1e-4, each method's time at its own cheapest N
   (candidates N = 128 2^(k/4); a grid qualifies when it and every finer candidate meet the
   target; Newton timed at every candidate, the baseline at the two smallest qualifying grids).
3. The targets of issue 12: one cold point at N = 1024, a warm sweep point (HS sweep of
   examples/hs-sweep.ini, 12 points), the Fig. 6 sweep with both methods.
4. Newton's cost against N (Fig. 3 HS) from 1024 to NMAX (default 2^20), each power of two next
   to an odd N (2^k + 1) and a prime below 2^k (both up to 2^17), the dense reduced Newton alongside up to 4096, the
   peak memory, and the fitted cost exponent. Progress on stderr.
Timings are wall-clock (CLOCK_MONOTONIC), single thread (OpenBLAS set to one thread), medians of
repeats; benchmarks, printed and stored, never asserted.

Usage: bench OUT.h5 [NMAX [SECTIONS]]   (SECTIONS: the digits of the parts to run, default 1234;
1 runs 2 too)
*/
#include "vehl.h"
#include <cblas.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#include <time.h>

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmpd(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}
static double median(double *v, int n)
{
  qsort(v, (size_t)n, sizeof *v, cmpd);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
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

/* one timed solve by method (0 Newton, 1 baseline), median of `repeat`; quantities in q, the
   pressure in pout (may be NULL) */
typedef struct { int status; double time; size_t its; double q[NQ]; } outcome;
static outcome run(int method, vehl_params p, int repeat, double *pout)
{
  outcome o = {0};
  vehl_workspace *w = vehl_workspace_alloc(p.N);
  vehl_result *r = vehl_result_alloc(p.N);
  vehl_solver_opts so = vehl_solver_opts_default();
  vehl_baseline_opts b = vehl_baseline_opts_default();
  double t[16];
  for (int k = 0; k < repeat; k++) {
    double t0 = now();
    o.status = method ? vehl_baseline_solve(w, &p, &so, &b, r) : vehl_solve(w, &p, &so, r);
    t[k] = now() - t0;
  }
  o.time = median(t, repeat);
  o.its = r->stats.iterations;
  if (o.status == 0) {
    quant(r, p.c, o.q);
    if (pout) memcpy(pout, r->p, p.N * sizeof(double));
  }
  vehl_result_free(r);
  vehl_workspace_free(w);
  return o;
}

static const char *cname[4] = {"fig2", "fig3_HS", "fig3_SH", "fig3_SS"};
static const vehl_pairing cpair[4] = {VEHL_PAIR_EHL, VEHL_PAIR_HS, VEHL_PAIR_SH, VEHL_PAIR_SS};
static vehl_params paper_point(int c, size_t N)
{
  return vehl_params_paper(cpair[c], 2.2e-3, 0.2, -0.4, N);
}

/* Richardson limit of each quantity from Newton at N, 2N, 4N (observed order) */
static int richardson(int c, size_t N, double lim[NQ])
{
  double q[3][NQ];
  for (int k = 0; k < 3; k++) {
    outcome o = run(0, paper_point(c, N << k), 1, NULL);
    if (o.status) return o.status;
    memcpy(q[k], o.q, sizeof q[k]);
  }
  for (int j = 0; j < NQ; j++) {
    double d1 = q[1][j] - q[0][j], d2 = q[2][j] - q[1][j];
    double r = d1 != 0 && d2 / d1 > 0 && d2 / d1 < 1 ? d1 / d2 : 4.0; /* 2^order */
    lim[j] = q[2][j] + d2 / (r - 1);
  }
  return 0;
}

#define NCAND 21
typedef struct { int n; double N[32], time[32], error[32]; } seeds;
static void equal_accuracy(vehl_file *f, const double lim[4][NQ], const seeds *sd)
{
  const double targets[3] = {1e-2, 1e-3, 1e-4};
  printf("\n# equal accuracy: each method's time at its own cheapest N for a target error against\n"
         "# the Richardson limit (candidates N = 128 2^(k/4); a grid qualifies when it and every\n"
         "# finer candidate meet the target; Newton median of 3 at every candidate, re-timed next to\n"
         "# the paper's method, which runs at the two smallest qualifying grids)\n");
  printf("%-8s %7s | %6s %10s %9s | %6s %10s %9s | %8s\n", "case", "target", "N", "newton s",
         "error", "N", "paper s", "error", "ratio");
  for (int c = 0; c < 4; c++) {
    size_t Nc[NCAND];
    double tn[NCAND], en[NCAND], tpw[32], epw[32], Npw[32];
    int npw = sd[c].n;
    memcpy(Npw, sd[c].N, sizeof Npw);
    memcpy(tpw, sd[c].time, sizeof tpw);
    memcpy(epw, sd[c].error, sizeof epw);
    for (int k = 0; k < NCAND; k++) {
      Nc[k] = (size_t)(2 * lround(64 * pow(2.0, k / 4.0)));
      outcome o = run(0, paper_point(c, Nc[k]), 3, NULL);
      tn[k] = o.time;
      en[k] = o.status ? INFINITY : relerr(o.q, lim[c]);
      fprintf(stderr, "bench: equal accuracy %s N = %zu: Newton %.4f s, error %.2e\n", cname[c],
              Nc[k], tn[k], en[k]);
    }
    double T[3], NN[3], TN[3], NP[3], TP[3], EP[3];
    for (int t = 0; t < 3; t++) {
      int k0 = NCAND; /* smallest qualifying candidate */
      for (int k = NCAND - 1; k >= 0 && en[k] <= targets[t]; k--) k0 = k;
      T[t] = targets[t];
      NN[t] = NP[t] = TN[t] = TP[t] = EP[t] = NAN;
      if (k0 == NCAND) {
        printf("%-8s %7.0e | target not reached on the candidates (N <= %zu)\n", cname[c],
               targets[t], Nc[NCAND - 1]);
        continue;
      }
      int kb = k0;
      for (int k = k0; k < NCAND; k++) if (tn[k] < tn[kb]) kb = k;
      NN[t] = (double)Nc[kb];
      TN[t] = tn[kb];
      for (int k = k0; k < k0 + 2 && k < NCAND; k++) {
        fprintf(stderr, "bench: equal accuracy %s target %.0e: paper's method at N = %zu ...\n",
                cname[c], targets[t], Nc[k]);
        int seen = -1;
        for (int j = 0; j < npw; j++) if (Npw[j] == (double)Nc[k]) seen = j;
        if (seen < 0 && npw < 32) {
          outcome o = run(1, paper_point(c, Nc[k]), 1, NULL);
          Npw[npw] = (double)Nc[k];
          tpw[npw] = o.status ? NAN : o.time;
          epw[npw] = o.status ? NAN : relerr(o.q, lim[c]);
          seen = npw++;
        }
        if (isfinite(tpw[seen]) && epw[seen] <= targets[t] && !(TP[t] <= tpw[seen])) {
          TP[t] = tpw[seen];
          NP[t] = Npw[seen];
          EP[t] = epw[seen];
        }
      }
      /* Newton re-timed next to the baseline runs (the machine's load drifts) */
      tn[kb] = run(0, paper_point(c, Nc[kb]), 3, NULL).time;
      TN[t] = tn[kb];
      printf("%-8s %7.0e | %6.0f %10.4f %9.2e | %6.0f %10.4f %9.2e | %8.1f\n", cname[c], T[t],
             NN[t], TN[t], en[kb], NP[t], TP[t], EP[t], TP[t] / TN[t]);
    }
    char g[64];
    snprintf(g, sizeof g, "/equal_accuracy/%s", cname[c]);
    vehl_io_write_array(f, g, "target", T, 3, "1");
    vehl_io_write_array(f, g, "newton_N", NN, 3, "1");
    vehl_io_write_array(f, g, "newton_time", TN, 3, "s");
    vehl_io_write_array(f, g, "paper_N", NP, 3, "1");
    vehl_io_write_array(f, g, "paper_time", TP, 3, "s");
    vehl_io_write_array(f, g, "paper_error", EP, 3, "1");
    /* work-precision points: Newton at every candidate, the paper's method where it ran */
    double Nd[NCAND];
    for (int k = 0; k < NCAND; k++) Nd[k] = (double)Nc[k];
    snprintf(g, sizeof g, "/workprecision/%s/newton", cname[c]);
    vehl_io_write_array(f, g, "N", Nd, NCAND, "1");
    vehl_io_write_array(f, g, "time", tn, NCAND, "s");
    vehl_io_write_array(f, g, "error", en, NCAND, "1");
    for (int i = 1; i < npw; i++) /* the paper's runs in the order of N */
      for (int j = i; j > 0 && Npw[j - 1] > Npw[j]; j--) {
        double a = Npw[j]; Npw[j] = Npw[j - 1]; Npw[j - 1] = a;
        a = tpw[j]; tpw[j] = tpw[j - 1]; tpw[j - 1] = a;
        a = epw[j]; epw[j] = epw[j - 1]; epw[j - 1] = a;
      }
    snprintf(g, sizeof g, "/workprecision/%s/paper", cname[c]);
    vehl_io_write_array(f, g, "N", Npw, (size_t)npw, "1");
    vehl_io_write_array(f, g, "time", tpw, (size_t)npw, "s");
    vehl_io_write_array(f, g, "error", epw, (size_t)npw, "1");
  }
}

#define ODD_MAX 131072
static int is_prime(size_t n)
{
  if (n < 2) return 0;
  for (size_t d = 2; d * d <= n; d++) if (n % d == 0) return 0;
  return 1;
}

/* Newton cold solve of HS at N: median time of `repeat`, GMRES iterations, status */
static double grow_run_here(size_t N, int repeat, int krylov, size_t *its, size_t *gm, int *st)
{
  double t[8];
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
  for (int k = 0; k < repeat; k++) {
    vehl_workspace *w = vehl_workspace_alloc(N);
    vehl_result *r = vehl_result_alloc(N);
    vehl_solver_opts o = vehl_solver_opts_default();
    vehl_solver_krylov(w, krylov);
    double t0 = now();
    *st = w && r ? vehl_solve(w, &p, &o, r) : VEHL_ENOMEM;
    t[k] = now() - t0;
    *its = r ? r->stats.iterations : 0;
    *gm = w ? vehl_solver_krylov_iterations(w) : 0;
    vehl_result_free(r);
    vehl_workspace_free(w);
  }
  return median(t, repeat);
}

/* the same in a child process, so that its peak resident memory (MB, into *mb) is this solve's
   own and not the largest of the run so far */
static double grow_run(size_t N, int repeat, int krylov, size_t *its, size_t *gm, int *st,
                       double *mb)
{
  int fd[2];
  double out[4] = {NAN, 0, 0, VEHL_EFAILED};
  if (pipe(fd)) return NAN;
  fflush(NULL);
  pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    size_t a = 0, b = 0;
    int s = 0;
    out[0] = grow_run_here(N, repeat, krylov, &a, &b, &s);
    out[1] = (double)a; out[2] = (double)b; out[3] = s;
    ssize_t wr = write(fd[1], out, sizeof out);
    _exit(wr == (ssize_t)sizeof out ? 0 : 1);
  }
  close(fd[1]);
  ssize_t rd = pid > 0 ? read(fd[0], out, sizeof out) : -1;
  close(fd[0]);
  int wst = 0;
  struct rusage u = {0};
  if (pid > 0) wait4(pid, &wst, 0, &u);
  if (rd != (ssize_t)sizeof out) out[0] = NAN;
  *its = (size_t)out[1];
  *gm = (size_t)out[2];
  *st = (int)out[3];
  if (mb) *mb = u.ru_maxrss / 1024.0;
  return out[0];
}

int main(int argc, char **argv)
{
  setvbuf(stdout, NULL, _IOLBF, 0);
  openblas_set_num_threads(1);
  if (argc < 2) { fprintf(stderr, "usage: bench OUT.h5 [NMAX [SECTIONS]]\n"); return 2; }
  const char *sec = argc > 3 ? argv[3] : "1234"; /* which sections run (1 includes 2) */
  const size_t NMAX = argc > 2 ? (size_t)atol(argv[2]) : ((size_t)1 << 20);
  vehl_file *f = vehl_io_create(argv[1], "bench");
  if (!f) { fprintf(stderr, "bench: %s\n", vehl_last_error()); return 1; }
  printf("# bench, revision %s: Newton (vehl_solve) vs the paper's method (vehl_baseline_solve)\n",
         vehl_revision());
  printf("# both: the same N, start (rigid state, eps 0.8; 0.95 on a 64-arc floor level), final\n"
         "# stopping test (scaled residual <= 1e-10) and sweep predictor; each its best continuation,\n"
         "# sequencing and intermediate tolerance (Newton: tangent predictor, 128 -> N up to 1152,\n"
         "# Newton-Krylov from 256, the 128 level's continuation on 64 arcs to 0.71 W, 1e-6; the paper's\n"
         "# method: secant predictor, halving chain to 128, then 64, 1e-8), README.\n"
         "# The paper's method: dense Eq. 12-13\n"
         "# matrices, Irons-Tuck factor in [1e-3, 1], damped Broyden load balance. error = max relative\n"
         "# error of eps, h_min, p_max, chi_B, chi_J against the Richardson limit (Newton, N = 2048,\n"
         "# 4096, 8192); |dp| = max |p_paper - p_newton| / max p; medians of 5 (Newton), 3 (paper)\n");
  if (strchr(sec, '1')) {
  double lim[4][NQ];
  for (int c = 0; c < 4; c++)
    if (richardson(c, 2048, lim[c])) { fprintf(stderr, "bench: reference failed\n"); return 1; }
  /* 1. the paper's points at equal N */
  printf("%-8s %6s | %9s %6s %9s | %9s %6s %9s %-10s %8s | %7s\n", "case", "N", "newton s", "its",
         "error", "paper s", "its", "error", "paper", "|dp|", "ratio");
  const size_t Ns[] = {128, 256, 512, 1024};
  const size_t nN = sizeof Ns / sizeof *Ns;
  seeds sd[4];
  for (int c = 0; c < 4; c++) {
    double tn[8], tb[8], en[8], eb[8], itn[8], itb[8], stb[8], dp[8];
    sd[c].n = 0;
    for (size_t k = 0; k < nN; k++) {
      const size_t N = Ns[k];
      double *pa = malloc(N * sizeof(double)), *pb = malloc(N * sizeof(double));
      outcome a = run(0, paper_point(c, N), 5, pa);
      outcome b = run(1, paper_point(c, N), 3, pb);
      double m = 0, s = 0;
      for (size_t i = 0; i < N; i++) { m = fmax(m, fabs(pa[i] - pb[i])); s = fmax(s, fabs(pa[i])); }
      free(pa); free(pb);
      tn[k] = a.time; itn[k] = (double)a.its; en[k] = a.status ? NAN : relerr(a.q, lim[c]);
      tb[k] = b.time; itb[k] = (double)b.its; eb[k] = b.status ? NAN : relerr(b.q, lim[c]);
      stb[k] = b.status;
      dp[k] = a.status || b.status ? NAN : m / s;
      printf("%-8s %6zu | %9.4f %6.0f %9.2e | %9.4f %6.0f %9.2e %-10.10s %8.1e | %7.1f\n", cname[c], N,
             tn[k], itn[k], en[k], tb[k], itb[k], eb[k], b.status ? vehl_strerror(b.status) : "converged",
             dp[k], b.status || a.status ? NAN : tb[k] / tn[k]);
      sd[c].N[sd[c].n] = (double)N;
      sd[c].time[sd[c].n] = b.status ? NAN : tb[k];
      sd[c].error[sd[c].n++] = eb[k];
    }
    char g[64];
    snprintf(g, sizeof g, "/%s", cname[c]);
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
    vehl_io_write_array(f, g, "pressure_difference", dp, nN, "1");
    vehl_io_write_array(f, g, "richardson_limit", lim[c], NQ, "1");
  }
  /* 2. equal accuracy */
  equal_accuracy(f, lim, sd);
  }
  /* 3. the operating-point targets: a cold point at N = 1024; a warm sweep point */
  if (strchr(sec, '3')) {
  printf("\n# cold operating points, N = 1024 (Newton, scaled residual <= 1e-10; target <= 5 ms),\n"
         "# medians of 7, three ways: 'new point' = each solve at other speeds (w_B, w_J scaled by\n"
         "# 1 + 1e-6 k: both bodies' operators rebuilt) on one allocated workspace (FFTW plans made);\n"
         "# 'repeat' = the same point again (the plan keeps the operators); 'fresh' = a new workspace\n"
         "# each time (allocation and FFTW planning included)\n");
  for (int c = 0; c < 4; c++) {
    outcome a = run(0, paper_point(c, 1024), 7, NULL);
    double tn[7], tf[7];
    size_t itn = 0;
    int stn = 0;
    {
      vehl_workspace *w = vehl_workspace_alloc(1024);
      vehl_result *r = vehl_result_alloc(1024);
      vehl_solver_opts so = vehl_solver_opts_default();
      for (int k = 0; k < 8; k++) {
        vehl_params p = vehl_params_paper(cpair[c], 2.2e-3, 0.2 * (1 + 1e-6 * k),
                                          -0.4 * (1 + 1e-6 * k), 1024);
        double t0 = now();
        int st = vehl_solve(w, &p, &so, r);
        if (k) { tn[k - 1] = now() - t0; stn |= st; itn = r->stats.iterations; }
      }
      vehl_result_free(r);
      vehl_workspace_free(w);
    }
    for (int k = 0; k < 7; k++) {
      vehl_params p = paper_point(c, 1024);
      double t0 = now();
      vehl_workspace *w = vehl_workspace_alloc(1024);
      vehl_result *r = vehl_result_alloc(1024);
      vehl_solver_opts so = vehl_solver_opts_default();
      stn |= vehl_solve(w, &p, &so, r);
      vehl_result_free(r);
      vehl_workspace_free(w);
      tf[k] = now() - t0;
    }
    const double mn = median(tn, 7), mf = median(tf, 7);
    printf("cold %-8s: new point %6.2f ms, repeat %6.2f ms, fresh %6.2f ms; %3zu Newton iterations "
           "(all levels), status %d\n", cname[c], 1e3 * mn, 1e3 * a.time, 1e3 * mf, itn,
           a.status | stn);
    char g[64];
    snprintf(g, sizeof g, "/cold/%s", cname[c]);
    vehl_io_attr_double(f, g, "time", mn, "s");
    vehl_io_attr_double(f, g, "time_repeat", a.time, "s");
    vehl_io_attr_double(f, g, "time_fresh", mf, "s");
    vehl_io_attr_double(f, g, "iterations", (double)itn, "1");
  }
  {
    enum { NP = 12, REP = 5 };
    const size_t N = 1024;
    double wJ[NP], tw[REP], tp[REP * (NP - 1)];
    int fails = 0;
    for (int k = 0; k < NP; k++) wJ[k] = -0.25 * pow(40.0, k / (NP - 1.0));
    for (int rep = 0; rep < REP; rep++) {
      vehl_workspace *w = vehl_workspace_alloc(N);
      vehl_result *r = vehl_result_alloc(N);
      vehl_solver_opts o = vehl_solver_opts_default();
      double t0 = now();
      for (int k = 0; k < NP; k++) {
        vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, wJ[k], N);
        double t1 = now();
        fails += (k ? vehl_solve_warm(w, &p, &o, r) : vehl_solve(w, &p, &o, r)) != 0;
        if (k) tp[rep * (NP - 1) + k - 1] = now() - t1;
      }
      tw[rep] = now() - t0;
      vehl_result_free(r);
      vehl_workspace_free(w);
    }
    double tot = median(tw, REP), mw = median(tp, REP * (NP - 1)); /* every warm point of every
                                                                      repeat */
    printf("warm sweep (examples/hs-sweep.ini: HS, F = 2.2e-3, w_J -0.25 .. -10, 12 points, N = 1024):"
           "\n  %.1f ms the sweep (median of %d), %.2f ms a point on average, median warm point %.2f ms"
           " (of all %d, target <= 2 ms), %d failed\n", 1e3 * tot, REP, 1e3 * tot / NP, 1e3 * mw,
           REP * (NP - 1), fails);
    vehl_io_attr_double(f, "/warm_sweep", "time", tot, "s");
    vehl_io_attr_double(f, "/warm_sweep", "median_warm_point", mw, "s");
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
      b.warm = k > 0;
      fp += vehl_baseline_solve(w, &p, &o, &b, r) != 0;
    }
    tpap = now() - t0;
    printf("fig6 sweep F = 2.2e-3, %d points |w_J| 10 .. 0.5, N = %zu, both warm-started: Newton "
           "%.3f s (%d failed), paper %.3f s (%d failed), ratio %.1f\n", NP, N, tnew, fn, tpap, fp,
           tpap / tnew);
    vehl_io_attr_double(f, "/fig6_sweep", "newton_time", tnew, "s");
    vehl_io_attr_double(f, "/fig6_sweep", "paper_time", tpap, "s");
    vehl_io_attr_double(f, "/fig6_sweep", "newton_failed", fn, "1");
    vehl_io_attr_double(f, "/fig6_sweep", "paper_failed", fp, "1");
    vehl_result_free(r);
    vehl_workspace_free(w);
  }
  }
  /* 4. cost against N */
  if (strchr(sec, '4')) {
    double Nd[32], t[32], to[32], tq[32], Nq[32], td[32], its[32], gms[32], mem[32];
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    size_t n = 0, nf = 0;
    printf("\n# Newton cost against N (Fig. 3 HS, cold, grid sequencing from N = 128, Newton-Krylov with\n"
           "# the multigrid preconditioner from N = 256, inexact Newton; medians of 3 up to N = 16384,\n"
           "# then one run):\n"
           "# a power of two, an odd N (2^k + 1) and the largest prime below 2^k side by side (to 2^17); the dense\n"
           "# reduced Newton up to N = 4096; peak memory: the resident peak of the power-of-two solve's own\n"
           "# process (each row runs in a child); bytes per unknown = peak / N\n");
    printf("%8s | %9s %4s %5s | %9s %6s | %9s %8s %6s | %9s | %8s %7s\n", "N", "time s", "its",
           "GMRES", "2^k+1 s", "ratio", "prime s", "prime", "ratio", "dense s", "peak MB", "kB/arc");
    for (size_t N = 1024; N <= NMAX; N *= 2, n++) {
      const int rep = N <= 16384 ? 3 : 1;
      size_t it, gm, it2, gm2;
      int st, st2;
      fprintf(stderr, "bench: cost against N: N = %zu ...\n", N);
      t[n] = grow_run(N, rep, 1, &it, &gm, &st, &mem[n]);
      size_t P = N - 1;
      while (!is_prime(P)) P--;
      int st3 = 0;
      st2 = 0;
      to[n] = tq[n] = NAN;
      if (N <= ODD_MAX) { /* odd and prime N: up to ODD_MAX (the budget of the run) */
        to[n] = grow_run(N + 1, rep, 1, &it2, &gm2, &st2, NULL);
        tq[n] = grow_run(P, rep, 1, &it2, &gm2, &st3, NULL);
      }
      Nq[n] = (double)P;
      td[n] = NAN;
      if (N <= 4096) { int s4; td[n] = grow_run(N, rep, 0, &it2, &gm2, &s4, NULL); }
      Nd[n] = (double)N;
      its[n] = (double)it;
      gms[n] = (double)gm;
      printf("%8zu | %9.4f %4zu %5zu | %9.4f %6.2f | %9.4f %8zu %6.2f | %9.4f | %8.0f %7.2f%s\n", N,
             t[n], it, gm, to[n], to[n] / t[n], tq[n], P, tq[n] / t[n], td[n], mem[n],
             1024.0 * mem[n] / (double)N,
             st || st2 || st3 ? "  (a solve failed)" : "");
      double x = log(Nd[n]), y = log(t[n]);
      sx += x; sy += y; sxx += x * x; sxy += x * y; nf++;
    }
    double slope = nf > 1 ? (nf * sxy - sx * sy) / (nf * sxx - sx * sx) : NAN;
    printf("fitted cost exponent t ~ N^%.2f over N = 1024 .. %zu (N log N over that range: ~1.1)\n",
           slope, NMAX);
    vehl_io_write_array(f, "/growth", "N", Nd, n, "1");
    vehl_io_write_array(f, "/growth", "time", t, n, "s");
    vehl_io_write_array(f, "/growth", "odd_time", to, n, "s");
    vehl_io_write_array(f, "/growth", "prime_N", Nq, n, "1");
    vehl_io_write_array(f, "/growth", "prime_time", tq, n, "s");
    vehl_io_write_array(f, "/growth", "dense_time", td, n, "s");
    vehl_io_write_array(f, "/growth", "iterations", its, n, "1");
    vehl_io_write_array(f, "/growth", "gmres_iterations", gms, n, "1");
    vehl_io_write_array(f, "/growth", "peak_memory", mem, n, "MB");
    vehl_io_attr_double(f, "/growth", "exponent", slope, "1");
  }
  return vehl_io_close(f, 1) ? 1 : 0;
}
