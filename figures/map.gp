# SPDX-License-Identifier: GPL-3.0-or-later
# Design map (examples/map.ini, `make map`): HS, w_B = 0.2, N = 512, over |w_J| x F.
# Left: resisting torque chi_B = C_B/(W R_B); right: minimum film h_min/c; colour maps with
# contour lines. Points whose solve stopped (status != 0: film collapse near zero entrainment,
# no convergence) are marked with crosses and left blank. Red squares: a path (along w_J) jumped
# to another branch there (/study jumped).
# Coexisting steady states: `folds` (data/map-folds.txt, made by `make map`) lists the turning
# points of the load curve in every |w_J| column (arclength in F); between two consecutive folds
# three steady states coexist (one unreachable under load control): drawn as orange bars with the
# folds as circles. A sweep in F crosses them with a jump; the map's paths (along w_J) may too.
L = int(real(system(sprintf("%s --attr %s /study path_length", h5cols, data))))
# one row per point, a blank line after each path (gnuplot's grid rows)
grid = sprintf("< %s %s /study case.w_J case.F status chi_B h_min_c | awk -v L=%d 'NR > 1 && (NR - 1) %% L == 0 { print \"\" } { print }'", h5cols, data, L)
pts = sprintf("< %s %s /study case.w_J case.F status", h5cols, data)
has_branches = system(sprintf("%s %s /study jumped > /dev/null 2>&1 && echo 1 || echo 0", h5cols, data)) + 0
ok(s, v) = (s == 0 ? v : 1/0)
set macros
if (!exists("folds")) folds = ""
if (!exists("coex")) coex = ""
has_folds = strlen(folds) > 0 && system(sprintf("test -s %s && echo 1 || echo 0", folds)) + 0
coexist = has_folds ? sprintf(", '%s' u 1:2:(0):(0):($3-$2):(0) nocontour w vectors nohead lw 3 lc rgb '#e69f00' t 'coexisting steady states (between folds)', '%s' u 1:2:(0) nocontour w p pt 6 ps 0.8 lc rgb '#e69f00' t 'turning point (fold)'", coex, folds) : ""
# the points where a path (along w_J) jumped to another branch since the previous point
# (/study jumped: a turning point passed in w_J; vehl_sweep.c checks every step backwards)
branches = has_branches ? sprintf(", \"< %s %s /study case.w_J case.F jumped\" u (-$1):2:($3 > 0 ? 0 : 1/0) nocontour w p pt 4 ps 1.2 lc rgb 'red' t 'path jumped to another branch (fold in w_J passed)'", h5cols, data) : ""
stopped(s) = (s != 0 ? 0 : 1/0)
set logscale xy
set view map
set pm3d map corners2color c1
set contour base
set cntrparam levels auto 8
set cntrlabel onecolor format "%.3g" start 5 interval 30
unset surface
set xlabel "|w_J|"; set ylabel "F"
set key bottom right opaque
# colour-blind-safe, monotone in lightness (viridis), and the axes on the data
set palette defined (0 "#440154", 1 "#3b528b", 2 "#21918c", 3 "#5ec962", 4 "#fde725")
stats pts u (-$1):2 nooutput
set xrange [STATS_min_x:STATS_max_x]; set yrange [STATS_min_y:STATS_max_y]
set ytics ("0.001" 1e-3, "0.002" 2e-3, "0.003" 3e-3, "0.005" 5e-3)
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 11in,4.5in font ",9" } else { set terminal pngcairo size 1500,620 font ",10" }
  set output sprintf("%s.%s.tmp", out, fmt)
  set multiplot layout 1,2 title "Design map: HS, w_B = 0.2 (examples/map.ini)"
  do for [q in "4 5"] {
    k = q + 0
    set title (k == 4 ? "{/Symbol c}_B" : "h_{min}/c")
    set surface
    splot grid u (-$1):2:(ok($3, column(k))) w pm3d notitle, \
          grid u (-$1):2:(ok($3, column(k))) nosurface w l lc rgb "black" notitle, \
          pts u (-$1):2:(stopped($3)) nocontour w p pt 2 ps 0.8 lc rgb "black" t "stopped" @branches @coexist
  }
  unset multiplot
  set output
  system(sprintf("mv %s.%s.tmp %s.%s", out, fmt, out, fmt))
}
