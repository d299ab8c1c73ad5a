/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# Fig. 9 (beyond the paper, issue 15): a polymer liner of finite thickness bonded in a steel housing

The paper's bearing is a circular hole in an infinite viscoelastic plane. A real bearing is a
polymer liner of thickness t bonded in a rigid housing (vehl_liner_g: Michell per mode, u = 0 at
r = R_B + t): its n = 0 and n = 1 modes are physical (no length-unit convention is left), and
for a thin incompressible liner the compliance falls like n^2 (t/R_B)^3, so the bearing becomes
far stiffer than the holed space.

HS at the Fig. 3 point (F = 2.2e-3, w_B = 0.2, w_J = -0.4, the paper's solid as the liner):
(top) h/c and p/E_0 for the thicknesses `thicknesses` (t/R_B; 0 = the holed space);
(middle) h_min/c, p_max/E_0, chi_B, chi_vB against t/R_B (`sweep_from` to `sweep_to`,
`sweep_points` log-spaced), the holed space as a horizontal line; (bottom) the Fig. 3 quantities
for the pairings `table_pairings`, holed space against the liner t/R_B = `table_thickness`.
Each solve is adaptive to the relative error `target` (vehl_solve_adaptive: the first grid
resolves the layer, N >= 2 pi R_B / t); N and the estimate are stored per solution and per sweep
point. A fixed N on the command line overrides the adaptive choice.

Usage: fig9 fig9.ini OUT.h5 [N]
*/
#include "vehl.h"
#include "vehl_figini.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXT 8
#define MAXS 64

/* The solves so far: a case asked again (the sweep's first thickness is a profile's, the table's
   HS rows are the holed-space and t_tab profiles) is the same deterministic solve, so its result
   is taken from here (measured: 3 of 21 solves, t/R_B = 0.005 the dearest). */
#define MAXC (MAXT + MAXS + 8)
static struct { vehl_params par; vehl_result *r; vehl_adapt_info info; int st; } cache[MAXC];
static size_t ncache;

/* vehl_solve_target, or the result of the same case solved before; the result belongs to the
   cache (freed by cache_free) */
static int solve_cached(const vehl_params *par, const vehl_solver_opts *opt, size_t Nfix,
                        double target, vehl_result **r, vehl_adapt_info *info)
{
  for (size_t k = 0; k < ncache; k++)
    if (memcmp(&cache[k].par, par, sizeof *par) == 0) {
      *r = cache[k].r;
      *info = cache[k].info;
      return cache[k].st;
    }
  *r = NULL;
  if (ncache == MAXC) { fprintf(stderr, "fig9: more than %d solves\n", MAXC); return VEHL_ENOMEM; }
  int st = vehl_solve_target(par, opt, Nfix, target, r, info);
  cache[ncache].par = *par;
  cache[ncache].r = *r;
  cache[ncache].info = *info;
  cache[ncache].st = st;
  ncache++;
  return st;
}

static void cache_free(void)
{
  for (size_t k = 0; k < ncache; k++) vehl_result_free(cache[k].r);
  ncache = 0;
}

/* solve par (its bearing a liner of thickness tR R_B, 0: holed space) to the target; write the
   solution into group g with the grid's provenance */
static int solve_write(vehl_file *f, const char *g, vehl_params par, double tR, size_t Nfix,
                       double target, const vehl_solver_opts *opt, const vehl_result **out)
{
  par.liner_thickness = tR * par.R_B;
  if (Nfix) par.N = Nfix;
  vehl_result *r = NULL;
  vehl_adapt_info info;
  int st = solve_cached(&par, opt, Nfix, target, &r, &info);
  if (st) {
    fprintf(stderr, "fig9 %s (t/R_B = %g): %s (status %d)\n", g, tR, vehl_last_error(), st);
    return st;
  }
  par.N = info.N;
  st = vehl_io_write_solution(f, g, &par, r);
  if (!st) st = vehl_io_attr_double(f, g, "t_over_R_B", tR, "1");
  if (!st && !Nfix) {
    vehl_io_attr_double(f, g, "target_rtol", target, "1");
    vehl_io_attr_double(f, g, "estimated_rel_error", info.est_error, "1");
    vehl_io_attr_double(f, g, "N_chosen", (double)info.N, "1");
  }
  if (out) *out = r;
  return st;
}

int main(int argc, char **argv)
{
  if (argc < 3) { fprintf(stderr, "usage: fig9 fig9.ini OUT.h5 [N]\n"); return 2; }
  vehl_run run;
  vehl_figini *ini = vehl_figini_read(
      "fig9", argv[1],
      "target thicknesses sweep_from sweep_to sweep_points table_thickness table_pairings", &run);
  if (!ini) return 2;
  double TARGET, th[MAXT], s_from, s_to, s_pts, t_tab;
  char pname[4][32];
  size_t nth, npair;
  if (vehl_figini_num(ini, "target", &TARGET) ||
      vehl_figini_list(ini, "thicknesses", th, NULL, MAXT, &nth) ||
      vehl_figini_num(ini, "sweep_from", &s_from) || vehl_figini_num(ini, "sweep_to", &s_to) ||
      vehl_figini_num(ini, "sweep_points", &s_pts) ||
      vehl_figini_num(ini, "table_thickness", &t_tab) ||
      vehl_figini_list(ini, "table_pairings", NULL, pname, 4, &npair))
    return 2;
  vehl_figini_free(ini);
  if (!(s_pts >= 2 && s_pts <= MAXS && s_pts == floor(s_pts)) || !(s_from > 0) || !(s_to > s_from)) {
    fprintf(stderr, "fig9: %s: sweep_points must be an integer in [2, %d], 0 < sweep_from < "
            "sweep_to\n", argv[1], MAXS);
    return 2;
  }
  for (size_t k = 0; k < nth; k++)
    if (!(th[k] >= 0)) { fprintf(stderr, "fig9: %s: thicknesses must be >= 0 (0: holed space)\n", argv[1]); return 2; }
  for (size_t k = 0; k < npair; k++)
    if (strcmp(pname[k], "HS") && strcmp(pname[k], "SS")) {
      fprintf(stderr, "fig9: %s: table_pairings: '%s' must be HS or SS (the bearing is the liner)\n",
              argv[1], pname[k]);
      return 2;
    }
  if (run.par.bearing.kind == VEHL_RIGID || run.par.journal.kind != VEHL_RIGID) {
    fprintf(stderr, "fig9: %s: the figure's case is HS: [bearing] soft, [journal] rigid (SS in the "
            "table uses the bearing's solid for the journal)\n", argv[1]);
    return 2;
  }
  const size_t Nfix = argc > 3 ? (size_t)atol(argv[3]) : 0;
  const vehl_params base = run.par;
  const double E0 = run.E_ref;
  vehl_solver_opts opt = run.opt;
  vehl_run_free(&run);

  vehl_file *f = vehl_io_create(argv[2], "fig9");
  if (!f) { fprintf(stderr, "fig9: %s\n", vehl_last_error()); return 1; }
  int st = 0;
  char g[64];
  /* profiles */
  for (size_t k = 0; k < nth && !st; k++) {
    snprintf(g, sizeof g, "/profile%zu", k + 1);
    const vehl_result *r = NULL;
    st = solve_write(f, g, base, th[k], Nfix, TARGET, &opt, &r);
    if (st) break;
    printf("fig9 profile t/R_B = %-6g: h_min/c = %.5f p_max/E0 = %.5e chi_B = %.5e chi_vB = %.4e "
           "eps = %.4f N = %zu\n", th[k], r->h_min / base.c, r->p_max / E0, r->chi_B, r->chi_vB,
           r->eps, r->N);
  }
  if (!st) st = vehl_io_attr_double(f, "/", "profiles", (double)nth, "1");
  /* sweep in t/R_B, log-spaced; a point that stops is stored with its status and NaN values */
  const size_t ns = (size_t)s_pts;
  double x[MAXS], hm[MAXS], pm[MAXS], cb[MAXS], cv[MAXS], cv1[MAXS], ep[MAXS], Ns[MAXS];
  int sts[MAXS];
  for (size_t i = 0; i < ns && !st; i++) {
    x[i] = s_from * pow(s_to / s_from, (double)i / (double)(ns - 1));
    vehl_params par = base;
    par.liner_thickness = x[i] * par.R_B;
    vehl_result *r = NULL;
    vehl_adapt_info info;
    sts[i] = solve_cached(&par, &opt, Nfix, TARGET, &r, &info);
    if (sts[i] == 0) {
      hm[i] = r->h_min; pm[i] = r->p_max; cb[i] = r->chi_B; cv[i] = r->chi_vB;
      cv1[i] = r->chi_vB_no_n1; ep[i] = r->eps; Ns[i] = (double)info.N;
    } else {
      hm[i] = pm[i] = cb[i] = cv[i] = cv1[i] = ep[i] = Ns[i] = NAN;
    }
    fprintf(stderr, "fig9 sweep %zu/%zu t/R_B = %.4g status %d N = %g\n", i + 1, ns, x[i], sts[i], Ns[i]);
  }
  if (!st) st = vehl_io_attr_string(f, "/sweep", "x_is", "t/R_B, the liner's thickness over the bore radius");
  if (!st) st = vehl_io_attr_double(f, "/sweep", "c", base.c, "m");
  if (!st) {
    const struct { const char *n; const double *v; const char *u; } col[] = {
        {"x", x, "1"}, {"h_min", hm, "m"}, {"p_max", pm, "Pa"},
        {"chi_B", cb, "1"}, {"chi_vB", cv, "1"}, {"chi_vB_no_n1", cv1, "1"}, {"eps", ep, "1"},
        {"N", Ns, "1"}};
    for (size_t k = 0; k < sizeof col / sizeof *col && !st; k++)
      st = vehl_io_write_array(f, "/sweep", col[k].n, col[k].v, ns, col[k].u);
    if (!st) st = vehl_io_write_int_array(f, "/sweep", "status", sts, ns);
  }
  /* the table: Fig. 3 quantities, holed space vs the liner */
  if (!st) {
    printf("\n| pairing | bearing | eps | attitude [deg] | h_min/c | p_max/E0 | theta_pmax [deg] | "
           "chi_B | chi_J | chi_vB | chi_vB w/o n=1 | chi_vJ | N |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  }
  for (size_t k = 0; k < npair && !st; k++)
    for (int liner = 0; liner < 2 && !st; liner++) {
      vehl_params par = base;
      if (!strcmp(pname[k], "SS")) par.journal = par.bearing;
      snprintf(g, sizeof g, "/table_%s_%s", pname[k], liner ? "liner" : "holed");
      const vehl_result *r = NULL;
      st = solve_write(f, g, par, liner ? t_tab : 0, Nfix, TARGET, &opt, &r);
      if (st) break;
      char lab[32];
      snprintf(lab, sizeof lab, liner ? "liner t/R_B = %g" : "holed space", t_tab);
      printf("| %s | %s | %.4f | %.2f | %.5f | %.4e | %.1f | %.4e | %.4e | %.3e | %.3e | %.3e | %zu |\n",
             pname[k], lab, r->eps, r->attitude * 180 / M_PI, r->h_min / base.c, r->p_max / E0,
             r->theta_p_max * 180 / M_PI, r->chi_B, r->chi_J, r->chi_vB, r->chi_vB_no_n1, r->chi_vJ,
             r->N);
    }
  if (!st) st = vehl_io_attr_double(f, "/", "table_thickness", t_tab, "1");
  if (!st) st = vehl_io_attr_double(f, "/", "E0", E0, "Pa");
  if (st) fprintf(stderr, "fig9: %s (status %d)\n", vehl_last_error(), st);
  int cs = vehl_io_close(f, st == 0);
  cache_free();
  return st || cs ? 1 : 0;
}
