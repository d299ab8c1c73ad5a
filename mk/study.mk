# SPDX-License-Identifier: GPL-3.0-or-later
# mk/study.mk: the full tier (not in make check): convergence study, benchmark (work-precision),
# stability map. Needs $(LIB), $(B)/h5cols from Makefile.
#
# These are measurements made on request: `make convergence`, `make bench`, `make stability`
# (or `make full`) always run them. The files they write (data/convergence.*, data/bench.*,
# data/stability.*, figures/workprecision.*, figures/stability.*) have no rule of their own, so
# make treats them as inputs: `make paper` uses them when they exist and can never start a
# study. Each run splices its table into README.md (a tracked file; only these targets write
# it).
$(B)/study/%: figures/%.c $(LIB) | $(B)/.dir
	mkdir -p $(B)/study && $(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@
$(B)/study/bench: bench/bench.c $(LIB) | $(B)/.dir
	mkdir -p $(B)/study && $(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@

# splice a generated table into README.md between its markers: $(call readme-splice,TAG,FILE,FENCE)
readme-splice = awk -v f=$(2) -v tag=$(1) -v fence='$(3)' 'BEGIN{t=0} \
  $$0 ~ "<!-- BEGIN " tag " -->"{print; if (fence != "") print fence; \
  while((getline l < f)>0) print l; if (fence != "") print fence; t=1; next} \
  $$0 ~ "<!-- END " tag " -->"{t=0} !t' README.md > README.md.tmp && mv README.md.tmp README.md

convergence: $(B)/study/convergence
	$< data/convergence.h5 > data/convergence.md.tmp && mv data/convergence.md.tmp data/convergence.md
	$(call readme-splice,convergence,data/convergence.md,)

# benchmark: the paper's method against Newton, side by side, and cost against N
BENCH_NMAX ?= 1048576
bench: $(B)/study/bench figures/workprecision.gp $(B)/h5cols
	$< data/bench.h5 $(BENCH_NMAX) | tee data/bench.txt.tmp && mv data/bench.txt.tmp data/bench.txt
	gnuplot -e "data='data/bench.h5'; out='figures/workprecision'; h5cols='$(B)/h5cols'" figures/workprecision.gp
	$(call readme-splice,bench,data/bench.txt,```)

# stability map
stability: $(B)/study/stability figures/stability.gp $(B)/h5cols
	$< data/stability.h5 | tee data/stability.txt.tmp && mv data/stability.txt.tmp data/stability.txt
	gnuplot -e "data='data/stability.h5'; out='figures/stability'; h5cols='$(B)/h5cols'" figures/stability.gp
	$(call readme-splice,stability,data/stability.txt,```)

# the timings run alone: asked for in one invocation with the others, bench waits for them
# (and the README splices do not overlap)
full: convergence stability bench
ifneq ($(filter full convergence stability,$(MAKECMDGOALS)),)
bench: | $(filter convergence stability,$(MAKECMDGOALS) $(if $(filter full,$(MAKECMDGOALS)),convergence stability))
stability: | $(filter convergence,$(MAKECMDGOALS) $(if $(filter full,$(MAKECMDGOALS)),convergence))
endif
.PHONY: convergence bench stability full
