/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_params.c: parameters, their checks, the paper's cases (MODEL.md s. 1, 6)
*/
#include "vehl_solver_impl.h"
#include "vehl_error.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

vehl_params vehl_params_default(void)
{
  vehl_params p;
  memset(&p, 0, sizeof p);
  p.R_B = 0.1;
  p.c = 5e-4;
  p.eta = 1e-3;
  const double tau = 1.0;
  p.omega_B = 0.2 / tau;
  p.omega_J = -0.4 / tau;
  p.W = 2.2e-3 * 1e6 * p.R_B;          /* F = W/(E0 R_B) = 2.2e-3 */
  p.load_angle = -M_PI / 2;
  p.theta_supply = NAN;
  p.bearing = vehl_material_sls(1e6, 1e8, tau, 0.5);
  p.journal = vehl_material_rigid();
  p.bearing_kernel = VEHL_KERNEL_BEARING;
  p.n1 = VEHL_N1_PAPER;
  p.housing_radius = 2 * p.R_B;
  p.couette_full = 1;
  p.mode = VEHL_MODE_EHL;
  p.N = 1024;
  p.E_ref = NAN;
  p.tau_ref = NAN;
  return p;
}

vehl_params vehl_params_paper(vehl_pairing pairing, double F, double wB, double wJ, size_t N)
{
  vehl_params p = vehl_params_default();
  const double E0 = 1e6, Einf = 1e8, tau = 1.0, nu = 0.5;
  vehl_material soft = vehl_material_sls(E0, Einf, tau, nu);
  p.bearing = pairing == VEHL_PAIR_SH ? vehl_material_rigid()
              : pairing == VEHL_PAIR_EHL ? vehl_material_elastic(E0, nu) : soft;
  p.journal = (pairing == VEHL_PAIR_SH || pairing == VEHL_PAIR_SS) ? soft : vehl_material_rigid();
  p.omega_B = wB / tau;
  p.omega_J = wJ / tau;
  p.W = F * E0 * p.R_B;
  p.N = N;
  return p;
}

vehl_solver_opts vehl_solver_opts_default(void)
{
  vehl_solver_opts o;
  o.tol = 1e-10;
  o.max_iter = 60;
  o.max_steps = 200;
  o.h_min_valid = 1e-3;
  o.e_max_valid = 0.05;
  o.verbose = 0;
  return o;
}

static double W_mean_pressure(const vehl_params *par) { return par->W / (2 * par->R_B); }

#define CHECK_POS(field, unit)                                                              \
  if (!isfinite(par->field) || par->field <= 0)                                             \
  VEHL_ERRORF(VEHL_EINVAL, #field " = %g " unit ": must be finite and > 0", par->field)

int vehl_params_check(const vehl_params *par)
{
  if (!par) VEHL_ERROR("parameters are NULL", VEHL_EINVAL);
  CHECK_POS(R_B, "m");
  CHECK_POS(c, "m");
  if (par->c > 0.05 * par->R_B)
    VEHL_ERRORF(VEHL_EINVAL,
                "c = %g m: the clearance must be small against the radius (0 < c/R_B <= 0.05; "
                "here c/R_B = %g)", par->c, par->c / par->R_B);
  if (par->mode != VEHL_MODE_EHL && par->mode != VEHL_MODE_DRY)
    VEHL_ERRORF(VEHL_EINVAL, "mode = %d: must be ehl (0) or dry (1)", (int)par->mode);
  if (par->mode == VEHL_MODE_EHL) CHECK_POS(eta, "Pa s");
  if (!isfinite(par->omega_B))
    VEHL_ERRORF(VEHL_EINVAL, "omega_B = %g rad/s: must be finite", par->omega_B);
  if (!isfinite(par->omega_J))
    VEHL_ERRORF(VEHL_EINVAL, "omega_J = %g rad/s: must be finite", par->omega_J);
  CHECK_POS(W, "N/m");
  /* angles are reduced modulo 2 pi with the rounded 2 pi of the double: beyond 1e4 rad that
     reduction (and the user's own digits) no longer fix the direction to 1e-12 rad */
  if (!isfinite(par->load_angle) || fabs(par->load_angle) > VEHL_ANGLE_MAX)
    VEHL_ERRORF(VEHL_EINVAL, "load_angle = %g rad: must be finite with |load_angle| <= %g rad "
                "(reduce it modulo 2 pi)", par->load_angle, VEHL_ANGLE_MAX);
  if (isinf(par->theta_supply) || fabs(par->theta_supply) > VEHL_ANGLE_MAX)
    VEHL_ERRORF(VEHL_EINVAL, "theta_supply = %g rad: must be finite with |theta_supply| <= %g rad "
                "(or NaN for the default)", par->theta_supply, VEHL_ANGLE_MAX);
  if (par->N < 32 || par->N > VEHL_N_MAX)
    VEHL_ERRORF(VEHL_EINVAL, "N = %zu: the number of elements must lie in [32, 1048576]", par->N);
  if (par->bearing_kernel != VEHL_KERNEL_BEARING && par->bearing_kernel != VEHL_KERNEL_HALFPLANE)
    VEHL_ERRORF(VEHL_EINVAL, "bearing_kernel = %d: must be ring (0) or half-plane (2)",
                (int)par->bearing_kernel);
  if (par->n1 != VEHL_N1_PAPER && par->n1 != VEHL_N1_PHYSICAL)
    VEHL_ERRORF(VEHL_EINVAL, "n1 = %d: must be paper (0) or physical (1)", (int)par->n1);
  if (par->n1 == VEHL_N1_PHYSICAL &&
      (!isfinite(par->housing_radius) || par->housing_radius <= par->R_B))
    VEHL_ERRORF(VEHL_EINVAL, "housing_radius = %g m: must be finite and > R_B = %g m",
                par->housing_radius, par->R_B);
  if (par->cavitation != VEHL_CAV_REYNOLDS && par->cavitation != VEHL_CAV_NONE &&
      par->cavitation != VEHL_CAV_GUMBEL && par->cavitation != VEHL_CAV_JFO)
    VEHL_ERRORF(VEHL_EINVAL, "cavitation = %d: must be reynolds (0), none (1), gumbel (2) or "
                "jfo (3)", (int)par->cavitation);
  if (par->prescribe_e) {
    if (!isfinite(par->ex) || !isfinite(par->ey))
      VEHL_ERRORF(VEHL_EINVAL, "ex, ey = %g, %g m: the prescribed journal centre must be finite",
                  par->ex, par->ey);
    if (par->mode == VEHL_MODE_EHL && par->bearing.kind == VEHL_RIGID &&
        par->journal.kind == VEHL_RIGID && hypot(par->ex, par->ey) >= par->c)
      VEHL_ERRORF(VEHL_EINVAL, "ex, ey: eccentricity ratio %g must be < 1 for rigid bodies",
                  hypot(par->ex, par->ey) / par->c);
  }
  if (par->cavitation == VEHL_CAV_GUMBEL &&
      (!par->prescribe_e || par->bearing.kind != VEHL_RIGID || par->journal.kind != VEHL_RIGID))
    VEHL_ERROR("cavitation = gumbel: only for rigid bodies with a prescribed eccentricity",
               VEHL_EINVAL);
  /* ---- the recorded groups' references (vehl_params.h; no effect on the solve) ---- */
  if (!isnan(par->E_ref) && !(isfinite(par->E_ref) && par->E_ref > 0))
    VEHL_ERRORF(VEHL_EINVAL, "E_ref = %g Pa: the reference modulus of F must be finite and > 0 "
                "(or NAN: E_0 of the deformable body)", par->E_ref);
  if (!isnan(par->tau_ref) && !(isfinite(par->tau_ref) && par->tau_ref > 0))
    VEHL_ERRORF(VEHL_EINVAL, "tau_ref = %g s: the time scale of w must be finite and > 0 (or "
                "NAN: the first retardation time)", par->tau_ref);
  /* ---- liner of finite thickness (issue 15, phase 2; branch linerint) ---- */
  if (!isfinite(par->liner_thickness) || par->liner_thickness < 0 ||
      (par->liner_thickness > 0 &&
       (par->liner_thickness < 1e-3 * par->R_B || par->liner_thickness > 100 * par->R_B)))
    VEHL_ERRORF(VEHL_EINVAL,
                "liner_thickness = %g m: must be 0 (holed space) or in [1e-3 R_B, 100 R_B] = "
                "[%g, %g] m (thinner: the incompressible mode compliance loses accuracy)",
                par->liner_thickness, 1e-3 * par->R_B, 100 * par->R_B);
  if (par->liner_thickness > 0 && par->bearing_kernel != VEHL_KERNEL_BEARING)
    VEHL_ERROR("liner_thickness > 0: the liner replaces the ring kernel; bearing_kernel must be "
               "ring (0), not half-plane", VEHL_EINVAL);
  /* ---- end liner ---- */
  /* ---- issue 14: JFO cavitation and the supply groove (block kept apart for merges) ---- */
  if (!isfinite(par->supply_width) || par->supply_width < 0 || par->supply_width >= 2 * M_PI)
    VEHL_ERRORF(VEHL_EINVAL, "supply_width = %g rad: the groove width must lie in [0, 2 pi)",
                par->supply_width);
  if (!isfinite(par->supply_pressure) || par->supply_pressure < 0)
    VEHL_ERRORF(VEHL_EINVAL, "supply_pressure = %g Pa: must be finite and >= 0 (gauge, above "
                "the cavity pressure)", par->supply_pressure);
  if (par->mode == VEHL_MODE_EHL && par->cavitation != VEHL_CAV_JFO &&
      (par->supply_width != 0 || par->supply_pressure != 0))
    VEHL_ERRORF(VEHL_EINVAL, "supply_width = %g rad, supply_pressure = %g Pa: a groove of finite "
                "width or pressure needs cavitation = jfo (the Reynolds model has p = 0 on one "
                "supply arc: width 0, pressure 0)", par->supply_width, par->supply_pressure);
  if (par->cavitation == VEHL_CAV_JFO) {
    if (par->N > VEHL_JFO_N_MAX)
      VEHL_ERRORF(VEHL_EINVAL, "N = %zu: cavitation = jfo is solved by the dense Newton only, "
                  "N must lie in [32, %d]", par->N, VEHL_JFO_N_MAX);
    if (par->supply_width >= 2 * M_PI * (1 - 4.0 / (double)par->N))
      VEHL_ERRORF(VEHL_EINVAL, "supply_width = %g rad: the groove leaves fewer than 4 film arcs "
                  "of N = %zu", par->supply_width, par->N);
  }
  /* ---- end issue 14 ---- */
  int st = vehl_material_check(&par->bearing, "bearing");
  if (st) return st;
  st = vehl_material_check(&par->journal, "journal");
  if (st) return st;
  /* a mean pressure above the softest body's rubbery modulus means strains of order one: outside
     linear (visco)elasticity whatever the solve finds (measured: F = 0.5 in dry mode already
     pushes the journal 0.49 R_B; F = 1e300 burnt a minute of continuation before stopping) */
  const double E0min = fmin(vehl_material_E0(&par->bearing), vehl_material_E0(&par->journal));
  if (!par->prescribe_e && isfinite(E0min) && W_mean_pressure(par) > E0min) /* W: a load */
    VEHL_ERRORF(VEHL_EINVAL,
                "W = %g N/m: the mean pressure W/(2 R_B) = %g Pa exceeds the softest body's "
                "rubbery modulus E0 = %g Pa (strains of order one, outside linear "
                "viscoelasticity); need W <= 2 R_B E0 = %g N/m", par->W, W_mean_pressure(par),
                E0min, 2 * par->R_B * E0min);
  const double RJ = par->R_B - par->c;
  const double ubar = 0.5 * (par->omega_B * par->R_B + par->omega_J * RJ);
  const double umax = fmax(fabs(par->omega_B * par->R_B), fabs(par->omega_J * RJ));
  if (par->mode == VEHL_MODE_EHL && (umax == 0 || fabs(ubar) <= 1e-12 * umax))
    VEHL_ERRORF(VEHL_EINVAL,
                "omega_B = %g, omega_J = %g rad/s: zero entrainment (u_bar = %g m/s) cannot carry "
                "the load W = %g N/m; need omega_B R_B + omega_J R_J != 0",
                par->omega_B, par->omega_J, ubar, par->W);
  if (par->mode == VEHL_MODE_DRY && par->bearing.kind == VEHL_RIGID &&
      par->journal.kind == VEHL_RIGID)
    VEHL_ERROR("bearing and journal are both rigid: dry contact needs a deformable body",
               VEHL_EINVAL);
  return VEHL_SUCCESS;
}

int vehl_solver_opts_check(const vehl_solver_opts *opt)
{
  if (!opt) VEHL_ERROR("solver options are NULL", VEHL_EINVAL);
  /* a success is a verified residual: a tolerance above VEHL_TOL_MAX would pass the rigid
     start (measured: tol = 0.5 accepted eps 0.80 against the converged 1.46) */
  if (!(opt->tol > 0 && opt->tol <= VEHL_TOL_MAX))
    VEHL_ERRORF(VEHL_EINVAL, "tol = %g: must lie in (0, %g]", opt->tol, VEHL_TOL_MAX);
  if (opt->max_iter < 1) VEHL_ERROR("max_iter = 0: must be >= 1", VEHL_EINVAL);
  if (opt->max_steps < 1) VEHL_ERROR("max_steps = 0: must be >= 1", VEHL_EINVAL);
  if (!(opt->h_min_valid >= 0) || !(opt->h_min_valid < 1))
    VEHL_ERRORF(VEHL_EINVAL, "h_min_valid = %g: must lie in [0, 1)", opt->h_min_valid);
  if (!(opt->e_max_valid > 0) || !(opt->e_max_valid < 1))
    VEHL_ERRORF(VEHL_EINVAL, "e_max_valid = %g: must lie in (0, 1)", opt->e_max_valid);
  return VEHL_SUCCESS;
}

double vehl_supply_angle(const vehl_params *p)
{
  if (!isnan(p->theta_supply)) return p->theta_supply;
  return p->prescribe_e ? atan2(p->ey, p->ex) + M_PI : p->load_angle + M_PI;
}
