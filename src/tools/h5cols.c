/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# h5cols: print HDF5 datasets as columns (or one scalar / string) for gnuplot

    h5cols FILE GROUP DSET [DSET ...]     columns, one row per element
    h5cols --attr FILE GROUP NAME         one attribute or scalar dataset (number or string)
    h5cols --gp FILE                      gnuplot statements: every attribute and scalar of
                                          every group, as --attr prints it, as a string
                                          variable H5A<key(GROUP/NAME)>
    h5cols --blocks FILE [-- GROUP DSET [DSET ...]] ...
                                          gnuplot statements: the columns of the k-th GROUP
                                          DSET... as the datablock $H5D<k>, the array H5S of
                                          the sources ("GROUP DSET DSET"; '' where unreadable)

The key of a path is the path with '_' -> "_0", '/' -> "_1", ' ' -> "_2" (one-to-one); a path
with other characters than letters, digits and these, or a name longer than gnuplot's 49
characters, has no variable. figures/common.gp loads
both (one run per script for its attributes, one for its curves, instead of one run per
attribute and per plotted curve: each run starts HDF5, measured ~600 runs for the nine
figures) and falls back to a run of its own for anything they do not hold.
Re-plotting reads the data; it never re-solves (paper/STYLE.md). Reads through vehl_h5read.
*/
#include "vehl_error.h"
#include "vehl_h5read.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the columns of the nc datasets of group g, one row per element (as the datablock $block when
   block is not NULL, and then only when every column could be read); 0 or 2 (message) */
static int columns(vehl_h5 *f, const char *file, const char *g, char **dsets, int nc,
                   const char *block)
{
  double **col = calloc((size_t)nc, sizeof *col);
  size_t n = 0;
  int rc = col ? 0 : 2;
  for (int k = 0; col && k < nc && !rc; k++) {
    size_t m;
    col[k] = vehl_h5_array(f, g, dsets[k], &m);
    if (!col[k]) {
      fprintf(stderr, "h5cols: no 1-D dataset %s in %s:%s\n", dsets[k], file, g);
      rc = 2;
    } else if (k == 0) n = m;
    else if (m != n) { fprintf(stderr, "h5cols: %s has another length\n", dsets[k]); rc = 2; }
  }
  if (!rc && block) printf("$%s << EOD\n", block);
  for (size_t i = 0; !rc && i < n; i++)
    for (int k = 0; k < nc; k++) printf("%.10g%c", col[k][i], k + 1 < nc ? ' ' : '\n');
  if (!rc && block) printf("EOD\n");
  for (int k = 0; col && k < nc; k++) free(col[k]);
  free(col);
  return rc;
}

/* "H5A" and the key of g/name (see above) into buf; 0, or -1 when it has none */
static int key(char *buf, size_t n, const char *g, const char *name)
{
  size_t k = (size_t)snprintf(buf, n, "H5A");
  for (int part = 0; part < 2; part++) {
    const char *s = part ? name : g;
    for (; *s; s++) {
      const char *r = *s == '_' ? "_0" : *s == '/' ? "_1" : *s == ' ' ? "_2" : NULL;
      char ch[2] = {*s, 0};
      if (!r && !((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9')))
        return -1;
      if (k + 3 >= n) return -1;
      k += (size_t)snprintf(buf + k, n - k, "%s", r ? r : ch);
    }
    if (!part) { if (k + 3 >= n) return -1; k += (size_t)snprintf(buf + k, n - k, "_1"); }
  }
  return 0;
}

/* every attribute and scalar of g and of the groups below it */
static int attrs(vehl_h5 *f, const char *g)
{
  size_t nn = 0;
  char **names = vehl_h5_names(f, g, &nn);
  if (!names) return 2;
  for (size_t i = 0; i < nn; i++) {
    char k[1024], *s = NULL;
    double v;
    if (key(k, sizeof k, g, names[i]) || strlen(k) > 49) continue; /* gnuplot: 49 characters */
    if (vehl_h5_scalar(f, g, names[i], &v) == 0) { printf("%s = '%.17g'\n", k, v); continue; }
    if (!(s = vehl_h5_string(f, g, names[i]))) continue;
    if (!strpbrk(s, "\n\r")) { /* a gnuplot single-quoted string: '' is a quote */
      printf("%s = '", k);
      for (const char *c = s; *c; c++) { if (*c == '\'') putchar('\''); putchar(*c); }
      printf("'\n");
    }
    free(s);
  }
  vehl_h5_free_list(names, nn);
  size_t ng = 0;
  char **groups = vehl_h5_groups(f, g, &ng);
  if (!groups) return 2;
  int rc = 0;
  for (size_t i = 0; i < ng && !rc; i++) rc = attrs(f, groups[i]);
  vehl_h5_free_list(groups, ng);
  return rc;
}

/* the datablocks $H5D1, $H5D2, ... of `-- GROUP DSET [DSET ...]` ..., and the array H5S of
   their sources ("GROUP DSET DSET ..."; '' for one that cannot be read) */
static int blocks(vehl_h5 *f, const char *file, int argc, char **argv)
{
  int rc = 0, nb = 0;
  for (int k = 0; k < argc; k++) nb += !strcmp(argv[k], "--");
  if (argc && (strcmp(argv[0], "--") || !nb)) {
    fprintf(stderr, "h5cols --blocks: expected '-- GROUP DSET [DSET ...]' ... at '%s'\n", argv[0]);
    return 2;
  }
  if (nb) printf("array H5S[%d]\n", nb);
  for (int k = 0, i = 1; k < argc; i++) {
    int b = k + 1;
    while (b < argc && strcmp(argv[b], "--")) b++;
    char name[32];
    snprintf(name, sizeof name, "H5D%d", i);
    int ok = b - k >= 3 && !strpbrk(argv[k + 1], "'");
    for (int j = k + 2; ok && j < b; j++) ok = !strpbrk(argv[j], "'");
    if (ok && columns(f, file, argv[k + 1], argv + k + 2, b - k - 2, name)) ok = 0;
    printf("H5S[%d] = '", i);
    for (int j = k + 1; ok && j < b; j++) printf("%s%s", j > k + 1 ? " " : "", argv[j]);
    printf("'\n");
    if (!ok) rc = 2;
    k = b;
  }
  return rc;
}

int main(int argc, char **argv)
{
  if (argc >= 3 && (!strcmp(argv[1], "--gp") || !strcmp(argv[1], "--blocks"))) {
    vehl_h5 *f = vehl_h5_open(argv[2]);
    if (!f) { fprintf(stderr, "h5cols: %s\n", vehl_last_error()); return 2; }
    int rc = argv[1][2] == 'g' ? attrs(f, "/") : blocks(f, argv[2], argc - 3, argv + 3);
    vehl_h5_close(f);
    return rc;
  }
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
    fprintf(stderr, "usage: h5cols FILE GROUP DSET [DSET ...] | h5cols --attr FILE GROUP NAME | h5cols "
                    "--gp FILE | h5cols --blocks FILE [-- GROUP DSET [DSET ...]] ...\n");
    return 2;
  }
  vehl_h5 *f = vehl_h5_open(argv[1]);
  if (!f) { fprintf(stderr, "h5cols: %s\n", vehl_last_error()); return 2; }
  int rc = columns(f, argv[1], argv[2], argv + 3, argc - 3, NULL);
  vehl_h5_close(f);
  return rc;
}
