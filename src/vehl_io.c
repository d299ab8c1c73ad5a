/*
# vehl_io.c: HDF5 writer (parameters, units, solver statistics, revision as attributes)

Files are reproducible: no object carries a time stamp, so a rerun of the same build on the
same input writes the same bytes (tested by the `cli` group with cmp).
*/
#include "vehl_io.h"
#include "vehl_error.h"
#include "vehl_sweep.h"
#include <hdf5.h>
#include <hdf5_hl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef VEHL_REVISION
#define VEHL_REVISION "unknown"
#endif

struct vehl_file {
  hid_t id;
  hid_t gcpl, dcpl;         /* group / dataset creation lists without time tracking */
  char path[1024], tmp[1040];
};

const char *vehl_revision(void) { return VEHL_REVISION; }

/* Reruns must give byte-identical files: HDF5 stamps every object header with its creation
   and modification times unless told not to, so every creation property list we use (file,
   group, dataset) switches time tracking off. The lists are made once per file. */
static hid_t group_open(vehl_file *f, const char *group)
{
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
    H5E_BEGIN_TRY { g = H5Gopen2(f->id, path, H5P_DEFAULT); } H5E_END_TRY;
    if (g < 0) g = H5Gcreate2(f->id, path, H5P_DEFAULT, f->gcpl, H5P_DEFAULT);
    path[i] = save;
    if (g < 0) return -1;
  }
  return g;
}

/* a 1-D dataset without time stamps (H5LTmake_dataset uses the default creation list) */
static herr_t make_dataset(vehl_file *f, hid_t g, const char *name, hid_t type, size_t n,
                           const void *v)
{
  hsize_t dims[1] = {n};
  hid_t sp = H5Screate_simple(1, dims, NULL);
  if (sp < 0) return -1;
  hid_t d = H5Dcreate2(g, name, type, sp, H5P_DEFAULT, f->dcpl, H5P_DEFAULT);
  herr_t e = d < 0 ? -1 : (n ? H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) : 0);
  if (d >= 0) H5Dclose(d);
  H5Sclose(sp);
  return e;
}

vehl_file *vehl_io_create(const char *path, const char *driver)
{
  if (!path) {
    vehl_error("output path is NULL", __FILE__, __LINE__, VEHL_EINVAL);
    return NULL;
  }
  vehl_file *f = calloc(1, sizeof *f);
  if (!f) return NULL;
  snprintf(f->path, sizeof f->path, "%s", path);
  snprintf(f->tmp, sizeof f->tmp, "%s.tmp", path);
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  H5Pset_obj_track_times(fcpl, 0); /* the root group */
  f->gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(f->gcpl, 0);
  f->dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(f->dcpl, 0);
  f->id = H5Fcreate(f->tmp, H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose(fcpl);
  if (f->id < 0) {
    H5Pclose(f->gcpl);
    H5Pclose(f->dcpl);
    vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "output = %s: cannot create the file (directory "
                "missing or not writable)", path);
    free(f);
    return NULL;
  }
  vehl_io_attr_string(f, "/", "revision", vehl_revision());
  vehl_io_attr_string(f, "/", "driver", driver ? driver : "");
  vehl_io_attr_string(f, "/", "library", "vehl");
  return f;
}

int vehl_io_close(vehl_file *f, int commit)
{
  if (!f) return VEHL_SUCCESS;
  int st = VEHL_SUCCESS;
  H5Pclose(f->gcpl);
  H5Pclose(f->dcpl);
  if (H5Fclose(f->id) < 0) st = VEHL_EIO;
  if (commit && st == VEHL_SUCCESS) {
    if (rename(f->tmp, f->path) != 0) {
      vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "output = %s: cannot rename from %s", f->path,
                  f->tmp);
      st = VEHL_EIO;
    }
  }
  if (!commit || st != VEHL_SUCCESS) remove(f->tmp);
  free(f);
  return st;
}

int vehl_io_attr_double(vehl_file *f, const char *group, const char *name, double v,
                        const char *unit)
{
  hid_t g = group_open(f, group);
  if (g < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot open group %s", group);
  herr_t e = H5LTset_attribute_double(g, ".", name, &v, 1);
  if (unit && *unit) {
    char un[256];
    snprintf(un, sizeof un, "%s_unit", name);
    H5LTset_attribute_string(g, ".", un, unit);
  }
  H5Gclose(g);
  return e < 0 ? VEHL_EIO : VEHL_SUCCESS;
}

int vehl_io_attr_string(vehl_file *f, const char *group, const char *name, const char *v)
{
  hid_t g = group_open(f, group);
  if (g < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot open group %s", group);
  herr_t e = H5LTset_attribute_string(g, ".", name, v);
  H5Gclose(g);
  return e < 0 ? VEHL_EIO : VEHL_SUCCESS;
}

int vehl_io_write_array(vehl_file *f, const char *group, const char *name, const double *v,
                        size_t n, const char *unit)
{
  hid_t g = group_open(f, group);
  if (g < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot open group %s", group);
  herr_t e = make_dataset(f, g, name, H5T_NATIVE_DOUBLE, n, v);
  if (e >= 0 && unit) e = H5LTset_attribute_string(g, name, "unit", unit);
  H5Gclose(g);
  if (e < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot write %s/%s", group, name);
  return VEHL_SUCCESS;
}

int vehl_io_write_int_array(vehl_file *f, const char *group, const char *name, const int *v,
                            size_t n)
{
  hid_t g = group_open(f, group);
  if (g < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot open group %s", group);
  herr_t e = make_dataset(f, g, name, H5T_NATIVE_INT, n, v);
  H5Gclose(g);
  if (e < 0) VEHL_ERRORF(VEHL_EIO, "HDF5: cannot write %s/%s", group, name);
  return VEHL_SUCCESS;
}

static const char *kind_name(vehl_material_kind k)
{
  return k == VEHL_RIGID ? "rigid" : k == VEHL_ELASTIC ? "elastic" : "viscoelastic";
}

static void write_material(vehl_file *f, const char *g, const char *who, const vehl_material *m)
{
  char n[128];
  snprintf(n, sizeof n, "%s_kind", who);
  vehl_io_attr_string(f, g, n, kind_name(m->kind));
  if (m->kind == VEHL_RIGID) return;
  snprintf(n, sizeof n, "%s_E_inf", who);
  vehl_io_attr_double(f, g, n, m->E_inf, "Pa");
  snprintf(n, sizeof n, "%s_E0", who);
  vehl_io_attr_double(f, g, n, vehl_material_E0(m), "Pa");
  snprintf(n, sizeof n, "%s_nu", who);
  vehl_io_attr_double(f, g, n, m->nu, "1");
  if (m->kind == VEHL_VISCOELASTIC) {
    snprintf(n, sizeof n, "%s_history", who);
    vehl_io_attr_string(f, g, n, m->history == VEHL_HISTORY_EXACT ? "exact" : "truncated");
    for (size_t k = 0; k < m->nterms; k++) {
      snprintf(n, sizeof n, "%s_C%zu", who, k);
      vehl_io_attr_double(f, g, n, m->C[k], "1/Pa");
      snprintf(n, sizeof n, "%s_tau%zu", who, k);
      vehl_io_attr_double(f, g, n, m->tau[k], "s");
    }
  }
}

int vehl_io_write_solution(vehl_file *f, const char *g, const vehl_params *P,
                           const vehl_result *r)
{
  if (!f || !P || !r) VEHL_ERROR("write_solution: NULL argument", VEHL_EINVAL);
  const size_t N = r->N;
  int st = 0;
  st |= vehl_io_write_array(f, g, "theta", r->theta, N, "rad");
  st |= vehl_io_write_array(f, g, "p", r->p, N, "Pa");
  st |= vehl_io_write_array(f, g, "h", r->h, N, "m");
  st |= vehl_io_write_array(f, g, "uB", r->uB, N, "m");
  st |= vehl_io_write_array(f, g, "uJ", r->uJ, N, "m");
  st |= vehl_io_write_array(f, g, "tauB", r->tauB, N, "Pa");
  st |= vehl_io_write_array(f, g, "tauJ", r->tauJ, N, "Pa");
  st |= vehl_io_write_array(f, g, "residual_history", r->stats.history, r->stats.nhistory, "1");
  if (st) return VEHL_EIO;
  /* parameters */
  vehl_io_attr_double(f, g, "R_B", P->R_B, "m");
  vehl_io_attr_double(f, g, "c", P->c, "m");
  vehl_io_attr_double(f, g, "eta", P->eta, "Pa s");
  vehl_io_attr_double(f, g, "omega_B", P->omega_B, "rad/s");
  vehl_io_attr_double(f, g, "omega_J", P->omega_J, "rad/s");
  vehl_io_attr_double(f, g, "W", P->W, "N/m");
  vehl_io_attr_double(f, g, "load_angle", P->load_angle, "rad");
  vehl_io_attr_double(f, g, "theta_supply", P->theta_supply, "rad");
  vehl_io_attr_double(f, g, "N", (double)P->N, "1");
  vehl_io_attr_string(f, g, "mode", P->mode == VEHL_MODE_EHL ? "ehl" : "dry");
  vehl_io_attr_string(f, g, "bearing_kernel",
                      P->bearing_kernel == VEHL_KERNEL_HALFPLANE ? "half-plane" : "ring");
  vehl_io_attr_string(f, g, "n1", P->n1 == VEHL_N1_PAPER ? "paper" : "physical");
  vehl_io_attr_string(f, g, "couette", P->couette_full ? "360" : "film");
  vehl_io_attr_string(f, g, "cavitation", P->cavitation == VEHL_CAV_REYNOLDS ? "reynolds"
                                          : P->cavitation == VEHL_CAV_NONE   ? "none" : "gumbel");
  write_material(f, g, "bearing", &P->bearing);
  write_material(f, g, "journal", &P->journal);
  /* status and statistics */
  vehl_io_attr_double(f, g, "status", r->stats.status, "1");
  vehl_io_attr_string(f, g, "status_text", vehl_strerror(r->stats.status));
  vehl_io_attr_double(f, g, "iterations", (double)r->stats.iterations, "1");
  vehl_io_attr_double(f, g, "continuation_steps", (double)r->stats.steps, "1");
  vehl_io_attr_double(f, g, "linear_solves", (double)r->stats.linear_solves, "1");
  vehl_io_attr_double(f, g, "residual", r->stats.residual, "1");
  vehl_io_attr_string(f, g, "revision", vehl_revision());
  /* results */
  vehl_io_attr_double(f, g, "ex", r->ex, "m");
  vehl_io_attr_double(f, g, "ey", r->ey, "m");
  vehl_io_attr_double(f, g, "eps", r->eps, "1");
  vehl_io_attr_double(f, g, "attitude", r->attitude, "rad");
  vehl_io_attr_double(f, g, "h_min", r->h_min, "m");
  vehl_io_attr_double(f, g, "theta_h_min", r->theta_h_min, "rad");
  vehl_io_attr_double(f, g, "p_max", r->p_max, "Pa");
  vehl_io_attr_double(f, g, "theta_p_max", r->theta_p_max, "rad");
  vehl_io_attr_double(f, g, "u_bar", r->u_bar, "m/s");
  vehl_io_attr_double(f, g, "hersey", r->hersey, "1");
  vehl_io_attr_double(f, g, "T_B", r->T_B, "N m/m");
  vehl_io_attr_double(f, g, "T_J", r->T_J, "N m/m");
  vehl_io_attr_double(f, g, "T_J_O", r->T_J_O, "N m/m");
  vehl_io_attr_double(f, g, "chi_B", r->chi_B, "1");
  vehl_io_attr_double(f, g, "chi_J", r->chi_J, "1");
  vehl_io_attr_double(f, g, "chi_vB", r->chi_vB, "1");
  vehl_io_attr_double(f, g, "chi_vJ", r->chi_vJ, "1");
  vehl_io_attr_double(f, g, "chi_vB_no_n1", r->chi_vB_no_n1, "1");
  vehl_io_attr_double(f, g, "chi_vJ_no_n1", r->chi_vJ_no_n1, "1");
  vehl_io_attr_double(f, g, "P_vd_B", r->P_vd_B, "W/m");
  vehl_io_attr_double(f, g, "P_vd_J", r->P_vd_J, "W/m");
  vehl_io_attr_double(f, g, "P_in", r->P_in, "W/m");
  vehl_io_attr_double(f, g, "D_film", r->D_film, "W/m");
  vehl_io_attr_double(f, g, "theta_app", r->theta_app, "rad");
  vehl_io_attr_double(f, g, "arm", r->arm, "m");
  vehl_io_attr_double(f, g, "Fp_x", r->Fp[0], "N/m");
  vehl_io_attr_double(f, g, "Fp_y", r->Fp[1], "N/m");
  vehl_io_attr_double(f, g, "Ft_x", r->Ft[0], "N/m");
  vehl_io_attr_double(f, g, "Ft_y", r->Ft[1], "N/m");
  vehl_io_attr_double(f, g, "q_film", r->q_film, "m^2/s");
  if (P->mode == VEHL_MODE_DRY)
    vehl_io_attr_double(f, g, "contact_half_angle", r->contact_half_angle, "rad");
  return VEHL_SUCCESS;
}

int vehl_io_write_sweep(vehl_file *f, const char *g, const void *sweep, const char *x_unit)
{
  const vehl_sweep *s = sweep;
  const size_t n = s->n;
  int st = 0;
  st |= vehl_io_write_array(f, g, "x", s->x, n, x_unit);
  st |= vehl_io_write_int_array(f, g, "status", s->status, n);
  st |= vehl_io_write_array(f, g, "eps", s->eps, n, "1");
  st |= vehl_io_write_array(f, g, "attitude", s->attitude, n, "rad");
  st |= vehl_io_write_array(f, g, "h_min", s->h_min, n, "m");
  st |= vehl_io_write_array(f, g, "p_max", s->p_max, n, "Pa");
  st |= vehl_io_write_array(f, g, "theta_p_max", s->theta_p_max, n, "rad");
  st |= vehl_io_write_array(f, g, "theta_h_min", s->theta_h_min, n, "rad");
  st |= vehl_io_write_array(f, g, "chi_B", s->chi_B, n, "1");
  st |= vehl_io_write_array(f, g, "chi_J", s->chi_J, n, "1");
  st |= vehl_io_write_array(f, g, "chi_vB", s->chi_vB, n, "1");
  st |= vehl_io_write_array(f, g, "chi_vJ", s->chi_vJ, n, "1");
  st |= vehl_io_write_array(f, g, "chi_vB_no_n1", s->chi_vB_no_n1, n, "1");
  st |= vehl_io_write_array(f, g, "hersey", s->hersey, n, "1");
  st |= vehl_io_write_array(f, g, "residual", s->residual, n, "1");
  st |= vehl_io_write_array(f, g, "iterations", s->iterations, n, "1");
  /* branch tracking (vehl_sweep.h) */
  if (s->branch) st |= vehl_io_write_int_array(f, g, "branch", s->branch, n);
  if (s->jumped) st |= vehl_io_write_int_array(f, g, "jumped", s->jumped, n);
  if (s->departure) st |= vehl_io_write_array(f, g, "departure", s->departure, n, "1");
  if (s->branch) st |= vehl_io_attr_double(f, g, "branch_jumps", (double)s->jumps, "1");
  st |= vehl_io_attr_string(f, g, "revision", vehl_revision());
  return st ? VEHL_EIO : VEHL_SUCCESS;
}
