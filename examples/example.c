/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# example.c: using the installed vehl library

The paper's HS case (rigid journal, viscoelastic bearing) at F = 2.2e-3, w_B = 0.2,
w_J = -0.4, solved once and summarised. Build against an installed vehl:

    cc -std=c11 $(pkg-config --cflags vehl) example.c $(pkg-config --libs vehl) -o example
    ./example [N]
*/
#include <vehl/vehl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
  const size_t N = argc > 1 ? (size_t)atol(argv[1]) : 256;
  vehl_params par = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
  vehl_solver_opts opt = vehl_solver_opts_default();
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  if (!w || !r) { fprintf(stderr, "example: %s\n", vehl_last_error()); return 1; }
  int st = vehl_solve(w, &par, &opt, r);   /* a status, never exit(): 0 is a result */
  if (st) fprintf(stderr, "example: %s (status %d)\n", vehl_strerror(st), st);
  else
    printf("eps = %.10g\nattitude = %.6g deg\nh_min/c = %.6g\nchi_vB = %.6g\n", r->eps,
           r->attitude * 180 / acos(-1.0), r->h_min / par.c, r->chi_vB);
  vehl_result_free(r);
  vehl_workspace_free(w);
  return st ? 1 : 0;
}
