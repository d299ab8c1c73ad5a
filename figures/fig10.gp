# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 10: cavitation model and inlet (issue 14). HS at the Fig. 3 point. Left: supply opposite
# the load; right: supply at the maximum film. p/E0 of Reynolds (dashed) and JFO (solid), the JFO
# film fraction (y2), h/c (thin).
load "figures/common.gp"
c  = real(attr("/rey_top", "c"))
E0 = real(attr("/", "E0"))
spec = ""
do for [k=1:2] { spec = spec . h5pre("/rey_".word("top max", k), "theta p h") . h5pre("/jfo_".word("top max", k), "theta p h film_fraction") }
eval h5load(spec)
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 7.2in,3.8in font ",8" } else { set terminal pngcairo size 1300,700 font ",11" }
  set output sprintf("%s.%s.tmp", out, fmt)
  set multiplot layout 1,2 title "Fig. 10: Reynolds vs JFO cavitation, HS, F = 2.2e-3, w_B = 0.2, w_J = -0.4 (N = ".attr("/rey_top", "N").")"
  do for [k=1:2] {
    s = word("top max", k)
    gr = "/rey_".s; gj = "/jfo_".s
    srcr = h5src(gr, "theta p h")
    srcj = h5src(gj, "theta p h film_fraction")
    set title sprintf("supply %s: Reynolds at %.1f deg, JFO groove at %.1f deg\n{/*0.75 %s}\n{/*0.75 %s}", \
      (k == 1 ? "opposite the load" : "at the maximum film"), real(attr(gr, "theta_supply"))*180/pi, \
      real(attr(gj, "theta_supply"))*180/pi, conv_supply(gr), conv_supply(gj))
    set xrange [0:360]; set xtics 60
    set yrange [0:*]; set y2range [0:1.05]
    set ytics nomirror; set y2tics 0.2
    set xlabel "{/Symbol q} [deg]"; set ylabel "p/E_0, h/c x 0.004"; set y2label "film fraction {/Symbol q}_f (JFO)"
    set key at graph 0.5, graph 0.62 center opaque box font ",7"
    plot srcj u ($1*180/pi):($2/E0) w l lw 2 lc rgb okabe[7] t "p/E_0, JFO", \
         srcr u ($1*180/pi):($2/E0) w l lw 2 dt 2 lc rgb okabe[1] t "p/E_0, Reynolds", \
         srcj u ($1*180/pi):($3/c*0.004) w l lw 1 lc rgb okabe[6] t "h/c x 0.004 (JFO)", \
         srcj u ($1*180/pi):4 axes x1y2 w l lw 2 lc rgb okabe[4] t "film fraction (JFO)"
  }
  unset multiplot
  set output
  dummy = finish(fmt)
}
