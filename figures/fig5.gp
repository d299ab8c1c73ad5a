# Fig. 5: HS, h/c (upper) and p/E0 (lower) for increasing |w_J|, F = 2.2e-3, w_B = 0.2.
n  = int(real(system(sprintf("%s --attr %s / ncurves", h5cols, data))))
E0 = real(system(sprintf("%s --attr %s / E0", h5cols, data)))
c  = real(system(sprintf("%s --attr %s /curve0 c", h5cols, data)))
src(k) = sprintf("< %s %s /curve%d theta h p", h5cols, data, k)
wj(k) = real(system(sprintf("%s --attr %s /curve%d abs_wJ", h5cols, data, k)))
set xrange [200:340]; set xtics 20
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 6in,6in font ",9" } else { set terminal pngcairo size 900,900 font ",10" }
  set output sprintf("%s.%s.tmp", out, fmt)
  set multiplot layout 2,1 title "Fig. 5: HS, F = 2.2e-3, w_B = 0.2, increasing |w_J|"
  set ylabel "h/c"; set yrange [0:0.6]; set xlabel ""
  set key top center horizontal
  plot for [k=0:n-1] src(k) u ($1*180/pi):($2/c) w l lw 2 lc palette frac k/(n-1.0) t sprintf("|w_J| = %.2g", wj(k))
  set ylabel "p/E_0"; set yrange [0:*]; set xlabel "{/Symbol q} [deg]"
  plot for [k=0:n-1] src(k) u ($1*180/pi):($3/E0) w l lw 2 lc palette frac k/(n-1.0) t sprintf("|w_J| = %.2g", wj(k))
  unset multiplot
  set output
  system(sprintf("mv %s.%s.tmp %s.%s", out, fmt, out, fmt))
}
