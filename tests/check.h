/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# check.h: a tolerance-based test harness

Each check prints one line; `check_summary` prints the closing `N passed, N failed` line.
A value passes when `|x - ref| <= rtol |ref| + atol` (paper/STYLE.md); the tolerance and the
provenance of `ref` are printed with it.
*/
#ifndef VEHL_CHECK_H
#define VEHL_CHECK_H
#include <stdio.h>

void check_close(const char *name, double x, double ref, double rtol, double atol,
                 const char *provenance);
void check_true(const char *name, int ok, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
int check_summary(void);
int check_failed(void);

typedef void test_fn(void);
typedef struct { const char *group; test_fn *fn; } test_entry;

#endif
