/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_io.c: the quantity table, the HDF5 layout (issue 17), the reader and the writer's safety

- vehl_quantity: every entry reads its own vehl_result member; names unique;
- layout: numbers are scalar attributes (never one-element arrays), strings UTF-8 variable
  length, `theta` a dimension scale attached to the arrays over the arcs (and `x` in sweeps),
  a `unit` on every dataset, the full parameter set, the status-code table; a sweep keeps a
  varying parameter as a dataset over x and a constant one as an attribute;
- vehl_h5read reads scalars (attribute, scalar dataset, old one-element attribute), arrays,
  strings (fixed and variable length, longer than 16383 characters), groups;
- the writer (issue 10): unique temporary names, a planted symbolic link is never followed, a
  failed creation leaves nothing and names the cause, a full disk (a small tmpfs, root only;
  skipped otherwise) gives VEHL_EIO with the cause and leaves nothing; reruns byte-identical.
*/
#include "check.h"
#include "vehl.h"
#include <dirent.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[64];

static int entries(const char *d) /* files in d (without . and ..) */
{
  DIR *D = opendir(d);
  int n = 0;
  for (struct dirent *e; D && (e = readdir(D));) n += strcmp(e->d_name, ".") && strcmp(e->d_name, "..");
  if (D) closedir(D);
  return n;
}

static void test_table(void)
{
  int dup = 0, bad = 0;
  for (int q = 0; q < VEHL_NQ; q++) {
    if (vehl_quantity_find(vehl_quantities[q].name) != q) dup++;
    if (!vehl_quantities[q].unit || !vehl_quantities[q].meaning) bad++;
  }
  check_true("quantity table: names unique, unit and meaning given", dup == 0 && bad == 0 &&
             VEHL_NQ >= 30, "%d quantities, %d duplicate, %d incomplete", VEHL_NQ, dup, bad);
  vehl_result *r = vehl_result_alloc(32);
  /* every double member of the table gets its own value: each entry must read it back */
  for (int q = 0; q < VEHL_NQ; q++) {
    double v = 1000 + q;
    memcpy((char *)r + vehl_quantities[q].offset, &v, sizeof v);
  }
  int wrong = 0;
  for (int q = 0; q < VEHL_NQ; q++) wrong += vehl_quantity_get(r, q) != 1000 + q;
  check_true("quantity table: distinct members, read back", wrong == 0 &&
             r->eps == 1000 + VEHL_Q_EPS && r->Fp[1] == 1000 + VEHL_Q_FP_Y &&
             r->chi_vB_no_n1 == 1000 + VEHL_Q_CHI_VB_NO_N1 &&
             r->contact_half_angle == 1000 + VEHL_Q_CONTACT_HALF_ANGLE, "%d wrong", wrong);
  vehl_result_free(r);
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, 64);
  p.bearing.tau[0] = 2.0;
  vehl_sweep_set_wJ(&p, -0.4);
  check_close("vehl_sweep_set_wJ: omega_J = w_J / tau (tau = 2 s)", p.omega_J, -0.2, 1e-15, 0,
              "closed form");
  vehl_params q = p;
  q.bearing = vehl_material_rigid();
  q.journal = vehl_material_elastic(1e6, 0.5);
  vehl_sweep_set_wJ(&q, -0.4);
  check_true("vehl_sweep_set_wJ without a viscoelastic body: omega_J not finite (rejected)",
             !isfinite(q.omega_J) && vehl_params_check(&q) == VEHL_EINVAL, "omega_J = %g", q.omega_J);
}

/* a synthetic solution (no solve: the writer is tested, not the solver) */
static void fill(vehl_result *r, size_t N)
{
  for (size_t i = 0; i < N; i++) {
    r->theta[i] = (i + 0.5) * 2 * M_PI / N;
    r->p[i] = 1e3 * sin(r->theta[i]);
    r->h[i] = r->uB[i] = r->uJ[i] = r->tauB[i] = r->tauJ[i] = 1e-5 * i;
  }
  for (int q = 0; q < VEHL_NQ; q++) {
    double v = 0.5 + q;
    memcpy((char *)r + vehl_quantities[q].offset, &v, sizeof v);
  }
  r->stats.nhistory = 2;
  r->stats.history[0] = 1;
  r->stats.history[1] = 1e-12;
}

static int write_case(const char *path, size_t N, const char *config)
{
  vehl_file *f = vehl_io_create(path, "test_io");
  if (!f) return VEHL_EIO;
  vehl_result *r = vehl_result_alloc(N);
  fill(r, N);
  vehl_params p = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4, N);
  int st = vehl_io_write_solution(f, "/HS", &p, r);
  vehl_sweep *s = vehl_sweep_alloc(3);
  for (size_t i = 0; i < 3; i++) {
    s->par[i] = vehl_params_paper(VEHL_PAIR_HS, 2.2e-3, 0.2, -0.4 - 0.1 * i, N);
    vehl_sweep_store(s, i, -0.4 - 0.1 * i, i == 1 ? VEHL_EMAXITER : 0, r);
  }
  if (!st) st = vehl_io_write_sweep(f, "/sweep", s, "1");
  if (!st && config) st = vehl_io_attr_string(f, "/", "config", config);
  vehl_sweep_free(s);
  vehl_result_free(r);
  int cs = vehl_io_close(f, st == 0);
  return st ? st : cs;
}

static int attr_is_scalar(hid_t f, const char *obj, const char *name, int want_vlen_utf8)
{
  hid_t a = H5Aopen_by_name(f, obj, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return 0;
  hid_t sp = H5Aget_space(a), t = H5Aget_type(a);
  int ok = H5Sget_simple_extent_type(sp) == H5S_SCALAR;
  if (want_vlen_utf8) ok = ok && H5Tis_variable_str(t) > 0 && H5Tget_cset(t) == H5T_CSET_UTF8;
  H5Tclose(t); H5Sclose(sp); H5Aclose(a);
  return ok;
}

static int scale_attached(hid_t f, const char *dset, const char *scale)
{
  hid_t d = H5Dopen2(f, dset, H5P_DEFAULT), s = H5Dopen2(f, scale, H5P_DEFAULT);
  int ok = d >= 0 && s >= 0 && H5DSis_scale(s) > 0 && H5DSis_attached(d, s, 0) > 0;
  if (d >= 0) H5Dclose(d);
  if (s >= 0) H5Dclose(s);
  return ok;
}

static void test_layout(void)
{
  char path[128], path2[128];
  snprintf(path, sizeof path, "%s/layout.h5", dir);
  snprintf(path2, sizeof path2, "%s/layout2.h5", dir);
  const size_t LONG = 20000; /* longer than the old 16383-character limit */
  char *config = malloc(LONG + 1);
  for (size_t i = 0; i < LONG; i++) config[i] = i % 64 == 63 ? '\n' : (char)('a' + i % 26);
  config[LONG] = '\0';
  vehl_clear_error();
  int st = write_case(path, 64, config), st2 = write_case(path2, 64, config);
  check_true("writer: solution and sweep written", st == 0 && st2 == 0, "status %d %d: %s", st,
             st2, vehl_last_error());
  char cmd[300];
  snprintf(cmd, sizeof cmd, "cmp -s '%s' '%s'", path, path2);
  check_true("writer: two writes of the same content are byte-identical", system(cmd) == 0, "%s", cmd);
  /* the layout, seen by HDF5 itself */
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  int scal = 1, strs = 1, units = 1;
  static const char *num[] = {"eps", "chi_J", "F", "R_B", "c", "eta", "omega_B", "omega_J", "tau",
                              "w_B", "w_J", "W", "theta_supply", "N", "bearing_E_inf",
                              "bearing_C0", "bearing_tau0", "bearing_nu", "status"};
  static const char *txt[] = {"supply", "bearing_kernel", "n1", "couette", "cavitation", "mode",
                              "bearing_kind", "journal_kind", "bearing_history", "chi_J_reference",
                              "w_convention", "F_convention", "status_text", "eps_unit"};
  for (size_t k = 0; k < sizeof num / sizeof *num; k++) scal &= attr_is_scalar(f, "/HS", num[k], 0);
  for (size_t k = 0; k < sizeof txt / sizeof *txt; k++) strs &= attr_is_scalar(f, "/HS", txt[k], 1);
  static const char *ds[] = {"/HS/theta", "/HS/p", "/HS/h", "/HS/uB", "/HS/uJ", "/HS/tauB",
                             "/HS/tauJ", "/HS/residual_history", "/sweep/x", "/sweep/status",
                             "/sweep/eps", "/sweep/omega_J", "/sweep/w_J", "/status_codes"};
  for (size_t k = 0; k < sizeof ds / sizeof *ds; k++) units &= attr_is_scalar(f, ds[k], "unit", 1);
  check_true("layout: numbers (results, every parameter) are scalar attributes", scal, "%d", scal);
  check_true("layout: strings are UTF-8 variable-length scalars", strs, "%d", strs);
  check_true("layout: every dataset has a unit (UTF-8 string)", units, "%d", units);
  int sc = 1;
  static const char *over[] = {"/HS/p", "/HS/h", "/HS/uB", "/HS/uJ", "/HS/tauB", "/HS/tauJ"};
  for (size_t k = 0; k < 6; k++) sc &= scale_attached(f, over[k], "/HS/theta");
  sc &= scale_attached(f, "/sweep/eps", "/sweep/x") && scale_attached(f, "/sweep/omega_J", "/sweep/x");
  check_true("layout: theta (x) is a dimension scale attached to the arrays over it", sc, "%d", sc);
  H5Fclose(f);
  /* the reader */
  vehl_h5 *h = vehl_h5_open(path);
  double eps = NAN, RB = NAN, wBs = NAN;
  size_t n = 0, nx = 0, ng = 0, nsc = 0;
  double *p = h ? vehl_h5_array(h, "/HS", "p", &n) : NULL;
  double *oj = h ? vehl_h5_array(h, "/sweep", "omega_J", &nx) : NULL;
  double *sts = h ? vehl_h5_array(h, "/", "status_codes", &nsc) : NULL; /* compound: not numeric */
  char *unit = h ? vehl_h5_string(h, "/HS/p", "unit") : NULL;
  char *cfg = h ? vehl_h5_string(h, "/", "config") : NULL;
  char **groups = h ? vehl_h5_groups(h, "/", &ng) : NULL;
  int e1 = h ? vehl_h5_scalar(h, "/HS", "eps", &eps) : -1;
  int e2 = h ? vehl_h5_scalar(h, "/sweep", "R_B", &RB) : -1;
  int e3 = h ? vehl_h5_scalar(h, "/sweep", "w_B", &wBs) : -1;
  check_close("reader: scalar attribute eps", e1 ? NAN : eps, 0.5 + VEHL_Q_EPS, 0, 0, "as written");
  check_true("reader: p over theta with its unit", p && n == 64 && fabs(p[16] - 1e3 * sin(16.5 * 2 * M_PI / 64)) < 1e-12 &&
             unit && !strcmp(unit, "Pa"), "n = %zu, unit %s", n, unit ? unit : "(none)");
  check_true("reader: a sweep's varying parameter is a dataset over x, a constant one an attribute",
             oj && nx == 3 && fabs(oj[2] - (-0.6)) < 1e-15 && e2 == 0 && RB == 0.1 && e3 == 0 &&
             fabs(wBs - 0.2) < 1e-15, "omega_J n = %zu, R_B %g, w_B %g", nx, RB, wBs);
  check_true("reader: the config string longer than 16383 characters is whole", cfg &&
             strlen(cfg) == LONG && !strcmp(cfg, config), "length %zu", cfg ? strlen(cfg) : 0);
  check_true("reader: groups of the root (datasets excluded)", groups && ng == 2 &&
             !strcmp(groups[0], "/HS") && !strcmp(groups[1], "/sweep"), "%zu groups", ng);
  check_true("reader: a compound table is not read as numbers", sts == NULL, "%p", (void *)sts);
  free(p); free(oj); free(unit); free(cfg);
  vehl_h5_free_list(groups, ng);
  vehl_h5_close(h);
  /* the status-code table: each code with vehl_strerror's meaning */
  f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  typedef struct { int code; char *meaning; } row;
  hid_t s = H5Tcopy(H5T_C_S1);
  H5Tset_size(s, H5T_VARIABLE);
  hid_t mt = H5Tcreate(H5T_COMPOUND, sizeof(row));
  H5Tinsert(mt, "code", HOFFSET(row, code), H5T_NATIVE_INT);
  H5Tinsert(mt, "meaning", HOFFSET(row, meaning), s);
  hid_t d = H5Dopen2(f, "/status_codes", H5P_DEFAULT);
  hid_t sp = d >= 0 ? H5Dget_space(d) : -1;
  hssize_t nr = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : 0;
  row rows[64];
  int good = d >= 0 && nr > 0 && nr <= 64 && H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows) >= 0;
  int have_ok = 0, have_nofilm = 0, have_io = 0;
  for (hssize_t i = 0; good && i < nr; i++) {
    good &= !strcmp(rows[i].meaning, vehl_strerror(rows[i].code));
    have_ok |= rows[i].code == VEHL_SUCCESS;
    have_nofilm |= rows[i].code == VEHL_ENOFILM;
    have_io |= rows[i].code == VEHL_EIO;
  }
  if (good) H5Dvlen_reclaim(mt, sp, H5P_DEFAULT, rows);
  check_true("layout: /status_codes names every status with vehl_strerror's meaning",
             good && have_ok && have_nofilm && have_io, "%lld rows", (long long)nr);
  if (sp >= 0) H5Sclose(sp);
  if (d >= 0) H5Dclose(d);
  H5Tclose(mt); H5Tclose(s);
  H5Fclose(f);
  /* old files: one-element attributes (H5LT) and fixed-length strings are still read */
  char old[128];
  snprintf(old, sizeof old, "%s/old.h5", dir);
  f = H5Fcreate(old, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  double one = 0.25;
  H5LTset_attribute_double(f, "/", "eps", &one, 1);
  H5LTset_attribute_string(f, "/", "revision", "abc");
  hsize_t dims[1] = {1};
  H5LTmake_dataset_double(f, "/N", 1, dims, &one);
  H5Fclose(f);
  h = vehl_h5_open(old);
  double a = NAN, b = NAN;
  char *rev = h ? vehl_h5_string(h, "/", "revision") : NULL;
  int ok = h && !vehl_h5_scalar(h, "/", "eps", &a) && !vehl_h5_scalar(h, "/", "N", &b);
  check_true("reader: older files (one-element attribute and dataset, fixed string)", ok &&
             a == 0.25 && b == 0.25 && rev && !strcmp(rev, "abc"), "%g %g %s", a, b, rev ? rev : "-");
  free(rev);
  vehl_h5_close(h);
  remove(old); remove(path); remove(path2);
  free(config);
}

static void test_safety(void)
{
  char path[128], victim[128], lnk[160];
  snprintf(path, sizeof path, "%s/out.h5", dir);
  vehl_file *a = vehl_io_create(path, "t"), *b = vehl_io_create(path, "t");
  char ta[1100] = "", tb[1100] = "", fixed[160];
  snprintf(fixed, sizeof fixed, "%s.tmp", path);
  if (a) snprintf(ta, sizeof ta, "%s", vehl_io_tmp_path(a));
  if (b) snprintf(tb, sizeof tb, "%s", vehl_io_tmp_path(b));
  check_true("writer: two files for one path get unique temporary names, never path.tmp",
             a && b && strcmp(ta, tb) && strcmp(ta, fixed) && strcmp(tb, fixed) &&
             access(ta, F_OK) == 0 && access(tb, F_OK) == 0, "%s | %s", ta, tb);
  vehl_io_close(a, 0);
  vehl_io_close(b, 0);
  check_true("writer: discarded files leave nothing", entries(dir) == 0, "%d entries", entries(dir));
  /* planted links: path.tmp and the target itself point to a victim */
  snprintf(victim, sizeof victim, "%s/victim", dir);
  FILE *v = fopen(victim, "w");
  if (v) { fputs("keep", v); fclose(v); }
  if (symlink(victim, fixed) || (snprintf(lnk, sizeof lnk, "%s", path), symlink(victim, lnk)))
    check_true("symlinks planted", 0, "symlink failed");
  int st = write_case(path, 32, NULL);
  char back[16] = "";
  v = fopen(victim, "r");
  if (v) { if (!fgets(back, sizeof back, v)) back[0] = '\0'; fclose(v); }
  struct stat sb;
  check_true("writer: planted symbolic links are never followed (the victim is untouched, the "
             "link at the target replaced)", st == 0 && !strcmp(back, "keep") &&
             lstat(path, &sb) == 0 && S_ISREG(sb.st_mode), "status %d, victim '%s'", st, back);
  remove(path); remove(fixed); remove(victim);
  /* a failed creation: missing directory, then a directory that cannot be written */
  char bad[160];
  snprintf(bad, sizeof bad, "%s/missing/x.h5", dir);
  vehl_clear_error();
  vehl_file *f = vehl_io_create(bad, "t");
  check_true("writer: missing directory: NULL, the cause named, nothing created", !f &&
             strstr(vehl_last_error(), "No such file or directory") && entries(dir) == 0, "%s",
             vehl_last_error());
  char ro[128], cmd[300];
  snprintf(ro, sizeof ro, "%s/ro", dir);
  mkdir(ro, 0755);
  int mounted = 0;
  if (geteuid() == 0) {
    snprintf(cmd, sizeof cmd, "mount -t tmpfs -o ro,size=64k tmpfs '%s' 2>/dev/null", ro);
    mounted = system(cmd) == 0;
  } else chmod(ro, 0555);
  if (geteuid() != 0 || mounted) {
    snprintf(bad, sizeof bad, "%s/x.h5", ro);
    vehl_clear_error();
    f = vehl_io_create(bad, "t");
    check_true("writer: unwritable directory: NULL, the cause named, no 0-byte file", !f &&
               (strstr(vehl_last_error(), "Read-only file system") ||
                strstr(vehl_last_error(), "Permission denied")) && entries(ro) == 0, "%s",
               vehl_last_error());
    vehl_io_close(f, 0);
  } else printf("  skipped: writer on a read-only tmpfs (mount failed)\n");
  if (mounted) { snprintf(cmd, sizeof cmd, "umount '%s'", ro); if (system(cmd)) printf("  (umount failed)\n"); }
  rmdir(ro);
  /* a full disk: 16 KiB of tmpfs, a file of ~250 KiB */
  char full[128];
  snprintf(full, sizeof full, "%s/full", dir);
  mkdir(full, 0755);
  mounted = 0;
  if (geteuid() == 0) {
    snprintf(cmd, sizeof cmd, "mount -t tmpfs -o size=16k tmpfs '%s' 2>/dev/null", full);
    mounted = system(cmd) == 0;
  }
  if (mounted) {
    snprintf(bad, sizeof bad, "%s/x.h5", full);
    vehl_clear_error();
    st = write_case(bad, 4096, NULL);
    check_true("writer: full disk: VEHL_EIO naming the cause, no file left", st == VEHL_EIO &&
               strstr(vehl_last_error(), "No space left on device") && entries(full) == 0,
               "status %d: %s (%d entries)", st, vehl_last_error(), entries(full));
    snprintf(cmd, sizeof cmd, "umount '%s'", full);
    if (system(cmd)) printf("  (umount failed)\n");
  } else printf("  skipped: writer on a full tmpfs (needs root and mount)\n");
  rmdir(full);
}

void test_io(void)
{
  snprintf(dir, sizeof dir, "/tmp/vehl-io-XXXXXX");
  if (!mkdtemp(dir)) { check_true("temporary directory", 0, "mkdtemp failed"); return; }
  test_table();
  test_layout();
  test_safety();
  rmdir(dir);
}
