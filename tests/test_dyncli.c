/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_dyncli.c: the dynamic coefficients through the command line ([dynamics], --coefficients)

The binary (`$VEHL_BIN`, default build/vehl) is run as a user would:

- the CSV (header, rows) and the HDF5 group /solution/dynamics hold what the library gives when
  called directly with the same parameters (vehl_params_paper + vehl_solve +
  vehl_dynamics_coefficients in-process), and the summary's whirl frequency, ratio, K_eq and
  threshold speed are vehl_dynamics_whirl's (Lund at the whirl frequency itself), the same
  whatever frequencies are listed (a light load, where the rotor whirls);
- the default frequency is the synchronous one (omega_J); a range gives its points;
- K and C are even in Omega (a real linear system: Z(-Omega) = conj Z(Omega)), computed
  independently at +-Omega;
- bad input (non-finite or too many frequencies, a rotor mass <= 0, dynamics with a sweep or a dry
  contact, an unusable CSV path) is refused with exit 2 and a message naming the key, and leaves
  no file; a stopped solve leaves no CSV.
*/
#include "check.h"
#include "runcmd.h"
#include "vehl.h"
#include <glob.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static char tmp[256];
static char *const out = runcmd_out, *const err = runcmd_err; /* runcmd.h */

static const char *bin(void) { return runcmd_bin(); }

static int sh(const char *cmd) { return runcmd_sh(tmp, cmd); }

static int vehl(const char *args) { return runcmd_vehl(tmp, args); }

static int exists(const char *path)
{
  struct stat sb;
  return stat(path, &sb) == 0;
}

static int tmp_left(const char *path)
{
  char pat[400];
  snprintf(pat, sizeof pat, "%s.tmp*", path);
  glob_t gl;
  int n = glob(pat, 0, NULL, &gl) == 0 ? (int)gl.gl_pathc : 0;
  if (n) globfree(&gl);
  return n;
}

static const char *oneline(const char *s, size_t max)
{
  static char buf[4][512];
  static int k;
  char *b = buf[k++ % 4];
  size_t i = 0;
  for (; *s && i + 4 < sizeof buf[0] && i < max; s++) {
    if (*s == '\n') { if (s[1]) { memcpy(b + i, " | ", 3); i += 3; } }
    else b[i++] = *s;
  }
  b[i] = '\0';
  return b;
}

static double stdout_value(const char *key)
{
  char pat[64];
  snprintf(pat, sizeof pat, "%s = ", key);
  for (const char *p = out; (p = strstr(p, pat)); p++)
    if (p == out || p[-1] == '\n') return strtod(p + strlen(pat), NULL);
  return NAN;
}

/* the CSV: header into hdr, rows of 9 numbers into v (at most cap rows); returns the rows */
static int read_csv(const char *path, char *hdr, size_t nh, double (*v)[9], int cap)
{
  FILE *f = fopen(path, "r");
  hdr[0] = '\0';
  if (!f) return -1;
  char line[1024];
  int n = 0;
  if (fgets(line, sizeof line, f)) snprintf(hdr, nh, "%.200s", line);
  while (fgets(line, sizeof line, f)) {
    if (n >= cap) { n = cap + 1; break; }
    char *p = line, *e;
    int k = 0;
    for (; k < 9; k++) {
      v[n][k] = strtod(p, &e);
      if (e == p) break;
      p = *e == ',' ? e + 1 : e;
    }
    if (k < 9 || (*p && *p != '\n')) { fclose(f); return -2; }
    n++;
  }
  fclose(f);
  return n;
}

static double h5_dyn(const char *file, const char *name, size_t k)
{
  vehl_h5 *f = vehl_h5_open(file);
  size_t n = 0;
  double *v = f ? vehl_h5_array(f, "/solution/dynamics", name, &n) : NULL;
  double r = v && k < n ? v[k] : NAN;
  free(v);
  vehl_h5_close(f);
  return r;
}

static double relmax(const double *a, const double *b, int n)
{
  double m = 0, s = 0;
  for (int k = 0; k < n; k++) s = fmax(s, fabs(b[k]));
  for (int k = 0; k < n; k++) m = fmax(m, fabs(a[k] - b[k]));
  return s > 0 ? m / s : m;
}

static void test_good(void)
{
  char args[2048], csv[300], h5[300], hdr[256];
  double v[16][9];
  const size_t N = 128;
  /* the library, in-process: HS at the paper's point */
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
  vehl_workspace *w = vehl_workspace_alloc(N);
  vehl_result *r = vehl_result_alloc(N);
  vehl_solver_opts o = vehl_solver_opts_default();
  int st = vehl_solve(w, &p, &o, r);
  const double Om[4] = {0.2, 0, -0.2, -0.4};
  vehl_coefficients c[4];
  st |= vehl_dynamics_coefficients(w, Om, 4, c);
  check_true("dyncli: direct solve and coefficients", st == 0, "status %d", st);

  snprintf(csv, sizeof csv, "%s/k.csv", tmp);
  snprintf(h5, sizeof h5, "%s/k.h5", tmp);
  snprintf(args, sizeof args, "examples/hs.ini --N=%zu --frequencies=\"0.2, 0 -0.2\" "
           "--dynamics.rotor_mass=5 --coefficients %s -o %s", N, csv, h5);
  int rc = vehl(args);
  check_true("dyncli: exit 0", rc == 0, "%d; stderr: %s", rc, oneline(err, 200));
  int n = read_csv(csv, hdr, sizeof hdr, v, 16);
  check_true("dyncli CSV: the ROSS header, one row per frequency",
             n == 3 && !strcmp(hdr, "frequency,kxx,kxy,kyx,kyy,cxx,cxy,cyx,cyy\n"), "%d rows, "
             "header %s", n, oneline(hdr, 100));
  if (n != 3) return;
  double kc[9], worst = 0, worst_h5 = 0;
  static const char *names[9] = {"frequency", "kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"};
  for (int k = 0; k < 3; k++) {
    kc[0] = c[k].Omega;
    for (int j = 0; j < 4; j++) { kc[1 + j] = c[k].K[j]; kc[5 + j] = c[k].C[j]; }
    worst = fmax(worst, fmax(relmax(v[k] + 1, kc + 1, 4), relmax(v[k] + 5, kc + 5, 4)));
    worst = fmax(worst, fabs(v[k][0] - kc[0]));
    for (int j = 0; j < 9; j++) {
      double hv = h5_dyn(h5, names[j], (size_t)k);
      worst_h5 = fmax(worst_h5, hv == v[k][j] ? 0 : isnan(hv) ? INFINITY : fabs(hv - v[k][j]) /
                                                   fmax(fabs(v[k][j]), 1e-300));
    }
  }
  check_close("dyncli CSV vs the library in-process (rel. to max |K|, |C|)", worst, 0, 0, 1e-9,
              "vehl_params_paper + vehl_solve + vehl_dynamics_coefficients, HS, N = 128");
  check_close("dyncli HDF5 /solution/dynamics vs the CSV (every entry, rel.)", worst_h5, 0, 0,
              1e-15, "the same numbers (%.17g in the CSV)");
  /* Lund at the whirl frequency (vehl_dynamics_whirl in-process): the paper's point has none */
  vehl_whirl wr[2];
  size_t nwr = 9;
  st = vehl_dynamics_whirl(w, p.omega_J, 0, wr, 2, &nwr, NULL);
  check_true("dyncli: Lund in-process: the Fig. 3 point has no whirl solution", st == 0 && nwr == 0,
             "status %d, %zu roots", st, nwr);
  const double g = stdout_value("whirl_ratio"), t = stdout_value("threshold_speed");
  const double ts = stdout_value("threshold_speed_scaled");
  check_true("dyncli summary: no whirl solution at this speed: whirl_ratio nan, the scaled "
             "threshold inf (rotor_mass = 5 kg/m)", isnan(g) && isinf(ts) &&
             stdout_value("rotor_mass") == 5 &&
             strstr(out, "no whirl solution for Omega in [0, 0.8] rad/s"),
             "whirl_ratio %g, scaled threshold %g", g, ts);
  /* the resolved threshold speed: the library's, in-process */
  vehl_threshold T;
  st = vehl_dynamics_threshold_speed(w, &p, &o, 5.0, &T);
  check_close("dyncli summary: threshold_speed (resolved) vs vehl_dynamics_threshold_speed",
              t, st ? NAN : fabs(T.omega_J), 1e-9, 0, "in-process, HS N = 128, m = 5 kg/m");
  snprintf(args, sizeof args, "h5dump -a /solution/dynamics/kxx/unit -a /solution/dynamics/cyy/unit "
           "-a /solution/dynamics/frequency/unit %s", h5);
  rc = sh(args);
  check_true("dyncli HDF5: units N/m^2, N s/m^2, rad/s", rc == 0 && strstr(out, "\"N/m^2\"") &&
             strstr(out, "\"N s/m^2\"") && strstr(out, "\"rad/s\""), "%s", oneline(out, 200));
  /* evenness: a real system, Z(-Omega) = conj Z(Omega), so K and C are even in Omega */
  check_close("dyncli: K, C at Omega = -0.2 vs +0.2 rad/s (rel.)",
              fmax(relmax(v[2] + 1, v[0] + 1, 4), relmax(v[2] + 5, v[0] + 5, 4)), 0, 0, 1e-9,
              "real linear system: Z(-Omega) = conj Z(Omega), independent solves");

  /* default: the synchronous frequency omega_J, no [dynamics] section needed */
  snprintf(args, sizeof args, "examples/hs.ini --N=%zu --coefficients=%s", N, csv);
  rc = vehl(args);
  n = read_csv(csv, hdr, sizeof hdr, v, 16);
  check_true("dyncli default: one synchronous row, Omega = omega_J = -0.4 rad/s",
             rc == 0 && n == 1 && v[0][0] == -0.4 && strstr(out, "synchronous"), "exit %d, %d "
             "rows, Omega %g", rc, n, n > 0 ? v[0][0] : NAN);
  if (n == 1) {
    kc[0] = 0;
    for (int j = 0; j < 4; j++) { kc[1 + j] = c[3].K[j]; kc[5 + j] = c[3].C[j]; }
    check_close("dyncli default: the synchronous coefficients vs in-process (rel.)",
                fmax(relmax(v[0] + 1, kc + 1, 4), relmax(v[0] + 5, kc + 5, 4)), 0, 0, 1e-9,
                "vehl_dynamics_coefficients at Omega = -0.4 rad/s");
  }
  /* a range, and the summary without a CSV */
  snprintf(args, sizeof args, "examples/hs.ini --N=%zu --frequencies=\"-0.4 : 0.4 : 5\" "
           "--coefficients %s", N, csv);
  rc = vehl(args);
  n = read_csv(csv, hdr, sizeof hdr, v, 16);
  check_true("dyncli range -0.4 : 0.4 : 5: five rows, 0 included",
             rc == 0 && n == 5 && v[2][0] == 0 && v[4][0] == 0.4, "exit %d, %d rows", rc, n);
  rc = vehl("examples/ss.ini --N=128 --frequencies=0");
  check_true("dyncli [dynamics] without a file: the table and Lund on stdout",
             rc == 0 && strstr(out, "kxx") && strstr(out, "whirl_ratio = ") &&
             !strstr(out, "threshold_speed"), "exit %d: %s", rc, oneline(err, 200));
  /* a light load (HS, F = 2e-5), where the rotor whirls: the threshold is at the whirl frequency,
     whatever frequencies are listed (before, the first one decided: 0 gave "unstable at any
     speed", the synchronous default a threshold speed 7 times too high) */
  {
    vehl_params pl = vehl_params_paper(VEHL_PAIR_HS, 2e-5, 0.2, -0.4, N);
    vehl_workspace *wl = vehl_workspace_alloc(N);
    vehl_result *rl = vehl_result_alloc(N);
    int sl = vehl_solve(wl, &pl, &o, rl);
    size_t nl = 0;
    if (!sl) sl = vehl_dynamics_whirl(wl, pl.omega_J, 0, wr, 2, &nl, NULL);
    check_true("dyncli light load: in-process, one whirl solution", sl == 0 && nl == 1,
               "status %d, %zu roots", sl, nl);
    const char *lists[3] = {"0", "-0.4", "0.3, 0"};
    double nu[3], th[3], keq[3];
    for (int k = 0; k < 3; k++) {
      snprintf(args, sizeof args, "examples/hs.ini --N=%zu --F=2e-5 --frequencies=\"%s\" "
               "--rotor_mass=5 --threshold=scaled -o %s", N, lists[k], h5);
      rc = vehl(args);
      nu[k] = rc == 0 ? stdout_value("whirl_frequency") : NAN;
      th[k] = rc == 0 ? stdout_value("threshold_speed") : NAN;
      keq[k] = rc == 0 ? stdout_value("K_eq") : NAN;
    }
    /* the HDF5 attributes of the last run: the root at full precision, the convention stated */
    vehl_h5 *hf = vehl_h5_open(h5);
    double hnu = NAN, hm = NAN;
    char *conv = hf ? vehl_h5_string(hf, "/solution/dynamics", "lund_convention") : NULL;
    if (hf) {
      vehl_h5_scalar(hf, "/solution/dynamics", "lund_frequency", &hnu);
      vehl_h5_scalar(hf, "/solution/dynamics", "threshold_mass", &hm);
    }
    check_true("dyncli light load HDF5: lund_frequency, threshold_mass = the root's; "
               "lund_convention 'at the whirl frequency'", sl == 0 && nl == 1 &&
               fabs(hnu - wr[0].nu) <= 1e-12 * wr[0].nu && fabs(hm - wr[0].m_th) <= 1e-9 * wr[0].m_th
               && conv && strstr(conv, "at the whirl frequency"), "nu %.12g (%.12g), m_th %.10g "
               "(%.10g), convention %s", hnu, wr[0].nu, hm, wr[0].m_th, conv ? conv : "-");
    free(conv);
    vehl_h5_close(hf);
    /* whirl_max: 0.03 rad/s, below the whirl, doubles to 0.12 and finds it; 0.003 is 4
       doublings short: Lund refused (said, with the reason, in the summary, on stderr and in the
       HDF5 file), the coefficients still written, exit 0 */
    snprintf(args, sizeof args, "examples/hs.ini --N=%zu --F=2e-5 --frequencies=0 "
             "--whirl_max=0.03", N);
    rc = vehl(args);
    const double nuw = rc == 0 ? stdout_value("whirl_frequency") : NAN;
    check_true("dyncli whirl_max = 0.03 rad/s: doubled to 0.12, the same whirl frequency",
               rc == 0 && sl == 0 && nl == 1 && fabs(nuw - wr[0].nu) <= 1e-9 * wr[0].nu &&
               strstr(out, "in [0, 0.12] rad/s"), "exit %d, nu %.10g (%.10g)", rc, nuw,
               nl ? wr[0].nu : NAN);
    snprintf(args, sizeof args, "examples/hs.ini --N=%zu --F=2e-5 --frequencies=0 "
             "--whirl_max=0.003 --coefficients %s -o %s", N, csv, h5);
    rc = vehl(args);
    int ncsv = read_csv(csv, hdr, sizeof hdr, v, 16);
    hf = vehl_h5_open(h5);
    char *why = hf ? vehl_h5_string(hf, "/solution/dynamics", "lund_refused") : NULL;
    check_true("dyncli whirl_max = 0.003 rad/s: Lund refused with its reason, the coefficients "
               "written, exit 0", rc == 0 && ncsv == 1 && strstr(out, "Lund's analysis: refused") &&
               strstr(err, "Lund's analysis refused (the coefficients stand)") && why &&
               strstr(why, "still above Omega = 0.048") && !strstr(out, "whirl_ratio"),
               "exit %d, %d rows, HDF5 %s: %s", rc, ncsv, why ? why : "-", oneline(err, 200));
    free(why);
    vehl_h5_close(hf);
    if (sl == 0 && nl == 1) {
      const double ths = sqrt(wr[0].K_eq / 5.0) / wr[0].gamma;
      double e = 0;
      for (int k = 0; k < 3; k++)
        e = fmax(e, fmax(fmax(fabs(nu[k] - wr[0].nu) / wr[0].nu, fabs(th[k] - ths) / ths),
                         fabs(keq[k] - wr[0].K_eq) / wr[0].K_eq));
      check_close("dyncli light load: whirl_frequency, K_eq, threshold_speed for frequencies 0 | "
                  "-0.4 | 0.3, 0 vs vehl_dynamics_whirl (rel.)", isnan(e) ? INFINITY : e, 0, 0,
                  1e-9, "the in-process root; the printed %.10g");
    }
    vehl_result_free(rl);
    vehl_workspace_free(wl);
  }
  /* a rigid bearing at a light load: a finite threshold; the summary (at the whirl frequency) is
     vehl_dynamics_lund on the CSV's own numbers at Omega = 0 (rigid: K, C independent of Omega), and the whirl ratio is the classic half-frequency whirl of the mean film
     speed omega_eff = 2 |u_bar| / R_B at small eccentricity */
  char ini[300];
  snprintf(ini, sizeof ini, "%s/rigid.ini", tmp);
  FILE *fi = fopen(ini, "w");
  if (fi) { fputs("[case]\nW = 1\nN = 128\n[bearing]\nmaterial = rigid\n", fi); fclose(fi); }
  snprintf(args, sizeof args, "%s --frequencies=0 --rotor_mass=5 --coefficients %s", ini, csv);
  /* (the resolved threshold of this case: below) */
  rc = vehl(args);
  n = read_csv(csv, hdr, sizeof hdr, v, 16);
  check_true("dyncli rigid bearing: exit 0, one row", rc == 0 && n == 1, "exit %d, %d rows: %s",
             rc, n, oneline(err, 200));
  if (n == 1) {
    vehl_coefficients cc = {.Omega = v[0][0]};
    for (int j = 0; j < 4; j++) { cc.K[j] = v[0][1 + j]; cc.C[j] = v[0][5 + j]; }
    double Keq, gam, wth;
    st = vehl_dynamics_lund(&cc, 0.4, 5.0, &Keq, &gam, &wth);
    check_close("dyncli rigid: summary whirl_ratio vs Lund on the CSV's coefficients",
                stdout_value("whirl_ratio"), gam, 1e-8, 0, "vehl_dynamics_lund, omega_ref = |omega_J|");
    check_close("dyncli rigid: summary threshold_speed_scaled vs Lund on the CSV's coefficients",
                stdout_value("threshold_speed_scaled"), wth, 1e-8, 0,
                "vehl_dynamics_lund, m = 5 kg/m");
    /* the resolved threshold: at this tiny load (W = 1 N/m) the last cavitated arcs vanish as
       the speed rises, K_eq drops to 0 (full film, Sommerfeld's K_eq = 0) and the threshold
       mass jumps across 5 kg/m there: reported as a jump, not a crossing */
    check_true("dyncli rigid: the resolved threshold is at a jump of the threshold mass, said so",
               strstr(out, "at a jump of the threshold mass across rotor_mass") &&
               stdout_value("threshold_speed") > 0.4, "threshold %g: %s",
               stdout_value("threshold_speed"), oneline(out + (strlen(out) > 600 ?
                                                              strlen(out) - 600 : 0), 600));
    const double RJ = 0.1 - 5e-4, weff = fabs(0.2 * 0.1 - 0.4 * RJ) / 0.1;
    check_close("dyncli rigid: whirl ratio at eps ~ 0.07 vs half the mean film speed",
                gam, weff / 2 / 0.4, 1e-2, 0, "half-frequency whirl at small eps (Lund 1966; "
                "Childs 1993): nu -> omega_eff / 2, omega_eff = (U_B + U_J) / R_B");
  }
  /* the rigid full-Sommerfeld bearing: K_eq = 0 exactly (MODEL.md s. 8), computed as round-off
     of either sign: the summary says it has none */
  fi = fopen(ini, "w");
  if (fi) { fputs("[case]\nW = 1\nN = 128\ncavitation = none\n[bearing]\nmaterial = rigid\n", fi); fclose(fi); }
  snprintf(args, sizeof args, "%s --frequencies=0 --rotor_mass=5", ini);
  rc = vehl(args);
  check_true("dyncli rigid full Sommerfeld: K_eq '0 within the solve's error', unstable; the "
             "resolved threshold 0 (unstable at every speed searched)",
             rc == 0 && strstr(out, "0 within the solve's error") &&
             strstr(out, "threshold_speed = 0 rad/s (unstable down to") &&
             fabs(stdout_value("K_eq")) <= 1e-8 * 1.0 / 5e-4, "exit %d, K_eq %g (W/c = 2000 "
             "N/m^2): %s", rc,
             stdout_value("K_eq"), oneline(err, 200));
  vehl_result_free(r);
  vehl_workspace_free(w);
}

typedef struct { const char *args; int code; const char *msg; } bad_case;

/* [dynamics] error_estimate = halving (the default): the file's err_K, err_C against the error
   measured against a fine grid (an independent solution of the same model on N = 8192 arcs,
   in-process). The coefficients' grid error is first order and oscillates with N, so the change
   from N/2 can exceed the error many times where N lands near the limit by chance: HS's C_yy(0)
   is 824, 881, 855, 869, 875, 878.6, 877.0, 877.8 kN s/m^2 at N = 128 .. 16384. Measured
   (session 9; HS, SH, SS at the Fig. 3 point, Omega = 0 .. 0.8 rad/s, K and C, 54 values per
   grid, against N = 8192): estimate / error 0.85-11 at N = 256, 0.80-2.4 at 512, 1.6-11 at 1024
   (the reference's own error no longer small there). The property checked:
   the estimate never hides the error (>= 0.5 of it) and is not absurd (<= 20 times). */
static void test_estimate(void)
{
  char args[1024], h5[300];
  const size_t NR = 8192;
  snprintf(h5, sizeof h5, "%s/e.h5", tmp);
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, NR);
  vehl_workspace *w = vehl_workspace_alloc(NR);
  vehl_result *r = vehl_result_alloc(NR);
  vehl_solver_opts o = vehl_solver_opts_default();
  const double Om[2] = {0, 0.4};
  vehl_coefficients ref[2];
  int st = vehl_solve(w, &p, &o, r);
  if (!st) st = vehl_dynamics_coefficients(w, Om, 2, ref);
  check_true("dyncli estimate: the reference on N = 8192", st == 0, "status %d", st);
  static const char *kn[4] = {"kxx", "kxy", "kyx", "kyy"}, *cn[4] = {"cxx", "cxy", "cyx", "cyy"};
  for (size_t N = 256; N <= 512 && !st; N *= 2) {
    snprintf(args, sizeof args, "examples/hs.ini --N=%zu --frequencies=\"0 0.4\" -o %s", N, h5);
    int rc = vehl(args);
    char lab[200];
    snprintf(lab, sizeof lab, "dyncli estimate N = %zu: exit 0, the summary's line", N);
    check_true(lab, rc == 0 && strstr(out, "# discretisation error estimate: err_K = max |K(N) - "
                                      "K(N/2)|"), "exit %d: %s", rc, oneline(err, 200));
    for (size_t k = 0; k < 2; k++) {
      double K[4], C[4];
      for (int j = 0; j < 4; j++) { K[j] = h5_dyn(h5, kn[j], k); C[j] = h5_dyn(h5, cn[j], k); }
      const double e[2] = {relmax(K, ref[k].K, 4), relmax(C, ref[k].C, 4)};
      const double sv[2] = {h5_dyn(h5, "err_K", k), h5_dyn(h5, "err_C", k)};
      for (int q = 0; q < 2; q++) {
        snprintf(lab, sizeof lab, "dyncli estimate HS N = %zu, Omega = %g: err_%c / (error vs N "
                 "= 8192) in [0.5, 20]", N, Om[k], q ? 'C' : 'K');
        check_true(lab, sv[q] >= 0.5 * e[q] && sv[q] <= 20 * e[q], "estimate %.3g, error %.3g "
                   "(ratio %.2f)", sv[q], e[q], sv[q] / e[q]);
      }
    }
  }
  vehl_result_free(r);
  vehl_workspace_free(w);
  /* a heavy load (F = 2e-2, h_min/c 0.008): C(0) changes sign between N = 256 and 512; the
     warning names it, the run stands (exit 0) */
  snprintf(args, sizeof args, "examples/hs.ini --N=512 --F=2e-2 --frequencies=0");
  int rc = vehl(args);
  check_true("dyncli estimate: heavy load, warned (not resolved on this grid), exit 0",
             rc == 0 && strstr(err, "warning: the dynamic coefficients are not resolved on N = "
                               "512 arcs") && strstr(out, "above 10 %: not resolved"),
             "exit %d: %s", rc, oneline(err, 240));
  /* none: no estimate, no warning; N = 32: not available, said so */
  snprintf(args, sizeof args, "examples/hs.ini --N=512 --F=2e-2 --frequencies=0 "
           "--error_estimate=none");
  rc = vehl(args);
  check_true("dyncli estimate = none: no estimate, no warning", rc == 0 &&
             !strstr(out, "error estimate") && !strstr(err, "warning"), "exit %d: %s", rc,
             oneline(err, 200));
  snprintf(args, sizeof args, "examples/hs.ini --N=32 --frequencies=0");
  rc = vehl(args);
  check_true("dyncli estimate at N = 32: not available, said so", rc == 0 &&
             strstr(out, "error estimate: not available: N = 32: halving needs N >= 64"),
             "exit %d: %s", rc, oneline(out, 200));
}

static void test_bad(void)
{
  static const bad_case cases[] = {
    {"--frequencies=nan", 2, "dynamics.frequencies: 'nan' must be finite"},
    {"--frequencies=\"0 inf\"", 2, "dynamics.frequencies: 'inf' must be finite"},
    {"--frequencies=\"0 : 1 : 10001\"", 2, "10001 frequencies: at most 10000"},
    {"--frequencies=fast", 2, "dynamics.frequencies = fast: 'fast' is not a number"},
    {"--frequencies=\"0 : 1\"", 2, "a range is 'from : to : points [lin|log]'"},
    {"--rotor_mass=0", 2, "dynamics.rotor_mass = 0: must be > 0 (kg/m)"},
    {"--whirl_max=0", 2, "dynamics.whirl_max = 0: must be > 0 and <= 1e6 (rad/s)"},
    {"--threshold=exact", 2, "dynamics.threshold = exact: must be one of resolved | scaled"},
    {"--threshold=scaled", 2, "dynamics.threshold applies only with dynamics.rotor_mass"},
    {"--whirl_max=1e7", 2, "dynamics.whirl_max = 1e+07: must be > 0 and <= 1e6 (rad/s)"},
    {"--rotor_mass=-3", 2, "dynamics.rotor_mass = -3: must be > 0"},
    {"--rtol=0", 2, "dynamics.rtol = 0: must be in [1e-12, 1e-3]"},
    {"--rtol=0.01", 2, "dynamics.rtol = 0.01: must be in [1e-12, 1e-3]"},
    {"--rtol=nan", 2, "dynamics.rtol = nan: must be finite"},
    {"--dynamics.frequency=0", 2, "unknown option or key"},
    {"--sweep.parameter=w_J --values=-0.4,-0.6 --frequencies=0", 2,
     "[dynamics] applies to a single solve"},
    {"--sweep.parameter=w_J --values=-0.4,-0.6 --coefficients %T/x.csv", 2,
     "apply to a single solve, not to a [sweep]"},
    {"--mode=dry --W=100 --frequencies=0", 2, "[dynamics] needs a lubricated contact"},
    {"--mode=dry --W=100 --coefficients %T/x.csv", 2, "need a lubricated contact"},
    {"--coefficients %T/nodir/x.csv", 2, "coefficients = "},
    {"--coefficients %T", 2, "is a directory"},
    {"--coefficients", 2, "--coefficients needs a file name"},
    {"--coefficients %T/x.csv --coefficients=%T/y.csv", 2, "given twice"},
    {"--coefficients examples/hs.ini", 2, "is the configuration file"},
    {"--error_estimate=double", 2, "dynamics.error_estimate = double: must be one of halving | "
     "none"},
    /* the same file as -o spelt otherwise: the CSV replaced the HDF5 result, exit 0 (found by
       an audit, session 9; the check compared the strings) */
    {"-o %T/y.csv --coefficients %T/./y.csv", 2, "is the configuration file or the output"},
    {"-o %T/y.csv --coefficients %T//y.csv", 2, "is the configuration file or the output"},
    /* JFO: refused before the solve, naming the key (it was after the solve, exit 2, with the
       summary printed and dynamics.frequencies named) */
    {"--cavitation=jfo --coefficients %T/x.csv", 2,
     "case.cavitation = jfo: the dynamic coefficients (--coefficients) need cavitation = "
     "reynolds or none"},
    {"--cavitation=jfo --frequencies=0", 2,
     "case.cavitation = jfo: the dynamic coefficients ([dynamics]) need cavitation = reynolds"},
  };
  const size_t n = sizeof cases / sizeof *cases;
  int n_ok = 0;
  char x[300], y[300];
  snprintf(x, sizeof x, "%s/x.csv", tmp);
  snprintf(y, sizeof y, "%s/y.csv", tmp);
  for (size_t k = 0; k < n; k++) {
    char a[1024] = "", args[2048], lab[160];
    for (const char *q = cases[k].args; *q; q++) {
      size_t l = strlen(a);
      if (q[0] == '%' && q[1] == 'T') { snprintf(a + l, sizeof a - l, "%s", tmp); q++; }
      else if (l + 1 < sizeof a) { a[l] = *q; a[l + 1] = '\0'; }
    }
    snprintf(args, sizeof args, "examples/hs.ini --N=128 %s", a);
    int rc = vehl(args);
    int left = exists(x) || exists(y) || tmp_left(x) || tmp_left(y);
    int ok = rc == cases[k].code && strstr(err, cases[k].msg) && !left && !strstr(out, "status");
    n_ok += ok;
    snprintf(lab, sizeof lab, "dyncli bad input %zu (%.60s): exit 2, message, nothing written",
             k + 1, cases[k].args);
    check_true(lab, ok, "exit %d, left %d: %s", rc, left, oneline(err, 240));
  }
  check_true("dyncli bad inputs: all refused", n_ok == (int)n, "%d of %zu", n_ok, n);
  /* with an accuracy target (the package picks N for the steady quantities) the coefficients
     were silently not computed, exit 0: now refused, naming the keys */
  {
    char ini[300], a2[1024];
    snprintf(ini, sizeof ini, "%s/acc.ini", tmp);
    FILE *fa = fopen(ini, "w");
    if (fa) { fputs("[case]\naccuracy = 1e-3\n", fa); fclose(fa); }
    const char *extra[2] = {"--frequencies=0", "--coefficients %s"};
    const char *msg[2] = {"[dynamics] needs a fixed grid (case.N), not case.accuracy",
                          "the dynamic coefficients need a fixed grid (case.N), not case.accuracy"};
    for (int k = 0; k < 2; k++) {
      char e2[400];
      snprintf(e2, sizeof e2, extra[k], x);
      snprintf(a2, sizeof a2, "%s %s", ini, e2);
      int rc = vehl(a2);
      char lab[160];
      snprintf(lab, sizeof lab, "dyncli with case.accuracy (%s): refused, exit 2, nothing written",
               k ? "--coefficients" : "[dynamics]");
      check_true(lab, rc == 2 && strstr(err, msg[k]) && !exists(x) && !tmp_left(x),
                 "exit %d: %s", rc, oneline(err, 200));
    }
  }
  /* a frequency too small, or too large, for the damping (found after the steady solve, whose
     summary is printed): exit 2, the message, no CSV and no HDF5 file */
  char args[1024], h5[320];
  snprintf(h5, sizeof h5, "%s/t.h5", tmp);
  const char *fq[2] = {"1e-300", "1e30"};
  const char *why[2] = {"dynamics.frequencies: dynamics: Omega = 1e-300 rad/s is too small for "
                        "the damping", "dynamics.frequencies: dynamics: at Omega = 1e+30 rad/s "
                        "the damping is lost to round-off"};
  for (int k = 0; k < 2; k++) {
    snprintf(args, sizeof args, "examples/hs.ini --N=128 --frequencies=\"0 %s\" --coefficients "
             "%s -o %s", fq[k], x, h5);
    int rt = vehl(args);
    char lab[120];
    snprintf(lab, sizeof lab, "dyncli Omega = %s: refused (exit 2), named, nothing written", fq[k]);
    check_true(lab, rt == 2 && strstr(err, why[k]) && !exists(x) && !tmp_left(x) && !exists(h5) &&
                        !tmp_left(h5),
               "exit %d, csv %d, h5 %d: %s", rt, exists(x), exists(h5), oneline(err, 240));
  }
  /* the synchronous default at a tiny journal speed: the message says where the frequency
     came from (the user gave no frequencies) */
  snprintf(args, sizeof args, "examples/hs.ini --N=128 --w_J=1e-12 --coefficients %s", x);
  int rs = vehl(args);
  check_true("dyncli synchronous Omega = omega_J too small: exit 2, the default named, no CSV",
             rs == 2 && strstr(err, "dynamics.frequencies = synchronous (Omega = omega_J, the "
                               "default): dynamics: Omega = ") && !exists(x) && !tmp_left(x),
             "exit %d: %s", rs, oneline(err, 240));
  /* standard output on a full disk: exit 3 and no CSV either (the CSV was kept, exit 3) */
  snprintf(args, sizeof args, "%s examples/hs.ini --N=128 --coefficients %s > /dev/full", bin(), x);
  rs = sh(args);
  check_true("dyncli stdout on a full disk: exit 3, no CSV, no temporary",
             rs == 3 && strstr(err, "cannot write the standard output") && !exists(x) &&
                 !tmp_left(x), "exit %d, csv %d: %s", rs, exists(x), oneline(err, 200));
  /* a stopped solve: exit 1, no CSV, no temporary */
  snprintf(args, sizeof args, "examples/hs.ini --N=128 --max_iter=1 --coefficients %s", x);
  int rc = vehl(args);
  check_true("dyncli stopped solve: exit 1, no CSV", rc == 1 && !exists(x) && !tmp_left(x),
             "exit %d, file %d", rc, exists(x));
}

void test_dyncli(void)
{
  snprintf(tmp, sizeof tmp, "%s/vehl-dyncli-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
  if (!mkdtemp(tmp)) { check_true("dyncli: temporary directory", 0, "%s", tmp); return; }
  check_true("dyncli: binary present", access(bin(), X_OK) == 0, "%s (set VEHL_BIN)", bin());
  test_good();
  test_estimate();
  test_bad();
  char cmd[300];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
  if (strstr(tmp, "/vehl-dyncli-") && system(cmd)) printf("  (could not remove %s)\n", tmp);
}
