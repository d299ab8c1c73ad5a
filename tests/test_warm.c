/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_warm.c: warm starts on a fine grid (vehl_warm.c) give the cold solve's answers

On 1024 arcs a cold solve keeps its coarser sequencing levels for the Newton-Krylov
preconditioner; a warm solve keeps them too (re-planned for the new point), starts from a secant
predictor and reuses a body's operator whose inputs did not change. Each warm point is checked
against an independent cold solve of the same point (same discrete problem: eps, h_min, p_max
to 1e-9 relative, residual <= tol), for the HS pair (only the rigid journal's speed changes: the
bearing's viscoelastic operator is reused; the warm solves must have taken Newton-Krylov steps, a
structural check: GMRES iterations counted, no timing) and for the SH pair (the soft journal's
operator changes with its speed; its warm starts are far off, |F| ~ 1e3, and end in the cold
solve: the same answers either way). The plan's reuse of operators: a workspace planned for one
point and then another holds the film operator of a workspace planned for the second only, bit for
bit, when the viscoelastic body's speed changed (rebuilt) and when it did not (reused).
*/
#include "check.h"
#include "vehl.h"
#include "vehl_solver_impl.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

static void plan_reuse(vehl_pairing pair, const char *name)
{
  const size_t N = 256;
  vehl_params p1 = vehl_params_paper(pair, 2.2e-3, 0.2, -1.0, N);
  vehl_params p2 = vehl_params_paper(pair, 2.2e-3, 0.2, -1.5, N);
  vehl_workspace *a = vehl_workspace_alloc(N), *b = vehl_workspace_alloc(N);
  int st = vehl_ws_plan(a, &p1, NULL) | vehl_ws_plan(a, &p2, NULL) | vehl_ws_plan(b, &p2, NULL);
  char lab[160];
  snprintf(lab, sizeof lab, "plan reuse %s: planned twice = planned once for the second point "
           "(film operator, bit for bit)", name);
  check_true(lab, st == 0 && memcmp(a->Mext, b->Mext, 2 * N * sizeof(double)) == 0,
             "status %d", st);
  vehl_workspace_free(a);
  vehl_workspace_free(b);
}

static void warm_sweep(vehl_pairing pair, const char *name, const double *wJ, size_t np)
{
  const size_t N = 1024;
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_workspace *w = vehl_workspace_alloc(N), *c = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N), *rc = vehl_result_alloc(N);
  char lab[256];
  size_t kry = 0;
  for (size_t k = 0; k < np; k++) {
    vehl_params p = vehl_params_paper(pair, 2.2e-3, 0.2, wJ[k], N);
    const size_t k0 = vehl_solver_krylov_iterations(w);
    int st = k ? vehl_solve_warm(w, &p, &o, r) : vehl_solve(w, &p, &o, r);
    if (k) kry += vehl_solver_krylov_iterations(w) - k0;
    int sc = vehl_solve(c, &p, &o, rc);
    snprintf(lab, sizeof lab, "warm %s N = 1024, w_J = %g: %s and cold solves converge", name,
             wJ[k], k ? "warm" : "first");
    check_true(lab, st == 0 && sc == 0 && r->stats.residual <= o.tol, "status %d, cold %d, "
               "residual %.2e", st, sc, r->stats.residual);
    if (st || sc) continue;
    const double q[3] = {r->eps, r->h_min, r->p_max}, qc[3] = {rc->eps, rc->h_min, rc->p_max};
    const char *qn[3] = {"eps", "h_min", "p_max"};
    for (int j = 0; j < 3; j++) {
      snprintf(lab, sizeof lab, "warm %s N = 1024, w_J = %g: %s vs the cold solve", name, wJ[k],
               qn[j]);
      check_close(lab, q[j], qc[j], 1e-9, 0, "same discrete problem, independent cold solve");
    }
  }
  snprintf(lab, sizeof lab, "warm %s N = 1024: the warm solves took Newton-Krylov steps", name);
  check_true(lab, kry > 0, "%zu GMRES iterations", kry);
  vehl_result_free(r);
  vehl_result_free(rc);
  vehl_workspace_free(w);
  vehl_workspace_free(c);
}

void test_warm(void)
{
  /* examples/hs-sweep.ini's points from w_J = -0.68 on (log steps of 40^(1/11)) */
  double wJ[5];
  for (int k = 0; k < 5; k++) wJ[k] = -0.25 * pow(40.0, (k + 3) / 11.0);
  warm_sweep(VEHL_PAIR_HS, "HS", wJ, 5);
  warm_sweep(VEHL_PAIR_SH, "SH", wJ, 3);
  plan_reuse(VEHL_PAIR_HS, "HS (bearing reused)");
  plan_reuse(VEHL_PAIR_SH, "SH (journal rebuilt)");
}
