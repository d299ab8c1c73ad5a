# SPDX-License-Identifier: GPL-3.0-or-later
# Stability map: status of each method on the grid of load F and journal speed |w_J|, per pairing.
# Colour-blind-safe (Okabe-Ito) colours, and a marker shape per status so that it reads in grey too:
# converged (blue square, number = iterations), iteration limit (orange triangle), stalled
# (vermillion circle), film collapse / outside the model (grey diamond), diverged (pink inverted
# triangle), other (black). Green bars: load ranges with coexisting steady states (between two
# turning points of the load curve at that speed; issue 11).
load "figures/common.gp"
src(g) = sprintf("< %s %s /%s F abs_wJ newton_status newton_iterations paper_status paper_iterations", h5cols, data, g)
# coexisting steady states (issue 11): the load intervals between two folds at each speed (group
# /coexist, arclength traces at the same N), a capped bar just right of the speed's column
cx = sprintf("< %s %s /coexist pairing abs_wJ F_lo F_hi", h5cols, data)
gi(g) = (g eq "HS" ? 0 : g eq "SH" ? 1 : 2)
col(s) = (s == 0 ? 0x0072B2 : s == 1 ? 0xE69F00 : s == 2 ? 0xD55E00 : s == 3 ? 0x999999 : s == 6 ? 0xCC79A7 : 0x000000)
shape(s) = (s == 0 ? 5 : s == 1 ? 9 : s == 2 ? 7 : s == 3 ? 13 : s == 6 ? 11 : 3)
Nv = real(attr("/", "N"))
set logscale xy
set xrange [0.2:13]; set yrange [7e-5:1.4e-2]
set xlabel "|w_J|"; set ylabel "F"
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 6.4in,5in font ",7"; ps = 1.9; lf = ",5" } else { set terminal pngcairo size 1500,1050 font ",12"; ps = 3.6; lf = ",8" }
  set output sprintf("%s.%s.tmp", out, fmt)
  set multiplot layout 2,3 title sprintf("Stability map (N = %.0f): status per method and pairing (number: iterations)\nboth: the same start (rigid, eps 0.8; 0.95 on the 64-arc level) and final test (1e-10); each its own continuation and sequencing (README)\n\n", Nv)
  unset key
  do for [m=0:1] {
    do for [g in "HS SH SS"] {
      set title sprintf("%s, %s", g, m == 0 ? "Newton (vehl\\_solve)" : "paper's fixed point")
      plot src(g) u 2:1:(shape(column(3+2*m))):(col(column(3+2*m))) w p pt variable ps ps lc rgb variable notitle, \
           src(g) u 2:1:(column(3+2*m) == 0 ? sprintf("%d", column(4+2*m)) : "") w labels font lf tc rgb "white" notitle, \
           cx u ($1 == gi(g) ? $2 * 1.259 : NaN):3:(0):($4 - $3) w vectors heads size screen 0.006,90 lw 4 lc rgb "#009E73" notitle
    }
  }
  # one key for all panels, in a strip under the title: an empty plot spanning the page
  unset border; unset xtics; unset ytics; unset logscale xy; set xrange [0:1]; set yrange [0:1]
  set xlabel ""; set ylabel ""; set title ""
  set lmargin at screen 0.02; set rmargin at screen 0.98; set tmargin at screen 0.95; set bmargin at screen 0.925
  set key center center horizontal maxrows 1 samplen 1 width -1
  plot NaN w p pt 5 ps 1.5 lc rgb "#0072B2" t "converged", NaN w p pt 9 ps 1.5 lc rgb "#E69F00" t "iteration limit", \
       NaN w p pt 7 ps 1.5 lc rgb "#D55E00" t "stalled", NaN w p pt 13 ps 1.5 lc rgb "#999999" t "film collapse (out of model)", \
       NaN w p pt 11 ps 1.5 lc rgb "#CC79A7" t "diverged", NaN w p pt 3 ps 1.5 lc rgb "black" t "other", \
       NaN w l lw 3 lc rgb "#009E73" t "coexisting states"
  unset multiplot
  set border; set xtics; set ytics; set logscale xy; set xrange [0.2:13]; set yrange [7e-5:1.4e-2]
  set xlabel "|w_J|"; set ylabel "F"
  unset lmargin; unset rmargin; unset tmargin; unset bmargin
  set output
  dummy = finish(fmt)
}
