/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_dyncli.c: K(Omega), C(Omega) and Lund's threshold for the command line (vehl_dyncli.h)

The coefficients come from vehl_dynamics_coefficients (one complex solve per frequency, paper
MODEL.md s. 8), Lund's analysis at the whirl frequency from vehl_dynamics_whirl with the
journal's speed |omega_J| as the reference (the rotor is the journal). Nothing here computes
physics: it formats and writes.
*/
#include "vehl_dyncli.h"
#include <errno.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The discretisation error of the coefficients by halving (vehl_dynamics_halving): an estimate
   of the error at N of the right size, not a bound. */
static void estimate(const vehl_run *run, vehl_dyncli *d)
{
  d->est_status = -1;
  if (!run->dyn_estimate) return;
  d->est_N = run->par.N / 2;
  d->errK = malloc((d->n ? d->n : 1) * sizeof *d->errK);
  d->errC = malloc((d->n ? d->n : 1) * sizeof *d->errC);
  vehl_clear_error();
  int st = d->errK && d->errC ? vehl_dynamics_halving(&run->par, &run->opt, d->rtol, run->freq,
                                                      d->n, d->c, d->errK, d->errC)
                              : VEHL_ENOMEM;
  if (st) {
    snprintf(d->est_msg, sizeof d->est_msg, "%s", st == VEHL_ENOMEM && !vehl_last_error()[0]
             ? "out of memory" : vehl_last_error());
    free(d->errK); free(d->errC);
    d->errK = d->errC = NULL;
  }
  d->est_status = st ? 1 : 0;
  vehl_clear_error();
}

/* the largest estimate over the frequencies (K, C), or -1 */
double vehl_dyncli_est_max(const vehl_dyncli *d, int damping)
{
  if (d->est_status) return -1;
  double m = 0;
  for (size_t k = 0; k < d->n; k++) m = fmax(m, damping ? d->errC[k] : d->errK[k]);
  return m;
}

int vehl_dyncli_compute(vehl_workspace *ws, const vehl_run *run, vehl_dyncli *d)
{
  memset(d, 0, sizeof *d);
  d->lund_status = -1;
  d->thr_status = -1;
  d->K_eq = d->gamma = d->omega_th = NAN;
  d->rotor_mass = run->rotor_mass;
  d->synchronous = run->freq_synchronous;
  d->c = malloc((run->nfreq ? run->nfreq : 1) * sizeof *d->c);
  if (!d->c) VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
  d->n = run->nfreq;
  d->rtol = run->dyn_rtol > 0 ? run->dyn_rtol : VEHL_DYNAMICS_RTOL;
  int st = vehl_dynamics_set_tolerance(ws, d->rtol);
  if (!st) st = vehl_dynamics_coefficients(ws, run->freq, run->nfreq, d->c);
  if (st) return st;
  d->residual = vehl_dynamics_residual(ws);
  estimate(run, d);
  d->omega_ref = fabs(run->par.omega_J);
  if (d->n && d->omega_ref > 0) {
    /* Lund at the whirl frequency: with a viscoelastic body the coefficients depend on Omega and
       those at a listed frequency (the synchronous one by default) can put the threshold 7-9
       times too high or call an unstable rotor stable (paper/MODEL.md s. 8) */
    vehl_clear_error();
    d->lund_status = vehl_dynamics_whirl(ws, d->omega_ref, run->whirl_max, d->roots,
                                         VEHL_DYNCLI_ROOTS, &d->nroots, &d->scan);
    if (d->lund_status) { /* the search stopped (a solve, a singular C, the whirl out of range):
                             the coefficients stand, Lund's analysis is refused and says why */
      snprintf(d->lund_msg, sizeof d->lund_msg, "%s", vehl_last_error());
      if (d->lund_status < 0) d->lund_status = VEHL_EFAILED;
      vehl_clear_error();
      return VEHL_SUCCESS;
    }
    d->residual = fmax(d->residual, d->scan.residual);
    d->omega_th = INFINITY;
    const size_t nk = d->nroots < VEHL_DYNCLI_ROOTS ? d->nroots : VEHL_DYNCLI_ROOTS;
    d->primary = vehl_dynamics_whirl_primary(d->roots, nk);
    if (nk) { /* Lund's scaling on the deciding root's coefficients (1 kg/m without a mass;
                 their C passed the same check at the root) */
      const vehl_whirl *r = &d->roots[d->primary];
      double keq, gam;
      vehl_dynamics_lund(&r->c, d->omega_ref, run->rotor_mass == run->rotor_mass ?
                         run->rotor_mass : 1.0, &keq, &gam, &d->omega_th);
      d->K_eq = r->K_eq;
      d->gamma = r->gamma;
    }
    if (run->rotor_mass != run->rotor_mass) d->omega_th = NAN;
    /* the threshold speed with the state re-solved at every speed (Lund's scaling above assumes
       the coefficients unchanged: at the Fig. 3 point's SS, F = 1e-4, it is 14 times too high) */
    if (run->rotor_mass == run->rotor_mass && !run->threshold_scaled) {
      vehl_clear_error();
      d->thr_status = vehl_dynamics_threshold_speed(ws, &run->par, &run->opt, run->rotor_mass,
                                                    &d->thr);
      if (d->thr_status) {
        snprintf(d->thr_msg, sizeof d->thr_msg, "%s", vehl_last_error());
        if (d->thr_status < 0) d->thr_status = VEHL_EFAILED;
        vehl_clear_error();
      }
    }
  }
  return VEHL_SUCCESS;
}

void vehl_dyncli_free(vehl_dyncli *d)
{
  if (!d) return;
  free(d->c);
  free(d->errK);
  free(d->errC);
  d->c = NULL;
  d->errK = d->errC = NULL;
  d->n = 0;
}

/* the rotor mass's threshold speed: resolved (the state re-solved along the speed) unless
   [dynamics] threshold = scaled, and Lund's scaling at this state beside it */
static void print_threshold(FILE *out, const vehl_dyncli *d)
{
  fprintf(out, "rotor_mass = %.10g kg/m\n", d->rotor_mass);
  const char *sc = d->nroots ? "" : " (no whirl at this state: its scaling has no threshold)";
  if (d->thr_status < 0) { /* threshold = scaled */
    fprintf(out, "threshold_speed = %.10g rad/s (Lund's sqrt(K_eq / m) / gamma at this state, the "
                 "coefficients assumed unchanged at that speed: [dynamics] threshold = scaled)%s\n",
            d->omega_th, d->omega_th == 0 ? " (K_eq <= 0: unstable at any speed)" : sc);
    return;
  }
  if (d->thr_status > 0)
    fprintf(out, "# threshold speed: refused (status %d): %s\nthreshold_speed = nan rad/s "
                 "(refused)\n", d->thr_status, d->thr_msg);
  else {
    const vehl_threshold *t = &d->thr;
    fprintf(out, "# threshold speed: the journal speed at which the threshold mass is rotor_mass, "
                 "the steady state solved at\n# every speed (load W and omega_B held; %zu steady "
                 "and %zu frequency solves)\n", t->solves, t->frequencies);
    const char *lim = t->entrainment_limit ? ", 10 % short of the speed where the mean film "
                                             "speed vanishes" : "";
    if (isinf(t->omega_J))
      fprintf(out, "threshold_speed = inf rad/s (stable up to %.6g rad/s, the range searched%s)\n",
              fabs(t->searched_to), lim);
    else if (t->omega_J == 0)
      fprintf(out, "threshold_speed = 0 rad/s (unstable down to %.6g rad/s, the range "
                   "searched%s)\n", fabs(t->searched_to), lim);
    else {
      fprintf(out, "threshold_speed = %.10g rad/s\nthreshold_whirl_frequency = %.10g rad/s\n",
              fabs(t->omega_J), t->nu);
      if (t->jump)
        fprintf(out, "# at a jump of the threshold mass across rotor_mass, from %.6g to %.6g kg/m "
                     "(the steady state or the deciding whirl changes there), not a crossing\n",
                t->m_below, t->m_above);
    }
  }
  fprintf(out, "threshold_speed_scaled = %.10g rad/s (Lund's sqrt(K_eq / m) / gamma at this "
               "state, the coefficients assumed unchanged)%s\n", d->omega_th, sc);
}

void vehl_dyncli_print(FILE *out, const vehl_dyncli *d)
{
  const size_t show = d->n <= 20 ? d->n : 20;
  fprintf(out, "# dynamic coefficients per unit length (paper/MODEL.md s. 8): delta_F = -(K + i "
               "Omega C) delta_e;\n# K [N/m^2], C [N s/m^2], frequency Omega [rad/s]%s\n",
          d->synchronous ? " (synchronous: Omega = omega_J)" : "");
  const int est = d->est_status == 0;
  fprintf(out, "# %13s %13s %13s %13s %13s %13s %13s %13s %13s%s\n", "frequency", "kxx", "kxy",
          "kyx", "kyy", "cxx", "cxy", "cyx", "cyy", est ? "    err_K    err_C" : "");
  for (size_t k = 0; k < show; k++) {
    const vehl_coefficients *c = &d->c[k];
    fprintf(out, "  %13.6e", c->Omega);
    for (int j = 0; j < 4; j++) fprintf(out, " %13.6e", c->K[j]);
    for (int j = 0; j < 4; j++) fprintf(out, " %13.6e", c->C[j]);
    if (est) fprintf(out, " %8.1e %8.1e", d->errK[k], d->errC[k]);
    fprintf(out, "\n");
  }
  if (show < d->n) fprintf(out, "# ... %zu more frequencies in the output files\n", d->n - show);
  if (est)
    fprintf(out, "# discretisation error estimate: err_K = max |K(N) - K(N/2)| / max |K(N)|, "
                 "err_C likewise (N/2 = %zu);\n# largest err_K = %.2g, err_C = %.2g%s\n",
            d->est_N, vehl_dyncli_est_max(d, 0), vehl_dyncli_est_max(d, 1),
            fmax(vehl_dyncli_est_max(d, 0), vehl_dyncli_est_max(d, 1)) > VEHL_DYNCLI_EST_WARN ?
                " (above 10 %: not resolved on this grid, raise case.N)" : "");
  else if (d->est_status > 0)
    fprintf(out, "# discretisation error estimate: not available: %s\n", d->est_msg);
  if (d->residual > 0)
    fprintf(out, "# linear solves: GMRES, largest relative residual %.2g (tolerance rtol = %g; on "
                 "fine grids the round-off floor, accepted to 1e-7)\n", d->residual, d->rtol);
  else fprintf(out, "# linear solves: dense LU\n");
  if (d->lund_status < 0) {
    fprintf(out, "# Lund's analysis: not run (omega_J = 0: no rotor speed)\n");
    return;
  }
  if (d->lund_status > 0) {
    fprintf(out, "# Lund's analysis: refused (status %d): %s\n", d->lund_status, d->lund_msg);
    return;
  }
  fprintf(out, "# Lund's stability analysis of a rigid rotor at its whirl frequency nu: the "
               "coefficients at Omega = nu,\n# the roots of nu(K(Omega), C(Omega)) = Omega in "
               "[0, %.6g] rad/s (%zu-point scan, Brent; %zu frequency solves),\n# reference "
               "speed |omega_J| = %.10g rad/s\n", d->scan.Omega_hi, d->scan.points,
          d->scan.solves, d->omega_ref);
  if (!d->nroots) {
    fprintf(out, "whirl_ratio = nan (no whirl solution for Omega in [0, %.6g] rad/s: stable at "
                 "any rotor mass at this speed)\n", d->scan.Omega_hi);
    if (d->rotor_mass == d->rotor_mass) print_threshold(out, d);
    return;
  }
  const vehl_whirl *r = &d->roots[d->primary];
  fprintf(out, "whirl_frequency = %.10g rad/s\n", r->nu);
  fprintf(out, "whirl_ratio = %.10g\n", d->gamma);
  double kmax = 0;
  for (int j = 0; j < 4; j++) kmax = fmax(kmax, fabs(r->c.K[j]));
  /* the solve leaves K an error of about 1 rtol of max |Z|: a K_eq below 1e-8 of max |K| has no
     sign (the full-Sommerfeld bearing's is 0 exactly, MODEL.md s. 8) */
  const int keq0 = fabs(d->K_eq) <= 1e-8 * kmax;
  fprintf(out, "K_eq = %.10g N/m^2%s\n", d->K_eq, keq0 ?
          " (0 within the solve's error, below 1e-8 of max |K|: unstable at any practical mass, "
          "as the full-Sommerfeld bearing)" : "");
  fprintf(out, "threshold_mass = %.10g kg/m%s\n", r->m_th,
          keq0 ? " (from a K_eq that is 0 within the solve's error: no threshold)"
               : r->m_th > 0 ? "" : " (K_eq <= 0: unstable at any mass)");
  if (d->rotor_mass == d->rotor_mass) print_threshold(out, d);
  const size_t nk = d->nroots < VEHL_DYNCLI_ROOTS ? d->nroots : VEHL_DYNCLI_ROOTS;
  for (size_t i = 0; i < nk; i++)
    if (i != d->primary)
      fprintf(out, "# another whirl solution: nu = %.10g rad/s, K_eq = %.10g N/m^2, threshold "
                   "mass %.10g kg/m%s\n", d->roots[i].nu, d->roots[i].K_eq, d->roots[i].m_th,
              d->roots[i].K_eq > 0 ? "" : " (K_eq <= 0: no crossing for a positive mass)");
  if (d->nroots > nk) fprintf(out, "# ... %zu more whirl solutions\n", d->nroots - nk);
}

int vehl_dyncli_write_h5(vehl_file *f, const char *g, const vehl_dyncli *d)
{
  const size_t n = d->n;
  double *v = malloc((n ? n : 1) * sizeof *v);
  if (!v) VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
  static const char *kn[4] = {"kxx", "kxy", "kyx", "kyy"}, *cn[4] = {"cxx", "cxy", "cyx", "cyy"};
  int st = 0;
  for (size_t k = 0; k < n; k++) v[k] = d->c[k].Omega;
  st |= vehl_io_write_array(f, g, "frequency", v, n, "rad/s");
  for (int j = 0; j < 4; j++) {
    for (size_t k = 0; k < n; k++) v[k] = d->c[k].K[j];
    st |= vehl_io_write_array(f, g, kn[j], v, n, "N/m^2");
    for (size_t k = 0; k < n; k++) v[k] = d->c[k].C[j];
    st |= vehl_io_write_array(f, g, cn[j], v, n, "N s/m^2");
  }
  free(v);
  st |= vehl_io_attr_string(f, g, "convention",
                            "delta_F = -(K + i Omega C) delta_e on the journal, x and y as in "
                            "MODEL.md s. 1, per unit length (multiply by the bearing length L); "
                            "cavitation boundary held at its steady position (MODEL.md s. 8)");
  st |= vehl_io_attr_string(f, g, "frequencies", d->synchronous ? "synchronous" : "given");
  st |= vehl_io_attr_double(f, g, "omega_ref", d->omega_ref, "rad/s");
  st |= vehl_io_attr_double(f, g, "gmres_relative_residual", d->residual, "1");
  st |= vehl_io_attr_double(f, g, "gmres_tolerance", d->rtol, "1");
  st |= vehl_io_attr_string(f, g, "linear_solver", d->residual > 0 ? "GMRES" : "dense LU");
  if (d->est_status == 0) {
    st |= vehl_io_write_array(f, g, "err_K", d->errK, n, "1");
    st |= vehl_io_write_array(f, g, "err_C", d->errC, n, "1");
    st |= vehl_io_attr_double(f, g, "error_estimate_N", (double)d->est_N, "1");
    st |= vehl_io_attr_string(f, g, "error_estimate",
                              "err_K = max_ab |K_ab(N) - K_ab(N/2)| / max_ab |K_ab(N)| per "
                              "frequency, err_C likewise: the state and coefficients solved again "
                              "on error_estimate_N arcs (an estimate of the error at N, not a "
                              "bound)");
  } else if (d->est_status > 0)
    st |= vehl_io_attr_string(f, g, "error_estimate", d->est_msg);
  if (d->lund_status > 0) st |= vehl_io_attr_string(f, g, "lund_refused", d->lund_msg);
  if (d->lund_status == 0) {
    st |= vehl_io_attr_string(f, g, "lund_convention",
                              "Lund's threshold at the whirl frequency: the coefficients at Omega "
                              "= nu, the roots of nu(K(Omega), C(Omega)) = Omega in [0, "
                              "lund_scan_max]; the threshold speed as threshold_method says");
    st |= vehl_io_attr_double(f, g, "lund_scan_max", d->scan.Omega_hi, "rad/s");
    st |= vehl_io_attr_double(f, g, "whirl_solutions", (double)d->nroots, "1");
    if (d->nroots) {
      st |= vehl_io_attr_double(f, g, "lund_frequency", d->roots[d->primary].nu, "rad/s");
      st |= vehl_io_attr_double(f, g, "whirl_ratio", d->gamma, "1");
      st |= vehl_io_attr_double(f, g, "K_eq", d->K_eq, "N/m^2");
      st |= vehl_io_attr_double(f, g, "threshold_mass", d->roots[d->primary].m_th, "kg/m");
    } else st |= vehl_io_attr_double(f, g, "whirl_ratio", NAN, "1");
    if (d->rotor_mass == d->rotor_mass) {
      st |= vehl_io_attr_double(f, g, "rotor_mass", d->rotor_mass, "kg/m");
      st |= vehl_io_attr_double(f, g, "threshold_speed_scaled", d->omega_th, "rad/s");
      if (d->thr_status < 0) {
        st |= vehl_io_attr_double(f, g, "threshold_speed", d->omega_th, "rad/s");
        st |= vehl_io_attr_string(f, g, "threshold_method", "scaled: Lund's sqrt(K_eq / m) / "
                                  "gamma at this state, the coefficients assumed unchanged");
      } else if (d->thr_status > 0) {
        st |= vehl_io_attr_double(f, g, "threshold_speed", NAN, "rad/s");
        st |= vehl_io_attr_string(f, g, "threshold_refused", d->thr_msg);
      } else {
        st |= vehl_io_attr_double(f, g, "threshold_speed", fabs(d->thr.omega_J), "rad/s");
        st |= vehl_io_attr_double(f, g, "threshold_whirl_frequency", d->thr.nu, "rad/s");
        st |= vehl_io_attr_double(f, g, "threshold_search_end", fabs(d->thr.searched_to), "rad/s");
        st |= vehl_io_attr_double(f, g, "threshold_jump", (double)d->thr.jump, "1");
        st |= vehl_io_attr_string(f, g, "threshold_method", "resolved: the journal speed at which "
                                  "the threshold mass is rotor_mass, the steady state solved at "
                                  "every speed, load W and omega_B held");
      }
    }
  }
  return st ? VEHL_EIO : VEHL_SUCCESS;
}

int vehl_dyncli_write_csv(const char *path, const vehl_dyncli *d, char *tmp, size_t ntmp)
{
  if (snprintf(tmp, ntmp, "%s.tmp-XXXXXX", path) >= (int)ntmp)
    VEHL_ERRORF(VEHL_EIO, "coefficients = %s: path too long", path);
  int fd = mkstemp(tmp);
  if (fd < 0) {
    int e = errno;
    tmp[0] = '\0';
    VEHL_ERRORF(VEHL_EIO, "coefficients = %s: cannot create the file: %s", path, strerror(e));
  }
  mode_t um = umask(0); /* the permissions of a file made by fopen (mkstemp gives 0600) */
  umask(um);
  FILE *o = fchmod(fd, 0666 & ~um) == 0 ? fdopen(fd, "w") : NULL;
  if (!o) { close(fd); unlink(tmp); tmp[0] = '\0'; VEHL_ERROR("coefficients: fdopen failed", VEHL_EIO); }
  fprintf(o, "frequency,kxx,kxy,kyx,kyy,cxx,cxy,cyx,cyy\n");
  for (size_t k = 0; k < d->n; k++) {
    const vehl_coefficients *c = &d->c[k];
    fprintf(o, "%.17g", c->Omega);
    for (int j = 0; j < 4; j++) fprintf(o, ",%.17g", c->K[j]);
    for (int j = 0; j < 4; j++) fprintf(o, ",%.17g", c->C[j]);
    fprintf(o, "\n");
  }
  int bad = fflush(o) != 0 || ferror(o) || fsync(fileno(o)) != 0;
  int e = errno;
  if (fclose(o) != 0 && !bad) { bad = 1; e = errno; }
  if (bad) {
    unlink(tmp);
    tmp[0] = '\0';
    VEHL_ERRORF(VEHL_EIO, "coefficients = %s: write failed: %s", path, strerror(e));
  }
  return VEHL_SUCCESS;
}

int vehl_dyncli_csv_close(const char *path, const char *tmp, int commit)
{
  if (!tmp[0]) return VEHL_SUCCESS;
  if (!commit) { unlink(tmp); return VEHL_SUCCESS; }
  if (rename(tmp, path) != 0) {
    int e = errno;
    unlink(tmp);
    VEHL_ERRORF(VEHL_EIO, "coefficients = %s: cannot rename the temporary file: %s", path,
                strerror(e));
  }
  return VEHL_SUCCESS;
}
