/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# h5cols: print HDF5 datasets as columns (or one scalar / string) for gnuplot

    h5cols FILE GROUP DSET [DSET ...]     columns, one row per element
    h5cols --attr FILE GROUP NAME         one attribute or scalar dataset (number or string)

Re-plotting reads the data; it never re-solves (paper/STYLE.md). Reads through vehl_h5read.
*/
#include "vehl_error.h"
#include "vehl_h5read.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
  if (argc >= 5 && strcmp(argv[1], "--attr") == 0) {
    vehl_h5 *f = vehl_h5_open(argv[2]);
    if (!f) { fprintf(stderr, "h5cols: %s\n", vehl_last_error()); return 2; }
    double v;
    char *s = NULL;
    int rc = 0;
    if (vehl_h5_scalar(f, argv[3], argv[4], &v) == 0) printf("%.17g\n", v);
    else if ((s = vehl_h5_string(f, argv[3], argv[4]))) printf("%s\n", s);
    else {
      fprintf(stderr, "h5cols: no attribute %s on %s in %s\n", argv[4], argv[3], argv[2]);
      rc = 2;
    }
    free(s);
    vehl_h5_close(f);
    return rc;
  }
  if (argc < 4) {
    fprintf(stderr, "usage: h5cols FILE GROUP DSET [DSET ...] | h5cols --attr FILE GROUP NAME\n");
    return 2;
  }
  vehl_h5 *f = vehl_h5_open(argv[1]);
  if (!f) { fprintf(stderr, "h5cols: %s\n", vehl_last_error()); return 2; }
  int nc = argc - 3, rc = 0;
  double **col = calloc((size_t)nc, sizeof *col);
  size_t n = 0;
  for (int k = 0; col && k < nc && !rc; k++) {
    size_t m;
    col[k] = vehl_h5_array(f, argv[2], argv[3 + k], &m);
    if (!col[k]) {
      fprintf(stderr, "h5cols: no 1-D dataset %s in %s:%s\n", argv[3 + k], argv[1], argv[2]);
      rc = 2;
    } else if (k == 0) n = m;
    else if (m != n) { fprintf(stderr, "h5cols: %s has another length\n", argv[3 + k]); rc = 2; }
  }
  for (size_t i = 0; !rc && i < n; i++)
    for (int k = 0; k < nc; k++) printf("%.10g%c", col[k][i], k + 1 < nc ? ' ' : '\n');
  for (int k = 0; col && k < nc; k++) free(col[k]);
  free(col);
  vehl_h5_close(f);
  return rc;
}
