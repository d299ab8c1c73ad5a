/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_study_run: what the serial `vehl` and the MPI `vehl-mpi` share to run a [study]

Checkpoint, progress line, the output file, and the serial loop over the paths. The file is a
function of the configuration and the build alone: results by point index, no process count,
no time, the same writer and driver name for both programs, so `vehl` and `mpirun -np K
vehl-mpi` write the same bytes.

Checkpoint (OUTPUT.ckpt): a header (magic, a fingerprint of the configuration, the revision and
the grid) then one record per finished path (path index, its results, its statuses, a
checksum), appended and flushed as each path finishes. `--resume` reads the records (a torn
last record from a kill is dropped), skips those paths, and appends. The checkpoint is removed
once the output file is committed. Without `--resume` an existing checkpoint is refused (it is
somebody's work).

Exit codes (vehl_cli.c): 0 ok; 1 some points stopped (their status is in the file); 2 bad input;
3 I/O error; 4 incomplete (--max-paths reached: the checkpoint is kept, resume with --resume).
*/
#ifndef VEHL_STUDY_RUN_H
#define VEHL_STUDY_RUN_H
#include <stdint.h>
#include <stdio.h>
#include "vehl_config.h"

enum { STUDY_EXIT_INCOMPLETE = 4 };

typedef struct {
  const vehl_config *cfg;
  vehl_run *run;
  vehl_study *s;
  const char *output;
  const char *dump;        /* the configuration text stored in the file */
  int quiet, resume;
  long max_paths;          /* 0: no limit; else at most this many paths solved in this run */
  /* state */
  vehl_config *scratch;
  FILE *ck;
  char ckpath[1100];
  uint64_t fingerprint;
  int tty;
  double t0, tlast;
  size_t paths_run;        /* paths solved in this run */
  size_t paths_resumed;    /* paths read from the checkpoint */
} study_job;

/* the study point callback for vehl_study_run_path (ctx: the job) */
int study_point(void *ctx, const double *x, vehl_params *par);
/* Check the output, open (or resume) the checkpoint. 0, or an exit code with the message in
   msg. Rank 0 / the serial program only. */
int study_begin(study_job *j, char *msg, size_t n);
/* A path finished (solved here or received): store it, append it to the checkpoint, update
   the progress line. 0 or an exit code (3: checkpoint write failed; 2: path twice). */
int study_record(study_job *j, size_t path, const double *q, const int *status);
/* All paths in: the output file, the checkpoint removed. Returns the exit code. */
int study_finish(study_job *j);
void study_end(study_job *j);
/* the serial program: every path in order (vehl_cli.c) */
int study_serial(const vehl_config *cfg, vehl_run *run, const char *output, int quiet,
                 int resume, long max_paths, const char *dump);
/* seconds on a monotonic clock */
double study_clock(void);

/* Command line of vehl-mpi: [CONFIG.ini] -o FILE [-q] [--resume] [--max-paths=P]
   [--key=value ...]; reads the configuration into cfg. 0, -1 (help printed), or an exit code
   with the message in msg. */
typedef struct {
  const char *config, *output;
  int quiet, resume;
  long max_paths;
  int master;              /* -1 auto, 0: rank 0 only schedules, 1: it also solves */
} study_args;
int study_args_parse(int argc, char **argv, vehl_config *cfg, study_args *a, char *msg, size_t n);

#endif
