/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_args: the command line's arguments (argv -> options, configuration file, flags)

    vehl [OPTIONS] [CONFIG.ini] [--key=value | --key value ...] [-- CONFIG.ini]

Split out of vehl_cli.c so that the fuzz harness (fuzz_solve.c) drives the same parser as the
program. Nothing is printed and nothing is read: the options are recorded, the flags kept in
order (vehl_config_set_flag applies them after the file), the first usage error is returned
with its message.
*/
#ifndef VEHL_ARGS_H
#define VEHL_ARGS_H
#include <stddef.h>

typedef struct {
  const char *config;     /* the configuration file, or NULL */
  const char *output;     /* -o FILE, or NULL */
  const char *coefficients; /* --coefficients FILE.csv (dynamic coefficients), or NULL */
  int quiet, check_only;  /* -q, --check */
  int verbose;            /* -v, --verbose: the solver's progress (level, Newton, GMRES) */
  int help, version;      /* -h / --help, -V / --version: parsing stopped there */
  int resume;             /* --resume: a [study] from its checkpoint */
  long max_paths;         /* --max-paths=P: a [study] stops after P paths (0: no limit) */
  size_t nflags;
  const char **key, **val;/* the flags, in order (key without "--") */
  char **owned;           /* keys cut out of "--key=value" (freed by vehl_args_free) */
  char err[512];          /* the usage error */
} vehl_args;

/* 0: parsed (or stopped at --help / --version); -1: a usage error, message in a->err; -2: out
   of memory. */
int vehl_args_parse(vehl_args *a, int argc, char **argv);
void vehl_args_free(vehl_args *a);

#endif
