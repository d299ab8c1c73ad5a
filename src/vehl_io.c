/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_io.c: HDF5 writer (parameters, units, solver statistics, revision as attributes)

Files are reproducible: no object carries a time stamp, so a rerun of the same build on the
same input writes the same bytes (tested by the `cli` group with cmp). The file is assembled in
memory by the core driver and written out by close() with plain POSIX calls, so that every
failure of the disk (no space, quota, I/O error) is seen here, reported with its errno text,
and never surfaces later inside libhdf5.
*/
#include "vehl_io.h"
#include "vehl_error.h"
#include "vehl_quantity.h"
#include "vehl_sweep.h"
#include <errno.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* fallback when the environment does not name the revision */
#define VEHL_REVISION_UNKNOWN "unknown"

struct vehl_file {
  hid_t id;
  hid_t gcpl, dcpl;         /* group / dataset creation lists without time tracking */
  int fd;                   /* the temporary file (mkstemp) */
  char path[1024], tmp[1040];
};

/* The source revision is read at run time from the environment (the Makefile exports
   VEHL_REVISION = git describe to every recipe), not compiled in: a documentation edit then
   rebuilds and re-solves nothing. */
const char *vehl_revision(void)
{
  const char *r = getenv("VEHL_REVISION");
  return r && *r ? r : VEHL_REVISION_UNKNOWN;
}
const char *vehl_io_tmp_path(const vehl_file *f) { return f ? f->tmp : ""; }

/* Reruns must give byte-identical files: HDF5 stamps every object header with its creation
   and modification times unless told not to, so every creation property list we use (file,
   group, dataset) switches time tracking off. The lists are made once per file. */
static hid_t group_open(vehl_file *f, const char *group)
{
  if (!f) return -1;
  if (!group || !*group || strcmp(group, "/") == 0) return H5Gopen2(f->id, "/", H5P_DEFAULT);
  /* walk the path and create each missing level ourselves: intermediate groups made by the
     link-creation property would get the default (time-stamped) creation list */
  char path[1024];
  size_t len = strlen(group);
  if (len >= sizeof path) return -1;
  memcpy(path, group, len + 1);
  hid_t g = -1;
  for (size_t i = 1; i <= len; i++) {
    if (path[i] != '/' && path[i] != '\0') continue;
    char save = path[i];
    path[i] = '\0';
    if (g >= 0) H5Gclose(g);
    g = -1;
    if (H5Lexists(f->id, path, H5P_DEFAULT) > 0) g = H5Gopen2(f->id, path, H5P_DEFAULT);
    else g = H5Gcreate2(f->id, path, H5P_DEFAULT, f->gcpl, H5P_DEFAULT);
    path[i] = save;
    if (g < 0) return -1;
  }
  return g;
}

/* the UTF-8 variable-length string type (closed by the caller) */
static hid_t vlen_string(void)
{
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

/* scalar attributes on an object, replacing an existing one */
static herr_t put_attr(hid_t obj, const char *name, hid_t ftype, hid_t mtype, const void *v)
{
  if (H5Aexists(obj, name) > 0 && H5Adelete(obj, name) < 0) return -1;
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = sp >= 0 ? H5Acreate2(obj, name, ftype, sp, H5P_DEFAULT, H5P_DEFAULT) : -1;
  herr_t e = a >= 0 ? H5Awrite(a, mtype, v) : -1;
  if (a >= 0 && H5Aclose(a) < 0) e = -1;
  if (sp >= 0) H5Sclose(sp);
  return e;
}
static herr_t put_double(hid_t obj, const char *name, double v)
{
  return put_attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v);
}
static herr_t put_string(hid_t obj, const char *name, const char *v)
{
  hid_t t = vlen_string();
  const char *s = v ? v : "";
  herr_t e = put_attr(obj, name, t, t, &s);
  H5Tclose(t);
  return e;
}

/* a 1-D dataset without time stamps, with its "unit" attribute */
static herr_t make_dataset(vehl_file *f, hid_t g, const char *name, hid_t ftype, hid_t mtype,
                           size_t n, const void *v, const char *unit)
{
  hsize_t dims[1] = {n};
  hid_t sp = H5Screate_simple(1, dims, NULL);
  if (sp < 0) return -1;
  hid_t d = H5Dcreate2(g, name, ftype, sp, H5P_DEFAULT, f->dcpl, H5P_DEFAULT);
  herr_t e = d < 0 ? -1 : (n ? H5Dwrite(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) : 0);
  if (e >= 0) e = put_string(d, "unit", unit ? unit : "");
  if (d >= 0 && H5Dclose(d) < 0) e = -1;
  H5Sclose(sp);
  return e;
}

/* `scale` (a dataset of g) becomes a dimension scale attached to each of `names` */
static herr_t attach_scale(hid_t g, const char *scale, const char *const *names, size_t n)
{
  hid_t s = H5Dopen2(g, scale, H5P_DEFAULT);
  herr_t e = s < 0 ? -1 : H5DSset_scale(s, scale);
  for (size_t k = 0; k < n && e >= 0; k++) {
    if (H5Lexists(g, names[k], H5P_DEFAULT) <= 0) continue;
    hid_t d = H5Dopen2(g, names[k], H5P_DEFAULT);
    e = d < 0 ? -1 : H5DSattach_scale(d, s, 0);
    if (d >= 0) H5Dclose(d);
  }
  if (s >= 0) H5Dclose(s);
  return e;
}

/* the status codes of vehl_error.h with their meanings, as a compound table */
static herr_t status_table(vehl_file *f)
{
  typedef struct { int code; const char *meaning; } row;
  row rows[64];
  size_t n = 0;
  for (int c = -32; c <= 32 && n < 64; c++)
    if (strcmp(vehl_strerror(c), "unknown status")) rows[n++] = (row){c, vehl_strerror(c)};
  hid_t s = vlen_string();
  hid_t mt = H5Tcreate(H5T_COMPOUND, sizeof(row)), ft = H5Tcreate(H5T_COMPOUND, 4 + sizeof(char *));
  H5Tinsert(mt, "code", HOFFSET(row, code), H5T_NATIVE_INT);
  H5Tinsert(mt, "meaning", HOFFSET(row, meaning), s);
  H5Tinsert(ft, "code", 0, H5T_STD_I32LE);
  H5Tinsert(ft, "meaning", 4, s);
  hid_t g = H5Gopen2(f->id, "/", H5P_DEFAULT);
  herr_t e = g < 0 ? -1 : make_dataset(f, g, "status_codes", ft, mt, n, rows, "1");
  if (e >= 0) {
    hid_t d = H5Dopen2(g, "status_codes", H5P_DEFAULT);
    e = d < 0 ? -1 : put_string(d, "description", "vehl status codes (vehl_error.h): 0 success "
                                "(a result), > 0 stopped for this reason (no result), < 0 failure");
    if (d >= 0) H5Dclose(d);
  }
  if (g >= 0) H5Gclose(g);
  H5Tclose(ft); H5Tclose(mt); H5Tclose(s);
  return e;
}

vehl_file *vehl_io_create(const char *path, const char *driver)
{
  if (!path || !*path) {
    vehl_error("output path is NULL or empty", __FILE__, __LINE__, VEHL_EINVAL);
    return NULL;
  }
  if (strlen(path) >= 1000) {
    vehl_errorf(__FILE__, __LINE__, VEHL_EINVAL, "output = %.40s...: path too long", path);
    return NULL;
  }
  vehl_file *f = calloc(1, sizeof *f);
  if (!f) { vehl_error("output: out of memory", __FILE__, __LINE__, VEHL_ENOMEM); return NULL; }
  snprintf(f->path, sizeof f->path, "%s", path);
  /* a unique name in the target directory (so that rename is atomic), created with O_EXCL
     and mode 0600: never an existing file, never through a symbolic link */
  snprintf(f->tmp, sizeof f->tmp, "%s.tmp-XXXXXX", path);
  f->fd = mkstemp(f->tmp);
  if (f->fd < 0) {
    vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "output = %s: cannot create the file (temporary "
                "%s): %s", path, f->tmp, strerror(errno));
    free(f);
    return NULL;
  }
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE), fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_obj_track_times(fcpl, 0); /* the root group */
  H5Pset_fapl_core(fapl, 1 << 20, 0); /* in memory; written by vehl_io_close */
  f->gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(f->gcpl, 0);
  f->dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(f->dcpl, 0);
  f->id = H5Fcreate(f->tmp, H5F_ACC_TRUNC, fcpl, fapl);
  H5Pclose(fcpl);
  H5Pclose(fapl);
  int st = f->id < 0 ? VEHL_EIO : VEHL_SUCCESS;
  if (!st) st = vehl_io_attr_string(f, "/", "revision", vehl_revision());
  if (!st) st = vehl_io_attr_string(f, "/", "driver", driver ? driver : "");
  if (!st) st = vehl_io_attr_string(f, "/", "library", "vehl");
  if (!st && status_table(f) < 0) st = VEHL_EIO;
  if (st) {
    if (f->id >= 0) H5Fclose(f->id);
    H5Pclose(f->gcpl);
    H5Pclose(f->dcpl);
    close(f->fd);
    unlink(f->tmp);
    vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "output = %s: HDF5 cannot create the file", path);
    free(f);
    return NULL;
  }
  return f;
}

/* write all of buf to fd; 0 or errno */
static int write_all(int fd, const unsigned char *buf, size_t n)
{
  while (n) {
    ssize_t k = write(fd, buf, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return k < 0 ? errno : EIO;
    buf += k;
    n -= (size_t)k;
  }
  return 0;
}

int vehl_io_close(vehl_file *f, int commit)
{
  if (!f) return VEHL_SUCCESS;
  int st = VEHL_SUCCESS, err = 0;
  const char *what = "";
  unsigned char *img = NULL;
  ssize_t sz = 0;
  if (commit) {
    /* the metadata cache is written into the image first */
    sz = H5Fflush(f->id, H5F_SCOPE_GLOBAL) < 0 ? -1 : H5Fget_file_image(f->id, NULL, 0);
    img = sz > 0 ? malloc((size_t)sz) : NULL;
    if (!img || H5Fget_file_image(f->id, img, (size_t)sz) != sz) {
      st = VEHL_EIO;
      what = "HDF5 cannot assemble the file image";
    }
  }
  /* every HDF5 object is closed here, whatever happened */
  H5Pclose(f->gcpl);
  H5Pclose(f->dcpl);
  if (H5Fclose(f->id) < 0 && !st) { st = VEHL_EIO; what = "HDF5 cannot close the file"; }
  if (commit && !st) {
    mode_t um = umask(0);
    umask(um);
    if (fchmod(f->fd, 0666 & ~um) || (err = write_all(f->fd, img, (size_t)sz)) ||
        fsync(f->fd)) {
      err = err ? err : errno;
      what = "cannot write";
      st = VEHL_EIO;
    }
  }
  if (close(f->fd) && !st) { err = errno; what = "cannot write (close)"; st = VEHL_EIO; }
  if (commit && !st && rename(f->tmp, f->path)) {
    err = errno;
    what = "cannot rename the temporary file";
    st = VEHL_EIO;
  }
  if (st || !commit) unlink(f->tmp);
  if (st)
    vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "output = %s: %s%s%s", f->path, what,
                err ? ": " : "", err ? strerror(err) : "");
  free(img);
  free(f);
  return st;
}

int vehl_io_attr_double(vehl_file *f, const char *group, const char *name, double v,
                        const char *unit)
{
  hid_t g = group_open(f, group);
  if (g < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot open group %s", group);
  herr_t e = put_double(g, name, v);
  if (e >= 0 && unit && *unit) {
    char un[256];
    snprintf(un, sizeof un, "%s_unit", name);
    e = put_string(g, un, unit);
  }
  H5Gclose(g);
  if (e < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot write attribute %s of %s", name, group);
  return VEHL_SUCCESS;
}

int vehl_io_attr_string(vehl_file *f, const char *group, const char *name, const char *v)
{
  hid_t g = group_open(f, group);
  if (g < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot open group %s", group);
  herr_t e = put_string(g, name, v);
  H5Gclose(g);
  if (e < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot write attribute %s of %s", name, group);
  return VEHL_SUCCESS;
}

static int write_any(vehl_file *f, const char *group, const char *name, hid_t ft, hid_t mt,
                     const void *v, size_t n, const char *unit)
{
  hid_t g = group_open(f, group);
  if (g < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot open group %s", group);
  herr_t e = make_dataset(f, g, name, ft, mt, n, v, unit);
  H5Gclose(g);
  if (e < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot write %s/%s", group, name);
  return VEHL_SUCCESS;
}

int vehl_io_write_array(vehl_file *f, const char *group, const char *name, const double *v,
                        size_t n, const char *unit)
{
  return write_any(f, group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, n, unit);
}

int vehl_io_write_int_array(vehl_file *f, const char *group, const char *name, const int *v,
                            size_t n)
{
  return write_any(f, group, name, H5T_STD_I32LE, H5T_NATIVE_INT, v, n, "1");
}

/* ------------------------------------------------------------------ the parameter set */

/* one parameter: a number (s == NULL) or a string */
typedef struct {
  char name[48];
  double v;
  const char *unit, *s;
} item;
enum { MAX_ITEMS = 64 + 4 * VEHL_MAX_PRONY };

static void num(item *it, size_t *n, const char *name, double v, const char *unit)
{
  if (*n >= MAX_ITEMS) return;
  snprintf(it[*n].name, sizeof it[*n].name, "%s", name);
  it[*n].v = v;
  it[*n].unit = unit;
  it[(*n)++].s = NULL;
}
static void str(item *it, size_t *n, const char *name, const char *s)
{
  if (*n >= MAX_ITEMS) return;
  snprintf(it[*n].name, sizeof it[*n].name, "%s", name);
  it[*n].v = 0;
  it[*n].unit = NULL;
  it[(*n)++].s = s;
}

static const char *kind_name(vehl_material_kind k)
{
  return k == VEHL_RIGID ? "rigid" : k == VEHL_ELASTIC ? "elastic" : "viscoelastic";
}

static void material_items(item *it, size_t *n, const char *who, const vehl_material *m)
{
  char k[48];
#define NM(fmt, ...) (snprintf(k, sizeof k, fmt, __VA_ARGS__), k)
  str(it, n, NM("%s_kind", who), kind_name(m->kind));
  if (m->kind == VEHL_RIGID) return;
  num(it, n, NM("%s_E_inf", who), m->E_inf, "Pa");
  num(it, n, NM("%s_E0", who), vehl_material_E0(m), "Pa");
  num(it, n, NM("%s_nu", who), m->nu, "1");
  if (m->kind != VEHL_VISCOELASTIC) return;
  str(it, n, NM("%s_history", who), m->history == VEHL_HISTORY_EXACT ? "exact" : "truncated");
  num(it, n, NM("%s_nterms", who), (double)m->nterms, "1");
  for (size_t j = 0; j < m->nterms; j++) {
    num(it, n, NM("%s_C%zu", who, j), m->C[j], "1/Pa");
    num(it, n, NM("%s_tau%zu", who, j), m->tau[j], "s");
  }
#undef NM
}

/* the full parameter set of P as a list of items */
static size_t param_items(const vehl_params *P, item *it)
{
  size_t n = 0;
  const int soft_b = P->bearing.kind != VEHL_RIGID;
  const double E0 = isfinite(P->E_ref) ? P->E_ref
                    : soft_b ? vehl_material_E0(&P->bearing) : vehl_material_E0(&P->journal);
  if (isfinite(E0)) {
    num(it, &n, "F", P->W / (E0 * P->R_B), "1");
    num(it, &n, "E_ref", E0, "Pa");
    str(it, &n, "F_convention", isfinite(P->E_ref)
        ? "F = W/(E_ref R_B), E_ref as given (case.E_ref; by default E_0 of the softer body)"
        : soft_b ? "F = W/(E_ref R_B), E_ref = E_0, the rubbery modulus of the bearing"
                 : "F = W/(E_ref R_B), E_ref = E_0, the rubbery modulus of the journal");
  }
  num(it, &n, "R_B", P->R_B, "m");
  num(it, &n, "c", P->c, "m");
  num(it, &n, "eta", P->eta, "Pa s");
  num(it, &n, "omega_B", P->omega_B, "rad/s");
  num(it, &n, "omega_J", P->omega_J, "rad/s");
  const double tau = isfinite(P->tau_ref) ? P->tau_ref : vehl_params_tau(P);
  if (isfinite(tau)) {
    num(it, &n, "tau", tau, "s");
    num(it, &n, "w_B", P->omega_B * tau, "1");
    num(it, &n, "w_J", P->omega_J * tau, "1");
    str(it, &n, "w_convention", isfinite(P->tau_ref)
        ? "w = omega tau, tau as given (case.tau; by default 1 s)"
        : P->bearing.kind == VEHL_VISCOELASTIC
        ? "w = omega tau, tau = first Prony retardation time of the bearing"
        : "w = omega tau, tau = first Prony retardation time of the journal");
  } else {
    str(it, &n, "w_convention", "none: no viscoelastic body (no time scale tau)");
  }
  num(it, &n, "W", P->W, "N/m");
  num(it, &n, "load_angle", P->load_angle, "rad");
  const double ths = vehl_supply_angle(P);
  const char *sc = "p = 0 on the arc containing theta_supply (given)";
  if (isnan(P->theta_supply)) {
    sc = P->prescribe_e ? "p = 0 on the arc containing theta_supply = opposite the line of centres"
                        : "p = 0 on the arc containing theta_supply = load_angle + pi (opposite "
                          "the load line)";
  }
  if (P->cavitation == VEHL_CAV_JFO) /* issue 14: the flooded groove */
    sc = isnan(P->theta_supply)
         ? (P->prescribe_e ? "JFO flooded groove (theta = 1, p = supply_pressure) centred on the arc "
                             "containing theta_supply = opposite the line of centres"
                           : "JFO flooded groove (theta = 1, p = supply_pressure) centred on the arc "
                             "containing theta_supply = load_angle + pi (opposite the load line)")
         : "JFO flooded groove (theta = 1, p = supply_pressure) centred on the arc containing "
           "theta_supply (given)";
  num(it, &n, "theta_supply", ths, "rad");
  str(it, &n, "supply", sc);
  num(it, &n, "supply_width", P->supply_width, "rad");
  num(it, &n, "supply_pressure", P->supply_pressure, "Pa");
  num(it, &n, "N", (double)P->N, "1");
  str(it, &n, "mode", P->mode == VEHL_MODE_EHL ? "ehl" : "dry");
  /* a liner (issue 15) has its own kernel and a physical n = 1 mode: n1 is the journal's */
  const int liner = P->liner_thickness > 0;
  str(it, &n, "bearing_kernel", liner ? "liner (bonded in a rigid housing; liner_thickness)"
                                : P->bearing_kernel == VEHL_KERNEL_HALFPLANE ? "half-plane" : "ring");
  str(it, &n, "n1", P->n1 == VEHL_N1_PAPER ? (liner ? "paper (the journal's; the liner's n = 1 "
                                                       "mode is physical)" : "paper")
                                           : (liner ? "physical (the journal's; the liner's n = 1 "
                                                       "mode is physical)" : "physical"));
  if (P->n1 == VEHL_N1_PHYSICAL) num(it, &n, "housing_radius", P->housing_radius, "m");
  num(it, &n, "liner_thickness", P->liner_thickness, "m"); /* 0: holed space (issue 15) */
  str(it, &n, "couette", P->couette_full ? "360" : "film");
  str(it, &n, "cavitation", P->cavitation == VEHL_CAV_REYNOLDS ? "reynolds"
                            : P->cavitation == VEHL_CAV_NONE   ? "none"
                            : P->cavitation == VEHL_CAV_JFO    ? "jfo" : "gumbel");
  num(it, &n, "prescribe_e", (double)P->prescribe_e, "1");
  if (P->prescribe_e) {
    num(it, &n, "prescribed_ex", P->ex, "m");
    num(it, &n, "prescribed_ey", P->ey, "m");
  }
  str(it, &n, "chi_J_reference", "torque about the journal centre O' (T_J); T_J_O is about O");
  material_items(it, &n, "bearing", &P->bearing);
  material_items(it, &n, "journal", &P->journal);
  return n;
}

int vehl_io_write_params(vehl_file *f, const char *g, const vehl_params *P)
{
  if (!f || !P) VEHL_ERROR("write_params: NULL argument", VEHL_EINVAL);
  item it[MAX_ITEMS];
  size_t n = param_items(P, it);
  int st = 0;
  for (size_t k = 0; k < n && !st; k++)
    st = it[k].s ? vehl_io_attr_string(f, g, it[k].name, it[k].s)
                 : vehl_io_attr_double(f, g, it[k].name, it[k].v, it[k].unit);
  return st;
}

int vehl_io_write_solution(vehl_file *f, const char *g, const vehl_params *P,
                           const vehl_result *r)
{
  if (!f || !P || !r) VEHL_ERROR("write_solution: NULL argument", VEHL_EINVAL);
  const size_t N = r->N;
  static const char *const over_theta[] = {"p", "h", "uB", "uJ", "tauB", "tauJ"};
  const double *arr[] = {r->p, r->h, r->uB, r->uJ, r->tauB, r->tauJ};
  static const char *const unit[] = {"Pa", "m", "m", "m", "Pa", "Pa"};
  int st = vehl_io_write_array(f, g, "theta", r->theta, N, "rad");
  for (size_t k = 0; k < 6 && !st; k++) st = vehl_io_write_array(f, g, over_theta[k], arr[k], N, unit[k]);
  if (!st) st = vehl_io_write_array(f, g, "residual_history", r->stats.history, r->stats.nhistory, "1");
  if (st) return st;
  hid_t gid = group_open(f, g);
  herr_t e = gid < 0 ? -1 : attach_scale(gid, "theta", over_theta, 6);
  if (gid >= 0) H5Gclose(gid);
  if (e < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot attach the dimension scale theta in %s", g);
  if ((st = vehl_io_write_params(f, g, P))) return st;
  /* status and statistics */
  st |= vehl_io_attr_double(f, g, "status", r->stats.status, "1");
  st |= vehl_io_attr_string(f, g, "status_text", vehl_strerror(r->stats.status));
  st |= vehl_io_attr_double(f, g, "iterations", (double)r->stats.iterations, "1");
  st |= vehl_io_attr_double(f, g, "continuation_steps", (double)r->stats.steps, "1");
  st |= vehl_io_attr_double(f, g, "linear_solves", (double)r->stats.linear_solves, "1");
  st |= vehl_io_attr_double(f, g, "residual", r->stats.residual, "1");
  /* the path: 0, the load continuation at the supply angle; k > 0, the load at the supply
     opposite the load, then k warm steps in theta_supply (vehl_continuation.c) */
  st |= vehl_io_attr_double(f, g, "supply_steps", (double)r->stats.supply_steps, "1");
  st |= vehl_io_attr_string(f, g, "revision", vehl_revision());
  /* the reported quantities (vehl_quantity.h) */
  for (int q = 0; q < VEHL_NQ && !st; q++) {
    const vehl_quantity *Q = &vehl_quantities[q];
    if ((Q->flags & VEHL_QF_DRY) && P->mode != VEHL_MODE_DRY) continue;
    st = vehl_io_attr_double(f, g, Q->name, vehl_quantity_get(r, q), Q->unit);
  }
  if (!st && P->mode == VEHL_MODE_EHL && P->cavitation == VEHL_CAV_JFO) { /* issue 14 */
    st = vehl_io_write_array(f, g, "film_fraction", r->film, N, "1");
    st |= vehl_io_attr_double(f, g, "theta_rupture", r->theta_rupture, "rad");
    st |= vehl_io_attr_double(f, g, "theta_reformation", r->theta_reform, "rad");
    st |= vehl_io_attr_double(f, g, "cavitated_fraction", r->cavitated_fraction, "1");
    st |= vehl_io_attr_double(f, g, "film_fraction_min", r->film_fraction_min, "1");
    st |= vehl_io_attr_double(f, g, "cavities", (double)r->cavities, "1");
    st |= vehl_io_attr_double(f, g, "q_through_groove", r->q_through, "m^2/s");
    st |= vehl_io_attr_double(f, g, "q_groove_net", r->q_groove, "m^2/s");
    st |= vehl_io_attr_string(f, g, "q_groove_note", "infinitely long bearing, no side leakage: "
                              "the net flow drawn through the groove is zero in a steady state");
  }
  return st ? VEHL_EIO : VEHL_SUCCESS;
}

/* a dataset of strings over the sweep points */
static int write_strings(vehl_file *f, const char *g, const char *name, const char **v, size_t n)
{
  hid_t t = vlen_string();
  int st = write_any(f, g, name, t, t, v, n, "");
  H5Tclose(t);
  return st;
}

int vehl_io_write_sweep(vehl_file *f, const char *g, const void *sweep, const char *x_unit)
{
  const vehl_sweep *s = sweep;
  if (!f || !s) VEHL_ERROR("write_sweep: NULL argument", VEHL_EINVAL);
  const size_t n = s->n;
  const char *names[VEHL_NQ + 6 + MAX_ITEMS];
  size_t nn = 0;
  int st = vehl_io_write_array(f, g, "x", s->x, n, x_unit);
  st |= vehl_io_write_int_array(f, g, "status", s->status, n);
  names[nn++] = "status";
  for (int q = 0; q < VEHL_NQ; q++) {
    const vehl_quantity *Q = &vehl_quantities[q];
    if ((Q->flags & VEHL_QF_DRY) && s->par[0].mode != VEHL_MODE_DRY) continue;
    st |= vehl_io_write_array(f, g, Q->name, s->q[q], n, Q->unit);
    names[nn++] = Q->name;
  }
  st |= vehl_io_write_array(f, g, "residual", s->residual, n, "1");
  st |= vehl_io_write_array(f, g, "iterations", s->iterations, n, "1");
  names[nn++] = "residual";
  names[nn++] = "iterations";
  /* branch tracking (vehl_sweep.h) */
  if (s->branch) {
    st |= vehl_io_write_int_array(f, g, "branch", s->branch, n);
    st |= vehl_io_write_int_array(f, g, "jumped", s->jumped, n);
    st |= vehl_io_write_array(f, g, "departure", s->departure, n, "1");
    st |= vehl_io_attr_double(f, g, "branch_jumps", (double)s->jumps, "1");
    names[nn++] = "branch";
    names[nn++] = "jumped";
    names[nn++] = "departure";
  }
  st |= vehl_io_attr_string(f, g, "revision", vehl_revision());
  if (st) return VEHL_EIO;
  /* the parameters: equal at every point -> attribute; otherwise a dataset over x */
  item *all = malloc((n ? n : 1) * MAX_ITEMS * sizeof *all);
  size_t *cnt = malloc((n ? n : 1) * sizeof *cnt);
  double *col = malloc((n ? n : 1) * sizeof *col);
  const char **scol = malloc((n ? n : 1) * sizeof *scol);
  if (!all || !cnt || !col || !scol) st = VEHL_ENOMEM;
  for (size_t i = 0; !st && i < n; i++) cnt[i] = param_items(&s->par[i], all + i * MAX_ITEMS);
  for (size_t k = 0; !st && n && k < cnt[0]; k++) {
    const item *a = &all[k];
    int same = 1;
    for (size_t i = 0; i < n; i++) {
      const item *b = NULL;
      for (size_t j = 0; j < cnt[i] && !b; j++)
        if (!strcmp(all[i * MAX_ITEMS + j].name, a->name)) b = &all[i * MAX_ITEMS + j];
      if (a->s) scol[i] = b && b->s ? b->s : "";
      else col[i] = b && !b->s ? b->v : NAN;
      if (a->s ? strcmp(scol[i], a->s) != 0
               : !(col[i] == a->v || (isnan(col[i]) && isnan(a->v))))
        same = 0;
    }
    if (same) st = a->s ? vehl_io_attr_string(f, g, a->name, a->s)
                        : vehl_io_attr_double(f, g, a->name, a->v, a->unit);
    else {
      st = a->s ? write_strings(f, g, a->name, scol, n)
                : vehl_io_write_array(f, g, a->name, col, n, a->unit);
      if (nn < sizeof names / sizeof *names) names[nn++] = a->name;
    }
  }
  if (!st) {
    hid_t gid = group_open(f, g);
    if (gid < 0 || attach_scale(gid, "x", names, nn) < 0) st = VEHL_EIO;
    if (gid >= 0) H5Gclose(gid);
  }
  free(all); free(cnt); free(col); free(scol);
  if (st) VEHL_ERRORF(st, "HDF5: cannot write the sweep %s", g);
  return VEHL_SUCCESS;
}
