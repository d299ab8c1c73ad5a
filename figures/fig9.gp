# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 9 (beyond the paper, issue 15): HS at the Fig. 3 point with the bearing a polymer liner of
# thickness t bonded in a rigid housing. Top: h/c and p/E0 for t/R_B = 0.005, 0.02, 0.1 and the
# paper's holed space. Middle: h_min/c, p_max/E0 (left) and chi_B, chi_vB (right) against t/R_B,
# the holed space as horizontal lines. Bottom: the Fig. 3 quantities, holed space vs 2 mm liner.
load "figures/common.gp"
c  = real(attr("/profile1", "c"))
E0 = real(attr("/", "E0"))
np = int(real(attr("/", "profiles")))
tt = real(attr("/", "table_thickness"))
spec = h5pre("/sweep", "x status h_min p_max chi_B chi_vB chi_vB_no_n1")
do for [k=1:np] { spec = spec . h5pre(sprintf("/profile%d", k), "theta p h") }
eval h5load(spec)
prof(k) = h5src(sprintf("/profile%d", k), "theta p h")
tr(k) = real(attr(sprintf("/profile%d", k), "t_over_R_B"))
plab(k) = tr(k) == 0 ? "holed space (paper)" : sprintf("t/R_B = %g", tr(k))
pcol(k) = tr(k) == 0 ? "black" : okabe[1 + k]
sw = h5src("/sweep", "x status h_min p_max chi_B chi_vB chi_vB_no_n1")
ok(s, v) = (s == 0 ? v : 1/0)
hh = real(attr("/table_HS_holed", "h_min"))/c; ph = real(attr("/table_HS_holed", "p_max"))/E0
ch = real(attr("/table_HS_holed", "chi_B")); cvh = real(attr("/table_HS_holed", "chi_vB"))
fnote = conv_supply("/profile1") . "; liner: n = 0, 1 physical (u = 0 at the housing, r = R_B + t); holed space: n = 1 log term in metres (paper)"
# the table: one row per group
tg(k) = word("HS_holed HS_liner SS_holed SS_liner", k)
ta(k, n) = real(attr("/table_" . tg(k), n))
trow(k) = sprintf("%-3s %-17s %7.4f %7.2f %8.5f %10.4e %10.4e %10.4e %10.3e %10.3e %10.3e", \
  substr(tg(k), 1, 2), (k % 2 == 1 ? "holed space" : sprintf("liner t/R_B = %g", tt)), ta(k, "eps"), \
  ta(k, "attitude")*180/pi, ta(k, "h_min")/c, ta(k, "p_max")/E0, ta(k, "chi_B"), ta(k, "chi_J"), \
  ta(k, "chi_vB"), ta(k, "chi_vB_no_n1"), ta(k, "chi_vJ"))
thead = sprintf("%-3s %-17s %7s %7s %8s %10s %10s %10s %10s %10s %10s", "", "bearing", "eps", "att.[deg]", \
  "h_min/c", "p_max/E0", "chi_B", "chi_J", "chi_vB", "no n=1", "chi_vJ")
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 6.4in,8.0in font ",8" } else { set terminal pngcairo size 1100,1380 font ",11" }
  set output sprintf("%s.%s.tmp", out, fmt)
  fnfont = (fmt eq "pdf") ? ",6.5" : ",10"; eval footnote(fnote)
  set multiplot title "Fig. 9: HS at F = 2.2e-3, w_B = 0.2, w_J = -0.4; bearing = liner of thickness t bonded in a rigid housing"
  # top row: profiles (the page is drawn twice, pdf then png: reset what the table unset)
  set border; set ytics mirror; set xtics mirror; unset logscale
  set size 0.5, 0.33
  set xrange [180:360]; set xtics 30; set xlabel "{/Symbol q} [deg]"
  set key top left samplen 2 font ",7"
  set origin 0.0, 0.62
  set title "film h/c"; set ylabel "h/c"; set yrange [0:1.2]
  plot for [k=1:np] prof(k) u ($1*180/pi):($3/c) w l lw 1.8 dt k lc rgb pcol(k) t plab(k)
  set origin 0.5, 0.62
  set title "pressure p/E_0"; set ylabel "p/E_0"; set yrange [0:*]
  plot for [k=1:np] prof(k) u ($1*180/pi):($2/E0) w l lw 1.8 dt k lc rgb pcol(k) t plab(k)
  # middle row: against t/R_B
  set logscale x; set xrange [0.004:4]; set xtics (0.005, 0.02, 0.1, 0.5, 2)
  set xlabel "t/R_B"; set key bottom right
  set origin 0.0, 0.30
  set title "h_{min}/c (left), p_{max}/E_0 (right); dashed: holed space"
  set ylabel "h_{min}/c"; set yrange [0:*]; set ytics nomirror; set y2tics; set y2range [0:*]; set y2label "p_{max}/E_0"
  plot sw u 1:(ok($2,$3/c)) w lp pt 7 ps 0.5 lw 2 lc rgb okabe[6] t "h_{min}/c", \
       sw u 1:(ok($2,$4/E0)) axes x1y2 w lp pt 5 ps 0.5 lw 2 lc rgb okabe[7] t "p_{max}/E_0", \
       hh w l dt 2 lc rgb okabe[6] notitle, ph axes x1y2 w l dt 2 lc rgb okabe[7] notitle
  unset y2tics; unset y2label; set ytics mirror
  set origin 0.5, 0.30
  set title "torque {/Symbol c}_B, hysteresis {/Symbol c}_{v,B}; dashed: holed space"
  set logscale y; set yrange [1e-7:1e-2]; set ylabel "{/Symbol c}"; set format y "10^{%L}"
  plot sw u 1:(ok($2,$5)) w lp pt 7 ps 0.5 lw 2 lc rgb "black" t "{/Symbol c}_B", \
       sw u 1:(ok($2,$6)) w lp pt 5 ps 0.5 lw 2 lc rgb okabe[8] t "{/Symbol c}_{v,B}", \
       sw u 1:(ok($2,$7)) w l dt 3 lw 1.5 lc rgb okabe[8] t "{/Symbol c}_{v,B} without n = 1", \
       ch w l dt 2 lc rgb "black" notitle, cvh w l dt 2 lc rgb okabe[8] notitle
  unset logscale; set format y "% h"
  # bottom: the table
  set origin 0.0, 0.03; set size 1.0, 0.25
  unset border; unset xtics; unset ytics; unset key; set xlabel ""; set ylabel ""
  set xrange [0:1]; set yrange [0:1]
  set title sprintf("Fig. 3 quantities: holed space vs liner t/R_B = %g (2 mm at R_B = 0.1 m)", tt)
  tf = (fmt eq "pdf") ? "Courier,6.5" : "Courier,9"
  set label 10 thead at 0.0, 0.86 left font tf noenhanced
  do for [k=1:4] { set label 10 + k trow(k) at 0.0, 0.86 - 0.15*k left font tf noenhanced }
  plot NaN notitle
  unset label
  unset multiplot
  set output
  dummy = finish(fmt)
}
