/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl.h: umbrella header of the vehl library

Viscoelastohydrodynamic lubrication of infinitely long polymer journal bearings
(Santeramo, Carbone, Vorlaufer, Krenn, Putignano), with the conventions and corrections of
MODEL.md. Modules, from the floor up (no arrows back):

| header | what |
|---|---|
| vehl_error | status codes, the replaceable error handler |
| vehl_material | creep compliance of Prony materials (paper Eqs. 1-3) |
| vehl_operator | ring compliance operators by FFT (paper Eqs. 8, 10-13) |
| vehl_dense | the paper's dense influence matrices by quadrature (Eqs. 12-13) |
| vehl_reynolds | Reynolds with cavitation on a prescribed film (Eqs. 14-15) |
| vehl_params | bearing cases, solver options, the paper's cases |
| vehl_solver | the coupled EHL / dry solve and its post-processing (Eqs. 16-19) |
| vehl_baseline | the paper's method (Aitken fixed point), for the benchmark |
| vehl_adapt | the smallest grid that meets a target accuracy |
| vehl_model | the model a target accuracy needs: grid, tolerance, Prony terms, rigid bodies |
| vehl_sweep | parameter sweeps with warm starts |
| vehl_io | HDF5 output with provenance |
| vehl_dynamics | dynamic stiffness and damping K(Omega), C(Omega) |
| vehl_study | multi-parameter studies ordered along continuation paths |

The version follows CHANGELOG.md (semantic versioning; the shared library's soname is
libvehl.so.MAJOR.MINOR while MAJOR is 0).
*/
#ifndef VEHL_H
#define VEHL_H
#include "vehl_error.h"
#include "vehl_material.h"
#include "vehl_operator.h"
#include "vehl_reynolds.h"
#include "vehl_params.h"
#include "vehl_solver.h"
#include "vehl_baseline.h"
#include "vehl_io.h"
#include "vehl_quantity.h"
#include "vehl_h5read.h"
#include "vehl_sweep.h"
#include "vehl_dense.h"
#include "vehl_adapt.h"
#include "vehl_model.h"
#include "vehl_study.h"
#include "vehl_dynamics.h"
#define VEHL_VERSION_MAJOR 0
#define VEHL_VERSION_MINOR 2
#define VEHL_VERSION_PATCH 0
/* MAJOR.MINOR.PATCH, the release of CHANGELOG.md (mk/install.mk reads this line) */
#define VEHL_VERSION "0.2.0"
#endif
