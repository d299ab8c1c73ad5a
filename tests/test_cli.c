/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_cli.c: the `vehl` command line, end to end

The binary is run as a user would (`$VEHL_BIN`, default build/vehl, from the top of the
repository), its stdout, stderr, exit code and HDF5 output inspected:

- the paper's cases in examples/ give what the library gives when called directly with the
  same parameters (an independent path through vehl_params_paper), on stdout and in the file;
- a flag overrides the file; a sweep is warm-started point to point and agrees with cold solves;
  a stopped point is recorded and the sweep carries on; a stopped single solve exits 1 and
  writes nothing; an interrupted run leaves no file;
- reruns write byte-identical files;
- a catalogue of bad inputs, each asserting the message, the exit code and that neither the
  output nor its temporary file exists.

Groups `install` and `uninstall` (on request: `make check-install` installs into a temporary
DESTDIR first): examples/example.c is built against the staged installation through pkg-config,
shared and static, and run; after `make uninstall` nothing may be left.
*/
#include "check.h"
#include "runcmd.h"
#include "vehl.h"
#include <glob.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <ctype.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static char tmp[256];
static char *const out = runcmd_out, *const err = runcmd_err; /* runcmd.h */

static const char *bin(void) { return runcmd_bin(); }

static void slurp(const char *path, char *buf, size_t n) { runcmd_slurp(path, buf, n); }

static int sh(const char *cmd) { return runcmd_sh(tmp, cmd); }

static int vehl(const char *args) { return runcmd_vehl(tmp, args); }

static int exists(const char *path)
{
  struct stat sb;
  return stat(path, &sb) == 0;
}

/* captured text for a one-line check message: line ends shown as " | " */
static const char *oneline(const char *s, size_t max)
{
  static char buf[4][512];
  static int k;
  char *b = buf[k++ % 4];
  size_t i = 0;
  for (; *s && i + 4 < sizeof buf[0] && i < max; s++) {
    if (*s == '\n') { if (s[1]) { memcpy(b + i, " | ", 3); i += 3; } }
    else b[i++] = *s;
  }
  b[i] = '\0';
  return b;
}

static void write_file(const char *path, const char *text, size_t n)
{
  FILE *f = fopen(path, "wb");
  if (!f) return;
  fwrite(text, 1, n, f);
  fclose(f);
}

/* "key = value" on stdout */
static double stdout_value(const char *key)
{
  char pat[64];
  snprintf(pat, sizeof pat, "%s = ", key);
  for (const char *p = out; (p = strstr(p, pat)); p++)
    if (p == out || p[-1] == '\n') return strtod(p + strlen(pat), NULL);
  return NAN;
}

static double h5_attr(const char *file, const char *group, const char *name)
{
  double v = NAN;
  vehl_h5 *f = vehl_h5_open(file);
  if (f && vehl_h5_scalar(f, group, name, &v)) v = NAN;
  vehl_h5_close(f);
  return v;
}

/* a string attribute into buf ("" if absent) */
static void h5_attr_string(const char *file, const char *group, const char *name, char *buf,
                           size_t n)
{
  buf[0] = '\0';
  vehl_h5 *f = vehl_h5_open(file);
  char *s = f ? vehl_h5_string(f, group, name) : NULL;
  if (s && strlen(s) < n) memcpy(buf, s, strlen(s) + 1);
  free(s);
  vehl_h5_close(f);
}

/* a 1-D dataset "/group/name" into d (doubles) or iv (integers) */
static int h5_read(const char *file, const char *dset, double *d, int *iv)
{
  vehl_h5 *f = vehl_h5_open(file);
  if (!f) return -1;
  const char *sl = strrchr(dset, '/');
  char g[256];
  snprintf(g, sizeof g, "%.*s", (int)(sl - dset), dset);
  size_t n = 0;
  double *v = vehl_h5_array(f, *g ? g : "/", sl + 1, &n);
  vehl_h5_close(f);
  if (!v) return -1;
  for (size_t i = 0; i < n; i++) {
    if (d) d[i] = v[i];
    else iv[i] = (int)v[i];
  }
  free(v);
  return 0;
}

/* a temporary file of `path` (path.tmp-XXXXXX, vehl_io) left behind? */
static int tmp_left(const char *path)
{
  char pat[400];
  snprintf(pat, sizeof pat, "%s.tmp*", path);
  glob_t gl;
  int n = glob(pat, 0, NULL, &gl) == 0 ? (int)gl.gl_pathc : 0;
  if (n) globfree(&gl);
  return n;
}

/* the reference: the library called directly */
static int direct(vehl_params *p, vehl_result *r)
{
  vehl_workspace *w = vehl_workspace_alloc(p->N);
  vehl_solver_opts o = vehl_solver_opts_default();
  int st = w ? vehl_solve(w, p, &o, r) : -1;
  vehl_workspace_free(w);
  return st;
}

static void compare_case(const char *name, const char *ini, vehl_pairing pair, double wJ,
                         const char *extra)
{
  const size_t N = 128;
  char args[1024], h5[300], lab[128];
  snprintf(h5, sizeof h5, "%s/%s.h5", tmp, name);
  snprintf(args, sizeof args, "examples/%s --N=%zu %s -o %s", ini, N, extra, h5);
  int rc = vehl(args);
  snprintf(lab, sizeof lab, "cli %s: exit code", name);
  check_true(lab, rc == 0, "%d (0 expected); stderr: %s", rc, oneline(err, 200));
  vehl_params p = vehl_params_paper(pair, 2.2e-3, 0.2, wJ, N);
  vehl_result *r = vehl_result_alloc(N);
  int st = direct(&p, r);
  snprintf(lab, sizeof lab, "cli %s: direct solve", name);
  check_true(lab, st == 0, "status %d", st);
  struct { const char *key; double ref; double scale; } q[] = {
    {"eps", r->eps, 1}, {"attitude", r->attitude * 180 / M_PI, 1}, {"h_min", r->h_min, 1},
    {"p_max", r->p_max, 1}, {"chi_B", r->chi_B, 1}, {"chi_J", r->chi_J, 1},
    {"chi_vB", r->chi_vB, 1}, {"chi_vB_no_n1", r->chi_vB_no_n1, 1}};
  for (size_t k = 0; k < sizeof q / sizeof *q; k++) {
    snprintf(lab, sizeof lab, "cli %s: stdout %s", name, q[k].key);
    /* stdout has 10 significant digits; chi_v of a purely elastic case is round-off */
    check_close(lab, stdout_value(q[k].key), q[k].ref, 1e-8, 1e-15,
                "vehl_params_paper + vehl_solve in-process, same N");
  }
  snprintf(lab, sizeof lab, "cli %s: file /solution eps", name);
  check_close(lab, h5_attr(h5, "/solution", "eps"), r->eps, 1e-13, 0, "in-process solve");
  snprintf(lab, sizeof lab, "cli %s: file /solution chi_vB_no_n1", name);
  check_close(lab, h5_attr(h5, "/solution", "chi_vB_no_n1"), r->chi_vB_no_n1, 1e-12, 1e-18,
              "in-process solve");
  char cfg[4096];
  h5_attr_string(h5, "/", "config", cfg, sizeof cfg);
  snprintf(lab, sizeof lab, "cli %s: file keeps the configuration given", name);
  check_true(lab, strstr(cfg, "case.N = 128\n") && strstr(cfg, "case.F = 2.2e-3\n"), "%s",
             oneline(cfg, 200));
  snprintf(lab, sizeof lab, "cli %s: file status", name);
  check_true(lab, h5_attr(h5, "/solution", "status") == 0, "%g", h5_attr(h5, "/solution", "status"));
  vehl_result_free(r);
}

/* The file's F and w are the ones given: before session 10 the file computed them with E_0 of the
   bearing and its first retardation time, so --E_ref=5e5 recorded F = 0.0011 for a run at F =
   2.2e-3, and a bearing tau of 10 s recorded w_B = 2 for w_B = 0.2 (audit) */
static void test_groups_recorded(void)
{
  static const struct { const char *extra, *key; double ref; } c[] = {
    {"--E_ref=5e5", "F", 2.2e-3}, {"--E_ref=5e5", "E_ref", 5e5}, {"--E_ref=5e5", "W", 110},
    {"--bearing.tau=10", "w_B", 0.2}, {"--bearing.tau=10", "tau", 1},
    {"--tau=2 --w_J=-0.8", "w_J", -0.8}, {"--tau=2 --w_J=-0.8", "omega_J", -0.4}};
  for (size_t k = 0; k < sizeof c / sizeof *c; k++) {
    char args[512], h5[300], lab[160];
    snprintf(h5, sizeof h5, "%s/groups%zu.h5", tmp, k);
    snprintf(args, sizeof args, "examples/hs.ini --N=128 -q %s -o %s", c[k].extra, h5);
    int rc = vehl(args);
    snprintf(lab, sizeof lab, "cli file records %s as given (%s)", c[k].key, c[k].extra);
    if (rc) { check_true(lab, 0, "exit %d: %s", rc, oneline(err, 200)); continue; }
    check_close(lab, h5_attr(h5, "/solution", c[k].key), c[k].ref, 1e-14, 0,
                "the command line's value (case.E_ref, case.tau)");
  }
}

static void test_good(void)
{
  char lab[128], args[4096];
  test_groups_recorded();
  /* --help: every key with unit, default and range; --version */
  int rc = vehl("--help");
  static const char *keys[] = {"R_B", "c", "eta", "tau", "omega_B", "omega_J", "w_B", "w_J", "W",
                               "F", "E_ref", "load_angle", "theta_supply", "N", "kernel", "n1",
                               "housing_radius", "couette", "cavitation", "mode", "material", "E",
                               "E_inf", "E0", "C_k", "tau_k", "nu", "history", "liner_thickness", "tol", "max_iter",
                               "h_min_valid", "parameter", "values", "from", "to", "points",
                               "spacing"};
  int missing = 0;
  for (size_t k = 0; k < sizeof keys / sizeof *keys; k++) {
    char pat[64];
    snprintf(pat, sizeof pat, "\n  %s ", keys[k]);
    const char *p = strstr(out, pat);
    if (!p || !strstr(p, "default") || !strstr(p, "range")) {
      missing++;
      printf("  missing in --help: %s\n", keys[k]);
    }
  }
  check_true("cli --help: exit 0, every key listed with default and range", rc == 0 && !missing,
             "exit %d, %d keys missing", rc, missing);
  check_true("cli --help: units and exit codes", strstr(out, "Pa s") && strstr(out, "rad/s") &&
             strstr(out, "1/Pa") && strstr(out, "Exit codes"), "%s", oneline(out, 60));
  rc = vehl("");
  check_true("cli without arguments: usage on stderr, exit 2", rc == 2 && strstr(err, "usage: vehl")
             && !out[0], "exit %d", rc);
  rc = vehl("--version");
  char ver[128];
  snprintf(ver, sizeof ver, "vehl %s (revision %s)", VEHL_VERSION, vehl_revision());
  check_true("cli --version", rc == 0 && strstr(out, ver), "exit %d: %s", rc, oneline(out, 80));

  /* the paper's cases */
  compare_case("fig2-ehl", "fig2-ehl.ini", VEHL_PAIR_EHL, -0.4, "");
  compare_case("hs", "hs.ini", VEHL_PAIR_HS, -0.4, "");
  compare_case("sh", "sh.ini", VEHL_PAIR_SH, -0.4, "");
  compare_case("ss", "ss.ini", VEHL_PAIR_SS, -0.4, "");
  /* a flag overrides the file, and replaces the file's entry of the same quantity */
  compare_case("hs-flag-wJ", "hs.ini", VEHL_PAIR_HS, -0.6, "--w_J=-0.6");
  compare_case("hs-flag-omegaJ", "hs.ini", VEHL_PAIR_HS, -0.6, "--omega_J -0.6");
  rc = vehl("examples/hs.ini --w_J=-0.6 --check");
  check_true("cli --check: the flag's value replaces the file's", rc == 0 &&
             strstr(out, "case.w_J = -0.6\n") && !strstr(out, "case.w_J = -0.4"), "%s", oneline(out, 300));

  /* reruns are byte-identical (the second run is a second later: time stamps would differ) */
  char a[300], b[300];
  snprintf(a, sizeof a, "%s/rerun-a.h5", tmp);
  snprintf(b, sizeof b, "%s/rerun-b.h5", tmp);
  snprintf(args, sizeof args, "examples/ss.ini --N=128 -o %s", a);
  int r1 = vehl(args);
  sleep(1);
  snprintf(args, sizeof args, "examples/ss.ini --N=128 -o %s", b);
  int r2 = vehl(args);
  snprintf(args, sizeof args, "cmp %s %s", a, b);
  int c = sh(args);
  check_true("cli rerun: byte-identical HDF5 files (cmp)", r1 == 0 && r2 == 0 && c == 0,
             "exit %d %d, cmp %d %s", r1, r2, c, oneline(out, 100));

  /* sweep: log range of w_J, warm-started, against cold direct solves */
  const size_t N = 128, np = 4;
  snprintf(a, sizeof a, "%s/sweep.h5", tmp);
  snprintf(args, sizeof args, "examples/hs-sweep.ini --N=%zu --points=%zu -o %s", N, np, a);
  rc = vehl(args);
  check_true("cli sweep: exit 0", rc == 0, "%d; %s", rc, oneline(err, 200));
  int lines = 0;
  for (const char *p = err; (p = strstr(p, "vehl: point ")); p++) lines++;
  check_true("cli sweep: one progress line per point on stderr (not a terminal)",
             lines == (int)np, "%d lines", lines);
  /* on a terminal (a pty from script(1)) the progress line is rewritten in place */
  snprintf(args, sizeof args, "script -qfec '%s examples/hs-sweep.ini --N=%zu --points=3 "
           ">/dev/null' /dev/null", bin(), N);
  rc = sh(args);
  check_true("cli sweep: progress rewritten in place on a terminal", rc == 0 &&
             strstr(out, "\033[K\rvehl: point 2/3") && strstr(out, "\033[K\rvehl: point 3/3"),
             "exit %d: %s", rc, oneline(out, 120));
  double x[4], eps[4];
  int sts[4] = {-9, -9, -9, -9};
  int e = h5_read(a, "/sweep/x", x, NULL) | h5_read(a, "/sweep/eps", eps, NULL) |
          h5_read(a, "/sweep/status", NULL, sts);
  check_true("cli sweep: arrays in the file, all points converged", e == 0 && !sts[0] &&
             !sts[1] && !sts[2] && !sts[3], "read %d, status %d %d %d %d", e, sts[0], sts[1],
             sts[2], sts[3]);
  check_close("cli sweep: x[0] = from", x[0], -0.25, 1e-15, 0, "examples/hs-sweep.ini");
  check_close("cli sweep: x[3] = to", x[3], -10, 1e-15, 0, "examples/hs-sweep.ini");
  check_close("cli sweep: log spacing x[1]/x[0]", x[1] / x[0], cbrt(40.0), 1e-12, 0,
              "(to/from)^(1/(points-1))");
  vehl_result *r = vehl_result_alloc(N);
  for (size_t k = 0; k < np; k += 3) {
    vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, x[k], N);
    direct(&p, r);
    snprintf(lab, sizeof lab, "cli sweep: eps at w_J = %.3g (warm) vs cold solve", x[k]);
    check_close(lab, eps[k], r->eps, 1e-7, 0, "in-process cold vehl_solve");
  }

  /* a sweep with a stopped point carries on: near zero entrainment (w_J = -0.2 R_B/R_J) the
     film collapses */
  snprintf(a, sizeof a, "%s/sweep-fail.h5", tmp);
  snprintf(args, sizeof args, "examples/hs.ini --N=%zu --sweep.parameter=w_J "
           "--values=-0.4,-0.2015,-0.6 -o %s", N, a);
  rc = vehl(args);
  e = h5_read(a, "/sweep/status", NULL, sts) | h5_read(a, "/sweep/eps", eps, NULL);
  check_true("cli sweep with a stopped point: exit 1, file written, statuses recorded",
             rc == 1 && e == 0 && sts[0] == 0 && sts[1] > 0 && sts[2] == 0 && isnan(eps[1]),
             "exit %d, read %d, status %d %d %d", rc, e, sts[0], sts[1], sts[2]);
  check_true("cli sweep with a stopped point: reported on stderr", strstr(err, "1 of 3 points stopped") != NULL,
             "%s", oneline(err, 200));
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.6, N);
  direct(&p, r);
  check_close("cli sweep with a stopped point: the point after it", eps[2], r->eps, 1e-7, 0,
              "in-process cold vehl_solve at w_J = -0.6");
  vehl_result_free(r);

  /* issue 11: folds and hysteresis. HS, w_J = -0.4, F = 2e-3 ... 4e-3 at N = 128: an S-curve
     (tests/test_arclength.c at N = 256). (a) An upward load sweep (method = continuation)
     follows the lower-load branch until its fold and jumps: said on stderr, recorded in the
     file. (b) method = arclength traces the curve through both folds: two "fold" lines on
     stdout, the /folds table, the middle branch unreachable. (c) The two methods agree: the
     first fold of the trace lies in the one step of the sweep that jumped. */
  {
    static double sx[64], tx[1000], fx[8], fb[8];
    static int jumped[64], sbr[64], reach[1000], tbr[1000], fold[1000];
    snprintf(a, sizeof a, "%s/sweep-fold.h5", tmp);
    snprintf(args, sizeof args, "examples/hs.ini --N=128 --sweep.parameter=F --from=2e-3 "
             "--to=4e-3 --points=11 -o %s", a);
    rc = vehl(args);
    int nj = 0;
    for (const char *q = err; (q = strstr(q, "jumped to another branch")); q++) nj++;
    check_true("cli fold: upward load sweep across the fold: exit 0, one jump said on stderr",
               rc == 0 && nj == 1, "exit %d, %d jump line(s): %s", rc, nj, oneline(err, 300));
    e = h5_read(a, "/sweep/x", sx, NULL) | h5_read(a, "/sweep/jumped", NULL, jumped) |
        h5_read(a, "/sweep/branch", NULL, sbr);
    int kj = -1, njf = 0;
    for (int k = 0; !e && k < 11; k++) if (jumped[k]) { kj = k; njf++; }
    check_true("cli fold: the jump recorded in the file (jumped, branch 0 -> 1)",
               e == 0 && njf == 1 && kj > 0 && sbr[kj - 1] == 0 && sbr[kj] == 1 && sbr[10] == 1,
               "read %d, %d jump(s), at point %d", e, njf, kj);
    snprintf(b, sizeof b, "%s/trace.h5", tmp);
    snprintf(args, sizeof args, "examples/hs.ini --N=128 --sweep.parameter=F --from=2e-3 "
             "--to=4e-3 --method=arclength -q -o %s", b);
    rc = vehl(args);
    int nf = 0;
    for (const char *q = out; (q = strstr(q, "\nfold ")); q++) nf++;
    check_true("cli fold: method = arclength: exit 0, two \"fold\" lines on stdout",
               rc == 0 && nf == 2 && strstr(out, "# 2 fold(s); reached case.F = 0.004"),
               "exit %d, %d fold line(s): %s", rc, nf, oneline(out, 300));
    e = h5_read(b, "/folds/x", fx, NULL) | h5_read(b, "/folds/branch_after", fb, NULL) |
        h5_read(b, "/trace/x", tx, NULL) | h5_read(b, "/trace/reachable", NULL, reach) |
        h5_read(b, "/trace/branch", NULL, tbr) | h5_read(b, "/trace/is_fold", NULL, fold);
    check_true("cli fold: the S-curve in the file: upper fold above the lower, inside the range",
               e == 0 && fx[0] > fx[1] && fx[1] > 2e-3 && fx[0] < 4e-3 && fb[0] == 1 && fb[1] == 2,
               "read %d, folds %g %g", e, fx[0], fx[1]);
    /* the middle branch (between the folds, the load decreasing along the path) is not
       reachable under load control; the outer branches are */
    int bad_reach = 0, nmid = 0;
    for (size_t k = 0; !e && k < 1000 && tx[k] > 0; k++) {
      if (fold[k]) continue;
      if (tbr[k] == 1) { nmid++; bad_reach += reach[k] != 0; }
      else bad_reach += reach[k] != 1;
    }
    check_true("cli fold: reachable flag: the middle branch unreachable, the outer ones reachable",
               e == 0 && nmid > 0 && bad_reach == 0, "%d middle point(s), %d wrong flag(s)", nmid,
               bad_reach);
    check_true("cli fold: the trace's upper fold lies in the step where the sweep jumped",
               e == 0 && kj > 0 && fx[0] > sx[kj - 1] && fx[0] < sx[kj],
               "fold %.8g, jump between %g and %g", fx[0], kj > 0 ? sx[kj - 1] : NAN,
               kj >= 0 ? sx[kj] : NAN);
  }

  /* a stopped single solve: exit 1, the reason, no file */
  struct { const char *args, *msg; } stop[] = {
    {"examples/hs.ini --N=128 --max_iter=1", "iteration limit"},
    {"examples/fig2-ehl.ini --N=128 --h_min_valid=0.5", "film cannot carry the load"},
  };
  for (size_t k = 0; k < 2; k++) {
    snprintf(a, sizeof a, "%s/stopped.h5", tmp);
    snprintf(args, sizeof args, "%s -o %s", stop[k].args, a);
    rc = vehl(args);
    snprintf(lab, sizeof lab, "cli stopped solve (%s): exit 1, reason, no file", stop[k].msg);
    check_true(lab, rc == 1 && strstr(err, "solve stopped") && strstr(err, stop[k].msg) &&
               !exists(a) && !tmp_left(a), "exit %d, file %d, tmp %d: %s", rc, exists(a),
               tmp_left(a), oneline(err, 200));
  }

  /* interrupted: SIGTERM while the temporary file exists removes it */
  snprintf(a, sizeof a, "%s/killed.h5", tmp);
  snprintf(args, sizeof args,
           "%s examples/hs-sweep.ini --N=512 --points=40 -q -o %s & pid=$!; "
           "for i in 1 2 3 4 5 6 7 8 9 10; do ls %s.tmp-* >/dev/null 2>&1 && break; sleep 0.05; "
           "done; ls %s.tmp-* >/dev/null 2>&1 && echo tmp-seen; kill -TERM $pid; wait $pid; "
           "echo rc=$?", bin(), a, a, a);
  sh(args);
  check_true("cli interrupted: the temporary file is removed", strstr(out, "tmp-seen") &&
             strstr(out, "rc=143") && !exists(a) && !tmp_left(a), "%s", oneline(out, 100));
}

/* ------------------------------------------------------------------ bad inputs */

typedef struct {
  const char *ini;   /* config text (NULL: none) */
  const char *args;  /* further arguments; %T is the temporary directory */
  int code;
  const char *msg;   /* must appear on stderr */
} bad_case;

/* mount a small tmpfs on dir (root only; 0 on success) */
static int small_tmpfs(const char *dir, const char *opts)
{
  if (geteuid() != 0) return -1;
  char cmd[600];
  mkdir(dir, 0755);
  snprintf(cmd, sizeof cmd, "mount -t tmpfs -o %s tmpfs '%s' 2>/dev/null", opts, dir);
  return system(cmd) == 0 ? 0 : -1;
}
static void unmount(const char *dir)
{
  char cmd[600];
  snprintf(cmd, sizeof cmd, "umount '%s'", dir);
  if (system(cmd)) printf("  (could not unmount %s)\n", dir);
  rmdir(dir);
}

/* the output file: -o = the input, no room for the file, a full disk */
static void output_cases(void)
{
  char ini[300], args[1200], mnt[300], o[400];
  snprintf(ini, sizeof ini, "%s/self.ini", tmp);
  static const char text[] = "[case]\nN = 128\n";
  write_file(ini, text, sizeof text - 1);
  snprintf(args, sizeof args, "%s -o %s", ini, ini);
  int rc = vehl(args);
  char back[64];
  slurp(ini, back, sizeof back);
  check_true("cli -o equal to the input file: refused (exit 2), the input untouched",
             rc == 2 && strstr(err, "is the configuration file") && !strcmp(back, text),
             "exit %d: %s", rc, oneline(err, 200));
  /* no inode left: the temporary file cannot be created (exit 3, the system's reason) */
  snprintf(mnt, sizeof mnt, "%s/noinode", tmp);
  if (small_tmpfs(mnt, "size=1m,nr_inodes=1") == 0) {
    snprintf(o, sizeof o, "%s/x.h5", mnt);
    snprintf(args, sizeof args, "examples/hs.ini --N=128 -o %s", o);
    rc = vehl(args);
    check_true("cli output cannot be created: exit 3, the real cause, no file left",
               rc == 3 && strstr(err, "cannot create the file") &&
               strstr(err, "No space left on device") && !exists(o) && !tmp_left(o),
               "exit %d: %s", rc, oneline(err, 240));
    unmount(mnt);
  } else printf("  skipped: cli output on a tmpfs without inodes (needs root and mount)\n");
  /* a full disk while writing: exit 3, the real cause, no file left */
  snprintf(mnt, sizeof mnt, "%s/full", tmp);
  if (small_tmpfs(mnt, "size=8k") == 0) {
    snprintf(o, sizeof o, "%s/x.h5", mnt);
    snprintf(args, sizeof args, "examples/hs.ini --N=256 -o %s", o);
    rc = vehl(args);
    check_true("cli full disk: exit 3, the real cause, no file left",
               rc == 3 && strstr(err, "No space left on device") && !exists(o) && !tmp_left(o),
               "exit %d: %s", rc, oneline(err, 240));
    unmount(mnt);
  } else printf("  skipped: cli output on a full tmpfs (needs root and mount)\n");
}

static void test_bad(void)
{
  static const bad_case cases[] = {
    {"[case]\nR_b = 0.1\n", "", 2, "unknown key 'R_b' in [case]; did you mean 'R_B'?"},
    {"[case]\nradius = 0.1\n", "", 2, "unknown key 'radius' in [case] (see vehl --help)"},
    {"[case]\nN = 128\n  256\n", "", 2, "bad.ini:3: duplicate key case.N (first given at"},
    {"[bering]\nE = 1e6\n", "", 2, "unknown section [bering]"},
    {"[case]\nN = 256\nN = 512\n", "", 2, "bad.ini:3: duplicate key case.N (first given at"},
    {"[case]\neta = 1e-3x\n", "", 2, "bad.ini:2: case.eta = 1e-3x: not a number"},
    {"[case]\nR_B = inf\n", "", 2, "case.R_B = inf: must be finite"},
    {NULL, "examples/hs.ini --eta=nan", 2, "case.eta = nan: must be finite"},
    {NULL, "%T/nope.ini", 2, "nope.ini: cannot open: No such file"},
    {NULL, "%T", 2, "cannot read: Is a directory"},
    {NULL, "examples/hs.ini -o %T/nodir/x.h5", 2, "nodir does not exist"},
    {NULL, "examples/hs.ini -o %T", 2, "is a directory"},
    {"[sweep]\nparameter = w_J\nvalues = ,\n", "", 2, "empty sweep (no points)"},
    {"[sweep]\nparameter = w_J\n", "", 2, "an empty sweep: [sweep] needs values"},
    {"[sweep]\nparameter = N\nvalues = 64 128\n", "", 2, "sweep.parameter = N: must be a number key"},
    {"[bearing]\nE_inf = 1e5\nE0 = 1e6\n", "", 2,
     "bearing.E_inf = 100000 Pa: the glassy modulus must be >= the rubbery modulus bearing.E0"},
    {NULL, "examples/hs.ini --bearing.nu=0.7", 2, "bearing.nu = 0.7: must be in [0, 0.5]"},
    {"[journal]\nmaterial = elastic\nnu = -0.1\n", "", 2, "journal.nu = -0.1: must be in [0, 0.5]"},
    {NULL, "examples/hs.ini --c=0.01", 2, "case.c = 0.01 m: the clearance must be small against"},
    {NULL, "examples/hs.ini --N=16", 2, "case.N = 16: must lie in [32, 1048576]"},
    {NULL, "examples/hs.ini --N=256.5", 2, "case.N = 256.5: not an integer"},
    {NULL, "examples/hs.ini --w_B=0 --w_J=0", 2, "zero entrainment"},
    {"[case]\nomega_B = 0.2\nw_B = 0.2\n", "", 2, "case.w_B conflicts with case.omega_B"},
    {"[journal]\nmaterial = rigid\nE = 1e6\n", "", 2,
     "journal.E = 1e6: does not apply to a rigid body"},
    {"[bearing]\nE_inf = 1e8\nC_1 = 9.9e-7\n", "", 2, "bearing.C_1 is given without bearing.tau_1"},
    {"[bearing]\nC_1 = 9.9e-7\ntau_1 = 1\nC_3 = 1e-8\ntau_3 = 0.1\n", "", 2, "without gaps"},
    {"[bearing]\nE0 = 1e6\nC_1 = 9.9e-7\ntau_1 = 1\n", "", 2, "bearing.E0 conflicts with"},
    {"[bearing]\nC_1 = -1e-7\ntau_1 = 1\n", "", 2, "bearing.C_1 = -1e-07: must be >= 0"},
    {NULL, "examples/hs.ini --kernel=flat", 2, "case.kernel = flat: must be one of ring | half-plane"},
    {NULL, "examples/hs.ini --W=-5", 2, "case.W = -5: must be > 0"},
    {NULL, "examples/hs.ini --frobnicate=1", 2, "--frobnicate: unknown option or key"},
    {NULL, "examples/hs.ini -x", 2, "unknown option -x"},
    {"[case\nR_B = 0.1\n", "", 2, "bad.ini:1: syntax error"},
    {"[case]\nN = 256 128\n", "", 2, "case.N = 256 128: not an integer"},
    {"[bearing]\nmaterial = rigid\n", "", 2, "needs the reference modulus E_ref (both bodies are rigid)"},
    {"[case]\nmode = dry\nW = 100\n[bearing]\nmaterial = rigid\n", "", 2,
     "dry contact needs a deformable body"},
    {NULL, "examples/hs.ini examples/sh.ini", 2, "more than one configuration file"},
    {NULL, "examples/hs.ini -o", 2, "-o needs a file name"},
    {"[sweep]\nparameter = w_J\nfrom = -1\nto = 1\npoints = 3\nspacing = log\n", "", 2,
     "a log range needs both non-zero and of the same sign"},
    {"[sweep]\nparameter = c\nvalues = 5e-4 0.1\n", "", 2,
     "sweep point 2 (case.c = 0.1): case.c = 0.1 m: the clearance must be small"},
    {NULL, "examples/hs.ini --tol=0", 2, "solver.tol = 0: must be in (0, 1e-6]"},
    {NULL, "examples/hs.ini --h_min_valid=1", 2, "solver.h_min_valid = 1: must be in [0, 1)"},
    {NULL, "examples/hs.ini --max_iter=0", 2, "solver.max_iter = 0: must lie in [1, 100000]"},
    {NULL, "examples/hs.ini --housing_radius=0.3", 2, "housing_radius applies only with n1 = physical"},
    {NULL, "examples/hs.ini --n1=physical --housing_radius=0.05", 2,
     "case.housing_radius = 0.05 m: must be > R_B"},
    /* issue 15: the liner key ([bearing] only, checked range) */
    {NULL, "examples/hs.ini --journal.liner_thickness=0.002", 2, "a liner is the bearing's"},
    {NULL, "examples/hs.ini --bearing.liner_thickness=20", 2,
     "liner_thickness = 20 m: must be 0 (holed space) or in [1e-3 R_B, 100 R_B]"},
    {NULL, "examples/hs.ini --N=128 --N=256", 2, "duplicate key case.N"},
    {NULL, "examples/hs.ini --N", 2, "--N needs a value"},
    {"[case]\nN =\n", "", 2, "bad.ini:2: case.N has no value"},
    {"[case]\nF = 2e-3\nW = 100\n", "", 2, "case.W conflicts with case.F"},
    {"[case]\nW = 100\nE_ref = 1e6\n", "", 2, "case.E_ref applies only with F"},
    {"[bearing]\nhistory = partial\n", "", 2, "bearing.history = partial: must be one of exact | truncated"},
    {"[case]\nload_angle = 1e999\n", "", 2, "case.load_angle = 1e999: must be finite"},
    {NULL, "examples/hs.ini --theta_supply=north", 2, "case.theta_supply = north: not a number"},
    {"[sweep]\nparameter = w_J\nvalues = -0.4 x\n", "", 2, "'x' is not a number"},
    {"[sweep]\nparameter = w_J\nvalues = -0.4\nfrom = 1\n", "", 2, "sweep.values conflicts with"},
    {"[sweep]\nparameter = w_J\nfrom = -1\nto = -2\npoints = 1\n", "", 2,
     "sweep.points = 1: must lie in [2, 1000]"},
    /* issue 11: [sweep] method = arclength */
    {"[sweep]\nparameter = F\nfrom = 2e-3\nto = 3e-3\nmethod = pseudo\n", "", 2,
     "sweep.method = pseudo: must be one of continuation | arclength"},
    {"[sweep]\nparameter = bearing.E_inf\nfrom = 1e8\nto = 2e8\nmethod = arclength\n", "", 2,
     "sweep.parameter = bearing.E_inf: must set the load or a speed"},
    {"[sweep]\nparameter = F\nfrom = 2e-3\nto = 3e-3\npoints = 5\nmethod = arclength\n", "", 2,
     "values, points and spacing are not used"},
    {"[sweep]\nparameter = F\nfrom = 2e-3\nmethod = arclength\n", "", 2,
     "sweep.method = arclength needs from and to"},
    {"[sweep]\nparameter = F\nfrom = 2e-3\nto = 2e-3\nmethod = arclength\n", "", 2,
     "an arclength trace needs two different ends"},
  };
  const size_t n = sizeof cases / sizeof *cases;
  char ini[300], o[300], args[2048], lab[256];
  snprintf(ini, sizeof ini, "%s/bad.ini", tmp);
  snprintf(o, sizeof o, "%s/bad-out.h5", tmp);
  int n_ok = 0;
  for (size_t k = 0; k < n; k++) {
    const bad_case *c = &cases[k];
    /* expand %T; add "-o out" unless the case names its own output */
    char a[1024] = "";
    for (const char *p = c->args; *p; p++) {
      size_t l = strlen(a);
      if (p[0] == '%' && p[1] == 'T') { snprintf(a + l, sizeof a - l, "%s", tmp); p++; }
      else if (l + 1 < sizeof a) { a[l] = *p; a[l + 1] = '\0'; }
    }
    const char *outp = o;
    char named[300] = "";
    const char *op = strstr(a, " -o");  /* the case names its own output (or omits it) */
    if (op && op[3] == ' ') { snprintf(named, sizeof named, "%s", op + 4); outp = named; }
    if (c->ini) write_file(ini, c->ini, strlen(c->ini));
    snprintf(args, sizeof args, "%s %s %s %s", c->ini ? ini : "", op ? "" : "-o", op ? "" : o, a);
    int rc = vehl(args);
    int left = (exists(outp) && strcmp(outp, tmp) != 0) || tmp_left(outp);
    int ok = rc == c->code && strstr(err, c->msg) && !left;
    n_ok += ok;
    snprintf(lab, sizeof lab, "cli bad input %zu: exit %d, message, no output", k + 1, c->code);
    check_true(lab, ok, "exit %d; left %d; stderr: %s", rc, left, oneline(err, 240));
  }
  /* a NUL byte in the file */
  static const char nul[] = "[case]\nN = 1\0" "28\n";
  write_file(ini, nul, sizeof nul - 1);
  int rc = vehl(ini);
  check_true("cli bad input: NUL byte in the file", rc == 2 && strstr(err, "contains a NUL byte"),
             "exit %d: %s", rc, oneline(err, 200));
  /* a line longer than the parser's buffer */
  char longl[400] = "[case]\n# ";
  memset(longl + 9, 'x', 300);
  longl[309] = '\n';
  longl[310] = '\0';
  write_file(ini, longl, strlen(longl));
  rc = vehl(ini);
  check_true("cli bad input: overlong line", rc == 2 && strstr(err, "bad.ini:2: line longer than"),
             "exit %d: %s", rc, oneline(err, 200));
  check_true("cli bad inputs: catalogue size", n + 2 >= 25 && n_ok == (int)n, "%zu cases, %d ok",
             n + 2, n_ok);
  output_cases();
}

static void mktmp(void)
{
  snprintf(tmp, sizeof tmp, "%s/vehl-cli-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
  if (!mkdtemp(tmp)) snprintf(tmp, sizeof tmp, "/tmp");
}

static void rmtmp(void)
{
  char cmd[300];
  if (strncmp(tmp, "/tmp/vehl-cli-", 14) && !strstr(tmp, "/vehl-cli-")) return;
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
  if (system(cmd)) printf("  (could not remove %s)\n", tmp);
}

void test_cli(void)
{
  mktmp();
  check_true("cli: binary present", access(bin(), X_OK) == 0, "%s (set VEHL_BIN)", bin());
  test_good();
  test_bad();
  rmtmp();
}

/* Groups `install` and `uninstall` (run on request by `make check-install`, not by `make
   check`): make has installed into $VEHL_DESTDIR with PREFIX $VEHL_PREFIX; check the files,
   build examples/example.c against the staged installation through pkg-config, once against
   the shared library and once against the static one, run both and the installed vehl. After
   `make uninstall` into the same DESTDIR, nothing may be left. */
static const char *inst_env(const char *name, const char *def)
{
  const char *v = getenv(name);
  return v && *v ? v : def;
}

void test_install(void)
{
  const char *dest = inst_env("VEHL_DESTDIR", NULL), *prefix = inst_env("VEHL_PREFIX", "/usr/local"),
             *soname = inst_env("VEHL_SONAME", "libvehl.so"), *cc = inst_env("VEHL_CC", "cc"),
             *san = inst_env("VEHL_SAN", "");
  check_true("install: VEHL_DESTDIR set (make check-install)", dest != NULL,
             "run through make check-install");
  if (!dest) return;
  mktmp();
  char root[600], cmd[4096];
  snprintf(root, sizeof root, "%s%s", dest, prefix);
  const char *files[] = {"bin/vehl", "lib/libvehl.a", "lib/libvehl.so", "lib/pkgconfig/vehl.pc",
                         "include/vehl/vehl.h", "include/vehl/vehl_solver.h",
                         "share/man/man1/vehl.1"};
  for (size_t k = 0; k < sizeof files / sizeof *files; k++) {
    char p[800], lab[128];
    snprintf(p, sizeof p, "%s/%s", root, files[k]);
    snprintf(lab, sizeof lab, "install: %s", files[k]);
    check_true(lab, exists(p), "%s", p);
  }
  /* the shared library carries its soname, and lib/<soname> leads to it */
  snprintf(cmd, sizeof cmd, "readelf -d '%s/lib/libvehl.so' | grep SONAME && test -e '%s/lib/%s'",
           root, root, soname);
  int rc = sh(cmd);
  check_true("install: libvehl.so has the soname", rc == 0 && strstr(out, soname), "%s: %s",
             soname, oneline(out, 200));
  /* the man page is the key table: every key of the installed `vehl --help` is a .B line */
  static char man[65536];
  char mp[800];
  snprintf(mp, sizeof mp, "%s/share/man/man1/vehl.1", root);
  slurp(mp, man, sizeof man);
  snprintf(cmd, sizeof cmd, "'%s/bin/vehl' --help", root);
  rc = sh(cmd);
  size_t nkeys = 0, nmiss = 0;
  char missing[256] = "";
  for (const char *l = out; l && *l; l = strchr(l, '\n') ? strchr(l, '\n') + 1 : NULL) {
    if (l[0] != ' ' || l[1] != ' ' || !isalpha((unsigned char)l[2])) continue;
    char want[96] = "\n.B ";
    size_t w = strlen(want);
    for (const char *q = l + 2; *q && *q != ' ' && *q != '\n' && w < sizeof want - 3; q++) {
      if (*q == '-') want[w++] = '\\';
      want[w++] = *q;
    }
    want[w++] = '\n';
    want[w] = '\0';
    nkeys++;
    if (!strstr(man, want)) {
      nmiss++;
      size_t m = strlen(missing);
      snprintf(missing + m, sizeof missing - m, "%.*s ", (int)(w - 5), want + 4);
    }
  }
  check_true("install: vehl.1 has every key of vehl --help", rc == 0 && nkeys > 40 && !nmiss,
             "%zu keys, %zu missing: %s", nkeys, nmiss, missing);
  snprintf(cmd, sizeof cmd, "MANWIDTH=80 man -l '%s/share/man/man1/vehl.1' | grep -q housing_radius",
           root);
  check_true("install: man -l renders vehl.1", sh(cmd) == 0, "%s", oneline(err, 200));

  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, 128);
  vehl_result *r = vehl_result_alloc(128);
  direct(&p, r);
  char cwd[1024];
  if (!getcwd(cwd, sizeof cwd)) cwd[0] = '\0';
  /* the installed vehl.pc names the final PREFIX; to build against the staged copy, pkg-config
     reads it with only its prefix line pointed at DESTDIR (the rest as installed) */
  snprintf(cmd, sizeof cmd, "mkdir -p '%s/pc' && grep -qx 'prefix=%s' '%s/lib/pkgconfig/vehl.pc' && "
           "sed 's|^prefix=.*|prefix=%s|' '%s/lib/pkgconfig/vehl.pc' > '%s/pc/vehl.pc'", tmp, prefix,
           root, root, root, tmp);
  rc = sh(cmd);
  check_true("install: vehl.pc has prefix=PREFIX", rc == 0, "%s", oneline(err, 200));
  char pc[1200];
  snprintf(pc, sizeof pc, "PKG_CONFIG_PATH='%s/pc'", tmp);
  /* shared: plain pkg-config; the program needs the staged lib/ at run time */
  snprintf(cmd, sizeof cmd, "cd '%s' && %s -std=c11 %s $(%s pkg-config --cflags vehl) "
           "'%s/examples/example.c' $(%s pkg-config --libs vehl) %s -o example-shared && "
           "readelf -d example-shared | grep NEEDED", tmp, cc, san, pc, cwd, pc, san);
  rc = sh(cmd);
  check_true("install: example.c builds against libvehl.so through pkg-config",
             rc == 0 && strstr(out, soname), "exit %d: %s", rc, oneline(rc ? err : out, 400));
  snprintf(cmd, sizeof cmd, "LD_LIBRARY_PATH='%s/lib' '%s/example-shared' 128", root, tmp);
  rc = sh(cmd);
  check_true("install: the shared example runs", rc == 0, "exit %d: %s", rc, oneline(err, 200));
  check_close("install: the shared example's eps", stdout_value("eps"), r->eps, 1e-8, 0,
              "in-process vehl_solve, HS, N = 128");
  /* static: pkg-config --static, with libvehl.a named so that the linker cannot take the .so */
  snprintf(cmd, sizeof cmd, "cd '%s' && %s -std=c11 %s $(%s pkg-config --cflags vehl) "
           "'%s/examples/example.c' $(%s pkg-config --static --libs vehl | sed 's/-lvehl /-l:libvehl.a /') "
           "%s -o example-static && ! readelf -d example-static | grep -q libvehl", tmp, cc, san,
           pc, cwd, pc, san);
  rc = sh(cmd);
  check_true("install: example.c builds against libvehl.a through pkg-config --static", rc == 0,
             "exit %d: %s", rc, oneline(err, 400));
  snprintf(cmd, sizeof cmd, "'%s/example-static' 128", tmp);
  rc = sh(cmd);
  check_true("install: the static example runs", rc == 0, "exit %d: %s", rc, oneline(err, 200));
  check_close("install: the static example's eps", stdout_value("eps"), r->eps, 1e-8, 0,
              "in-process vehl_solve, HS, N = 128");
  vehl_result_free(r);
  snprintf(cmd, sizeof cmd, "'%s/bin/vehl' --version", root);
  rc = sh(cmd);
  check_true("install: the installed vehl runs", rc == 0 && strstr(out, VEHL_VERSION), "exit %d",
             rc);
  rmtmp();
}

void test_uninstall(void)
{
  const char *dest = inst_env("VEHL_DESTDIR", NULL);
  check_true("uninstall: VEHL_DESTDIR set (make check-install)", dest != NULL,
             "run through make check-install");
  if (!dest) return;
  mktmp();
  char cmd[1024];
  snprintf(cmd, sizeof cmd, "find '%s' ! -type d", dest);
  int rc = sh(cmd);
  check_true("uninstall: no file or link left in DESTDIR", rc == 0 && !*out, "left: %s",
             oneline(out, 300));
  rmtmp();
}
