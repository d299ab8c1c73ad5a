# SPDX-License-Identifier: GPL-3.0-or-later
# figures/common.gp: what every figure script shares (loaded after `data`, `out`, `h5cols` are set).
#   attr(g, name)     one attribute of group g in `data`, as a string (what h5cols --attr prints)
#   h5src(g, d)       the columns d (dataset names) of group g, as a plot's data source
#   h5load(h5pre(g, d) . h5pre(...) ...)   a statement (eval it) reading those sources in one run
#   conv_supply(g)    the supply (inlet) convention and cavitation model of group g, for the
#                     footnote (MODEL.md s. 7; JFO groups: conv_groove)
#   conv_n1(g)        the n = 1 log-term convention of group g
#   finish(fmt)       move the finished file into place; a PDF gets a fixed CreationDate
#                     (SOURCE_DATE_EPOCH, default 0) so that reruns are byte-identical
#   footnote(s)       a small line at the bottom of the page stating the conventions (font fnfont;
#                     eval it after choosing the terminal)
# Okabe-Ito colour-blind-safe colours: okabe(k), k = 1..8
# Reading `data`: each h5cols run starts HDF5 (measured: ~600 runs for the nine figures, one per
# attribute and per plotted curve, twice for pdf and png, the most of `make figures` once the
# solves were fast). So one run (h5cols --gp) holds every attribute, as the variables H5A<key>
# (key: '_' -> "_0", '/' -> "_1", ' ' -> "_2"), and one per script (h5load) its curves, as the
# datablocks $H5D<k> of the sources H5S[k]; attr() and h5src() run h5cols themselves for
# anything those did not hold.
h5c(ch) = ch eq "_" ? "_0" : ch eq "/" ? "_1" : ch eq " " ? "_2" : ch
h5key(s) = strlen(s) == 0 ? "" : h5c(s[1:1]) . h5key(s[2:])
if (exists("data")) { load sprintf("< %s --gp %s", h5cols, data) }
attr(g, name) = exists("H5A" . h5key(g . "/" . name)) ? value("H5A" . h5key(g . "/" . name)) : \
  system(sprintf("%s --attr %s %s %s 2>/dev/null", h5cols, data, g, name))
h5pre(g, d) = sprintf(" -- %s %s", g, d)
h5load(spec) = sprintf("load '< %s --blocks %s%s'", h5cols, data, spec)
array H5S[1]
H5S[1] = '' # no source yet (h5load declares the array anew)
h5find(s, i) = i > |H5S| ? 0 : H5S[i] eq s ? i : h5find(s, i + 1)
h5src(g, d) = h5find(g . " " . d, 1) ? sprintf("$H5D%d", h5find(g . " " . d, 1)) : \
  sprintf("< %s %s %s %s", h5cols, data, g, d)
conv_supply(g) = (attr(g, "cavitation") eq "jfo") ? conv_groove(g) : \
  (attr(g, "theta_supply") eq "nan" || attr(g, "theta_supply") eq "") ? \
  "supply p = 0 opposite the load ({/Symbol q} = 90 deg), Reynolds cavitation" : \
  sprintf("supply p = 0 at {/Symbol q} = %.0f deg, Reynolds cavitation", real(attr(g, "theta_supply"))*180/pi)
# the JFO groove (issue 14): flooded, at theta_supply, width and pressure from the file
conv_groove(g) = sprintf("flooded groove at {/Symbol q} = %.1f deg (width %.0f deg, %.0f Pa), JFO mass-conserving cavitation", \
  real(attr(g, "theta_supply"))*180/pi, real(attr(g, "supply_width"))*180/pi, real(attr(g, "supply_pressure")))
conv_n1(g) = (attr(g, "n1") eq "physical") ? "n = 1 term physical (bonded liner)" : \
  "n = 1 log term with lengths in metres (paper's convention)"
conv_chiJ = "{/Symbol c}_J: journal torque about the journal centre O'"
sde = system("echo ${SOURCE_DATE_EPOCH:-0}")
pdfdate = system(sprintf("date -u -d @%s +%%Y%%m%%d%%H%%M%%S", sde))
finish(fmt) = (fmt eq "pdf") ? \
  system(sprintf("LC_ALL=C sed 's|/CreationDate (D:[0-9]*Z)|/CreationDate (D:%sZ)|' %s.pdf.tmp > %s.pdf.tmp2 && rm %s.pdf.tmp && mv %s.pdf.tmp2 %s.pdf", pdfdate, out, out, out, out, out)) : \
  system(sprintf("mv %s.%s.tmp %s.%s", out, fmt, out, fmt))
fnfont = ",7"
footnote(s) = sprintf("set label 99 \"%s\" at screen 0.01,0.012 left font \"%s\" textcolor rgb \"#404040\" front", s, fnfont)
array okabe[8] = ["#000000", "#E69F00", "#56B4E9", "#009E73", "#F0E442", "#0072B2", "#D55E00", "#CC79A7"]
