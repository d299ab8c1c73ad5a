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

all: $(LIB) build/run_tests

build/%.o: src/%.c $(wildcard src/*.h) | build
	$(CC) $(CFLAGS) -c $< -o $@
build/tests/%.o: tests/%.c $(wildcard src/*.h) tests/check.h | build
	$(CC) $(CFLAGS) -Itests -c $< -o $@
$(LIB): $(LIBOBJ)
	rm -f $@ && ar rcs $@ $^
build/run_tests: $(TESTOBJ) $(LIB)
	$(CC) $(LDFLAGS) $(TESTOBJ) $(LIB) $(LDLIBS) -o $@
build:
	mkdir -p build build/tests build/figures

check: build/run_tests
	./build/run_tests

clean:
	rm -rf build

.PHONY: all check clean
