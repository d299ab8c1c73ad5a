/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_h5read: the one HDF5 reader of the project (tools, tests)

Reads what vehl_io writes, and older files of the project: a scalar is a scalar attribute, a
scalar dataset or a one-element attribute/dataset (files written before the layout of issue 17);
a string is a fixed-length or variable-length string attribute. `obj` is a group or dataset path
("/", "/HS", "/HS/p"). Every function reports failure by a status and a message through
vehl_error (the message names the file, the object and the attribute); nothing is printed.
*/
#ifndef VEHL_H5READ_H
#define VEHL_H5READ_H
#include <stddef.h>

typedef struct vehl_h5 vehl_h5;

/* Open `path` read-only; NULL (and a message) if it cannot be opened. */
vehl_h5 *vehl_h5_open(const char *path);
void vehl_h5_close(vehl_h5 *f);
/* 1 if obj/name exists as an attribute of obj or a link below obj, 0 otherwise. */
int vehl_h5_exists(vehl_h5 *f, const char *obj, const char *name);
/* A number: attribute `name` of `obj`, or the scalar dataset obj/name. */
int vehl_h5_scalar(vehl_h5 *f, const char *obj, const char *name, double *v);
/* The 1-D dataset obj/name as doubles (integers converted): malloc'd, its length in *n. */
double *vehl_h5_array(vehl_h5 *f, const char *obj, const char *name, size_t *n);
/* String attribute `name` of `obj` (fixed or variable length): malloc'd, NULL if absent. */
char *vehl_h5_string(vehl_h5 *f, const char *obj, const char *name);
/* The child groups of `obj`, as full paths ("/HS"), in name order: a malloc'd array of
   malloc'd strings (free with vehl_h5_free_list), their number in *n. */
char **vehl_h5_groups(vehl_h5 *f, const char *obj, size_t *n);
void vehl_h5_free_list(char **list, size_t n);
/* The names under `obj` (a group or dataset): its attributes, then (a group) its links, each in
   name order: a malloc'd list as vehl_h5_groups (names only, not paths). */
char **vehl_h5_names(vehl_h5 *f, const char *obj, size_t *n);

#endif
