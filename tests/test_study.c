/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_study.c: parameter studies (vehl_study, the [study] section, the serial `vehl` study)

- grid expansion and path ordering: point index i = i_0 + n_0 (i_1 + ...), paths along axis 0;
- one path, warm-started point to point, against cold in-process solves of the same points;
  a path's results do not depend on what was solved before (bitwise);
- the command line: `vehl map.ini -o map.h5` on a small HS map at N = 128 (values against
  vehl_params_paper + vehl_solve, stopped points with NaN and a status), an interrupted run
  (--max-paths) resumed to the same bytes, bad [study] files refused (exit 2, no file).
The MPI runs are in tests/check_mpi.sh (make check-mpi).
*/
#include "check.h"
#include "vehl.h"
#include <hdf5.h>
#include <hdf5_hl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static char tmp[256], err[8192];

static int sh(const char *cmd)
{
  char full[4096], e[300];
  snprintf(e, sizeof e, "%s/stderr", tmp);
  snprintf(full, sizeof full, "{ %s\n} >/dev/null 2>%s", cmd, e);
  int st = system(full);
  err[0] = '\0';
  FILE *f = fopen(e, "rb");
  if (f) { size_t k = fread(err, 1, sizeof err - 1, f); err[k] = '\0'; fclose(f); }
  for (char *p = err; *p; p++) if (*p == '\n') *p = ' ';
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

static const char *bin(void)
{
  const char *b = getenv("VEHL_BIN");
  return b && *b ? b : "build/vehl";
}

static int exists(const char *p) { struct stat sb; return stat(p, &sb) == 0; }

/* parameters of a point: HS at F = x[1], w_B = 0.2, w_J = x[0], N = 128 */
static int hs_point(void *ctx, const double *x, vehl_params *p)
{
  (void)ctx;
  *p = vehl_params_paper(VEHL_PAIR_HS, x[1], 0.2, x[0], 128);
  return 0;
}

/* axis 0: F, axis 1: w_J (HS, N = 128) */
static int f_point(void *ctx, const double *x, vehl_params *p)
{
  (void)ctx;
  *p = vehl_params_paper(VEHL_PAIR_HS, x[0], 0.2, x[1], 128);
  return 0;
}

static void test_grid(void)
{
  size_t n[3] = {4, 3, 2};
  vehl_study *s = vehl_study_alloc(3, n);
  check_true("study grid: 24 points, 6 paths of 4", s && s->npoints == 24 && s->npaths == 6 &&
             s->path_len == 4, "%zu %zu %zu", s ? s->npoints : 0, s ? s->npaths : 0, s ? s->path_len : 0);
  for (size_t k = 0; k < 3; k++)
    for (size_t i = 0; i < n[k]; i++) s->axis[k].x[i] = 10.0 * (double)k + (double)i + 0.25;
  double x[3];
  vehl_study_point_coords(s, 17, x); /* 17 = 1 + 4 (1 + 3 * 1) */
  check_true("study grid: point 17 = (i_0, i_1, i_2) = (1, 1, 1), axis 0 fastest",
             x[0] == 1.25 && x[1] == 11.25 && x[2] == 21.25, "%g %g %g", x[0], x[1], x[2]);
  check_true("study grid: path 4 starts at point 16", vehl_study_point_index(s, 4, 0) == 16 &&
             vehl_study_point_index(s, 4, 3) == 19, "%zu", vehl_study_point_index(s, 4, 0));
  double q[4 * VEHL_STUDY_NQ];
  int st[4] = {0, 3, 0, 0};
  for (size_t i = 0; i < 4 * VEHL_STUDY_NQ; i++) q[i] = (double)i;
  int a = vehl_study_store_path(s, 4, q, st), b = vehl_study_store_path(s, 4, q, st);
  check_true("study grid: a path stored once, refused twice", a == 0 && b == VEHL_EINVAL &&
             s->ndone == 1 && vehl_study_stopped(s) == 1 && s->status[17] == 3 &&
             s->q[16 * VEHL_STUDY_NQ + 2] == 2.0, "%d %d", a, b);
  vehl_study_free(s);
  size_t big[2] = {20000, 10000};
  check_true("study grid: more than 1e8 points refused", vehl_study_alloc(2, big) == NULL, "allocated");
}

static void test_path(void)
{
  size_t n[2] = {4, 2};
  vehl_study *s = vehl_study_alloc(2, n);
  const double wJ[4] = {-0.52, -0.9, -1.6, -2.9}, F[2] = {1.3e-3, 3.1e-3};
  memcpy(s->axis[0].x, wJ, sizeof wJ);
  memcpy(s->axis[1].x, F, sizeof F);
  vehl_solver_opts o = vehl_solver_opts_default();
  double q[4 * VEHL_STUDY_NQ], q2[4 * VEHL_STUDY_NQ];
  int st[4], st2[4];
  int r1 = vehl_study_run_path(s, 1, hs_point, NULL, &o, q, st, NULL, NULL);
  check_true("study path 1 (F = 3.1e-3): all 4 points converged", r1 == 0 && !st[0] && !st[3],
             "return %d", r1);
  vehl_result *r = vehl_result_alloc(128);
  vehl_workspace *w = vehl_workspace_alloc(128);
  for (size_t j = 0; j < 4; j += 3) {
    vehl_params p = vehl_params_paper(VEHL_PAIR_HS, F[1], 0.2, wJ[j], 128);
    int cs = vehl_solve(w, &p, &o, r);
    char lab[160];
    snprintf(lab, sizeof lab, "study path: eps at w_J = %g (warm) vs a cold solve", wJ[j]);
    check_close(lab, q[j * VEHL_STUDY_NQ + VEHL_STUDY_EPS], cs ? NAN : r->eps, 1e-7, 0,
                "in-process cold vehl_solve (tol 1e-10 on the residual)");
    snprintf(lab, sizeof lab, "study path: h_min/c at w_J = %g vs a cold solve", wJ[j]);
    check_close(lab, q[j * VEHL_STUDY_NQ + VEHL_STUDY_H_MIN_C], r->h_min / p.c, 1e-6, 0,
                "in-process cold vehl_solve");
  }
  /* the same path after another: bit for bit (a path owns its workspace) */
  vehl_study_run_path(s, 0, hs_point, NULL, &o, q2, st2, NULL, NULL);
  vehl_study_run_path(s, 1, hs_point, NULL, &o, q2, st2, NULL, NULL);
  check_true("study path: results independent of the path run before (bitwise)",
             !memcmp(q, q2, sizeof q) && !memcmp(st, st2, sizeof st), "differ");
  vehl_result_free(r);
  vehl_workspace_free(w);
  vehl_study_free(s);
  /* a path across the load fold (F first, w_J = -0.4, N = 128), up and down: the jump is in the
     stored quantities (branch, jumped), not on stderr only (found by an audit, session 9) */
  {
    size_t m[2] = {4, 1};
    vehl_study *u = vehl_study_alloc(2, m), *d = vehl_study_alloc(2, m);
    const double Fu[4] = {2.7e-3, 2.8333e-3, 2.9667e-3, 3.1e-3}, Fd[4] = {3.1e-3, 2.9667e-3,
                                                                        2.8333e-3, 2.7e-3};
    const double wj = -0.4;
    memcpy(u->axis[0].x, Fu, sizeof Fu); memcpy(d->axis[0].x, Fd, sizeof Fd);
    u->axis[1].x[0] = d->axis[1].x[0] = wj;
    double qu[4 * VEHL_STUDY_NQ], qd[4 * VEHL_STUDY_NQ];
    int su[4], sd[4];
    int a = vehl_study_run_path(u, 0, f_point, NULL, &o, qu, su, NULL, NULL);
    int b = vehl_study_run_path(d, 0, f_point, NULL, &o, qd, sd, NULL, NULL);
    double ju = 0, jd = 0;
    for (int k = 0; k < 4; k++) { ju += qu[k * VEHL_STUDY_NQ + VEHL_STUDY_JUMPED]; jd += qd[k * VEHL_STUDY_NQ + VEHL_STUDY_JUMPED]; }
    /* the folds at N = 128: 3.086e-3 (the upper, passed going up) and 2.857e-3 (going down;
       test arclength) */
    check_true("study path across the folds, up and down: one jump each, recorded where the "
               "fold is passed (jumped = 1, branch 0 -> 1)", a == 0 && b == 0 && ju == 1 &&
               jd == 1 && qu[3 * VEHL_STUDY_NQ + VEHL_STUDY_JUMPED] == 1 &&
               qu[3 * VEHL_STUDY_NQ + VEHL_STUDY_BRANCH] == 1 &&
               qu[2 * VEHL_STUDY_NQ + VEHL_STUDY_BRANCH] == 0 &&
               qd[2 * VEHL_STUDY_NQ + VEHL_STUDY_JUMPED] == 1 &&
               qd[3 * VEHL_STUDY_NQ + VEHL_STUDY_BRANCH] == 1, "return %d %d, jumps %g %g", a,
               b, ju, jd);
    check_true("study quantities: branch and jumped named", !strcmp(vehl_study_quantity(
               VEHL_STUDY_BRANCH, NULL), "branch") && !strcmp(vehl_study_quantity(
               VEHL_STUDY_JUMPED, NULL), "jumped"), "names");
    vehl_study_free(u);
    vehl_study_free(d);
  }
}

static void test_cli_study(void)
{
  char ini[300], a[300], b[300], cmd[2048];
  snprintf(ini, sizeof ini, "%s/map.ini", tmp);
  FILE *f = fopen(ini, "w");
  if (f) {
    fputs("[case]\nw_B = 0.2\nN = 128\n[bearing]\nmaterial = viscoelastic\nE_inf = 1e8\nE0 = 1e6\n"
          "tau = 1\n[journal]\nmaterial = rigid\n[study]\nw_J = -0.203 : -3.5 : 5 log\n"
          "F = 1.3e-3, 3.1e-3\n", f);
    fclose(f);
  }
  snprintf(a, sizeof a, "%s/a.h5", tmp);
  snprintf(cmd, sizeof cmd, "%s %s -o %s", bin(), ini, a);
  int rc = sh(cmd);
  check_true("study cli: exit 1 (stopped points near zero entrainment), file written, progress",
             rc == 1 && exists(a) && strstr(err, "vehl: study 10/10 points (100.0 %)"),
             "exit %d: %.300s", rc, err);
  double F[10], wJ[10], eps[10];
  int st[10];
  hid_t h = H5Fopen(a, H5F_ACC_RDONLY, H5P_DEFAULT);
  int e = h < 0 || H5LTread_dataset_double(h, "/study/case.F", F) < 0 ||
          H5LTread_dataset_double(h, "/study/case.w_J", wJ) < 0 ||
          H5LTread_dataset_double(h, "/study/eps", eps) < 0 ||
          H5LTread_dataset_int(h, "/study/status", st) < 0;
  if (h >= 0) H5Fclose(h);
  check_true("study cli: point order, axis 0 (w_J) fastest", !e && wJ[0] == -0.203 && wJ[4] == -3.5 &&
             wJ[5] == -0.203 && F[4] == 1.3e-3 && F[5] == 3.1e-3, "read %d", e);
  check_true("study cli: the point at w_J = -0.203 stopped (film collapse), NaN and status",
             !e && st[0] > 0 && isnan(eps[0]) && st[5] > 0 && st[1] == 0 && st[9] == 0,
             "status %d %d %d", st[0], st[1], st[5]);
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 3.1e-3, 0.2, wJ[7], 128);
  vehl_result *r = vehl_result_alloc(128);
  vehl_workspace *w = vehl_workspace_alloc(128);
  vehl_solver_opts o = vehl_solver_opts_default();
  int cs = vehl_solve(w, &p, &o, r);
  check_close("study cli: eps at point 7 (F = 3.1e-3) vs vehl_params_paper + vehl_solve",
              eps[7], cs ? NAN : r->eps, 1e-7, 0, "in-process cold solve, HS, N = 128");
  vehl_result_free(r);
  vehl_workspace_free(w);
  /* interrupted after one path, resumed: the same bytes */
  snprintf(b, sizeof b, "%s/b.h5", tmp);
  snprintf(cmd, sizeof cmd, "%s %s -q --max-paths=1 -o %s", bin(), ini, b);
  int r1 = sh(cmd);
  char ck[320];
  snprintf(ck, sizeof ck, "%s.ckpt", b);
  int had = exists(ck) && !exists(b);
  snprintf(cmd, sizeof cmd, "%s %s -q --resume -o %s && cmp %s %s", bin(), ini, b, a, b);
  int r2 = sh(cmd);
  check_true("study cli: --max-paths=1 (exit 4, checkpoint, no file) then --resume: same bytes",
             r1 == 4 && had && r2 == 1 && !exists(ck), "exit %d %d, checkpoint %d: %.200s", r1,
             r2, had, err);
  /* bad [study] files */
  static const struct { const char *text, *msg; } bad[] = {
    {"[study]\nw_J = -1 : -2\n", "a range is 'from : to : points [lin|log]'"},
    {"[study]\nN = 64, 128\n", "[study] N: not a number key"},
    {"[study]\nw_J = -1, -2\nomega_J = -1, -3\n", "case.omega_J is already swept (case.w_J)"},
    {"[study]\nw_J = -1 : 1 : 3 log\n", "a log range needs both ends non-zero"},
    {"[study]\nF = 1e-3, 2e-3\n[sweep]\nparameter = w_J\nvalues = -1\n", "[sweep] and [study] together"},
    {"[study]\nF = 1e-3, -2e-3\n", "study point (case.F = -0.002): case.F = -0.002: must be > 0"},
  };
  int n_ok = 0;
  for (size_t k = 0; k < sizeof bad / sizeof *bad; k++) {
    f = fopen(ini, "w");
    if (f) { fputs(bad[k].text, f); fclose(f); }
    snprintf(cmd, sizeof cmd, "%s %s -o %s/bad.h5", bin(), ini, tmp);
    rc = sh(cmd);
    char o[320];
    snprintf(o, sizeof o, "%s/bad.h5", tmp);
    int ok = rc == 2 && strstr(err, bad[k].msg) && !exists(o);
    n_ok += ok;
    char lab[200];
    snprintf(lab, sizeof lab, "study cli: bad study %zu refused (exit 2, message, no file)", k + 1);
    check_true(lab, ok, "exit %d: %.300s", rc, err);
  }
  (void)n_ok;
}

void test_study(void)
{
  snprintf(tmp, sizeof tmp, "%s/vehl-study-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
  if (!mkdtemp(tmp)) snprintf(tmp, sizeof tmp, "/tmp");
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  test_grid();
  test_path();
  test_cli_study();
  char cmd[300];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
  if (strstr(tmp, "/vehl-study-") && system(cmd)) printf("  (could not remove %s)\n", tmp);
}
