# SPDX-License-Identifier: GPL-3.0-or-later
# mk/paper.mk: the paper (paper/vehl.pdf), frozen regression references, digitised-curve checks,
# the README gallery. Data -> macros/tables -> LaTeX; nothing in the paper is typed by hand.
#
#   make paper             paper/vehl.pdf (needs pdflatex: `make paper-deps` installs it)
#   make bless             re-freeze data/regression/*.csv from the current data/*.h5 (deliberate)
#   make check-regression  data/*.h5 against data/regression/*.csv, and the digitised curves
#   make gallery           figures/gallery/*.png (committed copies of the figures for README.md)
#   make digitised-example re-create the worked example data/digitised/*.csv from OUR data
#
# TeX is not part of the set-up command (`make deps figures`), so its packages are not in
# .ci/deps.sh: the paper is an optional product; `make paper-deps` installs them.
# The full tier's outputs (mk/study.mk: figures/stability.pdf, figures/workprecision.pdf,
# data/convergence.md) have no rule: the paper uses them when they exist and never runs a study.
# `make paper` writes only untracked files (paper/gen/, paper/vehl.pdf, $(B)/paper/).
PAPER_TEX_PKGS = texlive-latex-recommended texlive-fonts-recommended
PAPER_OPTFIGS = $(wildcard figures/workprecision.pdf figures/stability.pdf figures/convergence.pdf)
# pdflatex first: checked while the makefiles are read, before anything is built or solved
ifneq ($(filter paper paper/vehl.pdf,$(MAKECMDGOALS)),)
ifeq ($(shell command -v pdflatex 2>/dev/null),)
$(error pdflatex missing: `make paper-deps` installs it ($(PAPER_TEX_PKGS)))
endif
endif
REGRESS = $(FIGS:%=data/regression/%.csv)
DIGITISED = $(wildcard data/digitised/*.csv)

$(B)/vehl_regress: src/tools/vehl_regress.c $(LIB) | $(B)/.dir
	$(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@
$(B)/vehl_macros: src/tools/vehl_macros.c $(LIB) | $(B)/.dir
	$(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@
$(B)/vehl_digitise: src/tools/vehl_digitise.c $(LIB) | $(B)/.dir
	$(CC) $(CFLAGS) $< $(LIB) $(LDLIBS) -o $@

# ---- paper ----
paper/gen/.dir:
	mkdir -p paper/gen $(B)/paper && touch $@
paper/gen/macros.tex: $(B)/vehl_macros $(FIGS:%=data/%.h5) | paper/gen/.dir
	./$(B)/vehl_macros data $@
# the verification tables: the test runner's own lines (value, reference, error, tolerance)
paper/gen/checks.txt: $(B)/run_tests | paper/gen/.dir
	./$(B)/run_tests > $@.tmp; echo "# exit status $$?" >> $@.tmp; mv $@.tmp $@
paper/gen/regression.txt: $(B)/vehl_regress $(FIGS:%=data/%.h5) $(REGRESS) | paper/gen/.dir
	for f in $(FIGS); do ./$(B)/vehl_regress check data/$$f.h5 data/regression/$$f.csv; done > $@.tmp || true; mv $@.tmp $@
paper/gen/digitised.txt: $(B)/run_tests $(FIGS:%=data/%.h5) $(DIGITISED) | paper/gen/.dir
	./$(B)/run_tests digitised > $@.tmp || true; mv $@.tmp $@
paper/gen/tables.tex: paper/tables.awk paper/gen/checks.txt paper/gen/regression.txt paper/gen/digitised.txt
	awk -f paper/tables.awk paper/gen/checks.txt paper/gen/regression.txt paper/gen/digitised.txt > $@.tmp && mv $@.tmp $@
paper/vehl.pdf: paper/vehl.tex paper/gen/macros.tex paper/gen/tables.tex figures/fig1.pdf $(FIGS:%=figures/%.pdf) $(PAPER_OPTFIGS)
	mkdir -p $(B)/paper
	for i in 1 2; do pdflatex -interaction=nonstopmode -halt-on-error -output-directory $(B)/paper paper/vehl.tex > $(B)/paper/pdflatex.log || { tail -30 $(B)/paper/pdflatex.log; exit 1; }; done
	mv $(B)/paper/vehl.pdf $@
paper: paper/vehl.pdf
paper-deps:
	apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $(PAPER_TEX_PKGS)

# ---- frozen regression references (our own output; data/reference/ holds published/analytic) ----
# one description per figure (the CSV's header line); a figure without one is named by its driver
REGRESS_DESC_fig2 = Fig. 2: EHL, ring vs half-plane kernel, F = 2.2e-3
REGRESS_DESC_fig3 = Fig. 3: HS, SH, SS at F = 2.2e-3, w_B = 0.2, w_J = -0.4
REGRESS_DESC_fig4 = Fig. 4: SS contours at the Fig. 3 point
REGRESS_DESC_fig5 = Fig. 5: HS, F = 2.2e-3, increasing |w_J|
REGRESS_DESC_fig6 = Fig. 6: HS sweeps in |w_J| at F = 1e-3, 2.2e-3, 4e-3
REGRESS_DESC_fig7 = Fig. 7: HS, w_J = -0.4, upward and downward load sweeps across the folds (issue 11)
REGRESS_DESC_fig8 = Fig. 8: the steady states of the dynamic-coefficient figure (HH, HS, SH, SS at the Fig. 3 point)
REGRESS_DESC_fig9 = Fig. 9: HS with a liner bonded in a rigid housing, t/R_B sweep and the Fig. 3 table (issue 15)
REGRESS_DESC_fig10 = Fig. 10: Reynolds vs JFO cavitation, supply opposite the load and at the maximum film, HS at the Fig. 3 point
bless: $(FIGS:%=data/%.h5) $(B)/vehl_regress
	mkdir -p data/regression
	$(foreach f,$(FIGS),./$(B)/vehl_regress bless data/$(f).h5 data/regression/$(f).csv "$(or $(REGRESS_DESC_$(f)),figures/$(f).c)" &&) true
check-regression: $(FIGS:%=data/%.h5) $(B)/vehl_regress $(B)/run_tests
	@fail=0; for f in $(FIGS); do [ -f data/regression/$$f.csv ] || continue; ./$(B)/vehl_regress check data/$$f.h5 data/regression/$$f.csv | grep -v '^ok  ' || true; \
	  ./$(B)/vehl_regress check data/$$f.h5 data/regression/$$f.csv > /dev/null || fail=1; done; \
	./$(B)/run_tests digitised || fail=1; exit $$fail

# ---- gallery and the digitised worked example ----
figures/gallery/%.png: figures/%.png
	mkdir -p figures/gallery && cp $< $@
gallery: figures/gallery/fig1.png $(FIGS:%=figures/gallery/%.png)
digitised-example: $(B)/vehl_digitise data/fig3.h5 data/fig6.h5
	./$(B)/vehl_digitise

.PHONY: paper paper-deps bless check-regression gallery digitised-example

# the paper's own statements (quoted, with provenance) as macros
paper/gen/statements.tex: paper/statements.csv | paper/gen/.dir
	awk -F, '!/^#/ && NR > 1 && $$1 != "key" { printf "\\vehldef{%s}{%s}\n", $$1, $$2 }' $< > $@.tmp && mv $@.tmp $@
paper/vehl.pdf: paper/gen/statements.tex

# the convergence study (full tier, `make convergence`, mk/study.mk): used when
# data/convergence.md exists (a file without a rule: it cannot start the study)
paper/gen/convergence.tex: paper/convergence.awk $(wildcard data/convergence.md) | paper/gen/.dir
	if [ -s data/convergence.md ]; then awk -f paper/convergence.awk data/convergence.md; \
	else echo '\newcommand{\tableconvergence}{\par\emph{(No convergence study in data/: run make convergence.)}\par}'; fi > $@.tmp
	mv $@.tmp $@
paper/vehl.pdf: paper/gen/convergence.tex
