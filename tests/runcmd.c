/* SPDX-License-Identifier: GPL-3.0-or-later */
/* runcmd.c: see runcmd.h */
#include "runcmd.h"
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>

char runcmd_out[RUNCMD_BUF], runcmd_err[RUNCMD_BUF];

const char *runcmd_bin(void)
{
  const char *b = getenv("VEHL_BIN");
  return b && *b ? b : "build/vehl";
}

void runcmd_slurp(const char *path, char *buf, size_t n)
{
  buf[0] = '\0';
  FILE *f = fopen(path, "rb");
  if (!f) return;
  size_t k = fread(buf, 1, n - 1, f);
  buf[k] = '\0';
  fclose(f);
}

int runcmd_sh(const char *dir, const char *cmd)
{
  char full[8192], o[300], e[300];
  snprintf(o, sizeof o, "%s/stdout", dir);
  snprintf(e, sizeof e, "%s/stderr", dir);
  snprintf(full, sizeof full, "{ %s\n} >%s 2>%s", cmd, o, e);
  int st = system(full);
  runcmd_slurp(o, runcmd_out, sizeof runcmd_out);
  runcmd_slurp(e, runcmd_err, sizeof runcmd_err);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
}

int runcmd_vehl(const char *dir, const char *args)
{
  char cmd[8192];
  snprintf(cmd, sizeof cmd, "%s %s", runcmd_bin(), args);
  return runcmd_sh(dir, cmd);
}
