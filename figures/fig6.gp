# Fig. 6: upper, chi_J (green), chi_B (black) left axis and eps right axis; lower, chi_vB (black)
# left axis and chi_vB/chi_B [%] right axis; against |w_J|, for F = 1e-3, 2.2e-3, 4e-3 (HS, w_B = 0.2).
# Points whose solve stopped carry status != 0 and are not drawn.
src(k) = sprintf("< %s %s /F%d x status eps chi_J chi_B chi_vB chi_vB_no_n1", h5cols, data, k)
Fv(k) = real(system(sprintf("%s --attr %s /F%d F", h5cols, data, k)))
ok(s, v) = (s == 0 ? v : 1/0)
set logscale x
set xrange [0.2:12]
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 11in,6.5in font ",9" } else { set terminal pngcairo size 1500,900 font ",10" }
  set output sprintf("%s.%s.tmp", out, fmt)
  set multiplot layout 2,3 title "Fig. 6: HS, w_B = 0.2"
  do for [k=0:2] {
    set title sprintf("F = %g", Fv(k))
    set xlabel ""; set ylabel "{/Symbol c}_J, {/Symbol c}_B"; set y2label "{/Symbol e}"
    set ytics nomirror; set y2tics; set yrange [0:*]; set y2range [0:*]
    set key top left
    plot src(k) u (-$1):(ok($2,$4)) w lp pt 7 ps 0.5 lw 2 lc rgb "dark-green" t "{/Symbol c}_J", \
         src(k) u (-$1):(ok($2,$5)) w lp pt 7 ps 0.5 lw 2 lc rgb "black" t "{/Symbol c}_B", \
         src(k) u (-$1):(ok($2,$3)) axes x1y2 w lp pt 6 ps 0.5 lw 1 dt 2 lc rgb "blue" t "{/Symbol e} (right)"
  }
  do for [k=0:2] {
    set title ""
    set xlabel "|w_J|"; set ylabel "{/Symbol c}_{v,B}"; set y2label "{/Symbol c}_{v,B}/{/Symbol c}_B [%]"
    set yrange [0:*]; set y2range [0:100]
    set key top right
    plot src(k) u (-$1):(ok($2,$6)) w lp pt 7 ps 0.5 lw 2 lc rgb "black" t "{/Symbol c}_{v,B}", \
         src(k) u (-$1):(ok($2,$7)) w l dt 3 lw 1 lc rgb "black" t "{/Symbol c}_{v,B} without n=1", \
         src(k) u (-$1):(ok($2,100*$6/$5)) axes x1y2 w lp pt 6 ps 0.5 lw 1 dt 2 lc rgb "red" t "ratio % (right)"
  }
  unset multiplot
  set output
  system(sprintf("mv %s.%s.tmp %s.%s", out, fmt, out, fmt))
}
