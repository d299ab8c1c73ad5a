/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# fuzz_solve: libFuzzer harness of the command line's argument parser, a tiny solve and the
HDF5 writer (issue 10)

The input is split at the first NUL byte: before it an INI text (read as the command line reads
a file), after it the arguments, one a line, parsed by the program's own parser (vehl_args.c;
a configuration file named there is not opened). What resolves is solved on a tiny problem
(N = 64, at most 8 Newton iterations per step and 8 continuation steps, at most 3 sweep points)
and written with the HDF5 writer into memory: vehl_io.c is compiled with H5Fcreate renamed to
fuzz_h5fcreate below, which opens the file with the core driver and its backing store off, so
nothing reaches the disk.

Every answer is checked as the model promises it (an abort is a finding): a status 0 has a
finite state, a residual within tol (at most 1e-6), a positive film (EHL) or no gap below -1e-6
c (dry), an eccentricity within e_max_valid R_B; a non-zero status has a message.

    make fuzz-solve FUZZ_TIME=600
*/
#include "vehl_args.h"
#include "vehl_config.h"
#include <hdf5.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#undef H5Fcreate
/* hdf5.h declared the renamed function: declare the real one */
hid_t H5Fcreate(const char *name, unsigned flags, hid_t fcpl, hid_t fapl);
hid_t fuzz_h5fcreate(const char *name, unsigned flags, hid_t fcpl, hid_t fapl);
hid_t fuzz_h5fcreate(const char *name, unsigned flags, hid_t fcpl, hid_t fapl)
{
  (void)fapl;
  hid_t core = H5Pcreate(H5P_FILE_ACCESS);
  if (core < 0) return -1;
  if (H5Pset_fapl_core(core, 1 << 16, 0) < 0) { H5Pclose(core); return -1; } /* no backing store */
  hid_t f = H5Fcreate(name, flags, fcpl, core);
  H5Pclose(core);
  return f;
}

#define FUZZ_N 64
#define FUZZ_MAX_ARGS 64

static void verify(const vehl_params *p, const vehl_solver_opts *o, int st, const vehl_result *r)
{
  if (st) {
    if (!vehl_last_error()[0]) abort(); /* a stop without a reason */
    return;
  }
  if (!isfinite(r->eps) || !isfinite(r->h_min) || !isfinite(r->p_max) || !isfinite(r->attitude))
    abort();
  if (!(r->stats.residual <= fmax(o->tol, 0) || r->stats.residual <= 1e-6)) abort();
  if (p->mode == VEHL_MODE_EHL && !(r->h_min > 0)) abort();
  if (p->mode == VEHL_MODE_DRY && !(r->h_min >= -1e-6 * p->c)) abort();
  if (!p->prescribe_e && !(r->eps * p->c <= o->e_max_valid * p->R_B * (1 + 1e-12))) abort();
  for (size_t i = 0; i < r->N; i++)
    if (!isfinite(r->p[i]) || !isfinite(r->h[i])) abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  vehl_config_study_max_points = 10000; /* one input within the time limit (vehl_config.h) */
  if (size > 8192) return 0;
  char *text = malloc(size + 1);
  if (!text) return 0;
  memcpy(text, data, size);
  text[size] = '\0';
  size_t len = strlen(text);
  char *argv[FUZZ_MAX_ARGS + 1];
  int argc = 0;
  argv[argc++] = "vehl";
  if (len < size) {
    char *save = NULL;
    for (char *l = strtok_r(text + len + 1, "\n", &save); l && argc < FUZZ_MAX_ARGS;
         l = strtok_r(NULL, "\n", &save))
      argv[argc++] = l;
  }
  argv[argc] = NULL;
  vehl_args a;
  vehl_config *c = vehl_config_alloc();
  int ok = c && vehl_args_parse(&a, argc, argv) == 0 && !a.help && !a.version;
  if (ok && len) ok = vehl_config_read_string(c, text, "fuzz") == 0;
  for (size_t k = 0; ok && k < a.nflags; k++) ok = vehl_config_set_flag(c, a.key[k], a.val[k]) == 0;
  vehl_run run;
  memset(&run, 0, sizeof run);
  if (ok) ok = vehl_config_resolve(c, &run) == 0;
  if (ok) {
    char dump[16384];
    vehl_config_dump(c, dump, sizeof dump);
    vehl_solver_opts o = run.opt;
    if (o.max_iter > 8) o.max_iter = 8;
    if (o.max_steps > 8) o.max_steps = 8;
    const size_t np = run.n > 3 ? 3 : run.n;
    for (size_t i = 0; i < np; i++) run.points[i].N = FUZZ_N;
    run.par.N = FUZZ_N;
    if (vehl_params_check(&run.par) || vehl_solver_opts_check(&o)) abort(); /* resolved = valid */
    vehl_workspace *ws = vehl_workspace_alloc(FUZZ_N);
    vehl_result *res = vehl_result_alloc(FUZZ_N);
    /* a real directory, so that the writer runs (its image is built in memory; vehl_io_close(f, 0)
       removes the unique temporary file and writes nothing) */
    static char fdir[64], fpath[96];
    if (!fdir[0]) {
      snprintf(fdir, sizeof fdir, "/tmp/vehl-fuzz-XXXXXX");
      if (!mkdtemp(fdir)) abort();
      snprintf(fpath, sizeof fpath, "%s/out.h5", fdir);
    }
    vehl_file *f = a.output ? vehl_io_create(fpath, "fuzz") : NULL;
    if (ws && res) {
      if (!np) {
        vehl_clear_error();
        int st = vehl_solve(ws, &run.par, &o, res);
        verify(&run.par, &o, st, res);
        if (f && !st) vehl_io_write_solution(f, "/solution", &run.par, res);
      } else {
        vehl_sweep *sw = vehl_sweep_alloc(np);
        if (sw) {
          vehl_sweep_run_points(ws, run.points, run.x, np, &o, sw, NULL, NULL);
          for (size_t i = 0; i < np; i++)
            if (sw->status[i] == 0 && !(isfinite(sw->q[VEHL_Q_EPS][i]) &&
                                        sw->q[VEHL_Q_EPS][i] * run.points[i].c <= o.e_max_valid * run.points[i].R_B * (1 + 1e-12)))
              abort();
          if (f) vehl_io_write_sweep(f, "/sweep", sw, run.sweep_unit);
          vehl_sweep_free(sw);
        }
      }
      if (f) vehl_io_attr_string(f, "/", "config", dump);
    }
    if (f) vehl_io_close(f, 0);
    vehl_result_free(res);
    vehl_workspace_free(ws);
  }
  vehl_run_free(&run);
  if (c) vehl_args_free(&a);
  vehl_config_free(c);
  free(text);
  return 0;
}
