/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_examples.c: the Python example examples/read_fig3.py re-plots Fig. 3 from data/fig3.h5

Runs where a Python 3 with h5py and matplotlib is found (Debian's /usr/bin/python3 first, then
`python3` on PATH) and data/fig3.h5 exists (`make figures` makes it); otherwise it says why and
skips. The PNG must exist, carry the PNG signature, have the size the script asks for
(6.4 x 8 in at 100 dpi = 640 x 800 pixels, read from its IHDR chunk) and hold more than a blank
page's bytes (a blank 640 x 800 matplotlib PNG is 3.9 kB; the plot is about 95 kB).
*/
#define _POSIX_C_SOURCE 200809L
#include "check.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *python_with_h5py(void)
{
  static const char *cand[] = {"/usr/bin/python3", "python3"};
  for (size_t i = 0; i < sizeof cand / sizeof cand[0]; i++) {
    char cmd[256];
    snprintf(cmd, sizeof cmd, "%s -c 'import h5py, matplotlib' >/dev/null 2>&1", cand[i]);
    if (system(cmd) == 0) return cand[i];
  }
  return NULL;
}

void test_examples(void)
{
  const char *py = python_with_h5py();
  if (!py) { printf("skip examples: no python3 with h5py and matplotlib (python3-h5py, python3-matplotlib)\n"); return; }
  if (access("data/fig3.h5", R_OK) != 0) { printf("skip examples: data/fig3.h5 missing (make figures)\n"); return; }
  char png[256], cmd[1024];
  snprintf(png, sizeof png, "%s/vehl-read-fig3-%ld.png", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (long)getpid());
  remove(png);
  snprintf(cmd, sizeof cmd, "%s examples/read_fig3.py data/fig3.h5 %s >/dev/null", py, png);
  int st = system(cmd);
  check_true("examples: read_fig3.py exits 0", st == 0, "%s: status %d", py, st);
  FILE *f = fopen(png, "rb");
  unsigned char b[24] = {0};
  long size = 0;
  if (f) {
    size_t k = fread(b, 1, sizeof b, f);
    (void)k;
    fseek(f, 0, SEEK_END);
    size = ftell(f);
    fclose(f);
  }
  check_true("examples: PNG written", f != NULL, "%s", png);
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  check_true("examples: PNG signature", memcmp(b, sig, 8) == 0 && memcmp(b + 12, "IHDR", 4) == 0,
             "first bytes of %s", png);
  long w = ((long)b[16] << 24) | (b[17] << 16) | (b[18] << 8) | b[19];
  long h = ((long)b[20] << 24) | (b[21] << 16) | (b[22] << 8) | b[23];
  check_true("examples: PNG 640 x 800 (6.4 x 8 in at 100 dpi)", w == 640 && h == 800, "%ld x %ld", w, h);
  check_true("examples: PNG not blank (> 20 kB; blank 3.9 kB)", size > 20000, "%ld bytes", size);
  remove(png);
}
