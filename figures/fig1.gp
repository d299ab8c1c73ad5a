# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 1: schematic of the journal bearing (no data): bearing of radius R_B about O, journal of
# radius R_J = R_B - c about O' (clearance and eccentricity exaggerated), angle theta counter-clockwise
# from +x, the load W on the journal (downwards), speeds omega_B, omega_J (positive counter-clockwise),
# the supply groove (p = 0) opposite the load, and the film h(theta).
# usage: gnuplot -e "out='figures/fig1'" figures/fig1.gp   (data and h5cols are not read)
if (!exists("data")) { data = "" }
if (!exists("h5cols")) { h5cols = "true" }
load "figures/common.gp"
cs = 0.16; es = 0.09; phi = 20*pi/180        # drawn clearance, eccentricity, attitude angle
ox = es*sin(phi); oy = -es*cos(phi)           # O': below O, turned by the attitude angle
RJ = 1 - cs
set size ratio -1
unset border; unset xtics; unset ytics; unset key
set xrange [-1.6:1.6]; set yrange [-1.45:1.45]
set parametric; set trange [0:2*pi]; set samples 400
set title "Fig. 1: the infinitely long journal bearing (clearance and eccentricity exaggerated)"
# axes through O and the angle theta
set arrow 1 from -1.35,0 to 1.45,0 lc rgb "#808080" lw 1 filled size 0.05,15 front
set arrow 2 from 0,-1.35 to 0,1.45 lc rgb "#808080" lw 1 filled size 0.05,15 front
set label 1 "x" at 1.48,0 left; set label 2 "y" at 0,1.5 center front
th = 35*pi/180
set arrow 3 from 0,0 to cos(th),sin(th) nohead lc rgb "black" dt 2 front
set object 1 circle at 0,0 size 0.45 arc [0:35] nowedge fs empty border lc rgb "black" lw 1 front
set label 3 "{/Symbol q}" at 0.5*cos(th/2),0.5*sin(th/2) left front
set label 4 "R_B" at 0.62*cos(th)-0.05,0.62*sin(th)+0.05 right front
# centres and the line of centres
set label 5 "O" at -0.04,0.06 right front
set label 6 "O'" at ox+0.05,oy-0.04 left textcolor rgb okabe[6] front
set arrow 4 from 0,0 to ox,oy lc rgb okabe[6] lw 1.5 filled size 0.03,20 front
set label 7 "e" at ox/2+0.03,oy/2 left textcolor rgb okabe[6] front
# load on the journal
set arrow 5 from ox,oy to ox,oy-0.55 lc rgb okabe[7] lw 3 filled size 0.06,20 front
set label 8 "W (load)" at ox+0.05,oy-0.5 left textcolor rgb okabe[7] front
# speeds: positive counter-clockwise
set object 2 circle at 0,0 size 1.22 arc [40:75] nowedge fs empty border lc rgb "black" lw 1.5 front
set arrow 6 from 1.22*cos(74*pi/180),1.22*sin(74*pi/180) to 1.22*cos(78*pi/180),1.22*sin(78*pi/180) lc rgb "black" lw 1.5 filled size 0.06,25 front
set label 9 "{/Symbol w}_B" at 1.3*cos(55*pi/180),1.3*sin(55*pi/180) left front
set object 3 circle at ox,oy size 0.5 arc [200:240] nowedge fs empty border lc rgb okabe[4] lw 1.5 front
set arrow 7 from ox+0.5*cos(239*pi/180),oy+0.5*sin(239*pi/180) to ox+0.5*cos(243*pi/180),oy+0.5*sin(243*pi/180) lc rgb okabe[4] lw 1.5 filled size 0.05,25 front
set label 10 "{/Symbol w}_J" at ox+0.42*cos(215*pi/180),oy+0.42*sin(215*pi/180) right textcolor rgb okabe[4] front
set label 11 "R_J = R_B - c" at ox-0.3,oy+0.35 center textcolor rgb okabe[4] front
# supply groove at the top, opposite the load: p = 0 there
set object 4 rectangle from -0.06,0.985 to 0.06,1.09 fs solid 1.0 fc rgb okabe[3] front
set label 12 "supply groove, p = 0\n(opposite the load)" at -0.12,1.25 right textcolor rgb "#0072B2" front
# the film
set label 13 "h({/Symbol q}) = c - e_x cos{/Symbol q} - e_y sin{/Symbol q} + u_B - u_J" at -1.55,-1.32 left front
ac = atan2(oy, ox)
set label 14 "h_{min}" at 1.08*cos(ac)+0.05,1.08*sin(ac)-0.05 left font ",9" front
fnote = "angles counter-clockwise from +x; speeds positive counter-clockwise; the load acts on the journal"
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 5in,4.6in font ",10" } else { set terminal pngcairo size 800,740 font ",12" }
  set output sprintf("%s.%s.tmp", out, fmt)
  fnfont = (fmt eq "pdf") ? ",7" : ",10"; eval footnote(fnote)
  plot cos(t), sin(t) w l lw 2.5 lc rgb "black", \
       1.12*cos(t), 1.12*sin(t) w l lw 0.5 lc rgb "#999999", \
       ox + RJ*cos(t), oy + RJ*sin(t) w filledcurves lc rgb "#e8e8e8", \
       ox + RJ*cos(t), oy + RJ*sin(t) w l lw 2 lc rgb okabe[4]
  set output
  dummy = finish(fmt)
}
