# SPDX-License-Identifier: GPL-3.0-or-later
# FreeFem++ cross-check of the liner compliance (issue 15, tests/freefem/annulus.edp, ~7 s).
# `make check` always compares the stored data/reference/freefem_annulus.csv with the modal
# formula; `make check-freefem` re-runs FreeFem++ (where installed) and checks the fresh table
# too; `make freefem-reference` regenerates the stored table with its provenance header.
FREEFEM ?= FreeFem++
check-freefem: $(B)/run_tests
	@if command -v $(FREEFEM) >/dev/null 2>&1; then \
	  $(FREEFEM) -nw -v 0 tests/freefem/annulus.edp -out $(B)/freefem_annulus.csv > $(B)/freefem.log 2>&1 \
	    || { cat $(B)/freefem.log; exit 1; }; \
	  VEHL_FREEFEM_CSV=$(B)/freefem_annulus.csv ./$(B)/run_tests liner; \
	else echo "check-freefem: $(FREEFEM) not installed, FreeFem re-run skipped (make check still checks the stored table)"; fi
freefem-reference: | $(B)/.dir
	$(FREEFEM) -nw -v 0 tests/freefem/annulus.edp -out $(B)/freefem_annulus.csv > $(B)/freefem.log 2>&1
	{ echo "# Independent finite-element solution of the liner bonded in a rigid housing (vehl issue 15): tests/freefem/annulus.edp,"; \
	  echo "# generated $$(date -u +%Y-%m-%d) by 'make freefem-reference' (Debian package freefem++ $$(dpkg-query -W -f='$${Version}' freefem++ 2>/dev/null)); plane strain, R_B = 1, G = 1/2, p = 1."; \
	  cat $(B)/freefem_annulus.csv; } > data/reference/freefem_annulus.csv
.PHONY: check-freefem freefem-reference
