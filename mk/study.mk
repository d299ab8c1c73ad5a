# Full tier (not in make check): convergence study, benchmark, work-precision and stability.
$(B)/study/%: figures/%.c $(LIB) | $(B)/.dir
	mkdir -p $(B)/study && $(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@

data/convergence.h5 data/convergence.md: $(B)/study/convergence
	$< data/convergence.h5 > data/convergence.md.tmp && mv data/convergence.md.tmp data/convergence.md

# splice the generated table into README.md between its markers
readme-convergence: data/convergence.md
	awk 'BEGIN{t=0} /<!-- BEGIN convergence -->/{print; while((getline l < "data/convergence.md")>0) print l; t=1; next} /<!-- END convergence -->/{t=0} !t' README.md > README.md.tmp && mv README.md.tmp README.md

# the same for the benchmark and the stability map (plain text in fenced blocks)
readme-%: data/%.txt
	awk -v f=$< -v tag=$* 'BEGIN{t=0} $$0 ~ "<!-- BEGIN " tag " -->"{print; print "```"; while((getline l < f)>0) print l; print "```"; t=1; next} $$0 ~ "<!-- END " tag " -->"{t=0} !t' README.md > README.md.tmp && mv README.md.tmp README.md

convergence: data/convergence.h5 readme-convergence
.PHONY: convergence readme-convergence

# benchmark: the paper's method against Newton, side by side, and cost against N. Runs only when
# asked (`make bench`, minutes): the figure, the README and the paper use the stored data and never
# re-run it.
$(B)/study/bench: bench/bench.c $(LIB) | $(B)/.dir
	mkdir -p $(B)/study && $(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@
BENCH_NMAX ?= 1048576
bench: $(B)/study/bench $(B)/h5cols
	OPENBLAS_NUM_THREADS=1 $< data/bench.h5 $(BENCH_NMAX) | tee data/bench.txt.tmp && mv data/bench.txt.tmp data/bench.txt
	$(MAKE) figures/workprecision.pdf readme-bench
.PHONY: bench
figures/workprecision.pdf figures/workprecision.png: figures/workprecision.gp $(wildcard data/bench.h5) $(B)/h5cols
	gnuplot -e "data='data/bench.h5'; out='figures/workprecision'; h5cols='$(B)/h5cols'" $<

# stability map (full tier)
data/stability.h5 data/stability.txt: $(B)/study/stability
	$< data/stability.h5 | tee data/stability.txt.tmp && mv data/stability.txt.tmp data/stability.txt
figures/stability.pdf figures/stability.png: figures/stability.gp data/stability.h5 $(B)/h5cols
	gnuplot -e "data='data/stability.h5'; out='figures/stability'; h5cols='$(B)/h5cols'" $<
stability: figures/stability.pdf readme-stability
full: convergence bench
.PHONY: stability full

# the paper shows the work-precision chart and the stability map: build them when missing
paper/vehl.pdf: $(if $(wildcard data/bench.h5),figures/workprecision.pdf) figures/stability.pdf
