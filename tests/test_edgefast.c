/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# test_edgefast.c: the operators' edge eigenvalues (Chebyshev interpolant, vehl_operator.c) against
# the direct alias sums

From N = 256 on, the edge-difference eigenvalues are the central term plus s2 V(m), V interpolated
in m from 33 Chebyshev nodes. Reference: the library's sum written out here independently per mode
(every alias n = m + qN, |q| <= 128, gt_n = g_n Jhat(n omega) from vehl_kernel_g and
vehl_material_compliance, times 2 i s2 / (n pi/N), with the midpoint tail estimate). The
eigenvalues are read back from the operator by one FFT of its response to a unit pressure.
Tolerance 1e-12 of the largest (round-off of the sums; the interpolant is exact to ~1e-18); the
Nyquist mode is real, as the library makes it (the sine part vanishes on the grid).
*/
#include "check.h"
#include "vehl.h"
#include "vehl_operator.h"
#include <complex.h>
#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static double complex ref_edge(vehl_kernel kern, const vehl_material *m, double R, double omega,
                               long mm, long N)
{
  const double sm = sin(M_PI * (double)mm / (double)N), s2 = sm * sm;
  double complex acc = 0, F = 0;
#define TERM(n) ((n) == 0 ? 0.0 : vehl_kernel_g(kern, (n), m->nu, R, 1.0) * \
                 vehl_material_compliance(m, (n), omega) * 2.0 * I * s2 / (M_PI * (double)(n) / (double)N))
  acc = TERM(mm);
  for (long q = 1; q <= 128; q++) {
    F = TERM(mm + q * N) + TERM(mm - q * N);
    acc += F;
  }
#undef TERM
  const double Q = 128;
  return R * (acc + F * Q * Q * Q / (2 * (Q + 0.5) * (Q + 0.5)));
}

void test_edgefast(void)
{
  const vehl_material ve = vehl_material_sls(1e6, 1e8, 1.0, 0.5);
  const vehl_material el = vehl_material_elastic(2.4e6, 0.3);
  const size_t Ns[3] = {256, 1024, 1000};
  const vehl_kernel kern[3] = {VEHL_KERNEL_BEARING, VEHL_KERNEL_JOURNAL, VEHL_KERNEL_HALFPLANE};
  const char *kname[3] = {"bearing", "journal", "half-plane"};
  char name[200];
  for (int a = 0; a < 3; a++)
    for (int k = 0; k < 3; k++)
      for (int mt = 0; mt < 2; mt++) {
        const size_t N = Ns[a];
        const vehl_material *m = mt ? &el : &ve;
        const double R = 0.1, omega = k == 1 ? -0.4 : 0.2;
        vehl_operator *op = vehl_operator_alloc(N);
        double *p = calloc(N, sizeof *p), *u = calloc(N, sizeof *u);
        fftw_complex *c = fftw_alloc_complex(N / 2 + 1);
        int st = op && p && u && c ? vehl_operator_build(op, kern[k], m, R, omega, 1.0) : -1;
        double err = INFINITY, big = 0;
        if (!st) {
          p[0] = 1;
          st = vehl_operator_apply_edge(op, p, u);
          fftw_plan f = fftw_plan_dft_r2c_1d((int)N, u, c, FFTW_ESTIMATE);
          fftw_execute(f);
          fftw_destroy_plan(f);
          err = 0;
          for (size_t j = 1; j <= N / 2; j++) {
            double complex r = ref_edge(kern[k], m, R, omega, (long)j, (long)N);
            if (2 * j == N) r = creal(r); /* a real circulant's Nyquist eigenvalue is real */
            err = fmax(err, cabs(((double complex *)c)[j] - r));
            big = fmax(big, cabs(r));
          }
        }
        snprintf(name, sizeof name, "edge eigenvalues, N = %zu, %s kernel, %s: interpolated vs "
                 "direct alias sums (max |d| / max |lambda|)", N, kname[k],
                 mt ? "elastic" : "viscoelastic");
        check_close(name, st || !(big > 0) ? INFINITY : err / big, 0, 0, 1e-12,
                    "the alias sums written out per mode (this file)");
        fftw_free(c);
        free(p);
        free(u);
        vehl_operator_free(op);
      }
}
