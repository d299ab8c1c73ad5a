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

LIBSRC = $(filter-out src/tools/%,$(wildcard src/*.c))
LIBOBJ = $(LIBSRC:src/%.c=build/%.o)
LIB = build/libvehl.a
TESTSRC = $(wildcard tests/*.c)
TESTOBJ = $(TESTSRC:tests/%.c=build/tests/%.o)

FIGS = fig2 fig3 fig4 fig5 fig6
DRIVERS = $(FIGS:%=build/figures/%)

all: $(LIB) build/run_tests build/h5cols $(DRIVERS)

build/h5cols: src/tools/h5cols.c | build/.dir
	$(CC) $(CFLAGS) $< $(LDLIBS) -o $@
build/figures/%: figures/%.c $(LIB) | build/.dir
	$(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@

# data: each driver writes its HDF5 file through a temporary name (vehl_io)
data/%.h5: build/figures/%
	$< $@
# figures: gnuplot reads the data; re-plotting never re-solves
figures/%.pdf figures/%.png: figures/%.gp data/%.h5 build/h5cols
	gnuplot -e "data='data/$*.h5'; out='figures/$*'; h5cols='build/h5cols'" $<

data: $(FIGS:%=data/%.h5)
figures: $(FIGS:%=figures/%.pdf)

build/%.o: src/%.c $(wildcard src/*.h) | build/.dir
	$(CC) $(CFLAGS) -c $< -o $@
build/tests/%.o: tests/%.c $(wildcard src/*.h) tests/check.h | build/.dir
	$(CC) $(CFLAGS) -Itests -c $< -o $@
$(LIB): $(LIBOBJ)
	rm -f $@ && ar rcs $@ $^
build/run_tests: $(TESTOBJ) $(LIB)
	$(CC) $(LDFLAGS) $(TESTOBJ) $(LIB) $(LDLIBS) -o $@
build/.dir:
	mkdir -p build build/tests build/figures && touch $@

deps:
	bash .ci/deps.sh

check: build/run_tests
	./build/run_tests

clean:
	rm -rf build

.PHONY: all check clean data figures deps
