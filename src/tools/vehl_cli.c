/*
# vehl: the command line

    vehl [OPTIONS] [CONFIG.ini] [--key=value ...]

Solves one operating point, or a sweep when the configuration has a `[sweep]` section, from an
INI file and/or flags (a flag overrides the file). Everything is validated before any work
(vehl_config.c); the summary goes to stdout, progress of a sweep to stderr, the full result to
HDF5 with `-o` (written under a temporary name and renamed, so a failed or interrupted run
leaves no file).

Exit codes: 0 success; 1 the solve stopped (not converged, film collapse, out of the model; for
a sweep: at least one point stopped, the file is still written with every point's status);
2 bad input or usage (nothing is solved, no file is written); 3 input/output failure while
writing the result.
*/
#include "vehl_args.h"
#include "vehl_config.h"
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
          "  -o, --output FILE   write the full result to FILE (HDF5; via FILE.tmp)\n"
          "  -q, --quiet         no progress lines on stderr\n"
          "      --check         validate the configuration, print it and exit\n"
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
static char tmp_path[1100];
static volatile sig_atomic_t have_tmp;
static void on_signal(int sig)
{
  if (have_tmp) unlink(tmp_path);
  signal(sig, SIG_DFL);
  raise(sig);
  _exit(128 + sig);
}

static void catch_signals(void)
{
  static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGUSR1, SIGUSR2,
                             SIGALRM, SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF};
  for (size_t k = 0; k < sizeof sigs / sizeof *sigs; k++) {
    struct sigaction old, sa;
    if (sigaction(sigs[k], NULL, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t j = 0; j < sizeof sigs / sizeof *sigs; j++) sigaddset(&sa.sa_mask, sigs[j]);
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
static int check_output(const char *path)
{
  char dir[1024];
  if (!*path) return bad("output = '%s': empty file name%s", path, "");
  if (strlen(path) >= sizeof dir - 8) return bad("output = %s: path too long%s", path, "");
  struct stat sb;
  if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode))
    return bad("output = %s: is a directory%s", path, "");
  snprintf(dir, sizeof dir, "%s", path);
  char *sl = strrchr(dir, '/');
  if (!sl) strcpy(dir, ".");
  else if (sl == dir) dir[1] = '\0';
  else *sl = '\0';
  if (stat(dir, &sb) != 0 || !S_ISDIR(sb.st_mode))
    return bad("output = %s: directory %s does not exist", path, dir);
  if (access(dir, W_OK) != 0) return bad("output = %s: directory %s is not writable", path, dir);
  return 0;
}

static void summary(const vehl_params *p, const vehl_result *r)
{
  const double d = 180 / M_PI;
  printf("status = 0 (%s)\n", vehl_strerror(0));
  printf("eps = %.10g\n", r->eps);
  printf("attitude = %.10g deg\n", r->attitude * d);
  printf("h_min = %.10g m\n", r->h_min);
  printf("h_min/c = %.10g\n", r->h_min / p->c);
  printf("theta_h_min = %.10g deg\n", r->theta_h_min * d);
  printf("p_max = %.10g Pa\n", r->p_max);
  printf("theta_p_max = %.10g deg\n", r->theta_p_max * d);
  printf("chi_B = %.10g\n", r->chi_B);
  printf("chi_J = %.10g\n", r->chi_J);
  printf("chi_vB = %.10g\n", r->chi_vB);
  printf("chi_vB_no_n1 = %.10g\n", r->chi_vB_no_n1);
  printf("chi_vJ = %.10g\n", r->chi_vJ);
  printf("chi_vJ_no_n1 = %.10g\n", r->chi_vJ_no_n1);
  printf("iterations = %zu\n", r->stats.iterations);
  printf("residual = %.3g\n", r->stats.residual);
}

static void sweep_row(const vehl_sweep *s, size_t i)
{
  printf("%-14.8g %6d %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g\n", s->x[i],
         s->status[i], s->eps[i], s->attitude[i] * 180 / M_PI, s->h_min[i], s->p_max[i],
         s->chi_B[i], s->chi_J[i], s->chi_vB[i], s->chi_vB_no_n1[i]);
}

static void sweep_store(vehl_sweep *s, size_t i, double x, int st, const vehl_result *r)
{
  s->x[i] = x;
  s->status[i] = st;
  s->iterations[i] = (double)r->stats.iterations;
  s->residual[i] = r->stats.residual;
  const double nan = NAN;
  int ok = st == 0;
  s->eps[i] = ok ? r->eps : nan;
  s->attitude[i] = ok ? r->attitude : nan;
  s->h_min[i] = ok ? r->h_min : nan;
  s->p_max[i] = ok ? r->p_max : nan;
  s->theta_p_max[i] = ok ? r->theta_p_max : nan;
  s->theta_h_min[i] = ok ? r->theta_h_min : nan;
  s->chi_B[i] = ok ? r->chi_B : nan;
  s->chi_J[i] = ok ? r->chi_J : nan;
  s->chi_vB[i] = ok ? r->chi_vB : nan;
  s->chi_vJ[i] = ok ? r->chi_vJ : nan;
  s->chi_vB_no_n1[i] = ok ? r->chi_vB_no_n1 : nan;
  s->hersey[i] = ok ? r->hersey : nan;
}

int main(int argc, char **argv)
{
  vehl_args args;
  vehl_config *cfg = vehl_config_alloc();
  int pst = vehl_args_parse(&args, argc, argv);
  if (!cfg || pst == -2) { fprintf(stderr, "vehl: out of memory\n"); return EXIT_USAGE; }
  const char *config = args.config, *output = args.output;
  const int quiet = args.quiet, check_only = args.check_only;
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
  if (rc == EXIT_OK && output) rc = check_output(output);
  char dump[16384];
  vehl_config_dump(cfg, dump, sizeof dump);
  if (rc == EXIT_OK && check_only) {
    fputs(dump, stdout);
    printf("# configuration valid: %s%s%zu point(s)\n", run.n ? "sweep of " : "",
           run.n ? run.sweep_key : "", run.n ? run.n : 1);
    rc = stdout_failed() ? EXIT_IO : -1;
  }
  vehl_args_free(&args);
  vehl_config_free(cfg);
  if (rc != EXIT_OK) { vehl_run_free(&run); return rc < 0 ? EXIT_OK : rc; }

  /* ------------------------------------------------------------------ the work */
  const size_t N = run.par.N;
  vehl_workspace *ws = vehl_workspace_alloc(N);
  vehl_result *res = vehl_result_alloc(N);
  vehl_sweep *sw = run.n ? vehl_sweep_alloc(run.n) : NULL;
  if (!ws || !res || (run.n && !sw)) {
    fprintf(stderr, "vehl: out of memory (N = %zu)\n", N);
    vehl_run_free(&run);
    return EXIT_STOPPED;
  }
  vehl_file *f = NULL;
  if (output) {
    snprintf(tmp_path, sizeof tmp_path, "%s.tmp", output);
    have_tmp = 1;
    catch_signals();
    f = vehl_io_create(output, "vehl");
    if (!f) {
      have_tmp = 0;
      fprintf(stderr, "vehl: %s\n", vehl_last_error());
      vehl_run_free(&run);
      vehl_result_free(res);
      vehl_workspace_free(ws);
      vehl_sweep_free(sw);
      return EXIT_IO;
    }
  }
  int stopped = 0, io = 0;
  if (!run.n) {
    vehl_clear_error();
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
    }
  } else {
    int tty = isatty(2);
    printf("# sweep of %s [%s], %zu points\n# %-12s %6s %12s %12s %12s %12s %12s %12s %12s %12s\n",
           run.sweep_key, run.sweep_unit, run.n, "x", "status", "eps", "attitude", "h_min",
           "p_max", "chi_B", "chi_J", "chi_vB", "chi_vB_no_n1");
    int warm = 0;
    for (size_t i = 0; i < run.n; i++) {
      vehl_clear_error();
      /* warm start from the previous converged point; after a stop start afresh */
      int st = warm ? vehl_solve_warm(ws, &run.points[i], &run.opt, res)
                    : vehl_solve(ws, &run.points[i], &run.opt, res);
      warm = st == 0;
      stopped += st != 0;
      sweep_store(sw, i, run.x[i], st, res);
      sweep_row(sw, i);
      if (!quiet) {
        fprintf(stderr, "%svehl: point %zu/%zu %s = %g: %s (%zu iterations)%s", tty ? "\r" : "",
                i + 1, run.n, run.sweep_key, run.x[i], vehl_strerror(st), res->stats.iterations,
                tty ? "\033[K" : "\n");
        if (st && tty) fputc('\n', stderr); /* keep the stopped points on the terminal */
      }
    }
    if (!quiet && tty) fputc('\n', stderr);
    if (stopped) fprintf(stderr, "vehl: %d of %zu points stopped (status recorded)\n", stopped, run.n);
    if (f) {
      io |= vehl_io_write_sweep(f, "/sweep", sw, run.sweep_unit);
      io |= vehl_io_attr_string(f, "/sweep", "parameter", run.sweep_key);
    }
  }
  int code = stopped ? EXIT_STOPPED : EXIT_OK;
  if (stdout_failed()) { code = EXIT_IO; io = 1; } /* and no file: the run did not complete */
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
    }
  }
  vehl_sweep_free(sw);
  vehl_result_free(res);
  vehl_workspace_free(ws);
  vehl_run_free(&run);
  return code;
}
