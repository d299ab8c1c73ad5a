/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Fig. 8: dynamic stiffness and damping K(Omega), C(Omega) of HS, SH, SS and the rigid bearing

At the Fig. 3 operating point (F = 2.2e-3, w_B = 0.2, w_J = -0.4, the soft solid S), for each
pairing the converged steady state is perturbed by a small motion of the journal centre
delta_e e^{i Omega t} and the film force responds by delta_F = -(K + i Omega C) delta_e
(vehl_dynamics.h; paper/MODEL.md s. 8: Reynolds with its squeeze term, each body's compliance at
the frequency its material sees, n omega_b + Omega, the cavitation boundary held). The
coefficients are stored in SI per unit length and dimensionless, K c / W and C c omega / W with
omega = |omega_J|, against Omega / omega_J. HH (both bodies rigid) at the same load W is the
rigid-bearing reference: its C does not depend on Omega.

Every parameter is in figures/fig8.ini. Usage: fig8 fig8.ini OUT.h5
*/
#include "vehl.h"
#include "vehl_figini.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
  if (argc < 3) { fprintf(stderr, "usage: fig8 fig8.ini OUT.h5\n"); return 2; }
  vehl_run run;
  vehl_figini *ini = vehl_figini_read("fig8", argv[1], "pairings ratio_from ratio_to points", &run);
  if (!ini) return 2;
  char pname[4][32];
  size_t npair;
  double r0, r1, np;
  if (vehl_figini_list(ini, "pairings", NULL, pname, 4, &npair) ||
      vehl_figini_num(ini, "ratio_from", &r0) || vehl_figini_num(ini, "ratio_to", &r1) ||
      vehl_figini_num(ini, "points", &np))
    return 2;
  vehl_figini_free(ini);
  if (!(np >= 2 && np <= 1000 && np == floor(np))) {
    fprintf(stderr, "fig8: %s: points = %g: an integer in [2, 1000]\n", argv[1], np);
    return 2;
  }
  for (size_t k = 0; k < npair; k++)
    if (strlen(pname[k]) != 2 || !strchr("HS", pname[k][0]) || !strchr("HS", pname[k][1])) {
      fprintf(stderr, "fig8: %s: pairings: '%s' must be HH, HS, SH or SS\n", argv[1], pname[k]);
      return 2;
    }
  const size_t n = (size_t)np;
  const double wJ = run.par.omega_J, om = fabs(wJ);
  double *ratio = malloc(n * sizeof *ratio), *Om = malloc(n * sizeof *Om), *v = malloc(n * sizeof *v);
  vehl_coefficients *c = malloc(n * sizeof *c);
  if (!ratio || !Om || !v || !c) { fprintf(stderr, "fig8: out of memory\n"); return 1; }
  for (size_t i = 0; i < n; i++) {
    ratio[i] = r0 + (r1 - r0) * (double)i / (double)(n - 1);
    Om[i] = ratio[i] * wJ;
  }
  vehl_file *f = vehl_io_create(argv[2], "fig8");
  if (!f) { fprintf(stderr, "fig8: %s\n", vehl_last_error()); return 1; }
  static const char *kn[4] = {"kxx", "kxy", "kyx", "kyy"}, *cn[4] = {"cxx", "cxy", "cyx", "cyy"};
  int st = 0;
  for (size_t k = 0; k < npair && !st; k++) {
    vehl_params par = run.par; /* W = F E_0 R_B for every pairing, HH included */
    if (pname[k][0] == 'H') par.journal = vehl_material_rigid();
    if (pname[k][1] == 'H') par.bearing = vehl_material_rigid();
    vehl_workspace *w = vehl_workspace_alloc(par.N);
    vehl_result *r = vehl_result_alloc(par.N);
    st = w && r ? vehl_solve(w, &par, &run.opt, r) : VEHL_ENOMEM;
    if (!st) st = vehl_dynamics_coefficients(w, Om, n, c);
    /* the grid error by halving (vehl_dynamics_halving, as vehl's [dynamics] error_estimate):
       the largest over the frequencies, for K and C (an estimate, not a bound: the error is
       first order and oscillates with N, paper/MODEL.md s. 8) */
    double eK = 0, eC = 0;
    if (!st) {
      double *ek = malloc(n * sizeof *ek), *ec = malloc(n * sizeof *ec);
      st = ek && ec ? vehl_dynamics_halving(&par, &run.opt, 0, Om, n, c, ek, ec) : VEHL_ENOMEM;
      for (size_t i = 0; i < n && !st; i++) { eK = fmax(eK, ek[i]); eC = fmax(eC, ec[i]); }
      free(ek); free(ec);
    }
    char g[40];
    snprintf(g, sizeof g, "/%.2s", pname[k]);
    if (!st) st = vehl_io_write_solution(f, g, &par, r);
    if (!st) {
      char gd[64];
      snprintf(gd, sizeof gd, "%s/dynamics", g);
      st |= vehl_io_write_array(f, gd, "ratio", ratio, n, "1");
      st |= vehl_io_write_array(f, gd, "frequency", Om, n, "rad/s");
      for (int j = 0; j < 4 && !st; j++) {
        char nm[16];
        for (size_t i = 0; i < n; i++) v[i] = c[i].K[j];
        st |= vehl_io_write_array(f, gd, kn[j], v, n, "N/m^2");
        for (size_t i = 0; i < n; i++) v[i] = c[i].K[j] * par.c / par.W;
        snprintf(nm, sizeof nm, "%s_nd", kn[j]);
        st |= vehl_io_write_array(f, gd, nm, v, n, "1");
        for (size_t i = 0; i < n; i++) v[i] = c[i].C[j];
        st |= vehl_io_write_array(f, gd, cn[j], v, n, "N s/m^2");
        for (size_t i = 0; i < n; i++) v[i] = c[i].C[j] * par.c * om / par.W;
        snprintf(nm, sizeof nm, "%s_nd", cn[j]);
        st |= vehl_io_write_array(f, gd, nm, v, n, "1");
      }
      st |= vehl_io_attr_double(f, gd, "omega", om, "rad/s");
      st |= vehl_io_attr_double(f, gd, "err_K_max", eK, "1");
      st |= vehl_io_attr_double(f, gd, "err_C_max", eC, "1");
      st |= vehl_io_attr_string(f, gd, "error_estimate",
                                "err_K_max, err_C_max: the largest over the frequencies of max_ab "
                                "|Z_ab(N) - Z_ab(N/2)| / max_ab |Z_ab(N)| for K and C, the state "
                                "and coefficients solved again on N/2 arcs (an estimate)");
      /* K and C are even in Omega (a real system): the largest odd part, a check */
      double odd = 0, big = 0;
      for (size_t i = 0; i < n; i++)
        for (int j = 0; j < 4; j++) {
          const vehl_coefficients *m = &c[n - 1 - i];
          if (fabs(ratio[i] + ratio[n - 1 - i]) > 1e-12) continue;
          odd = fmax(odd, fmax(fabs(c[i].K[j] - m->K[j]) * par.c / par.W,
                               fabs(c[i].C[j] - m->C[j]) * par.c * om / par.W));
          big = fmax(big, fabs(c[i].K[j]) * par.c / par.W);
        }
      size_t i1 = 0; /* the synchronous frequency (ratio nearest 1) */
      for (size_t i = 0; i < n; i++) if (fabs(ratio[i] - 1) < fabs(ratio[i1] - 1)) i1 = i;
      const double sK = par.c / par.W, sC = par.c * om / par.W;
      printf("fig8 %s: eps = %.4f, N = %zu; at Omega/omega_J = %g: K c/W = [%.4g %.4g; %.4g %.4g], "
             "C c omega/W = [%.4g %.4g; %.4g %.4g]; odd part of K, C %.1e (of %.3g); grid "
             "error (N vs N/2, largest over Omega) K %.1e, C %.1e\n", g + 1,
             r->eps, par.N, ratio[i1], c[i1].K[0] * sK, c[i1].K[1] * sK, c[i1].K[2] * sK,
             c[i1].K[3] * sK, c[i1].C[0] * sC, c[i1].C[1] * sC, c[i1].C[2] * sC, c[i1].C[3] * sC,
             odd, big, eK, eC);
    }
    vehl_result_free(r);
    vehl_workspace_free(w);
  }
  if (!st) {
    char list[160] = "";
    for (size_t k = 0; k < npair; k++)
      snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", k ? " " : "", pname[k]);
    st |= vehl_io_attr_string(f, "/", "pairings", list);
    st |= vehl_io_attr_double(f, "/", "E0", run.E_ref, "Pa");
  }
  if (st) fprintf(stderr, "fig8: %s (status %d)\n", vehl_last_error(), st);
  int cs = vehl_io_close(f, st == 0);
  free(ratio); free(Om); free(v); free(c);
  vehl_run_free(&run);
  return st || cs ? 1 : 0;
}
