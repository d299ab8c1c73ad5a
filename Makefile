# vehl: make is the single source of truth (parameters -> data -> figures -> checks -> paper)
.DELETE_ON_ERROR:
.SUFFIXES:

CC ?= cc
OPT ?= -O2
SAN ?=
REV := $(shell git describe --always --dirty 2>/dev/null || echo unknown)
CFLAGS = -std=c11 -D_GNU_SOURCE $(OPT) -g -Wall -Wextra -Werror $(SAN) \
  $(shell pkg-config --cflags gsl fftw3 hdf5 lapacke 2>/dev/null) -Isrc -DVEHL_REVISION='"$(REV)"'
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

FIGS = fig2 fig3 fig4 fig5 fig6 fig7
DRIVERS = $(FIGS:%=$(B)/figures/%)

all: $(LIB) $(B)/run_tests $(B)/h5cols $(DRIVERS)

$(B)/h5cols: src/tools/h5cols.c | $(B)/.dir
	$(CC) $(CFLAGS) $< $(LDLIBS) -o $@
$(B)/figures/%: figures/%.c $(LIB) | $(B)/.dir
	$(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@

# data: each driver writes its HDF5 file through a temporary name (vehl_io)
data/%.h5: $(B)/figures/%
	$< $@
# figures: gnuplot reads the data; re-plotting never re-solves
figures/%.pdf figures/%.png: figures/%.gp data/%.h5 $(B)/h5cols
	gnuplot -e "data='data/$*.h5'; out='figures/$*'; h5cols='$(B)/h5cols'" $<

data: $(FIGS:%=data/%.h5)
# the figures are independent: both cores (the sub-make keeps `make deps figures` in order)
figures:
	$(MAKE) -j2 figures-all
figures-all: $(FIGS:%=figures/%.pdf)

$(B)/%.o: src/%.c $(wildcard src/*.h) | $(B)/.dir
	$(CC) $(CFLAGS) -c $< -o $@
$(B)/tests/%.o: tests/%.c $(wildcard src/*.h) tests/check.h | $(B)/.dir
	$(CC) $(CFLAGS) -Itests -c $< -o $@
$(LIB): $(LIBOBJ)
	rm -f $@ && ar rcs $@ $^
$(B)/run_tests: $(TESTOBJ) $(LIB)
	$(CC) $(LDFLAGS) $(TESTOBJ) $(LIB) $(LDLIBS) -o $@
# the revision compiled into vehl_io (HDF5 provenance): rebuilt whenever `git describe` changes
$(B)/revision.stamp: FORCE | $(B)/.dir
	@echo "$(REV)" | cmp -s - $@ || echo "$(REV)" > $@
$(B)/vehl_io.o: $(B)/revision.stamp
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

.PHONY: all check clean data figures figures-all deps

# feature fragments (command line, paper, benchmarks ...): mk/*.mk
-include $(wildcard mk/*.mk)
