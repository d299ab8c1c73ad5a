# SPDX-License-Identifier: GPL-3.0-or-later
# mk/cli.mk: the `vehl` command line, its configuration fuzzer and valgrind run (issue 5;
# `make install` is in mk/install.mk). The configuration parser (src/tools/vehl_config.c) is its own unit: the fuzzer
# links it without main. libinih is needed by the command line only, not by libvehl.a.

INIH_CFLAGS := $(shell pkg-config --cflags inih 2>/dev/null)
INIH_LIBS := $(shell pkg-config --libs inih 2>/dev/null || echo -linih)
CLI_SRC = src/tools/vehl_cli.c src/tools/vehl_args.c src/tools/vehl_config.c \
  src/tools/vehl_study_run.c src/tools/vehl_dyncli.c
CLI_HDR = src/tools/vehl_config.h src/tools/vehl_args.h src/tools/vehl_study_run.h \
  src/tools/vehl_dyncli.h $(wildcard src/*.h)

$(B)/vehl: $(CLI_SRC) $(CLI_HDR) $(LIB) | $(B)/.dir
	$(CC) $(CFLAGS) -Isrc/tools $(INIH_CFLAGS) $(CLI_SRC) $(LIB) $(LDFLAGS) $(LDLIBS) $(INIH_LIBS) -o $@

all: $(B)/vehl
# the CLI tests run the binary of this build directory (tests/test_cli.c). Every target that
# runs the whole test runner needs it (the paper's verification table too).
CLI_TEST_RUNS = check paper/gen/checks.txt
$(CLI_TEST_RUNS): $(B)/vehl
$(CLI_TEST_RUNS): export VEHL_BIN = $(B)/vehl

# ---- fuzzing the configuration parser (libFuzzer; clang)
FUZZ_CC ?= clang
FUZZ_TIME ?= 60
# the library sources are compiled in with the fuzzer's instrumentation, so that coverage
# guides it through the library's parameter checks too (libinih is a shared library: not seen)
$(B)/fuzz_config: src/tools/fuzz_config.c src/tools/vehl_config.c $(CLI_HDR) $(LIBSRC) | $(B)/.dir
	$(FUZZ_CC) -std=c11 -D_GNU_SOURCE -g -O1 -fsanitize=fuzzer,address,undefined \
	  -fno-sanitize-recover=undefined -Isrc -Isrc/tools $(INIH_CFLAGS) \
	  $(shell pkg-config --cflags gsl fftw3 hdf5 lapacke 2>/dev/null) \
	  src/tools/fuzz_config.c src/tools/vehl_config.c $(LIBSRC) $(LDLIBS) $(INIH_LIBS) -o $@
# the dictionary: section and key names, from the key table through --help
$(B)/fuzz_config.dict: $(B)/vehl
	{ for s in case bearing journal solver sweep study dynamics; do echo "\"[$$s]\""; done; \
	  $(B)/vehl --help | awk '/^  [A-Za-z]/ { print "\"" $$1 "\"" }' | sort -u; \
	  for w in rigid elastic viscoelastic C_1 tau_1 C_2 tau_2 lin log opposite half-plane synchronous; do \
	    echo "\"$$w\""; done; } > $@
fuzz: $(B)/fuzz_config $(B)/fuzz_config.dict
	mkdir -p $(B)/fuzz-corpus $(B)/fuzz-artifacts
	cp examples/*.ini $(B)/fuzz-corpus/
	$(B)/fuzz_config -max_total_time=$(FUZZ_TIME) -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
	  -dict=$(B)/fuzz_config.dict -artifact_prefix=$(B)/fuzz-artifacts/ -print_final_stats=1 \
	  $(B)/fuzz-corpus > $(B)/fuzz.log 2>&1; st=$$?; \
	  grep -E '^(#[0-9]+ +DONE|INFO: seed|stat::number|stat::new|==[0-9]+==ERROR|SUMMARY)' $(B)/fuzz.log; \
	  echo "fuzz: exit $$st, findings in $(B)/fuzz-artifacts: $$(ls $(B)/fuzz-artifacts | wc -l)"; \
	  exit $$st

# ---- fuzzing the argument parser, a tiny solve and the HDF5 writer (issue 10): the input is an
# INI text, a NUL, then arguments one a line (src/tools/fuzz_solve.c). vehl_io.c is compiled in
# with H5Fcreate renamed to the harness's core-driver open (backing store off): nothing is
# written to disk. Seeds: the examples, and the examples with arguments of every kind.
FUZZ_SOLVE_SRC = src/tools/fuzz_solve.c src/tools/vehl_args.c src/tools/vehl_config.c $(LIBSRC)
FUZZ_SOLVE_FLAGS = -std=c11 -D_GNU_SOURCE -g -O1 -DH5Fcreate=fuzz_h5fcreate -Isrc -Isrc/tools \
  $(INIH_CFLAGS) $(shell pkg-config --cflags gsl fftw3 hdf5 lapacke 2>/dev/null)
$(B)/fuzz_solve: $(FUZZ_SOLVE_SRC) $(CLI_HDR) | $(B)/.dir
	$(FUZZ_CC) $(FUZZ_SOLVE_FLAGS) -fsanitize=fuzzer,address,undefined \
	  -fno-sanitize-recover=undefined $(FUZZ_SOLVE_SRC) $(LDLIBS) $(INIH_LIBS) -o $@
FUZZ_SOLVE_ARGS = '' '-o\nx.h5' '--mode=dry' '--mode=dry\n--F=5' '--tol=1e-6\n-q' \
  '--load_angle=720\n--check' '--w_J\n-0.6' '--\nx.ini' '--sweep.parameter=w_J\n--values=-0.4,-0.6' \
  '--theta_supply=45\n-o\ny.h5' '--cavitation=none' '--kernel=half-plane\n--n1=physical'
$(B)/fuzz-solve-corpus/.seeded: $(wildcard examples/*.ini) | $(B)/.dir
	mkdir -p $(B)/fuzz-solve-corpus
	k=0; for f in examples/*.ini; do for a in $(FUZZ_SOLVE_ARGS); do k=$$((k+1)); \
	  { cat $$f; printf '\0'; printf -- "$$a"; } > $(B)/fuzz-solve-corpus/seed$$k; done; done
	touch $@
fuzz-solve: $(B)/fuzz_solve $(B)/fuzz_config.dict $(B)/fuzz-solve-corpus/.seeded
	mkdir -p $(B)/fuzz-solve-artifacts
	$(B)/fuzz_solve -max_total_time=$(FUZZ_TIME) -max_len=4096 -timeout=20 -rss_limit_mb=2048 \
	  -dict=$(B)/fuzz_config.dict -artifact_prefix=$(B)/fuzz-solve-artifacts/ \
	  -print_final_stats=1 $(B)/fuzz-solve-corpus > $(B)/fuzz-solve.log 2>&1; st=$$?; \
	  grep -E '^(#[0-9]+ +DONE|INFO: seed|stat::number|stat::new|==[0-9]+==ERROR|SUMMARY)' $(B)/fuzz-solve.log; \
	  echo "fuzz-solve: exit $$st, findings in $(B)/fuzz-solve-artifacts: $$(ls $(B)/fuzz-solve-artifacts | wc -l)"; \
	  exit $$st
# line coverage of src/ from a replay of the corpus (clang source-based coverage)
$(B)/fuzz_solve_cov: $(FUZZ_SOLVE_SRC) $(CLI_HDR) | $(B)/.dir
	$(FUZZ_CC) $(FUZZ_SOLVE_FLAGS) -fsanitize=fuzzer -fprofile-instr-generate -fcoverage-mapping \
	  $(FUZZ_SOLVE_SRC) $(LDLIBS) $(INIH_LIBS) -o $@
fuzz-solve-cov: $(B)/fuzz_solve_cov
	rm -f $(B)/fuzz-solve-*.profraw
	LLVM_PROFILE_FILE=$(B)/fuzz-solve-%p.profraw $(B)/fuzz_solve_cov -runs=0 $(B)/fuzz-solve-corpus \
	  > $(B)/fuzz-solve-cov.log 2>&1
	llvm-profdata merge -sparse $(B)/fuzz-solve-*.profraw -o $(B)/fuzz-solve.profdata
	llvm-cov report $(B)/fuzz_solve_cov -instr-profile=$(B)/fuzz-solve.profdata $(FUZZ_SOLVE_SRC) \
	  | tee $(B)/fuzz-solve-cov.txt

# ---- valgrind: a representative subset of the tests (operators, the coupled EHL solve and its
# error paths; `dry` alone takes over 10 CPU minutes under memcheck) and the command line on small
# cases: a solve with output, a sweep, the dynamic coefficients with Lund's whirl search, a
# rejected input
VALGRIND = OPENBLAS_NUM_THREADS=1 valgrind -q --error-exitcode=9 --leak-check=full \
  --errors-for-leak-kinds=definite
valgrind: $(B)/run_tests $(B)/vehl
	$(VALGRIND) ./$(B)/run_tests operator ehl > $(B)/valgrind.log; st=$$?; tail -1 $(B)/valgrind.log; \
	  exit $$st
	$(VALGRIND) ./$(B)/vehl examples/hs.ini --N=128 -o $(B)/valgrind.h5 > /dev/null
	$(VALGRIND) ./$(B)/vehl examples/hs-sweep.ini --N=128 --points=3 -q > /dev/null
	$(VALGRIND) ./$(B)/vehl examples/hs.ini --N=128 --F=2e-5 --rotor_mass=5 -q \
	  --coefficients $(B)/valgrind.csv -o $(B)/valgrind.h5 > /dev/null
	$(VALGRIND) ./$(B)/vehl examples/hs.ini --bearing.nu=0.7 2> /dev/null; test $$? -eq 2
	$(VALGRIND) ./$(B)/vehl examples/hs.ini --N=128 --max_iter=1 -o $(B)/valgrind.h5 \
	  > /dev/null 2>&1; test $$? -eq 1
	$(VALGRIND) ./$(B)/vehl examples/hs.ini --N=128 --mode=dry --F=1e-12 -o $(B)/valgrind.h5 \
	  > /dev/null 2>&1; test $$? -eq 1

.PHONY: fuzz fuzz-solve fuzz-solve-cov valgrind
