/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_adapt: the user asks for an accuracy, the package picks the model (issue 18, vehl_model.h)

Fast version (coarse targets, grids up to 2048) of `make bench-accuracy`:

- the a-priori Prony reduction: a term at the operating frequency is kept; a stationary body
  is exactly elastic with E0 (closed form); a fast term merges, and the sampled bound it reports
  is checked against every integer mode of the band (brute force);
- the accuracy-controlled solve at the paper's HS and SS points and at a soft bearing with a
  steel journal: every reported quantity within its target against the full model solved
  independently on N = 2048 to a residual of 1e-12 (its own error about 3e-4 of the quantity
  at most, convergence study, i.e. 3 % of the 1e-2 target), every estimate within its target,
  the steel journal treated as rigid, the machine-independent cost (N x iterations) falling as
  the target loosens;
- the cases built to break a simplification: a slow Prony term of 0.1 % whose merging moves
  h_min by more than the target is kept; a journal that deforms is not made rigid, and making
  it rigid would violate the target (both measured here);
- the algebraic control: the result against the same grid solved to 1e-12, within the
  estimated algebraic error;
- the model card in HDF5 (read back) and the command line's `--accuracy` (summary, bad values).
*/
#include "check.h"
#include "vehl.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#define NREF 2048

static int solve_fixed(vehl_params p, size_t N, double tol, double q[VEHL_MODEL_NQ])
{
  p.N = N;
  vehl_solver_opts o = vehl_solver_opts_default();
  o.tol = tol;
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  int st = vehl_solve(w, &p, &o, r);
  if (!st) vehl_model_quantities(r, q);
  vehl_result_free(r);
  vehl_workspace_free(w);
  return st;
}

/* every quantity within its target against ref; returns the largest error / target */
static int ref_N = NREF; /* the reference grid within_target names */
static double within_target(const char *name, const double q[VEHL_MODEL_NQ],
                            const double ref[VEHL_MODEL_NQ], const vehl_model_card *c)
{
  double e[VEHL_MODEL_NQ], worst = 0;
  vehl_model_rel_error(q, ref, e);
  for (int j = 0; j < VEHL_MODEL_NQ; j++) {
    char nm[128];
    snprintf(nm, sizeof nm, "%s: %s measured error / target", name, vehl_model_qname[j]);
    check_true(nm, e[j] <= c->target[j], "%.3g / %.3g = %.3f (estimate %.3g; reference: full "
               "model N = %d, tol 1e-12)", e[j], c->target[j], e[j] / c->target[j], c->err[j],
               ref_N);
    worst = fmax(worst, e[j] / c->target[j]);
  }
  return worst;
}

static vehl_material three_term(double slow_share)
{
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, 128);
  vehl_material m = p.bearing;
  const double Ct = m.C[0];
  m.nterms = 3;
  m.C[0] = 0.3 * Ct; m.tau[0] = 1e-8;
  m.C[1] = (0.7 - slow_share) * Ct; m.tau[1] = 1.0;
  m.C[2] = slow_share * Ct; m.tau[2] = 1e3;
  return m;
}

static void test_reduction(void)
{
  vehl_params hs = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, 128);
  vehl_material out;
  double ch;
  size_t nm, nd;
  /* the paper's solid at w_B = 0.2: its one term is at the operating frequency */
  vehl_model_reduce_material(&hs.bearing, hs.omega_B, 8192, 1e-2, &out, &ch, &nm, &nd);
  check_true("reduce: the term at the operating frequency is kept",
             out.kind == VEHL_VISCOELASTIC && out.nterms == 1 && nm + nd == 0,
             "kind %d, %zu term(s), merged %zu, dropped %zu", (int)out.kind, out.nterms, nm, nd);
  /* a stationary body sees every mode at s = 0: exactly elastic with the rubbery modulus */
  vehl_model_reduce_material(&hs.bearing, 0.0, 8192, 1e-12, &out, &ch, &nm, &nd);
  check_true("reduce: a stationary viscoelastic body is elastic", out.kind == VEHL_ELASTIC,
             "kind %d, change %.2g", (int)out.kind, ch);
  check_close("reduce: stationary body's modulus = E0", out.E_inf, 1e6, 1e-12, 0,
              "closed form E0 = 1/(1/E_inf + C), paper Eq. 3");
  /* three terms: the fast one (tau 1e-8 s) is elastic over the band and merges */
  vehl_material m3 = three_term(1e-3);
  const double budget = 2.5e-4, nmax = 8192, w = 0.2;
  vehl_model_reduce_material(&m3, w, nmax, budget, &out, &ch, &nm, &nd);
  check_true("reduce: 3 terms, the fast one merged, the others kept",
             out.nterms == 2 && nm == 1 && nd == 0 && fabs(out.tau[0] - 1) < 1e-12 &&
             fabs(out.tau[1] - 1e3) < 1e-9, "%zu term(s), merged %zu, dropped %zu, bound %.2g",
             out.nterms, nm, nd, ch);
  double worst = 0;
  for (long n = 0; n <= (long)nmax; n++) {
    double complex Jf = vehl_material_compliance(&m3, n, w);
    double complex Jr = vehl_material_compliance(&out, n, w);
    worst = fmax(worst, cabs(Jr - Jf) / cabs(Jf));
  }
  check_true("reduce: the sampled bound holds at every integer mode of the band",
             worst <= 1.01 * ch && ch <= budget,
             "brute force max |dJ|/|J| over n = 0..%g: %.4g, bound reported %.4g, budget %.2g",
             nmax, worst, ch, budget);
}

static void test_paper_points(void)
{
  const vehl_pairing pr[2] = {VEHL_PAIR_HS, VEHL_PAIR_SS};
  const char *nm[2] = {"HS", "SS"};
  for (int k = 0; k < 2; k++) {
    vehl_params p = vehl_params_paper(pr[k], 2.2e-3, 0.2, -0.4, 128);
    double ref[VEHL_MODEL_NQ];
    int sr = solve_fixed(p, NREF, 1e-12, ref);
    check_true("accuracy: reference solves", sr == 0, "%s N = %d: status %d", nm[k], NREF, sr);
    double work[2] = {0, 0};
    const double tg[2] = {1e-2, 1e-3};
    for (int t = 0; t < 2; t++) {
      vehl_accuracy a = vehl_accuracy_default();
      a.rtol = tg[t];
      a.Nmax = 2048;
      vehl_result *r = NULL;
      vehl_model_card c;
      int st = vehl_solve_accuracy(&p, NULL, &a, &r, &c);
      char name[64];
      snprintf(name, sizeof name, "accuracy %s %.0e", nm[k], tg[t]);
      check_true(name, st == 0 && c.met && r, "status %d, N = %zu, estimates within target: %d",
                 st, c.N, c.met);
      if (!r) continue;
      double q[VEHL_MODEL_NQ];
      vehl_model_quantities(r, q);
      if (!sr) within_target(name, q, ref, &c);
      work[t] = c.work;
      if (k == 0 && t == 0) { /* the algebraic control: same grid, tol 1e-12 */
        double qt[VEHL_MODEL_NQ], e[VEHL_MODEL_NQ];
        int s2 = solve_fixed(p, c.N, 1e-12, qt);
        vehl_model_rel_error(q, qt, e);
        int ok = s2 == 0;
        double wr = 0;
        for (int j = 0; j < VEHL_MODEL_NQ; j++) {
          if (!(e[j] <= c.err_alg[j] + 1e-11)) ok = 0;
          wr = fmax(wr, e[j]);
        }
        check_true("accuracy: algebraic error within its estimate", ok,
                   "largest difference to the same N solved to 1e-12: %.2g (estimates %.2g for "
                   "h_min; tolerance reached %.2g)", wr, c.err_alg[VEHL_MQ_H_MIN], c.tol);
        /* the card in HDF5, read back */
        char path[128];
        snprintf(path, sizeof path, "%s/vehl-adapt-%d.h5", getenv("TMPDIR") ? getenv("TMPDIR")
                 : "/tmp", (int)getpid());
        vehl_file *f = vehl_io_create(path, "test_adapt");
        p.N = c.N;
        int wst = f ? vehl_io_write_solution(f, "/solution", &p, r) : -1;
        if (!wst) wst = vehl_model_card_write(f, "/solution", &c);
        if (f) wst |= vehl_io_close(f, wst == 0);
        double vN = 0, vE = 0;
        vehl_h5 *h = wst ? NULL : vehl_h5_open(path);
        int rs = h ? vehl_h5_scalar(h, "/solution", "model_N", &vN) |
                     vehl_h5_scalar(h, "/solution", "model_error_h_min", &vE) : -1;
        char *kern = h ? vehl_h5_string(h, "/solution", "model_kernel") : NULL;
        check_true("accuracy: model card in HDF5", !wst && !rs && vN == (double)c.N &&
                   vE == c.err[VEHL_MQ_H_MIN] && kern && !strcmp(kern, "ring"),
                   "model_N %g (card %zu), model_error_h_min %.3g, kernel %s", vN, c.N, vE,
                   kern ? kern : "?");
        free(kern);
        vehl_h5_close(h);
        unlink(path);
      }
      vehl_result_free(r);
    }
    check_true("accuracy: the cost falls as the target loosens", work[0] > 0 &&
               work[0] < work[1], "%s: N x iterations %.3g at 1e-2, %.3g at 1e-3", nm[k],
               work[0], work[1]);
  }
}

static void test_rigid_and_keep(void)
{
  /* a soft bearing on a steel journal: the journal deforms by ~1e-5 of the film, rigid */
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, 128);
  p.journal = vehl_material_elastic(2.1e11, 0.3);
  double ref[VEHL_MODEL_NQ];
  int sr = solve_fixed(p, NREF, 1e-12, ref);
  vehl_accuracy a = vehl_accuracy_default();
  a.rtol = 1e-2;
  a.Nmax = 2048;
  vehl_result *r = NULL;
  vehl_model_card c;
  int st = vehl_solve_accuracy(&p, NULL, &a, &r, &c);
  check_true("rigid: steel journal treated as rigid", st == 0 && c.made_rigid[1] &&
             !c.made_rigid[0] && c.journal.kind == VEHL_RIGID,
             "status %d, journal made rigid %d (max|u_J|/h_min = %.2g), bearing %d", st,
             c.made_rigid[1], c.u_ratio[1], c.made_rigid[0]);
  if (r && !sr) {
    double q[VEHL_MODEL_NQ];
    vehl_model_quantities(r, q);
    within_target("rigid steel journal 1e-2", q, ref, &c);
  }
  vehl_result_free(r);
  r = NULL;

  /* a journal that does deform (E = 20 MPa): kept; rigid would break the target */
  p.journal = vehl_material_elastic(2e7, 0.5);
  st = vehl_solve_accuracy(&p, NULL, &a, &r, &c);
  check_true("keep: a deforming journal stays deformable", st == 0 && !c.made_rigid[1] &&
             c.journal.kind == VEHL_ELASTIC, "status %d, max|u_J|/h_min = %.3g", st, c.u_ratio[1]);
  vehl_result_free(r);
  r = NULL;
  double qd[VEHL_MODEL_NQ], qr[VEHL_MODEL_NQ], e[VEHL_MODEL_NQ];
  vehl_params pr = p;
  pr.journal = vehl_material_rigid();
  int s1 = solve_fixed(p, 128, 1e-12, qd), s2 = solve_fixed(pr, 128, 1e-12, qr);
  vehl_model_rel_error(qr, qd, e);
  check_true("keep: making that journal rigid would violate the target", !s1 && !s2 &&
             e[VEHL_MQ_H_MIN] > a.rtol, "h_min moves by %.3g (target %.0e) on N = 128",
             e[VEHL_MQ_H_MIN], a.rtol);

  /* three terms with a slow one of 0.1 % (tau 1e3 s): merging it passes the a-priori bound at
     the first budget (share 0.25 x 1e-2) but moves h_min by more than the target */
  p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, 128);
  p.bearing = three_term(1e-3);
  st = vehl_solve_accuracy(&p, NULL, &a, &r, &c);
  int slow_kept = 0;
  for (size_t k = 0; k < c.bearing.nterms; k++) slow_kept |= fabs(c.bearing.tau[k] - 1e3) < 1e-6;
  check_true("keep: the slow Prony term is kept, the fast one merged", st == 0 && slow_kept &&
             c.bearing.nterms == 2 && c.merged[0] == 1 && c.met,
             "status %d, %zu of 3 terms kept, merged %zu, model checks %zu", st,
             c.bearing.nterms, c.merged[0], c.model_checks);
  vehl_result_free(r);
  vehl_material merged;
  vehl_model_reduce_material(&p.bearing, p.omega_B, 0.5 * (double)a.Nmax, 0.25 * a.rtol, &merged,
                             NULL, NULL, NULL);
  pr = p;
  pr.bearing = merged;
  s1 = solve_fixed(p, 128, 1e-12, qd);
  s2 = solve_fixed(pr, 128, 1e-12, qr);
  vehl_model_rel_error(qr, qd, e);
  check_true("keep: merging the slow term would violate the target", !s1 && !s2 &&
             merged.nterms == 1 && e[VEHL_MQ_H_MIN] > a.rtol,
             "a-priori reduction to %zu term(s) moves h_min by %.3g (target %.0e) on N = 128",
             merged.nterms, e[VEHL_MQ_H_MIN], a.rtol);
}

static void test_input_and_cli(void)
{
  { /* JFO is solved densely up to VEHL_JFO_N_MAX arcs: the grids stop there, and a target not
       met by then is refused as that (audit, session 10: the doubling to N = 4096 returned
       "invalid argument", with no card); HS at the Fig. 3 point, h_min to 1e-4 needs more */
    vehl_params q = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, 128);
    q.cavitation = VEHL_CAV_JFO;
    vehl_accuracy a = vehl_accuracy_default();
    a.rtol = 1e-4;
    vehl_result *r = NULL;
    vehl_model_card c;
    int st = vehl_solve_accuracy(&q, NULL, &a, &r, &c);
    check_true("JFO, 1e-4: refused at N = 2048, the largest JFO grid, with its card",
               st == VEHL_EMAXITER && r && c.N == VEHL_JFO_N_MAX && !c.met &&
                   strstr(vehl_last_error(), "cavitation = jfo"),
               "status %d, N %zu, met %d: %s", st, c.N, c.met, vehl_last_error());
    vehl_result_free(r);
    vehl_clear_error();
  }

  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, 128);
  vehl_accuracy a = vehl_accuracy_default();
  a.rtol = 0;
  vehl_result *r = NULL;
  vehl_clear_error();
  int st = vehl_solve_accuracy(&p, NULL, &a, &r, NULL);
  check_true("accuracy: rtol = 0 refused", st == VEHL_EINVAL && strstr(vehl_last_error(),
             "accuracy = 0"), "status %d: %s", st, vehl_last_error());
  vehl_clear_error();
  const char *b = getenv("VEHL_BIN");
  char cmd[512], buf[8192];
  snprintf(cmd, sizeof cmd, "%s --accuracy=1e-2 2>&1", b && *b ? b : "build/vehl");
  FILE *f = popen(cmd, "r");
  size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
  buf[n] = '\0';
  int rc = f ? pclose(f) : -1;
  check_true("cli: --accuracy=1e-2 prints the model card", rc == 0 &&
             strstr(buf, "model.N = ") && strstr(buf, "model.met = yes") &&
             strstr(buf, "model.error.h_min = "), "exit %d", rc);
  snprintf(cmd, sizeof cmd, "%s --accuracy=0.7 2>&1", b && *b ? b : "build/vehl");
  f = popen(cmd, "r");
  n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
  buf[n] = '\0';
  rc = f ? pclose(f) : -1;
  check_true("cli: --accuracy=0.7 refused naming the key", WEXITSTATUS(rc) == 2 &&
             strstr(buf, "case.accuracy = 0.7"), "exit %d", WEXITSTATUS(rc));
  snprintf(cmd, sizeof cmd, "%s --accuracy=1e-2 --N=512 2>&1", b && *b ? b : "build/vehl");
  f = popen(cmd, "r");
  n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
  buf[n] = '\0';
  rc = f ? pclose(f) : -1;
  check_true("cli: --accuracy with --N refused", WEXITSTATUS(rc) == 2 &&
             strstr(buf, "case.N and case.accuracy"), "exit %d", WEXITSTATUS(rc));
}

/* Two estimator failures found by an audit (session 10), each "met" with the true error above the
   target: (1) couette = film, SS at the Fig. 3 point, 1e-4: N = 2048 with chi_B estimated 2.7e-5
   off, true 9.8e-4 (the film ends move by whole arcs; now bounded by one arc's Couette torque at
   each end); (2) a discrete maximum converging irregularly, HS F = 4e-3, p_max to 1e-4: N = 1024,
   estimated 8.8e-5, true 3.4e-4 (an observed order of 2.35 from the coarse grids; now capped at the
   scheme's order 2). References: fixed grids N = 32768 (SS: the limit 2.543914e-3 from 32768 and
   65536, the audit) and 16384 (HS p_max: 5456.914 Pa at 32768, 5456.92 at 16384) */
static void test_estimator_audit(void)
{
  vehl_params p = vehl_params_paper(VEHL_PAIR_SS, 2.2e-3, 0.2, -0.4, 128);
  p.couette_full = 0;
  double ref[VEHL_MODEL_NQ];
  int sr = solve_fixed(p, 32768, 1e-12, ref);
  const double tgt[2] = {1e-4, 1e-3};
  for (int k = 0; k < 2; k++) {
    vehl_accuracy a = vehl_accuracy_default();
    a.rtol = tgt[k];
    vehl_result *r = NULL;
    vehl_model_card c;
    int st = vehl_solve_accuracy(&p, NULL, &a, &r, &c);
    char name[96];
    snprintf(name, sizeof name, "couette = film, SS, %g: met within target, or refused", tgt[k]);
    if (st == 0 && r && !sr) {
      double q[VEHL_MODEL_NQ];
      vehl_model_quantities(r, q);
      ref_N = 32768;
      within_target(name, q, ref, &c);
      ref_N = NREF;
    } else
      check_true(name, st > 0 && !c.met, "status %d, met %d (N = %zu, chi_B error %.2g)", st,
                 c.met, c.N, c.err[VEHL_MQ_CHI_B]);
    vehl_result_free(r);
  }
  p = vehl_params_paper(VEHL_PAIR_HS, 4e-3, 0.2, -0.4, 128);
  sr = solve_fixed(p, 16384, 1e-12, ref);
  vehl_accuracy a = vehl_accuracy_default();
  a.rtol = 0.5;
  a.q_rtol[VEHL_MQ_P_MAX] = 1e-4;
  vehl_result *r = NULL;
  vehl_model_card c;
  int st = vehl_solve_accuracy(&p, NULL, &a, &r, &c);
  if (st == 0 && r && !sr) {
    double q[VEHL_MODEL_NQ], e[VEHL_MODEL_NQ];
    vehl_model_quantities(r, q);
    vehl_model_rel_error(q, ref, e);
    check_close("HS F = 4e-3, p_max to 1e-4: the true error", e[VEHL_MQ_P_MAX], 0, 0, 1e-4,
                "N = 16384 solve (5456.92 Pa; limit 5456.914)");
  } else
    check_true("HS F = 4e-3, p_max to 1e-4: solved", 0, "status %d", st);
  vehl_result_free(r);
  /* a first grid that stops where the problem does not (audit, session 10): SS at the Fig. 3
     point with w_B = 0.4 (u_bar = 1e-4 m/s) collapses the film on N = 128 (h_min/c 3.3e-4,
     below 1e-3) and solves from N = 256 on (1.19e-3 .. 1.23e-3); the choice refused it as a film
     collapse. Now it is met from N = 256, checked against N = 8192; a film that collapses on
     every first grid (F = 1) is refused with the grids tried */
  p = vehl_params_paper(VEHL_PAIR_SS, 2.2e-3, 0.4, -0.4, 128);
  sr = solve_fixed(p, 8192, 1e-12, ref);
  a = vehl_accuracy_default();
  a.rtol = 1e-2;
  r = NULL;
  st = vehl_solve_accuracy(&p, NULL, &a, &r, &c);
  check_true("SS w_B = 0.4, 1e-2: solved from a finer first grid", st == 0 && r && !sr &&
             c.N_first == 256 && c.met, "status %d (reference %d), first grid %zu, met %d", st,
             sr, c.N_first, c.met);
  if (st == 0 && r && !sr) {
    double q[VEHL_MODEL_NQ];
    vehl_model_quantities(r, q);
    ref_N = 8192;
    within_target("SS w_B = 0.4, 1e-2", q, ref, &c);
    ref_N = NREF;
  }
  vehl_result_free(r);
  p.W *= 1 / 2.2e-3; /* F = 1 */
  r = NULL;
  st = vehl_solve_accuracy(&p, NULL, &a, &r, &c);
  check_true("SS w_B = 0.4, F = 1: refused as a film collapse after N = 128, 256, 512",
             st == VEHL_ENOFILM && !r && c.N == 0 && c.N_first == 512 && !c.met,
             "status %d, N %zu, last first grid %zu", st, c.N, c.N_first);
  vehl_result_free(r);
}

void test_adapt(void)
{
  test_estimator_audit();
  test_reduction();
  test_paper_points();
  test_rigid_and_keep();
  test_input_and_cli();
}
