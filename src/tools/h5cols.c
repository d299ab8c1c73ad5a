/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# h5cols: print HDF5 datasets as columns (or one attribute) for gnuplot

    h5cols FILE GROUP DSET [DSET ...]     columns, one row per element
    h5cols --attr FILE GROUP NAME         one attribute (number or string)

Re-plotting reads the data; it never re-solves (paper/STYLE.md).
*/
#include <hdf5.h>
#include <hdf5_hl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  if (argc >= 5 && strcmp(argv[1], "--attr") == 0) {
    hid_t f = H5Fopen(argv[2], H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) { fprintf(stderr, "h5cols: cannot open %s\n", argv[2]); return 2; }
    H5T_class_t cls;
    size_t sz;
    hsize_t dims[1] = {1};
    if (H5LTget_attribute_info(f, argv[3], argv[4], dims, &cls, &sz) < 0) {
      fprintf(stderr, "h5cols: no attribute %s on %s in %s\n", argv[4], argv[3], argv[2]);
      H5Fclose(f);
      return 2;
    }
    if (cls == H5T_STRING) {
      char *buf = calloc(sz + 1, 1);
      H5LTget_attribute_string(f, argv[3], argv[4], buf);
      printf("%s\n", buf);
      free(buf);
    } else {
      double v;
      H5LTget_attribute_double(f, argv[3], argv[4], &v);
      printf("%.17g\n", v);
    }
    H5Fclose(f);
    return 0;
  }
  if (argc < 4) {
    fprintf(stderr, "usage: h5cols FILE GROUP DSET [DSET ...] | h5cols --attr FILE GROUP NAME\n");
    return 2;
  }
  hid_t f = H5Fopen(argv[1], H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) { fprintf(stderr, "h5cols: cannot open %s\n", argv[1]); return 2; }
  hid_t g = H5Gopen2(f, argv[2], H5P_DEFAULT);
  if (g < 0) { fprintf(stderr, "h5cols: no group %s in %s\n", argv[2], argv[1]); return 2; }
  int nc = argc - 3;
  double **col = calloc((size_t)nc, sizeof *col);
  hsize_t n = 0;
  for (int k = 0; k < nc; k++) {
    hsize_t dims[1];
    H5T_class_t cls;
    size_t sz;
    int rank;
    if (H5LTget_dataset_ndims(g, argv[3 + k], &rank) < 0 || rank != 1 ||
        H5LTget_dataset_info(g, argv[3 + k], dims, &cls, &sz) < 0) {
      fprintf(stderr, "h5cols: no 1-D dataset %s in %s:%s\n", argv[3 + k], argv[1], argv[2]);
      return 2;
    }
    if (k == 0) n = dims[0];
    if (dims[0] != n) { fprintf(stderr, "h5cols: %s has another length\n", argv[3 + k]); return 2; }
    col[k] = malloc((size_t)n * sizeof(double));
    H5LTread_dataset_double(g, argv[3 + k], col[k]);
  }
  for (hsize_t i = 0; i < n; i++)
    for (int k = 0; k < nc; k++) printf("%.10g%c", col[k][i], k + 1 < nc ? ' ' : '\n');
  for (int k = 0; k < nc; k++) free(col[k]);
  free(col);
  H5Gclose(g);
  H5Fclose(f);
  return 0;
}
