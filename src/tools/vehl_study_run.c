/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_study_run.c: checkpoint, progress, output file and the serial loop of a [study]

See vehl_study_run.h. The output layout (group /study):
- attributes `keys` (the swept keys, axis 0 first: it varies fastest and is the path
  direction), `points`, `paths`, `path_length`; dataset `shape` (n_k, axis 0 first);
- `axes/<key>`: the values of each axis (with unit);
- per point, in point order i = i_0 + n_0 (i_1 + n_1 (...)): `<key>` (the point's value of
  each swept key), `status` (0 result, > 0 stopped: vehl_error.h), and every quantity of
  vehl_study_quantity() (NaN at a stopped point).
*/
#include "vehl_study_run.h"
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

void openblas_set_num_threads(int); /* one BLAS thread: the LU sums in a fixed order, so the
                                       serial and the MPI runs write the same bits */
#define CK_MAGIC 0x31504b434c484556ull /* "VEHLCKP1" */

double study_clock(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int study_point(void *ctx, const double *x, vehl_params *par)
{
  study_job *j = ctx;
  return vehl_config_study_point(j->cfg, j->s, x, par, j->scratch);
}

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
  const unsigned char *c = p;
  for (size_t i = 0; i < n; i++) h = (h ^ c[i]) * 0x100000001b3ull;
  return h;
}

static size_t record_size(const vehl_study *s)
{
  return 8 + s->path_len * (VEHL_STUDY_NQ * sizeof(double) + sizeof(int32_t)) + 8;
}

/* an interrupted run removes the temporary output (unlink is async-signal-safe); the
   checkpoint stays: each record is written whole by one fwrite + fflush, a torn one is
   dropped on resume */
static char tmp_out[1100];
static void on_signal(int sig)
{
  if (tmp_out[0]) unlink(tmp_out);
  _exit(128 + sig);
}

static int read_checkpoint(study_job *j, FILE *f, char *msg, size_t n, long *good)
{
  uint64_t h[5];
  vehl_study *s = j->s;
  if (fread(h, 8, 5, f) != 5 || h[0] != CK_MAGIC) {
    snprintf(msg, n, "%s: not a vehl checkpoint", j->ckpath);
    return 2;
  }
  if (h[1] != j->fingerprint || h[2] != s->npoints || h[3] != s->path_len || h[4] != VEHL_STUDY_NQ) {
    snprintf(msg, n, "%s: the checkpoint belongs to another study or build (configuration, "
             "grid or revision differ): remove it to start afresh", j->ckpath);
    return 2;
  }
  size_t rs = record_size(s);
  unsigned char *buf = malloc(rs);
  double *q = malloc(s->path_len * VEHL_STUDY_NQ * sizeof *q);
  int *st = malloc(s->path_len * sizeof *st);
  if (!buf || !q || !st) { free(buf); free(q); free(st); snprintf(msg, n, "out of memory"); return 3; }
  *good = 40;
  while (fread(buf, 1, rs, f) == rs) {
    uint64_t path, sum;
    memcpy(&path, buf, 8);
    memcpy(&sum, buf + rs - 8, 8);
    if (fnv(0xcbf29ce484222325ull, buf, rs - 8) != sum || path >= s->npaths || s->done[path])
      break;
    memcpy(q, buf + 8, s->path_len * VEHL_STUDY_NQ * sizeof *q);
    const unsigned char *sp = buf + 8 + s->path_len * VEHL_STUDY_NQ * sizeof *q;
    for (size_t k = 0; k < s->path_len; k++) {
      int32_t v;
      memcpy(&v, sp + 4 * k, 4);
      st[k] = v;
    }
    vehl_study_store_path(s, path, q, st);
    j->paths_resumed++;
    *good += (long)rs;
  }
  free(buf); free(q); free(st);
  return 0;
}

/* the output's directory must exist and be writable (before any work) */
static int check_output(const char *path, char *msg, size_t n)
{
  char dir[1024];
  struct stat sb;
  if (!path || !*path) { snprintf(msg, n, "a study needs an output file: -o FILE"); return 2; }
  if (strlen(path) >= sizeof dir - 8) { snprintf(msg, n, "output = %s: path too long", path); return 2; }
  if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode)) { snprintf(msg, n, "output = %s: is a directory", path); return 2; }
  if (stat(path, &sb) == 0 && !S_ISREG(sb.st_mode)) { /* renamed over: it would be replaced */
    snprintf(msg, n, "output = %s: not a regular file (a device, FIFO or socket, which the result "
             "renamed over its path would replace): refused", path);
    return 2;
  }
  snprintf(dir, sizeof dir, "%s", path);
  char *sl = strrchr(dir, '/');
  if (!sl) strcpy(dir, ".");
  else if (sl == dir) dir[1] = '\0';
  else *sl = '\0';
  if (stat(dir, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
    snprintf(msg, n, "output = %s: directory %s does not exist", path, dir);
    return 2;
  }
  if (access(dir, W_OK) != 0) { snprintf(msg, n, "output = %s: directory %s is not writable", path, dir); return 2; }
  return 0;
}

int study_begin(study_job *j, char *msg, size_t n)
{
  vehl_study *s = j->s;
  msg[0] = '\0';
  int rc = check_output(j->output, msg, n);
  if (rc) return rc;
  j->scratch = vehl_config_alloc();
  if (!j->scratch) { snprintf(msg, n, "out of memory"); return 3; }
  snprintf(j->ckpath, sizeof j->ckpath, "%s.ckpt", j->output);
  uint64_t h = fnv(0xcbf29ce484222325ull, j->dump, strlen(j->dump));
  h = fnv(h, vehl_revision(), strlen(vehl_revision()));
  j->fingerprint = h;
  FILE *f = fopen(j->ckpath, "rb");
  long good = 0;
  if (f && !j->resume) {
    fclose(f);
    snprintf(msg, n, "%s exists (an interrupted study): resume it with --resume, or remove it",
             j->ckpath);
    return 2;
  }
  if (f) {
    rc = read_checkpoint(j, f, msg, n, &good);
    fclose(f);
    if (rc) return rc;
    /* drop a torn last record, then append */
    if (truncate(j->ckpath, good) != 0) { snprintf(msg, n, "%s: %s", j->ckpath, strerror(errno)); return 3; }
    j->ck = fopen(j->ckpath, "ab");
  } else {
    j->ck = fopen(j->ckpath, "wb");
    uint64_t hd[5] = {CK_MAGIC, h, s->npoints, s->path_len, VEHL_STUDY_NQ};
    if (j->ck && (fwrite(hd, 8, 5, j->ck) != 5 || fflush(j->ck))) { fclose(j->ck); j->ck = NULL; }
  }
  if (!j->ck) { snprintf(msg, n, "%s: cannot write the checkpoint: %s", j->ckpath, strerror(errno)); return 3; }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  signal(SIGHUP, on_signal);
  j->tty = isatty(2);
  j->t0 = j->tlast = study_clock();
  if (!j->quiet && j->paths_resumed)
    fprintf(stderr, "vehl: resuming: %zu of %zu paths from %s\n", j->paths_resumed, s->npaths,
            j->ckpath);
  return 0;
}

static void progress(study_job *j, int last)
{
  if (j->quiet) return;
  double t = study_clock();
  if (!last && t - j->tlast < (j->tty ? 0.2 : 5.0)) return;
  j->tlast = t;
  const vehl_study *s = j->s;
  size_t done = s->ndone * s->path_len, run = j->paths_run * s->path_len;
  double rate = run / fmax(t - j->t0, 1e-9);
  double eta = rate > 0 ? (double)(s->npoints - done) / rate : NAN;
  fprintf(stderr, "%svehl: study %zu/%zu points (%.1f %%), %zu stopped, %.3g points/s, ETA %.0f s%s",
          j->tty ? "\r" : "", done, s->npoints, 100.0 * done / s->npoints, vehl_study_stopped(s),
          rate, eta, j->tty ? (last ? "\033[K\n" : "\033[K") : "\n");
}

int study_record(study_job *j, size_t path, const double *q, const int *status)
{
  vehl_study *s = j->s;
  if (vehl_study_store_path(s, path, q, status)) {
    fprintf(stderr, "vehl: %s\n", vehl_last_error());
    return 2;
  }
  j->paths_run++;
  size_t rs = record_size(s), nq = s->path_len * VEHL_STUDY_NQ * sizeof(double);
  unsigned char *buf = malloc(rs);
  if (!buf) return 3;
  uint64_t p = path;
  memcpy(buf, &p, 8);
  memcpy(buf + 8, q, nq);
  for (size_t k = 0; k < s->path_len; k++) {
    int32_t v = status[k];
    memcpy(buf + 8 + nq + 4 * k, &v, 4);
  }
  uint64_t sum = fnv(0xcbf29ce484222325ull, buf, rs - 8);
  memcpy(buf + rs - 8, &sum, 8);
  int bad = fwrite(buf, 1, rs, j->ck) != rs || fflush(j->ck) != 0;
  free(buf);
  if (bad) { fprintf(stderr, "vehl: %s: cannot write the checkpoint\n", j->ckpath); return 3; }
  progress(j, 0);
  return 0;
}

static int write_output(study_job *j)
{
  const vehl_study *s = j->s;
  snprintf(tmp_out, sizeof tmp_out, "%s.tmp", j->output);
  vehl_file *f = vehl_io_create(j->output, "vehl study");
  if (!f) { tmp_out[0] = '\0'; return VEHL_EIO; }
  int io = 0;
  char keys[VEHL_STUDY_MAX_AXES * 100] = "";
  int shape[VEHL_STUDY_MAX_AXES];
  for (size_t k = 0; k < s->naxes; k++) {
    size_t l = strlen(keys);
    snprintf(keys + l, sizeof keys - l, "%s%s", k ? " " : "", s->axis[k].key);
    shape[k] = (int)s->axis[k].n;
  }
  io |= vehl_io_attr_string(f, "/study", "keys", keys);
  io |= vehl_io_attr_double(f, "/study", "points", (double)s->npoints, "1");
  io |= vehl_io_attr_double(f, "/study", "paths", (double)s->npaths, "1");
  io |= vehl_io_attr_double(f, "/study", "path_length", (double)s->path_len, "1");
  io |= vehl_io_write_int_array(f, "/study", "shape", shape, s->naxes);
  for (size_t k = 0; k < s->naxes; k++)
    io |= vehl_io_write_array(f, "/study/axes", s->axis[k].key, s->axis[k].x, s->axis[k].n,
                              s->axis[k].unit);
  double *v = malloc(s->npoints * sizeof *v);
  if (!v) io |= VEHL_ENOMEM;
  for (size_t k = 0; v && k < s->naxes; k++) {
    size_t stride = 1;
    for (size_t m = 0; m < k; m++) stride *= s->axis[m].n;
    for (size_t i = 0; i < s->npoints; i++) v[i] = s->axis[k].x[(i / stride) % s->axis[k].n];
    io |= vehl_io_write_array(f, "/study", s->axis[k].key, v, s->npoints, s->axis[k].unit);
  }
  io |= vehl_io_write_int_array(f, "/study", "status", s->status, s->npoints);
  for (size_t q = 0; v && q < VEHL_STUDY_NQ; q++) {
    const char *unit, *name = vehl_study_quantity(q, &unit);
    for (size_t i = 0; i < s->npoints; i++) v[i] = s->q[i * VEHL_STUDY_NQ + q];
    io |= vehl_io_write_array(f, "/study", name, v, s->npoints, unit);
  }
  free(v);
  io |= vehl_io_attr_string(f, "/study", "revision", vehl_revision());
  io |= vehl_io_attr_string(f, "/", "config", j->dump);
  if (j->run->E_ref == j->run->E_ref) io |= vehl_io_attr_double(f, "/", "E_ref", j->run->E_ref, "Pa");
  io |= vehl_io_attr_double(f, "/", "tau", j->run->tau, "s");
  int cs = vehl_io_close(f, !io);
  tmp_out[0] = '\0';
  return io ? VEHL_EIO : cs;
}

int study_finish(study_job *j)
{
  vehl_study *s = j->s;
  if (s->ndone < s->npaths) {
    progress(j, 1);
    fprintf(stderr, "vehl: study incomplete: %zu of %zu paths done (--max-paths); the checkpoint "
            "%s keeps them: resume with --resume\n", s->ndone, s->npaths, j->ckpath);
    return STUDY_EXIT_INCOMPLETE;
  }
  progress(j, 1);
  if (j->ck) { fclose(j->ck); j->ck = NULL; }
  if (write_output(j)) {
    fprintf(stderr, "vehl: %s\n", vehl_last_error()[0] ? vehl_last_error() : "HDF5 write failed");
    return 3;
  }
  remove(j->ckpath);
  size_t stopped = vehl_study_stopped(s);
  if (stopped)
    fprintf(stderr, "vehl: %zu of %zu points stopped (status recorded)\n", stopped, s->npoints);
  return stopped ? 1 : 0;
}

void study_end(study_job *j)
{
  if (j->ck) fclose(j->ck);
  j->ck = NULL;
  vehl_config_free(j->scratch);
  j->scratch = NULL;
}

int study_serial(const vehl_config *cfg, vehl_run *run, const char *output, int quiet,
                 int resume, long max_paths, const char *dump)
{
  study_job j = {.cfg = cfg, .run = run, .s = run->study, .output = output, .dump = dump,
                 .quiet = quiet, .resume = resume, .max_paths = max_paths};
  openblas_set_num_threads(1);
  char msg[1400];
  int rc = study_begin(&j, msg, sizeof msg);
  if (rc) {
    fprintf(stderr, "vehl: %s\n", msg);
    study_end(&j);
    return rc;
  }
  vehl_study *s = run->study;
  double *q = malloc(s->path_len * VEHL_STUDY_NQ * sizeof *q);
  int *st = malloc(s->path_len * sizeof *st);
  if (!q || !st) rc = 3;
  for (size_t p = 0; p < s->npaths && !rc; p++) {
    if (s->done[p]) continue;
    if (max_paths > 0 && (long)j.paths_run >= max_paths) break;
    vehl_clear_error();
    int r = vehl_study_run_path(s, p, study_point, &j, &run->opt, q, st, NULL, NULL);
    if (r < 0) {
      fprintf(stderr, "vehl: study path %zu: %s\n", p, vehl_last_error());
      rc = r == VEHL_EINVAL ? 2 : 3;
    } else rc = study_record(&j, p, q, st);
  }
  free(q);
  free(st);
  if (!rc) rc = study_finish(&j);
  study_end(&j);
  return rc;
}

/* ---------------------------------------------------------------- vehl-mpi's command line */

int study_args_parse(int argc, char **argv, vehl_config *cfg, study_args *a, char *msg, size_t n)
{
  memset(a, 0, sizeof *a);
  a->master = -1;
  msg[0] = '\0';
  const char **fk = calloc((size_t)argc + 1, sizeof *fk), **fv = calloc((size_t)argc + 1, sizeof *fv);
  char **own = calloc((size_t)argc + 1, sizeof *own);
  size_t nf = 0;
  int rc = fk && fv && own ? 0 : 3;
  if (argc < 2 && !rc) { snprintf(msg, n, "usage: vehl-mpi CONFIG.ini -o FILE [-q] [--resume] "
                                  "[--max-paths=P] [--key=value ...]"); rc = 2; }
  for (int i = 1; i < argc && !rc; i++) {
    const char *s = argv[i];
    if (!strcmp(s, "-h") || !strcmp(s, "--help")) {
      printf("usage: vehl-mpi CONFIG.ini -o FILE [-q] [--resume] [--max-paths=P] "
             "[--master=auto|solve|schedule] [--key=value ...]\n"
             "Run the [study] of CONFIG.ini on the MPI processes (mpirun -np K vehl-mpi ...): rank "
             "0 hands out\ncontinuation paths on request and writes FILE (identical to `vehl "
             "CONFIG.ini -o FILE`).\nThe keys: vehl --help. Exit codes: 0 ok, 1 points stopped, 2 "
             "bad input, 3 I/O error,\n4 incomplete (--max-paths; resume with --resume).\n");
      rc = -1;
    } else if (!strcmp(s, "-q") || !strcmp(s, "--quiet")) a->quiet = 1;
    else if (!strcmp(s, "--resume")) a->resume = 1;
    else if (!strncmp(s, "--max-paths=", 12)) {
      char *e;
      a->max_paths = strtol(s + 12, &e, 10);
      if (*e || a->max_paths < 1) { snprintf(msg, n, "%s: must be a positive integer", s); rc = 2; }
    } else if (!strncmp(s, "--master=", 9)) {
      const char *m = s + 9;
      a->master = !strcmp(m, "auto") ? -1 : !strcmp(m, "solve") ? 1 : !strcmp(m, "schedule") ? 0 : -2;
      if (a->master == -2) { snprintf(msg, n, "%s: must be auto, solve or schedule", s); rc = 2; }
    } else if (!strcmp(s, "-o") || !strcmp(s, "--output")) {
      if (i + 1 >= argc) { snprintf(msg, n, "%s needs a file name", s); rc = 2; }
      else a->output = argv[++i];
    } else if (!strncmp(s, "--output=", 9)) a->output = s + 9;
    else if (!strncmp(s, "--", 2) && s[2]) {
      const char *eq = strchr(s + 2, '=');
      if (eq) { own[nf] = strndup(s + 2, (size_t)(eq - s - 2)); fk[nf] = own[nf]; fv[nf++] = eq + 1; }
      else if (!vehl_config_is_key(s + 2)) { snprintf(msg, n, "unknown option %s", s); rc = 2; }
      else if (i + 1 >= argc) { snprintf(msg, n, "%s needs a value", s); rc = 2; }
      else { fk[nf] = s + 2; fv[nf++] = argv[++i]; }
    } else if (s[0] == '-' && s[1]) { snprintf(msg, n, "unknown option %s", s); rc = 2; }
    else if (a->config) { snprintf(msg, n, "more than one configuration file (%s and %s)", a->config, s); rc = 2; }
    else a->config = s;
  }
  if (!rc && a->config && vehl_config_read_file(cfg, a->config)) rc = 2;
  for (size_t k = 0; k < nf && !rc; k++)
    if (vehl_config_set_flag(cfg, fk[k], fv[k])) rc = 2;
  if (rc == 2 && !msg[0]) snprintf(msg, n, "%s", vehl_config_error(cfg));
  for (size_t k = 0; k < nf; k++) free(own[k]);
  free(own); free(fk); free(fv);
  return rc;
}
