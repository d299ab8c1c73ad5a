/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_args.c: argv -> options, configuration file, flags (vehl_args.h)

Every argument is either an option (-o, -q, --check, -h, -V), a `--key=value` or `--key value`
flag (a configuration key; vehl_config.c checks the key and the value), the configuration file,
or `--`, after which the only argument allowed is the configuration file (for a name starting
with '-'). A missing value is reported as such, also when the next argument is an option
(`--tol --N=64` would otherwise take "--N=64" as the tolerance).
*/
#include "vehl_args.h"
#include <errno.h>
#include "vehl_config.h"
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int bad(vehl_args *a, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int bad(vehl_args *a, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(a->err, sizeof a->err, fmt, ap);
  va_end(ap);
  return -1;
}

/* an argument shown in a message: at most 80 characters, control characters as '?' */
static const char *shown(const char *s, char *buf, size_t n)
{
  size_t i = 0;
  for (; s[i] && i + 4 < n && i < 80; i++)
    buf[i] = (unsigned char)s[i] < 0x20 || s[i] == 0x7f ? '?' : s[i];
  if (s[i]) { memcpy(buf + i, "...", 3); i += 3; }
  buf[i] = '\0';
  return buf;
}

static int set_config(vehl_args *a, const char *arg)
{
  char b1[100], b2[100];
  if (a->config)
    return bad(a, "more than one configuration file (%s and %s)", shown(a->config, b1, sizeof b1),
               shown(arg, b2, sizeof b2));
  if (!*arg) return bad(a, "the configuration file name is empty");
  a->config = arg;
  return 0;
}

int vehl_args_parse(vehl_args *a, int argc, char **argv)
{
  memset(a, 0, sizeof *a);
  size_t n = argc > 0 ? (size_t)argc : 1;
  a->key = calloc(n, sizeof *a->key);
  a->val = calloc(n, sizeof *a->val);
  a->owned = calloc(n, sizeof *a->owned);
  if (!a->key || !a->val || !a->owned) { snprintf(a->err, sizeof a->err, "out of memory"); return -2; }
  char b1[100];
  for (int i = 1; i < argc; i++) {
    const char *s = argv[i];
    if (!s) break;
    if (!strcmp(s, "-h") || !strcmp(s, "--help")) { a->help = 1; return 0; }
    if (!strcmp(s, "-V") || !strcmp(s, "--version")) { a->version = 1; return 0; }
    if (!strcmp(s, "-q") || !strcmp(s, "--quiet")) { a->quiet = 1; continue; }
    if (!strcmp(s, "-v") || !strcmp(s, "--verbose")) { a->verbose = 1; continue; }
    if (!strcmp(s, "--check")) { a->check_only = 1; continue; }
    if (!strcmp(s, "--resume")) { a->resume = 1; continue; }
    if (!strncmp(s, "--max-paths=", 12)) {
      char *e;
      errno = 0;
      long v = strtol(s + 12, &e, 10);
      if (e == s + 12 || *e || errno || v < 1)
        return bad(a, "%s: --max-paths must be a positive integer", shown(s, b1, sizeof b1));
      a->max_paths = v;
      continue;
    }
    if (!strcmp(s, "--")) { /* end of options: at most the configuration file follows */
      if (i + 1 < argc && set_config(a, argv[i + 1])) return -1;
      if (i + 2 < argc)
        return bad(a, "only the configuration file may follow '--' (got %s)",
                   shown(argv[i + 2], b1, sizeof b1));
      break;
    }
    if (!strcmp(s, "-o") || !strcmp(s, "--output") || !strncmp(s, "--output=", 9)) {
      const char *v = s[1] == 'o' || s[8] == '\0' ? (i + 1 < argc ? argv[++i] : NULL) : s + 9;
      if (!v) return bad(a, "%s needs a file name", s);
      if (a->output) return bad(a, "%s: the output is given twice", s);
      if (!*v) return bad(a, "output = '': empty file name");
      a->output = v;
      continue;
    }
    if (!strcmp(s, "--coefficients") || !strncmp(s, "--coefficients=", 15)) {
      const char *v = s[14] == '=' ? s + 15 : (i + 1 < argc ? argv[++i] : NULL);
      if (!v) return bad(a, "%s needs a file name", s);
      if (a->coefficients) return bad(a, "%s: the coefficients file is given twice", s);
      if (!*v) return bad(a, "coefficients = '': empty file name");
      a->coefficients = v;
      continue;
    }
    if (!strcmp(s, "-")) return bad(a, "'-': the configuration cannot be read from standard input "
                                    "(give a file name)");
    if (!strncmp(s, "--", 2)) {
      const char *eq = strchr(s + 2, '=');
      if (eq == s + 2) return bad(a, "%s: a flag needs a key before '='", shown(s, b1, sizeof b1));
      if (eq) {
        a->owned[a->nflags] = strndup(s + 2, (size_t)(eq - s - 2));
        if (!a->owned[a->nflags]) { snprintf(a->err, sizeof a->err, "out of memory"); return -2; }
        a->key[a->nflags] = a->owned[a->nflags];
        a->val[a->nflags++] = eq + 1;
        continue;
      }
      if (!vehl_config_is_key(s + 2))
        return bad(a, "unknown option %s", shown(s, b1, sizeof b1));
      if (i + 1 >= argc) return bad(a, "%s needs a value", s);
      const char *v = argv[i + 1];
      if (!strncmp(v, "--", 2) || !strcmp(v, "-o") || !strcmp(v, "-q"))
        return bad(a, "%s needs a value (the next argument is the option %s)", s,
                   shown(v, b1, sizeof b1));
      a->key[a->nflags] = s + 2;
      a->val[a->nflags++] = v;
      i++;
      continue;
    }
    if (s[0] == '-') return bad(a, "unknown option %s", shown(s, b1, sizeof b1));
    if (set_config(a, s)) return -1;
  }
  return 0;
}

void vehl_args_free(vehl_args *a)
{
  if (!a) return;
  if (a->owned)
    for (size_t k = 0; k < a->nflags; k++) free(a->owned[k]);
  free(a->owned);
  free(a->key);
  free(a->val);
  a->owned = NULL;
  a->key = a->val = NULL;
  a->nflags = 0;
}
