/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_dyncli: the dynamic coefficients of the command line's single solve

After a converged single solve, `vehl` computes K(Omega), C(Omega) at the frequencies of the
configuration's [dynamics] section (vehl_dynamics.h; paper/MODEL.md s. 8) when that section or
`--coefficients FILE.csv` is given, and Lund's stability threshold at the whirl frequency itself
(vehl_dynamics_whirl: the coefficients at Omega = nu, not at a listed frequency). It prints them
with the summary, writes them to the HDF5 output (`/solution/dynamics`, every dataset with its unit) and to the CSV file, whose header
`frequency,kxx,kxy,kyx,kyy,cxx,cxy,cyx,cyy` is the layout a ROSS bearing element reads (SI, per
unit length: multiply by the bearing length L). The CSV is written under a unique temporary
name and renamed only when the whole run succeeded, as the HDF5 file is.
*/
#ifndef VEHL_DYNCLI_H
#define VEHL_DYNCLI_H
#include <stdio.h>
#include "vehl.h"
#include "vehl_dynamics.h"
#include "vehl_config.h"

#define VEHL_DYNCLI_ROOTS 4
#define VEHL_DYNCLI_EST_WARN 0.1 /* the halving estimate above which a warning goes to stderr */

typedef struct {
  size_t n;                /* frequencies */
  vehl_coefficients *c;    /* the coefficients at each (n) */
  double omega_ref;        /* Lund's reference speed |omega_J| [rad/s] (0: no Lund analysis) */
  double rotor_mass;       /* [kg/m], NAN if not given */
  int lund_status;         /* of vehl_dynamics_whirl (or -1: not run; > 0: refused, lund_msg) */
  char lund_msg[400];      /* why it was refused */
  size_t nroots;           /* whirl solutions found (roots; at most VEHL_DYNCLI_ROOTS kept) */
  vehl_whirl roots[VEHL_DYNCLI_ROOTS];     /* in increasing whirl frequency */
  size_t primary;          /* the deciding root (vehl_dynamics_whirl_primary; if nroots) */
  vehl_whirl_scan scan;    /* the frequency range searched and its cost */
  double K_eq, gamma, omega_th; /* Lund at the primary root ([N/m^2], [-], [rad/s]; NAN, NAN,
                                   INFINITY without a root) */
  int synchronous;         /* the frequency is the synchronous one (omega_J) */
  int thr_status;          /* the resolved threshold speed: -1 not run, 0 done, > 0 refused */
  vehl_threshold thr;      /* it (vehl_dynamics_threshold_speed) */
  char thr_msg[400];       /* why it was refused */
  /* the discretisation error by halving ([dynamics] error_estimate): per frequency
     max_ab |K_ab(N) - K_ab(N/2)| / max_ab |K_ab(N)|, the same for C; est_status -1: not asked,
     0: done, 1: not available (est_msg says why: N < 64, or a solve on N/2 stopped) */
  int est_status;
  size_t est_N;            /* the coarse grid, N/2 */
  double *errK, *errC;     /* (n) */
  char est_msg[400];
  double residual;         /* the largest relative residual of the GMRES solves (0: dense LU) */
  double rtol;             /* their tolerance */
} vehl_dyncli;

/* The coefficients about the converged state of `ws` at run->freq. Returns a status (the
   message through vehl_last_error). Free with vehl_dyncli_free. */
int vehl_dyncli_compute(vehl_workspace *ws, const vehl_run *run, vehl_dyncli *d);
void vehl_dyncli_free(vehl_dyncli *d);
/* the largest halving estimate over the frequencies, of K (damping = 0) or C; -1 if none */
double vehl_dyncli_est_max(const vehl_dyncli *d, int damping);
/* The summary lines (a table of at most 20 frequencies, then Lund's whirl ratio and threshold). */
void vehl_dyncli_print(FILE *out, const vehl_dyncli *d);
/* The arrays and Lund's results into `group` (e.g. "/solution/dynamics"). */
int vehl_dyncli_write_h5(vehl_file *f, const char *group, const vehl_dyncli *d);
/* The CSV into a new temporary file beside `path` (its name into tmp, size >= strlen(path) + 16,
   for a signal handler); 0 or VEHL_EIO with the system's reason. */
int vehl_dyncli_write_csv(const char *path, const vehl_dyncli *d, char *tmp, size_t ntmp);
/* commit = 1: rename tmp to path; 0: remove tmp. 0 or VEHL_EIO. */
int vehl_dyncli_csv_close(const char *path, const char *tmp, int commit);

#endif
