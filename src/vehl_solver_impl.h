/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl_solver_impl.h: the workspace internals shared by the solver's files (private, not installed)

Scaled unknowns `x = (pt_0 .. pt_{N-1}, et_x, et_y)` with `pt = p / p_s`, `p_s = W/(2 R_B)` and
`et = e / c`; film `ht = h / c`. The Reynolds problem (K, flow sign, supply arc) is `w->rey`
(vehl_reynolds.h). Load balance (scaled): `(dth/2) sum pt_i (cos th_i, sin th_i) = (cos a, sin a)`,
a = load direction. The film's dependence on pressure is the circulant `Mt = (p_s/c)(L_B - L_J)`
(operator opM without the factor p_s/c).
*/
#ifndef VEHL_SOLVER_IMPL_H
#define VEHL_SOLVER_IMPL_H
#include "vehl_solver.h"
#include "vehl_reynolds.h"
#include <lapacke.h>


/* the inputs of a body's operator build (vehl_workspace.c: an unchanged body is not rebuilt) */
typedef struct {
  int kernel;
  vehl_material m;
  double radius, omega, ref, outer;
} vehl_opkey;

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
  /* rigid bodies (no compliance): the Newton system is the tridiagonal pressure stencil,
     bordered by the two load rows (vehl_tri.c); tri_last: the last Newton step's system is held
     there (tri, tY = T^{-1} of the load columns, tS = the inverse Schur complement) instead of
     the dense LU A (last_m its size either way) */
  struct vehl_tri *tri;
  int tri_last;
  double *tY, tS[4], *tb;
  vehl_reynolds rey;       /* the Reynolds problem: K, flow sign sg, supply arc, cavitation */
  double *lcpw;            /* scratch of the fixed-film LCP (VEHL_REYNOLDS_WORK(N)) */
  double ps, ubar, dth, wx, wy;
  double W_target;         /* the load asked for (plan, set_load): a result is at this load */
  double merit;            /* 0.5 |phi|^2 of x */
  double resid;            /* |phi|_inf of x */
  int planned;
  int lcp_predict;         /* predict the active set from the fixed-film LCP */
  int no_sequence;         /* 1: no grid sequencing in vehl_solve (tests, benchmarks) */
  int no_krylov;           /* 1: dense Newton on every grid */
  int seq_inner;           /* 1: a coarse level of grid sequencing */
  int supply_inner;        /* 1: inside the supply-angle continuation (no second one) */
  int stop_said;           /* 1: the stop message is set and complete (vehl_ws_finish keeps it) */
  int warm_only;           /* 1: vehl_solve_warm stops (status > 0) where it would solve cold
                              (a sweep sub-divides the step first, vehl_sweep.c) */
  /* Newton-Krylov (large N): FFT matrix-vector products, preconditioned by a V-cycle over the
     coarser sequencing levels (each keeps its last Newton system; the bottom one its dense LU) */
  struct vehl_workspace *keep; /* the next coarser level, kept for the preconditioner (owned) */
  struct vehl_workspace *pc;   /* the dense level at the bottom (not owned); NULL: dense steps */
  size_t last_m;           /* size of the last dense system factorised (for the LU's reuse) */
  double *kc;              /* Krylov: per-row stencil coefficients and transfer weights
                              (KRYLOV_ROW per row, vehl_krylov.c) */
  double *kz, *kMz;        /* Krylov: full-grid scratch */
  double *kV;              /* Krylov: Arnoldi basis */
  double *kx, *kw, *kt;    /* Krylov: solution, product and preconditioned vectors (N + 2) */
  long *cpos;              /* preconditioner: position of a coarse arc in the coarse system (N),
                              then the two coarse rows of each fine row (2 N) */
  size_t kn;               /* Krylov: pressurised arcs of the last Krylov system (its rows) */
  double *kB;              /* Krylov smoother: banded part of the last reduced Jacobian (LU) */
  lapack_int *kBpiv;
  size_t kBu;              /* its LU's upper bandwidth (KRYLOV_BW plus the pivoting's fill) */
  size_t krylov_its;       /* total GMRES iterations */
  size_t dense_max;        /* sequencing: largest level solved densely (0: decided here) */
#define VEHL_NM_MEMORY 8
  double mem[VEHL_NM_MEMORY]; /* merits of the last iterations (non-monotone line search) */
  size_t nmem, imem;
  double *xbest;           /* watchdog: best state since the last reset, and its merit */
  double best_merit;
  size_t watch, set_resets;
  vehl_stats stats;
  /* JFO (vehl_jfo.c): x_i is the universal variable (pt = max(x, 0), theta = 1 + min(x, 0)) */
  double *jp;              /* scratch: the pressure max(x, 0) of a state (film, load rows) */
  int jfo_inner;           /* 1: vehl_solve runs its own path (inside vehl_ws_jfo_solve) */
  /* plan reuse (vehl_workspace.c): the inputs of the operators built last */
  vehl_opkey keyB, keyJ;
  int ops_ok;              /* opB, opJ, opM and Mext are those of keyB, keyJ */
  /* warm starts (vehl_warm.c): the solution a warm solve started from, and its parameters, for
     the secant predictor of the next one */
  double *wprev;           /* (N + 2), allocated on first use */
  double *wlast;           /* (N + 2): the solution the last warm solve's Newton left (the secant
                              applies only if the next warm solve starts from it) */
  vehl_params wprev_par;
  int wprev_ok;
  /* cold solves (vehl_continuation.c): a continuation step gives up after ls_giveup consecutive
     collapsed line searches (step length below VEHL_ALPHA_COLLAPSE; 0: never) */
  size_t ls_giveup, ls_collapsed;
  int seq_halve;           /* 1: sequencing halves N level by level (no jump to the coarsest) */
  struct vehl_workspace *spare; /* the coarse level of the last solve, reused by the next (owned) */
  struct vehl_dyn_cache *dyn; /* vehl_dynamics_krylov.c: the GMRES setup of this steady state */
  struct vehl_dyn_eigc *dyneig; /* vehl_dynamics_eig.c: the eigenvalues' tables and the unit
                                   eigenvalues of a body that does not rotate */
  double dyn_rtol; /* GMRES tolerance of the dynamics (0: VEHL_DYNAMICS_RTOL) */
  double newton_rtol; /* a fixed relative tolerance for the Newton-Krylov step's GMRES instead of
                         the forcing term (0; bench_dynamics: the step at the dynamics' stopping
                         test) */
  double dyn_rres; /* the largest relative true residual of the last vehl_dynamics_* call's GMRES
                      solves (0: dense LU only) */
};
void vehl_dyn_cache_free(struct vehl_dyn_cache *c); /* vehl_dynamics_krylov.c */
void vehl_dyn_eigc_free(struct vehl_dyn_eigc *c);   /* vehl_dynamics_eig.c */

/* an intermediate state (a continuation step short of the target load, a coarse sequencing level)
   only starts the next one: it stops at this residual (the largest a state may have to count as
   one, VEHL_TOL_MAX), not at tol (measured: the paper points, N = 1024: 6 % fewer iterations).
   The baseline's default tol_step is its own best, 1e-8 (vehl_baseline.c). */
#define VEHL_STEP_TOL 1e-6

/* a continuation step's (and a warm start's) Newton budget */
#define VEHL_STEP_ITER 12

/* the coarse arc holding the centre of fine arc i (sequencing levels need not nest) */
/* the Newton step's solution b (the n pressurised arcs w->idx, then the two eccentricity rows
   unless the eccentricity is prescribed, pe) into w->dx, whose other arcs the caller has set */
static inline void vehl_ws_scatter_step(vehl_workspace *w, size_t n, const double *b, int pe)
{
  const size_t N = w->N;
  for (size_t ii = 0; ii < n; ii++) w->dx[w->idx[ii]] = b[ii];
  w->dx[N] = pe ? 0.0 : b[n];
  w->dx[N + 1] = pe ? 0.0 : b[n + 1];
}

static inline size_t vehl_coarse_arc(size_t i, size_t N, size_t Nc)
{
  return ((2 * i + 1) * Nc) / (2 * N);
}

/* angle reduced to [0, 2 pi) */
double vehl_wrap_angle(double a);
/* the supply arc of p on N arcs: the arc containing theta_supply, or by default the one opposite
   the load (a prescribed eccentricity: opposite the line of centres) */
size_t vehl_supply_arc(const vehl_params *p, size_t N);

/* vehl_system.c: the coupled equations */
void vehl_ws_film(vehl_workspace *w, const double *x, double *hout);
double vehl_ws_hmin(const double *h, size_t N);
double vehl_ws_residual(vehl_workspace *w, const double *x, const double *hf, double *phi,
                        int store, double *resid_inf);
void vehl_ws_refresh(vehl_workspace *w);
/* finite state, residual within tol at the target load (report = 1), dry checks */
int vehl_ws_validity_model(vehl_workspace *w, int report);

/* vehl_workspace.c */
int vehl_ws_plan(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt);
/* the same; keep_levels = 1 keeps the sequencing levels of the preconditioner (w->keep, w->pc) */
int vehl_ws_plan_levels(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                        int keep_levels);
void vehl_ws_set_load(vehl_workspace *w, double W, double angle);
void vehl_ws_reset_memory(vehl_workspace *w);
void vehl_ws_reset_watch(vehl_workspace *w);
int vehl_ws_ensure_dense(vehl_workspace *w, size_t n);

/* vehl_newton.c, vehl_krylov.c */
int vehl_ws_newton_direction(vehl_workspace *w);
int vehl_ws_krylov_direction(vehl_workspace *w, size_t n);
/* delta_A = -x on the cavitated arcs and the film change f M delta_A it makes (vehl_newton.c) */
void vehl_ws_active_shift(vehl_workspace *w, double *dA, double *MdA);
/* Newton to tolerance at the current load; returns 0, VEHL_EMAXITER or VEHL_ESTALL. */
int vehl_ws_newton(vehl_workspace *w, size_t max_iter);

/* vehl_continuation.c */
void vehl_ws_guess_rigid(vehl_workspace *w, double eps);
double vehl_ws_rigid_capacity(const vehl_workspace *w, double eps);
/* the rigid start (both methods): at the load the rigid bearing carries at VEHL_START_EPS (or
   the target, if lighter), and on the floor level of a sequenced solve (VEHL_SEQ_FLOOR arcs) at
   VEHL_FLOOR_EPS: a heavier start, one load step fewer (measured, paper points, N = 362 .. 1024:
   30-32 Newton iterations over all levels against 43-47 at 0.8; the 243-point map at N = 256:
   the same answers, 8 % fewer iterations). Not on the top level: at N = 128, 0.9 already moves
   the fold cases of tests/test_arclength.c onto other branches. */
#define VEHL_START_EPS 0.8
#define VEHL_FLOOR_EPS 0.95
#define VEHL_SEQ_FLOOR 64
/* the eccentricity ratio of the start at load W0: eps0, or at a lighter load the rigid
   half-Sommerfeld eps that carries W0 */
double vehl_ws_start_eps(const vehl_workspace *w, double W0, double eps0);
int vehl_ws_validity(vehl_workspace *w, int report);
int vehl_ws_finish(vehl_workspace *w, int st, vehl_result *res, const char *where);

/* vehl_warm.c: back to the state x (a solution at par, of an earlier warm solve) for another warm
   solve from there, keeping the sequencing levels (a sweep's sub-steps: vehl_sweep.c) */
int vehl_ws_warm_reset(vehl_workspace *w, const double *x, const vehl_params *par,
                       const vehl_solver_opts *opt);

/* vehl_jfo.c: JFO cavitation in the coupled problem (vehl_reynolds.h for the scheme) */
int vehl_ws_jfo(const vehl_workspace *w);       /* 1 if the EHL problem uses JFO */
const double *vehl_ws_pressure(vehl_workspace *w, const double *x); /* pt of x (x itself
                                                                         unless JFO) */
void vehl_ws_jfo_groove(vehl_workspace *w);     /* groove arcs and scaled pressure (plan, load) */
int vehl_ws_jfo_direction(vehl_workspace *w);   /* the dense Newton step with theta unknowns */
int vehl_ws_jfo_post(vehl_workspace *w, vehl_result *res); /* film fraction, fronts, fluxes */
/* the JFO driver: from the Reynolds solution, else the continuation (vehl_solve calls it) */
int vehl_ws_jfo_solve(vehl_workspace *w, const vehl_params *par, const vehl_solver_opts *opt,
                      vehl_result *res);

/* vehl_warm.c: the warm start's secant predictor, shared with the baseline's warm solves (the
   same start): the step s of parameters c from b from a (0: none), and the start in w->x (0 if
   the secant was used, else b rescaled to the new load) */
double vehl_ws_secant_step(const vehl_params *a, const vehl_params *b, const vehl_params *c);
int vehl_ws_predict(vehl_workspace *w, const double *a, double Wa, const double *b, double Wb,
                    double s);

/* vehl_dry.c */
void vehl_ws_guess_dry_depth(vehl_workspace *w, double depth);
int vehl_ws_solve_dry(vehl_workspace *w, vehl_result *res);
/* dry mode: eccentricity within e_max_valid R_B, contact resolved, no gap below zero */
int vehl_ws_validity_dry(vehl_workspace *w, int report);
#define VEHL_DRY_MIN_ARCS 8 /* fewest arcs a contact must span to be a result */
double vehl_ws_contact_half_angle(const vehl_workspace *w, const vehl_result *res, size_t imax);

/* Internal access for tests and the adaptive driver: the dimensionless state (p/(W/2R_B), e/c). */
double *vehl_solver_state(vehl_workspace *ws);
/* Test hook: Jacobian consistency of one Newton step of length t (vehl_newton.c). */
double vehl_solver_jacobian_defect(vehl_workspace *ws, double t);

/* vehl_tri.c: the Reynolds pressure stencil on the pressurised arcs idx (ascending, n of N, the
   supply arc not among them) as a tridiagonal matrix: ordered from the arc after the supply
   round the ring, consecutive arcs are neighbours or apart (a cavitated arc between), never
   wrapped, so the ring's system is tridiagonal with no corner. tq: the stencil dr_i/dpt of each
   row (ip, i, im; vehl_reynolds_row), in the order of idx. LAPACK dgttrf (partial pivoting). */
typedef struct vehl_tri {
  size_t n, cap, *ord;     /* ord[k]: the position in idx of the k-th arc after the supply */
  double *dl, *d, *du, *du2, *t;
  lapack_int *ipiv;
} vehl_tri;
int vehl_tri_factor(vehl_tri *t, size_t N, size_t supply, const size_t *idx, size_t n,
                    const double *tq);
/* B (idx order, nrhs columns of leading dimension ldb) := T^{-1} B */
void vehl_tri_solve(vehl_tri *t, double *B, size_t nrhs, size_t ldb);
void vehl_tri_free(vehl_tri *t);
/* the last Newton system's inverse applied to b (m = last_m entries: the arcs idx, then the two
   load rows if any), dense LU or bordered tridiagonal; 0 or a status */
int vehl_ws_last_solve(vehl_workspace *w, double *b);

/* vehl_operator.c: FFTW's planner is process-wide state and not thread-safe (fftw_execute is):
   every plan in the library is made and destroyed between these (one process-wide mutex), so
   workspaces may live on several threads */
void vehl_fftw_plan_lock(void);
void vehl_fftw_plan_unlock(void);

#endif
