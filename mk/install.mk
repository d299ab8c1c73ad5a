# SPDX-License-Identifier: GPL-3.0-or-later
# mk/install.mk: the shared library, the man page, `make install`, `make uninstall` and
# `make check-install` (needs $(LIB), $(LIBOBJ) from Makefile and $(B)/vehl from mk/cli.mk).
#
#   make install                 into PREFIX = /usr/local (needs root): bin/vehl, lib/libvehl.a,
#                                lib/libvehl.so*, include/vehl/*.h, lib/pkgconfig/vehl.pc,
#                                share/man/man1/vehl.1
#   make install PREFIX=$HOME/.local     (or DESTDIR=/tmp/stage for packaging)
#   make uninstall               removes exactly those files (same PREFIX, DESTDIR)
#   make check-install           installs into a temporary DESTDIR, builds examples/example.c
#                                against it through pkg-config (shared and static), runs it and
#                                the installed vehl, uninstalls and checks that nothing is left
PREFIX ?= /usr/local
VEHL_VERSION := $(shell sed -n 's/^\#define VEHL_VERSION "\([0-9][0-9.]*\)"$$/\1/p' src/vehl.h)
# the version becomes part of file and target names: it must be one word of digits and dots
# (a stray word there would name other files as targets, which .DELETE_ON_ERROR may remove)
ifneq ($(words $(VEHL_VERSION))$(shell echo '$(VEHL_VERSION)' | grep -Ex '[0-9]+\.[0-9]+\.[0-9]+'),1$(VEHL_VERSION))
$(error src/vehl.h: cannot read VEHL_VERSION as MAJOR.MINOR.PATCH (got '$(VEHL_VERSION)'))
endif
# soname: while the version is 0.y.z a minor release may change the ABI, so it carries 0.y
VEHL_SOVERSION := $(shell echo $(VEHL_VERSION) | awk -F. '{ print ($$1 == 0 ? $$1 "." $$2 : $$1) }')
SONAME = libvehl.so.$(VEHL_SOVERSION)
SHLIB = $(B)/libvehl.so.$(VEHL_VERSION)

# the same (position-independent) objects as libvehl.a; the links of a build tree, so that
# -L$(B) finds it as an installation would
$(SHLIB) $(B)/$(SONAME) $(B)/libvehl.so &: $(LIBOBJ)
	$(CC) -shared -Wl,-soname,$(SONAME) $(LDFLAGS) $^ $(LDLIBS) -o $(SHLIB)
	ln -sf $(notdir $(SHLIB)) $(B)/$(SONAME)
	ln -sf $(SONAME) $(B)/libvehl.so
all: $(SHLIB)

# the man page: from `vehl --help`, which prints the key table of src/tools/vehl_config.c
$(B)/vehl.1: $(B)/vehl src/tools/vehl_man.awk src/vehl.h
	./$(B)/vehl --help | awk -v version=$(VEHL_VERSION) -f src/tools/vehl_man.awk > $@.tmp
	mv $@.tmp $@
all: $(B)/vehl.1

# pkg-config: the same file serves the shared library (pkg-config --libs vehl) and the static
# one (pkg-config --static --libs vehl, with libvehl.a named); the libraries libvehl needs are
# listed for both, since a static link needs them and a shared one does no harm
$(B)/vehl.pc: src/vehl.h | $(B)/.dir
	printf '%s\n' 'prefix=$(PREFIX)' 'libdir=$${prefix}/lib' 'includedir=$${prefix}/include' '' \
	  'Name: vehl' 'Description: viscoelastohydrodynamic lubrication of polymer journal bearings' \
	  'Version: $(VEHL_VERSION)' 'Requires: gsl fftw3 hdf5 lapacke' \
	  'Cflags: -I$${includedir}' 'Libs: -L$${libdir} -lvehl -lhdf5_hl -lopenblas -lm' > $@
# PREFIX is written into vehl.pc: a changed PREFIX rewrites it
$(B)/vehl.pc: $(B)/prefix.$(subst /,_,$(PREFIX))
$(B)/prefix.%: | $(B)/.dir
	rm -f $(B)/prefix.* && touch $@

# public headers only: vehl_solver_impl.h is the solver's private workspace
HEADERS = $(filter-out src/%_impl.h,$(wildcard src/*.h))
# the installed files, relative to $(DESTDIR)$(PREFIX): install and uninstall share this list
INSTALLED = bin/vehl lib/libvehl.a lib/$(notdir $(SHLIB)) lib/$(SONAME) lib/libvehl.so \
  lib/pkgconfig/vehl.pc share/man/man1/vehl.1 $(HEADERS:src/%=include/vehl/%)
INSTALL_DIRS = bin lib lib/pkgconfig include/vehl share/man/man1
INSTALL_INPUTS = $(LIB) $(SHLIB) $(B)/vehl $(B)/vehl.pc $(B)/vehl.1 $(HEADERS)
# $(call install-into,DESTDIR) and $(call uninstall-from,DESTDIR): one shell command each
install-into = dst="$(1)$(PREFIX)" && \
  for s in $(INSTALL_DIRS); do install -d "$$dst/$$s" || exit 1; done && \
  install -m 755 $(B)/vehl "$$dst/bin/vehl" && \
  install -m 644 $(LIB) "$$dst/lib/libvehl.a" && \
  install -m 755 $(SHLIB) "$$dst/lib/$(notdir $(SHLIB))" && \
  ln -sf $(notdir $(SHLIB)) "$$dst/lib/$(SONAME)" && ln -sf $(SONAME) "$$dst/lib/libvehl.so" && \
  install -m 644 $(HEADERS) "$$dst/include/vehl/" && \
  install -m 644 $(B)/vehl.pc "$$dst/lib/pkgconfig/vehl.pc" && \
  install -m 644 $(B)/vehl.1 "$$dst/share/man/man1/vehl.1"
uninstall-from = dst="$(1)$(PREFIX)" && \
  for f in $(INSTALLED); do rm -f "$$dst/$$f" || exit 1; done && \
  { rmdir "$$dst/include/vehl" 2>/dev/null || true; }

install: $(INSTALL_INPUTS)
	$(call install-into,$(DESTDIR))
uninstall:
	$(call uninstall-from,$(DESTDIR))

# the checks of the installation are test groups run on request (tests/test_cli.c: install,
# uninstall), not part of `make check`
check-install: $(INSTALL_INPUTS) $(B)/run_tests
	@stage=$$(mktemp -d "$${TMPDIR:-/tmp}/vehl-install-XXXXXX") || exit 1; \
	echo "check-install: DESTDIR=$$stage PREFIX=$(PREFIX)"; \
	export VEHL_DESTDIR="$$stage" VEHL_PREFIX='$(PREFIX)' VEHL_SONAME='$(SONAME)' \
	  VEHL_CC='$(CC)' VEHL_SAN='$(SAN)'; \
	{ $(call install-into,$$stage); } && ./$(B)/run_tests install && \
	{ $(call uninstall-from,$$stage); } && ./$(B)/run_tests uninstall; st=$$?; \
	rm -rf "$$stage"; exit $$st

.PHONY: install uninstall check-install
