# SPDX-License-Identifier: GPL-3.0-or-later
# mk/accuracy.mk: the accuracy-controlled model choice against fine-grid references (issue 18;
# not in make check, which runs the fast version: tests/test_adapt.c). Needs $(LIB).
#
# `make bench-accuracy` solves the four paper points and three off-paper points at the targets
# 1e-2, 1e-3, 1e-4 with vehl_solve_accuracy and compares every reported quantity with the full
# model on N = ACC_NREF (tol 1e-12); the table (chosen model, estimated and measured error over
# target, cost) goes to data/accuracy.txt. A few minutes on one core.
ACC_NREF ?= 16384
$(B)/study/bench_accuracy: bench/bench_accuracy.c $(LIB) | $(B)/.dir
	mkdir -p $(B)/study && $(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@
bench-accuracy: $(B)/study/bench_accuracy
	$< $(ACC_NREF) | tee data/accuracy.txt.tmp && mv data/accuracy.txt.tmp data/accuracy.txt
.PHONY: bench-accuracy
