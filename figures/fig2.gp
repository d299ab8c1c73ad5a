# Fig. 2: h/c (blue) and p/E0 (red) against angle; ring kernel solid, half-plane dashed.
# usage: gnuplot -e "data='data/fig2.h5'; out='figures/fig2'; h5cols='build/h5cols'" figures/fig2.gp
c  = real(system(sprintf("%s --attr %s /ring c", h5cols, data)))
E0 = real(system(sprintf("%s --attr %s / E0", h5cols, data)))
ring = sprintf("< %s %s /ring theta h p", h5cols, data)
half = sprintf("< %s %s /halfplane theta h p", h5cols, data)
set xlabel "{/Symbol q} [deg]"
set ylabel "h/c" textcolor rgb "blue"
set y2label "p/E_0" textcolor rgb "red"
set ytics nomirror textcolor rgb "blue"
set y2tics textcolor rgb "red"
set xrange [180:360]
set xtics 30
set yrange [0:1.2]
set y2range [0:*]
set key top center
set title "Fig. 2: elastic EHL, F = 2.2e-3, w_B = 0.2, w_J = -0.4"
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 5in,3.4in font ",10" } else { set terminal pngcairo size 900,600 font ",11" }
  set output sprintf("%s.%s.tmp", out, fmt)
  plot ring u ($1*180/pi):($2/c) w l lw 2 lc rgb "blue" t "h/c, ring", \
       half u ($1*180/pi):($2/c) w l lw 2 dt 2 lc rgb "blue" t "h/c, half-plane", \
       ring u ($1*180/pi):($3/E0) axes x1y2 w l lw 2 lc rgb "red" t "p/E_0, ring", \
       half u ($1*180/pi):($3/E0) axes x1y2 w l lw 2 dt 2 lc rgb "red" t "p/E_0, half-plane"
  set output
  system(sprintf("mv %s.%s.tmp %s.%s", out, fmt, out, fmt))
}
