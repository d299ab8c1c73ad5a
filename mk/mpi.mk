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
# the region of coexisting steady states: for every |w_J| column of the map, the turning points
# of the load curve by arclength (`[sweep] method = arclength`, the map's case: examples/hs.ini
# at the map's N); between two consecutive folds three steady states coexist
data/map-folds.txt: data/map.h5 examples/hs.ini $(B)/vehl $(B)/h5cols
	{ echo "# |w_J| F_fold: turning points of the load curve F = 1e-3 .. 5e-3 (arclength, N = 512)"; \
	  for w in $$(./$(B)/h5cols data/map.h5 /study case.w_J | awk 'NR > 1 && !s[$$1]++ { print $$1 }'); do \
	    ./$(B)/vehl examples/hs.ini --N=512 --w_J=$$w --sweep.parameter=F --from=1e-3 --to=5e-3 \
	      --method=arclength -q | awk -v w=$$w '/^fold / { for (i = 1; i <= NF; i++) if ($$i == "=") { print -w, $$(i + 1); break } }'; \
	  done; } > $@.tmp && mv $@.tmp $@
# the coexistence intervals: consecutive folds of one column, paired ("|w_J| F_low F_high")
data/map-coexist.txt: data/map-folds.txt
	awk '!/^#/ { n[$$1]++; f[$$1, n[$$1]] = $$2 } END { for (w in n) for (i = 1; i < n[w]; i += 2) \
	  { a = f[w, i]; b = f[w, i + 1]; print w, (a < b ? a : b), (a < b ? b : a) } }' $< | sort -g > $@.tmp && mv $@.tmp $@
figures/map.pdf figures/map.png &: figures/map.gp data/map.h5 data/map-folds.txt data/map-coexist.txt $(B)/h5cols
	gnuplot -e "data='data/map.h5'; folds='data/map-folds.txt'; coex='data/map-coexist.txt'; out='figures/map'; h5cols='$(B)/h5cols'" $<
map: figures/map.pdf

.PHONY: mpi check-mpi bench-study map
