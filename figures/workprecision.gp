# SPDX-License-Identifier: GPL-3.0-or-later
# Work-precision: error against the Richardson limit vs wall time, Newton (solid, filled) and the
# paper's method (dashed, open), for each of the four paper cases; right: Newton's cost against N
# (power of two, odd 2^k+1, prime below 2^k) with the fitted exponent. Data: data/bench.h5
# (make bench); both methods solve the same discrete problem, so at one N their errors agree.
load "figures/common.gp"
wp(g, m) = sprintf("< %s %s /workprecision/%s/%s N time error", h5cols, data, g, m)
gro = sprintf("< %s %s /growth N time odd_time prime_time dense_time prime_N", h5cols, data)
ex = real(system(sprintf("%s --attr %s /growth exponent", h5cols, data)))
stats gro u 1 nooutput
nmax = STATS_max
cases = "fig2 fig3_HS fig3_SH fig3_SS"
cols = "#1f77b4 #d62728 #2ca02c #9467bd"
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 10in,4in font ",9" } else { set terminal pngcairo size 1400,560 font ",10" }
  set output sprintf("%s.%s.tmp", out, fmt)
  set multiplot layout 1,2 title "Speed against accuracy: the same discretisation, start and final stopping test (1e-10); each method its own measured-best continuation, sequencing and intermediate tolerance (README)"
  set logscale xy
  set xlabel "wall time [s]"; set ylabel "max relative error vs Richardson limit (eps, h_{min}, p_{max}, {/Symbol c}_B, {/Symbol c}_J)"
  set key bottom right
  set format y "10^{%T}"
  set title "work-precision at equal accuracy (Newton: N = 128 ... 4096; paper's method where it ran)"
  plot for [k=1:4] wp(word(cases,k), "newton") u 2:3 w lp lw 2 pt 7 ps 0.6 lc rgb word(cols,k) t sprintf("%s, Newton", word(cases,k)) noenhanced, \
       for [k=1:4] wp(word(cases,k), "paper") u 2:3 smooth unique w lp lw 2 dt 2 pt 6 lc rgb word(cols,k) t sprintf("%s, paper's method (Irons-Tuck)", word(cases,k)) noenhanced
  set title sprintf("Newton cost against N (Fig. 3 HS): fitted time ∝ N^{%.2f}, N = 1024 ... %.0f", ex, nmax)
  set xlabel "N"; set ylabel "wall time [s]"; set key top left; set format y "%g"
  plot gro u 1:2 w lp lw 2 pt 7 lc rgb "black" t "N = 2^k (Newton-Krylov, multigrid)", \
       gro u ($1+1):3 w lp lw 1 dt 3 pt 4 lc rgb "#d62728" t "N = 2^k + 1 (odd)", \
       gro u 6:4 w lp lw 1 dt 4 pt 8 lc rgb "#2ca02c" t "largest prime below 2^k", \
       gro u 1:5 w lp lw 2 dt 2 pt 6 lc rgb "gray40" t "dense reduced Newton (N <= 4096)"
  unset multiplot
  set output
  dummy = finish(fmt)
}
