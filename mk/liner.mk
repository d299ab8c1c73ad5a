# SPDX-License-Identifier: GPL-3.0-or-later
# mk/liner.mk: the liner's grid-doubling study (issue 15), on request only (not in make check):
#   make liner-convergence   data/liner_convergence.md (bench/liner_convergence.c, a few seconds)
$(B)/study/liner_convergence: bench/liner_convergence.c $(LIB) | $(B)/.dir
	mkdir -p $(B)/study
	$(CC) $(CFLAGS) $< $(LIB) $(LDFLAGS) $(LDLIBS) -o $@
liner-convergence: $(B)/study/liner_convergence
	$< > data/liner_convergence.md.tmp && mv data/liner_convergence.md.tmp data/liner_convergence.md
.PHONY: liner-convergence
