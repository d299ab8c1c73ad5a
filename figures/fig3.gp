# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 3: for HS, SH, SS: left, deformed bearing contour (x50) with the pressure drawn inward, the
# film force on the journal (red arrow), the load line (dotted) and the line of centres O -> O'
# (blue, dashed) with the attitude angle between them; right, h/c (blue) and p/E0 (red) against angle.
load "figures/common.gp"
c  = real(attr("/HS", "c"))
R  = real(attr("/HS", "R_B"))
E0 = real(attr("/", "E0"))
K = 50.0
cases = "HS SH SS"
spec = ""
do for [k=1:3] { spec = spec . h5pre("/".word(cases, k), "theta p h uB uJ") }
eval h5load(spec)
fnote = conv_supply("/HS") . "; " . conv_n1("/HS")
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 6.4in,8.4in font ",8" } else { set terminal pngcairo size 1100,1400 font ",11" }
  set output sprintf("%s.%s.tmp", out, fmt)
  # the conventions go under the title (the bottom of the page holds the last key)
  set multiplot layout 3,2 title "Fig. 3: F = 2.2e-3, w_B = 0.2, w_J = -0.4 (H = -4.5e-9)\n{/*0.8 " . fnote . "}"
  do for [k=1:3] {
    g = word(cases, k)
    src = h5src("/".g, "theta p h uB uJ")
    pm = real(attr("/".g, "p_max"))
    fx = real(attr("/".g, "Fp_x")); fy = real(attr("/".g, "Fp_y"))
    ex = real(attr("/".g, "ex")); ey = real(attr("/".g, "ey"))
    att = real(attr("/".g, "attitude"))*180/pi
    fn = sqrt(fx*fx + fy*fy)
    # load line: the external load, opposite the film force; line of centres: O -> O'
    aw = atan2(-fy, -fx); ac = atan2(ey, ex)
    # left: contour and pressure
    set size ratio -1
    unset y2tics; unset y2label
    set xrange [-1.25:1.25]; set yrange [-1.25:1.25]
    set xtics 0.5; set ytics 0.5 textcolor rgb "black" mirror
    set xlabel "x/R_B"; set ylabel "y/R_B" textcolor rgb "black"
    set title sprintf("%s: contours (x%.0f), pressure, film force", g, K)
    set key outside below horizontal maxrows 2
    set arrow 1 from 0,0 to 0.7*fx/fn,0.7*fy/fn lc rgb okabe[7] lw 2 filled front
    set arrow 2 from 0,0 to 0.95*cos(aw),0.95*sin(aw) nohead lc rgb "black" lw 1 dt 3 front
    set arrow 3 from 0,0 to 0.95*cos(ac),0.95*sin(ac) lc rgb okabe[6] lw 1.5 dt 2 filled size 0.06,20 front
    a1 = (aw < ac ? aw : ac); a2 = (aw < ac ? ac : aw)
    set object 1 circle at 0,0 size 0.33 arc [a1*180/pi:a2*180/pi] nowedge fs empty border lc rgb okabe[6] lw 1.5 front
    am = (aw + ac)/2 + (att >= 0 ? 0.1 : -0.1)
    set label 1 sprintf("{/Symbol f} = %.1f deg", att) at 0.4*cos(am),0.4*sin(am) textcolor rgb okabe[6] front
    if (att >= 0) { set label 1 left } else { set label 1 right }
    set label 2 "film force" at 0.05,0.45 left textcolor rgb okabe[7] front
    plot src u ((1+K*$4/R)*cos($1)):((1+K*$4/R)*sin($1)) w l lc rgb "black" lw 1.5 t "bearing (x50)", \
         src u ((1-c/R+K*$5/R)*cos($1)):((1-c/R+K*$5/R)*sin($1)) w l lc rgb "#999999" lw 1.5 t "journal (x50)", \
         src u ((1-0.45*$2/pm)*cos($1)):((1-0.45*$2/pm)*sin($1)) w l lc rgb okabe[7] lw 1.5 t "pressure", \
         NaN w l lc rgb "black" dt 3 t "load line", NaN w l lc rgb okabe[6] dt 2 lw 1.5 t "line of centres O->O'"
    unset arrow 1; unset arrow 2; unset arrow 3; unset object 1
    unset label 1; unset label 2
    # right: h/c and p/E0
    set size noratio
    set xrange [180:360]; set xtics 30
    set yrange [0:1.2]; set y2range [0:0.004]
    set ytics nomirror textcolor rgb okabe[6]; set y2tics textcolor rgb okabe[7]
    set xlabel "{/Symbol q} [deg]"; set ylabel "h/c" textcolor rgb okabe[6]; set y2label "p/E_0" textcolor rgb okabe[7]
    set title sprintf("%s: film and pressure (N = %s)", g, attr("/".g, "N"))
    # no key: the axes are coloured like their curves
    unset key
    plot src u ($1*180/pi):($3/c) w l lw 2 lc rgb okabe[6] t "h/c", \
         src u ($1*180/pi):($2/E0) axes x1y2 w l lw 2 lc rgb okabe[7] t "p/E_0"
  }
  unset multiplot
  set output
  dummy = finish(fmt)
}
