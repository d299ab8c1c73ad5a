/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_dynamics_eig.c: the film compliance's eigenvalues at a perturbation frequency, fast

The perturbed problem needs, at every frequency, each body's circulant eigenvalues with every
alias term at its own shifted frequency (vehl_operator_eigenvalues_shift, MODEL.md s. 8):

    lambda_m = R [ gt(m) sinc(m pi/N) + sin(m pi/N) U(m) ],
    U(m) = sum_{s = +-1} sum_{q >= 1} (-1)^q gt(m + s q N) / ((m + s q N) pi/N),

gt(n) = g_n Jhat(n omega + Omega). The library sums U for each of the N modes (80 terms, Euler's
transform): 1-2 ms a body at N = 512-1024, more than a steady Newton step. Here U, as a function
of a real m on [-N/2, N/2], is analytic: its singularities (the poles of g_n, of 1/n and of Jhat)
sit near m = -+N (|q| = 1), at twice the half-width of the interval from its centre, so a
Chebyshev interpolant of DYN_EIG_NODES points is exact to round-off (3.7^-32). U is summed, as
in the library (the same Euler weights, 40 terms a side), at the nodes only; the central terms
gt(m) are evaluated at every mode. The interpolant is checked against the direct sum at three
modes between the nodes (frequencies with |Omega / omega_b| near N/4 bring a pole of Jhat close):
if it misses by more than 1e-14 max |U|, U is summed at every mode. gt is written out for the
rational kernels (|n| >= 2: bearing, journal, half-plane) with the material's Prony compliance;
both are checked against vehl_kernel_g and vehl_material_compliance_shift on every call (a
mismatch above 1e-13, e.g. a kernel or material law added later, means the library's sums are
used). The liner kernel and small grids use the library. Measured against it (Fig. 3 point,
lambda^B - lambda^J): at most 1.7e-15 relative per mode for N = 512 ... 2048 and Omega / omega_J
= -2 ... 1000 (from about 300 the unchecked interpolant would miss, a pole of Jhat near the
interval: the check sends those to the direct sums); about 10 times faster at N = 512. The
interpolant is evaluated at the N modes by Clenshaw's recurrence for 8 modes at a time (one
mode's recurrence is a chain of dependent operations), the sines of the modes and the cosines of
the coefficients' transform come from tables: 86 -> 44 us a body at N = 1024, the same values.
*/
#include "vehl_dynamics_impl.h"
#include "vehl_cheb_impl.h"
#include "vehl_error.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DYN_EIG_NODES 33   /* Chebyshev points of the alias sum's interpolant */
#define DYN_EIG_MIN 128    /* from this N on (smaller grids: the library's per-mode sums) */
#define ALIAS_Q 40         /* the library's alias terms a side and Euler averaging depth */
#define ALIAS_K 20

typedef struct {
  vehl_kernel kernel;
  const vehl_material *m;
  double R, omega, Omega, Lref, N;
  int deriv;                        /* 1: d gt / d Omega instead of gt (the damping at 0) */
  double a, b;                      /* g_n = a/(|n| - 1) + b/(|n| + 1) (half-plane: a/|n|) */
  double Einv, Cf[VEHL_MAX_PRONY];  /* Jhat = Einv + sum_k Cf_k / (1 + i nu tau_k) */
  double wq[ALIAS_Q + 1];           /* Euler weights of the alias terms */
} eig_ctx;

/* gt(n) for |n| >= 2, n real */
static double complex gt_fast(const eig_ctx *c, double n)
{
  const double an = fabs(n);
  const double g = c->kernel == VEHL_KERNEL_HALFPLANE ? c->a / an
                                                      : c->a / (an - 1.0) + c->b / (an + 1.0);
  double re = c->deriv ? 0.0 : c->Einv, im = 0;
  if (c->m->kind == VEHL_VISCOELASTIC)
    for (size_t k = 0; k < c->m->nterms; k++) {
      const double x = (n * c->omega + c->Omega) * c->m->tau[k], q = 1.0 + x * x;
      if (c->deriv) { /* d/dOmega Cf / (1 + i x) = -i tau Cf (1 - x^2 - 2 i x) / q^2 */
        const double d = c->Cf[k] * c->m->tau[k] / (q * q);
        re -= 2 * x * d;
        im -= (1 - x * x) * d;
      } else {
        const double d = c->Cf[k] / q;
        re += d;
        im -= d * x;
      }
    }
  return g * CMPLX(re, im);
}

/* gt_fast at the cnt points nv (|n| >= 2), times fv (if not NULL), into g: four at a time in
   AVX2 registers where the processor has them, the same operations, so the same values */
#define GT_AT(NAME, ATTR)                                                                        \
  ATTR static void NAME(const eig_ctx *c, const double *nv, const double *fv, size_t cnt,        \
                        double complex *g)                                                       \
  {                                                                                              \
    typedef double v4 __attribute__((vector_size(32)));                                          \
    const int hp = c->kernel == VEHL_KERNEL_HALFPLANE, ve = c->m->kind == VEHL_VISCOELASTIC;     \
    const double e0 = c->deriv ? 0.0 : c->Einv;                                                  \
    size_t j0 = 0;                                                                               \
    for (; j0 + 4 <= cnt; j0 += 4) {                                                             \
      double mt[4];                                                                              \
      v4 n, an, gg, re = {e0, e0, e0, e0}, im = {0, 0, 0, 0};                                    \
      memcpy(&n, nv + j0, sizeof n);                                                             \
      for (int q = 0; q < 4; q++) mt[q] = fabs(nv[j0 + (size_t)q]);                              \
      memcpy(&an, mt, sizeof an);                                                                \
      gg = hp ? c->a / an : c->a / (an - 1.0) + c->b / (an + 1.0);                               \
      if (ve)                                                                                    \
        for (size_t k = 0; k < c->m->nterms; k++) {                                              \
          const v4 x = (n * c->omega + c->Omega) * c->m->tau[k], q = 1.0 + x * x;                \
          if (c->deriv) {                                                                        \
            const v4 d = c->Cf[k] * c->m->tau[k] / (q * q);                                      \
            re -= 2 * x * d;                                                                     \
            im -= (1 - x * x) * d;                                                               \
          } else {                                                                               \
            const v4 d = c->Cf[k] / q;                                                           \
            re += d;                                                                             \
            im -= d * x;                                                                         \
          }                                                                                      \
        }                                                                                        \
      re *= gg;                                                                                  \
      im *= gg;                                                                                  \
      if (fv) {                                                                                  \
        v4 f;                                                                                    \
        memcpy(&f, fv + j0, sizeof f);                                                           \
        re *= f;                                                                                 \
        im *= f;                                                                                 \
      }                                                                                          \
      for (int q = 0; q < 4; q++) g[j0 + (size_t)q] = CMPLX(re[q], im[q]);                       \
    }                                                                                            \
    for (; j0 < cnt; j0++) g[j0] = (fv ? fv[j0] : 1.0) * gt_fast(c, nv[j0]);                     \
  }
GT_AT(gt_at_generic, )
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
GT_AT(gt_at_avx2, __attribute__((target("avx2"))))
#endif
static void gt_at(const eig_ctx *c, const double *nv, const double *fv, size_t cnt,
                  double complex *g)
{
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
  if (__builtin_cpu_supports("avx2")) { gt_at_avx2(c, nv, fv, cnt, g); return; }
#endif
  gt_at_generic(c, nv, fv, cnt, g);
}

/* d Jhat(n omega + Omega) / d Omega of vehl_material_compliance_shift (its terms differentiated) */
static double complex compliance_dshift(const vehl_material *m, long n, double omega, double Omega)
{
  double complex dJ = 0;
  if (m->kind != VEHL_VISCOELASTIC) return dJ;
  for (size_t k = 0; k < m->nterms; k++) {
    double f = 1.0;
    if (m->history == VEHL_HISTORY_TRUNCATED && omega != 0)
      f = -expm1(-2 * M_PI / (fabs(omega) * m->tau[k]));
    const double complex q = 1.0 + I * ((double)n * omega + Omega) * m->tau[k];
    dJ += -I * m->tau[k] * m->C[k] * f / (q * q);
  }
  return dJ;
}

static double complex gt_lib(const eig_ctx *c, long n)
{
  return vehl_kernel_g(c->kernel, n, c->m->nu, c->R, c->Lref) *
         (c->deriv ? compliance_dshift(c->m, n, c->omega, c->Omega)
                   : vehl_material_compliance_shift(c->m, n, c->omega, c->Omega));
}

/* U(m) of the header, the library's Euler-transformed sums written as weights */
static double complex alias_u(const eig_ctx *c, double m)
{
  double nv[2 * ALIAS_Q], fv[2 * ALIAS_Q];
  double complex t[2 * ALIAS_Q], tot = 0;
  for (int s = -1, i = 0; s <= 1; s += 2)
    for (int q = 1; q <= ALIAS_Q; q++, i++) {
      nv[i] = m + s * q * c->N;
      fv[i] = c->wq[q] * ((q & 1) ? -1.0 : 1.0) / (M_PI * nv[i] / c->N);
    }
  gt_at(c, nv, fv, 2 * ALIAS_Q, t); /* the terms, then summed in the library's order */
  for (int s = 0; s < 2; s++) {
    double complex acc = 0;
    for (int q = 0; q < ALIAS_Q; q++) acc += t[s * ALIAS_Q + q];
    tot += acc;
  }
  return tot;
}

static int eig_setup(eig_ctx *c, vehl_kernel kernel, const vehl_material *m, double R,
                     double omega, double Omega, double Lref, size_t N)
{
  *c = (eig_ctx){.kernel = kernel, .m = m, .R = R, .omega = omega, .Omega = Omega, .Lref = Lref,
                 .N = (double)N}; /* deriv = 0: the check below is of the values */
  const double nu = m->nu, kappa = 3 - 4 * nu;
  switch (kernel) {
  case VEHL_KERNEL_BEARING: c->a = 0.5 * (1 + nu) * kappa; c->b = 0.5 * (1 + nu); break;
  case VEHL_KERNEL_JOURNAL: c->a = -0.5 * (1 + nu); c->b = -0.5 * (1 + nu) * kappa; break;
  case VEHL_KERNEL_HALFPLANE: c->a = 2 * (1 - nu * nu); break;
  default: return 0;
  }
  if (m->kind != VEHL_ELASTIC && m->kind != VEHL_VISCOELASTIC) return 0;
  c->Einv = 1.0 / m->E_inf;
  if (m->kind == VEHL_VISCOELASTIC)
    for (size_t k = 0; k < m->nterms; k++)
      c->Cf[k] = m->C[k] * (m->history == VEHL_HISTORY_TRUNCATED && omega != 0
                                ? -expm1(-2 * M_PI / (fabs(omega) * m->tau[k])) : 1.0);
  /* repeated averaging of the last ALIAS_K + 1 partial sums ALIAS_K times = binomial weights */
  double bin[ALIAS_K + 1];
  bin[0] = ldexp(1.0, -ALIAS_K);
  for (int j = 1; j <= ALIAS_K; j++) bin[j] = bin[j - 1] * (ALIAS_K - j + 1) / j;
  for (int q = 1; q <= ALIAS_Q; q++) {
    double wsum = 0;
    for (int j = 0; j <= ALIAS_K; j++)
      if (ALIAS_Q - ALIAS_K + j >= q) wsum += bin[j];
    c->wq[q] = wsum;
  }
  /* the written-out kernel and compliance must be the library's */
  const long nt[3] = {(long)N + 3, -(long)N - 5, 7};
  for (int t = 0; t < 3; t++) {
    const double complex a = gt_fast(c, (double)nt[t]), b = gt_lib(c, nt[t]);
    if (!(cabs(a - b) <= 1e-13 * cabs(b))) return 0;
  }
  return 1;
}


/* the Chebyshev series a (K terms) at t_j = (m_j - ctr)/hw for the modes m_j = j (j <= N/2),
   j - N (above) into U: Clenshaw for 8 modes at a time (independent recurrences: no latency
   chain; in AVX2 registers where the processor has them, the same operations in the same order,
   so the same values) */
#define CHEB_MODES(NAME, ATTR, V)                                                                \
  ATTR static void NAME(const double *ar, const double *ai, int K, double ctr, double hw,        \
                        size_t N, double complex *U)                                             \
  {                                                                                              \
    for (size_t j0 = 0; j0 < N; j0 += 8) {                                                       \
      double tt[8];                                                                              \
      for (int q = 0; q < 8; q++) {                                                              \
        const size_t j = j0 + (size_t)q < N ? j0 + (size_t)q : N - 1;                            \
        tt[q] = ((j <= N / 2 ? (double)j : (double)j - (double)N) - ctr) / hw;                    \
      }                                                                                          \
      V t0, t1, b1r0 = {0}, b1r1 = {0}, b1i0 = {0}, b1i1 = {0};                                  \
      V b2r0 = {0}, b2r1 = {0}, b2i0 = {0}, b2i1 = {0};                                          \
      memcpy(&t0, tt, sizeof t0);                                                                \
      memcpy(&t1, tt + sizeof t0 / sizeof(double), sizeof t1);                                   \
      for (int k = K - 1; k >= 1; k--) {                                                         \
        const V r0 = ar[k] + 2 * t0 * b1r0 - b2r0, r1 = ar[k] + 2 * t1 * b1r1 - b2r1;            \
        const V i0 = ai[k] + 2 * t0 * b1i0 - b2i0, i1 = ai[k] + 2 * t1 * b1i1 - b2i1;            \
        b2r0 = b1r0; b2r1 = b1r1; b2i0 = b1i0; b2i1 = b1i1;                                      \
        b1r0 = r0; b1r1 = r1; b1i0 = i0; b1i1 = i1;                                              \
      }                                                                                          \
      const V pr0 = ar[0] + t0 * b1r0 - b2r0, pr1 = ar[0] + t1 * b1r1 - b2r1;                    \
      const V pi0 = ai[0] + t0 * b1i0 - b2i0, pi1 = ai[0] + t1 * b1i1 - b2i1;                    \
      double pr[8], pi[8];                                                                       \
      memcpy(pr, &pr0, sizeof pr0); memcpy(pr + sizeof pr0 / sizeof(double), &pr1, sizeof pr1); \
      memcpy(pi, &pi0, sizeof pi0); memcpy(pi + sizeof pi0 / sizeof(double), &pi1, sizeof pi1); \
      for (int q = 0; q < 8 && j0 + (size_t)q < N; q++) U[j0 + (size_t)q] = CMPLX(pr[q], pi[q]); \
    }                                                                                            \
  }
typedef double v4e __attribute__((vector_size(32)));
/* the generic path handles 8 modes as two v4e of the generic vector extension too (GCC lowers
   it to SSE2 pairs); AVX2: one register each */
CHEB_MODES(cheb_modes_generic, , v4e)
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
CHEB_MODES(cheb_modes_avx2, __attribute__((target("avx2"))), v4e)
#define DYN_EIG_AVX2 1
#endif
static void cheb_modes(const double complex *a, int K, double ctr, double hw, size_t N,
                       double complex *U)
{
  double ar[DYN_EIG_NODES], ai[DYN_EIG_NODES];
  for (int j = 0; j < K; j++) { ar[j] = creal(a[j]); ai[j] = cimag(a[j]); }
#ifdef DYN_EIG_AVX2
  if (__builtin_cpu_supports("avx2")) { cheb_modes_avx2(ar, ai, K, ctr, hw, N, U); return; }
#endif
  cheb_modes_generic(ar, ai, K, ctr, hw, N, U);
}

/* the eigenvalues of one body (as vehl_operator_eigenvalues_shift: lambda[j], mode j for
   j <= N/2, j - N above); sn[j] = sin(j pi/N), sc[j] = sn[j]/(j pi/N) for j <= N/2, mv[j] the
   modes; g: N of scratch. deriv: their derivative in Omega instead (the same sums of the
   differentiated terms: the alias sums are linear in gt), or DYN_EIG_NONE where only the
   library's sums apply (the caller then differences values) */
#define DYN_EIG_NONE 100 /* not a vehl status (VEHL_EINVAL is -1: a bad material stays an error) */
static int body_eigenvalues(vehl_kernel kernel, const vehl_material *m, double R, double Ro,
                            double omega, double Omega, double Lref, size_t N,
                            const double *sn, const double *sc, const double *mv,
                            double complex *g, double complex *lam, int deriv)
{
  eig_ctx c;
  if (kernel == VEHL_KERNEL_LINER)
    return deriv ? DYN_EIG_NONE
                 : vehl_operator_eigenvalues_shift_liner(m, R, Ro, omega, Omega, N, lam);
  int st = vehl_material_check(m, "material");
  if (st) return st;
  if (m->kind == VEHL_RIGID || (deriv && m->kind == VEHL_ELASTIC)) {
    memset(lam, 0, N * sizeof *lam);
    return VEHL_SUCCESS;
  }
  if (N < DYN_EIG_MIN || !isfinite(Omega) || !eig_setup(&c, kernel, m, R, omega, Omega, Lref, N))
    return deriv ? DYN_EIG_NONE
                 : vehl_operator_eigenvalues_shift(kernel, m, R, omega, Omega, Lref, N, lam);
  c.deriv = deriv;
  const int K = DYN_EIG_NODES;
  const double lo = -(double)((N - 1) / 2), hi = (double)(N / 2);
  const double ctr = 0.5 * (lo + hi), hw = 0.5 * (hi - lo);
  double complex U[DYN_EIG_NODES], a[DYN_EIG_NODES];
  double ck[2 * (DYN_EIG_NODES - 1)]; /* cos(pi j/(K - 1)), j < 2 (K - 1) */
  for (int j = 0; j < 2 * (K - 1); j++) ck[j] = cos(M_PI * j / (K - 1));
  double umax = 0;
  for (int k = 0; k < K; k++) {
    U[k] = alias_u(&c, ctr + hw * ck[k]);
    umax = fmax(umax, cabs(U[k]));
  }
  for (int j = 0; j < K; j++) { /* Chebyshev coefficients (DCT-I of the values at the nodes) */
    double complex s = 0.5 * (U[0] + ((j & 1) ? -U[K - 1] : U[K - 1]));
    for (int k = 1; k < K - 1; k++) s += U[k] * ck[(j * k) % (2 * (K - 1))];
    a[j] = s * 2.0 / (K - 1);
  }
  a[0] *= 0.5;
  a[K - 1] *= 0.5;
  int interp = 1;
  const int chk[3] = {3, K / 2, K - 5};
  for (int t = 0; t < 3 && interp; t++) {
    const double mm = round(ctr + hw * cos(M_PI * (chk[t] + 0.5) / (K - 1)));
    interp = cabs(vehl_cheb_eval(a, K, (mm - ctr) / hw) - alias_u(&c, mm)) <= 1e-14 * umax;
  }
  if (interp) cheb_modes(a, K, ctr, hw, N, lam); /* lam holds U first */
  gt_at(&c, mv, NULL, N, g);
  for (size_t j = 0; j < N; j++) {
    const long mm = j <= N / 2 ? (long)j : (long)j - (long)N;
    const size_t am = (size_t)labs(mm);
    const double sm = mm < 0 ? -sn[am] : sn[am];
    double complex l = am >= 2 ? g[j] : gt_lib(&c, mm);
    if (mm != 0) l = l * sc[am] + sm * (interp ? lam[j] : alias_u(&c, (double)mm));
    lam[j] = R * l;
  }
  return VEHL_SUCCESS;
}

/* What a workspace keeps between frequencies (vehl_dyn_film_eigenvalues_kept): the tables of
   the modes, and for a body that does not rotate (omega_b = 0: every mode sees Omega itself,
   gt(n) = g_n Jhat(Omega), so each alias sum is Jhat(Omega) times that of g_n alone) its
   eigenvalues for a unit compliance, keyed by what they depend on (kernel, nu, R, Lref, N).
   Such a body's eigenvalues at Omega are then Jhat(Omega) (its derivative for the damping at
   0) times the kept ones: N products instead of the interpolant's sums (HS and SS with the
   bearing at rest, N = 1024: a frequency 431 -> 409 us and 489 -> 466; the same values to
   3.8e-16 of max |lambda|, test dynamics 9b). The unit arrays are allocated when first kept. */
struct vehl_dyn_eigc {
  size_t N;
  double *sn; /* sin(m pi/N), sinc for m = 0 .. N/2, the modes j (j <= N/2), j - N: 2 N + 2 */
  double complex *g;
  struct { int have; vehl_kernel kernel; double nu, R, Lref; double complex *unit; } b[2];
};

void vehl_dyn_eigc_free(struct vehl_dyn_eigc *c)
{
  if (!c) return;
  free(c->sn); free(c->g); free(c->b[0].unit); free(c->b[1].unit);
  free(c);
}

/* the tables for N in *cp (allocated or rebuilt as needed); NULL when out of memory */
static struct vehl_dyn_eigc *eigc_get(struct vehl_dyn_eigc **cp, size_t N)
{
  struct vehl_dyn_eigc *c = *cp;
  if (c && c->N == N) return c;
  vehl_dyn_eigc_free(c);
  *cp = c = calloc(1, sizeof *c);
  if (!c) return NULL;
  c->N = N;
  c->sn = malloc((2 * N + 2) * sizeof *c->sn);
  c->g = malloc(N * sizeof *c->g);
  if (!c->sn || !c->g) {
    vehl_dyn_eigc_free(c);
    return *cp = NULL;
  }
  double *sn = c->sn, *sc = sn + N / 2 + 1, *mv = sn + N + 2;
  for (size_t j = 0; j <= N / 2; j++) {
    const double x = M_PI * (double)j / (double)N;
    sn[j] = sin(x);
    sc[j] = j ? sn[j] / x : 1.0;
  }
  for (size_t j = 0; j < N; j++) mv[j] = j <= N / 2 ? (double)j : (double)j - (double)N;
  return c;
}

/* one body through the kept tables; a body that does not rotate by its kept unit eigenvalues */
static int body_kept(struct vehl_dyn_eigc *c, int keep, int bi, vehl_kernel kernel,
                     const vehl_material *m, double R, double Ro, double omega, double Omega,
                     double Lref, double complex *lam, int deriv)
{
  const size_t N = c->N;
  const double *sn = c->sn, *sc = sn + N / 2 + 1, *mv = sn + N + 2;
  eig_ctx e;
  if (!keep || omega != 0 || kernel == VEHL_KERNEL_LINER || N < DYN_EIG_MIN || !isfinite(Omega) ||
      (m->kind != VEHL_ELASTIC && m->kind != VEHL_VISCOELASTIC) ||
      vehl_material_check(m, "material") || !eig_setup(&e, kernel, m, R, omega, Omega, Lref, N))
    return body_eigenvalues(kernel, m, R, Ro, omega, Omega, Lref, N, sn, sc, mv, c->g, lam, deriv);
  if (deriv && m->kind == VEHL_ELASTIC) {
    memset(lam, 0, N * sizeof *lam);
    return VEHL_SUCCESS;
  }
  if (!(c->b[bi].have && c->b[bi].kernel == kernel && c->b[bi].nu == m->nu && c->b[bi].R == R &&
        c->b[bi].Lref == Lref)) {
    const vehl_material unit = vehl_material_elastic(1.0, m->nu); /* Jhat = 1 */
    c->b[bi].have = 0;
    if (!c->b[bi].unit && !(c->b[bi].unit = malloc(N * sizeof *c->b[bi].unit)))
      VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
    const int st = body_eigenvalues(kernel, &unit, R, Ro, 0.0, 0.0, Lref, N, sn, sc, mv, c->g,
                                    c->b[bi].unit, 0);
    if (st) return st;
    c->b[bi].have = 1; c->b[bi].kernel = kernel; c->b[bi].nu = m->nu; c->b[bi].R = R;
    c->b[bi].Lref = Lref;
  }
  const double complex J = deriv ? compliance_dshift(m, 0, 0.0, Omega)
                                 : vehl_material_compliance_shift(m, 0, 0.0, Omega);
  for (size_t j = 0; j < N; j++) lam[j] = J * c->b[bi].unit[j];
  return VEHL_SUCCESS;
}

static int film_eigenvalues(struct vehl_dyn_eigc **kept, const vehl_params *P, size_t N,
                            double Omega, double complex *lam, double complex *tmp, int deriv)
{
  const double RJ = P->R_B - P->c;
  const double LrefB = P->n1 == VEHL_N1_PAPER ? 1.0 : P->housing_radius;
  const double LrefJ = P->n1 == VEHL_N1_PAPER ? 1.0 : RJ;
  struct vehl_dyn_eigc *own = NULL, *c = eigc_get(kept ? kept : &own, N);
  if (!c) VEHL_ERROR("dynamics: out of memory", VEHL_ENOMEM);
  const int keep = kept != NULL; /* without a kept cache: the interpolant for every body */
  int st = body_kept(c, keep, 0, P->liner_thickness > 0 ? VEHL_KERNEL_LINER : P->bearing_kernel,
                     &P->bearing, P->R_B, P->R_B + P->liner_thickness, P->omega_B, Omega, LrefB,
                     lam, deriv);
  if (!st) st = body_kept(c, keep, 1, VEHL_KERNEL_JOURNAL, &P->journal, RJ, 0.0, P->omega_J, Omega,
                          LrefJ, tmp, deriv);
  vehl_dyn_eigc_free(own);
  if (st) return st;
  for (size_t j = 0; j < N; j++) lam[j] -= tmp[j];
  return VEHL_SUCCESS;
}

int vehl_dyn_film_eigenvalues_kept(struct vehl_dyn_eigc **kept, const vehl_params *P, size_t N,
                                   double Omega, double complex *lam, double complex *tmp)
{
  return film_eigenvalues(kept, P, N, Omega, lam, tmp, 0);
}

int vehl_dyn_film_deigenvalues_kept(struct vehl_dyn_eigc **kept, const vehl_params *P, size_t N,
                                    double Omega, double complex *dlam, double complex *tmp,
                                    int *done)
{
  const int st = film_eigenvalues(kept, P, N, Omega, dlam, tmp, 1);
  *done = st == VEHL_SUCCESS;
  return st == DYN_EIG_NONE ? VEHL_SUCCESS : st;
}

int vehl_dyn_film_eigenvalues(const vehl_params *P, size_t N, double Omega, double complex *lam,
                              double complex *tmp)
{
  return film_eigenvalues(NULL, P, N, Omega, lam, tmp, 0);
}

int vehl_dyn_film_deigenvalues(const vehl_params *P, size_t N, double Omega, double complex *dlam,
                               double complex *tmp, int *done)
{
  return vehl_dyn_film_deigenvalues_kept(NULL, P, N, Omega, dlam, tmp, done);
}
