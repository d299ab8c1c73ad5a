# Full tier (not in make check): convergence study, benchmark, work-precision and stability.
$(B)/study/%: figures/%.c $(LIB) | $(B)/.dir
	mkdir -p $(B)/study && $(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@

data/convergence.h5 data/convergence.md: $(B)/study/convergence
	$< data/convergence.h5 > data/convergence.md.tmp && mv data/convergence.md.tmp data/convergence.md

# splice the generated table into README.md between its markers
readme-convergence: data/convergence.md
	awk 'BEGIN{t=0} /<!-- BEGIN convergence -->/{print; while((getline l < "data/convergence.md")>0) print l; t=1; next} /<!-- END convergence -->/{t=0} !t' README.md > README.md.tmp && mv README.md.tmp README.md

convergence: data/convergence.h5 readme-convergence
.PHONY: convergence readme-convergence
