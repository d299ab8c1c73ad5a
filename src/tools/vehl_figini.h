/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_figini: a figure's parameters, figures/figN.ini

Each figure driver (figures/figN.c) takes every number from its figures/figN.ini, the one place
where that figure's parameters are written. The operating point is given as for the command
line, in the sections [case], [bearing], [journal] and [solver], and read by the same reader
(vehl_config.c: its key table, units, defaults, range checks and the library's own checks).
What only the figure knows (the accuracy target, the pairings, kernels, loads or speeds that
make its curves) is in a section [figure] whose keys each driver names; any other key there is
an error. A [sweep] section is refused: the drivers run their own sweeps from [figure].

A figure's file is a prerequisite of its data (Makefile: data/figN.h5: figures/figN.ini).
*/
#ifndef VEHL_FIGINI_H
#define VEHL_FIGINI_H
#include <stddef.h>
#include "vehl_config.h"

typedef struct vehl_figini vehl_figini;

/* Read `path`: the operating point into `run` (free with vehl_run_free), the [figure] entries
   into the returned object. `keys` lists the [figure] keys the driver reads, space-separated;
   each must be given. NULL on any error, with the message (file:line, key, value, range) on
   stderr prefixed by `prog`. */
vehl_figini *vehl_figini_read(const char *prog, const char *path, const char *keys, vehl_run *run);
void vehl_figini_free(vehl_figini *f);
/* The text of an entry, "section.key" ("figure.target", "case.F"), as written; NULL if absent. */
const char *vehl_figini_text(const vehl_figini *f, const char *key);
/* [figure] `key` as one finite number (0, or non-zero with a message naming file:line). */
int vehl_figini_num(const vehl_figini *f, const char *key, double *v);
/* [figure] `key` as a list of finite numbers or words separated by spaces or commas: at most
   `cap` of them. `words` (optional) receives each token as written, up to 31 characters. */
int vehl_figini_list(const vehl_figini *f, const char *key, double *x, char (*words)[32],
                     size_t cap, size_t *n);

#endif
