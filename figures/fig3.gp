# Fig. 3: for HS, SH, SS: left, deformed bearing contour (x50) with the pressure drawn inward and
# the film force on the journal (red arrow); right, h/c (blue) and p/E0 (red) against angle.
c  = real(system(sprintf("%s --attr %s /HS c", h5cols, data)))
R  = real(system(sprintf("%s --attr %s /HS R_B", h5cols, data)))
E0 = real(system(sprintf("%s --attr %s / E0", h5cols, data)))
K = 50.0
cases = "HS SH SS"
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 8in,9in font ",9" } else { set terminal pngcairo size 1100,1250 font ",10" }
  set output sprintf("%s.%s.tmp", out, fmt)
  set multiplot layout 3,2 title "Fig. 3: F = 2.2e-3, w_B = 0.2, w_J = -0.4 (H = -4.5e-9)"
  do for [k=1:3] {
    g = word(cases, k)
    src = sprintf("< %s %s /%s theta p h uB uJ", h5cols, data, g)
    pm = real(system(sprintf("%s --attr %s /%s p_max", h5cols, data, g)))
    fx = real(system(sprintf("%s --attr %s /%s Fp_x", h5cols, data, g)))
    fy = real(system(sprintf("%s --attr %s /%s Fp_y", h5cols, data, g)))
    att = real(system(sprintf("%s --attr %s /%s attitude", h5cols, data, g)))*180/pi
    fn = sqrt(fx*fx + fy*fy)
    # left: contour and pressure
    set size ratio -1
    unset y2tics; unset y2label
    set xrange [-1.25:1.25]; set yrange [-1.25:1.25]
    set xtics 0.5; set ytics 0.5 textcolor rgb "black" mirror
    set xlabel "x/R_B"; set ylabel "y/R_B" textcolor rgb "black"
    set title sprintf("%s: deformed contours (x%.0f), pressure, film force (attitude %.1f deg)", g, K, att)
    set arrow 1 from 0,0 to 0.7*fx/fn,0.7*fy/fn lc rgb "red" lw 2 filled front
    plot src u ((1+K*$4/R)*cos($1)):((1+K*$4/R)*sin($1)) w l lc rgb "black" lw 1.5 t "bearing (x50)", \
         src u ((1-c/R+K*$5/R)*cos($1)):((1-c/R+K*$5/R)*sin($1)) w l lc rgb "dark-grey" lw 1.5 t "journal (x50)", \
         src u ((1-0.45*$2/pm)*cos($1)):((1-0.45*$2/pm)*sin($1)) w l lc rgb "red" lw 1.5 t "pressure"
    unset arrow 1
    # right: h/c and p/E0
    set size noratio
    set xrange [180:360]; set xtics 30
    set yrange [0:1.2]; set y2range [0:0.004]
    set ytics nomirror textcolor rgb "blue"; set y2tics textcolor rgb "red"
    set xlabel "{/Symbol q} [deg]"; set ylabel "h/c" textcolor rgb "blue"; set y2label "p/E_0" textcolor rgb "red"
    set title sprintf("%s: film and pressure", g)
    plot src u ($1*180/pi):($3/c) w l lw 2 lc rgb "blue" t "h/c", \
         src u ($1*180/pi):($2/E0) axes x1y2 w l lw 2 lc rgb "red" t "p/E_0"
  }
  unset multiplot
  set output
  system(sprintf("mv %s.%s.tmp %s.%s", out, fmt, out, fmt))
}
