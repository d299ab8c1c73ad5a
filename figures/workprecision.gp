# Work-precision: error against wall time, Newton (solid) and the paper's method (dashed), per case;
# right: Newton cost against N with the fitted exponent. Data: data/bench.h5 (make bench).
src(g) = sprintf("< %s %s /%s N newton_time newton_error paper_time paper_error", h5cols, data, g)
gro = sprintf("< %s %s /growth N time dense_time", h5cols, data)
ex = real(system(sprintf("%s --attr %s /growth exponent", h5cols, data)))
cases = "fig2 fig3_HS fig3_SH fig3_SS"
cols = "#1f77b4 #d62728 #2ca02c #9467bd"
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 10in,4in font ",9" } else { set terminal pngcairo size 1400,560 font ",10" }
  set output sprintf("%s.%s.tmp", out, fmt)
  set multiplot layout 1,2 title "Speed against accuracy (same N and stopping test; error vs Newton at N = 4096)"
  set logscale xy
  set xlabel "wall time [s]"; set ylabel "max relative error (eps, h_{min}, p_{max}, {/Symbol c}_B, {/Symbol c}_J)"
  set key bottom left
  set title "work-precision (points: N = 128 ... 1024)"
  plot for [k=1:4] src(word(cases,k)) u 2:3 w lp lw 2 pt 7 lc rgb word(cols,k) t sprintf("%s, Newton", word(cases,k)) noenhanced, \
       for [k=1:4] src(word(cases,k)) u 4:5 w lp lw 2 dt 2 pt 6 lc rgb word(cols,k) t sprintf("%s, paper's fixed point", word(cases,k)) noenhanced
  set title sprintf("Newton cost against N (Fig. 3 HS): fast path t ~ N^{%.2f} for N >= 1024", ex)
  set xlabel "N"; set ylabel "wall time [s]"; set key top left
  plot gro u 1:2 w lp lw 2 pt 7 lc rgb "black" t "Newton-Krylov (fast path, N >= 1024)", \
       gro u 1:3 w lp lw 2 dt 2 pt 6 lc rgb "black" t "dense reduced Newton"
  unset multiplot
  set output
  system(sprintf("mv %s.%s.tmp %s.%s", out, fmt, out, fmt))
}
