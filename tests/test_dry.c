/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_dry.c: dry frictionless pin in hole (HS, SS, SH) against the closed form

data/reference/pin_in_hole.csv: load Pt = P/(E_c dR) against the contact half-angle a (closed
form, nu = 1/2), and the peak pressure q0 = p_max R/(E_c dR) (independent Chebyshev solution).
The dry mode uses the same compliance operators as the lubricated solve. c/R_B = 1e-4 keeps the
linearised geometry of the reference.
*/
#include "check.h"
#include "refdata.h"
#include "vehl.h"
#include <cblas.h>
#include <math.h>
#include <stdio.h>

static double Pt_closed(double a, double lam)
{
  double b = tan(0.5 * a), b2 = b * b;
  return M_PI * b2 * (1 + b2) / (1 - (1 - lam) * (2 * b2 * b2 + log(1 + b2)));
}

typedef struct { double a, q0; int status; size_t N; } dry_out;

dry_out dry_point(int pairing, double Pt, size_t N)
{
  /* pairing 0: HS (rigid journal, elastic bearing), 1: SS, 2: SH */
  vehl_params p = vehl_params_default();
  const double E = 2.385e6, nu = 0.5;
  p.mode = VEHL_MODE_DRY;
  p.R_B = 0.1;
  p.c = 1e-5;
  p.N = N;
  p.bearing = pairing == 2 ? vehl_material_rigid() : vehl_material_elastic(E, nu);
  p.journal = pairing == 0 ? vehl_material_rigid() : vehl_material_elastic(E, nu);
  double Ec = pairing == 1 ? E / (2 * (1 - nu * nu)) : E / (1 - nu * nu);
  p.W = Pt * Ec * p.c;
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  dry_out out = {0, 0, 0, N};
  out.status = vehl_solve(w, &p, &o, r);
  out.a = r->contact_half_angle;
  out.q0 = r->p_max * p.R_B / (Ec * p.c);
  vehl_result_free(r);
  vehl_workspace_free(w);
  return out;
}

void test_dry(void)
{
  refdata t;
  if (refdata_load(&t, refdata_path("pin_in_hole.csv"))) {
    check_true("pin_in_hole reference", 0, "cannot read");
    return;
  }
  const char *cols[3][2] = {{"Pt_lam0", "q0_lam0"}, {"Pt_lam05", "q0_lam05"}, {"Pt_lam1", "q0_lam1"}};
  const char *nm[3] = {"HS", "SS", "SH"};
  const double lam[3] = {0, 0.5, 1};
  char name[160];
  for (int pr = 0; pr < 3; pr++)
    for (size_t k = 0; k < t.nrow; k++) {
      double a_deg = refdata_get(&t, k, "a_deg");
      if (a_deg < 10) continue;
      double Pt = refdata_get(&t, k, cols[pr][0]);
      size_t N = 4096;
      dry_out o = dry_point(pr, Pt, N);
      snprintf(name, sizeof name, "dry %s a=%2.0f deg: status", nm[pr], a_deg);
      check_true(name, o.status == 0, "%s", vehl_strerror(o.status));
      snprintf(name, sizeof name, "dry %s a=%2.0f deg: load at the contact angle found (%.4f deg)",
               nm[pr], a_deg, o.a * 180 / M_PI);
      check_close(name, Pt, Pt_closed(o.a, lam[pr]), 1e-3, 0, "closed form, pin_in_hole.csv");
      snprintf(name, sizeof name, "dry %s a=%2.0f deg: peak pressure q0", nm[pr], a_deg);
      check_close(name, o.q0, refdata_get(&t, k, cols[pr][1]), 1e-2, 0,
                  "independent Chebyshev solution, pin_in_hole.csv");
    }
  /* the answer must not depend on the BLAS thread count (round-off): at SS, a = 20 deg, N = 4096
     the arc at the contact edge or one inside became the smallest gap by round-off, and the
     validity check's parabola through the edge's kink (-4.4e-6 c) refused the 1-thread answer */
  for (size_t k = 0; k < t.nrow; k++) {
    if (fabs(refdata_get(&t, k, "a_deg") - 20) > 1e-9) continue;
    const int nt = openblas_get_num_threads();
    dry_out o[2];
    for (int j = 0; j < 2; j++) {
      openblas_set_num_threads(j + 1);
      o[j] = dry_point(1, refdata_get(&t, k, cols[1][0]), 4096);
    }
    openblas_set_num_threads(nt);
    check_true("dry SS a=20 deg: converged with 1 and with 2 BLAS threads",
               o[0].status == 0 && o[1].status == 0, "status %d (1 thread), %d (2 threads)",
               o[0].status, o[1].status);
    check_close("dry SS a=20 deg: contact angle, 1 vs 2 BLAS threads", o[0].a, o[1].a, 1e-9, 0,
                "the same discrete problem (round-off)");
  }
  refdata_free(&t);
}
