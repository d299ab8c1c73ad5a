# SPDX-License-Identifier: GPL-3.0-or-later
# mk/mpi.mk: studies on several processes (issue 16). The serial build and `make check` need no
# MPI: vehl-mpi is built only by `make mpi` (or the targets below) and only where mpicc exists.
#
#   make mpi          build/vehl-mpi (Open MPI: openmpi-bin, libopenmpi-dev)
#   make check-mpi    vehl-mpi on 1, 2, 3 ranks against the serial vehl: identical files,
#                     kill + --resume, bad input refused once (tests/check_mpi.sh, < 2 min)
#   make bench-study  points per second serial and on 2 ranks, efficiency, cost model
#   make map          data/map.h5 (examples/map.ini) and figures/map.pdf
MPICC ?= mpicc
MPIRUN ?= mpirun
HAVE_MPICC := $(shell command -v $(MPICC) 2>/dev/null)
MPI_SRC = src/tools/vehl_mpi.c src/tools/vehl_config.c src/tools/vehl_study_run.c

$(B)/vehl-mpi: $(MPI_SRC) $(CLI_HDR) $(LIB) | $(B)/.dir
	@test -n "$(HAVE_MPICC)" || { echo "mpicc not found: install openmpi-bin libopenmpi-dev (make deps)"; exit 1; }
	OMPI_CC=$(CC) $(MPICC) $(CFLAGS) -Isrc/tools $(INIH_CFLAGS) $(MPI_SRC) $(LIB) $(LDFLAGS) $(LDLIBS) $(INIH_LIBS) -o $@
mpi: $(B)/vehl-mpi

# Open MPI refuses root unless told; --oversubscribe: more ranks than cores (3 on 2 cores)
MPI_ENV = OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
check-mpi: $(B)/vehl $(B)/vehl-mpi
	$(MPI_ENV) VEHL_BIN=$(B)/vehl VEHL_MPI=$(B)/vehl-mpi MPIRUN=$(MPIRUN) bash tests/check_mpi.sh

bench-study: $(B)/vehl $(B)/vehl-mpi
	$(MPI_ENV) VEHL_BIN=$(B)/vehl VEHL_MPI=$(B)/vehl-mpi MPIRUN=$(MPIRUN) bash bench/bench_study.sh | tee data/bench-study.txt

# the design map (not part of `make figures`: a few hundred solves)
data/map.h5: examples/map.ini $(B)/vehl
	rm -f $@.ckpt; ./$(B)/vehl examples/map.ini -o $@; test $$? -le 1
figures/map.pdf figures/map.png: figures/map.gp data/map.h5 $(B)/h5cols
	gnuplot -e "data='data/map.h5'; out='figures/map'; h5cols='$(B)/h5cols'" $<
map: figures/map.pdf

.PHONY: mpi check-mpi bench-study map
