# SPDX-License-Identifier: GPL-3.0-or-later
# mk/dynamics.mk: the dynamic coefficients' benchmark (issue 13): `make bench-dynamics` measures
# one frequency against one steady Newton step side by side in one process (N = 512, 1024) and
# the effect of holding the cavitation boundary; it writes data/bench-dynamics.txt (a tracked
# file, written only by this target; best of 20 interleaved repeats: one frequency takes about a
# millisecond, and on a shared machine a best of 5 still caught 4 ms stalls). Needs $(LIB) from Makefile.
$(B)/study/bench_dynamics: bench/bench_dynamics.c $(LIB) | $(B)/.dir
	mkdir -p $(B)/study && $(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@
bench-dynamics: $(B)/study/bench_dynamics
	$< 20 | tee data/bench-dynamics.txt.tmp && mv data/bench-dynamics.txt.tmp data/bench-dynamics.txt
.PHONY: bench-dynamics
