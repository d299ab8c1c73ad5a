/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_dyncache.c: the dynamics' kept setup (vehl_dynamics_krylov.c) gives the answers of a fresh one

The GMRES setup of a steady state (stencil rows, the coarse LU's correction, FFT plans) is kept in
the workspace and rebuilt when a fingerprint of the steady state changes; a frequency sweep starts
each GMRES from the solution extrapolated from the previous frequencies. Neither may change an
answer beyond the solver tolerance. (Measured: with the fingerprint forced constant the answers
still agree, the GMRES stopping test being the true residual's: a stale setup would cost
iterations, not accuracy.) Provenance: independent solves (a fresh workspace per
frequency / per steady state); tolerance 1e-8 of max |Z| (GMRES stops at a true relative residual
of 1e-11; the steady states at tol 1e-12).
*/
#include "check.h"
#include "vehl.h"
#include "vehl_dynamics.h"
#include <complex.h>
#include <math.h>
#include <stdio.h>

static double zmax(const double complex Z[4])
{
  double m = 0;
  for (int k = 0; k < 4; k++) m = fmax(m, cabs(Z[k]));
  return m;
}
static double zdiff(const double complex a[4], const double complex b[4])
{
  double m = 0;
  for (int k = 0; k < 4; k++) m = fmax(m, cabs(a[k] - b[k]));
  return m;
}

/* the impedance at Omega on a fresh workspace solved at F */
static int fresh_impedance(vehl_pairing pr, double F, size_t N, double Omega, double complex Z[4])
{
  vehl_solver_opts o = vehl_solver_opts_default();
  o.tol = 1e-12;
  vehl_params p = vehl_params_paper(pr, F, 0.2, -0.4, N);
  vehl_workspace *w = vehl_workspace_alloc(N);
  int st = vehl_solve(w, &p, &o, NULL);
  if (!st) st = vehl_dynamics_impedance(w, Omega, Z);
  vehl_workspace_free(w);
  return st;
}

void test_dyncache(void)
{
  vehl_solver_opts o = vehl_solver_opts_default();
  o.tol = 1e-12;
  const size_t Ns[2] = {512, 1024}; /* the dense LU path and the two-grid GMRES path */
  char name[200];
  for (int k = 0; k < 2; k++) {
    const size_t N = Ns[k];
    vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
    const double wJ = fabs(p.omega_J);
    vehl_workspace *w = vehl_workspace_alloc(N);
    int st = vehl_solve(w, &p, &o, NULL);
    check_true("dyncache: steady state", st == 0, "N = %zu, status %d", N, st);
    if (st) { vehl_workspace_free(w); continue; }
    /* 1. a sweep (extrapolated GMRES starts, kept setup) against single fresh frequencies */
    enum { NF = 5 };
    double Om[NF];
    vehl_coefficients c[NF];
    for (int j = 0; j < NF; j++) Om[j] = (0.5 + 0.25 * j) * wJ;
    st = vehl_dynamics_coefficients(w, Om, NF, c);
    check_true("dyncache: sweep computed", st == 0, "N = %zu, status %d", N, st);
    double worst = 0, scale = 0;
    for (int j = 0; j < NF && !st; j++) {
      double complex Zs[4], Zf[4];
      for (int q = 0; q < 4; q++) Zs[q] = c[j].K[q] + I * Om[j] * c[j].C[q];
      int sf = fresh_impedance(VEHL_PAIR_HS, 2.2e-3, N, Om[j], Zf);
      if (sf) { worst = INFINITY; break; }
      worst = fmax(worst, zdiff(Zs, Zf));
      scale = fmax(scale, zmax(Zf));
    }
    snprintf(name, sizeof name, "dyncache N = %zu: a 5-frequency sweep equals fresh single-frequency "
             "solves (max |dZ| / max |Z|)", N);
    check_close(name, scale > 0 ? worst / scale : INFINITY, 0, 0, 1e-8,
                "independent solves, fresh workspaces");
    /* 2. a new steady state on the same workspace (another load): the kept setup is rebuilt */
    double complex Z1[4], Z2[4], Zf[4];
    st = vehl_dynamics_impedance(w, wJ, Z1); /* fills the setup for the first state */
    vehl_params p2 = vehl_params_paper(VEHL_PAIR_HS, 3.0e-3, 0.2, -0.4, N);
    if (!st) st = vehl_solve_warm(w, &p2, &o, NULL);
    if (!st) st = vehl_dynamics_impedance(w, wJ, Z2);
    int sf = fresh_impedance(VEHL_PAIR_HS, 3.0e-3, N, wJ, Zf);
    snprintf(name, sizeof name, "dyncache N = %zu: after a re-solve at another load (F 2.2e-3 -> "
             "3e-3) the impedance equals a fresh workspace's (max |dZ| / max |Z|)", N);
    check_close(name, st || sf ? INFINITY : zdiff(Z2, Zf) / zmax(Zf), 0, 0, 1e-8,
                "independent solve, fresh workspace");
    snprintf(name, sizeof name, "dyncache N = %zu: the two loads' impedances differ by far more than "
             "the tolerance (the comparison is not vacuous)", N);
    check_true(name, !st && zdiff(Z1, Z2) > 1e-3 * zmax(Zf), "max |Z1 - Z2| / max |Z| = %.3g",
               st ? NAN : zdiff(Z1, Z2) / zmax(Zf));
    vehl_workspace_free(w);
  }
}
