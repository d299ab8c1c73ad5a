/* SPDX-License-Identifier: GPL-3.0-or-later */
/* refdata.c: a small CSV reader for the reference tables (provenance in '#' lines) */
#include "refdata.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *refdata_path(const char *file)
{
  static char buf[1024];
  const char *d = getenv("VEHL_DATA");
  snprintf(buf, sizeof buf, "%s/reference/%s", d ? d : "data", file);
  return buf;
}

int refdata_load(refdata *t, const char *path)
{
  memset(t, 0, sizeof *t);
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  char line[4096];
  size_t cap = 0;
  int header = 0;
  while (fgets(line, sizeof line, f)) {
    if (line[0] == '#' || line[0] == '\n') continue;
    line[strcspn(line, "\r\n")] = 0;
    if (!header) {
      char *tok = strtok(line, ",");
      while (tok && t->ncol < 32) {
        snprintf(t->names[t->ncol++], 32, "%s", tok);
        tok = strtok(NULL, ",");
      }
      header = 1;
      continue;
    }
    if (t->nrow == cap) {
      cap = cap ? 2 * cap : 16;
      t->v = realloc(t->v, cap * t->ncol * sizeof(double));
    }
    char *s = line;
    for (size_t c = 0; c < t->ncol; c++) {
      char *e = strchr(s, ',');
      if (e) *e = 0;
      t->v[t->nrow * t->ncol + c] = *s ? strtod(s, NULL) : NAN;
      s = e ? e + 1 : s + strlen(s);
    }
    t->nrow++;
  }
  fclose(f);
  return header ? 0 : -1;
}

int refdata_col(const refdata *t, const char *name)
{
  for (size_t c = 0; c < t->ncol; c++)
    if (strcmp(t->names[c], name) == 0) return (int)c;
  return -1;
}

double refdata_get(const refdata *t, size_t row, const char *name)
{
  int c = refdata_col(t, name);
  return c < 0 || row >= t->nrow ? NAN : t->v[row * t->ncol + (size_t)c];
}

void refdata_free(refdata *t) { free(t->v); t->v = NULL; }
