/*
# vehl.h: umbrella header of the vehl library

Viscoelastohydrodynamic lubrication of infinitely long polymer journal bearings
(Santeramo, Carbone, Vorlaufer, Krenn, Putignano), with the conventions and corrections of
MODEL.md. Modules: vehl_error (status codes), vehl_material (creep compliance),
vehl_operator (ring compliance operators by FFT), vehl_solver (coupled EHL / dry solve,
post-processing), vehl_io (HDF5 output).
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
#include "vehl_study.h"
#define VEHL_VERSION "0.1.0"
#endif
