/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl: the command line

    vehl [OPTIONS] [CONFIG.ini] [--key=value ...]

Solves one operating point, or a sweep when the configuration has a `[sweep]` section, from an
INI file and/or flags (a flag overrides the file). Everything is validated before any work
(vehl_config.c); the summary goes to stdout, progress of a sweep to stderr, the full result to
HDF5 with `-o` (written under a unique temporary name and renamed, so a failed or interrupted run
leaves no file). `[sweep] method = arclength` (`--method=arclength`) traces the whole curve of
steady states from `from` to `to` through its turning points (vehl_arclength.h) instead of
solving points in turn: one table row per traced point, one line per fold ("fold ..."), the
groups /trace and /folds in the file.

Exit codes: 0 success; 1 the solve stopped (not converged, film collapse, out of the model; for
a sweep: at least one point stopped, the file is still written with every point's status);
2 bad input or usage (nothing is solved, no file is written); 3 input/output failure while
writing the result.
*/
#include "vehl_args.h"
#include "vehl_config.h"
#include "vehl_study_run.h"
#include "vehl_dyncli.h"
#include "vehl_arclength.h"
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

enum { EXIT_OK = 0, EXIT_STOPPED = 1, EXIT_USAGE = 2, EXIT_IO = 3 };

static void usage(FILE *out)
{
  fprintf(out,
          "usage: vehl [OPTIONS] [CONFIG.ini] [--key=value | --key value ...]\n"
          "Solve a journal bearing operating point, or a sweep ([sweep] section), of the vehl\n"
          "model (viscoelastohydrodynamic lubrication, paper Eqs. 14-19).\n\n"
          "Options:\n"
          "  -o, --output FILE   write the full result to FILE (HDF5; via a unique\n"
          "                      temporary FILE.tmp-XXXXXX renamed at the end)\n"
          "      --coefficients FILE   write the dynamic coefficients K, C at the\n"
          "                      [dynamics] frequencies (default synchronous) to FILE\n"
          "                      as CSV, the ROSS layout frequency,kxx,kxy,kyx,kyy,\n"
          "                      cxx,cxy,cyx,cyy (SI per unit length)\n"
          "  -q, --quiet         no progress lines on stderr\n"
          "  -v, --verbose       the solver's progress on stderr: a line per grid level\n"
          "                      and Newton iteration (N, residual, GMRES iterations)\n"
          "      --check         validate the configuration, print it and exit\n"
          "      --resume        a [study]: resume from FILE.ckpt (finished paths kept)\n"
          "      --max-paths=P   a [study]: solve at most P paths now (exit 4; then --resume)\n"
          "  -h, --help          this help (every key with its unit, default and range)\n"
          "  -V, --version       version and source revision\n\n"
          "Exit codes: 0 ok; 1 solve stopped (not converged / film collapse / out of model;\n"
          "a sweep with stopped points still writes its file); 2 bad input or usage;\n"
          "3 I/O error while writing the output.\n\n");
}

/* An interrupted run removes its temporary file: every signal whose default action ends the
   process is caught while the file exists (unlink is async-signal-safe), then re-raised with
   its default action, so the parent sees the signal. A signal the caller ignores (nohup: SIGHUP;
   `cmd &` in a script: SIGINT) stays ignored. */
static char tmp_path[1100], csv_tmp[1100];
static volatile sig_atomic_t have_tmp;
/* while vehl_io_create makes the file (a unique name, mkstemp) its name is not known yet: a
   signal then is only recorded, and acted on once the name is (the handler may run on any
   thread of the process, e.g. a BLAS worker, so blocking it on this thread is not enough) */
static volatile sig_atomic_t creating, pending;
static void crash_message(void);
static void on_signal(int sig)
{
  if (creating) { pending = sig; return; }
  if (have_tmp) unlink(tmp_path);
  if (csv_tmp[0]) unlink(csv_tmp);
  if (sig == SIGSEGV || sig == SIGBUS || sig == SIGFPE || sig == SIGILL || sig == SIGABRT)
    crash_message(); /* one deferred by on_crash while the file was being made */
  signal(sig, SIG_DFL);
  raise(sig);
  _exit(128 + sig);
}

static const int caught[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGUSR1, SIGUSR2,
                             SIGALRM, SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF};

/* A crash (a bug: SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) removes the temporary files too, says
   so on stderr, and hands the signal to the handler that was there before (the default, or a
   sanitizer's, which then reports): for a fault, returning re-executes the faulting instruction;
   abort() re-raises by itself. A segmentation fault left FILE.tmp-XXXXXX behind (found by an
   audit, session 9). */
static const int crash[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
static void crash_message(void)
{
  static const char msg[] = "vehl: fatal signal (a bug in vehl; please report it): the "
                            "temporary output removed\n";
  if (write(2, msg, sizeof msg - 1) < 0) { /* nothing more can be done */ }
}
static struct sigaction crash_old[sizeof crash / sizeof *crash];
static void on_crash(int sig, siginfo_t *si, void *uc)
{
  (void)uc;
  /* sent (not a fault) while the file is being made, its name not known yet: acted on once it
     is, as the other signals (on_signal); the disposition is the default now (SA_RESETHAND) */
  if (creating && si && si->si_code <= 0) { pending = sig; return; }
  if (have_tmp) unlink(tmp_path);
  if (csv_tmp[0]) unlink(csv_tmp);
  crash_message();
  for (size_t k = 0; k < sizeof crash / sizeof *crash; k++)
    if (crash[k] == sig) sigaction(sig, &crash_old[k], NULL);
  if (!si || si->si_code <= 0) raise(sig); /* sent (kill, abort's raise): deliver it now */
}

static void catch_signals(void)
{
  for (size_t k = 0; k < sizeof crash / sizeof *crash; k++) {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_crash;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND | SA_SIGINFO;
    sigaction(crash[k], &sa, &crash_old[k]);
  }
  const int *sigs = caught;
  for (size_t k = 0; k < sizeof caught / sizeof *caught; k++) {
    struct sigaction old, sa;
    if (sigaction(sigs[k], NULL, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t j = 0; j < sizeof caught / sizeof *caught; j++) sigaddset(&sa.sa_mask, sigs[j]);
    sigaction(sigs[k], &sa, NULL);
  }
}

/* stdout is a result too: a summary that could not be written is an I/O failure (exit 3) */
static int stdout_failed(void)
{
  if (fflush(stdout) == 0 && !ferror(stdout)) return 0;
  fprintf(stderr, "vehl: cannot write the standard output: %s\n", strerror(errno ? errno : EIO));
  return 1;
}

static int bad(const char *fmt, const char *a, const char *b)
{
  fprintf(stderr, "vehl: ");
  fprintf(stderr, fmt, a, b);
  fprintf(stderr, "\n(try vehl --help)\n");
  return EXIT_USAGE;
}

/* the output's directory must exist and be writable: checked before any work */
static int check_output(const char *what, const char *path)
{
  char dir[1024], fmt[160];
  if (!*path) return bad(strcat(strcpy(fmt, what), " = '%s': empty file name%s"), path, "");
  if (strlen(path) >= sizeof dir - 8)
    return bad(strcat(strcpy(fmt, what), " = %s: path too long%s"), path, "");
  struct stat sb;
  if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode))
    return bad(strcat(strcpy(fmt, what), " = %s: is a directory%s"), path, "");
  /* the result is written beside it and renamed over it: a device, FIFO or socket would be
     replaced by a regular file (run as root, -o /dev/null replaced /dev/null; audit, session 9) */
  if (stat(path, &sb) == 0 && !S_ISREG(sb.st_mode))
    return bad(strcat(strcpy(fmt, what), " = %s: not a regular file (a device, FIFO or socket, "
                      "which the result renamed over its path would replace): refused%s"),
               path, "");
  snprintf(dir, sizeof dir, "%s", path);
  char *sl = strrchr(dir, '/');
  if (!sl) strcpy(dir, ".");
  else if (sl == dir) dir[1] = '\0';
  else *sl = '\0';
  if (stat(dir, &sb) != 0 || !S_ISDIR(sb.st_mode))
    return bad(strcat(strcpy(fmt, what), " = %s: directory %s does not exist"), path, dir);
  if (access(dir, W_OK) != 0)
    return bad(strcat(strcpy(fmt, what), " = %s: directory %s is not writable"), path, dir);
  return 0;
}

/* a quantity as printed: angles in degrees */
static double shown(int q, double v)
{
  return strcmp(vehl_quantities[q].unit, "rad") ? v : v * 180 / M_PI;
}

/* the summary of a single solve: the VEHL_QF_SUMMARY quantities of vehl_quantity.h */
static void summary(const vehl_params *p, const vehl_result *r)
{
  printf("status = 0 (%s)\n", vehl_strerror(0));
  for (int q = 0; q < VEHL_NQ; q++) {
    const vehl_quantity *Q = &vehl_quantities[q];
    if (!(Q->flags & VEHL_QF_SUMMARY)) continue;
    const char *u = !strcmp(Q->unit, "rad") ? "deg" : strcmp(Q->unit, "1") ? Q->unit : "";
    printf("%s = %.10g%s%s\n", Q->name, shown(q, vehl_quantity_get(r, q)), *u ? " " : "", u);
    if (q == VEHL_Q_H_MIN) printf("h_min/c = %.10g\n", r->h_min / p->c);
  }
  if (p->cavitation == VEHL_CAV_JFO) { /* issue 14: the film-fraction facts */
    printf("cavitation = jfo (mass-conserving; flooded groove %.4g deg wide at %.4g Pa)\n",
           p->supply_width * 180 / M_PI, p->supply_pressure);
    printf("theta_rupture = %.10g deg\n", r->theta_rupture * 180 / M_PI);
    printf("theta_reformation = %.10g deg\n", r->theta_reform * 180 / M_PI);
    printf("cavitated_fraction = %.10g\n", r->cavitated_fraction);
    printf("film_fraction_min = %.10g\n", r->film_fraction_min);
    printf("cavities = %d\n", r->cavities);
    printf("q_through_groove = %.10g m^2/s\n", r->q_through);
    printf("q_groove_net = %.3g m^2/s (no side leakage: zero in a steady state; mass balance)\n",
           r->q_groove);
  }
  if (r->stats.supply_steps)
    printf("path = the load at the supply opposite it, then %zu warm steps in theta_supply (the "
           "load continuation at this supply angle failed)\n", r->stats.supply_steps);
  printf("iterations = %zu\n", r->stats.iterations);
  printf("residual = %.3g\n", r->stats.residual);
  /* the paper's n = 1 term, g_1 = -(3/4) ln R_B at nu = 1/2 with R_B in metres, changes sign at
     R_B = 1 m: there its hysteresis is negative (MODEL.md s. 7; audit, session 10) */
  if (p->n1 == VEHL_N1_PAPER && (r->chi_vB < r->chi_vB_no_n1 || r->chi_vJ < r->chi_vJ_no_n1))
    fprintf(stderr, "vehl: warning: n1 = paper: the n = 1 term's hysteresis is negative here "
            "(chi_vB - chi_vB_no_n1 = %.3g, chi_vJ - chi_vJ_no_n1 = %.3g): the paper's term uses "
            "lengths in metres and changes sign at a radius of 1 m (R_B = %g m); n1 = physical "
            "refers it to the housing and the journal's own radius\n",
            r->chi_vB - r->chi_vB_no_n1, r->chi_vJ - r->chi_vJ_no_n1, p->R_B);
}

/* [case] accuracy: vehl_solve_accuracy picks N, the tolerance, the Prony terms and the rigid
   bodies; the summary and the file's solution group carry its model card (vehl_model.h).
   Returns 1 if the solve stopped (an estimate above its target included). */
static int accuracy_solve(const vehl_run *run, vehl_file *f, int *io)
{
  vehl_accuracy a = vehl_accuracy_default();
  a.rtol = run->accuracy;
  for (int q = 0; q < VEHL_MODEL_NQ; q++) a.q_rtol[q] = run->accuracy_q[q];
  vehl_result *r = NULL;
  vehl_model_card card;
  vehl_clear_error();
  int st = vehl_solve_accuracy(&run->par, &run->opt, &a, &r, &card);
  if (st) {
    /* a result whose estimate stays above its target at Nmax is refused as that, not as an
       iteration limit (vehl_solve_accuracy returns VEHL_EMAXITER with its best grid) */
    const char *why = r && st == VEHL_EMAXITER && !card.met
                          ? "accuracy target not met (an estimated error above its target at Nmax)"
                          : vehl_strerror(st);
    fprintf(stderr, "vehl: solve stopped: %s (status %d)%s%s\n", why, st,
            vehl_last_error()[0] ? ": " : "", vehl_last_error());
    printf("status = %d (%s)\n", st, why);
    if (st > 0) vehl_model_card_print(stdout, "model.", &card); /* what was tried, refused */
    vehl_result_free(r);
    return 1;
  }
  vehl_params p = run->par;
  p.N = card.N;
  summary(&p, r);
  vehl_model_card_print(stdout, "model.", &card);
  if (f) {
    *io |= vehl_io_write_solution(f, "/solution", &p, r);
    *io |= vehl_model_card_write(f, "/solution", &card);
  }
  vehl_result_free(r);
  return 0;
}

/* the sweep table: x, status and the VEHL_QF_ROW quantities */
static void sweep_header(const vehl_run *run)
{
  printf("# sweep of %s [%s], %zu points\n# %-12s %6s", run->sweep_key, run->sweep_unit, run->n,
         "x", "status");
  for (int q = 0; q < VEHL_NQ; q++)
    if (vehl_quantities[q].flags & VEHL_QF_ROW) printf(" %12s", vehl_quantities[q].name);
  printf("\n");
}

static void sweep_row(const vehl_sweep *s, size_t i)
{
  printf("%-14.8g %6d", s->x[i], s->status[i]);
  for (int q = 0; q < VEHL_NQ; q++)
    if (vehl_quantities[q].flags & VEHL_QF_ROW) printf(" %12.6g", shown(q, s->q[q][i]));
  printf("\n");
}

/* after each sweep point: its table row on stdout, progress on stderr */
typedef struct {
  const vehl_run *run;
  const vehl_sweep *sw;
  int quiet, tty;
} progress_ctx;

static void progress(size_t i, size_t n, double x, int st, void *ctx)
{
  const progress_ctx *c = ctx;
  sweep_row(c->sw, i);
  if (!c->quiet) {
    fprintf(stderr, "%svehl: point %zu/%zu %s = %g: %s (%.0f iterations)%s", c->tty ? "\r" : "",
            i + 1, n, c->run->sweep_key, x, vehl_strerror(st), c->sw->iterations[i],
            c->tty ? "\033[K" : "\n");
    if (st && c->tty) fputc('\n', stderr); /* keep the stopped points on the terminal */
  }
  vehl_clear_error();
}

/* ---------------------------------------------------------------- [sweep] method = arclength
   The parameters at a value x of the swept key: the two resolved ends (x0, x1) interpolated in
   the load and the speeds, which are affine in every key an arclength trace accepts (F, W, w_J,
   w_B, omega_J, omega_B; vehl_config.c). The setter has no context argument: the ends are
   static (one trace per run). */
static vehl_params arc_p0, arc_p1;
static double arc_x0, arc_x1;

static void arc_set(vehl_params *p, double x)
{
  const double u = (x - arc_x0) / (arc_x1 - arc_x0);
  *p = arc_p0;
  p->W = arc_p0.W + u * (arc_p1.W - arc_p0.W);
  p->omega_B = arc_p0.omega_B + u * (arc_p1.omega_B - arc_p0.omega_B);
  p->omega_J = arc_p0.omega_J + u * (arc_p1.omega_J - arc_p0.omega_J);
}

/* The trace: a table row per point on stdout (x, branch, reachable, the VEHL_QF_ROW
   quantities), one line per turning point ("fold ..."), the HDF5 groups /trace (every point:
   x, arclength, dx/ds, reachable, branch, is_fold, residual, every quantity of the table
   vehl_quantity.h, the parameters) and /folds. Returns the trace's status. */
static int run_trace(vehl_workspace *ws, const vehl_run *run, int quiet, vehl_file *f, int *io)
{
  arc_p0 = run->points[0];
  arc_p1 = run->points[1];
  arc_x0 = run->x[0];
  arc_x1 = run->x[1];
  vehl_arclength_opts ao = vehl_arclength_opts_default();
  ao.max_points = 1000;
  ao.quiet = 1; /* the folds are said here, on stdout */
  ao.verbose = 0;
  vehl_trace *t = vehl_trace_alloc(run->par.N, ao.max_points);
  if (!t) { fprintf(stderr, "vehl: out of memory\n"); return VEHL_ENOMEM; }
  if (!quiet)
    fprintf(stderr, "vehl: arclength trace of %s from %g to %g\n", run->sweep_key, arc_x0, arc_x1);
  vehl_clear_error();
  int st = vehl_arclength_run(ws, &run->par, arc_set, arc_x0, arc_x1, &run->opt, &ao, t);
  const char *msg = vehl_last_error();
  printf("# arclength trace of %s [%s] from %g to %g: %zu points\n# %-12s %6s %9s", run->sweep_key,
         run->sweep_unit, arc_x0, arc_x1, t->n, "x", "branch", "reachable");
  for (int q = 0; q < VEHL_NQ; q++)
    if (vehl_quantities[q].flags & VEHL_QF_ROW) printf(" %12s", vehl_quantities[q].name);
  printf("\n");
  for (size_t i = 0; i < t->n; i++) {
    printf("%-14.10g %6d %9d", t->lambda[i], t->branch[i], t->reachable[i]);
    for (int q = 0; q < VEHL_NQ; q++)
      if (vehl_quantities[q].flags & VEHL_QF_ROW) printf(" %12.6g", shown(q, t->q[q][i]));
    printf("\n");
  }
  for (size_t j = 0; j < t->nfold; j++) {
    const vehl_fold *fd = &t->fold[j];
    printf("fold %zu at %s = %.10g%s%s (located to %.1e): h_min/c = %.6g, p_max = %.6g Pa, chi_B = "
           "%.6g; branch %d meets branch %d\n", j + 1, run->sweep_key, fd->lambda,
           strcmp(run->sweep_unit, "1") ? " " : "", strcmp(run->sweep_unit, "1") ? run->sweep_unit : "",
           fd->lambda_change, fd->h_min / run->par.c, fd->p_max, fd->chi_B, fd->branch_before,
           fd->branch_after);
  }
  if (st)
    fprintf(stderr, "vehl: the arclength trace stopped before %s = %g: %s (status %d)%s%s\n",
            run->sweep_key, arc_x1, vehl_strerror(st), st, msg[0] ? ": " : "", msg);
  printf("# %zu fold(s); %s %s = %g\n", t->nfold, t->reached ? "reached" : "did not reach",
         run->sweep_key, arc_x1);
  if (f && t->n) {
    /* the points as a sweep (x, quantities, residual, iterations, parameters) */
    vehl_sweep *s = vehl_sweep_alloc(t->n);
    if (!s) { vehl_trace_free(t); *io = 1; return st; }
    for (size_t i = 0; i < t->n; i++) {
      s->x[i] = t->lambda[i];
      s->status[i] = 0;
      s->residual[i] = t->residual[i];
      s->iterations[i] = t->iterations[i];
      for (int q = 0; q < VEHL_NQ; q++) s->q[q][i] = t->q[q][i];
      arc_set(&s->par[i], t->lambda[i]);
    }
    /* a trace never jumps: no sweep branch tracking, its own branch index below */
    free(s->branch); free(s->jumped); free(s->departure);
    s->branch = NULL; s->jumped = NULL; s->departure = NULL;
    *io |= vehl_io_write_sweep(f, "/trace", s, run->sweep_unit);
    vehl_sweep_free(s);
    *io |= vehl_io_attr_string(f, "/trace", "parameter", run->sweep_key);
    *io |= vehl_io_attr_string(f, "/trace", "method", "arclength");
    *io |= vehl_io_write_array(f, "/trace", "s", t->s, t->n, "1");
    *io |= vehl_io_write_array(f, "/trace", "dx_ds", t->dlds, t->n, run->sweep_unit);
    *io |= vehl_io_write_int_array(f, "/trace", "reachable", t->reachable, t->n);
    *io |= vehl_io_write_int_array(f, "/trace", "branch", t->branch, t->n);
    *io |= vehl_io_write_int_array(f, "/trace", "is_fold", t->is_fold, t->n);
    *io |= vehl_io_write_array(f, "/trace", "cavitated_arcs", t->cavitated, t->n, "1");
    *io |= vehl_io_write_array(f, "/trace", "pressurised_zones", t->zones, t->n, "1");
    *io |= vehl_io_attr_double(f, "/trace", "reached", (double)t->reached, "1");
    *io |= vehl_io_attr_double(f, "/trace", "trace_status", (double)st, "1");
    *io |= vehl_io_attr_double(f, "/trace", "folds", (double)t->nfold, "1");
    if (t->nfold) {
      double fx[VEHL_TRACE_MAX_FOLDS], fh[VEHL_TRACE_MAX_FOLDS], fp[VEHL_TRACE_MAX_FOLDS],
             fc[VEHL_TRACE_MAX_FOLDS], fa[VEHL_TRACE_MAX_FOLDS];
      int fi[VEHL_TRACE_MAX_FOLDS], fb[VEHL_TRACE_MAX_FOLDS], fn[VEHL_TRACE_MAX_FOLDS];
      for (size_t j = 0; j < t->nfold; j++) {
        fx[j] = t->fold[j].lambda; fh[j] = t->fold[j].h_min; fp[j] = t->fold[j].p_max;
        fc[j] = t->fold[j].chi_B; fa[j] = t->fold[j].lambda_change;
        fi[j] = (int)t->fold[j].index; fb[j] = t->fold[j].branch_before;
        fn[j] = t->fold[j].branch_after;
      }
      *io |= vehl_io_write_array(f, "/folds", "x", fx, t->nfold, run->sweep_unit);
      *io |= vehl_io_write_array(f, "/folds", "x_accuracy", fa, t->nfold, run->sweep_unit);
      *io |= vehl_io_write_array(f, "/folds", "h_min", fh, t->nfold, "m");
      *io |= vehl_io_write_array(f, "/folds", "p_max", fp, t->nfold, "Pa");
      *io |= vehl_io_write_array(f, "/folds", "chi_B", fc, t->nfold, "1");
      *io |= vehl_io_write_int_array(f, "/folds", "index", fi, t->nfold);
      *io |= vehl_io_write_int_array(f, "/folds", "branch_before", fb, t->nfold);
      *io |= vehl_io_write_int_array(f, "/folds", "branch_after", fn, t->nfold);
      *io |= vehl_io_attr_string(f, "/folds", "parameter", run->sweep_key);
    }
  }
  vehl_trace_free(t);
  return st;
}

/* -o must not name the configuration file itself (it would be replaced by the result) */
static int same_file(const char *a, const char *b)
{
  struct stat sa, sb;
  return a && b && stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

/* the directory part of path resolved (realpath) and its last component, into out; 0 if the
   directory does not resolve */
static int resolved_name(const char *path, char *out, size_t nout)
{
  const char *slash = strrchr(path, '/');
  char dir[4096];
  const size_t nd = slash ? (size_t)(slash - path) : 0;
  if (nd >= sizeof dir) return 0;
  if (slash) { memcpy(dir, path, nd); dir[nd] = '\0'; }
  char *rd = realpath(slash ? (nd ? dir : "/") : ".", NULL);
  if (!rd) return 0;
  const int n = snprintf(out, nout, "%s/%s", rd, slash ? slash + 1 : path);
  free(rd);
  return n > 0 && (size_t)n < nout;
}

/* two output paths naming one file however spelt (./x.h5, an absolute path, a symlink): by
   device and inode when both exist, else by the resolved directory and the name */
static int same_target(const char *a, const char *b)
{
  if (!a || !b) return 0;
  if (!strcmp(a, b)) return 1;
  struct stat sa, sb;
  const int ea = stat(a, &sa) == 0, eb = stat(b, &sb) == 0;
  if (ea && eb) return same_file(a, b);
  if (ea != eb) return 0;
  char ra[8192], rb[8192];
  return resolved_name(a, ra, sizeof ra) && resolved_name(b, rb, sizeof rb) && !strcmp(ra, rb);
}

int main(int argc, char **argv)
{
  vehl_args args;
  vehl_config *cfg = vehl_config_alloc();
  int pst = vehl_args_parse(&args, argc, argv);
  if (!cfg || pst == -2) { fprintf(stderr, "vehl: out of memory\n"); return EXIT_USAGE; }
  const char *config = args.config, *output = args.output, *coeffs = args.coefficients;
  const int quiet = args.quiet, check_only = args.check_only, resume = args.resume;
  const long max_paths = args.max_paths;
  const size_t nflags = args.nflags;
  const char **fkey = args.key, **fval = args.val;
  int rc = EXIT_OK;
  if (argc < 2) { /* a bare `vehl` is a question, not a request for the default solve */
    usage(stderr);
    fprintf(stderr, "vehl: no configuration file or --key=value given (vehl --help lists the keys)\n");
    rc = EXIT_USAGE;
  } else if (pst) rc = bad("%s%s", args.err, "");
  else if (args.help) {
    usage(stdout);
    vehl_config_help(stdout);
    rc = stdout_failed() ? EXIT_IO : -1;
  } else if (args.version) {
    printf("vehl %s (revision %s)\n", VEHL_VERSION, vehl_revision());
    rc = stdout_failed() ? EXIT_IO : -1;
  }
  vehl_run run;
  memset(&run, 0, sizeof run);
  if (rc == EXIT_OK && config && vehl_config_read_file(cfg, config)) rc = EXIT_USAGE;
  for (size_t k = 0; k < nflags && rc == EXIT_OK; k++)
    if (vehl_config_set_flag(cfg, fkey[k], fval[k])) rc = EXIT_USAGE;
  if (rc == EXIT_OK && vehl_config_resolve(cfg, &run)) rc = EXIT_USAGE;
  if (rc == EXIT_USAGE && vehl_config_error(cfg)[0])
    fprintf(stderr, "vehl: %s\n", vehl_config_error(cfg));
  if (rc == EXIT_OK && output && same_file(output, config))
    rc = bad("output = %s is the configuration file %s: refused (it would be overwritten)",
             output, config);
  if (rc == EXIT_OK && output) rc = check_output("output", output);
  if (rc == EXIT_OK && coeffs && (run.n || run.study))
    rc = bad("--coefficients %s: the dynamic coefficients apply to a single solve, not to a "
             "[sweep] or [study]%s", coeffs, "");
  if (rc == EXIT_OK && coeffs && run.accuracy > 0)
    rc = bad("--coefficients %s: the dynamic coefficients need a fixed grid (case.N), not "
             "case.accuracy, which picks the model for the steady quantities only%s", coeffs, "");
  if (rc == EXIT_OK && coeffs && run.par.mode != VEHL_MODE_EHL)
    rc = bad("--coefficients %s: the dynamic coefficients need a lubricated contact (mode = "
             "ehl)%s", coeffs, "");
  if (rc == EXIT_OK && (coeffs || run.dynamics) && run.par.cavitation == VEHL_CAV_JFO)
    rc = bad("case.cavitation = jfo: the dynamic coefficients (%s) need cavitation = reynolds "
             "or none (the mass-conserving film has no linearisation here: paper/MODEL.md s. 8)%s",
             coeffs ? "--coefficients" : "[dynamics]", "");
  if (rc == EXIT_OK && coeffs && (same_file(coeffs, config) || same_target(coeffs, output)))
    rc = bad("--coefficients %s: is the configuration file or the output %s: refused", coeffs,
             same_file(coeffs, config) ? config : output);
  if (rc == EXIT_OK && coeffs) rc = check_output("coefficients", coeffs);
  /* the configuration as read, whatever its length (stored in the file's "config" attribute) */
  size_t dlen = vehl_config_dump(cfg, NULL, 0);
  char *dump = malloc(dlen + 1);
  if (!dump) { fprintf(stderr, "vehl: out of memory\n"); return EXIT_USAGE; }
  vehl_config_dump(cfg, dump, dlen + 1);
  if (rc == EXIT_OK && check_only) {
    fputs(dump, stdout);
    if (run.arclength)
      printf("# configuration valid: arclength trace of %s from %g to %g\n", run.sweep_key,
             run.x[0], run.x[1]);
    else
      printf("# configuration valid: %s%s%zu point(s)\n", run.n ? "sweep of " : "",
             run.n ? run.sweep_key : "", run.n ? run.n : 1);
    rc = stdout_failed() ? EXIT_IO : -1;
  }
  if (rc == EXIT_OK && (resume || max_paths) && !run.study)
    rc = bad("--resume and --max-paths apply to a [study] only%s%s", "", "");
  if (rc == EXIT_OK && run.study) { /* a [study]: vehl_study_run.c */
    rc = study_serial(cfg, &run, output, quiet, resume, max_paths, dump);
    if (rc == EXIT_OK) rc = -1;
  }
  vehl_args_free(&args);
  vehl_config_free(cfg);
  if (rc != EXIT_OK) { free(dump); vehl_run_free(&run); return rc < 0 ? EXIT_OK : rc; }

  /* ------------------------------------------------------------------ the work */
  const size_t N = run.par.N;
  vehl_workspace *ws = vehl_workspace_alloc(N);
  vehl_result *res = vehl_result_alloc(N);
  vehl_sweep *sw = run.n ? vehl_sweep_alloc(run.n) : NULL;
  if (!ws || !res || (run.n && !sw)) {
    fprintf(stderr, "vehl: out of memory (N = %zu)\n", N);
    free(dump);
    vehl_run_free(&run);
    return EXIT_STOPPED;
  }
  vehl_file *f = NULL;
  if (output) {
    creating = 1;
    catch_signals();
    f = vehl_io_create(output, "vehl");
    if (f) {
      /* the unique temporary name (mkstemp in vehl_io): removed by any terminating signal */
      snprintf(tmp_path, sizeof tmp_path, "%s", vehl_io_tmp_path(f));
      have_tmp = 1;
    }
    creating = 0;
    if (pending) on_signal(pending); /* a signal that came while the file was being made */
    if (!f) {
      fprintf(stderr, "vehl: %s\n", vehl_last_error());
      free(dump);
      vehl_run_free(&run);
      vehl_result_free(res);
      vehl_workspace_free(ws);
      vehl_sweep_free(sw);
      return EXIT_IO;
    }
  }
  int stopped = 0, io = 0, refused = 0;
  vehl_dyncli dyn;
  memset(&dyn, 0, sizeof dyn);
  if (!run.n && run.accuracy > 0) { /* issue 18: the package picks the model */
    stopped = accuracy_solve(&run, f, &io);
  } else if (!run.n) {
    vehl_clear_error();
    run.opt.verbose = args.verbose;
    int st = vehl_solve(ws, &run.par, &run.opt, res);
    if (st) {
      fprintf(stderr, "vehl: solve stopped: %s (status %d) after %zu iterations, residual %.3g%s%s\n",
              vehl_strerror(st), st, res->stats.iterations, res->stats.residual,
              vehl_last_error()[0] ? ": " : "", vehl_last_error());
      printf("status = %d (%s)\n", st, vehl_strerror(st));
      stopped = 1;
    } else {
      summary(&run.par, res);
      if (f) io |= vehl_io_write_solution(f, "/solution", &run.par, res);
      /* [dynamics] or --coefficients: K(Omega), C(Omega) about this steady state */
      if (run.dynamics || coeffs) {
        vehl_clear_error();
        int sd = vehl_dyncli_compute(ws, &run, &dyn);
        if (sd == VEHL_EINVAL) { /* a request the model cannot answer (too small a frequency, a
                                    cavitation model without a linearisation): bad input */
          fprintf(stderr, "vehl: dynamics.frequencies%s: %s\n",
                  run.freq_synchronous ? " = synchronous (Omega = omega_J, the default)" : "",
                  vehl_last_error());
          stopped = refused = 1;
        } else if (sd) {
          fprintf(stderr, "vehl: dynamic coefficients stopped: %s (status %d)%s%s\n",
                  vehl_strerror(sd), sd, vehl_last_error()[0] ? ": " : "", vehl_last_error());
          stopped = 1;
        } else {
          if (dyn.lund_status > 0)
            fprintf(stderr, "vehl: Lund's analysis refused (the coefficients stand): %s\n",
                    dyn.lund_msg);
          const double eK = vehl_dyncli_est_max(&dyn, 0), eC = vehl_dyncli_est_max(&dyn, 1);
          if (fmax(eK, eC) > VEHL_DYNCLI_EST_WARN)
            fprintf(stderr, "vehl: warning: the dynamic coefficients are not resolved on N = %zu "
                    "arcs: they change by %.2g (K) and %.2g (C) of their largest from N/2 (the "
                    "summary's err_K, err_C per frequency); raise case.N\n", run.par.N, eK, eC);
          vehl_dyncli_print(stdout, &dyn);
          if (f) io |= vehl_dyncli_write_h5(f, "/solution/dynamics", &dyn);
          if (coeffs && vehl_dyncli_write_csv(coeffs, &dyn, csv_tmp, sizeof csv_tmp)) {
            fprintf(stderr, "vehl: %s\n", vehl_last_error());
            if (f) { vehl_io_close(f, 0); tmp_path[0] = '\0'; f = NULL; }
            free(dump);
            vehl_dyncli_free(&dyn);
            vehl_result_free(res);
            vehl_workspace_free(ws);
            vehl_run_free(&run);
            return EXIT_IO;
          }
        }
      }
    }
  } else if (run.arclength) {
    stopped = run_trace(ws, &run, quiet, f, &io) != 0;
  } else {
    progress_ctx pc = {&run, sw, quiet, isatty(2)};
    sweep_header(&run);
    vehl_clear_error();
    /* warm start from the previous converged point; after a stop start afresh */
    int nf = vehl_sweep_run_points(ws, run.points, run.x, run.n, &run.opt, sw, progress, &pc);
    if (nf < 0) { /* the points were validated by vehl_config: not expected */
      fprintf(stderr, "vehl: sweep refused: %s\n", vehl_last_error());
      stopped = (int)run.n;
    } else stopped = nf;
    int tty = pc.tty;
    if (!quiet && tty) fputc('\n', stderr);
    if (stopped) fprintf(stderr, "vehl: %d of %zu points stopped (status recorded)\n", stopped, run.n);
    if (f) {
      io |= vehl_io_write_sweep(f, "/sweep", sw, run.sweep_unit);
      io |= vehl_io_attr_string(f, "/sweep", "parameter", run.sweep_key);
    }
  }
  int code = refused ? EXIT_USAGE : stopped ? EXIT_STOPPED : EXIT_OK;
  if (stdout_failed()) { code = EXIT_IO; io = 1; } /* and no file: the run did not complete */
  int csv_ok = code == EXIT_OK; /* the CSV is renamed into place only when the whole run
                                   succeeded, its standard output included */
  if (f) {
    io |= vehl_io_attr_string(f, "/", "config", dump);
    if (run.E_ref == run.E_ref) io |= vehl_io_attr_double(f, "/", "E_ref", run.E_ref, "Pa");
    io |= vehl_io_attr_double(f, "/", "tau", run.tau, "s");
    /* a stopped single solve leaves no result file; a sweep keeps its statuses */
    int commit = !io && (run.n || !stopped);
    int cs = vehl_io_close(f, commit);
    have_tmp = 0;
    if ((io && code != EXIT_IO) || cs) {
      fprintf(stderr, "vehl: %s\n", vehl_last_error()[0] ? vehl_last_error() : "HDF5 write failed");
      code = EXIT_IO;
      csv_ok = 0;
    }
  }
  if (coeffs && vehl_dyncli_csv_close(coeffs, csv_tmp, csv_ok)) {
    fprintf(stderr, "vehl: %s\n", vehl_last_error());
    code = EXIT_IO;
  }
  csv_tmp[0] = '\0';
  vehl_dyncli_free(&dyn);
  free(dump);
  vehl_sweep_free(sw);
  vehl_result_free(res);
  vehl_workspace_free(ws);
  vehl_run_free(&run);
  return code;
}
