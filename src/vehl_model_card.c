/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_model_card.c: the model card of an accuracy-controlled solve, as text and as HDF5
# attributes (vehl_model.h)

What was chosen (grid, tolerance reached, Prony terms kept of each body, bodies treated as rigid,
kernel), the estimated relative error of each reported quantity with its three parts
(discretisation, algebraic, model) against its target, and the cost (solves, Newton iterations,
N x iterations; the wall clock in the text only, so that a file stays reproducible to the
byte). The HDF5 attributes are `model_*` on the solution group, written
with vehl_io_attr_double / vehl_io_attr_string.
*/
#include "vehl_model.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *body_name[2] = {"bearing", "journal"};

static const vehl_material *body(const vehl_model_card *c, int b)
{
  return b ? &c->journal : &c->bearing;
}

static size_t kept(const vehl_model_card *c, int b)
{
  const vehl_material *m = body(c, b);
  return m->kind == VEHL_VISCOELASTIC ? m->nterms : 0;
}

/* "rigid", "elastic", "viscoelastic" and how it came to be */
static void describe(const vehl_model_card *c, int b, char *s, size_t n)
{
  const vehl_material *m = body(c, b);
  const char *kind = m->kind == VEHL_RIGID ? "rigid" : m->kind == VEHL_ELASTIC ? "elastic"
                                                                               : "viscoelastic";
  if (c->made_rigid[b]) snprintf(s, n, "rigid (deformable, treated as rigid: max|u|/h_min = %.2g)",
                                 c->u_ratio[b]);
  else if (c->nterms_full[b])
    snprintf(s, n, "%s, %zu of %zu Prony terms kept (%zu merged, %zu dropped; |dJ|/|J| <= %.2g "
             "over %.3g .. %.3g rad/s)%s", kind, kept(c, b), c->nterms_full[b], c->merged[b],
             c->dropped[b], c->compliance_change[b], c->band[b][0], c->band[b][1],
             c->reduction_undone[b] ? "; a reduction failed its check and was undone" : "");
  else snprintf(s, n, "%s%s", kind,
                c->reduction_undone[b] ? " (treating it as rigid failed its check)" : "");
}

void vehl_model_card_print(FILE *out, const char *prefix, const vehl_model_card *c)
{
  const char *P = prefix ? prefix : "";
  char s[320];
  if (!c->N) { /* no grid solved: what was asked and what it cost */
    if (c->N_stopped > c->N_first) /* the first grid solved, a finer one stopped */
      fprintf(out, "%sN = none (the first grid N = %zu solved, N = %zu stopped)\n", P,
              c->N_first, c->N_stopped);
    else
      fprintf(out, "%sN = none (every first grid up to N = %zu stopped)\n", P, c->N_first);
    for (int q = 0; q < VEHL_MODEL_NQ; q++)
      fprintf(out, "%starget.%s = %.2g\n", P, vehl_model_qname[q], c->target[q]);
    fprintf(out, "%smet = no (no grid solved)\n", P);
    fprintf(out, "%scost = %zu solves, %zu Newton iterations, %.3g s\n", P, c->solves,
            c->iterations, c->seconds);
    return;
  }
  fprintf(out, "%sN = %zu (first grid %zu)\n", P, c->N, c->N_first);
  fprintf(out, "%stol = %.3g (scaled residual reached; the algebraic control)\n", P, c->tol);
  fprintf(out, "%sorder = %.3g (the smallest of the quantities' Richardson orders below)\n", P,
          c->order);
  for (int b = 0; b < 2; b++) {
    describe(c, b, s, sizeof s);
    fprintf(out, "%s%s = %s\n", P, body_name[b], s);
  }
  fprintf(out, "%skernel = %s (as given)\n", P,
          c->kernel == VEHL_KERNEL_HALFPLANE ? "half-plane"
          : c->kernel == VEHL_KERNEL_LINER ? "liner" : "ring");
  for (int q = 0; q < VEHL_MODEL_NQ; q++)
    fprintf(out, "%serror.%s = %.2g of target %.2g (discretisation %.2g at order %.2g, "
            "algebraic %.2g, model %.2g)\n", P, vehl_model_qname[q], c->err[q], c->target[q],
            c->err_disc[q], c->order_q[q], c->err_alg[q], c->err_model[q]);
  fprintf(out, "%smet = %s\n", P, c->met ? "yes" : "no (an estimate above its target at Nmax)");
  fprintf(out, "%scost = %zu solves (%zu model checks), %zu Newton iterations, %zu linear "
          "solves, work N x iterations = %.3g, %.3g s\n", P, c->solves, c->model_checks,
          c->iterations, c->linear_solves, c->work, c->seconds);
}

int vehl_model_card_write(vehl_file *f, const char *group, const vehl_model_card *c)
{
  if (!f || !group || !c) VEHL_ERROR("model card: NULL argument", VEHL_EINVAL);
  int e = 0;
  char name[96], s[320];
  e |= vehl_io_attr_double(f, group, "model_N", (double)c->N, "1");
  e |= vehl_io_attr_double(f, group, "model_tol", c->tol, "1");
  e |= vehl_io_attr_double(f, group, "model_order", c->order, "1");
  e |= vehl_io_attr_double(f, group, "model_N_first", (double)c->N_first, "1");
  e |= vehl_io_attr_string(f, group, "model_kernel",
                           c->kernel == VEHL_KERNEL_HALFPLANE ? "half-plane"
                           : c->kernel == VEHL_KERNEL_LINER ? "liner" : "ring");
  for (int b = 0; b < 2; b++) {
    describe(c, b, s, sizeof s);
    snprintf(name, sizeof name, "model_%s", body_name[b]);
    e |= vehl_io_attr_string(f, group, name, s);
    snprintf(name, sizeof name, "model_%s_rigid", body_name[b]);
    e |= vehl_io_attr_double(f, group, name, c->made_rigid[b] || body(c, b)->kind == VEHL_RIGID,
                             "1");
    snprintf(name, sizeof name, "model_%s_terms_kept", body_name[b]);
    e |= vehl_io_attr_double(f, group, name, (double)kept(c, b), "1");
    snprintf(name, sizeof name, "model_%s_terms_given", body_name[b]);
    e |= vehl_io_attr_double(f, group, name, (double)c->nterms_full[b], "1");
    snprintf(name, sizeof name, "model_%s_E_inf", body_name[b]);
    e |= vehl_io_attr_double(f, group, name, body(c, b)->E_inf, "Pa");
    for (size_t k = 0; k < kept(c, b); k++) {
      snprintf(name, sizeof name, "model_%s_C_%zu", body_name[b], k + 1);
      e |= vehl_io_attr_double(f, group, name, body(c, b)->C[k], "1/Pa");
      snprintf(name, sizeof name, "model_%s_tau_%zu", body_name[b], k + 1);
      e |= vehl_io_attr_double(f, group, name, body(c, b)->tau[k], "s");
    }
  }
  for (int q = 0; q < VEHL_MODEL_NQ; q++) {
    const char *part[6] = {"target", "error", "error_disc", "error_alg", "error_model", "order"};
    const double v[6] = {c->target[q], c->err[q], c->err_disc[q], c->err_alg[q], c->err_model[q],
                         c->order_q[q]};
    for (int k = 0; k < 6; k++) {
      snprintf(name, sizeof name, "model_%s_%s", part[k], vehl_model_qname[q]);
      e |= vehl_io_attr_double(f, group, name, v[k], "1");
    }
  }
  e |= vehl_io_attr_double(f, group, "model_met", c->met, "1");
  e |= vehl_io_attr_double(f, group, "model_cost_solves", (double)c->solves, "1");
  e |= vehl_io_attr_double(f, group, "model_cost_model_checks", (double)c->model_checks, "1");
  e |= vehl_io_attr_double(f, group, "model_cost_iterations", (double)c->iterations, "1");
  e |= vehl_io_attr_double(f, group, "model_cost_linear_solves", (double)c->linear_solves, "1");
  e |= vehl_io_attr_double(f, group, "model_cost_work", c->work, "1");
  return e ? VEHL_EIO : VEHL_SUCCESS;
}
