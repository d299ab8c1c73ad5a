# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 6: upper, chi_J (green), chi_B (black) left axis and eps right axis; lower, chi_vB (black)
# left axis and chi_vB/chi_B [%] right axis; against |w_J|, for F = 1e-3, 2.2e-3, 4e-3 (HS, w_B = 0.2).
# Points whose solve stopped carry status != 0: no value is drawn, a cross on the axis marks them.
# The sweep groups carry no convention attributes: fig6.c uses the solver defaults (supply opposite
# the load, the paper's n = 1 term) and chi_J from T_J, the torque about the journal centre.
load "figures/common.gp"
src(k) = h5src(sprintf("/F%d", k), "x status eps chi_J chi_B chi_vB chi_vB_no_n1")
spec = ""
do for [k=0:2] { spec = spec . h5pre(sprintf("/F%d", k), "x status eps chi_J chi_B chi_vB chi_vB_no_n1") }
eval h5load(spec)
Fv(k) = real(attr(sprintf("/F%d", k), "F"))
ok(s, v) = (s == 0 ? v : 1/0)
stopped(s) = (s != 0 ? 0 : 1/0)
fnote = "supply p = 0 opposite the load ({/Symbol q} = 90 deg), Reynolds cavitation; n = 1 log term in metres (paper); " . conv_chiJ
set logscale x
set xrange [0.2:12]
set xtics (0.2, 0.5, 1, 2, 5, 10)
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 6.4in,5.2in font ",8" } else { set terminal pngcairo size 1400,1000 font ",13" }
  set output sprintf("%s.%s.tmp", out, fmt)
  fnfont = (fmt eq "pdf") ? ",6.5" : ",11"; eval footnote(fnote)
  # fixed panel frames; the two keys sit outside them (top, and between the rows)
  set multiplot layout 2,3 title "Fig. 6: HS, w_B = 0.2" margins 0.08,0.92,0.10,0.85 spacing 0.1,0.15
  do for [k=0:2] {
    set title sprintf("F = %g", Fv(k))
    set xlabel ""; set ylabel (k == 0 ? "{/Symbol c}_J, {/Symbol c}_B" : ""); set y2label (k == 2 ? "{/Symbol e}" : "")
    set ytics nomirror; set y2tics; set yrange [0:*]; set y2range [0:*]
    unset key
    set lmargin at screen 0.08 + 0.31*k; set rmargin at screen 0.08 + 0.31*k + 0.22
    set tmargin at screen 0.86; set bmargin at screen 0.58
    plot src(k) u (-$1):(ok($2,$4)) w lp pt 7 ps 0.4 lw 2 lc rgb okabe[4] t "{/Symbol c}_J (about O')", \
         src(k) u (-$1):(ok($2,$5)) w lp pt 7 ps 0.4 lw 2 lc rgb "black" t "{/Symbol c}_B", \
         src(k) u (-$1):(ok($2,$3)) axes x1y2 w lp pt 6 ps 0.4 lw 1 dt 2 lc rgb okabe[6] t "{/Symbol e} (right axis)", \
         src(k) u (-$1):(stopped($2)) w p pt 2 ps 1.6 lw 2.5 lc rgb okabe[8] notitle
  }
  do for [k=0:2] {
    set title ""
    set xlabel "|w_J|"; set ylabel (k == 0 ? "{/Symbol c}_{v,B}" : ""); set y2label (k == 2 ? "{/Symbol c}_{v,B}/{/Symbol c}_B [%]" : "")
    set yrange [0:*]; set y2range [0:100]
    unset key
    set lmargin at screen 0.08 + 0.31*k; set rmargin at screen 0.08 + 0.31*k + 0.22
    set tmargin at screen 0.43; set bmargin at screen 0.13
    plot src(k) u (-$1):(ok($2,$6)) w lp pt 7 ps 0.4 lw 2 lc rgb "black" t "{/Symbol c}_{v,B}", \
         src(k) u (-$1):(ok($2,$7)) w l dt 3 lw 1.5 lc rgb "black" t "{/Symbol c}_{v,B} without n = 1", \
         src(k) u (-$1):(ok($2,100*$6/$5)) axes x1y2 w lp pt 6 ps 0.4 lw 1 dt 2 lc rgb okabe[7] t "{/Symbol c}_{v,B}/{/Symbol c}_B % (right axis)", \
         src(k) u (-$1):(stopped($2)) w p pt 2 ps 1.6 lw 2.5 lc rgb okabe[8] notitle
  }
  # the keys: empty plots spanning the page, only their keys drawn
  unset border; unset xtics; unset ytics; unset y2tics; unset x2tics; unset logscale x
  set xlabel ""; set ylabel ""; set y2label ""; set title ""; set xrange [0:1]; set yrange [0:1]
  set lmargin at screen 0.02; set rmargin at screen 0.98
  set tmargin at screen 0.94; set bmargin at screen 0.90
  set key center center horizontal samplen 2
  plot NaN w lp pt 7 ps 0.4 lw 2 lc rgb okabe[4] t "{/Symbol c}_J (about O')", \
       NaN w lp pt 7 ps 0.4 lw 2 lc rgb "black" t "{/Symbol c}_B", \
       NaN w lp pt 6 ps 0.4 lw 1 dt 2 lc rgb okabe[6] t "{/Symbol e} (right axis)", \
       NaN w p pt 2 ps 1.6 lw 2.5 lc rgb okabe[8] t "stopped (status {/Symbol \271} 0): no result"
  set tmargin at screen 0.505; set bmargin at screen 0.465
  plot NaN w lp pt 7 ps 0.4 lw 2 lc rgb "black" t "{/Symbol c}_{v,B}", \
       NaN w l dt 3 lw 1.5 lc rgb "black" t "{/Symbol c}_{v,B} without n = 1", \
       NaN w lp pt 6 ps 0.4 lw 1 dt 2 lc rgb okabe[7] t "{/Symbol c}_{v,B}/{/Symbol c}_B % (right axis)", \
       NaN w p pt 2 ps 1.6 lw 2.5 lc rgb okabe[8] t "stopped"
  unset multiplot
  set border; set xtics; set ytics; set logscale x; set xrange [0.2:12]; set xtics (0.2, 0.5, 1, 2, 5, 10)
  set output
  dummy = finish(fmt)
}
