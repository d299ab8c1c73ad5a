# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 4: SS, undeformed (dashed) and deformed x K (solid) contours: journal black, bearing blue.
load "figures/common.gp"
g = "/SS"
at(n) = real(attr(g, n))
R = at("R_B"); c = at("c"); K = at("K"); ex = at("ex"); ey = at("ey")
RJ = R - c
eval h5load(h5pre(g, "theta uB uJ"))
src = h5src(g, "theta uB uJ")
bLE = at("bearing_LE"); bTE = at("bearing_TE"); jLE = at("journal_LE"); jTE = at("journal_TE")
set size ratio -1
set xrange [-1.05:1.05]; set yrange [-1.2:-0.35]
set xlabel "x/R_B"; set ylabel "y/R_B"
# the key below the plot, outside every curve
set key outside below horizontal maxcols 2
fnote = conv_supply(g) . "; " . conv_n1(g)
# the conventions go under the title (the bottom holds the key)
set title sprintf("Fig. 4: SS, contours magnified K = %.0f (F = 2.2e-3, w_B = 0.2, w_J = -0.4)\n{/*0.75 %s}", K, fnote)
r_l = 0.8
set label 1 "bearing L.E." at 1.2*cos(bLE),1.2*sin(bLE) center textcolor rgb okabe[6]
set label 2 "bearing T.E." at 1.2*cos(bTE),1.2*sin(bTE) center textcolor rgb okabe[6]
set label 3 "journal L.E." at r_l*cos(jLE),r_l*sin(jLE) center
set label 4 "journal T.E." at r_l*cos(jTE),r_l*sin(jTE) center
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 6.4in,3.8in font ",9" } else { set terminal pngcairo size 1000,600 font ",11" }
  set output sprintf("%s.%s.tmp", out, fmt)
  plot src u (cos($1)):(sin($1)) w l dt 2 lc rgb okabe[6] t "bearing, undeformed", \
       src u ((1+K*$2/R)*cos($1)):((1+K*$2/R)*sin($1)) w l lw 2 lc rgb okabe[6] t "bearing, deformed", \
       src u ((ex+RJ*cos($1))/R):((ey+RJ*sin($1))/R) w l dt 2 lc rgb "black" t "journal, undeformed", \
       src u ((ex+(RJ+K*$3)*cos($1))/R):((ey+(RJ+K*$3)*sin($1))/R) w l lw 2 lc rgb "black" t "journal, deformed"
  set output
  dummy = finish(fmt)
}
