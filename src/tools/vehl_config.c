/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_config.c: INI file and flags -> checked vehl_params (one per sweep point)

The key table below is the single description of the configuration: the parser rejects keys
that are not in it, `--help` prints it (unit, default, valid range), and the resolver reads it.
Values stay text until resolution so that a flag can replace a file entry and a sweep can
replace one key per point and re-resolve the whole configuration: a swept `F` or `w_J` then
means exactly what it means in the file (W = F E_ref R_B, omega = w / tau), point by point.
*/
#include "vehl_config.h"
#include "vehl_dynamics.h"
#include <ini.h>
#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

enum { T_NUM, T_INT, T_ENUM, T_LIST, T_KEY };

typedef struct {
  const char *name;
  int type;
  const char *unit;   /* "-" dimensionless */
  const char *def;    /* default, as text */
  const char *range;  /* valid range (or choices), as text */
  const char *help;
} keydef;

static const keydef case_keys[] = {
  {"R_B", T_NUM, "m", "0.1", "> 0", "bearing radius"},
  {"c", T_NUM, "m", "5e-4", "0 < c <= 0.05 R_B", "radial clearance R_B - R_J"},
  {"eta", T_NUM, "Pa s", "1e-3", "> 0", "lubricant viscosity (isoviscous)"},
  {"tau", T_NUM, "s", "1", "> 0", "time scale of the dimensionless speeds w = omega tau"},
  {"omega_B", T_NUM, "rad/s", "w_B / tau", "finite", "bearing speed, counter-clockwise > 0"},
  {"omega_J", T_NUM, "rad/s", "w_J / tau", "finite", "journal speed, counter-clockwise > 0"},
  {"w_B", T_NUM, "-", "0.2", "finite", "dimensionless bearing speed omega_B tau"},
  {"w_J", T_NUM, "-", "-0.4", "finite", "dimensionless journal speed omega_J tau"},
  {"W", T_NUM, "N/m", "F E_ref R_B", "> 0", "load per unit length"},
  {"F", T_NUM, "-", "2.2e-3", "> 0", "dimensionless load W / (E_ref R_B)"},
  {"E_ref", T_NUM, "Pa", "E0 of the softer body", "> 0", "reference modulus of F"},
  {"load_angle", T_NUM, "deg", "-90", "|value| <= 1e6", "direction of the load on the journal"},
  {"theta_supply", T_NUM, "deg", "opposite", "|value| <= 1e6 or 'opposite'",
   "supply groove (p = 0); default opposite the load"},
  {"N", T_INT, "-", "1024", "[32, 1048576]", "number of equal arcs (elements)"},
  {"kernel", T_ENUM, "-", "ring", "ring | half-plane", "bearing compliance kernel"},
  {"n1", T_ENUM, "-", "paper", "paper | physical", "convention of the n = 1 term"},
  {"housing_radius", T_NUM, "m", "2 R_B", "> R_B", "bearing outer radius (n1 = physical)"},
  {"couette", T_ENUM, "-", "360", "360 | film", "Couette shear over 360 deg or the film only"},
  {"cavitation", T_ENUM, "-", "reynolds", "reynolds | none | jfo",
   "cavitation model (jfo: mass-conserving, with the [supply] groove)"},
  {"mode", T_ENUM, "-", "ehl", "ehl | dry", "lubricated or dry contact"},
  /* issue 18: the package picks the model (vehl_model.h); a single solve only */
  {"accuracy", T_NUM, "-", "off", "(0, 0.5]",
   "relative target of the reported quantities: the package picks N, tolerance, model"},
  {"accuracy_eps", T_NUM, "-", "accuracy", "(0, 0.5]", "target of eps (with accuracy)"},
  {"accuracy_h_min", T_NUM, "-", "accuracy", "(0, 0.5]", "target of h_min (with accuracy)"},
  {"accuracy_p_max", T_NUM, "-", "accuracy", "(0, 0.5]", "target of p_max (with accuracy)"},
  {"accuracy_chi_B", T_NUM, "-", "accuracy", "(0, 0.5]", "target of chi_B (with accuracy)"},
  {"accuracy_chi_J", T_NUM, "-", "accuracy", "(0, 0.5]", "target of chi_J (with accuracy)"},
  {"accuracy_chi_vB", T_NUM, "-", "accuracy", "(0, 0.5]", "target of chi_vB (with accuracy)"},
  {"accuracy_chi_vJ", T_NUM, "-", "accuracy", "(0, 0.5]", "target of chi_vJ (with accuracy)"},
  {0, 0, 0, 0, 0, 0}};

/* [supply]: the supply groove (issue 14); width and pressure need cavitation = jfo */
static const keydef supply_keys[] = {
  {"angle", T_NUM, "deg", "opposite", "finite or 'opposite'",
   "groove centre (same as case.theta_supply); default opposite the load"},
  {"width", T_NUM, "deg", "0", "[0, 360), 0: one arc", "angular width of the flooded groove"},
  {"pressure", T_NUM, "Pa", "0", ">= 0", "supply pressure (gauge) on the groove"},
  {0, 0, 0, 0, 0, 0}};

static const keydef solver_keys[] = {
  {"tol", T_NUM, "-", "1e-10", "(0, 1e-6]", "tolerance on the scaled residual"},
  {"max_iter", T_INT, "-", "60", "[1, 100000]", "Newton iterations per continuation step"},
  {"max_steps", T_INT, "-", "200", "[1, 100000]", "continuation steps"},
  {"h_min_valid", T_NUM, "-", "1e-3", "[0, 1)", "minimum film / c of the lubrication model"},
  {"e_max_valid", T_NUM, "-", "0.05", "(0, 1)", "maximum eccentricity / R_B of the model"},
  {0, 0, 0, 0, 0, 0}};

static const keydef sweep_keys[] = {
  {"parameter", T_KEY, "-", "", "a number key of [case], [bearing], [journal] (not N)",
   "the swept key, e.g. w_J, F, bearing.E_inf"},
  {"values", T_LIST, "unit of the key", "", "finite numbers", "the points, or from/to/points"},
  {"from", T_NUM, "unit of the key", "", "finite", "first point of a range"},
  {"to", T_NUM, "unit of the key", "", "finite", "last point of a range"},
  {"points", T_INT, "-", "", "[2, 1000]", "number of points of a range"},
  {"spacing", T_ENUM, "-", "lin", "lin | log", "spacing of a range (log: same sign, != 0)"},
  {"method", T_ENUM, "-", "continuation", "continuation | arclength",
   "points warm-started in turn, or the whole curve from `from` to `to` through its folds "
   "(F, W, w_J, w_B, omega_J, omega_B)"},
  {0, 0, 0, 0, 0, 0}};

/* [dynamics]: the dynamic coefficients of the single solve (vehl_dynamics.h; paper/MODEL.md s. 8) */
static const keydef dynamics_keys[] = {
  {"frequencies", T_LIST, "rad/s", "synchronous",
   "synchronous | x1, x2, ... | from : to : points [lin|log]; finite, at most 10000 of them",
   "perturbation (whirl) frequencies Omega; synchronous: Omega = omega_J; a non-zero Omega so "
   "small, or so large, that Omega C is below 1e-8 of |Z| is refused (0 gives the limit C(0))"},
  {"rotor_mass", T_NUM, "kg/m", "", "> 0",
   "rotor mass per unit length: Lund's stability threshold speed"},
  {"threshold", T_ENUM, "-", "resolved", "resolved | scaled",
   "with rotor_mass, the threshold speed: resolved, the journal speed at which the threshold mass "
   "equals rotor_mass, each speed's steady state solved (load and omega_B held; seconds); scaled, "
   "Lund's sqrt(K_eq/m)/gamma at this state only (the coefficients assumed unchanged)"},
  {"whirl_max", T_NUM, "rad/s", "2 max(|omega_J|, |omega_B|, nu(0))", "> 0, <= 1e6",
   "upper end of the search for Lund's whirl frequency (doubled up to 4 times while the whirl "
   "is above it)"},
  {"rtol", T_NUM, "-", "1e-11", "[1e-12, 1e-3]",
   "relative residual at which each GMRES solve stops (N >= 128; smaller grids: exact LU); the "
   "coefficients' solve error: Z within about 1 rtol of max |Z|, C 1.5 rtol of max |C| (below "
   "4 omega_eff each solve is held tighter, to rtol |Omega| / (4 omega_eff), for that)"},
  {"error_estimate", T_ENUM, "-", "halving", "halving | none",
   "the coefficients' discretisation error: halving, the state and coefficients solved again on "
   "N/2 arcs (N >= 64) and |Z(N) - Z(N/2)| / max |Z| given per frequency for K and C, with a "
   "warning above 10 %; none: not estimated"},
  {0, 0, 0, 0, 0, 0}};

/* [study]: any number key of [case], [bearing], [journal] (vehl_config_study.c) */
static const keydef study_keys[] = {
  {"<key>", T_LIST, "unit of the key", "", "x1, x2, ... | from : to : points [lin|log]",
   "a swept key (e.g. F, w_J, bearing.E_inf); the first listed varies fastest (the path)"},
  {0, 0, 0, 0, 0, 0}};

static const keydef mat_keys[] = {
  {"material", T_ENUM, "-", "bearing: viscoelastic, journal: rigid",
   "rigid | elastic | viscoelastic", "constitutive model"},
  {"E", T_NUM, "Pa", "1e6", "> 0", "Young's modulus (elastic)"},
  {"E_inf", T_NUM, "Pa", "1e8", "> 0, >= E0", "glassy modulus (viscoelastic)"},
  {"E0", T_NUM, "Pa", "1e6", "> 0, <= E_inf", "rubbery modulus of a one-term solid"},
  {"tau", T_NUM, "s", "1", "> 0", "retardation time of a one-term solid"},
  {"C_k", T_NUM, "1/Pa", "", ">= 0, k = 1..32", "creep coefficient of term k (Eq. 3)"},
  {"tau_k", T_NUM, "s", "", "> 0, k = 1..32", "retardation time of term k (Eq. 3)"},
  {"nu", T_NUM, "-", "0.5", "[0, 0.5]", "Poisson's ratio (plane strain)"},
  {"history", T_ENUM, "-", "exact", "exact | truncated", "periodic history or one revolution"},
  /* [bearing] only (issue 15): the soft body as a liner bonded in a rigid housing */
  {"liner_thickness", T_NUM, "m", "0 (holed space)", "0 or [1e-3 R_B, 100 R_B]",
   "[bearing] only: liner bonded in a rigid housing of radius R_B + t"},
  {0, 0, 0, 0, 0, 0}};

enum { SRC_FILE = 1, SRC_FLAG = 2, SRC_SWEEP = 3 };
#define VAL_MAX 200
#define ANGLE_MAX_DEG 1e6
#define MAX_ENTRIES 256

typedef struct {
  char key[48];        /* section.name */
  char val[VAL_MAX];
  char where[96];      /* "file:line" or "command line" */
  int src;
  int seq;             /* order of first appearance ([study] axes keep the file's order) */
} entry;

struct vehl_config {
  entry e[MAX_ENTRIES];
  size_t n;
  char err[1024];
  /* while reading a file */
  const char *fname;
  int line;
  int failed;
  int seq_next;
};

/* ---------------------------------------------------------------- messages */

static int fail(const vehl_config *cc, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int fail(const vehl_config *cc, const char *fmt, ...)
{
  vehl_config *c = (vehl_config *)cc; /* the message buffer is the only mutable state */
  if (c->err[0]) return VEHL_EINVAL;  /* keep the first error */
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(c->err, sizeof c->err, fmt, ap);
  va_end(ap);
  return VEHL_EINVAL;
}

const char *vehl_config_error(const vehl_config *c) { return c ? c->err : ""; }

vehl_config *vehl_config_alloc(void) { return calloc(1, sizeof(vehl_config)); }
void vehl_config_free(vehl_config *c) { free(c); }

/* ---------------------------------------------------------------- key table */

static const keydef *section_keys(const char *sec)
{
  if (!strcmp(sec, "case")) return case_keys;
  if (!strcmp(sec, "solver")) return solver_keys;
  if (!strcmp(sec, "sweep")) return sweep_keys;
  if (!strcmp(sec, "bearing") || !strcmp(sec, "journal")) return mat_keys;
  if (!strcmp(sec, "study")) return study_keys;
  if (!strcmp(sec, "supply")) return supply_keys;
  if (!strcmp(sec, "dynamics")) return dynamics_keys;
  return NULL;
}

/* Prony keys C_k, tau_k with k = 1..VEHL_MAX_PRONY written without leading zeros */
static int prony_index(const char *name, const char *stem)
{
  size_t l = strlen(stem);
  if (strncmp(name, stem, l) || name[l] != '_') return 0;
  const char *d = name + l + 1;
  if (!*d || *d == '0' || strlen(d) > 2) return 0;
  for (const char *q = d; *q; q++) if (!isdigit((unsigned char)*q)) return 0;
  int k = atoi(d);
  return k >= 1 && k <= VEHL_MAX_PRONY ? k : 0;
}

static int split_key(const char *key, char *sec, size_t ns, char *name, size_t nn);
static const keydef *find_def(const char *sec, const char *name)
{
  const keydef *t = section_keys(sec);
  if (!t) return NULL;
  if (t == study_keys) { /* a swept key: a number key of [case], [bearing], [journal] */
    char s2[32], n2[48];
    if (strchr(name, '.') ? !split_key(name, s2, sizeof s2, n2, sizeof n2)
                          : !find_def("case", name)) return NULL;
    if (!strchr(name, '.')) snprintf(s2, sizeof s2, "case"), snprintf(n2, sizeof n2, "%s", name);
    const keydef *d = find_def(s2, n2);
    if (!d || d->type != T_NUM || !strcmp(s2, "solver") || !strcmp(s2, "sweep")) return NULL;
    return study_keys;
  }
  for (; t->name; t++)
    if (!strcmp(t->name, name) && strcmp(t->name, "C_k") && strcmp(t->name, "tau_k")) return t;
  if (section_keys(sec) == mat_keys) {
    if (prony_index(name, "C")) return &mat_keys[5];
    if (prony_index(name, "tau")) return &mat_keys[6];
  }
  return NULL;
}

/* split "section.name" (or a bare name of [case], [solver], [sweep]) */
static int split_key(const char *key, char *sec, size_t ns, char *name, size_t nn)
{
  const char *dot = strchr(key, '.');
  if (dot) {
    if ((size_t)(dot - key) >= ns || strlen(dot + 1) >= nn) return 0;
    memcpy(sec, key, (size_t)(dot - key));
    sec[dot - key] = '\0';
    strcpy(name, dot + 1);
    return find_def(sec, name) != NULL;
  }
  if (strlen(key) >= nn) return 0;
  strcpy(name, key);
  static const char *bare[] = {"case", "solver", "sweep", "dynamics"};
  for (int i = 0; i < 4; i++)
    if (find_def(bare[i], name)) { snprintf(sec, ns, "%s", bare[i]); return 1; }
  return 0;
}

int vehl_config_is_key(const char *key)
{
  char s[32], n[48];
  return key && split_key(key, s, sizeof s, n, sizeof n);
}

static entry *lookup(const vehl_config *c, const char *key)
{
  for (size_t i = 0; i < c->n; i++)
    if (!strcmp(c->e[i].key, key)) return (entry *)&c->e[i];
  return NULL;
}

static void remove_entry(vehl_config *c, const char *key)
{
  entry *e = lookup(c, key);
  if (!e) return;
  *e = c->e[--c->n];
}

/* keys that give the same quantity: a later source replaces all of them */
static const char *partner(const char *key)
{
  static const char *pairs[][2] = {{"case.omega_B", "case.w_B"}, {"case.omega_J", "case.w_J"},
                                   {"case.W", "case.F"}};
  for (size_t i = 0; i < sizeof pairs / sizeof *pairs; i++) {
    if (!strcmp(key, pairs[i][0])) return pairs[i][1];
    if (!strcmp(key, pairs[i][1])) return pairs[i][0];
  }
  return NULL;
}

static int put(vehl_config *c, const char *sec, const char *name, const char *val, int src,
               const char *where)
{
  char key[48];
  if (!*sec) sec = "case"; /* keys before any section belong to [case] */
  if (!section_keys(sec))
    return fail(c, "%s: unknown section [%s] (sections: case, bearing, journal, solver, sweep, "
                "study, supply, dynamics)",
                where, sec);
  if (!find_def(sec, name) && !strcmp(sec, "study"))
    return fail(c, "%s: [study] %s: not a number key of [case], [bearing] or [journal] (a swept "
                "key, e.g. F, w_J, bearing.E_inf; see vehl --help)", where, name);
  if (!find_def(sec, name)) {
    /* the commonest slip is the case of a letter (R_b, e_inf): name the key meant */
    const char *near = NULL;
    for (const keydef *t = section_keys(sec); t->name; t++)
      if (!strcasecmp(t->name, name)) near = t->name;
    return fail(c, "%s: unknown key '%s' in [%s]%s%s%s (see vehl --help)", where, name, sec,
                near ? "; did you mean '" : "", near ? near : "", near ? "'?" : "");
  }
  snprintf(key, sizeof key, "%s.%s", sec, name);
  if (!*val) return fail(c, "%s: %s has no value", where, key);
  if (strlen(val) >= VAL_MAX)
    return fail(c, "%s: %s: value longer than %d characters", where, key, VAL_MAX - 1);
  entry *e = lookup(c, key);
  if (e && e->src == src)
    return fail(c, "%s: duplicate key %s (first given at %s%s)", where, key, e->where,
                src == SRC_FILE ? "; an indented line continues the previous value" : "");
  if (src == SRC_FILE) {
    const char *p = partner(key);
    entry *q = p ? lookup(c, p) : NULL;
    if (q && q->src == SRC_FILE)
      return fail(c, "%s: %s conflicts with %s (%s): give one of them", where, key, p, q->where);
  } else {
    const char *p = partner(key);
    entry *q = p ? lookup(c, p) : NULL;
    if (q && q->src == src)
      return fail(c, "%s: %s conflicts with %s, also given there: give one of them", where, key, p);
    if (p) remove_entry(c, p);
    e = lookup(c, key);
  }
  if (!e) {
    if (c->n >= MAX_ENTRIES) return fail(c, "%s: too many keys (at most %d)", where, MAX_ENTRIES);
    e = &c->e[c->n++];
    e->seq = c->seq_next++;
  }
  snprintf(e->key, sizeof e->key, "%s", key);
  snprintf(e->val, sizeof e->val, "%s", val);
  snprintf(e->where, sizeof e->where, "%s", where);
  e->src = src;
  return VEHL_SUCCESS;
}

/* ---------------------------------------------------------------- reading */

typedef struct { const char *p; vehl_config *c; } reader_state;

/* fgets on a string; counts lines so that the handler can name them (inih passes none) */
static char *reader(char *str, int num, void *stream)
{
  reader_state *r = stream;
  if (!*r->p) return NULL;
  int i = 0;
  while (i < num - 1 && r->p[i]) {
    str[i] = r->p[i];
    if (r->p[i++] == '\n') break;
  }
  str[i] = '\0';
  r->p += i;
  r->c->line++;
  return str;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
  vehl_config *c = user;
  char where[96];
  snprintf(where, sizeof where, "%.80s:%d", c->fname, c->line);
  if (put(c, section, name, value, SRC_FILE, where)) { c->failed = 1; return 0; }
  return 1;
}

#define LINE_MAX_CHARS 190 /* inih's line buffer is 200 bytes with the line end */

int vehl_config_read_string(vehl_config *c, const char *text, const char *name)
{
  if (!c || !text) return VEHL_EINVAL;
  c->fname = name ? name : "config";
  c->line = 0;
  c->failed = 0;
  /* lines inih would cut silently in two */
  int ln = 1;
  for (const char *p = text; *p; ln++) {
    const char *q = strchr(p, '\n');
    size_t len = q ? (size_t)(q - p) : strlen(p);
    if (len > LINE_MAX_CHARS)
      return fail(c, "%s:%d: line longer than %d characters", c->fname, ln, LINE_MAX_CHARS);
    if (!q) break;
    p = q + 1;
  }
  reader_state r = {text, c};
  int st = ini_parse_stream(reader, &r, handler, c);
  if (c->failed) return VEHL_EINVAL;
  if (st > 0)
    return fail(c, "%s:%d: syntax error: expected [section], key = value or a comment", c->fname,
                st);
  if (st < 0) return fail(c, "%s: cannot parse (status %d)", c->fname, st);
  return VEHL_SUCCESS;
}

int vehl_config_read_file(vehl_config *c, const char *path)
{
  if (!c || !path) return VEHL_EINVAL;
  FILE *f = fopen(path, "rb");
  if (!f) return fail(c, "config = %s: cannot open: %s", path, strerror(errno));
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  int st = VEHL_SUCCESS;
  while (buf) {
    size_t k = fread(buf + n, 1, cap - n - 1, f);
    n += k;
    if (ferror(f)) { st = fail(c, "config = %s: cannot read: %s", path, strerror(errno)); break; }
    if (k == 0) break;
    if (n + 1 >= cap) {
      if (cap > (1u << 20)) { st = fail(c, "config = %s: larger than 1 MiB", path); break; }
      char *b = realloc(buf, 2 * cap);
      if (!b) { free(buf); buf = NULL; break; }
      buf = b;
      cap *= 2;
    }
  }
  fclose(f);
  if (!buf) return fail(c, "config = %s: out of memory", path);
  buf[n] = '\0';
  if (!st && memchr(buf, '\0', n))
    st = fail(c, "config = %s: contains a NUL byte (not a text file)", path);
  if (!st) st = vehl_config_read_string(c, buf, path);
  free(buf);
  return st;
}

int vehl_config_set_flag(vehl_config *c, const char *key, const char *value)
{
  char sec[32], name[48], where[96];
  snprintf(where, sizeof where, "--%.40s", key ? key : "");
  if (!key || !split_key(key, sec, sizeof sec, name, sizeof name))
    return fail(c, "%s: unknown option or key (see vehl --help)", where);
  return put(c, sec, name, value ? value : "", SRC_FLAG, "command line");
}

/* ---------------------------------------------------------------- values */

static int get_num(const vehl_config *c, const char *key, double def, double *out, int *given)
{
  entry *e = lookup(c, key);
  if (given) *given = e != NULL;
  if (!e) { *out = def; return 0; }
  char *end;
  errno = 0;
  double v = strtod(e->val, &end);
  if (end == e->val || *end)
    return fail(c, "%s: %s = %s: not a number", e->where, key, e->val);
  if (!isfinite(v)) return fail(c, "%s: %s = %s: must be finite", e->where, key, e->val);
  if (errno == ERANGE && fabs(v) < DBL_MIN) /* strtod rounded it to 0 or a subnormal */
    return fail(c, "%s: %s = %s: too small in magnitude (below %g, it would be taken as %g)",
                e->where, key, e->val, DBL_MIN, v);
  *out = v;
  return 0;
}

static int get_int(const vehl_config *c, const char *key, long lo, long hi, long def, long *out)
{
  entry *e = lookup(c, key);
  if (!e) { *out = def; return 0; }
  const char *s = e->val;
  if (*s == '+') s++;
  if (!*s) return fail(c, "%s: %s = %s: not an integer", e->where, key, e->val);
  for (const char *q = s; *q; q++)
    if (!isdigit((unsigned char)*q))
      return fail(c, "%s: %s = %s: not an integer in [%ld, %ld]", e->where, key, e->val, lo, hi);
  errno = 0;
  long v = strtol(s, NULL, 10);
  if (errno || v < lo || v > hi)
    return fail(c, "%s: %s = %s: must lie in [%ld, %ld]", e->where, key, e->val, lo, hi);
  *out = v;
  return 0;
}

/* index of the value in "a|b|c" choices, or an error naming them */
static int get_enum(const vehl_config *c, const char *key, const char *const *choices, int def,
                    int *out)
{
  entry *e = lookup(c, key);
  if (!e) { *out = def; return 0; }
  char list[128] = "";
  for (int i = 0; choices[i]; i++) {
    if (!strcmp(e->val, choices[i])) { *out = i; return 0; }
    size_t l = strlen(list);
    snprintf(list + l, sizeof list - l, "%s%s", i ? " | " : "", choices[i]);
  }
  return fail(c, "%s: %s = %s: must be one of %s", e->where, key, e->val, list);
}

static const char *where_of(const vehl_config *c, const char *key)
{
  entry *e = lookup(c, key);
  return e ? e->where : "default";
}

/* range checks with the key, the value and the range in the message */
/* v with the fewest significant digits (from 6) that read back as v: a refusal names the value
   given, not a rounding of it (theta_supply = 1000001 was printed as 1e+06 against the range
   [-1e6, 1e6]) */
static const char *exact_g(double v, char *buf, size_t n)
{
  for (int p = 6; p <= 17; p++) {
    snprintf(buf, n, "%.*g", p, v);
    if (strtod(buf, NULL) == v) break;
  }
  return buf;
}

#define NEED(cond, key, v, range)                                                          \
  do {                                                                                     \
    char nb_[32];                                                                          \
    if (!(cond))                                                                           \
      return fail(c, "%s: %s = %s: must be %s", where_of(c, key), key,                     \
                  exact_g((v), nb_, sizeof nb_), range);                                   \
  } while (0)

static int material(const vehl_config *c, const char *body, vehl_material *m)
{
  char k[64];
  static const char *kinds[] = {"rigid", "elastic", "viscoelastic", 0};
  int kind;
  snprintf(k, sizeof k, "%s.material", body);
  if (get_enum(c, k, kinds, !strcmp(body, "bearing") ? 2 : 0, &kind)) return VEHL_EINVAL;
  /* keys that do not apply to this material are mistakes, not silently ignored */
  const char *allowed[3] = {"", " E nu ", " E_inf E0 tau nu history C_ tau_ "};
  size_t pre = strlen(body) + 1;
  for (size_t i = 0; i < c->n; i++) {
    const entry *e = &c->e[i];
    if (strncmp(e->key, body, pre - 1) || e->key[pre - 1] != '.') continue;
    const char *name = e->key + pre;
    if (!strcmp(name, "material")) continue;
    if (!strcmp(name, "liner_thickness")) { /* issue 15: [bearing] only, any material */
      if (strcmp(body, "bearing"))
        return fail(c, "%s: %s: a liner is the bearing's ([bearing] liner_thickness)", e->where,
                    e->key);
      continue;
    }
    char pat[64];
    int ok;
    if (prony_index(name, "C")) ok = kind == 2;
    else if (prony_index(name, "tau")) ok = kind == 2;
    else { snprintf(pat, sizeof pat, " %s ", name); ok = strstr(allowed[kind], pat) != NULL; }
    if (!ok)
      return fail(c, "%s: %s = %s: does not apply to %s %s body (material = %s)", e->where,
                  e->key, e->val, kind == 1 ? "an" : "a", kinds[kind], kinds[kind]);
  }
  double nu, E, Einf, E0, tau;
  snprintf(k, sizeof k, "%s.nu", body);
  if (get_num(c, k, 0.5, &nu, NULL)) return VEHL_EINVAL;
  NEED(nu >= 0 && nu <= 0.5, k, nu, "in [0, 0.5]");
  if (kind == 0) { *m = vehl_material_rigid(); return 0; }
  if (kind == 1) {
    snprintf(k, sizeof k, "%s.E", body);
    if (get_num(c, k, 1e6, &E, NULL)) return VEHL_EINVAL;
    NEED(E > 0, k, E, "> 0");
    *m = vehl_material_elastic(E, nu);
    return vehl_material_check(m, body) ? fail(c, "%s", vehl_last_error()) : 0;
  }
  snprintf(k, sizeof k, "%s.E_inf", body);
  if (get_num(c, k, 1e8, &Einf, NULL)) return VEHL_EINVAL;
  NEED(Einf > 0, k, Einf, "> 0");
  /* Prony terms C_k, tau_k: consecutive k from 1, both of each pair */
  size_t nt = 0;
  double C[VEHL_MAX_PRONY], T[VEHL_MAX_PRONY];
  for (int i = 1; i <= VEHL_MAX_PRONY; i++) {
    char kc[64], kt[64];
    snprintf(kc, sizeof kc, "%s.C_%d", body, i);
    snprintf(kt, sizeof kt, "%s.tau_%d", body, i);
    int gc, gt;
    if (get_num(c, kc, 0, &C[i - 1], &gc) || get_num(c, kt, 0, &T[i - 1], &gt)) return VEHL_EINVAL;
    if (gc != gt)
      return fail(c, "%s: %s is given without %s: each Prony term needs both", where_of(c, gc ? kc : kt),
                  gc ? kc : kt, gc ? kt : kc);
    if (!gc) continue;
    if ((size_t)i != nt + 1)
      return fail(c, "%s: %s: Prony terms must be numbered 1, 2, ... without gaps (term %zu is "
                  "missing)", where_of(c, kc), kc, nt + 1);
    NEED(C[i - 1] >= 0, kc, C[i - 1], ">= 0");
    NEED(T[i - 1] > 0, kt, T[i - 1], "> 0");
    nt++;
  }
  char k0[64], kt[64];
  snprintf(k0, sizeof k0, "%s.E0", body);
  snprintf(kt, sizeof kt, "%s.tau", body);
  int g0, gt;
  if (get_num(c, k0, 1e6, &E0, &g0) || get_num(c, kt, 1.0, &tau, &gt)) return VEHL_EINVAL;
  if (nt && (g0 || gt))
    return fail(c, "%s: %s conflicts with %s.C_1 ... : give E0 and tau (one term) or C_k and "
                "tau_k pairs", where_of(c, g0 ? k0 : kt), g0 ? k0 : kt, body);
  if (nt) {
    *m = vehl_material_elastic(Einf, nu);
    m->kind = VEHL_VISCOELASTIC;
    m->nterms = nt;
    memcpy(m->C, C, nt * sizeof *C);
    memcpy(m->tau, T, nt * sizeof *T);
  } else {
    NEED(E0 > 0, k0, E0, "> 0");
    if (Einf < E0)
    {
      char b1[32], b2[32];
      return fail(c, "%s: %s = %s Pa: the glassy modulus must be >= the rubbery modulus %s = %s "
                  "Pa", where_of(c, k), k, exact_g(Einf, b1, sizeof b1), k0,
                  exact_g(E0, b2, sizeof b2));
    }
    NEED(tau > 0, kt, tau, "> 0");
    *m = vehl_material_sls(E0, Einf, tau, nu);
  }
  static const char *hist[] = {"exact", "truncated", 0};
  int h;
  snprintf(k, sizeof k, "%s.history", body);
  if (get_enum(c, k, hist, 0, &h)) return VEHL_EINVAL;
  m->history = h ? VEHL_HISTORY_TRUNCATED : VEHL_HISTORY_EXACT;
  return vehl_material_check(m, body) ? fail(c, "%s", vehl_last_error()) : 0;
}

/* one operating point from the entries (a sweep point has its key replaced) */
static int resolve_point(const vehl_config *c, vehl_params *P, vehl_solver_opts *O, double *tau_out,
                         double *Eref_out)
{
  vehl_params p = vehl_params_default();
  double v;
  int given;
  if (get_num(c, "case.R_B", 0.1, &p.R_B, NULL)) return VEHL_EINVAL;
  NEED(p.R_B > 0, "case.R_B", p.R_B, "> 0");
  if (get_num(c, "case.c", 5e-4, &p.c, NULL)) return VEHL_EINVAL;
  NEED(p.c > 0, "case.c", p.c, "> 0");
  if (!(p.c <= 0.05 * p.R_B))
    return fail(c, "%s: case.c = %g m: the clearance must be small against the radius, "
                "0 < c <= 0.05 R_B = %g m", where_of(c, "case.c"), p.c, 0.05 * p.R_B);
  if (get_num(c, "case.eta", 1e-3, &p.eta, NULL)) return VEHL_EINVAL;
  NEED(p.eta > 0, "case.eta", p.eta, "> 0");
  double tau;
  if (get_num(c, "case.tau", 1.0, &tau, NULL)) return VEHL_EINVAL;
  NEED(tau > 0, "case.tau", tau, "> 0");
  if (get_num(c, "case.omega_B", 0, &p.omega_B, &given)) return VEHL_EINVAL;
  if (!given) {
    if (get_num(c, "case.w_B", 0.2, &v, NULL)) return VEHL_EINVAL;
    p.omega_B = v / tau;
  }
  if (get_num(c, "case.omega_J", 0, &p.omega_J, &given)) return VEHL_EINVAL;
  if (!given) {
    if (get_num(c, "case.w_J", -0.4, &v, NULL)) return VEHL_EINVAL;
    p.omega_J = v / tau;
  }
  if (material(c, "bearing", &p.bearing) || material(c, "journal", &p.journal))
    return VEHL_EINVAL;
  /* the load: W, or F = W/(E_ref R_B) with E_ref by default the softer body's E0 */
  double Eref = fmin(vehl_material_E0(&p.bearing), vehl_material_E0(&p.journal));
  int gE;
  if (get_num(c, "case.E_ref", Eref, &Eref, &gE)) return VEHL_EINVAL;
  if (gE) NEED(Eref > 0, "case.E_ref", Eref, "> 0");
  if (get_num(c, "case.W", 0, &p.W, &given)) return VEHL_EINVAL;
  if (given) {
    NEED(p.W > 0, "case.W", p.W, "> 0");
    if (gE) return fail(c, "%s: case.E_ref applies only with F (W is given)", where_of(c, "case.E_ref"));
  } else {
    double F;
    if (get_num(c, "case.F", 2.2e-3, &F, NULL)) return VEHL_EINVAL;
    NEED(F > 0, "case.F", F, "> 0");
    if (!isfinite(Eref))
      return fail(c, "%s: case.F = %g: needs the reference modulus E_ref (both bodies are rigid); "
                  "give E_ref or W", where_of(c, "case.F"), F);
    p.W = F * Eref * p.R_B;
  }
  if (!isfinite(Eref)) Eref = NAN;
  /* angles: reduced in degrees first (fmod is exact), then turned into radians; beyond 1e6 deg
     the double no longer holds the degree to 1e-9 deg (measured: 1e17 deg gave a wrong attitude
     with exit 0 when converted first) */
  if (get_num(c, "case.load_angle", -90, &v, NULL)) return VEHL_EINVAL;
  NEED(fabs(v) <= ANGLE_MAX_DEG, "case.load_angle", v, "in [-1e6, 1e6] deg");
  p.load_angle = fmod(v, 360) * (M_PI / 180);
  entry *ts = lookup(c, "case.theta_supply");
  if (ts && !strcmp(ts->val, "opposite")) p.theta_supply = NAN;
  else {
    if (get_num(c, "case.theta_supply", NAN, &v, NULL)) return VEHL_EINVAL;
    if (!isnan(v)) NEED(fabs(v) <= ANGLE_MAX_DEG, "case.theta_supply", v, "in [-1e6, 1e6] deg");
    p.theta_supply = fmod(v, 360) * (M_PI / 180);
  }
  long N;
  if (get_int(c, "case.N", 32, 1 << 20, 1024, &N)) return VEHL_EINVAL;
  p.N = (size_t)N;
  int e;
  static const char *kern[] = {"ring", "half-plane", 0}, *n1[] = {"paper", "physical", 0},
                    *cou[] = {"360", "film", 0}, *cav[] = {"reynolds", "none", "jfo", 0},
                    *mode[] = {"ehl", "dry", 0};
  if (get_enum(c, "case.kernel", kern, 0, &e)) return VEHL_EINVAL;
  p.bearing_kernel = e ? VEHL_KERNEL_HALFPLANE : VEHL_KERNEL_BEARING;
  if (get_enum(c, "case.n1", n1, 0, &e)) return VEHL_EINVAL;
  p.n1 = e ? VEHL_N1_PHYSICAL : VEHL_N1_PAPER;
  if (get_num(c, "case.housing_radius", 2 * p.R_B, &p.housing_radius, &given)) return VEHL_EINVAL;
  if (given && p.n1 != VEHL_N1_PHYSICAL)
    return fail(c, "%s: case.housing_radius applies only with n1 = physical",
                where_of(c, "case.housing_radius"));
  if (p.n1 == VEHL_N1_PHYSICAL && !(p.housing_radius > p.R_B))
    return fail(c, "%s: case.housing_radius = %g m: must be > R_B = %g m",
                where_of(c, "case.housing_radius"), p.housing_radius, p.R_B);
  /* issue 15: the bearing as a liner bonded in a rigid housing (0: the paper's holed space) */
  if (get_num(c, "bearing.liner_thickness", 0, &p.liner_thickness, NULL)) return VEHL_EINVAL;
  if (get_enum(c, "case.couette", cou, 0, &e)) return VEHL_EINVAL;
  p.couette_full = e == 0;
  if (get_enum(c, "case.cavitation", cav, 0, &e)) return VEHL_EINVAL;
  p.cavitation = e == 2 ? VEHL_CAV_JFO : e ? VEHL_CAV_NONE : VEHL_CAV_REYNOLDS;
  /* [supply] (issue 14): the groove's centre, width and pressure */
  {
    entry *sa = lookup(c, "supply.angle");
    if (sa && ts)
      return fail(c, "%s: supply.angle and case.theta_supply (%s) give the same angle: give one",
                  where_of(c, "supply.angle"), where_of(c, "case.theta_supply"));
    if (sa && !strcmp(sa->val, "opposite")) p.theta_supply = NAN;
    else if (sa) {
      if (get_num(c, "supply.angle", NAN, &v, NULL)) return VEHL_EINVAL;
      p.theta_supply = v * M_PI / 180;
    }
    if (get_num(c, "supply.width", 0, &v, NULL)) return VEHL_EINVAL;
    NEED(v >= 0 && v < 360, "supply.width", v, "[0, 360) deg");
    p.supply_width = v * M_PI / 180;
    if (get_num(c, "supply.pressure", 0, &p.supply_pressure, NULL)) return VEHL_EINVAL;
    NEED(p.supply_pressure >= 0, "supply.pressure", p.supply_pressure, ">= 0 Pa");
    if ((p.supply_width > 0 || p.supply_pressure > 0) && p.cavitation != VEHL_CAV_JFO)
      return fail(c, "%s: supply.width / supply.pressure need cavitation = jfo (the Reynolds model "
                  "has p = 0 on one supply arc)", where_of(c, lookup(c, "supply.width")
                                                          ? "supply.width" : "supply.pressure"));
  }
  if (get_enum(c, "case.mode", mode, 0, &e)) return VEHL_EINVAL;
  p.mode = e ? VEHL_MODE_DRY : VEHL_MODE_EHL;

  vehl_solver_opts o = vehl_solver_opts_default();
  long li;
  if (get_num(c, "solver.tol", o.tol, &o.tol, NULL)) return VEHL_EINVAL;
  NEED(o.tol > 0 && o.tol <= VEHL_TOL_MAX, "solver.tol", o.tol, "in (0, 1e-6]");
  if (get_int(c, "solver.max_iter", 1, 100000, (long)o.max_iter, &li)) return VEHL_EINVAL;
  o.max_iter = (size_t)li;
  if (get_int(c, "solver.max_steps", 1, 100000, (long)o.max_steps, &li)) return VEHL_EINVAL;
  o.max_steps = (size_t)li;
  if (get_num(c, "solver.h_min_valid", o.h_min_valid, &o.h_min_valid, NULL)) return VEHL_EINVAL;
  NEED(o.h_min_valid >= 0 && o.h_min_valid < 1, "solver.h_min_valid", o.h_min_valid, "in [0, 1)");
  if (get_num(c, "solver.e_max_valid", o.e_max_valid, &o.e_max_valid, NULL)) return VEHL_EINVAL;
  NEED(o.e_max_valid > 0 && o.e_max_valid < 1, "solver.e_max_valid", o.e_max_valid, "in (0, 1)");

  /* housing_radius is the outer radius of the bearing's ring in its n = 1 term: with a
     half-plane kernel, a liner (its own housing at R_B + t) or a rigid bearing it changed nothing
     and was accepted silently (found by an audit, session 9) */
  if (lookup(c, "case.housing_radius")) {
    const char *why = p.bearing.kind == VEHL_RIGID ? "[bearing] material = rigid (no bearing "
                                                     "compliance)"
                      : p.bearing_kernel == VEHL_KERNEL_HALFPLANE ? "kernel = half-plane"
                      : p.liner_thickness > 0 ? "a liner ([bearing] liner_thickness > 0: its "
                                                "housing is at R_B + liner_thickness)"
                                              : NULL;
    if (why)
      return fail(c, "%s: case.housing_radius has no effect with %s: not accepted",
                  where_of(c, "case.housing_radius"), why);
  }
  /* the library's own checks (zero entrainment, dry with two rigid bodies, ...) */
  vehl_clear_error();
  if (vehl_params_check(&p)) return fail(c, "invalid parameters: %s", vehl_last_error());
  if (vehl_solver_opts_check(&o)) return fail(c, "invalid solver options: %s", vehl_last_error());
  *P = p;
  *O = o;
  *tau_out = tau;
  *Eref_out = Eref;
  P->E_ref = Eref; /* the file's F and w are the ones given (vehl_params.h) */
  P->tau_ref = tau;
  return 0;
}

/* ---------------------------------------------------------------- sweeps */

static int parse_list(const vehl_config *c, const entry *e, double *x, size_t cap, size_t *n)
{
  char buf[VAL_MAX];
  snprintf(buf, sizeof buf, "%s", e->val);
  *n = 0;
  for (char *save = NULL, *t = strtok_r(buf, " ,\t", &save); t; t = strtok_r(NULL, " ,\t", &save)) {
    char *end;
    double v = strtod(t, &end);
    if (end == t || *end)
      return fail(c, "%s: %s = %s: '%s' is not a number", e->where, e->key, e->val, t);
    if (!isfinite(v)) return fail(c, "%s: %s: '%s' must be finite", e->where, e->key, t);
    if (*n >= cap) return fail(c, "%s: %s: more than %zu points", e->where, e->key, cap);
    x[(*n)++] = v;
  }
  return 0;
}

void vehl_run_free(vehl_run *r)
{
  if (!r) return;
  vehl_study_free(r->study);
  r->study = NULL;
  free(r->x);
  free(r->points);
  free(r->freq);
  r->freq = NULL;
  r->nfreq = 0;
  r->x = NULL;
  r->points = NULL;
  r->n = 0;
}

/* ---------------------------------------------------------------- studies */

/* one [study] axis: "x1, x2, ..." or "from : to : points [lin|log]" */
static int study_axis(const vehl_config *c, const entry *e, double **xo, size_t *n)
{
  *xo = NULL;
  *n = 0;
  if (!strchr(e->val, ':')) {
    double *x = malloc(VAL_MAX * sizeof *x);
    if (!x) return fail(c, "study: out of memory");
    if (parse_list(c, e, x, VAL_MAX, n)) { free(x); return VEHL_EINVAL; }
    if (*n == 0) { free(x); return fail(c, "%s: %s = %s: no values", e->where, e->key, e->val); }
    *xo = x;
    return 0;
  }
  char buf[VAL_MAX], sp[16] = "lin", extra[8] = "";
  double a, b;
  long np;
  char *end;
  snprintf(buf, sizeof buf, "%s", e->val);
  char *t1 = strtok(buf, ":"), *t2 = t1 ? strtok(NULL, ":") : NULL, *t3 = t2 ? strtok(NULL, ":") : NULL;
  int ok = t3 && !strtok(NULL, ":");
  if (ok) { a = strtod(t1, &end); ok = end != t1 && strspn(end, " \t") == strlen(end); }
  if (ok) { b = strtod(t2, &end); ok = end != t2 && strspn(end, " \t") == strlen(end); }
  int k = 0;
  if (ok) ok = sscanf(t3, " %ld %n", &np, &k) == 1 && (sscanf(t3 + k, "%15s %7s", sp, extra) < 2);
  if (!ok)
    return fail(c, "%s: %s = %s: a range is 'from : to : points [lin|log]'", e->where, e->key, e->val);
  if (!isfinite(a) || !isfinite(b))
    return fail(c, "%s: %s = %s: the range ends must be finite", e->where, e->key, e->val);
  int lg = !strcmp(sp, "log");
  if (!lg && strcmp(sp, "lin"))
    return fail(c, "%s: %s = %s: spacing '%s' must be lin or log", e->where, e->key, e->val, sp);
  if (np < 2 || np > 1000000)
    return fail(c, "%s: %s = %s: points = %ld must lie in [2, 1000000]", e->where, e->key,
                e->val, np);
  if (lg && !(a * b > 0))
    return fail(c, "%s: %s = %s: a log range needs both ends non-zero and of the same sign",
                e->where, e->key, e->val);
  double *x = malloc((size_t)np * sizeof *x);
  if (!x) return fail(c, "study: out of memory");
  for (long i = 0; i < np; i++) { /* the same formula as a [sweep] range */
    double t = (double)i / (double)(np - 1);
    x[i] = lg ? copysign(exp(log(fabs(a)) + t * (log(fabs(b)) - log(fabs(a)))), a) : a + t * (b - a);
  }
  x[np - 1] = b;
  *xo = x;
  *n = (size_t)np;
  return 0;
}

static int cmp_seq(const void *a, const void *b)
{
  return (*(const entry *const *)a)->seq - (*(const entry *const *)b)->seq;
}

/* the parameters of a study point: the configuration with each swept key replaced */
int vehl_config_study_point(const vehl_config *c, const vehl_study *s, const double *x,
                            vehl_params *par, vehl_config *tmp)
{
  tmp->n = c->n;
  memcpy(tmp->e, c->e, c->n * sizeof *c->e);
  tmp->err[0] = '\0';
  tmp->seq_next = c->seq_next;
  char pt[512] = "";
  for (size_t k = 0; k < s->naxes; k++) {
    size_t l = strlen(pt);
    snprintf(pt + l, sizeof pt - l, "%s%s = %g", k ? ", " : "", s->axis[k].key, x[k]);
  }
  int st = 0;
  for (size_t k = 0; k < s->naxes && !st; k++) {
    char sec[32], name[48], val[64];
    split_key(s->axis[k].key, sec, sizeof sec, name, sizeof name);
    snprintf(val, sizeof val, "%.17g", x[k]);
    st = put(tmp, sec, name, val, SRC_SWEEP, "study point");
  }
  double tau, Er;
  vehl_solver_opts o;
  if (!st) st = resolve_point(tmp, par, &o, &tau, &Er);
  if (!st) return 0;
  char m[sizeof tmp->err];
  snprintf(m, sizeof m, "%s", tmp->err + (strncmp(tmp->err, "study point: ", 13) ? 0 : 13));
  tmp->err[0] = '\0';
  fail(tmp, "study point (%s): %.900s", pt, m);
  vehl_error(tmp->err, __FILE__, __LINE__, VEHL_EINVAL);
  return VEHL_EINVAL;
}

size_t vehl_config_study_max_points = VEHL_STUDY_MAX_POINTS;

static int resolve_study(const vehl_config *c, vehl_run *run)
{
  const entry *ax[VEHL_STUDY_MAX_AXES + 1];
  size_t na = 0;
  for (size_t i = 0; i < c->n; i++) {
    if (strncmp(c->e[i].key, "study.", 6)) continue;
    if (na == VEHL_STUDY_MAX_AXES)
      return fail(c, "%s: %s: a study has at most %d swept keys", c->e[i].where, c->e[i].key,
                  VEHL_STUDY_MAX_AXES);
    ax[na++] = &c->e[i];
  }
  qsort(ax, na, sizeof *ax, cmp_seq);
  char keys[VEHL_STUDY_MAX_AXES][96];
  double *x[VEHL_STUDY_MAX_AXES] = {0};
  size_t n[VEHL_STUDY_MAX_AXES];
  int st = 0;
  for (size_t k = 0; k < na && !st; k++) {
    char sec[32], name[48];
    const char *nm = ax[k]->key + 6;
    if (!strchr(nm, '.')) snprintf(keys[k], sizeof keys[k], "case.%.40s", nm);
    else snprintf(keys[k], sizeof keys[k], "%.80s", nm);
    split_key(keys[k], sec, sizeof sec, name, sizeof name);
    const char *p = partner(keys[k]);
    for (size_t j = 0; j < k && !st; j++)
      if (!strcmp(keys[j], keys[k]) || (p && !strcmp(keys[j], p)))
        st = fail(c, "%s: %s: %s is already swept (%s): sweep a quantity once", ax[k]->where,
                  ax[k]->key, keys[k], keys[j]);
    if (!st) st = study_axis(c, ax[k], &x[k], &n[k]);
  }
  if (!st) {
    double total = 1;
    for (size_t k = 0; k < na; k++) total *= (double)n[k];
    if (total > (double)vehl_config_study_max_points)
      st = fail(c, "%s: [study]: %.0f points: at most %zu", ax[0]->where, total,
                vehl_config_study_max_points);
  }
  if (!st) {
    run->study = vehl_study_alloc(na, n);
    if (!run->study) st = fail(c, "study: %s", vehl_last_error());
  }
  for (size_t k = 0; k < na; k++) {
    if (!st) {
      vehl_study_axis *a = &run->study->axis[k];
      char sec[32], name[48];
      split_key(keys[k], sec, sizeof sec, name, sizeof name);
      const keydef *d = find_def(sec, name);
      snprintf(a->key, sizeof a->key, "%.90s", keys[k]);
      snprintf(a->unit, sizeof a->unit, "%s", strcmp(d->unit, "-") ? d->unit : "1");
      memcpy(a->x, x[k], n[k] * sizeof *x[k]);
    }
    free(x[k]);
  }
  /* every point resolved and checked before any solve (a few microseconds a point) */
  vehl_config *tmp = st ? NULL : vehl_config_alloc();
  if (!st && !tmp) st = fail(c, "study: out of memory");
  for (size_t i = 0; !st && i < run->study->npoints; i++) {
    double xi[VEHL_STUDY_MAX_AXES];
    vehl_study_point_coords(run->study, i, xi);
    if (vehl_config_study_point(c, run->study, xi, i ? &(vehl_params){0} : &run->par, tmp))
      st = fail(c, "%s", tmp->err);
  }
  vehl_config_free(tmp);
  if (st) { vehl_run_free(run); return VEHL_EINVAL; }
  return 0;
}

/* [case] accuracy and its per-quantity targets (issue 18): run->accuracy, run->accuracy_q */
static int resolve_accuracy(const vehl_config *c, vehl_run *run, int sweep, int study)
{
  int given = 0, g;
  const entry *sp = lookup(c, "sweep.parameter");
  if (sp && !strncmp(sp->val, "accuracy", 8))
    return fail(c, "%s: sweep.parameter = %s: an accuracy target is not a parameter of the case",
                sp->where, sp->val);
  for (size_t i = 0; i < c->n; i++)
    if (!strncmp(c->e[i].key, "study.accuracy", 14) ||
        !strncmp(c->e[i].key, "study.case.accuracy", 19))
      return fail(c, "%s: %s: an accuracy target is not a parameter of the case", c->e[i].where,
                  c->e[i].key);
  if (lookup(c, "case.accuracy") && (sweep || study))
    return fail(c, "%s: case.accuracy applies to a single solve, not to a [%s]",
                where_of(c, "case.accuracy"), sweep ? "sweep" : "study");
  if (get_num(c, "case.accuracy", 0, &run->accuracy, &given)) return VEHL_EINVAL;
  if (given) NEED(run->accuracy > 0 && run->accuracy <= 0.5, "case.accuracy", run->accuracy,
                  "in (0, 0.5]");
  for (int q = 0; q < VEHL_MODEL_NQ; q++) {
    char k[64];
    snprintf(k, sizeof k, "case.accuracy_%s", vehl_model_qname[q]);
    if (get_num(c, k, 0, &run->accuracy_q[q], &g)) return VEHL_EINVAL;
    if (!g) continue;
    if (!given) return fail(c, "%s: %s applies only with case.accuracy", where_of(c, k), k);
    NEED(run->accuracy_q[q] > 0 && run->accuracy_q[q] <= 0.5, k, run->accuracy_q[q],
         "in (0, 0.5]");
  }
  if (given && lookup(c, "case.N"))
    return fail(c, "%s: case.N and case.accuracy: give one (with an accuracy the package picks "
                "N)", where_of(c, "case.N"));
  return 0;
}

/* [dynamics]: the frequencies (synchronous: omega_J; a list; a range as for [study]) and the
   rotor mass; a single solve in EHL only */
static int resolve_dynamics(const vehl_config *c, vehl_run *run, int several)
{
  const entry *first = NULL; /* the first [dynamics] key given, named in a refusal */
  for (size_t i = 0; i < c->n && !first; i++)
    if (!strncmp(c->e[i].key, "dynamics.", 9)) first = &c->e[i];
  const int given = first != NULL;
  run->dynamics = given;
  run->rotor_mass = NAN;
  if (given && several)
    return fail(c, "%s: [dynamics] applies to a single solve, not to a [sweep] or [study]",
                first->where);
  if (several) return 0;
  if (given && run->accuracy > 0) /* vehl_cli's accuracy solve computes no coefficients */
    return fail(c, "%s: [dynamics] needs a fixed grid (case.N), not case.accuracy, which picks "
                "the model for the steady quantities only", where_of(c, "case.accuracy"));
  if (given && run->par.mode != VEHL_MODE_EHL)
    return fail(c, "%s: [dynamics] needs a lubricated contact (mode = ehl)",
                where_of(c, "case.mode"));
  double m;
  int gm;
  if (get_num(c, "dynamics.rotor_mass", NAN, &m, &gm)) return VEHL_EINVAL;
  if (gm) NEED(m > 0, "dynamics.rotor_mass", m, "> 0 (kg/m)");
  run->rotor_mass = m;
  double wm;
  int gw;
  if (get_num(c, "dynamics.whirl_max", 0, &wm, &gw)) return VEHL_EINVAL;
  if (gw) NEED(wm > 0 && wm <= 1e6, "dynamics.whirl_max", wm, "> 0 and <= 1e6 (rad/s)");
  run->whirl_max = wm;
  static const char *thr[] = {"resolved", "scaled", 0};
  int tm;
  if (get_enum(c, "dynamics.threshold", thr, 0, &tm)) return VEHL_EINVAL;
  if (lookup(c, "dynamics.threshold") && !gm)
    return fail(c, "%s: dynamics.threshold applies only with dynamics.rotor_mass",
                where_of(c, "dynamics.threshold"));
  run->threshold_scaled = tm;
  double rt;
  int gr;
  if (get_num(c, "dynamics.rtol", VEHL_DYNAMICS_RTOL, &rt, &gr)) return VEHL_EINVAL;
  if (gr) NEED(rt >= 1e-12 && rt <= 1e-3, "dynamics.rtol", rt, "in [1e-12, 1e-3]");
  run->dyn_rtol = rt;
  static const char *est[] = {"halving", "none", 0};
  int em;
  if (get_enum(c, "dynamics.error_estimate", est, 0, &em)) return VEHL_EINVAL;
  run->dyn_estimate = em == 0;
  const entry *e = lookup(c, "dynamics.frequencies");
  if (!e || !strcmp(e->val, "synchronous")) {
    run->freq = malloc(sizeof *run->freq);
    if (!run->freq) return fail(c, "dynamics: out of memory");
    run->freq[0] = run->par.omega_J;
    run->nfreq = 1;
    run->freq_synchronous = 1;
    return 0;
  }
  if (study_axis(c, e, &run->freq, &run->nfreq)) return VEHL_EINVAL;
  if (run->nfreq > VEHL_CONFIG_MAX_FREQUENCIES) {
    free(run->freq);
    run->freq = NULL;
    size_t nf = run->nfreq;
    run->nfreq = 0;
    return fail(c, "%s: dynamics.frequencies = %s: %zu frequencies: at most %d", e->where, e->val,
                nf, VEHL_CONFIG_MAX_FREQUENCIES);
  }
  return 0;
}

int vehl_config_resolve(const vehl_config *c, vehl_run *run)
{
  if (!c || !run) return VEHL_EINVAL;
  memset(run, 0, sizeof *run);
  if (c->err[0]) return VEHL_EINVAL; /* an earlier read failed */
  if (resolve_point(c, &run->par, &run->opt, &run->tau, &run->E_ref)) return VEHL_EINVAL;
  int any = 0, study = 0;
  for (size_t i = 0; i < c->n; i++) any |= !strncmp(c->e[i].key, "sweep.", 6);
  for (size_t i = 0; i < c->n; i++) study |= !strncmp(c->e[i].key, "study.", 6);
  if (resolve_accuracy(c, run, any, study)) return VEHL_EINVAL;

  if (any && study)
    return fail(c, "%s: [sweep] and [study] together: a sweep is a study of one key; give one "
                "of them", where_of(c, "sweep.parameter"));
  if (resolve_dynamics(c, run, any || study)) return VEHL_EINVAL;
  if (study) return resolve_study(c, run);
  if (!any) return 0;

  entry *pe = lookup(c, "sweep.parameter");
  if (!pe) return fail(c, "%s: [sweep] needs parameter = <key>", where_of(c, "sweep.values"));
  char sec[32], name[48];
  const keydef *d = NULL;
  if (split_key(pe->val, sec, sizeof sec, name, sizeof name)) d = find_def(sec, name);
  if (!d || d->type != T_NUM || !strcmp(sec, "solver") || !strcmp(sec, "sweep"))
    return fail(c, "%s: sweep.parameter = %s: must be a number key of [case], [bearing] or "
                "[journal] (e.g. w_J, F, bearing.E_inf)", pe->where, pe->val);
  snprintf(run->sweep_key, sizeof run->sweep_key, "%s.%s", sec, name);
  snprintf(run->sweep_unit, sizeof run->sweep_unit, "%s", strcmp(d->unit, "-") ? d->unit : "1");
  static const char *methods[] = {"continuation", "arclength", 0};
  int method = 0;
  if (get_enum(c, "sweep.method", methods, 0, &method)) return VEHL_EINVAL;
  entry *ve = lookup(c, "sweep.values");
  int gf = lookup(c, "sweep.from") != NULL, gt = lookup(c, "sweep.to") != NULL,
      gp = lookup(c, "sweep.points") != NULL, gs = lookup(c, "sweep.spacing") != NULL;
  if (method == 1) { /* arclength: a trace from `from` to `to` in a load or speed key */
    static const char *ok[] = {"F", "W", "w_J", "w_B", "omega_J", "omega_B", 0};
    int allowed = 0;
    for (int k = 0; ok[k]; k++) allowed |= !strcmp(sec, "case") && !strcmp(name, ok[k]);
    if (!allowed)
      return fail(c, "%s: sweep.method = arclength: sweep.parameter = %s: must set the load or a "
                  "speed (F, W, w_J, w_B, omega_J, omega_B)", pe->where, pe->val);
    if (ve || gp || gs)
      return fail(c, "%s: sweep.method = arclength traces the curve from `from` to `to` with its "
                  "own steps: values, points and spacing are not used", where_of(c, ve ? "sweep.values"
                  : gp ? "sweep.points" : "sweep.spacing"));
    if (!(gf && gt))
      return fail(c, "%s: sweep.method = arclength needs from and to", where_of(c, "sweep.method"));
  }
  double *x = malloc(VEHL_CONFIG_MAX_POINTS * sizeof *x);
  if (!x) return fail(c, "sweep: out of memory");
  size_t n = 0;
  int st = 0;
  if (method == 1) {
    st = get_num(c, "sweep.from", 0, &x[0], NULL) || get_num(c, "sweep.to", 0, &x[1], NULL);
    if (!st && !(x[0] != x[1]))
      st = fail(c, "%s: sweep.from = sweep.to = %g: an arclength trace needs two different ends",
                where_of(c, "sweep.to"), x[0]);
    n = st ? 0 : 2; /* the two ends: resolved and checked below like sweep points */
  } else if (ve && (gf || gt || gp || gs))
    st = fail(c, "%s: sweep.values conflicts with from/to/points/spacing: give a list or a range",
              ve->where);
  else if (ve) {
    st = parse_list(c, ve, x, VEHL_CONFIG_MAX_POINTS, &n);
    if (!st && n == 0) st = fail(c, "%s: sweep.values = %s: empty sweep (no points)", ve->where, ve->val);
  } else if (!(gf && gt && gp))
    st = fail(c, "%s: an empty sweep: [sweep] needs values = <list> or from, to and points",
              pe->where);
  else {
    double a, b;
    long np;
    int sp;
    static const char *spacing[] = {"lin", "log", 0};
    st = get_num(c, "sweep.from", 0, &a, NULL) || get_num(c, "sweep.to", 0, &b, NULL) ||
         get_int(c, "sweep.points", 2, VEHL_CONFIG_MAX_POINTS, 2, &np) ||
         get_enum(c, "sweep.spacing", spacing, 0, &sp);
    if (!st && sp && !(a * b > 0))
      st = fail(c, "%s: sweep.from = %g, sweep.to = %g: a log range needs both non-zero and of "
                "the same sign", where_of(c, "sweep.spacing"), a, b);
    for (long i = 0; !st && i < np; i++) {
      double t = (double)i / (double)(np - 1);
      x[i] = sp ? copysign(exp(log(fabs(a)) + t * (log(fabs(b)) - log(fabs(a)))), a)
                : a + t * (b - a);
      if (i == np - 1) x[i] = b; /* exact end point */
    }
    n = st ? 0 : (size_t)np;
  }
  if (st) { free(x); return VEHL_EINVAL; }
  run->points = malloc(n * sizeof *run->points);
  vehl_config *tmp = malloc(sizeof *tmp);
  if (!run->points || !tmp) { free(x); free(tmp); vehl_run_free(run); return fail(c, "sweep: out of memory"); }
  /* every point is resolved and checked now, before any solve */
  for (size_t i = 0; i < n && !st; i++) {
    *tmp = *c;
    char val[64], where[64];
    snprintf(val, sizeof val, "%.17g", x[i]);
    snprintf(where, sizeof where, "sweep point %zu", i + 1);
    double tau, Er;
    vehl_solver_opts o;
    if (put(tmp, sec, name, val, SRC_SWEEP, where) ||
        resolve_point(tmp, &run->points[i], &o, &tau, &Er)) {
      /* the point's message names its location as "sweep point i": said once */
      const char *m = tmp->err;
      size_t lw = strlen(where);
      if (!strncmp(m, where, lw) && !strncmp(m + lw, ": ", 2)) m += lw + 2;
      fail(c, "sweep point %zu (%s = %g): %s", i + 1, run->sweep_key, x[i], m);
      st = VEHL_EINVAL;
    }
  }
  free(tmp);
  run->x = x;
  run->n = n;
  if (st) { vehl_run_free(run); return VEHL_EINVAL; }
  run->par = run->points[0];
  run->arclength = method;
  if (method == 1 && (run->par.mode != VEHL_MODE_EHL || run->par.prescribe_e)) {
    vehl_run_free(run);
    return fail(c, "%s: sweep.method = arclength: lubricated mode only (mode = ehl)",
                where_of(c, "sweep.method"));
  }
  return 0;
}

/* ---------------------------------------------------------------- dump, help */

static int cmp_entry(const void *a, const void *b)
{
  return strcmp(((const entry *)a)->key, ((const entry *)b)->key);
}

size_t vehl_config_dump(const vehl_config *c, char *buf, size_t size)
{
  entry *s = malloc((c->n ? c->n : 1) * sizeof *s);
  if (!s) { if (size) *buf = '\0'; return 0; }
  memcpy(s, c->e, c->n * sizeof *s);
  qsort(s, c->n, sizeof *s, cmp_entry);
  size_t len = 0;
  if (size) *buf = '\0';
  for (size_t i = 0; i < c->n; i++) {
    int k = snprintf(len < size ? buf + len : NULL, len < size ? size - len : 0, "%s = %s\n",
                     s[i].key, s[i].val);
    if (k > 0) len += (size_t)k;
  }
  free(s);
  return len;
}

static void help_table(FILE *out, const char *sec, const keydef *t)
{
  fprintf(out, "\n[%s]\n", sec);
  for (; t->name; t++) {
    const char *def = t->def;
    if (t == &mat_keys[0]) def = !strcmp(sec, "bearing") ? "viscoelastic" : "rigid";
    if (!strcmp(t->name, "liner_thickness") && strcmp(sec, "bearing")) continue;
    fprintf(out, "  %-14s %-8s default %-22s range %s\n  %14s %s\n", t->name, t->unit,
            *def ? def : "-", t->range, "", t->help);
  }
}

void vehl_config_help(FILE *out)
{
  fprintf(out, "Configuration keys (INI sections; as flags: --key=value for [case], [solver], "
               "[sweep] and\n[dynamics], --bearing.key=value and --journal.key=value for the "
               "bodies). Units: '-' dimensionless.\n");
  help_table(out, "case", case_keys);
  help_table(out, "bearing", mat_keys);
  help_table(out, "journal", mat_keys);
  help_table(out, "solver", solver_keys);
  help_table(out, "sweep", sweep_keys);
  help_table(out, "study", study_keys);
  help_table(out, "supply", supply_keys);
  help_table(out, "dynamics", dynamics_keys);
}
