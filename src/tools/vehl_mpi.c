/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl-mpi: a [study] distributed over MPI processes

    mpirun -np K vehl-mpi CONFIG.ini -o FILE [-q] [--resume] [--max-paths=P] [--key=value ...]

Scheduling and gathering only; the study itself is vehl_study.c (grid, paths, continuation)
and vehl_study_run.c (checkpoint, progress, output, shared with the serial `vehl`).

- Every rank reads and checks the configuration (the same verdict everywhere, confirmed by an
  all-reduce); only rank 0 prints, so a bad file gives one message and exit code 2 on any K.
- Dynamic load balancing: rank 0 hands out whole continuation paths, in path order, on
  request. A worker holds two paths (one running, one queued) and returns each result as it
  finishes; the result is its request for the next path, so a worker never waits for rank 0.
- Rank 0 also solves paths when K is small (--master=auto: K <= 4; solve | schedule to force),
  serving the workers between the points of its own path.
- Rank 0 stores each result by point index (vehl_study_store_path), appends it to the
  checkpoint and writes the file at the end: the same bytes as `vehl CONFIG.ini -o FILE`,
  whatever K and the order of arrival.
- The run's statistics (paths per rank, gather cost per path, output time) go to stderr only.
*/
#include <mpi.h>
#include <stdlib.h>
#include <string.h>
#include "vehl_study_run.h"

void openblas_set_num_threads(int); /* OpenBLAS: one thread per rank (reproducible LU) */

enum { TAG_ASSIGN = 1, TAG_RESULT = 2 };

static struct {
  study_job *j;
  int size;
  unsigned char *given;  /* path handed out (or done before this run) */
  size_t next;
  long handed;
  int *outstanding, *stopped;
  long *by_rank;
  double *buf;
  size_t bufn;
  int rc;
  double t_gather;
  size_t n_gather;
} M;

static size_t buf_len(const vehl_study *s) { return 1 + s->path_len * (VEHL_STUDY_NQ + 1); }

static long next_path(void)
{
  const vehl_study *s = M.j->s;
  if (M.rc || (M.j->max_paths > 0 && M.handed >= M.j->max_paths)) return -1;
  while (M.next < s->npaths && M.given[M.next]) M.next++;
  if (M.next >= s->npaths) return -1;
  M.given[M.next] = 1;
  M.handed++;
  return (long)M.next++;
}

static void assign(int w)
{
  long p = next_path();
  MPI_Send(&p, 1, MPI_LONG, w, TAG_ASSIGN, MPI_COMM_WORLD);
  if (p < 0) M.stopped[w] = 1;
  else M.outstanding[w]++;
}

/* a worker's result: store, checkpoint, reply with the next path */
static void gather(int w)
{
  double t = study_clock();
  const vehl_study *s = M.j->s;
  MPI_Recv(M.buf, (int)M.bufn, MPI_DOUBLE, w, TAG_RESULT, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  size_t L = s->path_len, path = (size_t)M.buf[0];
  int *st = malloc(L * sizeof *st);
  if (!st) { M.rc = 3; return; }
  for (size_t k = 0; k < L; k++) st[k] = (int)M.buf[1 + L * VEHL_STUDY_NQ + k];
  int rc = study_record(M.j, path, M.buf + 1, st);
  free(st);
  if (rc && !M.rc) M.rc = rc;
  M.outstanding[w]--;
  M.by_rank[w]++;
  if (!M.stopped[w]) assign(w);
  M.t_gather += study_clock() - t;
  M.n_gather++;
}

static void serve(int block)
{
  MPI_Status st;
  int flag = 1;
  if (block) MPI_Probe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &st);
  else MPI_Iprobe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &flag, &st);
  while (flag) {
    gather(st.MPI_SOURCE);
    MPI_Iprobe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &flag, &st);
  }
}

static void serve_between_points(size_t j, size_t n, double x, int st, void *ctx)
{
  (void)j, (void)n, (void)x, (void)st, (void)ctx;
  serve(0);
}

static int master(study_job *j, int solve)
{
  const vehl_study *s = j->s;
  M.j = j;
  M.given = malloc(s->npaths);
  M.outstanding = calloc((size_t)M.size, sizeof(int));
  M.stopped = calloc((size_t)M.size, sizeof(int));
  M.by_rank = calloc((size_t)M.size, sizeof(long));
  M.bufn = buf_len(s);
  M.buf = malloc(M.bufn * sizeof *M.buf);
  double *q = malloc(s->path_len * VEHL_STUDY_NQ * sizeof *q);
  int *st = malloc(s->path_len * sizeof *st);
  if (!M.given || !M.outstanding || !M.stopped || !M.by_rank || !M.buf || !q || !st)
    MPI_Abort(MPI_COMM_WORLD, 3);
  memcpy(M.given, s->done, s->npaths);
  double t0 = study_clock();
  for (int w = 1; w < M.size; w++) assign(w);
  for (int w = 1; w < M.size; w++) if (!M.stopped[w]) assign(w);
  for (;;) {
    long p = solve ? next_path() : -1;
    if (p >= 0) {
      vehl_clear_error();
      int r = vehl_study_run_path(s, (size_t)p, study_point, j, &j->run->opt, q, st,
                                  serve_between_points, NULL);
      if (r < 0) {
        fprintf(stderr, "vehl-mpi: study path %ld: %s\n", p, vehl_last_error());
        MPI_Abort(MPI_COMM_WORLD, 3);
      }
      int rc = study_record(j, (size_t)p, q, st);
      if (rc && !M.rc) M.rc = rc;
      M.by_rank[0]++;
      continue;
    }
    int busy = 0;
    for (int w = 1; w < M.size; w++) busy += M.outstanding[w];
    if (!busy) break;
    serve(1);
  }
  long stop = -1;
  for (int w = 1; w < M.size; w++)
    if (!M.stopped[w]) MPI_Send(&stop, 1, MPI_LONG, w, TAG_ASSIGN, MPI_COMM_WORLD);
  double t1 = study_clock();
  int rc = M.rc ? M.rc : study_finish(j);
  double t2 = study_clock();
  if (!j->quiet) {
    fprintf(stderr, "vehl-mpi: %d ranks (rank 0 %s); paths by rank:", M.size,
            solve ? "schedules and solves" : "schedules");
    for (int w = 0; w < M.size; w++) fprintf(stderr, " %ld", M.by_rank[w]);
    fprintf(stderr, "\nvehl-mpi: gather %.1f us a path (%zu paths: receive, store, checkpoint, "
            "reply); output %.3f s; study %.3f s\n", M.n_gather ? 1e6 * M.t_gather / M.n_gather : 0.0,
            M.n_gather, t2 - t1, t1 - t0);
  }
  free(M.given); free(M.outstanding); free(M.stopped); free(M.by_rank); free(M.buf);
  free(q); free(st);
  return rc;
}

static void worker(study_job *j)
{
  const vehl_study *s = j->s;
  size_t n = buf_len(s), L = s->path_len;
  double *buf = malloc(n * sizeof *buf);
  int *st = malloc(L * sizeof *st);
  long queue[8];
  size_t qh = 0, qn = 0;
  int stop = 0;
  if (!buf || !st) MPI_Abort(MPI_COMM_WORLD, 3);
  for (;;) {
    /* take every assignment that is there; wait for one only when there is nothing to do */
    for (;;) {
      int flag = 0;
      if (stop) break;
      if (qn) MPI_Iprobe(0, TAG_ASSIGN, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
      if (qn && !flag) break;
      long p;
      MPI_Recv(&p, 1, MPI_LONG, 0, TAG_ASSIGN, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (p < 0) stop = 1;
      else queue[(qh + qn++) % 8] = p;
    }
    if (!qn) break;
    long p = queue[qh];
    qh = (qh + 1) % 8;
    qn--;
    vehl_clear_error();
    int r = vehl_study_run_path(s, (size_t)p, study_point, j, &j->run->opt, buf + 1, st, NULL, NULL);
    if (r < 0) {
      fprintf(stderr, "vehl-mpi: study path %ld: %s\n", p, vehl_last_error());
      MPI_Abort(MPI_COMM_WORLD, 3);
    }
    buf[0] = (double)p;
    for (size_t k = 0; k < L; k++) buf[1 + L * VEHL_STUDY_NQ + k] = st[k];
    MPI_Send(buf, (int)n, MPI_DOUBLE, 0, TAG_RESULT, MPI_COMM_WORLD);
  }
  free(buf);
  free(st);
}

int main(int argc, char **argv)
{
  setenv("OPENBLAS_NUM_THREADS", "1", 1);
  openblas_set_num_threads(1);
  MPI_Init(&argc, &argv);
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &M.size);
  char msg[1400] = "";
  study_args a;
  vehl_config *cfg = vehl_config_alloc();
  vehl_run run;
  memset(&run, 0, sizeof run);
  int rc = cfg ? study_args_parse(argc, argv, cfg, &a, msg, sizeof msg) : 3;
  if (!rc && vehl_config_resolve(cfg, &run)) {
    rc = 2;
    snprintf(msg, sizeof msg, "%s", vehl_config_error(cfg));
  }
  if (!rc && !run.study) {
    rc = 2;
    snprintf(msg, sizeof msg, "%s: no [study] section (vehl-mpi runs studies; use vehl for a "
             "single point or a [sweep])", a.config ? a.config : "the configuration");
  }
  char dump[16384] = "";
  if (cfg) vehl_config_dump(cfg, dump, sizeof dump);
  study_job j = {.cfg = cfg, .run = &run, .s = run.study, .output = a.output, .dump = dump,
                 .quiet = a.quiet, .resume = a.resume, .max_paths = a.max_paths};
  if (!rc && rank == 0) rc = study_begin(&j, msg, sizeof msg);
  if (!rc && rank != 0) {
    j.scratch = vehl_config_alloc();
    if (!j.scratch) rc = 3;
  }
  /* one verdict for all ranks; rank 0 says why */
  int all;
  MPI_Allreduce(&rc, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (all) {
    if (rank == 0 && rc > 0) fprintf(stderr, "vehl-mpi: %s%s\n", msg, rc == 2 ? "\n(try vehl --help)" : "");
    study_end(&j);
    vehl_run_free(&run);
    vehl_config_free(cfg);
    MPI_Finalize();
    return rank == 0 ? (all < 0 ? 0 : all) : 0;
  }
  if (rank == 0) {
    int solve = a.master < 0 ? M.size <= 4 : a.master;
    if (M.size == 1) solve = 1;
    rc = master(&j, solve);
  } else worker(&j);
  study_end(&j);
  vehl_run_free(&run);
  vehl_config_free(cfg);
  MPI_Finalize();
  return rank == 0 ? rc : 0;
}
