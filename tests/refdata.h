/* SPDX-License-Identifier: GPL-3.0-or-later */
/* refdata.h: read a reference CSV of data/reference (lines starting with '#' are provenance) */
#ifndef VEHL_REFDATA_H
#define VEHL_REFDATA_H
#include <stddef.h>
typedef struct {
  size_t nrow, ncol;
  char names[32][32];
  double *v; /* row-major nrow x ncol; NAN for empty cells */
} refdata;
int refdata_load(refdata *t, const char *path);
/* column index by name, or -1 */
int refdata_col(const refdata *t, const char *name);
double refdata_get(const refdata *t, size_t row, const char *name);
void refdata_free(refdata *t);
/* path of a file in data/reference, from the VEHL_DATA environment variable or ./data */
const char *refdata_path(const char *file);
#endif
