/*
# vehl_io: HDF5 output with provenance

A file is opened under `path.tmp` and renamed to `path` only by `vehl_io_close(f, 1)`, so a
failed or interrupted run never leaves a partial file (paper/STYLE.md). Every solution group carries
the parameters (with units), the solver status and statistics and the source revision as
attributes; arrays are datasets.
*/
#ifndef VEHL_IO_H
#define VEHL_IO_H
#include <stddef.h>
#include "vehl_solver.h"

typedef struct vehl_file vehl_file;

/* Create `path`.tmp; `driver` names the program (stored as an attribute). NULL on error. */
vehl_file *vehl_io_create(const char *path, const char *driver);
/* commit = 1: flush and rename to path; 0: delete the temporary file. Returns a status. */
int vehl_io_close(vehl_file *f, int commit);
/* Write one solution into group `group` (created; nested with '/'). */
int vehl_io_write_solution(vehl_file *f, const char *group, const vehl_params *par,
                           const vehl_result *res);
/* A 1-D dataset `name` (with attribute "unit") in group `group`. */
int vehl_io_write_array(vehl_file *f, const char *group, const char *name, const double *v,
                        size_t n, const char *unit);
int vehl_io_write_int_array(vehl_file *f, const char *group, const char *name, const int *v,
                            size_t n);
/* Scalar / string attributes on a group ("/" for the root). */
int vehl_io_attr_double(vehl_file *f, const char *group, const char *name, double v,
                        const char *unit);
int vehl_io_attr_string(vehl_file *f, const char *group, const char *name, const char *v);
/* A sweep: arrays x, status, eps, attitude, h_min, p_max, chi_* ... in group `group`. */
int vehl_io_write_sweep(vehl_file *f, const char *group, const void *sweep, const char *x_unit);
/* The source revision: $VEHL_REVISION at run time (make sets git describe), else "unknown". */
const char *vehl_revision(void);

#endif
