# Stability map: status of each method on the grid of load F and journal speed |w_J|, per pairing.
# Colours: converged (green, number = iterations), iteration limit (orange), stalled (red),
# film collapse / outside the model (grey), diverged (purple).
src(g) = sprintf("< %s %s /%s F abs_wJ newton_status newton_iterations paper_status paper_iterations", h5cols, data, g)
col(s) = (s == 0 ? 0x2ca02c : s == 1 ? 0xff7f0e : s == 2 ? 0xd62728 : s == 3 ? 0x999999 : s == 6 ? 0x9467bd : 0x000000)
Nv = real(system(sprintf("%s --attr %s / N", h5cols, data)))
set logscale xy
set xrange [0.2:13]; set yrange [7e-5:1.4e-2]
set xlabel "|w_J|"; set ylabel "F"
unset key
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 11in,7in font ",8" } else { set terminal pngcairo size 1500,950 font ",9" }
  set output sprintf("%s.%s.tmp", out, fmt)
  set multiplot layout 2,3 title sprintf("Stability map (N = %.0f): green converged (iterations), orange iteration limit, red stalled, grey film collapse, purple diverged", Nv)
  do for [m=0:1] {
    do for [g in "HS SH SS"] {
      set title sprintf("%s, %s", g, m == 0 ? "Newton (vehl\\_solve)" : "paper's fixed point")
      plot src(g) u 2:1:(col(column(3+2*m))) w p pt 5 ps 4.2 lc rgb variable, \
           src(g) u 2:1:(column(3+2*m) == 0 ? sprintf("%d", column(4+2*m)) : "") w labels font ",7" tc rgb "white"
    }
  }
  unset multiplot
  set output
  system(sprintf("mv %s.%s.tmp %s.%s", out, fmt, out, fmt))
}
