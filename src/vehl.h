/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
# vehl.h: umbrella header of the vehl library

Viscoelastohydrodynamic lubrication of infinitely long polymer journal bearings
(Santeramo, Carbone, Vorlaufer, Krenn, Putignano), with the conventions and corrections of
MODEL.md. Modules (all eight included below): vehl_error (status codes), vehl_material (creep
compliance), vehl_operator (ring compliance operators by FFT), vehl_solver (coupled EHL / dry
solve, post-processing), vehl_io (HDF5 output with provenance), vehl_sweep (warm-started sweeps),
vehl_dense (the paper's real-space matrices and fixed point, the baseline), vehl_adapt (the grid
chosen for a target accuracy).

The version follows CHANGELOG.md (semantic versioning; the shared library's soname is
libvehl.so.MAJOR.MINOR while MAJOR is 0).
*/
#ifndef VEHL_H
#define VEHL_H
#include "vehl_error.h"
#include "vehl_material.h"
#include "vehl_operator.h"
#include "vehl_solver.h"
#include "vehl_io.h"
#include "vehl_sweep.h"
#include "vehl_dense.h"
#include "vehl_adapt.h"
#define VEHL_VERSION_MAJOR 0
#define VEHL_VERSION_MINOR 1
#define VEHL_VERSION_PATCH 0
/* MAJOR.MINOR.PATCH, the release of CHANGELOG.md (mk/install.mk reads this line) */
#define VEHL_VERSION "0.1.0"
#endif
