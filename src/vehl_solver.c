/*
# vehl_solver.c: semismooth Newton for Reynolds + cavitation + compliance + load balance

Scaled unknowns `x = (pt_0 .. pt_{N-1}, et_x, et_y)` with `pt = p / p_s`, `p_s = W/(2 R_B)` and
`et = e / c`; film `ht = h / c`. Finite-volume flux at the arc end i+1/2 (paper Eq. 14):

    qt_{i+1/2} = -K ht_f^3 (pt_{i+1} - pt_i)/dth + ht_f,   ht_f = (ht_i + ht_{i+1})/2,
    K = c^2 p_s / (12 eta u_bar R_B),

and the arc residual `r_i = sgn(u_bar) (qt_{i+1/2} - qt_{i-1/2})`, which is `dq/ds` up to a
positive factor. Reynolds cavitation at arc i (MODEL.md s. 2) is `min(pt_i, r_i / d_i) = 0`
with `d_i = |K| (ht_{i+1/2}^3 + ht_{i-1/2}^3)/dth` (the diagonal of the stencil, so that both
arguments are pressures); the supply arc carries `pt = 0`. Load balance (scaled):
`(dth/2) sum pt_i (cos th_i, sin th_i) = (cos a, sin a)`, a = load direction.

A Newton step fixes the active set A (`pt_i <= r_i/d_i`: cavitated, pt = 0) and solves the
reduced dense system on the pressurised arcs I plus the two eccentricities. The film's
dependence on pressure is the dense circulant `Mt = (p_s/c)(L_B - L_J)`; its Jacobian block is
the 3-point stencil of dr/dh times Mt, assembled row by row (no N x N product).
*/
#include "vehl_solver.h"
#include "vehl_error.h"
#include "vehl_dense.h"
#include <complex.h>
#include <lapacke.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct vehl_workspace {
  size_t N;
  vehl_params par;
  vehl_solver_opts opt;
  vehl_operator *opB, *opJ, *opM;
  double *th, *cs, *sn;
  double *x, *xt, *dx;     /* state, trial state, step (N+2) */
  double *h, *ht;          /* film of x, of xt */
  double *r, *d, *phi;     /* arc residual, scaling, min-residual of x */
  double *phit;            /* min-residual of the trial */
  double *Mext;            /* Mt column, doubled: Mext[N + j] = Mt_j, j in (-N, N) */
  double *tmp, *tmp2;
  int *act;                /* 1: active (pt = 0 imposed) */
  int *act_prev;           /* the active set of the previous Newton step */
  int set_changed;         /* the last Newton step changed the active set */
  size_t *idx;             /* inactive arcs */
  double *A, *b;           /* dense reduced system */
  lapack_int *ipiv;
  size_t Acap;
  size_t supply;           /* supply arc index */
  double ps, K, sg, ubar, dth, wx, wy;
  double merit;            /* 0.5 |phi|^2 of x */
  double resid;            /* |phi|_inf of x */
  int planned;
  int lcp_predict;         /* predict the active set from the fixed-film LCP */
  int no_sequence;         /* 1: no grid sequencing in vehl_solve (tests, benchmarks) */
  int no_krylov;           /* 1: dense Newton on every grid */
  int seq_inner;           /* 1: a coarse level of grid sequencing */
  /* Newton-Krylov (large N): FFT matrix-vector products, preconditioned by the dense LU of a
     coarser grid's last Newton system (two-grid), kept alive in `keep` */
  struct vehl_workspace *keep; /* the coarse level kept for the preconditioner (owned) */
  struct vehl_workspace *pc;   /* the level whose LU preconditions this one (not owned) */
  size_t last_m;           /* size of the last dense system factorised (for the LU's reuse) */
  double *kc;              /* Krylov: per-row stencil coefficients (9 per row) */
  double *kz, *kMz;        /* Krylov: full-grid scratch */
  double *kV;              /* Krylov: Arnoldi basis */
  double *kx, *kw, *kt;    /* Krylov: solution, product and preconditioned vectors (N + 2) */
  long *cpos;              /* preconditioner: position of a coarse arc in the coarse system */
  size_t krylov_its;       /* total GMRES iterations */
  size_t dense_max;        /* sequencing: largest level solved densely (0: decided here) */
#define VEHL_NM_MEMORY 8
  double mem[VEHL_NM_MEMORY]; /* merits of the last iterations (non-monotone line search) */
  size_t nmem, imem;
  double *xbest;           /* watchdog: best state since the last reset, and its merit */
  double best_merit;
  size_t watch, set_resets;
  vehl_stats stats;
};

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
  if (!isfinite(par->load_angle))
    VEHL_ERRORF(VEHL_EINVAL, "load_angle = %g rad: must be finite", par->load_angle);
  if (isinf(par->theta_supply))
    VEHL_ERRORF(VEHL_EINVAL, "theta_supply = %g rad: must be finite (or NaN for the default)",
                par->theta_supply);
  if (par->N < 32 || par->N > (1u << 20))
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
      par->cavitation != VEHL_CAV_GUMBEL)
    VEHL_ERRORF(VEHL_EINVAL, "cavitation = %d: must be reynolds (0), none (1) or gumbel (2)",
                (int)par->cavitation);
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
  int st = vehl_material_check(&par->bearing, "bearing");
  if (st) return st;
  st = vehl_material_check(&par->journal, "journal");
  if (st) return st;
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

vehl_workspace *vehl_workspace_alloc(size_t N)
{
  if (N < 32) {
    vehl_errorf(__FILE__, __LINE__, VEHL_EINVAL, "N = %zu: at least 32 elements", N);
    return NULL;
  }
  vehl_workspace *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->N = N;
  w->opB = vehl_operator_alloc(N);
  w->opJ = vehl_operator_alloc(N);
  w->opM = vehl_operator_alloc(N);
  w->th = malloc(N * sizeof(double));
  w->cs = malloc(N * sizeof(double));
  w->sn = malloc(N * sizeof(double));
  w->x = calloc(N + 2, sizeof(double));
  w->xt = calloc(N + 2, sizeof(double));
  w->dx = calloc(N + 2, sizeof(double));
  w->xbest = calloc(N + 2, sizeof(double));
  w->h = malloc(N * sizeof(double));
  w->ht = malloc(N * sizeof(double));
  w->r = malloc(N * sizeof(double));
  w->d = malloc(N * sizeof(double));
  w->phi = malloc((N + 2) * sizeof(double));
  w->phit = malloc((N + 2) * sizeof(double));
  w->Mext = malloc(2 * N * sizeof(double));
  w->tmp = malloc(N * sizeof(double));
  w->tmp2 = malloc(N * sizeof(double));
  w->act = malloc(N * sizeof(int));
  w->act_prev = calloc(N, sizeof(int));
  w->idx = malloc(N * sizeof(size_t));
  if (!w->opB || !w->opJ || !w->opM || !w->th || !w->cs || !w->sn || !w->x || !w->xt || !w->xbest ||
      !w->dx || !w->h || !w->ht || !w->r || !w->d || !w->phi || !w->phit || !w->Mext ||
      !w->tmp || !w->tmp2 || !w->act || !w->act_prev || !w->idx) {
    vehl_workspace_free(w);
    return NULL;
  }
  w->dth = 2 * M_PI / (double)N;
  for (size_t i = 0; i < N; i++) {
    w->th[i] = (i + 0.5) * w->dth;
    w->cs[i] = cos(w->th[i]);
    w->sn[i] = sin(w->th[i]);
  }
  return w;
}

void vehl_workspace_free(vehl_workspace *w)
{
  if (!w) return;
  vehl_operator_free(w->opB);
  vehl_operator_free(w->opJ);
  vehl_operator_free(w->opM);
  free(w->th); free(w->cs); free(w->sn);
  free(w->x); free(w->xt); free(w->dx); free(w->xbest);
  free(w->h); free(w->ht); free(w->r); free(w->d);
  free(w->phi); free(w->phit); free(w->Mext); free(w->tmp); free(w->tmp2);
  free(w->act); free(w->act_prev); free(w->idx); free(w->A); free(w->b); free(w->ipiv);
  free(w->kc); free(w->kz); free(w->kMz); free(w->kV); free(w->cpos);
  free(w->kx); free(w->kw); free(w->kt);
  vehl_workspace_free(w->keep);
  free(w);
}

static double wrap(double a)
{
  a = fmod(a, 2 * M_PI);
  return a < 0 ? a + 2 * M_PI : a;
}

/* film ht of the state x (into hout); uses tmp */
static void film(vehl_workspace *w, const double *x, double *hout)
{
  const size_t N = w->N;
  vehl_operator_apply(w->opM, x, hout); /* Mt without the p_s/c factor */
  const double f = w->ps / w->par.c;
  for (size_t i = 0; i < N; i++)
    hout[i] = 1.0 - x[N] * w->cs[i] - x[N + 1] * w->sn[i] + f * hout[i];
}

static double hmin_of(const double *h, size_t N)
{
  double m = h[0];
  for (size_t i = 1; i < N; i++) m = h[i] < m ? h[i] : m;
  return m;
}

/* residuals of state x with film hf: r, d (into w->r, w->d when store), phi, merit */
static double residual(vehl_workspace *w, const double *x, const double *hf, double *phi,
                       int store, double *resid_inf)
{
  const size_t N = w->N;
  double merit = 0, rinf = 0;
  if (w->par.mode == VEHL_MODE_EHL) {
    const double aK = fabs(w->K), K = w->K, sg = w->sg, dth = w->dth;
    for (size_t i = 0; i < N; i++) {
      size_t ip = (i + 1) % N, im = (i + N - 1) % N;
      double hp = 0.5 * (hf[i] + hf[ip]), hm = 0.5 * (hf[i] + hf[im]);
      double qp = -K * hp * hp * hp * (x[ip] - x[i]) / dth + hp;
      double qm = -K * hm * hm * hm * (x[i] - x[im]) / dth + hm;
      double ri = sg * (qp - qm);
      double di = aK * (hp * hp * hp + hm * hm * hm) / dth;
      if (store) { w->r[i] = ri; w->d[i] = di; }
      double v = (i == w->supply) ? x[i]
                 : (w->par.cavitation == VEHL_CAV_REYNOLDS ? fmin(x[i], ri / di) : ri / di);
      phi[i] = v;
    }
  } else {
    const double d0 = w->ps / w->par.c * vehl_operator_column(w->opM)[0];
    for (size_t i = 0; i < N; i++) {
      if (store) { w->r[i] = hf[i]; w->d[i] = d0; }
      phi[i] = fmin(x[i], hf[i] / d0);
    }
  }
  double Lx = 0, Ly = 0;
  for (size_t i = 0; i < N; i++) { Lx += x[i] * w->cs[i]; Ly += x[i] * w->sn[i]; }
  phi[N] = w->par.prescribe_e ? 0.0 : 0.5 * w->dth * Lx - w->wx;
  phi[N + 1] = w->par.prescribe_e ? 0.0 : 0.5 * w->dth * Ly - w->wy;
  for (size_t i = 0; i < N + 2; i++) {
    merit += phi[i] * phi[i];
    double a = fabs(phi[i]);
    rinf = a > rinf ? a : rinf;
  }
  if (resid_inf) *resid_inf = rinf;
  return 0.5 * merit;
}

static void reset_memory(vehl_workspace *w) { w->nmem = 0; w->imem = 0; }
/* a new problem (load, parameters, state): the watchdog starts over */
static void reset_watch(vehl_workspace *w)
{
  w->watch = 0;
  w->set_resets = 0;
  w->best_merit = w->merit;
  memcpy(w->xbest, w->x, (w->N + 2) * sizeof(double));
}

static void refresh(vehl_workspace *w)
{
  film(w, w->x, w->h);
  w->merit = residual(w, w->x, w->h, w->phi, 1, &w->resid);
}

static int ensure_dense(vehl_workspace *w, size_t n)
{
  if (n <= w->Acap) return VEHL_SUCCESS;
  free(w->A); free(w->b); free(w->ipiv);
  w->A = malloc(n * n * sizeof(double));
  w->b = malloc(n * sizeof(double));
  w->ipiv = malloc(n * sizeof(lapack_int));
  if (!w->A || !w->b || !w->ipiv) {
    w->Acap = 0;
    VEHL_ERROR("dense Newton system: out of memory", VEHL_ENOMEM);
  }
  w->Acap = n;
  return VEHL_SUCCESS;
}

static void reset_memory(vehl_workspace *w);
static void set_load(vehl_workspace *w, double W, double angle)
{
  reset_memory(w);
  w->par.W = W;
  w->par.load_angle = angle;
  w->ps = W / (2 * w->par.R_B);
  w->wx = cos(angle);
  w->wy = sin(angle);
  if (w->par.mode == VEHL_MODE_EHL)
    w->K = w->par.c * w->par.c * w->ps / (12 * w->par.eta * w->ubar * w->par.R_B);
}

/* half-Sommerfeld (Gumbel) guess at eccentricity ratio eps (rigid, EHL) */
static void guess_rigid(vehl_workspace *w, double eps)
{
  const size_t N = w->N;
  const double a = w->par.load_angle;
  const double tanphi = M_PI * sqrt(1 - eps * eps) / (2 * eps);
  const double phi = atan(tanphi);
  const double be = a + w->sg * phi; /* direction of e: minimum film */
  w->x[N] = eps * cos(be);
  w->x[N + 1] = eps * sin(be);
  double Lx = 0, Ly = 0;
  for (size_t i = 0; i < N; i++) {
    /* psi from the maximum film, in the flow direction */
    double psi = w->sg * (w->th[i] - (be + M_PI));
    double pv = eps * sin(psi) * (2 + eps * cos(psi)) / pow(1 + eps * cos(psi), 2);
    w->x[i] = pv > 0 ? pv : 0;
    Lx += w->x[i] * w->cs[i];
    Ly += w->x[i] * w->sn[i];
  }
  double proj = 0.5 * w->dth * (Lx * w->wx + Ly * w->wy);
  if (proj > 0)
    for (size_t i = 0; i < N; i++) w->x[i] /= proj;
  w->x[w->supply] = 0;
}

/* dry guess: no pressure, the journal pushed into the bearing by `depth` (fraction of c) */
static void guess_dry_depth(vehl_workspace *w, double depth)
{
  const size_t N = w->N;
  memset(w->x, 0, N * sizeof(double));
  w->x[N] = (1 + depth) * w->wx;
  w->x[N + 1] = (1 + depth) * w->wy;
}
static void guess_dry(vehl_workspace *w) { guess_dry_depth(w, 0.02); }

/* dry guess from the pin-in-hole closed form (MODEL.md; data/reference/pin_in_hole.csv):
   Pt = W/(E_c c) = pi b^2 (1 + b^2), b = tan(a/2), with 1/E_c the sum of the bodies'
   (1 - nu^2)/E_0; an elliptic pressure on the arc +-a, and the eccentricity that closes the gap
   at the arc centre */
static void guess_dry_hertz(vehl_workspace *w)
{
  const size_t N = w->N;
  const vehl_params *P = &w->par;
  double iEc = 0;
  if (P->bearing.kind != VEHL_RIGID)
    iEc += (1 - P->bearing.nu * P->bearing.nu) / vehl_material_E0(&P->bearing);
  if (P->journal.kind != VEHL_RIGID)
    iEc += (1 - P->journal.nu * P->journal.nu) / vehl_material_E0(&P->journal);
  const double Pt = P->W * iEc / P->c;
  const double b2 = 0.5 * (-1 + sqrt(1 + 4 * Pt / M_PI));
  const double a = 2 * atan(sqrt(b2));
  double Lx = 0, Ly = 0;
  for (size_t i = 0; i < N; i++) {
    double psi = remainder(w->th[i] - P->load_angle, 2 * M_PI);
    w->x[i] = fabs(psi) < a ? sqrt(1 - (psi / a) * (psi / a)) : 0.0;
    Lx += w->x[i] * w->cs[i];
    Ly += w->x[i] * w->sn[i];
  }
  double proj = 0.5 * w->dth * (Lx * w->wx + Ly * w->wy);
  if (proj > 0)
    for (size_t i = 0; i < N; i++) w->x[i] /= proj;
  w->x[N] = w->x[N + 1] = 0;
  film(w, w->x, w->h); /* = 1 + Mt p at e = 0 */
  size_t ic = (size_t)floor(wrap(P->load_angle) / w->dth) % N;
  double depth = w->h[ic] - 1; /* closes the gap at the centre: 1 - |e| + (Mt p)_c = 0 */
  w->x[N] = (1 + depth) * w->wx;
  w->x[N + 1] = (1 + depth) * w->wy;
}

/* Gumbel half-Sommerfeld load capacity of the rigid bearing at eps [N/m] */
static double rigid_capacity(const vehl_workspace *w, double eps)
{
  const double Wbar = 6 * eps * sqrt(M_PI * M_PI - eps * eps * (M_PI * M_PI - 4)) /
                      ((2 + eps * eps) * (1 - eps * eps));
  return Wbar * 2 * w->par.eta * fabs(w->ubar) * w->par.R_B * w->par.R_B /
         (w->par.c * w->par.c);
}

static int plan(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt)
{
  int st = vehl_params_check(par);
  if (st) return st;
  if (par->N != w->N)
    VEHL_ERRORF(VEHL_EINVAL, "N = %zu: the workspace was allocated for N = %zu", par->N, w->N);
  if (opt) {
    if (!(opt->tol > 0) || !isfinite(opt->tol))
      VEHL_ERRORF(VEHL_EINVAL, "tol = %g: must be finite and > 0", opt->tol);
    if (opt->max_iter < 1) VEHL_ERROR("max_iter = 0: must be >= 1", VEHL_EINVAL);
    if (!(opt->h_min_valid >= 0) || !(opt->h_min_valid < 1))
      VEHL_ERRORF(VEHL_EINVAL, "h_min_valid = %g: must lie in [0, 1)", opt->h_min_valid);
  }
  const double RJ = par->R_B - par->c;
  const double LrefB = par->n1 == VEHL_N1_PAPER ? 1.0 : par->housing_radius;
  const double LrefJ = par->n1 == VEHL_N1_PAPER ? 1.0 : RJ;
  st = vehl_operator_build(w->opB, par->bearing_kernel, &par->bearing, par->R_B, par->omega_B,
                           LrefB);
  if (st) return st;
  st = vehl_operator_build(w->opJ, VEHL_KERNEL_JOURNAL, &par->journal, RJ, par->omega_J, LrefJ);
  if (st) return st;
  vehl_operator_combine(w->opM, 1.0, w->opB, -1.0, w->opJ);
  w->par = *par;
  w->opt = opt ? *opt : vehl_solver_opts_default();
  w->ubar = 0.5 * (par->omega_B * par->R_B + par->omega_J * RJ);
  w->sg = w->ubar >= 0 ? 1.0 : -1.0;
  double ths = par->theta_supply;
  if (isnan(ths))
    ths = par->prescribe_e ? atan2(par->ey, par->ex) + M_PI : par->load_angle + M_PI;
  w->supply = (size_t)floor(wrap(ths) / w->dth) % w->N;
  set_load(w, par->W, par->load_angle);
  /* doubled Mt column for the Jacobian (without p_s/c; applied in assembly) */
  const double *col = vehl_operator_column(w->opM);
  const size_t N = w->N;
  for (size_t j = 0; j < N; j++) { w->Mext[N + j] = col[j]; w->Mext[j] = col[j]; }
  w->planned = 1;
  w->lcp_predict = 1;
  /* a preconditioner belongs to the sequenced solve that built it */
  vehl_workspace_free(w->keep);
  w->keep = NULL;
  w->pc = NULL;
  memset(&w->stats, 0, sizeof w->stats);
  return VEHL_SUCCESS;
}

int vehl_solver_set(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt)
{
  if (!w) VEHL_ERROR("workspace is NULL", VEHL_EINVAL);
  int st = plan(w, par, opt);
  if (st) return st;
  if (par->mode == VEHL_MODE_EHL) guess_rigid(w, 0.5);
  else guess_dry(w);
  refresh(w);
  reset_watch(w);
  return VEHL_SUCCESS;
}

int vehl_solver_set_load(vehl_workspace *w, double W, double angle)
{
  if (!w || !w->planned) VEHL_ERROR("set_load: workspace not planned", VEHL_EINVAL);
  if (!isfinite(W) || W <= 0) VEHL_ERRORF(VEHL_EINVAL, "W = %g N/m: must be finite and > 0", W);
  set_load(w, W, angle);
  refresh(w);
  reset_watch(w);
  return VEHL_SUCCESS;
}


/* Active set of the Reynolds complementarity at a FIXED film h (the linear, tridiagonal
   M-matrix problem), by primal-dual active-set iterations, each one Thomas solve on the ring
   opened at the supply arc. The coupled Newton uses this set: the plain semismooth step moves a
   cavitation front by one arc per iteration (the arc beyond the front only sees the pressure
   once its neighbour has it), which costs O(front travel) dense solves; here the front travel
   is done at O(N) per sweep. Returns the number of sweeps; the pressure (scaled) goes to p_out
   when it is not NULL (the baseline's "Reynolds solved for the pressure at a given film"). */
static size_t lcp_solve(vehl_workspace *w, const double *h, int *act, double *p_out)
{
  const size_t N = w->N, s = w->supply;
  const double aK = fabs(w->K), dth = w->dth, sg = w->sg;
  double *lo = w->tmp, *di = w->tmp2, *up = w->Mext; /* scratch: Mext rebuilt below */
  double *rhs = w->phit, *p = w->xt;
  double *cpr = w->ht; /* Thomas scratch */
  size_t sweeps = 0;
  for (; sweeps < 4 * N; sweeps++) {
    /* system in the opened order j = 0..N-1, i = (s + j) % N; j = 0 is the supply (p = 0) */
    for (size_t j = 0; j < N; j++) {
      size_t i = (s + j) % N, ip = (i + 1) % N, im = (i + N - 1) % N;
      if (j == 0 || act[i]) { lo[j] = 0; di[j] = 1; up[j] = 0; rhs[j] = 0; continue; }
      double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
      double cp = aK * hp * hp * hp / dth, cm = aK * hm * hm * hm / dth;
      lo[j] = -cm; di[j] = cp + cm; up[j] = -cp;
      rhs[j] = -sg * (hp - hm);
      if (j == N - 1) up[j] = 0; /* neighbour j+1 is the supply, p = 0 */
      if (j == 1) lo[j] = 0;
    }
    /* Thomas */
    cpr[0] = up[0] / di[0];
    rhs[0] = rhs[0] / di[0];
    for (size_t j = 1; j < N; j++) {
      double m = di[j] - lo[j] * cpr[j - 1];
      cpr[j] = up[j] / m;
      rhs[j] = (rhs[j] - lo[j] * rhs[j - 1]) / m;
    }
    p[N - 1] = rhs[N - 1];
    for (size_t j = N - 1; j-- > 0;) p[j] = rhs[j] - cpr[j] * p[j + 1];
    /* update the set: inactive arcs with p < 0 become active, active arcs with r < 0 inactive */
    int changed = 0;
    for (size_t j = 1; j < N; j++) {
      size_t i = (s + j) % N, ip = (i + 1) % N, im = (i + N - 1) % N;
      double pi = p[j], pp = j + 1 < N ? p[j + 1] : 0.0, pm = p[j - 1];
      if (!act[i]) {
        if (pi < 0) { act[i] = 1; changed = 1; }
      } else {
        double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
        double r = aK / dth * (-hp * hp * hp * pp - hm * hm * hm * pm) + sg * (hp - hm);
        if (r < 0) { act[i] = 0; changed = 1; }
      }
      (void)ip; (void)im;
    }
    if (!changed) break;
  }
  if (p_out)
    for (size_t j = 0; j < N; j++) p_out[(s + j) % N] = p[j];
  /* restore the doubled compliance column used as scratch */
  const double *col = vehl_operator_column(w->opM);
  for (size_t j = 0; j < N; j++) { w->Mext[N + j] = col[j]; w->Mext[j] = col[j]; }
  return sweeps + 1;
}


/* ---- Newton-Krylov direction (fine grids): J dx = -G by right-preconditioned GMRES.
   J v costs one FFT product with the film compliance (O(N log N)) and the 3-point stencils; the
   preconditioner restricts a residual to the coarse grid of w->pc (summing the flux balances of
   the children: a coarse arc's balance is the sum of its halves'), solves with that grid's LU
   (its last Newton system, factorised during the sequencing), prolongs the correction
   piecewise-constantly and adds one damped Jacobi sweep for the fine scales. */
#define KRYLOV_M 60
#define KRYLOV_RESTARTS 8
static void kry_matvec(vehl_workspace *w, size_t n, const double *x, double *y)
{
  const size_t N = w->N;
  const double f = w->ps / w->par.c;
  double *z = w->kz, *Mz = w->kMz;
  memset(z, 0, N * sizeof(double));
  for (size_t kk = 0; kk < n; kk++) z[w->idx[kk]] = x[kk];
  vehl_operator_apply(w->opM, z, Mz);
  double lx = 0, ly = 0;
  for (size_t ii = 0; ii < n; ii++) {
    const double *k = w->kc + 9 * ii;
    size_t i = w->idx[ii], ip = (i + 1) % N, im = (i + N - 1) % N;
    y[ii] = k[0] * z[ip] + k[1] * z[i] + k[2] * z[im] +
            f * (k[3] * Mz[ip] + k[4] * Mz[i] + k[5] * Mz[im]) + k[6] * x[n] + k[7] * x[n + 1];
    lx += w->cs[i] * x[ii];
    ly += w->sn[i] * x[ii];
  }
  y[n] = 0.5 * w->dth * lx;
  y[n + 1] = 0.5 * w->dth * ly;
}

static void kry_precond(vehl_workspace *w, size_t n, const double *v, double *u)
{
  const vehl_workspace *c = w->pc;
  const size_t N = w->N, Nc = c->N, R = N / Nc, mc = c->last_m, nc = mc - 2;
  double *rc = w->kMz; /* scratch, size >= N >= mc */
  memset(rc, 0, mc * sizeof(double));
  for (size_t kk = 0; kk < n; kk++) {
    long p = w->cpos[w->idx[kk] / R];
    if (p >= 0) rc[p] += v[kk];
  }
  rc[nc] = v[n];
  rc[nc + 1] = v[n + 1];
  LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', (lapack_int)mc, 1, c->A, (lapack_int)mc, c->ipiv, rc,
                      (lapack_int)mc);
  for (size_t kk = 0; kk < n; kk++) {
    long p = w->cpos[w->idx[kk] / R];
    u[kk] = p >= 0 ? rc[p] : 0.0;
  }
  u[n] = rc[nc];
  u[n + 1] = rc[nc + 1];
  /* one damped Jacobi sweep on the fine residual v - J u */
  double *t = w->kV + (size_t)(KRYLOV_M + 2) * (n + 2); /* the spare column */
  kry_matvec(w, n, u, t);
  for (size_t ii = 0; ii < n; ii++) u[ii] += 0.7 * (v[ii] - t[ii]) / w->kc[9 * ii + 8];
}

static int krylov_direction(vehl_workspace *w, size_t n)
{
  const size_t N = w->N, m = n + 2;
  const double f = w->ps / w->par.c, K = w->K, sg = w->sg, dth = w->dth;
  const vehl_workspace *c = w->pc;
  if (!c->last_m || N % c->N) return VEHL_EFAILED;
  if (!w->kc) {
    w->kc = malloc(9 * N * sizeof(double));
    w->kz = malloc(N * sizeof(double));
    w->kMz = malloc((N + 2) * sizeof(double));
    w->kV = malloc((size_t)(KRYLOV_M + 3) * (N + 2) * sizeof(double));
    w->cpos = malloc(N * sizeof(long));
    w->kx = malloc((N + 2) * sizeof(double));
    w->kw = malloc((N + 2) * sizeof(double));
    w->kt = malloc((N + 2) * sizeof(double));
    if (!w->kc || !w->kz || !w->kMz || !w->kV || !w->cpos || !w->kx || !w->kw || !w->kt)
      VEHL_ERROR("Krylov: out of memory", VEHL_ENOMEM);
  }
  /* position of each coarse arc in the coarse system */
  for (size_t j = 0; j < c->N; j++) w->cpos[j] = -1;
  for (size_t jj = 0; jj + 2 < c->last_m; jj++) w->cpos[c->idx[jj]] = (long)jj;
  /* right-hand side (as in the dense path) and the row coefficients */
  double *dA = w->tmp, *MdA = w->tmp2;
  for (size_t i = 0; i < N; i++) dA[i] = w->act[i] ? -w->x[i] : 0.0;
  vehl_operator_apply(w->opM, dA, MdA);
  for (size_t i = 0; i < N; i++) MdA[i] *= f;
  double *b = w->kV + (size_t)(KRYLOV_M + 1) * m; /* basis: columns 0..M; rhs: M+1; spare: M+2 */
  const double *h = w->h, *x = w->x, *col = vehl_operator_column(w->opM);
  for (size_t ii = 0; ii < n; ii++) {
    size_t i = w->idx[ii], ip = (i + 1) % N, im = (i + N - 1) % N;
    double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
    double cp = sg * K * hp * hp * hp / dth, cm = sg * K * hm * hm * hm / dth;
    double ap = 0.5 * (-3 * K * hp * hp * (x[ip] - x[i]) / dth + 1);
    double am = 0.5 * (-3 * K * hm * hm * (x[i] - x[im]) / dth + 1);
    double *k = w->kc + 9 * ii;
    k[0] = -cp; k[1] = cp + cm; k[2] = -cm;
    k[3] = sg * ap; k[4] = sg * (ap - am); k[5] = -sg * am;
    k[6] = -(k[3] * w->cs[ip] + k[4] * w->cs[i] + k[5] * w->cs[im]);
    k[7] = -(k[3] * w->sn[ip] + k[4] * w->sn[i] + k[5] * w->sn[im]);
    k[8] = k[1] + f * (k[3] * col[1] + k[4] * col[0] + k[5] * col[N - 1]); /* diagonal */
    b[ii] = -w->r[i] - (k[0] * dA[ip] + k[1] * dA[i] + k[2] * dA[im] + k[3] * MdA[ip] +
                        k[4] * MdA[i] + k[5] * MdA[im]);
  }
  double bx = -w->phi[N], by = -w->phi[N + 1];
  for (size_t i = 0; i < N; i++)
    if (w->act[i]) { bx -= 0.5 * dth * w->cs[i] * dA[i]; by -= 0.5 * dth * w->sn[i] * dA[i]; }
  b[n] = bx;
  b[n + 1] = by;
  /* GMRES(KRYLOV_M), right preconditioning, modified Gram-Schmidt, Givens rotations */
  double *xs = w->kx, *wv = w->kw, *zt = w->kt;
  memset(xs, 0, m * sizeof(double));
  double H[(KRYLOV_M + 1) * KRYLOV_M], cs[KRYLOV_M], sn[KRYLOV_M], g[KRYLOV_M + 1];
  double bn = 0;
  for (size_t i = 0; i < m; i++) bn += b[i] * b[i];
  bn = sqrt(bn);
  const double rtol = 1e-10;
  int st = VEHL_EMAXITER;
  for (int rs = 0; rs < KRYLOV_RESTARTS && bn > 0; rs++) {
    /* r = b - J xs */
    double *V0 = w->kV;
    kry_matvec(w, n, xs, wv);
    double beta = 0;
    for (size_t i = 0; i < m; i++) { V0[i] = b[i] - wv[i]; beta += V0[i] * V0[i]; }
    beta = sqrt(beta);
    if (beta <= rtol * bn) { st = VEHL_SUCCESS; break; }
    for (size_t i = 0; i < m; i++) V0[i] /= beta;
    memset(g, 0, sizeof g);
    g[0] = beta;
    int j = 0;
    for (; j < KRYLOV_M; j++) {
      double *Vj = w->kV + (size_t)j * m, *Vn = w->kV + (size_t)(j + 1) * m;
      kry_precond(w, n, Vj, zt);
      kry_matvec(w, n, zt, Vn);
      w->krylov_its++;
      for (int i = 0; i <= j; i++) {
        const double *Vi = w->kV + (size_t)i * m;
        double s = 0;
        for (size_t q = 0; q < m; q++) s += Vi[q] * Vn[q];
        H[i * KRYLOV_M + j] = s;
        for (size_t q = 0; q < m; q++) Vn[q] -= s * Vi[q];
      }
      double hn = 0;
      for (size_t q = 0; q < m; q++) hn += Vn[q] * Vn[q];
      hn = sqrt(hn);
      H[(j + 1) * KRYLOV_M + j] = hn;
      if (hn > 0) for (size_t q = 0; q < m; q++) Vn[q] /= hn;
      for (int i = 0; i < j; i++) { /* apply the previous rotations */
        double a = H[i * KRYLOV_M + j], bb = H[(i + 1) * KRYLOV_M + j];
        H[i * KRYLOV_M + j] = cs[i] * a + sn[i] * bb;
        H[(i + 1) * KRYLOV_M + j] = -sn[i] * a + cs[i] * bb;
      }
      double a = H[j * KRYLOV_M + j], bb = H[(j + 1) * KRYLOV_M + j], d = hypot(a, bb);
      cs[j] = d > 0 ? a / d : 1;
      sn[j] = d > 0 ? bb / d : 0;
      H[j * KRYLOV_M + j] = d;
      H[(j + 1) * KRYLOV_M + j] = 0;
      g[j + 1] = -sn[j] * g[j];
      g[j] = cs[j] * g[j];
      if (fabs(g[j + 1]) <= rtol * bn) { j++; st = VEHL_SUCCESS; break; }
    }
    /* y = H^{-1} g, xs += M^{-1} (V y) */
    double y[KRYLOV_M];
    for (int i = j - 1; i >= 0; i--) {
      double s = g[i];
      for (int k2 = i + 1; k2 < j; k2++) s -= H[i * KRYLOV_M + k2] * y[k2];
      y[i] = s / H[i * KRYLOV_M + i];
    }
    memset(wv, 0, m * sizeof(double));
    for (int i = 0; i < j; i++) {
      const double *Vi = w->kV + (size_t)i * m;
      for (size_t q = 0; q < m; q++) wv[q] += y[i] * Vi[q];
    }
    kry_precond(w, n, wv, zt);
    for (size_t q = 0; q < m; q++) xs[q] += zt[q];
    if (st == VEHL_SUCCESS) break;
  }
  w->stats.linear_solves++;
  for (size_t i = 0; i < N; i++) w->dx[i] = dA[i];
  for (size_t ii = 0; ii < n; ii++) w->dx[w->idx[ii]] = xs[ii];
  w->dx[N] = xs[n];
  w->dx[N + 1] = xs[n + 1];
  if (w->opt.verbose)
    fprintf(stderr, "  krylov: %zu GMRES iterations so far, %s\n", w->krylov_its,
            st == VEHL_SUCCESS ? "converged" : "not converged: dense fallback");
  return st;
}

/* Assemble and solve the reduced Newton system at w->x; the full step goes to w->dx. */
static int newton_direction(vehl_workspace *w)
{
  const size_t N = w->N;
  const int ehl = w->par.mode == VEHL_MODE_EHL;
  const double f = w->ps / w->par.c; /* Mt = f * Mext */
  const int soft = !vehl_operator_is_zero(w->opM);
  size_t n = 0;
  for (size_t i = 0; i < N; i++) {
    if (ehl && i == w->supply) w->act[i] = 1;
    else if (ehl && w->par.cavitation != VEHL_CAV_REYNOLDS) w->act[i] = 0;
    else w->act[i] = w->x[i] <= w->r[i] / w->d[i];
  }
  if (ehl && w->lcp_predict && w->par.cavitation == VEHL_CAV_REYNOLDS) {
    lcp_solve(w, w->h, w->act, NULL);
    w->act[w->supply] = 1;
  }
  w->set_changed = 0;
  for (size_t i = 0; i < N; i++) {
    if (!w->act[i]) w->idx[n++] = i;
    if (w->act[i] != w->act_prev[i]) w->set_changed = 1;
    w->act_prev[i] = w->act[i];
  }
  w->stats.active = N - n;
  const int pe = w->par.prescribe_e;
  const size_t m = pe ? n : n + 2;
  if (ehl && !pe && w->pc && soft) {
    int sk = krylov_direction(w, n);
    if (sk == VEHL_SUCCESS || sk == VEHL_ENOMEM) return sk;
    /* GMRES did not reach its tolerance: this and the following steps go dense */
    w->pc = NULL;
  }
  int st = ensure_dense(w, m);
  if (st) return st;
  double *A = w->A, *b = w->b;
  memset(A, 0, m * m * sizeof(double));
  /* delta_A = -x on active arcs: its effect goes to the right-hand side */
  double *dA = w->tmp, *MdA = w->tmp2;
  int any = 0;
  for (size_t i = 0; i < N; i++) {
    dA[i] = w->act[i] ? -w->x[i] : 0.0;
    any |= dA[i] != 0.0;
  }
  if (any && soft) vehl_operator_apply(w->opM, dA, MdA);
  else memset(MdA, 0, N * sizeof(double));
  for (size_t i = 0; i < N; i++) MdA[i] *= f;

  if (ehl) {
    const double K = w->K, sg = w->sg, dth = w->dth;
    const double *h = w->h, *x = w->x;
    for (size_t ii = 0; ii < n; ii++) {
      size_t i = w->idx[ii];
      size_t ip = (i + 1) % N, im = (i + N - 1) % N;
      double hp = 0.5 * (h[i] + h[ip]), hm = 0.5 * (h[i] + h[im]);
      double cp = sg * K * hp * hp * hp / dth, cm = sg * K * hm * hm * hm / dth; /* > 0 */
      double ap = 0.5 * (-3 * K * hp * hp * (x[ip] - x[i]) / dth + 1);
      double am = 0.5 * (-3 * K * hm * hm * (x[i] - x[im]) / dth + 1);
      double Dp = sg * ap, D0 = sg * (ap - am), Dm = -sg * am; /* dr_i/dh_{ip,i,im} */
      /* stencil part (dr/dp at fixed h) */
      double tp = -cp, t0 = cp + cm, tm = -cm;
      /* rhs: -r_i - J_i . delta_A */
      double Jd = tp * dA[ip] + t0 * dA[i] + tm * dA[im] + Dp * MdA[ip] + D0 * MdA[i] +
                  Dm * MdA[im];
      b[ii] = -w->r[i] - Jd;
      for (size_t kk = 0; kk < n; kk++) {
        size_t k = w->idx[kk];
        double v = 0;
        if (soft) {
          v = f * (Dp * w->Mext[N + ip - k] + D0 * w->Mext[N + i - k] + Dm * w->Mext[N + im - k]);
        }
        if (k == ip) v += tp;
        if (k == i) v += t0;
        if (k == im) v += tm;
        A[kk * m + ii] = v;
      }
      if (pe) continue;
      A[n * m + ii] = -(Dp * w->cs[ip] + D0 * w->cs[i] + Dm * w->cs[im]);
      A[(n + 1) * m + ii] = -(Dp * w->sn[ip] + D0 * w->sn[i] + Dm * w->sn[im]);
    }
  } else {
    for (size_t ii = 0; ii < n; ii++) {
      size_t i = w->idx[ii];
      b[ii] = -w->h[i] - MdA[i];
      for (size_t kk = 0; kk < n; kk++) A[kk * m + ii] = f * w->Mext[N + i - w->idx[kk]];
      if (pe) continue;
      A[n * m + ii] = -w->cs[i];
      A[(n + 1) * m + ii] = -w->sn[i];
    }
  }
  /* load rows */
  if (pe) goto solve;
  double bx = -w->phi[N], by = -w->phi[N + 1];
  for (size_t i = 0; i < N; i++)
    if (w->act[i]) { bx -= 0.5 * w->dth * w->cs[i] * dA[i]; by -= 0.5 * w->dth * w->sn[i] * dA[i]; }
  for (size_t kk = 0; kk < n; kk++) {
    size_t k = w->idx[kk];
    A[kk * m + n] = 0.5 * w->dth * w->cs[k];
    A[kk * m + n + 1] = 0.5 * w->dth * w->sn[k];
  }
  b[n] = bx;
  b[n + 1] = by;
solve:;
  /* _work: no NaN scan of the matrix (the residual test catches non-finite states) */
  lapack_int info = LAPACKE_dgesv_work(LAPACK_COL_MAJOR, (lapack_int)m, 1, A, (lapack_int)m,
                                       w->ipiv, b, (lapack_int)m);
  w->stats.linear_solves++;
  w->last_m = info == 0 ? m : 0;
  if (info != 0)
    VEHL_ERRORF(VEHL_ESING, "Newton system singular (LAPACK dgesv info = %d, %zu pressurised arcs)",
                (int)info, n);
  for (size_t i = 0; i < N; i++) w->dx[i] = dA[i];
  for (size_t ii = 0; ii < n; ii++) w->dx[w->idx[ii]] = b[ii];
  w->dx[N] = pe ? 0.0 : b[n];
  w->dx[N + 1] = pe ? 0.0 : b[n + 1];
  return VEHL_SUCCESS;
}

#define VEHL_WATCHDOG 8
static void accept_trial(vehl_workspace *w, double alpha)
{
  double *t = w->x; w->x = w->xt; w->xt = t;
  w->mem[w->imem] = w->merit;
  w->imem = (w->imem + 1) % VEHL_NM_MEMORY;
  if (w->nmem < VEHL_NM_MEMORY) w->nmem++;
  refresh(w);
  w->stats.iterations++;
  if (w->stats.nhistory < VEHL_HISTORY_MAX) w->stats.history[w->stats.nhistory++] = w->resid;
  w->stats.residual = w->resid;
  if (w->merit < w->best_merit) {
    w->best_merit = w->merit;
    memcpy(w->xbest, w->x, (w->N + 2) * sizeof(double));
    w->watch = 0;
  } else if (w->set_changed && w->watch < VEHL_WATCHDOG && w->set_resets < 4 * VEHL_WATCHDOG) {
    /* a step that changed the active set is combinatorial progress (the active-set iteration
       of an M-matrix complementarity problem terminates), even when the merit rose; capped,
       because the coupled problem is not an M-matrix one and its sets can cycle */
    w->watch = 0;
    w->set_resets++;
  }
  if (w->opt.verbose)
    fprintf(stderr, "  newton %zu: |F| = %.3e alpha = %g active = %zu%s\n", w->stats.iterations,
            w->resid, alpha, w->stats.active, w->lcp_predict ? "" : " (plain active set)");
}

/* Globalisation. Semismooth Newton on the min-function converges fast with full steps, but a
   full step that moves a cavitation front raises the min-residual at the front for one
   iteration, so a monotone line search cuts such steps to nothing (measured: thousands of
   iterations instead of tens). A watchdog therefore takes full steps while the best merit keeps
   improving within VEHL_WATCHDOG iterations; otherwise it returns to the best state and uses a
   non-monotone backtracking search (reference: the largest of the last merits). */
static int line_search(vehl_workspace *w)
{
  const size_t N = w->N;
  const int ehl = w->par.mode == VEHL_MODE_EHL;
  if (w->watch < VEHL_WATCHDOG) {
    for (size_t i = 0; i < N + 2; i++) w->xt[i] = w->x[i] + w->dx[i];
    film(w, w->xt, w->ht);
    if (!ehl || hmin_of(w->ht, N) > 0) {
      double mt = residual(w, w->xt, w->ht, w->phit, 0, NULL);
      if (isfinite(mt)) {
        w->watch++;
        accept_trial(w, 1.0);
        return VEHL_SUCCESS;
      }
    }
  } else if (w->watch == VEHL_WATCHDOG && w->best_merit < w->merit) {
    /* the full steps went nowhere: back to the best state, then monotone-ish steps */
    memcpy(w->x, w->xbest, (N + 2) * sizeof(double));
    refresh(w);
    reset_memory(w);
    w->watch++;
    return newton_direction(w) ? VEHL_ESTALL : line_search(w);
  }
  double alpha = 1.0;
  for (int ls = 0; ls < 30; ls++, alpha *= 0.5) {
    for (size_t i = 0; i < N + 2; i++) w->xt[i] = w->x[i] + alpha * w->dx[i];
    film(w, w->xt, w->ht);
    if (ehl && !(hmin_of(w->ht, N) > 0)) continue;
    double mt = residual(w, w->xt, w->ht, w->phit, 0, NULL);
    double mref = w->merit;
    for (size_t k = 0; k < w->nmem; k++) mref = fmax(mref, w->mem[k]);
    if (isfinite(mt) && (mt <= (1 - 1e-4 * alpha) * mref || mt < 1e-30)) {
      accept_trial(w, alpha);
      return VEHL_SUCCESS;
    }
  }
  return VEHL_ESTALL;
}

int vehl_solver_iterate(vehl_workspace *w)
{
  if (!w || !w->planned) VEHL_ERROR("iterate: workspace not planned", VEHL_EINVAL);
  /* first with the active set predicted by the fixed-film LCP, then (if the merit does not
     decrease along it) with the plain semismooth (min-rule) set */
  int st = VEHL_ESTALL;
  for (int pass = 0; pass < 2 && st == VEHL_ESTALL; pass++) {
    w->lcp_predict = pass == 0;
    st = newton_direction(w);
    if (st) break;
    st = line_search(w);
  }
  w->lcp_predict = 1;
  w->stats.residual = w->resid;
  return st;
}

/* The scaled residual cannot go below round-off: in dry mode the gap (in units of c, terms of
   size 1 + |e|/c) is divided by the one-arc compliance d0, which is tiny for light loads or
   fine grids; the test accepts 64 eps (1 + |e|/c) / d0 as the floor (reported in the stats). */
static double residual_floor(const vehl_workspace *w)
{
  if (w->par.mode != VEHL_MODE_DRY) return 0.0;
  const size_t N = w->N;
  const double d0 = w->ps / w->par.c * vehl_operator_column(w->opM)[0];
  return 64 * DBL_EPSILON * (1 + hypot(w->x[N], w->x[N + 1])) / d0;
}

int vehl_solver_test(const vehl_workspace *w, double tol)
{
  return w->resid <= fmax(tol, residual_floor(w)) ? VEHL_SUCCESS : VEHL_CONTINUE;
}
double vehl_solver_residual(const vehl_workspace *w) { return w->resid; }
const vehl_stats *vehl_solver_stats(const vehl_workspace *w) { return &w->stats; }
double *vehl_solver_state(vehl_workspace *w) { return w->x; }
void vehl_solver_sequencing(vehl_workspace *w, int on) { w->no_sequence = !on; }
void vehl_solver_krylov(vehl_workspace *w, int on) { w->no_krylov = !on; }
size_t vehl_solver_krylov_iterations(const vehl_workspace *w) { return w->krylov_its; }

/* Newton to tolerance at the current load; returns 0, VEHL_EMAXITER or VEHL_ESTALL. */
static int newton_n(vehl_workspace *w, size_t max_iter)
{
  reset_watch(w);
  for (size_t it = 0; it < max_iter; it++) {
    if (vehl_solver_test(w, w->opt.tol) == VEHL_SUCCESS) return VEHL_SUCCESS;
    int st = vehl_solver_iterate(w);
    if (st) return st;
  }
  return vehl_solver_test(w, w->opt.tol) == VEHL_SUCCESS ? VEHL_SUCCESS : VEHL_EMAXITER;
}

static int newton(vehl_workspace *w) { return newton_n(w, w->opt.max_iter); }
#define VEHL_SEQ_MIN 128
#define VEHL_NK_MIN 1024 /* from here on Newton-Krylov beats the dense reduced LU (measured: equal at
                            512, 1.7x faster at 1024, 40x at 16384) */
#define VEHL_STEP_ITER 12

static int validity(vehl_workspace *w, int report)
{
  const size_t N = w->N;
  if (w->par.mode != VEHL_MODE_EHL) return VEHL_SUCCESS;
  double hm = hmin_of(w->h, N);
  double e = hypot(w->x[N], w->x[N + 1]) * w->par.c;
  if (hm < w->opt.h_min_valid) {
    if (report)
      vehl_errorf(__FILE__, __LINE__, VEHL_ENOFILM,
                  "the film cannot carry the load: h_min/c = %.3g < h_min_valid = %.3g at W = %g "
                  "N/m (Hersey H = %.3g, u_bar = %.3g m/s)", hm, w->opt.h_min_valid, w->par.W,
                  w->par.eta * w->ubar * w->par.R_B / w->par.W, w->ubar);
    return VEHL_ENOFILM;
  }
  if (e > w->opt.e_max_valid * w->par.R_B) {
    if (report)
      vehl_errorf(__FILE__, __LINE__, VEHL_EOUTOFMODEL,
                  "eccentricity e/R_B = %.3g exceeds the small-gap model's e_max_valid = %.3g",
                  e / w->par.R_B, w->opt.e_max_valid);
    return VEHL_EOUTOFMODEL;
  }
  return VEHL_SUCCESS;
}

static void report_stop(vehl_workspace *w, int st, const char *where)
{
  if (st == VEHL_ENOFILM || st == VEHL_EOUTOFMODEL || st < 0) return; /* already reported */
  vehl_errorf(__FILE__, __LINE__, st,
              "%s: %s after %zu Newton iterations, %zu continuation steps, residual %.3e "
              "(tol %.1e) at W = %g N/m", where, vehl_strerror(st), w->stats.iterations,
              w->stats.steps, w->resid, w->opt.tol, w->par.W);
}

/* Load continuation from the current state at load W0 up to W1: geometric steps, adaptive,
   with a secant predictor in log W (the state is extrapolated from the last two converged
   loads), halving the log-step on failure. */
static int continuation(vehl_workspace *w, double W0, double W1)
{
  const size_t N = w->N;
  double *save = malloc((N + 2) * sizeof(double)), *prev = malloc((N + 2) * sizeof(double));
  if (!save || !prev) { free(save); free(prev); VEHL_ERROR("continuation: out of memory", VEHL_ENOMEM); }
  double Wc = W0, Wp = 0, rho = 2.0;
  int st = VEHL_SUCCESS;
  const double angle = w->par.load_angle;
  while (Wc < W1 * (1 - 1e-14)) {
    if (w->stats.steps >= w->opt.max_steps) { st = VEHL_EMAXITER; break; }
    memcpy(save, w->x, (N + 2) * sizeof(double));
    double Wn = fmin(Wc * rho, W1);
    if (Wp > 0) { /* secant predictor */
      double s = log(Wn / Wc) / log(Wc / Wp);
      for (size_t i = 0; i < N + 2; i++) w->x[i] += s * (w->x[i] - prev[i]);
      for (size_t i = 0; i < N; i++) if (w->x[i] < 0) w->x[i] = 0;
    }
    set_load(w, Wn, angle);
    refresh(w);
    if (w->par.mode == VEHL_MODE_EHL && !(hmin_of(w->h, N) > 0)) { /* predictor overshot */
      memcpy(w->x, save, (N + 2) * sizeof(double));
      refresh(w);
    }
    w->stats.steps++;
    /* an intermediate load only has to be good enough to start the next one: a short Newton
       budget, and a failed step is halved rather than fought for (a step that converges takes
       5-10 iterations; one that does not can burn the whole budget) */
    st = newton_n(w, rho < 1.1 ? 3 * VEHL_STEP_ITER : VEHL_STEP_ITER); /* hard steps: more */
    if (st == VEHL_SUCCESS) st = validity(w, 0);
    if (w->opt.verbose)
      fprintf(stderr, " continuation W %.6g -> %.6g: status %d, h_min/c %.3g\n", Wc, Wn, st,
              hmin_of(w->h, N));
    if (st == VEHL_SUCCESS) {
      memcpy(prev, save, (N + 2) * sizeof(double));
      Wp = Wc;
      Wc = Wn;
      rho = fmin(rho * rho, 2.0);
      continue;
    }
    if (st < 0 && st != VEHL_ESING) break;
    /* failed: back to the last good state with a smaller step */
    memcpy(w->x, save, (N + 2) * sizeof(double));
    set_load(w, Wc, angle);
    refresh(w);
    rho = sqrt(rho);
    if (rho < 1.0 + 1e-3) {
      if (st == VEHL_ENOFILM || st == VEHL_EOUTOFMODEL) {
        set_load(w, Wn, angle);
        refresh(w);
        newton(w);
        validity(w, 1);
      }
      break;
    }
    st = VEHL_CONTINUE;
  }
  free(save);
  free(prev);
  if (st == VEHL_CONTINUE) st = VEHL_SUCCESS;
  return st;
}

static int finish(vehl_workspace *w, int st, vehl_result *res, const char *where)
{
  if (st == VEHL_SUCCESS) st = validity(w, 1);
  if (st != VEHL_SUCCESS) report_stop(w, st, where);
  w->stats.status = st;
  w->stats.residual = w->resid;
  if (res) {
    res->stats = w->stats;
    if (st == VEHL_SUCCESS) {
      int s2 = vehl_solver_result(w, res);
      if (s2) return s2;
    }
  }
  return st;
}

int vehl_solve(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
               vehl_result *res)
{
  if (!w) VEHL_ERROR("workspace is NULL", VEHL_EINVAL);
  if (res && res->N != w->N) VEHL_ERROR("result allocated for another N", VEHL_EINVAL);
  int st = plan(w, par, opt);
  if (st) return st;
  if (par->prescribe_e) {
    if (par->mode == VEHL_MODE_DRY) guess_dry(w);
    else guess_rigid(w, 0.5);
    w->x[w->N] = par->ex / par->c;
    w->x[w->N + 1] = par->ey / par->c;
    refresh(w);
    st = newton(w);
    return finish(w, st, res, "prescribed-eccentricity solve");
  }
  if (par->mode == VEHL_MODE_DRY) {
    /* a guess from the closed form, then (if that fails) from deep to shallow rigid
       interference: the active-set iteration shrinks an oversized contact arc only slowly */
    guess_dry_hertz(w);
    refresh(w);
    st = newton(w);
    for (double depth = 0.02; st != VEHL_SUCCESS && depth > 1e-7; depth *= 0.1) {
      guess_dry_depth(w, depth);
      refresh(w);
      st = newton(w);
    }
    return finish(w, st, res, "dry contact");
  }
  /* grid sequencing: on a fine grid, solve on half the arcs first (recursively, down to
     VEHL_SEQ_MIN) and start from that solution, each arc's pressure repeated on its two
     halves; the fine Newton then needs a few iterations instead of a whole continuation
     (measured: N = 4096, Fig. 2 case, 26 s cold, about 1 s sequenced). Falls back to the
     continuation below if the fine Newton does not converge. */
  if (w->N >= 2 * VEHL_SEQ_MIN && w->N % 2 == 0 && !w->no_sequence) {
    const size_t N = w->N, Nc = N / 2;
    vehl_params pc = *par;
    pc.N = Nc;
    /* the finest level decides where the dense LU that preconditions the Krylov levels sits:
       at most 16 times coarser than the top grid (the preconditioner degrades with the ratio) */
    const size_t dense_max = w->dense_max ? w->dense_max
                             : (N / 16 > VEHL_NK_MIN / 2 ? N / 16 : VEHL_NK_MIN / 2);
    vehl_workspace *wc = vehl_workspace_alloc(Nc);
    if (wc) { wc->seq_inner = 1; wc->dense_max = dense_max; wc->no_krylov = w->no_krylov; }
    int sc = wc ? vehl_solve(wc, &pc, &w->opt, NULL) : VEHL_ENOMEM;
    if (sc == VEHL_SUCCESS) {
      for (size_t i = 0; i < N; i++) w->x[i] = wc->x[i / 2];
      w->x[N] = wc->x[Nc];
      w->x[N + 1] = wc->x[Nc + 1];
      w->stats.iterations += wc->stats.iterations;
      w->stats.linear_solves += wc->stats.linear_solves;
      w->stats.steps += wc->stats.steps;
      /* large grids: Newton-Krylov, preconditioned by the LU of the nearest coarser level that
         solved densely (kept alive with its chain) */
      vehl_workspace_free(w->keep);
      w->keep = NULL;
      w->pc = NULL;
      const vehl_workspace *lu = wc->pc ? wc->pc : wc;
      if (N > dense_max && !w->no_krylov && lu->last_m > 2) {
        w->keep = wc;
        w->pc = (vehl_workspace *)lu;
      }
      refresh(w);
      st = newton(w);
      if (st == VEHL_SUCCESS && validity(w, 0) == VEHL_SUCCESS) {
        if (!w->keep) vehl_workspace_free(wc);
        return finish(w, st, res, "EHL solve");
      }
      if (w->keep) { w->keep = NULL; w->pc = NULL; }
    }
    vehl_workspace_free(wc);
    if (w->seq_inner) return VEHL_ESTALL; /* the finest level runs the one continuation */
    if (w->opt.verbose) fprintf(stderr, " grid sequencing from N = %zu failed: continuation\n", Nc);
    memset(&w->stats, 0, sizeof w->stats);
  }
  /* start where the rigid bearing would run at eps = EPS0 (half-Sommerfeld estimate; the rigid
     Newton converges from the Gumbel guess in a few steps at any eps), then continue in load.
     A larger EPS0 skips light-load steps whose pressurised arc (dense system) is largest. */
  double W0 = fmin(par->W, rigid_capacity(w, 0.8));
  /* a soft body already deforms at the starting load: if the rigid start fails there, start
     again at a quarter of the load (a stiffer-looking problem) */
  for (int attempt = 0; attempt < 6; attempt++, W0 *= 0.25) {
    double EPS0 = 0.8;
    if (W0 < rigid_capacity(w, EPS0)) { /* light load: the rigid eps that carries it */
      double lo = 1e-3, hi = EPS0;
      for (int k = 0; k < 60; k++) {
        double mid = 0.5 * (lo + hi);
        if (rigid_capacity(w, mid) < W0) lo = mid; else hi = mid;
      }
      EPS0 = 0.5 * (lo + hi);
    }
    set_load(w, W0, par->load_angle);
    guess_rigid(w, EPS0);
    refresh(w);
    w->stats.steps++;
    st = newton(w);
    if (st == VEHL_SUCCESS || st < 0 || vehl_operator_is_zero(w->opM)) break;
  }
  if (st == VEHL_SUCCESS && W0 < par->W) st = continuation(w, W0, par->W);
  return finish(w, st, res, "EHL solve");
}

int vehl_solve_warm(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                    vehl_result *res)
{
  if (!w) VEHL_ERROR("workspace is NULL", VEHL_EINVAL);
  if (!w->planned) return vehl_solve(w, par, opt, res);
  const size_t N = w->N;
  double *save = malloc((N + 2) * sizeof(double));
  if (!save) VEHL_ERROR("warm start: out of memory", VEHL_ENOMEM);
  memcpy(save, w->x, (N + 2) * sizeof(double));
  const double Wprev = w->par.W;
  int st = plan(w, par, opt);
  if (st) { free(save); return st; }
  memcpy(w->x, save, (N + 2) * sizeof(double));
  free(save);
  /* keep the old pressure scale: pt scales with 1/p_s */
  for (size_t i = 0; i < N; i++) w->x[i] *= Wprev / par->W;
  refresh(w);
  /* a warm start that converges does so in a handful of iterations: a short budget, then the
     sequenced cold solve */
  st = newton_n(w, 2 * VEHL_STEP_ITER);
  if (st == VEHL_SUCCESS && validity(w, 0) == VEHL_SUCCESS) return finish(w, st, res, "warm solve");
  return vehl_solve(w, par, opt, res);
}

vehl_result *vehl_result_alloc(size_t N)
{
  vehl_result *r = calloc(1, sizeof *r);
  if (!r) return NULL;
  r->N = N;
  double **arr[] = {&r->theta, &r->p, &r->h, &r->uB, &r->uJ, &r->tauB, &r->tauJ};
  for (size_t k = 0; k < sizeof arr / sizeof *arr; k++) {
    *arr[k] = calloc(N, sizeof(double));
    if (!*arr[k]) { vehl_result_free(r); return NULL; }
  }
  return r;
}

void vehl_result_free(vehl_result *r)
{
  if (!r) return;
  free(r->theta); free(r->p); free(r->h); free(r->uB); free(r->uJ); free(r->tauB); free(r->tauJ);
  free(r);
}

/* vertex of the parabola through (-1, a), (0, b), (1, c): offset and value */
static void parabola(double a, double b, double c, double *off, double *val)
{
  double den = a - 2 * b + c;
  if (den == 0) { *off = 0; *val = b; return; }
  double d = 0.5 * (a - c) / den;
  if (d > 0.5) d = 0.5;
  if (d < -0.5) d = -0.5;
  *off = d;
  *val = b - 0.25 * (a - c) * d;
}

/* Post-processing, paper Eqs. 16-19 (MODEL.md s. 5); all surface integrals use the film arc
   length s = R_B theta of Eq. 14, so that the discrete power balance is exact. */
int vehl_solver_result(vehl_workspace *w, vehl_result *res)
{
  const size_t N = w->N;
  const vehl_params *P = &w->par;
  const double RB = P->R_B, RJ = P->R_B - P->c, c = P->c, dth = w->dth, ds = RB * dth;
  const double vB = P->omega_B * RB, vJ = P->omega_J * RJ;
  const int ehl = P->mode == VEHL_MODE_EHL;
  for (size_t i = 0; i < N; i++) {
    res->theta[i] = w->th[i];
    res->p[i] = w->ps * w->x[i];
    if (P->cavitation == VEHL_CAV_GUMBEL && res->p[i] < 0) res->p[i] = 0;
    res->h[i] = c * w->h[i];
  }
  vehl_operator_apply(w->opB, res->p, res->uB);
  vehl_operator_apply(w->opJ, res->p, res->uJ);
  res->ex = c * w->x[N];
  res->ey = c * w->x[N + 1];
  res->eps = hypot(w->x[N], w->x[N + 1]);
  res->attitude = remainder(atan2(res->ey, res->ex) - P->load_angle, 2 * M_PI);
  res->u_bar = w->ubar;
  res->hersey = ehl ? P->eta * w->ubar * RB / P->W : 0;
  /* extrema */
  size_t imin = 0, imax = 0;
  for (size_t i = 1; i < N; i++) {
    if (res->h[i] < res->h[imin]) imin = i;
    if (res->p[i] > res->p[imax]) imax = i;
  }
  double off, val;
  parabola(res->h[(imin + N - 1) % N], res->h[imin], res->h[(imin + 1) % N], &off, &val);
  res->h_min = val;
  res->theta_h_min = wrap(w->th[imin] + off * dth);
  parabola(res->p[(imax + N - 1) % N], res->p[imax], res->p[(imax + 1) % N], &off, &val);
  res->p_max = val;
  res->theta_p_max = wrap(w->th[imax] + off * dth);
  /* pressure force on the journal, and on the bearing (opposite) */
  double Fx = 0, Fy = 0;
  for (size_t i = 0; i < N; i++) { Fx -= res->p[i] * w->cs[i] * ds; Fy -= res->p[i] * w->sn[i] * ds; }
  res->Fp[0] = Fx;
  res->Fp[1] = Fy;
  /* shear (Eq. 18), Poiseuille part at the arc ends with the flux's film, Couette at centres */
  double TB = 0, TJ = 0, Dfilm = 0, Ftx = 0, Fty = 0;
  for (size_t i = 0; i < N; i++) {
    size_t ip = (i + 1) % N, im = (i + N - 1) % N;
    double hi = res->h[i];
    int film_here = P->couette_full || !ehl || !w->act[i] || i == w->supply || res->p[i] > 0;
    double couette = (ehl && film_here) ? P->eta * (vB - vJ) / hi : 0.0;
    double dpp = (res->p[ip] - res->p[i]) / ds, dpm = (res->p[i] - res->p[im]) / ds;
    double hp = 0.5 * (hi + res->h[ip]), hm = 0.5 * (hi + res->h[im]);
    double pois = ehl ? -0.25 * (hp * dpp + hm * dpm) : 0.0; /* -(h/2) dp/ds, mean of the ends */
    res->tauB[i] = pois - couette;
    res->tauJ[i] = pois + couette;
    if (ehl) {
      /* torque: Poiseuille at the end i+1/2 (counted once), Couette at the centre */
      TB += RB * (-0.5 * hp * dpp - couette) * ds;
      TJ += RJ * (-0.5 * hp * dpp + couette) * ds;
      Dfilm += (P->eta * (vB - vJ) * (vB - vJ) / hi * (film_here ? 1 : 0) +
                hp * hp * hp / (12 * P->eta) * dpp * dpp) * ds;
      Ftx += -res->tauJ[i] * w->sn[i] * ds;
      Fty += res->tauJ[i] * w->cs[i] * ds;
    }
  }
  res->Ft[0] = Ftx;
  res->Ft[1] = Fty;
  /* pressure torques on the deformed contours = hysteresis (Eq. 19, exact for arc-wise p) */
  double sB = 0, sJ = 0;
  if (!vehl_operator_is_zero(w->opB)) {
    vehl_operator_apply_edge(w->opB, res->p, w->tmp);
    for (size_t i = 0; i < N; i++) sB += res->p[i] * w->tmp[i];
  }
  if (!vehl_operator_is_zero(w->opJ)) {
    vehl_operator_apply_edge(w->opJ, res->p, w->tmp);
    for (size_t i = 0; i < N; i++) sJ += res->p[i] * w->tmp[i];
  }
  /* bearing: torque of p on the contour (R + u) e_r is -R int p u' dtheta; journal: +R int p u' */
  TB += -RB * sB;
  TJ += RJ * sJ;
  res->T_B = TB;
  res->T_J = TJ;
  res->T_J_O = TJ + res->ex * (Fy + Fty) - res->ey * (Fx + Ftx);
  res->P_vd_B = P->omega_B * RB * sB;
  res->P_vd_J = -P->omega_J * RJ * sJ; /* Eq. 19 with the inward displacement of the journal */
  res->P_in = -P->omega_B * TB - P->omega_J * TJ;
  res->D_film = Dfilm;
  /* resisting torque parameters: positive when the torque opposes the body's rotation; a body
     at rest is rated against the other body's rotation (Raimondi-Boyd) */
  double sBr = P->omega_B != 0 ? (P->omega_B > 0 ? 1 : -1) : -(P->omega_J >= 0 ? 1 : -1);
  double sJr = P->omega_J != 0 ? (P->omega_J > 0 ? 1 : -1) : -(P->omega_B >= 0 ? 1 : -1);
  res->chi_B = -sBr * TB / (P->W * RB);
  res->chi_J = -sJr * TJ / (P->W * RB);
  res->chi_vB = P->omega_B != 0 ? res->P_vd_B / (fabs(P->omega_B) * P->W * RB) : 0;
  res->chi_vJ = P->omega_J != 0 ? res->P_vd_J / (fabs(P->omega_J) * P->W * RB) : 0;
  /* the n = 1 part of the dissipation: 2 pi R |P_1|^2 (-2 Im gt_1) with P_1 the first Fourier
     coefficient of the arc-wise pressure (MODEL.md s. 3: the hysteresis of the rotating net
     force, a rigid translation of the body that lags the force) */
  {
    double complex P1 = 0;
    for (size_t i = 0; i < N; i++) P1 += res->p[i] * cexp(-I * w->th[i]);
    P1 *= sin(M_PI / N) / M_PI; /* (1/N) sinc(pi/N) */
    const double a2 = creal(P1) * creal(P1) + cimag(P1) * cimag(P1);
    const double LrefB = P->n1 == VEHL_N1_PAPER ? 1.0 : P->housing_radius;
    const double LrefJ = P->n1 == VEHL_N1_PAPER ? 1.0 : RJ;
    double complex gB = vehl_kernel_g(P->bearing_kernel, 1, P->bearing.nu, RB, LrefB) *
                        vehl_material_compliance(&P->bearing, 1, P->omega_B);
    double complex gJ = vehl_kernel_g(VEHL_KERNEL_JOURNAL, 1, P->journal.nu, RJ, LrefJ) *
                        vehl_material_compliance(&P->journal, 1, P->omega_J);
    res->P_vd_B_n1 = P->omega_B * RB * 2 * M_PI * RB * a2 * (-2 * cimag(gB));
    res->P_vd_J_n1 = -P->omega_J * RJ * 2 * M_PI * RJ * a2 * (-2 * cimag(gJ));
    res->chi_vB_no_n1 = P->omega_B != 0 ? (res->P_vd_B - res->P_vd_B_n1) / (fabs(P->omega_B) * P->W * RB) : 0;
    res->chi_vJ_no_n1 = P->omega_J != 0 ? (res->P_vd_J - res->P_vd_J_n1) / (fabs(P->omega_J) * P->W * RB) : 0;
  }
  /* pressure resultant on the bearing and its moment arm about O */
  res->theta_app = wrap(atan2(-Fy, -Fx));
  res->arm = -RB * sB / hypot(Fx, Fy);
  /* flux in the full film, at arc ends between two pressurised (non-supply) arcs */
  res->q_film = 0;
  res->q_dev = 0;
  res->theta_film_end = NAN;
  if (ehl) {
    double qs = 0, qmin = INFINITY, qmax = -INFINITY;
    size_t nq = 0;
    for (size_t i = 0; i < N; i++) {
      size_t ip = (i + 1) % N;
      if (res->p[i] <= 0 || res->p[ip] <= 0 || i == w->supply || ip == w->supply) continue;
      double hp = 0.5 * (res->h[i] + res->h[ip]);
      double q = -hp * hp * hp / (12 * P->eta) * (res->p[ip] - res->p[i]) / ds + w->ubar * hp;
      qs += q; nq++;
      qmin = fmin(qmin, q); qmax = fmax(qmax, q);
    }
    if (nq) { res->q_film = qs / nq; res->q_dev = fmax(qmax - res->q_film, res->q_film - qmin); }
    /* film end: walk downstream (flow direction) from the peak to the first zero pressure */
    long step = w->sg > 0 ? 1 : -1;
    size_t i = imax;
    for (size_t k = 0; k < N; k++) {
      size_t j = (size_t)(((long)i + step + (long)N) % (long)N);
      if (res->p[j] <= 0) {
        if (j != w->supply && P->cavitation == VEHL_CAV_REYNOLDS)
          res->theta_film_end = wrap(0.5 * (w->th[i] + w->th[i] + step * dth));
        break;
      }
      i = j;
    }
  }
  /* dry mode: contact half-angle, from the contiguous loaded arcs lo..hi around the peak */
  res->contact_half_angle = 0;
  if (!ehl) {
    size_t ic = imax, lo = ic, hi = ic;
    while (res->p[(lo + N - 1) % N] > 0 && (ic + N - lo) % N < N / 2) lo = (lo + N - 1) % N;
    while (res->p[(hi + 1) % N] > 0 && (hi + N - ic) % N < N / 2) hi = (hi + 1) % N;
    /* the gap outside grows like (theta - a)^(3/2): a linear fit of g^(2/3) on the arcs 2..5
       beyond the edge, extrapolated to zero. Measured against the closed form (tests/test_dry.c)
       it scatters by about Delta/50 with the grid position of the edge; a quadratic fit of p^2
       inside (tried first) scattered by Delta/6. */
    double gedge[2];
    for (int side = 0; side < 2; side++) {
      size_t e0 = side ? hi : lo;
      long dir = side ? 1 : -1; /* outward */
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      int np = 0;
      for (long k = 2; k <= 5; k++) {
        size_t j = (size_t)(((long)e0 + dir * k + (long)N) % (long)N);
        double g = res->h[j];
        if (!(g > 0)) continue;
        double y = cbrt(g * g), x = (double)k;
        sx += x; sy += y; sxx += x * x; sxy += x * y; np++;
      }
      double t0 = 0.5;
      if (np >= 3) {
        double b = (np * sxy - sx * sy) / (np * sxx - sx * sx), a = (sy - b * sx) / np;
        if (b > 0) t0 = -a / b;
        if (!(t0 > -0.5 && t0 < 1.5)) t0 = 0.5;
      }
      gedge[side] = t0; /* arcs outward from the outermost contact arc */
    }
    /* width: centres lo..hi span (hi - lo) arcs; each edge lies t0 arcs beyond its end arc */
    res->contact_half_angle = 0.5 * ((double)((hi + N - lo) % N) + gedge[0] + gedge[1]) * dth;
  }
  return VEHL_SUCCESS;
}

/* Test hook: with the active set of the current state fixed, the Newton step dx solves
   J dx = -G(x) for the smooth residual G (p on active arcs, r on the others, load rows).
   Returns max_i |G_i(x + t dx) - (1 - t) G_i(x)| / max_i |G_i(x)|, which is O(t) when the
   assembled Jacobian is the derivative of G. */
double vehl_solver_jacobian_defect(vehl_workspace *w, double t)
{
  const size_t N = w->N;
  w->lcp_predict = 0;
  if (newton_direction(w)) return NAN;
  w->lcp_predict = 1;
  double *G0 = malloc((N + 2) * sizeof(double)), *G1 = malloc((N + 2) * sizeof(double));
  double *x1 = malloc((N + 2) * sizeof(double)), *h1 = malloc(N * sizeof(double));
  double *phi = malloc((N + 2) * sizeof(double));
  double *rs = malloc(N * sizeof(double)), *dsave = malloc(N * sizeof(double));
  memcpy(rs, w->r, N * sizeof(double));
  memcpy(dsave, w->d, N * sizeof(double));
  for (size_t i = 0; i < N; i++) G0[i] = w->act[i] ? w->x[i] : w->r[i];
  G0[N] = w->phi[N];
  G0[N + 1] = w->phi[N + 1];
  for (size_t i = 0; i < N + 2; i++) x1[i] = w->x[i] + t * w->dx[i];
  film(w, x1, h1);
  residual(w, x1, h1, phi, 1, NULL);
  for (size_t i = 0; i < N; i++) G1[i] = w->act[i] ? x1[i] : w->r[i];
  G1[N] = phi[N];
  G1[N + 1] = phi[N + 1];
  double num = 0, den = 0;
  for (size_t i = 0; i < N + 2; i++) {
    num = fmax(num, fabs(G1[i] - (1 - t) * G0[i]));
    den = fmax(den, fabs(G0[i]));
  }
  memcpy(w->r, rs, N * sizeof(double));
  memcpy(w->d, dsave, N * sizeof(double));
  free(G0); free(G1); free(x1); free(h1); free(phi); free(rs); free(dsave);
  return num / den;
}

/* ------------------------------------------------------------------------------------------
## Baseline: the paper's method (Section 2), for the benchmark

Dense influence matrices assembled element by element by quadrature of Eqs. 12-13
(vehl_dense_column, the material's history as printed or exact), the Reynolds equation solved
for the pressure at a given film (the fixed-film complementarity problem above), and the
under-relaxed fixed point between film and pressure with Aitken acceleration (Irons-Tuck),
inside a load balance on the journal centre (Broyden's method on the two load equations, the
initial Jacobian by finite differences; the paper does not say how it balances the load).
Same discretisation and the same stopping test as the Newton solver (vehl_solver_test on the
state (p, e)), so that differences are the method's.
------------------------------------------------------------------------------------------ */

vehl_baseline_opts vehl_baseline_opts_default(void)
{
  vehl_baseline_opts b;
  b.relax = 0.2;
  b.aitken = 1;
  b.max_iter = 2000;
  b.max_outer = 60;
  b.warm = 0;
  return b;
}

typedef struct {
  double *colM;   /* dense film compliance column (L_B - L_J) [m/Pa] */
  double *h, *hn, *r, *rp, *p, *u;
  size_t fp_iter, reynolds;
} bl_state;

/* dense circulant product u = C p (O(N^2), as the paper's matrix) */
static void dense_apply(const double *col, const double *p, double *u, size_t N)
{
  for (size_t i = 0; i < N; i++) {
    double s = 0;
    for (size_t k = 0; k <= i; k++) s += col[i - k] * p[k];
    for (size_t k = i + 1; k < N; k++) s += col[N + i - k] * p[k];
    u[i] = s;
  }
}

/* fixed point on the film at the journal centre e (scaled); leaves p (scaled) in b->p and the
   load residual in F[2] */
static int bl_inner(vehl_workspace *w, const vehl_baseline_opts *o, bl_state *b, const double e[2],
                    double F[2], double tol)
{
  const size_t N = w->N;
  const double f = w->ps / w->par.c;
  double om = o->relax, r0 = 0;
  /* start from the film of the current pressure */
  dense_apply(b->colM, b->p, b->u, N);
  for (size_t i = 0; i < N; i++) b->h[i] = 1 - e[0] * w->cs[i] - e[1] * w->sn[i] + f * b->u[i];
  for (size_t it = 0; it < o->max_iter; it++) {
    for (size_t i = 0; i < N; i++) if (!(b->h[i] > 0)) return VEHL_EDIVERGE;
    lcp_solve(w, b->h, w->act, b->p);
    b->reynolds++;
    b->fp_iter++;
    w->stats.iterations++;
    dense_apply(b->colM, b->p, b->u, N);
    double rn = 0, num = 0, den = 0;
    for (size_t i = 0; i < N; i++) {
      double ht = 1 - e[0] * w->cs[i] - e[1] * w->sn[i] + f * b->u[i];
      b->r[i] = ht - b->h[i];
      rn = fmax(rn, fabs(b->r[i]));
    }
    if (!isfinite(rn)) return VEHL_EDIVERGE;
    if (it == 0) r0 = rn;
    if (rn > 1e3 * r0 && rn > 1) return VEHL_EDIVERGE;
    if (rn <= tol) break;
    if (it + 1 == o->max_iter) return VEHL_EMAXITER;
    if (o->aitken && it > 0) { /* Irons-Tuck: om = -om (r_{n-1} . (r_n - r_{n-1})) / |r_n - r_{n-1}|^2 */
      for (size_t i = 0; i < N; i++) {
        double d = b->r[i] - b->rp[i];
        num += b->rp[i] * d;
        den += d * d;
      }
      if (den > 0) om = -om * num / den;
      if (!(fabs(om) < 10) || om == 0) om = o->relax;
    }
    memcpy(b->rp, b->r, N * sizeof(double));
    /* under-relaxed update, halved while it would close the film */
    double a = om;
    for (int k = 0; k < 40; k++, a *= 0.5) {
      int ok = 1;
      for (size_t i = 0; i < N && ok; i++) ok = b->h[i] + a * b->r[i] > 0;
      if (ok) break;
    }
    for (size_t i = 0; i < N; i++) b->h[i] += a * b->r[i];
  }
  double Lx = 0, Ly = 0;
  for (size_t i = 0; i < N; i++) { Lx += b->p[i] * w->cs[i]; Ly += b->p[i] * w->sn[i]; }
  F[0] = 0.5 * w->dth * Lx - w->wx;
  F[1] = 0.5 * w->dth * Ly - w->wy;
  return VEHL_SUCCESS;
}

/* load balance at the current load by Broyden on e, the inner fixed point at each e; on
   success the state (p, e) is in w->x */
static int bl_at_load(vehl_workspace *w, const vehl_baseline_opts *o, bl_state *b, double ex,
                      double ey, size_t *outer_total)
{
  const size_t N = w->N;
  double e[2] = {ex, ey}, F[2], B[4];
  const double itol = 1e-2 * w->opt.tol, de = 1e-6;
  int st = bl_inner(w, o, b, e, F, itol);
  double *psave = malloc(N * sizeof(double));
  if (!psave) VEHL_ERROR("baseline: out of memory", VEHL_ENOMEM);
  memcpy(psave, b->p, N * sizeof(double));
  for (int k = 0; k < 2 && !st; k++) { /* finite-difference Jacobian of the load residual */
    double e1[2] = {e[0], e[1]}, F1[2];
    e1[k] += de;
    st = bl_inner(w, o, b, e1, F1, itol);
    memcpy(b->p, psave, N * sizeof(double));
    B[0 + k] = (F1[0] - F[0]) / de;
    B[2 + k] = (F1[1] - F[1]) / de;
  }
  free(psave);
  size_t outer = 0;
  for (; !st; outer++) {
    w->stats.steps++;
    /* the Newton solver's stopping test at (p, e) */
    memcpy(w->x, b->p, N * sizeof(double));
    w->x[N] = e[0];
    w->x[N + 1] = e[1];
    refresh(w);
    if (w->stats.nhistory < VEHL_HISTORY_MAX) w->stats.history[w->stats.nhistory++] = w->resid;
    if (vehl_solver_test(w, w->opt.tol) == VEHL_SUCCESS) break;
    if (outer >= o->max_outer) { st = VEHL_EMAXITER; break; }
    double det = B[0] * B[3] - B[1] * B[2];
    if (!(fabs(det) > 0)) { st = VEHL_ESING; break; }
    double s0 = -(B[3] * F[0] - B[1] * F[1]) / det, s1 = -(-B[2] * F[0] + B[0] * F[1]) / det;
    double en[2] = {e[0] + s0, e[1] + s1}, Fn[2];
    st = bl_inner(w, o, b, en, Fn, itol);
    if (st) break;
    /* Broyden update of B with the step s and the change y = Fn - F */
    double y0 = Fn[0] - F[0], y1 = Fn[1] - F[1], ss = s0 * s0 + s1 * s1;
    double q0 = y0 - (B[0] * s0 + B[1] * s1), q1 = y1 - (B[2] * s0 + B[3] * s1);
    B[0] += q0 * s0 / ss; B[1] += q0 * s1 / ss; B[2] += q1 * s0 / ss; B[3] += q1 * s1 / ss;
    e[0] = en[0]; e[1] = en[1]; F[0] = Fn[0]; F[1] = Fn[1];
  }
  *outer_total += outer;
  return st;
}

int vehl_baseline_solve(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                        const vehl_baseline_opts *bo, vehl_result *res)
{
  if (!w || !par) VEHL_ERROR("baseline: NULL argument", VEHL_EINVAL);
  if (par->mode != VEHL_MODE_EHL || par->cavitation != VEHL_CAV_REYNOLDS || par->prescribe_e)
    VEHL_ERROR("baseline: EHL with Reynolds cavitation and load balance only", VEHL_EINVAL);
  vehl_baseline_opts o = bo ? *bo : vehl_baseline_opts_default();
  int st = plan(w, par, opt);
  if (st) return st;
  const size_t N = w->N;
  bl_state b = {0};
  double *buf = calloc(8 * N, sizeof(double));
  if (!buf) VEHL_ERROR("baseline: out of memory", VEHL_ENOMEM);
  b.colM = buf; b.h = buf + N; b.hn = buf + 2 * N; b.r = buf + 3 * N; b.rp = buf + 4 * N;
  b.p = buf + 5 * N; b.u = buf + 6 * N;
  double *colJ = buf + 7 * N;
  const double RJ = par->R_B - par->c;
  const double LrefB = par->n1 == VEHL_N1_PAPER ? 1.0 : par->housing_radius;
  const double LrefJ = par->n1 == VEHL_N1_PAPER ? 1.0 : RJ;
  st = vehl_dense_column(par->bearing_kernel, &par->bearing, par->R_B, par->omega_B, LrefB, N, b.colM);
  if (!st) st = vehl_dense_column(VEHL_KERNEL_JOURNAL, &par->journal, RJ, par->omega_J, LrefJ, N, colJ);
  if (st) { free(buf); return st; }
  for (size_t j = 0; j < N; j++) b.colM[j] -= colJ[j];
  /* the same start and load continuation as the Newton solver: the rigid half-Sommerfeld state
     at eps = 0.8, then doubling loads (halved on failure); or the workspace's current state */
  const double Wt = par->W;
  double Wc = Wt;
  if (!o.warm) {
    Wc = fmin(Wt, rigid_capacity(w, 0.8));
    set_load(w, Wc, par->load_angle);
    guess_rigid(w, 0.8);
  }
  for (size_t i = 0; i < N; i++) w->act[i] = 0;
  w->act[w->supply] = 1;
  double *save = malloc((N + 2) * sizeof(double));
  if (!save) { free(buf); VEHL_ERROR("baseline: out of memory", VEHL_ENOMEM); }
  double rho = 2.0, Wn = Wc;
  size_t outer = 0;
  for (;;) {
    memcpy(save, w->x, (N + 2) * sizeof(double));
    const double Wprev = w->par.W;
    set_load(w, Wn, par->load_angle);
    for (size_t i = 0; i < N; i++) b.p[i] = save[i] * Wprev / Wn;
    st = bl_at_load(w, &o, &b, save[N], save[N + 1], &outer);
    if (st == VEHL_SUCCESS && Wn >= Wt) break;
    if (st == VEHL_SUCCESS) {
      Wc = Wn;
      Wn = fmin(Wc * rho, Wt);
      continue;
    }
    if (st < 0 && st != VEHL_ESING) break;
    /* failed: back to the last good load with a smaller step */
    memcpy(w->x, save, (N + 2) * sizeof(double));
    set_load(w, Wc, par->load_angle);
    rho = sqrt(rho);
    if (Wn == Wc || rho < 1 + 1e-3 || w->stats.steps > w->opt.max_steps * o.max_outer) break;
    Wn = Wc * rho;
  }
  free(save);
  w->stats.linear_solves = b.reynolds;
  free(buf);
  if (st) {
    vehl_errorf(__FILE__, __LINE__, st, "baseline (Aitken fixed point): %s after %zu fixed-point "
                "iterations, %zu load-balance steps (residual %.3e)", vehl_strerror(st),
                w->stats.iterations, w->stats.steps, w->resid);
    w->stats.status = st;
    if (res) res->stats = w->stats;
    return st;
  }
  return finish(w, VEHL_SUCCESS, res, "baseline");
}
