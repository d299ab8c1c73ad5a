/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_methods.c: the paper's method (baseline) against the Newton solver, and grid sequencing

Both solve the same discrete problem to the same stopping test, so they must agree to that
tolerance (HS and the elastic Fig. 2 case at N = 128, SS at N = 256 with the baseline's grid
sequencing); bad safeguard bounds are refused; the grid-sequenced Newton (coarse-to-fine start)
must agree with the plain continuation.
*/
#include "check.h"
#include "vehl.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

static double maxrel(const double *a, const double *b, size_t n)
{
  double m = 0, s = 0;
  for (size_t i = 0; i < n; i++) { m = fmax(m, fabs(a[i] - b[i])); s = fmax(s, fabs(b[i])); }
  return m / s;
}

static void test_sweep_points(void)
{
  /* vehl_sweep_run_points: a sweep in the dimensionless load F (any parameter per point) */
  const size_t N = 256;
  vehl_params pts[2] = {vehl_params_paper(VEHL_PAIR_HS, 1e-3, 0.2, -1.0, N),
                        vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -1.0, N)};
  const double F[2] = {1e-3, 2.2e-3};
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_sweep *s = vehl_sweep_alloc(2);
  vehl_solver_opts o = vehl_solver_opts_default();
  int nf = vehl_sweep_run_points(w, pts, F, 2, &o, s, NULL, NULL);
  vehl_solve(w, &pts[1], &o, r);
  check_true("sweep over parameter sets (load F): both points converge", nf == 0, "%d failed", nf);
  check_close("sweep point F = 2.2e-3 (warm) equals the cold solve: eps", s->q[VEHL_Q_EPS][1], r->eps, 1e-9, 0,
              "same discrete problem");
  pts[1].bearing.nu = 0.6;
  vehl_clear_error();
  nf = vehl_sweep_run_points(w, pts, F, 2, &o, s, NULL, NULL);
  check_true("sweep with a bad point: refused before any solve, naming the point and parameter",
             nf == VEHL_EINVAL && strstr(vehl_last_error(), "sweep point 1") &&
             strstr(vehl_last_error(), "nu"), "status %d: %s", nf, vehl_last_error());
  vehl_sweep_free(s);
  vehl_result_free(r);
  vehl_workspace_free(w);
}

void test_methods(void)
{
  test_sweep_points();
  const size_t N = 128;
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *a = vehl_result_alloc(N), *b = vehl_result_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_baseline_opts bo = vehl_baseline_opts_default();
  /* HS at the paper's point: both converge */
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
  int s1 = vehl_solve(w, &p, &o, a);
  int s2 = vehl_baseline_solve(w, &p, &o, &bo, b);
  check_true("HS N=128: Newton and the paper's fixed point both converge", s1 == 0 && s2 == 0,
             "statuses %d, %d; %zu Newton vs %zu fixed-point iterations", s1, s2,
             a->stats.iterations, b->stats.iterations);
  if (s1 == 0 && s2 == 0) {
    check_close("baseline vs Newton: pressure (rel. max)", maxrel(b->p, a->p, N), 0, 0, 1e-7,
                "same discrete problem, residual <= 1e-10");
    check_close("baseline vs Newton: eccentricity", b->eps, a->eps, 1e-9, 0, "same discrete problem");
    check_close("baseline vs Newton: chi_vB", b->chi_vB, a->chi_vB, 1e-7, 0, "same discrete problem");
    check_true("baseline's stopping test is the Newton solver's", b->stats.residual <= o.tol,
               "residual %.2e <= %.1e", b->stats.residual, o.tol);
  }
  /* elastic EHL (Fig. 2 case): with the safeguarded Irons-Tuck factor the paper's method converges
     to the Newton solution (the unbounded factor stalled here) */
  p = vehl_params_paper(VEHL_PAIR_EHL, 2.2e-3, 0.2, -0.4, N);
  s1 = vehl_solve(w, &p, &o, a);
  s2 = vehl_baseline_solve(w, &p, &o, &bo, b);
  check_true("Fig. 2 N=128: Newton and the paper's fixed point both converge", s1 == 0 && s2 == 0,
             "statuses %d, %d: %s", s1, s2, vehl_last_error());
  if (s1 == 0 && s2 == 0) {
    check_close("Fig. 2 baseline vs Newton: pressure (rel. max)", maxrel(b->p, a->p, N), 0, 0, 1e-7,
                "same discrete problem, residual <= 1e-10");
    check_close("Fig. 2 baseline vs Newton: Hersey number (the load reached is the target)",
                b->hersey, a->hersey, 1e-13, 0, "same load: the continuation is clipped to W");
  }
  /* the baseline at N = 256 runs the grid sequencing (from N = 128) and agrees as well */
  {
    const size_t M = 256;
    vehl_workspace *ws = vehl_workspace_alloc(M);
    vehl_result *ra = vehl_result_alloc(M), *rb = vehl_result_alloc(M);
    vehl_params q = vehl_params_paper(VEHL_PAIR_SS, 2.2e-3, 0.2, -0.4, M);
    s1 = vehl_solve(ws, &q, &o, ra);
    s2 = vehl_baseline_solve(ws, &q, &o, &bo, rb);
    check_true("SS N=256 (baseline sequenced from 128): both converge", s1 == 0 && s2 == 0,
               "statuses %d, %d", s1, s2);
    if (s1 == 0 && s2 == 0)
      check_close("SS N=256 baseline vs Newton: pressure (rel. max)", maxrel(rb->p, ra->p, M), 0, 0,
                  1e-7, "same discrete problem, residual <= 1e-10");
    vehl_result_free(ra); vehl_result_free(rb);
    vehl_workspace_free(ws);
  }
  /* bad safeguard bounds are refused, naming them */
  bo.omega_min = 0;
  vehl_clear_error();
  s2 = vehl_baseline_solve(w, &p, &o, &bo, b);
  check_true("baseline: omega_min = 0 refused with a message naming it",
             s2 == VEHL_EINVAL && strstr(vehl_last_error(), "omega_min"), "status %d: %s", s2,
             vehl_last_error());
  bo = vehl_baseline_opts_default();
  /* any N: for N with a prime factor above 7 the FFT product is a zero-padded linear convolution;
     it must equal the dense circulant product with the operator's first column */
  {
    const size_t P = 1021; /* prime */
    vehl_params q = vehl_params_paper(VEHL_PAIR_SS, 2.2e-3, 0.2, -0.4, P);
    vehl_operator *op = vehl_operator_alloc(P);
    double x[1021], u[1021], m = 0, sc = 0;
    vehl_operator_build(op, VEHL_KERNEL_BEARING, &q.bearing, q.R_B, q.omega_B, 1.0);
    for (size_t i = 0; i < P; i++) x[i] = sin(3.0 * (double)i) + 0.1 * (double)i / (double)P;
    vehl_operator_apply(op, x, u);
    const double *col = vehl_operator_column(op);
    for (size_t i = 0; i < P; i++) {
      double v = 0;
      for (size_t j = 0; j < P; j++) v += col[(i + P - j) % P] * x[j];
      m = fmax(m, fabs(v - u[i]));
      sc = fmax(sc, fabs(v));
    }
    check_close("N = 1021 (prime): padded FFT product = dense circulant product (rel. max)", m / sc,
                0, 0, 1e-13, "the same circulant, O(N^2) sum; round-off");
    vehl_operator_free(op);
    /* and the solver on a prime grid (sequenced 1021 -> 511 -> 256 -> 128, Newton-Krylov at the
       top) agrees with the dense Newton there */
    vehl_workspace *wk = vehl_workspace_alloc(P), *wd = vehl_workspace_alloc(P);
    vehl_result *rk = vehl_result_alloc(P), *rd = vehl_result_alloc(P);
    vehl_solver_krylov(wd, 0);
    q = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, P);
    s1 = vehl_solve(wk, &q, &o, rk);
    s2 = vehl_solve(wd, &q, &o, rd);
    check_true("HS N=1021 (prime): Newton-Krylov and dense Newton both converge",
               s1 == 0 && s2 == 0 && vehl_solver_krylov_iterations(wk) > 0, "statuses %d, %d; %zu GMRES",
               s1, s2, vehl_solver_krylov_iterations(wk));
    if (s1 == 0 && s2 == 0)
      check_close("HS N=1021: Newton-Krylov vs dense Newton, pressure (rel. max)", maxrel(rk->p, rd->p, P),
                  0, 0, 1e-8, "same discrete problem, residual <= 1e-10");
    vehl_result_free(rk); vehl_result_free(rd);
    vehl_workspace_free(wk); vehl_workspace_free(wd);
  }
  /* grid sequencing against the plain continuation, N = 512 */
  const size_t M = 512;
  vehl_workspace *w1 = vehl_workspace_alloc(M), *w2 = vehl_workspace_alloc(M);
  vehl_result *c1 = vehl_result_alloc(M), *c2 = vehl_result_alloc(M);
  vehl_solver_sequencing(w2, 0);
  p = vehl_params_paper(VEHL_PAIR_SS, 2.2e-3, 0.2, -0.4, M);
  s1 = vehl_solve(w1, &p, &o, c1);
  s2 = vehl_solve(w2, &p, &o, c2);
  check_true("SS N=512: sequenced and plain continuation both converge", s1 == 0 && s2 == 0,
             "statuses %d, %d; %zu vs %zu iterations", s1, s2, c1->stats.iterations,
             c2->stats.iterations);
  check_close("grid sequencing vs continuation: pressure (rel. max)", maxrel(c1->p, c2->p, M), 0,
              0, 1e-8, "same discrete problem, residual <= 1e-10");
  vehl_result_free(c1); vehl_result_free(c2);
  vehl_workspace_free(w1); vehl_workspace_free(w2);
  /* the fast path (Newton-Krylov with the two-grid preconditioner) against the dense Newton */
  const size_t L = 2048;
  w1 = vehl_workspace_alloc(L);
  w2 = vehl_workspace_alloc(L);
  c1 = vehl_result_alloc(L);
  c2 = vehl_result_alloc(L);
  vehl_solver_krylov(w2, 0);
  const vehl_pairing prs[2] = {VEHL_PAIR_HS, VEHL_PAIR_SS};
  for (int k = 0; k < 2; k++) {
    p = vehl_params_paper(prs[k], 2.2e-3, 0.2, -0.4, L);
    s1 = vehl_solve(w1, &p, &o, c1);
    s2 = vehl_solve(w2, &p, &o, c2);
    char name[128];
    snprintf(name, sizeof name, "%s N=2048: Newton-Krylov (FFT) and dense Newton both converge", k ? "SS" : "HS");
    check_true(name, s1 == 0 && s2 == 0 && vehl_solver_krylov_iterations(w1) > 0 &&
               vehl_solver_krylov_iterations(w2) == 0, "statuses %d, %d; %zu GMRES iterations",
               s1, s2, vehl_solver_krylov_iterations(w1));
    snprintf(name, sizeof name, "%s N=2048: Newton-Krylov vs dense Newton, pressure (rel. max)", k ? "SS" : "HS");
    check_close(name, maxrel(c1->p, c2->p, L), 0, 0, 1e-8, "same discrete problem, residual <= 1e-10");
    snprintf(name, sizeof name, "%s N=2048: Newton-Krylov vs dense Newton, chi_B", k ? "SS" : "HS");
    check_close(name, c1->chi_B, c2->chi_B, 1e-8, 0, "same discrete problem");
  }
  vehl_result_free(c1); vehl_result_free(c2);
  vehl_workspace_free(w1); vehl_workspace_free(w2);
  vehl_result_free(a); vehl_result_free(b);
  vehl_workspace_free(w);
}
