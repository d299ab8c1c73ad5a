/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_model: the user asks for an accuracy, the package picks the model (issue 18)

"Model no more than a scene needs." The caller gives a relative accuracy target for the reported
quantities (one number, optionally one per quantity); `vehl_solve_accuracy` chooses every part
of the model from it and justifies each choice with an estimate it checks:

- the material model of each body: Prony terms (paper Eq. 3) whose contribution to the complex
  compliance `Jhat(s) = 1/E_inf + sum_k C_k / (1 + i s tau_k)` over the frequencies the scene
  excites is below the target are merged into the glassy compliance (short tau: the term is
  elastic over the band), merged with a neighbour (both far below or above the band) or dropped.
  The band of a body rotating at omega is s = 0 (mode n = 0, the uniform expansion, which the
  ring kernel does feel) and s = n |omega| for n = 1 .. Nmax/2 (the highest mode the finest grid
  allowed resolves). A priori bound: the largest relative change of |Jhat| over the band, below
  `share_model` x target; a posteriori: the quantities of the reduced and the full model are
  compared on the first grid N0 and the reduction is undone if they differ by more than
  `share_model` x target (that measured difference is the model error of the card);
- rigid bodies: a deformable body whose largest radial displacement on the first (full-model)
  grid stays below `share_model` x target x h_min is treated as rigid, checked the same way
  against that deformable solve;
- the first grid: N0, or 2 N0 and then 4 N0 (within Nmax) when the solve on the coarser one stops:
  a coarse grid can stop where the problem does not (SS, w_B = 0.4, u_bar = 1e-4 m/s: N = 128
  collapses the film below h_min_valid, N >= 256 does not); the card's N_first says which, and
  a stop on all three is the refusal (the card then has no grid: N = 0);
- the grid N: doubling from N0 (warm starts up to 2048, the sequenced Newton-Krylov solve above);
  no choice before three grids. The Richardson estimate per quantity uses its observed order
  (clamped to [1, 2], the scheme's order: observed orders of 2.4-3.4 on the first grids are
  pre-asymptotic, and with the clamp at 3 a p_max target of 1e-4 was "met" 3.4x over, audit
  session 10; 1 when the two differences alternate in sign; 1.2, the smallest order the
  convergence study measured, when they are at the algebraic noise), is at least the previous
  pair's difference extrapolated one halving further (a crossing of the limit), and is
  multiplied by RICHARDSON_SAFETY = 2 (measured underestimates before the asymptotic range,
  bench-accuracy). The
  middle grid is chosen when its estimate meets the target, else the finest. With couette =
  film, chi_B and chi_J are also at least one arc's Couette torque at each end of the film (the
  film ends are known to an arc: their convergence steps, which three grids need not see; SS at
  1e-4 was "met" at N = 2048 10x over);
- the algebraic tolerance: each grid's Newton iterations stop when the estimated algebraic
  error of every quantity (its change over the last iteration times rho/(1 - rho), rho the
  contraction of the residual over that iteration, or the change itself when rho > 1/2) is
  below `share_alg` x target: no iterations past what the target needs. The card records the
  residual reached; the result passes vehl_solver_test at that tolerance (the final check).
- the kernel: kept as given. The half-plane kernel costs exactly what the ring kernel costs
  here (both are circulant operators applied by one FFT), so replacing one by the other never
  pays and is never done by assumption.

Error measure (the frozen regression's convention, vehl_quantity.h): a quantity q with target t
is within target when |q - q_ref| <= t max(|q_ref|, scale), scale 0 for eps, h_min, p_max and
max(|chi_B|, |chi_J|) for the torque parameters chi_B, chi_J, chi_vB, chi_vJ (a body made rigid
reports chi_v = 0; a near-zero chi_v is measured on the scale of the torques).

The estimate reported per quantity is err = err_disc + err_alg + err_model (relative, in the
measure above); the solve succeeds when err <= target for every quantity. The "model card"
(vehl_model_card) lists what was chosen, these estimates and the cost; vehl_model_card_print
writes it as text (the command line's summary), vehl_model_card_write as attributes of an HDF5
solution group.
*/
#ifndef VEHL_MODEL_H
#define VEHL_MODEL_H
#include <stdio.h>
#include "vehl_solver.h"
#include "vehl_io.h"

/* the quantities a target applies to */
enum {
  VEHL_MQ_EPS = 0, /* eccentricity ratio [-] */
  VEHL_MQ_H_MIN,   /* minimum film h_min [m] */
  VEHL_MQ_P_MAX,   /* maximum pressure [Pa] */
  VEHL_MQ_CHI_B,   /* chi_B [-] */
  VEHL_MQ_CHI_J,   /* chi_J [-] */
  VEHL_MQ_CHI_VB,  /* chi_vB [-] (Eq. 19) */
  VEHL_MQ_CHI_VJ,  /* chi_vJ [-] (Eq. 19) */
  VEHL_MODEL_NQ
};
extern const char *const vehl_model_qname[VEHL_MODEL_NQ]; /* "eps", "h_min", ... */

typedef struct {
  double rtol;                  /* relative target of every quantity [-], in (0, 0.5] */
  double q_rtol[VEHL_MODEL_NQ]; /* per quantity [-]; 0 (default): rtol */
  size_t N0;                    /* first grid, >= 32 (default 128) */
  size_t Nmax;                  /* finest grid allowed, >= N0 (default 16384); it also bounds
                                   the frequency band of the material reduction */
  int reduce_material;          /* 1 (default): merge or drop Prony terms */
  int allow_rigid;              /* 1 (default): treat barely deforming bodies as rigid */
  double share_model;           /* share of the target for a model simplification (0.25) */
  double share_alg;             /* share of the target for the algebraic error (0.1) */
} vehl_accuracy;

typedef struct {
  /* what was chosen */
  size_t N;                  /* grid */
  double tol;                /* scaled residual reached on it (the final check's tolerance) */
  double order;              /* the smallest of order_q (0 before three grids) */
  double order_q[VEHL_MODEL_NQ]; /* the order each quantity's Richardson estimate used: observed,
                                    clamped to [1, 2]; 1 where the differences alternate; 1.2
                                    where they are at the algebraic noise (0: no estimate) */
  size_t N_first;            /* the first grid that solved: N0, or 2 N0, 4 N0 when a coarser one
                                stopped (a coarse grid can stop where the problem does not) */
  size_t N_stopped;          /* the last grid whose solve stopped (0: none) */
  vehl_material bearing, journal; /* the materials solved (reduced) */
  size_t nterms_full[2];     /* Prony terms given, bearing [0] and journal [1] */
  size_t merged[2], dropped[2]; /* terms merged (into E_inf or a neighbour) and dropped */
  int made_rigid[2];         /* 1: the deformable body was treated as rigid */
  int reduction_undone[2];   /* 1: a reduction passed the a-priori bound but failed the check */
  double band[2][2];         /* excited band of each body: [0] lowest nonzero, [1] highest
                                (Nmax/2 |omega|) frequency [rad/s] */
  double compliance_change[2]; /* a-priori bound: max relative |Jhat| change over the band */
  double u_ratio[2];         /* max |u| / h_min of each body on the first grid [-] */
  vehl_kernel kernel;        /* bearing kernel (as given) */
  /* the estimates, relative (measure of the header) */
  double value[VEHL_MODEL_NQ];     /* the quantities of the result */
  double target[VEHL_MODEL_NQ];
  double err[VEHL_MODEL_NQ];       /* err_disc + err_alg + err_model */
  double err_disc[VEHL_MODEL_NQ];  /* Richardson */
  double err_alg[VEHL_MODEL_NQ];   /* Newton not carried to convergence */
  double err_model[VEHL_MODEL_NQ]; /* reduced against full model, measured on grid N0 */
  int met;                   /* 1: err <= target for every quantity */
  /* the cost */
  size_t solves;             /* grid solves (including the model checks) */
  size_t model_checks;       /* solves made only to check a simplification */
  size_t iterations;         /* Newton iterations, all solves */
  size_t linear_solves;
  double work;               /* sum over solves of N x iterations (a machine-free cost) */
  double seconds;            /* wall clock of the whole choice [s] (informative) */
} vehl_model_card;

vehl_accuracy vehl_accuracy_default(void); /* rtol 1e-3, N0 128, Nmax 16384, shares 0.25, 0.1 */
/* Validate (message names the field and its range). */
int vehl_accuracy_check(const vehl_accuracy *a);
/* The target of quantity q (q_rtol[q] if > 0, else rtol). */
double vehl_accuracy_target(const vehl_accuracy *a, int q);

/* Solve `par` (its N is ignored) to the accuracy `acc`, choosing the model as in the header.
   opt: the solver options (NULL: defaults); its tol is replaced by the algebraic control. On
   success *res is the result on the chosen grid (vehl_result_free) and every estimate is within
   its target; VEHL_EMAXITER when Nmax is reached first (*res is the finest result, the card
   says by how much the estimate misses). Other statuses as vehl_solve. card may be NULL. */
int vehl_solve_accuracy(const vehl_params *par, const vehl_solver_opts *opt,
                        const vehl_accuracy *acc, vehl_result **res, vehl_model_card *card);

/* A priori material reduction (no solve): the Prony terms of m (body at omega [rad/s]) merged or
   dropped while the largest relative change of |Jhat(s)| over s in {0} U [|omega|, nmax |omega|]
   stays below `budget`. *out is the reduced material (kind elastic when no term is left),
   *change the bound reached, *merged / *dropped the counts (any may be NULL but out). */
int vehl_model_reduce_material(const vehl_material *m, double omega, double nmax, double budget,
                               vehl_material *out, double *change, size_t *merged,
                               size_t *dropped);

/* The 7 quantities of r in the card's order (h_min in m). */
void vehl_model_quantities(const vehl_result *r, double q[VEHL_MODEL_NQ]);
/* The relative error of q against q_ref per quantity, in the measure of the header. */
void vehl_model_rel_error(const double q[VEHL_MODEL_NQ], const double ref[VEHL_MODEL_NQ],
                          double e[VEHL_MODEL_NQ]);

/* The card as text, one "key = value" per line prefixed by `prefix` (e.g. "model."). */
void vehl_model_card_print(FILE *out, const char *prefix, const vehl_model_card *card);
/* The card as attributes "model_*" of the (existing) group `group`. */
int vehl_model_card_write(vehl_file *f, const char *group, const vehl_model_card *card);

#endif
