/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# fuzz_config: libFuzzer harness of the configuration parser

Feeds arbitrary bytes to the INI reader (as text, as the command line reads a file) and
resolves what parses, sweeps included, exactly as `vehl` does before any solve. Nothing is
solved: the harness exercises vehl_config.c, libinih and the library's parameter checks.
The input is split at the first NUL byte: what follows is a list of `key=value` flags, one a
line, applied after the file as the command line does.

    make fuzz FUZZ_TIME=60        # clang -fsanitize=fuzzer,address,undefined
*/
#include "vehl_config.h"
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  vehl_config_study_max_points = 10000; /* one input within the time limit (vehl_config.h) */
  char *text = malloc(size + 1);
  if (!text) return 0;
  memcpy(text, data, size);
  text[size] = '\0';
  vehl_config *c = vehl_config_alloc();
  if (!c) { free(text); return 0; }
  int st = vehl_config_read_string(c, text, "fuzz");
  size_t len = strlen(text);
  if (!st && len < size) {
    /* flags: "key=value" lines after the NUL */
    char *save = NULL;
    for (char *l = strtok_r(text + len + 1, "\n", &save); l && !st; l = strtok_r(NULL, "\n", &save)) {
      char *eq = strchr(l, '=');
      if (!eq) continue;
      *eq = '\0';
      st = vehl_config_set_flag(c, l, eq + 1);
    }
  }
  vehl_run run;
  if (!vehl_config_resolve(c, &run)) {
    /* a resolved configuration must be one the library accepts at every point */
    if (vehl_params_check(&run.par)) abort();
    for (size_t i = 0; i < run.n; i++)
      if (vehl_params_check(&run.points[i])) abort();
    char dump[16384];
    vehl_config_dump(c, dump, sizeof dump);
  }
  vehl_run_free(&run);
  vehl_config_free(c);
  free(text);
  return 0;
}
