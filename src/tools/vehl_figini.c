/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_figini.c: figures/figN.ini -> the operating point (vehl_config) and the [figure] entries

The file is read once into memory. Its [figure] section is parsed here (libinih) and replaced
by comment lines in a copy that goes to the command line's reader (vehl_config_read_string),
so that the reader's messages keep the file's line numbers and every other key is checked
exactly as for `vehl CONFIG.ini`.
*/
#include "vehl_figini.h"
#include <ini.h>
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FIG_MAX 32

struct vehl_figini {
  char path[512];
  size_t n;
  struct { char key[64], val[200]; int line; } e[FIG_MAX];
};

typedef struct {
  vehl_figini *f;
  const char *prog, *keys, *p; /* p: the rest of the text */
  int failed, line;
} parse_state;

/* fgets on the text, counting lines for the messages (inih passes no line number) */
static char *reader(char *str, int num, void *stream)
{
  parse_state *s = stream;
  if (!*s->p) return NULL;
  int i = 0;
  while (i < num - 1 && s->p[i]) {
    str[i] = s->p[i];
    if (s->p[i++] == '\n') break;
  }
  str[i] = '\0';
  s->p += i;
  s->line++;
  return str;
}

static int in_list(const char *keys, const char *name)
{
  size_t l = strlen(name);
  for (const char *p = keys; (p = strstr(p, name)); p += l)
    if ((p == keys || p[-1] == ' ') && (p[l] == ' ' || p[l] == '\0')) return 1;
  return 0;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
  parse_state *s = user;
  const int lineno = s->line;
  vehl_figini *f = s->f;
  if (!strcmp(section, "sweep")) {
    fprintf(stderr, "%s: %s:%d: [sweep]: a figure's sweeps are given in [figure]\n", s->prog,
            f->path, lineno);
    s->failed = 1;
    return 0;
  }
  int fig = !strcmp(section, "figure");
  if (fig && !in_list(s->keys, name)) {
    fprintf(stderr, "%s: %s:%d: unknown key '%s' in [figure] (this figure reads: %s)\n", s->prog,
            f->path, lineno, name, s->keys);
    s->failed = 1;
    return 0;
  }
  char key[64];
  snprintf(key, sizeof key, "%s.%s", section, name);
  for (size_t i = 0; i < f->n; i++)
    if (!strcmp(f->e[i].key, key)) {
      if (!fig) return 1; /* the configuration reader reports duplicates of its own keys */
      fprintf(stderr, "%s: %s:%d: duplicate key %s (first at line %d)\n", s->prog, f->path,
              lineno, key, f->e[i].line);
      s->failed = 1;
      return 0;
    }
  if (f->n >= FIG_MAX || strlen(value) >= sizeof f->e[0].val) {
    if (fig) {
      fprintf(stderr, "%s: %s:%d: %s: too many keys or too long a value\n", s->prog, f->path,
              lineno, key);
      s->failed = 1;
      return 0;
    }
    return 1;
  }
  snprintf(f->e[f->n].key, sizeof f->e[0].key, "%s", key);
  snprintf(f->e[f->n].val, sizeof f->e[0].val, "%s", value);
  f->e[f->n].line = lineno;
  f->n++;
  return 1;
}

/* the [figure] section's lines (header included) turned into comments, in place */
static void blank_figure_section(char *text)
{
  int in = 0;
  for (char *l = text; l && *l;) {
    char *nl = strchr(l, '\n');
    char *p = l;
    while (*p == ' ' || *p == '\t') p++;
    if (*p == '[') in = !strncmp(p, "[figure]", 8);
    if (in) *l = ';';
    for (char *q = l + 1; in && q < (nl ? nl : l + strlen(l)); q++) *q = ' ';
    l = nl ? nl + 1 : NULL;
  }
}

vehl_figini *vehl_figini_read(const char *prog, const char *path, const char *keys, vehl_run *run)
{
  memset(run, 0, sizeof *run);
  FILE *in = fopen(path, "rb");
  if (!in) {
    fprintf(stderr, "%s: %s: cannot open: %s\n", prog, path, strerror(errno));
    return NULL;
  }
  static char text[1 << 16];
  size_t len = fread(text, 1, sizeof text - 1, in);
  int big = !feof(in);
  fclose(in);
  if (big) { fprintf(stderr, "%s: %s: larger than 64 KiB\n", prog, path); return NULL; }
  text[len] = '\0';
  vehl_figini *f = calloc(1, sizeof *f);
  if (!f) return NULL;
  snprintf(f->path, sizeof f->path, "%s", path);
  parse_state s = {f, prog, keys, text, 0, 0};
  int st = ini_parse_stream(reader, &s, handler, &s);
  if (s.failed || st) {
    if (!s.failed) fprintf(stderr, "%s: %s:%d: syntax error\n", prog, path, st);
    free(f);
    return NULL;
  }
  /* every key the driver reads must be given: a figure has no hidden defaults */
  char want[512];
  snprintf(want, sizeof want, "%s", keys);
  for (char *sv = NULL, *k = strtok_r(want, " ", &sv); k; k = strtok_r(NULL, " ", &sv)) {
    char full[80];
    snprintf(full, sizeof full, "figure.%s", k);
    if (!vehl_figini_text(f, full)) {
      fprintf(stderr, "%s: %s: [figure] needs %s\n", prog, path, k);
      free(f);
      return NULL;
    }
  }
  blank_figure_section(text);
  vehl_config *c = vehl_config_alloc();
  if (!c || vehl_config_read_string(c, text, path) || vehl_config_resolve(c, run)) {
    fprintf(stderr, "%s: %s\n", prog, c ? vehl_config_error(c) : "out of memory");
    vehl_config_free(c);
    free(f);
    return NULL;
  }
  vehl_config_free(c);
  return f;
}

void vehl_figini_free(vehl_figini *f) { free(f); }

static int find(const vehl_figini *f, const char *key)
{
  for (size_t i = 0; i < f->n; i++)
    if (!strcmp(f->e[i].key, key)) return (int)i;
  return -1;
}

const char *vehl_figini_text(const vehl_figini *f, const char *key)
{
  int i = find(f, key);
  return i < 0 ? NULL : f->e[i].val;
}

int vehl_figini_list(const vehl_figini *f, const char *key, double *x, char (*words)[32],
                     size_t cap, size_t *n)
{
  char full[80], buf[200];
  snprintf(full, sizeof full, "figure.%s", key);
  int i = find(f, full);
  *n = 0;
  if (i < 0) { fprintf(stderr, "%s: [figure] %s missing\n", f->path, key); return 1; }
  snprintf(buf, sizeof buf, "%s", f->e[i].val);
  for (char *sv = NULL, *t = strtok_r(buf, " ,\t", &sv); t; t = strtok_r(NULL, " ,\t", &sv)) {
    if (*n >= cap) {
      fprintf(stderr, "%s:%d: %s: more than %zu values\n", f->path, f->e[i].line, full, cap);
      return 1;
    }
    if (x) {
      char *end;
      double v = strtod(t, &end);
      if (end == t || *end || !isfinite(v)) {
        fprintf(stderr, "%s:%d: %s = %s: '%s' is not a finite number\n", f->path, f->e[i].line,
                full, f->e[i].val, t);
        return 1;
      }
      x[*n] = v;
    }
    if (words) snprintf(words[*n], 32, "%s", t);
    (*n)++;
  }
  if (!*n) { fprintf(stderr, "%s:%d: %s: no value\n", f->path, f->e[i].line, full); return 1; }
  return 0;
}

int vehl_figini_num(const vehl_figini *f, const char *key, double *v)
{
  size_t n;
  double x[2];
  if (vehl_figini_list(f, key, x, NULL, 2, &n)) return 1;
  if (n != 1) {
    fprintf(stderr, "%s: [figure] %s: one number expected\n", f->path, key);
    return 1;
  }
  *v = x[0];
  return 0;
}
