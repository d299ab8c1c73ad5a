/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_h5read.c: reading scalars, 1-D arrays, strings and groups of a vehl HDF5 file
*/
#include "vehl_h5read.h"
#include "vehl_error.h"
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct vehl_h5 {
  hid_t id;
  char path[1024];
};

vehl_h5 *vehl_h5_open(const char *path)
{
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  vehl_h5 *f = calloc(1, sizeof *f);
  if (!f) { vehl_error("HDF5 reader: out of memory", __FILE__, __LINE__, VEHL_ENOMEM); return NULL; }
  snprintf(f->path, sizeof f->path, "%s", path ? path : "");
  f->id = path ? H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT) : -1;
  if (f->id < 0) {
    vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "%s: cannot open as an HDF5 file", f->path);
    free(f);
    return NULL;
  }
  return f;
}

void vehl_h5_close(vehl_h5 *f)
{
  if (!f) return;
  H5Fclose(f->id);
  free(f);
}

/* obj/name as one path */
static int join(char *buf, size_t n, const char *obj, const char *name)
{
  size_t lo = strlen(obj);
  int k = snprintf(buf, n, "%s%s%s", obj, lo && obj[lo - 1] == '/' ? "" : "/", name);
  return k > 0 && (size_t)k < n ? 0 : -1;
}

static int link_exists(hid_t id, const char *path)
{
  /* every level must exist for H5Lexists not to fail */
  char p[1024];
  snprintf(p, sizeof p, "%s", path);
  for (char *s = p + 1; ; s++) {
    if (*s == '/' || *s == '\0') {
      char save = *s;
      *s = '\0';
      if (*p && strcmp(p, "/") && H5Lexists(id, p, H5P_DEFAULT) <= 0) return 0;
      *s = save;
      if (!save) break;
    }
  }
  return 1;
}

int vehl_h5_exists(vehl_h5 *f, const char *obj, const char *name)
{
  if (!f || !obj || !name) return 0;
  if (!link_exists(f->id, obj)) return 0;
  if (H5Aexists_by_name(f->id, obj, name, H5P_DEFAULT) > 0) return 1;
  char p[1024];
  return join(p, sizeof p, obj, name) == 0 && link_exists(f->id, p);
}

/* the number of elements of a dataspace (-1 on error) */
static long long npoints(hid_t sp)
{
  hssize_t n = H5Sget_simple_extent_npoints(sp);
  return n < 0 ? -1 : (long long)n;
}

int vehl_h5_scalar(vehl_h5 *f, const char *obj, const char *name, double *v)
{
  if (!f || !obj || !name || !v) VEHL_ERROR("HDF5 reader: NULL argument", VEHL_EINVAL);
  if (link_exists(f->id, obj) && H5Aexists_by_name(f->id, obj, name, H5P_DEFAULT) > 0) {
    hid_t a = H5Aopen_by_name(f->id, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    hid_t sp = a >= 0 ? H5Aget_space(a) : -1, ty = a >= 0 ? H5Aget_type(a) : -1;
    int ok = a >= 0 && npoints(sp) == 1 &&
             (H5Tget_class(ty) == H5T_FLOAT || H5Tget_class(ty) == H5T_INTEGER) &&
             H5Aread(a, H5T_NATIVE_DOUBLE, v) >= 0;
    if (ty >= 0) H5Tclose(ty);
    if (sp >= 0) H5Sclose(sp);
    if (a >= 0) H5Aclose(a);
    if (!ok) VEHL_ERRORF(VEHL_EIO, "%s: attribute %s of %s is not one number", f->path, name, obj);
    return VEHL_SUCCESS;
  }
  char p[1024];
  if (join(p, sizeof p, obj, name) || !link_exists(f->id, p))
    VEHL_ERRORF(VEHL_EIO, "%s: no attribute or dataset %s in %s", f->path, name, obj);
  hid_t d = H5Dopen2(f->id, p, H5P_DEFAULT);
  hid_t sp = d >= 0 ? H5Dget_space(d) : -1;
  int ok = d >= 0 && npoints(sp) == 1 &&
           H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0;
  if (sp >= 0) H5Sclose(sp);
  if (d >= 0) H5Dclose(d);
  if (!ok) VEHL_ERRORF(VEHL_EIO, "%s: %s is not a scalar number", f->path, p);
  return VEHL_SUCCESS;
}

double *vehl_h5_array(vehl_h5 *f, const char *obj, const char *name, size_t *n)
{
  char p[1024];
  if (n) *n = 0;
  if (!f || !obj || !name || !n || join(p, sizeof p, obj, name) || !link_exists(f->id, p)) {
    vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "%s: no dataset %s/%s", f ? f->path : "?",
                obj ? obj : "", name ? name : "");
    return NULL;
  }
  hid_t d = H5Dopen2(f->id, p, H5P_DEFAULT);
  hid_t sp = d >= 0 ? H5Dget_space(d) : -1;
  int rank = sp >= 0 ? H5Sget_simple_extent_ndims(sp) : -1;
  long long m = sp >= 0 ? npoints(sp) : -1;
  double *v = NULL;
  if (d >= 0 && rank == 1 && m >= 0) {
    v = malloc((size_t)(m ? m : 1) * sizeof *v);
    if (v && m && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0) {
      free(v);
      v = NULL;
    }
  }
  if (sp >= 0) H5Sclose(sp);
  if (d >= 0) H5Dclose(d);
  if (!v) {
    vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "%s: %s is not a readable 1-D numeric dataset",
                f->path, p);
    return NULL;
  }
  *n = (size_t)m;
  return v;
}

char *vehl_h5_string(vehl_h5 *f, const char *obj, const char *name)
{
  if (!f || !obj || !name || !link_exists(f->id, obj) ||
      H5Aexists_by_name(f->id, obj, name, H5P_DEFAULT) <= 0) {
    vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "%s: no string attribute %s on %s",
                f ? f->path : "?", name ? name : "", obj ? obj : "");
    return NULL;
  }
  hid_t a = H5Aopen_by_name(f->id, obj, name, H5P_DEFAULT, H5P_DEFAULT);
  hid_t ty = a >= 0 ? H5Aget_type(a) : -1, sp = a >= 0 ? H5Aget_space(a) : -1;
  char *s = NULL;
  if (a >= 0 && H5Tget_class(ty) == H5T_STRING && npoints(sp) == 1) {
    if (H5Tis_variable_str(ty) > 0) {
      hid_t mt = H5Tcopy(H5T_C_S1);
      H5Tset_size(mt, H5T_VARIABLE);
      H5Tset_cset(mt, H5Tget_cset(ty));
      char *r = NULL;
      if (H5Aread(a, mt, &r) >= 0 && r) {
        s = strdup(r);
        H5free_memory(r);
      }
      H5Tclose(mt);
    } else {
      size_t sz = H5Tget_size(ty);
      hid_t mt = H5Tcopy(ty);
      s = calloc(sz + 1, 1);
      if (s && H5Aread(a, mt, s) < 0) { free(s); s = NULL; }
      H5Tclose(mt);
    }
  }
  if (sp >= 0) H5Sclose(sp);
  if (ty >= 0) H5Tclose(ty);
  if (a >= 0) H5Aclose(a);
  if (!s) vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "%s: attribute %s of %s is not a string",
                      f->path, name, obj);
  return s;
}

void vehl_h5_free_list(char **list, size_t n)
{
  if (!list) return;
  for (size_t i = 0; i < n; i++) free(list[i]);
  free(list);
}

char **vehl_h5_groups(vehl_h5 *f, const char *obj, size_t *n)
{
  *n = 0;
  hid_t g = f && obj ? H5Gopen2(f->id, obj, H5P_DEFAULT) : -1;
  H5G_info_t info;
  if (g < 0 || H5Gget_info(g, &info) < 0) {
    if (g >= 0) H5Gclose(g);
    vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "%s: no group %s", f ? f->path : "?", obj ? obj : "");
    return NULL;
  }
  char **list = calloc(info.nlinks ? info.nlinks : 1, sizeof *list);
  size_t k = 0;
  for (hsize_t i = 0; list && i < info.nlinks; i++) {
    char nm[256], p[1024];
    if (H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, nm, sizeof nm, H5P_DEFAULT) < 0)
      continue;
    hid_t c = H5Gopen2(g, nm, H5P_DEFAULT); /* a group? (portable across HDF5 1.10 / 1.12) */
    if (c < 0) continue;
    H5Gclose(c);
    if (join(p, sizeof p, obj, nm) == 0) list[k++] = strdup(p);
  }
  H5Gclose(g);
  if (!list) {
    vehl_error("HDF5 reader: out of memory", __FILE__, __LINE__, VEHL_ENOMEM);
    return NULL;
  }
  *n = k;
  return list;
}

typedef struct { char **list; size_t n, cap; } namelist;

static int add_name(namelist *l, const char *nm)
{
  if (l->n == l->cap) {
    size_t c = l->cap ? 2 * l->cap : 16;
    char **t = realloc(l->list, c * sizeof *t);
    if (!t) return -1;
    l->list = t;
    l->cap = c;
  }
  if (!(l->list[l->n] = strdup(nm))) return -1;
  l->n++;
  return 0;
}

static herr_t attr_name(hid_t loc, const char *nm, const H5A_info_t *info, void *data)
{
  (void)loc; (void)info;
  return add_name(data, nm) ? -1 : 0;
}

char **vehl_h5_names(vehl_h5 *f, const char *obj, size_t *n)
{
  *n = 0;
  hid_t o = f && obj && link_exists(f->id, obj) ? H5Oopen(f->id, obj, H5P_DEFAULT) : -1;
  if (o < 0) {
    vehl_errorf(__FILE__, __LINE__, VEHL_EIO, "%s: no object %s", f ? f->path : "?", obj ? obj : "");
    return NULL;
  }
  namelist l = {NULL, 0, 0};
  hsize_t idx = 0;
  int ok = H5Aiterate2(o, H5_INDEX_NAME, H5_ITER_INC, &idx, attr_name, &l) >= 0;
  H5Oclose(o);
  hid_t g = ok ? H5Gopen2(f->id, obj, H5P_DEFAULT) : -1; /* links: a group only */
  H5G_info_t info;
  if (g >= 0 && H5Gget_info(g, &info) >= 0)
    for (hsize_t i = 0; ok && i < info.nlinks; i++) {
      char nm[256];
      if (H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, nm, sizeof nm, H5P_DEFAULT) >= 0)
        ok = add_name(&l, nm) == 0;
    }
  if (g >= 0) H5Gclose(g);
  if (!ok) {
    vehl_h5_free_list(l.list, l.n);
    vehl_error("HDF5 reader: out of memory or unreadable names", __FILE__, __LINE__, VEHL_EIO);
    return NULL;
  }
  if (!l.list) l.list = calloc(1, sizeof *l.list);
  *n = l.n;
  return l.list;
}
