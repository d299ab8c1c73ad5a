/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_badinput.c: no silent wrong answer (issue 10)

A catalogue of hostile inputs and faults, run through the `vehl` binary as a user would
(`$VEHL_BIN`, default build/vehl) under `timeout`: each row is the input, the exit code expected,
a fragment of the message expected on stderr, and the promise that a refused or stopped run
leaves neither the output nor its temporary file (a row with exit 0 must leave the file). The
closing table counts, per category, the clear refusals, the wrong answers with exit 0, the
crashes (a signal nobody sent) and the hangs (the 60 s timeout): the last three must be 0.

Then the faults that need more than one command line (signals while the temporary file exists,
nohup, a closed pipe, a full disk for stdout), the library's own guards (a NaN never passes the
residual test, the allocation bounds, the load-angle bound of set_load) and two workspaces
solving on two threads at once (FFTW plans under a mutex), bit-identical to the same solves
one after the other.
*/
#include "check.h"
#include "runcmd.h"
#include "vehl.h"
#include "vehl_solver_impl.h"
#include "vehl_dynamics.h"
#include <complex.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <glob.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static char dir[256];
static char *const out = runcmd_out, *const err = runcmd_err; /* runcmd.h */

static const char *bin(void) { return runcmd_bin(); }


static int sh(const char *cmd) { return runcmd_sh(dir, cmd); }

/* a path, or a glob pattern (the writer's temporary files are FILE.tmp-XXXXXX, mkstemp) */
static int exists(const char *path)
{
  struct stat sb;
  if (!strchr(path, '*')) return lstat(path, &sb) == 0;
  glob_t g;
  int n = glob(path, 0, NULL, &g) == 0 ? (int)g.gl_pathc : 0;
  globfree(&g);
  return n > 0;
}

static void remove_glob(const char *pattern)
{
  glob_t g;
  if (glob(pattern, 0, NULL, &g) == 0)
    for (size_t i = 0; i < g.gl_pathc; i++) remove(g.gl_pathv[i]);
  globfree(&g);
}

static const char *oneline(const char *s)
{
  static char buf[2][400];
  static int k;
  char *b = buf[k++ % 2];
  size_t i = 0;
  for (; *s && i + 4 < sizeof buf[0]; s++) b[i++] = *s == '\n' ? '|' : *s;
  b[i] = '\0';
  return b;
}

static double value_of(const char *key)
{
  char pat[64];
  snprintf(pat, sizeof pat, "%s = ", key);
  for (const char *p = out; (p = strstr(p, pat)); p++)
    if (p == out || p[-1] == '\n') return strtod(p + strlen(pat), NULL);
  return NAN;
}

/* ------------------------------------------------------------------ the catalogue */

typedef struct {
  const char *cat;   /* category */
  const char *ini;   /* INI text written to %D/bad.ini and given first (NULL: none) */
  const char *args;  /* arguments; %D is the temporary directory; "-o %O" is added unless the
                        row says NOOUT */
  int code;          /* expected exit code */
  const char *msg;   /* fragment expected on stderr ("" for a success) */
} row;

#define HS "examples/hs.ini --N=128"
#define DRY "examples/hs.ini --N=128 --mode=dry"

static const row rows[] = {
  /* tolerance: an upper bound, success is the residual at the target load */
  {"tolerance", NULL, HS " --tol=0.5", 2, "solver.tol = 0.5: must be in (0, 1e-6]"},
  {"tolerance", NULL, HS " --tol=0.1", 2, "solver.tol = 0.1: must be in (0, 1e-6]"},
  {"tolerance", NULL, HS " --tol=1e300", 2, "solver.tol = 1e+300: must be in (0, 1e-6]"},
  {"tolerance", NULL, HS " --tol=2e-6", 2, "solver.tol = 2e-06: must be in (0, 1e-6]"},
  {"tolerance", NULL, HS " --tol=-1e-9", 2, "solver.tol = -1e-09: must be in (0, 1e-6]"},
  {"tolerance", "[solver]\ntol = 1e-3\n", "--N=128", 2, "bad.ini:2: solver.tol = 0.001: must be in"},
  {"tolerance", NULL, HS " --tol=1e-300", 1, "(tol 1.0e-300)"},
  /* a cold solve whose grid sequencing fails on a fine grid: its own continuation would take
     dense O(N^3) steps (96 s at 4096, an --accuracy run past 11 minutes): above 4096 refused
     (found by an audit, session 9; about 1 s). 250 deg, this row until session 10, now solves by
     the supply-angle continuation (eps = 2.4106, 7.8 s); 280 deg fails that too (4.4 s) */
  {"solve cost", NULL, "examples/hs.ini --theta_supply=280 --N=8192", 1,
   "the continuation on the 8192 arcs themselves (dense Newton steps, about 100 s at 4096 and 8x that per doubling) is limited to N <= 4096"},
  {"tolerance", NULL, HS " --tol=1e-6", 0, ""},
  /* angles: reduced in degrees, absurd magnitudes refused */
  {"angles", NULL, HS " --load_angle=1e17", 2, "case.load_angle = 1e+17: must be in [-1e6, 1e6] deg"},
  {"angles", NULL, HS " --load_angle=1e300", 2, "case.load_angle = 1e+300: must be in"},
  {"angles", NULL, HS " --load_angle=-2e6", 2, "case.load_angle = -2e+06: must be in"},
  {"angles", NULL, HS " --theta_supply=1e300", 2, "case.theta_supply = 1e+300: must be in"},
  {"angles", NULL, HS " --theta_supply=-1e7", 2, "case.theta_supply = -1e+07: must be in"},
  /* the value named as given, not rounded to 6 digits (it printed 1e+06 against [-1e6, 1e6]) */
  {"angles", NULL, HS " --theta_supply=1000001", 2, "case.theta_supply = 1000001: must be in"},
  /* housing_radius changed nothing with these and was accepted (audit, session 9) */
  {"ignored", NULL, HS " --n1=physical --housing_radius=0.2 --kernel=half-plane", 2,
   "case.housing_radius has no effect with kernel = half-plane"},
  {"ignored", NULL, HS " --n1=physical --housing_radius=0.2 --bearing.liner_thickness=0.005", 2,
   "case.housing_radius has no effect with a liner"},
  {"ignored", NULL, "examples/sh.ini --N=128 --n1=physical --housing_radius=0.2", 2,
   "case.housing_radius has no effect with [bearing] material = rigid"},
  {"angles", NULL, HS " --load_angle=nan", 2, "case.load_angle = nan: must be finite"},
  {"angles", NULL, HS " --load_angle=270", 0, ""},
  {"angles", NULL, HS " --theta_supply=450", 0, ""},
  /* dry mode: every validity check */
  {"dry validity", NULL, DRY " --F=5", 2, "W = 500000 N/m: the mean pressure W/(2 R_B) = 2.5e+06 Pa exceeds"},
  {"dry validity", NULL, DRY " --F=1.5", 1, "exceeds the linearised contact model's e_max_valid = 0.05"},
  {"dry validity", NULL, DRY " --e_max_valid=0.005", 1, "eccentricity e/R_B = 0.00773"},
  {"dry validity", NULL, DRY " --F=1e-12", 1, "dry contact: the contact spans 2 arcs of N = 128"},
  {"dry validity", NULL, DRY " --F=1e-6", 1, "not resolved by the grid"},
  {"dry validity", NULL, "examples/hs.ini --mode=dry --F=1e-12 --N=64", 1, "fewer than 8"},
  {"dry validity", NULL, DRY " --F=0.5", 1, "e/R_B = 0.491 (98.2 clearances) exceeds"},
  {"dry validity", NULL, DRY, 0, ""},
  /* the other solver options and the EHL validity */
  {"solver options", NULL, HS " --e_max_valid=0", 2, "solver.e_max_valid = 0: must be in (0, 1)"},
  {"solver options", NULL, HS " --e_max_valid=1", 2, "solver.e_max_valid = 1: must be in (0, 1)"},
  {"solver options", NULL, HS " --h_min_valid=nan", 2, "solver.h_min_valid = nan: must be finite"},
  {"solver options", NULL, HS " --max_steps=0", 2, "solver.max_steps = 0: must lie in [1, 100000]"},
  {"solver options", NULL, HS " --max_iter=100001", 2, "solver.max_iter = 100001: must lie in"},
  {"solver options", NULL, HS " --e_max_valid=0.001", 1, "exceeds the small-gap model's e_max_valid"},
  {"solver options", NULL, HS " --max_steps=1", 1, "iteration limit reached"},
  {"solver options", NULL, "examples/fig2-ehl.ini --N=128 --h_min_valid=0.9", 1,
   "film cannot carry the load"},
  /* the argument parser */
  {"arguments", NULL, "NOOUT -", 2, "'-': the configuration cannot be read from standard input"},
  {"arguments", NULL, HS " --=3", 2, "--=3: a flag needs a key before '='"},
  {"arguments", NULL, "NOOUT " HS " --output=", 2, "output = '': empty file name"},
  {"arguments", NULL, "NOOUT " HS " -o ''", 2, "output = '': empty file name"},
  {"arguments", NULL, HS " --tol --N=64", 2, "--tol needs a value (the next argument is the option --N=64)"},
  {"arguments", NULL, HS " --max_iter -o", 2, "--max_iter needs a value (the next argument is the option -o)"},
  {"arguments", NULL, "NOOUT -- %D/-nofile.ini", 2, "-nofile.ini: cannot open"},
  {"arguments", NULL, "NOOUT -- examples/hs.ini -o x.h5", 2, "only the configuration file may follow '--' (got -o)"},
  {"arguments", NULL, "-- examples/hs.ini examples/sh.ini", 2, "only the configuration file may follow '--'"},
  {"arguments", NULL, "NOOUT " HS " --output=%D/a.h5 -o %D/b.h5", 2, "-o: the output is given twice"},
  {"arguments", NULL, HS " -qo x", 2, "unknown option -qo"},
  {"arguments", NULL, HS " $'--\\033[31m'", 2, "unknown option --?[31m"},
  {"arguments", NULL, HS " --N=64 --N 128", 2, "duplicate key case.N"},
  {"arguments", NULL, HS " --check --N", 2, "--N needs a value"},
  {"arguments", NULL, "''", 2, "the configuration file name is empty"},
  {"arguments", NULL, HS " --w_J -0.6", 0, ""},
  /* numbers and magnitudes the parser meets */
  {"numbers", NULL, HS " --eta=0x1p-10", 0, ""},
  {"numbers", NULL, HS " --eta=1e-3junk", 2, "case.eta = 1e-3junk: not a number"},
  {"numbers", NULL, HS " --eta=1e-400", 2, "case.eta = 1e-400: too small in magnitude"},
  {"numbers", NULL, HS " --eta=1e-310", 2, "case.eta = 1e-310: too small in magnitude"},
  {"numbers", NULL, HS " --W=infinity", 2, "case.W = infinity: must be finite"},
  {"numbers", NULL, "examples/hs.ini --N=-64", 2, "case.N = -64: not an integer"},
  {"numbers", NULL, "examples/hs.ini --N=99999999999999999999", 2, "must lie in [32, 1048576]"},
  {"numbers", NULL, "examples/hs.ini --N=0x40", 2, "case.N = 0x40: not an integer"},
  {"numbers", NULL, "examples/hs.ini --N=", 2, "case.N has no value"},
  {"numbers", NULL, HS " --F=1e300", 2, "exceeds the softest body's rubbery modulus E0 = 1e+06 Pa"},
  {"numbers", NULL, HS " --E_ref=1e300", 2, "need W <= 2 R_B E0 = 200000 N/m"},
  {"numbers", NULL, HS " --F=2.0000001", 2, "mean pressure W/(2 R_B) = 1e+06 Pa exceeds"},
  {"numbers", NULL, HS " --F=1e-300", 1, "no progress"},
  {"numbers", NULL, HS " --w_J=1e300", 1, "no progress"},
  {"numbers", NULL, HS " --tau=1e-300", 1, "no progress"},
  {"numbers", NULL, HS " --R_B=1e-300 --c=1e-302", 1, "no progress"},
  {"numbers", NULL, HS " --eta=1e300", 1, "no progress"},
  {"numbers", NULL, HS " --bearing.E_inf=1e300 --bearing.E0=1e300", 1, "film cannot carry"},
};

typedef struct { const char *cat; int cases, refusals, accepted, wrong, crashes, hangs, ok; } tally;

static void run_catalogue(void)
{
  const size_t n = sizeof rows / sizeof *rows;
  tally t[16];
  size_t nt = 0;
  char ini[300], o[300], tmpo[320], args[4096], lab[300];
  snprintf(ini, sizeof ini, "%s/bad.ini", dir);
  snprintf(o, sizeof o, "%s/out.h5", dir);
  snprintf(tmpo, sizeof tmpo, "%s.tmp*", o);
  int n_ok = 0;
  for (size_t k = 0; k < n; k++) {
    const row *r = &rows[k];
    size_t c = 0;
    while (c < nt && strcmp(t[c].cat, r->cat)) c++;
    if (c == nt) { memset(&t[nt], 0, sizeof t[nt]); t[nt++].cat = r->cat; }
    const char *a0 = r->args;
    int noout = !strncmp(a0, "NOOUT ", 6);
    if (noout) a0 += 6;
    char a[2048] = "";
    for (const char *p = a0; *p; p++) {
      size_t l = strlen(a);
      if (p[0] == '%' && p[1] == 'D') { snprintf(a + l, sizeof a - l, "%s", dir); p++; }
      else if (l + 1 < sizeof a) { a[l] = *p; a[l + 1] = '\0'; }
    }
    if (r->ini) {
      FILE *f = fopen(ini, "w");
      if (f) { fputs(r->ini, f); fclose(f); }
    }
    remove(o);
    remove_glob(tmpo);
    /* bash for $'...' quoting; timeout: a hang is exit 124 */
    snprintf(args, sizeof args, "timeout -s KILL 60 %s %s %s%s%s", bin(), r->ini ? ini : "", a,
             noout ? "" : " -o ", noout ? "" : o);
    char cmd[4400];
    snprintf(cmd, sizeof cmd, "bash -c \"%s\"", args);
    /* escape the double quotes of nothing: rows use single quotes only */
    int rc = sh(cmd);
    int file = exists(o), tmpf = exists(tmpo);
    int hang = rc == 124 || rc == 128 + 9, crash = !hang && rc >= 125;
    int wrong = rc == 0 && r->code != 0;
    int left = r->code != 0 ? (file || tmpf) : (!noout && (!file || tmpf));
    int ok = rc == r->code && strstr(err, r->msg) && !left;
    t[c].cases++;
    t[c].refusals += rc != 0 && !hang && !crash && err[0] && strstr(err, r->msg) && r->code != 0;
    t[c].accepted += rc == 0 && r->code == 0 && ok;
    t[c].wrong += wrong;
    t[c].crashes += crash;
    t[c].hangs += hang;
    t[c].ok += ok;
    n_ok += ok;
    snprintf(lab, sizeof lab, "bad input %zu [%s] %s: exit %d%s", k + 1, r->cat, a0, r->code,
             r->code ? ", message, no file" : ", file written");
    check_true(lab, ok, "exit %d, file %d, tmp %d; stderr: %.300s", rc, file, tmpf, oneline(err));
  }
  printf("     %-16s %6s %9s %9s %12s %8s %6s\n", "category", "cases", "refusals", "accepted",
         "wrong exit 0", "crashes", "hangs");
  int wrong = 0, crashes = 0, hangs = 0, cases = 0;
  for (size_t c = 0; c < nt; c++) {
    printf("     %-16s %6d %9d %9d %12d %8d %6d\n", t[c].cat, t[c].cases, t[c].refusals,
           t[c].accepted, t[c].wrong, t[c].crashes, t[c].hangs);
    wrong += t[c].wrong; crashes += t[c].crashes; hangs += t[c].hangs; cases += t[c].cases;
  }
  check_true("bad-input catalogue: no wrong answer with exit 0, no crash, no hang",
             !wrong && !crashes && !hangs, "%d wrong, %d crashes, %d hangs of %d", wrong, crashes,
             hangs, cases);
  check_true("bad-input catalogue: at least 40 rows, all as expected", n >= 40 && n_ok == (int)n,
             "%zu rows, %d as expected", n, n_ok);
}

/* ------------------------------------------------------------------ answers that must agree */

static void run_equivalences(void)
{
  char a[600];
  snprintf(a, sizeof a, "%s " HS " -q", bin());
  int r0 = sh(a);
  double eps0 = value_of("eps"), att0 = value_of("attitude");
  snprintf(a, sizeof a, "%s " HS " --load_angle=270 -q", bin());
  int r1 = sh(a);
  check_close("load_angle = 270 deg: eps as at -90 deg", value_of("eps"), eps0, 0, 0,
              "exact reduction in degrees (fmod)");
  check_close("load_angle = 270 deg: attitude as at -90 deg", value_of("attitude"), att0, 0, 0,
              "exact reduction in degrees (fmod)");
  snprintf(a, sizeof a, "%s " HS " --load_angle=-90000090 -q", bin());
  int r2 = sh(a);
  check_true("load_angle = -90000090 deg (> 1e6): refused", r2 == 2, "exit %d", r2);
  snprintf(a, sizeof a, "%s " HS " --load_angle=719910 -q", bin()); /* = -90 + 2000 turns */
  int r3 = sh(a);
  check_close("load_angle = 719910 deg: eps as at -90 deg", value_of("eps"), eps0, 0, 0,
              "exact reduction in degrees (fmod)");
  snprintf(a, sizeof a, "%s " HS " --tol=1e-6 -q", bin());
  int r4 = sh(a);
  check_close("tol = 1e-6 (the largest): eps as at 1e-10", value_of("eps"), eps0, 1e-6, 0,
              "the default solve; the residual bound 1e-6");
  check_true("equivalent inputs: all exit 0 (where accepted)", !r0 && !r1 && !r3 && !r4,
             "%d %d %d %d", r0, r1, r3, r4);
}

/* ------------------------------------------------------------------ faults */

static void run_faults(void)
{
  char o[300], t[320], cmd[2048];
  snprintf(o, sizeof o, "%s/sig.h5", dir);
  snprintf(t, sizeof t, "%s.tmp*", o);
  /* a runner started in the background of a script (`nohup make check &`) inherits SIGINT and
     SIGQUIT ignored, and so would the program under test (an ignored signal stays ignored, as
     it should: tested below with SIGHUP); these checks ask about catchable signals, so the
     runner restores their default action for its children, and its own afterwards */
  void (*old_int)(int) = signal(SIGINT, SIG_DFL), (*old_quit)(int) = signal(SIGQUIT, SIG_DFL);
  /* signals while the temporary file exists: it is removed, the signal is the exit status */
  /* SEGV .. FPE: a crash (a bug) removes the file too and says so (a segmentation fault left the
     temporary file, session 9); here sent by kill, which the handler delivers at once */
  static const char *sigs[] = {"QUIT", "USR1", "USR2", "ALRM", "TERM", "INT", "SEGV", "ABRT",
                               "BUS", "FPE"};
  static const int num[] = {3, 10, 12, 14, 15, 2, 11, 6, 7, 8};
  for (size_t k = 0; k < sizeof sigs / sizeof *sigs; k++) {
    remove(o);
    remove_glob(t);
    /* job control (set -m): a background job of a script would have SIGINT and SIGQUIT
       ignored, and an ignored signal stays ignored (tested below with SIGHUP). The run must
       outlast the poll: 40 points at N = 512 (about 40 ms since the solver got faster) could
       finish between seeing the temporary file and the kill (seen: SIGUSR1, SIGALRM); the
       signal ends this one within tens of milliseconds */
    snprintf(cmd, sizeof cmd,
             "ulimit -c 0; set -m; %s examples/hs-sweep.ini --N=1024 --points=400 -q -o %s & pid=$!; "
             "for i in $(seq 100); do ls %s >/dev/null 2>&1 && break; sleep 0.02; done; "
             "ls %s >/dev/null 2>&1 && echo tmp-seen; kill -%s $pid; wait $pid; echo rc=$?",
             bin(), o, t, t, sigs[k]);
    char b[2200];
    snprintf(b, sizeof b, "bash -c '%s'", cmd);
    sh(b);
    char want[32], lab[128];
    snprintf(want, sizeof want, "rc=%d", 128 + num[k]);
    snprintf(lab, sizeof lab, "SIG%s while writing: the temporary file is removed, exit %d", sigs[k],
             128 + num[k]);
    const int crash = k >= 6;
    /* a crash signal goes on to the handler that was there before: under a sanitizer that is
       the sanitizer's, which reports it and exits with its own code (1) */
    const int status_ok = strstr(out, want) || (crash && strstr(out, "rc=1\n") &&
                                               strstr(err, "AddressSanitizer"));
    check_true(lab, strstr(out, "tmp-seen") && status_ok && !exists(o) && !exists(t) &&
                        (!crash || strstr(err, "vehl: fatal signal (a bug in vehl")),
               "%s; file %d tmp %d; %s", oneline(out), exists(o), exists(t), oneline(err));
  }
  signal(SIGINT, old_int);
  signal(SIGQUIT, old_quit);
  /* nohup: an ignored SIGHUP stays ignored, the run completes and writes its file */
  remove(o);
  snprintf(cmd, sizeof cmd,
           "trap '' HUP; %s examples/hs-sweep.ini --N=128 --points=6 -q -o %s & pid=$!; "
           "for i in $(seq 100); do ls %s >/dev/null 2>&1 && break; sleep 0.02; done; kill -HUP $pid; "
           "wait $pid; echo rc=$?", bin(), o, t);
  sh(cmd);
  check_true("nohup (SIGHUP ignored by the caller): the run completes, file written",
             strstr(out, "rc=0") && exists(o) && !exists(t), "%s; file %d tmp %d", oneline(out),
             exists(o), exists(t));
  /* a closed pipe on stdout (the reader exits at once; the summary is flushed at the end):
     SIGPIPE removes the temporary file (exit 141), or, if the caller ignores SIGPIPE, the
     write fails with EPIPE (exit 3); either way no file */
  remove(o);
  snprintf(cmd, sizeof cmd,
           "%s examples/hs-sweep.ini --N=128 --points=6 -q -o %s | true; "
           "echo rc=${PIPESTATUS[0]}", bin(), o);
  char b[2200];
  snprintf(b, sizeof b, "bash -c '%s'", cmd);
  sh(b);
  check_true("stdout closed (SIGPIPE): exit 141 (or 3 with SIGPIPE ignored), no file, no "
             "temporary file", (strstr(out, "rc=141") || strstr(out, "rc=3\n")) && !exists(o) &&
             !exists(t), "%s; file %d tmp %d", oneline(out), exists(o), exists(t));
  /* -o (and --coefficients, a [study]'s output) onto a FIFO: refused, the FIFO kept (run as
     root, -o /dev/null replaced /dev/null by a regular file: the result is renamed over its
     path; found by an audit, session 9) */
  {
    char ff[320];
    snprintf(ff, sizeof ff, "%s/fifo", dir);
    remove(ff);
    snprintf(cmd, sizeof cmd, "mkfifo '%s'", ff);
    int mk = sh(cmd);
    const char *form[3] = {"%s examples/hs.ini --N=64 -o %s", "%s examples/hs.ini --N=64 "
                           "--coefficients %s", "%s examples/map.ini --N=64 -o %s"};
    int ok = mk == 0;
    for (int k = 0; k < 3 && ok; k++) {
      snprintf(cmd, sizeof cmd, form[k], bin(), ff);
      int r = sh(cmd);
      struct stat sb;
      ok = r == 2 && strstr(err, "not a regular file") && stat(ff, &sb) == 0 && S_ISFIFO(sb.st_mode);
    }
    check_true("-o, --coefficients, a study's -o onto a FIFO: refused (exit 2), the FIFO kept", ok,
               "mkfifo %d: %s", mk, oneline(err));
    remove(ff);
  }
  /* stdout on a full disk: exit 3, the message, no file */
  remove(o);
  snprintf(cmd, sizeof cmd, "%s examples/hs.ini --N=64 -o %s > /dev/full", bin(), o);
  int rc = sh(cmd);
  check_true("stdout on a full disk: exit 3, message, no file", rc == 3 &&
             strstr(err, "cannot write the standard output: No space left on device") &&
             !exists(o) && !exists(t), "exit %d, file %d: %s", rc, exists(o), oneline(err));
  snprintf(cmd, sizeof cmd, "%s --help > /dev/full", bin());
  rc = sh(cmd);
  check_true("--help on a full disk: exit 3", rc == 3 && strstr(err, "cannot write the standard"),
             "exit %d: %s", rc, oneline(err));
  snprintf(cmd, sizeof cmd, "%s examples/hs.ini --check > /dev/full", bin());
  rc = sh(cmd);
  check_true("--check on a full disk: exit 3", rc == 3, "exit %d: %s", rc, oneline(err));
}

/* ------------------------------------------------------------------ the library's guards */

static void run_library(void)
{
  const size_t N = 64;
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  int st = vehl_solver_set(w, &p, &o);
  double *x = vehl_solver_state(w);
  x[7] = NAN;
  vehl_solver_set_load(w, p.W, p.load_angle); /* refresh the residual of the new state */
  check_true("a NaN in the state: the residual is NaN and the test does not pass",
             st == 0 && isnan(vehl_solver_residual(w)) && vehl_solver_test(w, 1e-6) != VEHL_SUCCESS,
             "set %d, residual %g", st, vehl_solver_residual(w));
  x[7] = 0;
  x[N + 1] = NAN;
  vehl_solver_set_load(w, p.W, p.load_angle);
  check_true("a NaN eccentricity: the test does not pass", vehl_solver_test(w, 1e-6) != VEHL_SUCCESS,
             "residual %g", vehl_solver_residual(w));
  vehl_clear_error();
  st = vehl_solver_set_load(w, p.W, 1e17);
  check_true("set_load with |angle| = 1e17 rad: refused", st == VEHL_EINVAL &&
             strstr(vehl_last_error(), "load_angle = 1e+17 rad"), "%d %s", st, vehl_last_error());
  vehl_params q = p;
  q.load_angle = 2e4;
  check_true("params: |load_angle| > 1e4 rad refused", vehl_params_check(&q) == VEHL_EINVAL,
             "%s", vehl_last_error());
  q = p;
  q.theta_supply = -3e4;
  check_true("params: |theta_supply| > 1e4 rad refused", vehl_params_check(&q) == VEHL_EINVAL,
             "%s", vehl_last_error());
  vehl_solver_opts oo = o;
  oo.tol = 0.5;
  st = vehl_solve(w, &p, &oo, r);
  check_true("vehl_solve with tol = 0.5: refused, no result", st == VEHL_EINVAL &&
             strstr(vehl_last_error(), "tol = 0.5: must lie in (0, 1e-06]"), "%d %s", st,
             vehl_last_error());
  oo = o;
  oo.e_max_valid = NAN;
  check_true("opts: e_max_valid = NaN refused", vehl_solver_opts_check(&oo) == VEHL_EINVAL, "%s",
             vehl_last_error());
  oo = o;
  oo.max_steps = 0;
  check_true("opts: max_steps = 0 refused", vehl_solver_opts_check(&oo) == VEHL_EINVAL, "%s",
             vehl_last_error());
  /* dry, prescribed centre 50 clearances deep: outside the model, not a result */
  vehl_params d = p;
  d.mode = VEHL_MODE_DRY;
  d.prescribe_e = 1;
  d.ex = 0;
  d.ey = -50 * d.c;
  st = vehl_solve(w, &d, &o, r);
  check_true("dry, prescribed centre 50 c deep (e/R_B = 0.25): stopped outside the model",
             st == VEHL_EOUTOFMODEL && strstr(vehl_last_error(), "e_max_valid"), "%d %s", st,
             vehl_last_error());
  vehl_clear_error();
  vehl_workspace *big = vehl_workspace_alloc(SIZE_MAX / 4);
  check_true("workspace_alloc(SIZE_MAX/4): NULL with a message (no wrapped size)",
             !big && strstr(vehl_last_error(), "must lie in [32, 1048576]"), "%s", vehl_last_error());
  vehl_result *rb = vehl_result_alloc((size_t)1 << 62);
  check_true("result_alloc(2^62): NULL with a message", !rb && strstr(vehl_last_error(), "result: N"),
             "%s", vehl_last_error());
  vehl_result_free(r);
  vehl_workspace_free(w);
}

/* ------------------------------------------------------------------ two threads */

typedef struct { vehl_params p; vehl_result *r; int st; double eps, pmax; } job;

static void *solve_job(void *arg)
{
  job *j = arg;
  vehl_workspace *w = vehl_workspace_alloc(j->p.N);
  vehl_solver_opts o = vehl_solver_opts_default();
  for (int rep = 0; rep < 3 && w; rep++) { /* plans made and destroyed on both threads at once */
    j->st = vehl_solve(w, &j->p, &o, j->r);
    if (j->st) break;
  }
  j->eps = j->r->eps;
  j->pmax = j->r->p_max;
  vehl_workspace_free(w);
  return NULL;
}

static void run_threads(void)
{
  const size_t N = 256;
  job a = {vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N), vehl_result_alloc(N), -9, 0, 0};
  job b = {vehl_params_paper(VEHL_PAIR_SH, 2.2e-3, 0.2, -0.6, N), vehl_result_alloc(N), -9, 0, 0};
  job a1 = a, b1 = b;
  solve_job(&a1);
  double ea = a1.eps, pa = a1.pmax;
  solve_job(&b1);
  double eb = b1.eps, pb = b1.pmax;
  pthread_t ta, tb;
  int c1 = pthread_create(&ta, NULL, solve_job, &a);
  int c2 = pthread_create(&tb, NULL, solve_job, &b);
  if (!c1) pthread_join(ta, NULL);
  if (!c2) pthread_join(tb, NULL);
  check_true("two workspaces on two threads: both converged", !c1 && !c2 && !a.st && !b.st,
             "create %d %d, status %d %d", c1, c2, a.st, b.st);
  check_close("two threads: HS eps as solved alone", a.eps, ea, 0, 0, "the same solve, sequential");
  check_close("two threads: HS p_max as solved alone", a.pmax, pa, 0, 0, "the same solve, sequential");
  check_close("two threads: SH eps as solved alone", b.eps, eb, 0, 0, "the same solve, sequential");
  check_close("two threads: SH p_max as solved alone", b.pmax, pb, 0, 0, "the same solve, sequential");
  vehl_result_free(a.r);
  vehl_result_free(b.r);
}

/* the dynamic coefficients on two threads: each makes and frees its own FFTW plans (a workspace
   per repeat). Found session 8: the dynamics' plans were made outside the planner's mutex, and
   this crashed in glibc's allocator ("corrupted size vs. prev_size") in the first of 20 trials */
typedef struct { vehl_pairing pair; size_t N; double complex Z[4]; int st; } dyn_job;

static void *dyn_job_run(void *arg)
{
  dyn_job *j = arg;
  vehl_params p = vehl_params_paper(j->pair, 2.2e-3, 0.2, -0.4, j->N);
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_result *r = vehl_result_alloc(j->N);
  j->st = r ? 0 : -1;
  for (int rep = 0; rep < (j->N < 128 ? 3 : 12) && !j->st; rep++) {
    vehl_workspace *w = vehl_workspace_alloc(j->N);
    j->st = w ? vehl_solve(w, &p, &o, r) : -1;
    /* dense grids plan the compliance column at every frequency: many plans per workspace */
    for (int f = 0; f < (j->N < 128 ? 400 : 1) && !j->st; f++)
      j->st = vehl_dynamics_impedance(w, p.omega_J, j->Z);
    vehl_workspace_free(w);
  }
  vehl_result_free(r);
  return NULL;
}

/* the whirl search and the threshold speed used to switch GSL's process-wide error handler off
   and back around their Brent iterations (a race: another thread's handler could be lost, or its
   GSL errors abort); now they use no GSL root solver. A watcher thread re-installs its own
   handler in a loop and records whether anything else was ever installed meanwhile. */
static void watch_handler(const char *r, const char *f, int l, int e) { (void)r; (void)f; (void)l; (void)e; }
typedef struct { volatile int stop; int switched; long polls; } watch;
static void *watcher(void *arg)
{
  watch *wt = arg;
  gsl_error_handler_t *prev = gsl_set_error_handler(watch_handler);
  while (!wt->stop) {
    if (gsl_set_error_handler(watch_handler) != watch_handler) wt->switched = 1;
    wt->polls++;
  }
  gsl_set_error_handler(prev);
  return NULL;
}
typedef struct { int st, st2; size_t nr; } whirl_job;
static void *whirl_run(void *arg)
{
  whirl_job *j = arg;
  const size_t N = 128;
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2e-5, 0.2, -0.4, N);
  vehl_solver_opts o = vehl_solver_opts_default();
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_whirl R[4];
  vehl_threshold th;
  j->st = vehl_solve(w, &p, &o, r);
  if (!j->st) j->st = vehl_dynamics_whirl(w, p.omega_J, 0, R, 4, &j->nr, NULL);
  if (!j->st) j->st2 = vehl_dynamics_threshold_speed(w, &p, &o, 5.0, &th);
  vehl_result_free(r);
  vehl_workspace_free(w);
  return NULL;
}

static void run_threads_dynamics(void)
{
  {
    watch wt = {0, 0, 0};
    whirl_job j = {-9, -9, 0};
    pthread_t tw;
    int c = pthread_create(&tw, NULL, watcher, &wt);
    whirl_run(&j);
    wt.stop = 1;
    if (!c) pthread_join(tw, NULL);
    check_true("whirl search, threshold speed: GSL's process-wide error handler left alone",
               !c && !j.st && !j.st2 && j.nr >= 1 && wt.polls > 0 && !wt.switched,
               "create %d, status %d %d, %zu roots; %ld polls, switched %d", c, j.st, j.st2, j.nr,
               wt.polls, wt.switched);
  }
  /* GMRES grids (N = 256, 200: the Krylov plans) and a dense one (N = 64: the column's plan at every frequency) */
  dyn_job jobs[2][2] = {{{VEHL_PAIR_HS, 256, {0}, -9}, {VEHL_PAIR_SS, 200, {0}, -9}},
                        {{VEHL_PAIR_SH, 64, {0}, -9}, {VEHL_PAIR_HS, 64, {0}, -9}}};
  for (int c = 0; c < 2; c++) {
    dyn_job seq[2] = {jobs[c][0], jobs[c][1]};
    dyn_job_run(&seq[0]);
    dyn_job_run(&seq[1]);
    pthread_t t[2];
    int c1 = pthread_create(&t[0], NULL, dyn_job_run, &jobs[c][0]);
    int c2 = pthread_create(&t[1], NULL, dyn_job_run, &jobs[c][1]);
    if (!c1) pthread_join(t[0], NULL);
    if (!c2) pthread_join(t[1], NULL);
    double d = 0;
    for (int b = 0; b < 2; b++)
      for (int k = 0; k < 4; k++) d = fmax(d, cabs(jobs[c][b].Z[k] - seq[b].Z[k]));
    char name[120];
    snprintf(name, sizeof name, "two threads, dynamics (N = %zu and %zu): solved, Z as alone",
             jobs[c][0].N, jobs[c][1].N);
    check_true(name, !c1 && !c2 && !jobs[c][0].st && !jobs[c][1].st && !seq[0].st && !seq[1].st &&
                         d == 0,
               "create %d %d, status %d %d, max |Z - Z alone| %.2e", c1, c2, jobs[c][0].st,
               jobs[c][1].st, d);
  }
}

void test_badinput(void)
{
  snprintf(dir, sizeof dir, "%s/vehl-bad-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
  if (!mkdtemp(dir)) snprintf(dir, sizeof dir, "/tmp");
  check_true("badinput: binary present", access(bin(), X_OK) == 0, "%s (set VEHL_BIN)", bin());
  run_catalogue();
  run_equivalences();
  run_faults();
  run_library();
  run_threads();
  run_threads_dynamics();
  if (strstr(dir, "/vehl-bad-")) {
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd)) printf("  (could not remove %s)\n", dir);
  }
}
