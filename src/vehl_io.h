/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_io: HDF5 output with provenance

A file is built in memory (HDF5 core driver) and written by `vehl_io_close(f, 1)` to a unique
temporary file in the target directory (`path.tmp-XXXXXX`, created by mkstemp: O_EXCL, never a
fixed name, never through a planted symbolic link), flushed to disk (fsync) and renamed to
`path`, so a failed or interrupted run never leaves a partial file (paper/STYLE.md). A failed write
(full disk ...) returns VEHL_EIO with the system's reason and removes the temporary file.

Layout (issue 17, read as-is by h5py / netCDF tools): numbers are scalar attributes (with a
`NAME_unit` string attribute) or datasets; strings are UTF-8 variable-length; every dataset has
a `unit` attribute; `theta` is an HDF5 dimension scale attached to every array over the arcs,
`x` to every array over the points of a sweep. Every solution and sweep group carries the full
parameter set (vehl_io_write_params), the solver status and statistics and the source
revision; every file has `/status_codes` (a table of the status codes of vehl_error.h with
their meanings, vehl_strerror).
*/
#ifndef VEHL_IO_H
#define VEHL_IO_H
#include <stddef.h>
#include "vehl_solver.h"

typedef struct vehl_file vehl_file;

/* Create the temporary file for `path` (in its directory); `driver` names the program (stored as
   an attribute). NULL on error, with a message naming the path and the system's reason. */
vehl_file *vehl_io_create(const char *path, const char *driver);
/* The temporary file's name (for a signal handler that must remove it). */
const char *vehl_io_tmp_path(const vehl_file *f);
/* commit = 1: write, flush and rename to path; 0: delete the temporary file. Every HDF5 object
   is closed whatever the outcome. Returns a status (VEHL_EIO with a message on failure). */
int vehl_io_close(vehl_file *f, int commit);
/* Write one solution into group `group` (created; nested with '/'): the arrays over theta, the
   quantities of vehl_quantity.h, the parameters, status and statistics. */
int vehl_io_write_solution(vehl_file *f, const char *group, const vehl_params *par,
                           const vehl_result *res);
/* The full parameter set of `par` as attributes of `group`: F, R_B, c, eta, omega_B, omega_J,
   tau, w_B, w_J, W, load angle, supply angle and convention, N, kernel, n = 1 convention,
   Couette, cavitation, mode, both materials with every Prony term, chi_J's reference point. */
int vehl_io_write_params(vehl_file *f, const char *group, const vehl_params *par);
/* A 1-D dataset `name` (with attribute "unit", "" if NULL) in group `group`. */
int vehl_io_write_array(vehl_file *f, const char *group, const char *name, const double *v,
                        size_t n, const char *unit);
int vehl_io_write_int_array(vehl_file *f, const char *group, const char *name, const int *v,
                            size_t n);
/* Scalar / string attributes on a group ("/" for the root); an existing one is replaced. */
int vehl_io_attr_double(vehl_file *f, const char *group, const char *name, double v,
                        const char *unit);
int vehl_io_attr_string(vehl_file *f, const char *group, const char *name, const char *v);
/* A sweep (vehl_sweep.h): x (dimension scale), status, every quantity of vehl_quantity.h,
   residual, iterations; the parameters: an attribute if equal at every point, else a dataset
   over x. */
int vehl_io_write_sweep(vehl_file *f, const char *group, const void *sweep, const char *x_unit);
/* The source revision: $VEHL_REVISION at run time (make sets git describe), else "unknown". */
const char *vehl_revision(void);

#endif
