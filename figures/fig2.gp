# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 2: h/c (blue) and p/E0 (red) against angle; ring kernel solid, half-plane dashed.
# usage: gnuplot -e "data='data/fig2.h5'; out='figures/fig2'; h5cols='build/h5cols'" figures/fig2.gp
load "figures/common.gp"
c  = real(attr("/ring", "c"))
E0 = real(attr("/", "E0"))
eval h5load(h5pre("/ring", "theta h p") . h5pre("/halfplane", "theta h p"))
ring = h5src("/ring", "theta h p")
half = h5src("/halfplane", "theta h p")
set xlabel "{/Symbol q} [deg]"
set ylabel "h/c" textcolor rgb okabe[6]
set y2label "p/E_0" textcolor rgb okabe[7]
set ytics nomirror textcolor rgb okabe[6]
set y2tics textcolor rgb okabe[7]
set xrange [180:360]
set xtics 30
set yrange [0:1.2]
set y2range [0:*]
# the key above the plot area, outside every curve
set key outside top center horizontal maxcols 2
set bmargin 4.5
set title "Fig. 2: elastic EHL, F = 2.2e-3, w_B = 0.2, w_J = -0.4"
fnote = conv_supply("/ring") . "; " . conv_n1("/ring")
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 6.4in,4in font ",10" } else { set terminal pngcairo size 960,600 font ",12" }
  fnfont = (fmt eq "pdf") ? ",7" : ",10"; eval footnote(fnote)
  set output sprintf("%s.%s.tmp", out, fmt)
  plot ring u ($1*180/pi):($2/c) w l lw 2 lc rgb okabe[6] t "h/c, ring", \
       half u ($1*180/pi):($2/c) w l lw 2 dt 2 lc rgb okabe[6] t "h/c, half-plane", \
       ring u ($1*180/pi):($3/E0) axes x1y2 w l lw 2 lc rgb okabe[7] t "p/E_0, ring", \
       half u ($1*180/pi):($3/E0) axes x1y2 w l lw 2 dt 2 lc rgb okabe[7] t "p/E_0, half-plane"
  set output
  dummy = finish(fmt)
}
