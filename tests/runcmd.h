/* SPDX-License-Identifier: GPL-3.0-or-later */
/* runcmd.h: shell commands with their output captured, shared by the command-line tests
   (test_cli.c, test_badinput.c, test_dyncli.c) */
#ifndef VEHL_RUNCMD_H
#define VEHL_RUNCMD_H
#include <stddef.h>
#define RUNCMD_BUF 65536
extern char runcmd_out[RUNCMD_BUF], runcmd_err[RUNCMD_BUF]; /* the last command's stdout, stderr */
/* the vehl binary under test: $VEHL_BIN, or build/vehl */
const char *runcmd_bin(void);
/* the file `path` into buf (at most n - 1 bytes, NUL-terminated; "" if it cannot be read) */
void runcmd_slurp(const char *path, char *buf, size_t n);
/* run `cmd` with sh, stdout and stderr captured through files in `dir`; the exit code, or 128 +
   the signal that ended it */
int runcmd_sh(const char *dir, const char *cmd);
/* the same for the vehl binary with `args` */
int runcmd_vehl(const char *dir, const char *args);
#endif
