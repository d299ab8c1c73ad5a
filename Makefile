# SPDX-License-Identifier: GPL-3.0-or-later
# vehl: make is the single source of truth (parameters -> data -> figures -> checks -> paper)
#
# One make, no recursion: this file and the fragments it includes, in the order written at the
# bottom, form one dependency graph. Every rule with several outputs is a grouped target (`&:`,
# GNU make 4.3), so its recipe runs once, also under -j.
ifeq ($(filter grouped-target,$(.FEATURES)),)
$(error vehl needs GNU make >= 4.3 (grouped targets '&:'); this is $(MAKE_VERSION))
endif
.DELETE_ON_ERROR:
.SUFFIXES:

CC ?= cc
OPT ?= -O2
SAN ?=
# The source revision is given to the programs at RUN time (vehl_revision() reads the
# environment; HDF5 files record it): it is in no flag and no prerequisite, so an edit of the
# documentation rebuilds and re-solves nothing.
REV := $(shell git describe --always --dirty 2>/dev/null || echo unknown)
export VEHL_REVISION := $(REV)
# the library objects are position-independent: the same objects make libvehl.a and libvehl.so
CFLAGS = -std=c11 -D_GNU_SOURCE $(OPT) -g -Wall -Wextra -Werror $(SAN) \
  $(shell pkg-config --cflags gsl fftw3 hdf5 lapacke 2>/dev/null) -Isrc
LDLIBS = $(shell pkg-config --libs gsl fftw3 hdf5 lapacke 2>/dev/null) -lopenblas -lhdf5_hl -lm
LDFLAGS = $(SAN)
# one BLAS thread: LU pivoting sums in a fixed order, so reruns are bit-identical
export OPENBLAS_NUM_THREADS = 1
# build directory: `make check B=build-asan SAN="-fsanitize=address,undefined"` builds apart
B ?= build

LIBSRC = $(filter-out src/tools/%,$(wildcard src/*.c))
LIBOBJ = $(LIBSRC:src/%.c=$(B)/%.o)
LIB = $(B)/libvehl.a
TESTSRC = $(wildcard tests/*.c)
TESTOBJ = $(TESTSRC:tests/%.c=$(B)/tests/%.o)

FIGS = fig2 fig3 fig4 fig5 fig6 fig7 fig8 fig9 fig10
DRIVERS = $(FIGS:%=$(B)/figures/%)

# Parallelism. The figures are independent (five drivers, five plots), so `make figures` uses
# both cores without being asked: MAKEFLAGS += -j2 when `figures` is a goal (GNU make >= 4.3
# applies a -j set here to this same run; no sub-make). The README's set-up command
# `make deps figures` must install the packages before anything is compiled: when `deps` is a
# goal, every build rule waits for it (all of them have `| $(B)/.dir` or `| paper/gen/.dir`, and
# those wait for deps), so the -j2 is safe in that invocation too.
ifneq ($(filter figures,$(MAKECMDGOALS)),)
MAKEFLAGS += -j2
endif
ifneq ($(filter deps,$(MAKECMDGOALS)),)
$(B)/.dir: | deps
endif

all: $(LIB) $(B)/run_tests $(B)/h5cols $(DRIVERS)

$(B)/h5cols: src/tools/h5cols.c $(LIB) | $(B)/.dir
	$(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@

# the figure drivers read their parameters from figures/figN.ini through the command line's
# configuration reader (src/tools/vehl_config.c, libinih; fragment mk/cli.mk)
FIGCFG_SRC = src/tools/vehl_figini.c src/tools/vehl_config.c
FIGCFG_HDR = src/tools/vehl_figini.h src/tools/vehl_config.h
$(B)/figures/%: figures/%.c $(FIGCFG_SRC) $(FIGCFG_HDR) $(LIB) | $(B)/.dir
	$(CC) $(CFLAGS) -Isrc/tools $(INIH_CFLAGS) $< $(FIGCFG_SRC) $(LIB) $(LDFLAGS) $(LDLIBS) \
	  $(INIH_LIBS) -o $@

# data: each driver reads its parameters (figures/figN.ini, a prerequisite: a changed value
# re-solves that figure only) and writes its HDF5 file through a temporary name (vehl_io)
data/%.h5: $(B)/figures/% figures/%.ini
	$< figures/$*.ini $@
# Fig. 7 (folds and hysteresis, issue 11; a few seconds since warm solves go past folds by
# arclength) is in FIGS; `make fig7` makes it alone
fig7: figures/fig7.pdf
.PHONY: fig7
# figures: gnuplot reads the data; re-plotting never re-solves
figures/%.pdf figures/%.png &: figures/%.gp data/%.h5 $(B)/h5cols figures/common.gp
	gnuplot -e "data='data/$*.h5'; out='figures/$*'; h5cols='$(B)/h5cols'" $<
# Fig. 1 is a schematic: no driver, no data
figures/fig1.pdf figures/fig1.png: figures/fig1.gp figures/common.gp
	gnuplot -e "out='figures/fig1'" $<

data: $(FIGS:%=data/%.h5)
# under -j2 the longest solves start first (measured cpu: fig6 ~4 s, fig7 ~1.5 s, fig9 ~1 s, fig5
# ~0.8 s, the others < 0.6 s), so that the short ones fill the other core meanwhile
FIGS_FIRST = $(filter $(FIGS),fig6 fig7 fig9 fig5 fig8)
FIGS_REST = $(filter-out $(FIGS_FIRST),$(FIGS))
figures: $(FIGS_FIRST:%=figures/%.pdf) figures/fig1.pdf $(FIGS_REST:%=figures/%.pdf)

$(B)/%.o: src/%.c $(wildcard src/*.h) | $(B)/.dir
	$(CC) $(CFLAGS) -fPIC -c $< -o $@
$(B)/tests/%.o: tests/%.c $(wildcard src/*.h) tests/check.h | $(B)/.dir
	$(CC) $(CFLAGS) -Itests -c $< -o $@
$(LIB): $(LIBOBJ)
	rm -f $@ && ar rcs $@ $^
$(B)/run_tests: $(TESTOBJ) $(LIB)
	$(CC) $(LDFLAGS) $(TESTOBJ) $(LIB) $(LDLIBS) -o $@
FORCE:
.PHONY: FORCE

$(B)/.dir:
	mkdir -p $(B) $(B)/tests $(B)/figures && touch $@

deps:
	bash .ci/deps.sh

check: $(B)/run_tests
	./$(B)/run_tests

clean:
	rm -rf build build-*

.PHONY: all check clean data figures deps

# feature fragments, in this order (each names what it needs from the ones before it):
#   cli      the `vehl` program, its fuzzer and valgrind runs (INIH_* used above)
#   install  libvehl.so, the man page, install / uninstall / check-install
#   study    full tier: convergence, benchmark, stability map (on request, never implied)
#   paper    paper/vehl.pdf, frozen regression references, gallery
#   freefem  the FreeFem++ cross-check of the liner compliance (check-freefem)
#   mpi      vehl-mpi, check-mpi, bench-study, map (only these need mpicc)
#   liner    liner-convergence: the liner's grid-doubling study (issue 15, on request)
#   accuracy bench-accuracy: the model a target picks against fine-grid references (issue 18)
#   dynamics bench-dynamics: the dynamic coefficients' cost against a Newton step
include mk/cli.mk
include mk/install.mk
include mk/study.mk
include mk/paper.mk
include mk/freefem.mk
include mk/mpi.mk
include mk/liner.mk
include mk/accuracy.mk
include mk/dynamics.mk
