/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_config: the configuration of the `vehl` command line (INI file + flags)

A configuration is a set of `section.key = value` entries read from an INI file (libinih) and
from `--key=value` flags; a flag overrides the file (and the file's entries for the same
quantity: `--w_B` replaces a file's `omega_B`). Entries are kept as text until
`vehl_config_resolve`, which turns them into `vehl_params` and `vehl_solver_opts` (one per
sweep point) and validates *everything* before any solve: unknown or duplicate keys, malformed
or non-finite numbers, ranges (with the key, the value and the valid range in the message),
conflicting keys, then the library's own checks (vehl_params_check, vehl_material_check).

This unit has no `main` and prints nothing: the command line (vehl_cli.c) and the fuzz harness
(fuzz_config.c) link it. Errors are returned as a status with the message in
`vehl_config_error()`.
*/
#ifndef VEHL_CONFIG_H
#define VEHL_CONFIG_H
#include <stdio.h>
#include "vehl.h"

#define VEHL_CONFIG_MAX_POINTS 1000 /* sweep points */
#define VEHL_CONFIG_MAX_FREQUENCIES 10000 /* [dynamics] frequencies */

typedef struct vehl_config vehl_config;

/* what a configuration asks for: one operating point (n = 0) or a sweep of n points */
typedef struct {
  vehl_params par;          /* the operating point (the first sweep point for a sweep) */
  vehl_solver_opts opt;
  double tau;               /* time scale of the dimensionless speeds w = omega tau [s] */
  double E_ref;             /* reference modulus of F = W/(E_ref R_B) [Pa]; NAN if none */
  size_t n;                 /* sweep points; 0: a single solve */
  char sweep_key[96];       /* swept key, "section.name" */
  char sweep_unit[16];
  double *x;                /* swept values (n) */
  vehl_params *points;      /* resolved and checked parameters of every point (n) */
  vehl_study *study;        /* a [study]: the grid (axes set, every point checked); else NULL.
                               Its points' parameters: vehl_config_study_point */
  double accuracy;          /* [case] accuracy: relative target, the package picks the model
                               (vehl_solve_accuracy); 0: off (par.N and opt.tol as given) */
  double accuracy_q[VEHL_MODEL_NQ]; /* per-quantity targets (vehl_model.h order); 0: accuracy */
  /* [dynamics] (a single solve; vehl_dynamics.h) */
  int dynamics;             /* 1: a [dynamics] key was given */
  size_t nfreq;             /* frequencies (single solve: >= 1, default the synchronous one) */
  double *freq;             /* perturbation frequencies Omega [rad/s] (nfreq) */
  int freq_synchronous;     /* 1: frequencies = synchronous, freq[0] = omega_J */
  double rotor_mass;        /* rotor mass per unit length [kg/m]; NAN if not given */
  double whirl_max;         /* upper end of Lund's whirl search [rad/s]; 0: the default */
  int threshold_scaled;     /* 1: the threshold speed by Lund's scaling at this state only */
  double dyn_rtol;          /* GMRES tolerance of the dynamics (vehl_dynamics_set_tolerance) */
  int dyn_estimate;         /* 1: the coefficients' discretisation error by halving N */
  int arclength;            /* [sweep] method = arclength: a trace from x[0] to x[1] (n = 2,
                               the two ends resolved and checked), vehl_arclength.h */
} vehl_run;

vehl_config *vehl_config_alloc(void);
void vehl_config_free(vehl_config *c);
/* Read an INI file (sections [case], [bearing], [journal], [solver], [sweep], [study],
   [dynamics]). */
int vehl_config_read_file(vehl_config *c, const char *path);
/* The same from a NUL-terminated string; `name` labels the messages. */
int vehl_config_read_string(vehl_config *c, const char *text, const char *name);
/* A flag: key "name" (in [case], [solver] or [sweep]) or "section.name"; overrides the file. */
int vehl_config_set_flag(vehl_config *c, const char *key, const char *value);
/* 1 if `key` (as for a flag) names a configuration key */
int vehl_config_is_key(const char *key);
/* Validate and resolve; `run` is filled (free with vehl_run_free). */
int vehl_config_resolve(const vehl_config *c, vehl_run *run);
void vehl_run_free(vehl_run *run);
/* The entries given (file and flags), sorted, one "section.key = value" per line: the
   provenance stored in the output file. Returns the length (snprintf-style). */
size_t vehl_config_dump(const vehl_config *c, char *buf, size_t size);
/* The parameters of the study point with axis values x (run->study of vehl_config_resolve);
   `scratch` is a configuration from vehl_config_alloc (overwritten). 0 or VEHL_EINVAL with the
   message (naming the point) through vehl_error. */
int vehl_config_study_point(const vehl_config *c, const vehl_study *s, const double *x,
                            vehl_params *par, vehl_config *scratch);
/* The last error message ("" if none). */
const char *vehl_config_error(const vehl_config *c);
/* Every key with its unit, default and valid range (for --help). */
void vehl_config_help(FILE *out);

/* The largest [study] accepted, in points (default VEHL_STUDY_MAX_POINTS; every point is resolved
   and checked before any solve, a few microseconds each). The fuzz harnesses lower it so that one
   input stays within their time limit. */
extern size_t vehl_config_study_max_points;

#endif
