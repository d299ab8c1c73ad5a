# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 7 (not in the paper): HS, w_B = 0.2, w_J = -0.4. The whole curve of steady states against
# the load F by pseudo-arclength continuation: solid where reachable under load control, dashed on
# the middle branch (the load decreases along the path); the folds as circles; the upward (red) and
# downward (blue) load sweeps as points, their jumps at the folds as arrows (the hysteresis loop).
# Last panel: the fold locus in the (F, |w_J|) plane (one trace per speed).
load "figures/common.gp"
eval h5load(h5pre("/trace", "F h_min_c p_max_E0 chi_B reachable is_fold") . \
  h5pre("/up", "F h_min_c p_max_E0 chi_B status") . h5pre("/down", "F h_min_c p_max_E0 chi_B status") . \
  h5pre("/jumps", "F_from F_to h_min_c_from h_min_c_to p_max_E0_from p_max_E0_to chi_B_from chi_B_to") . \
  h5pre("/locus", "abs_wJ F_fold_upper F_fold_lower"))
tr = h5src("/trace", "F h_min_c p_max_E0 chi_B reachable is_fold")
up = h5src("/up", "F h_min_c p_max_E0 chi_B status")
dn = h5src("/down", "F h_min_c p_max_E0 chi_B status")
jp = h5src("/jumps", "F_from F_to h_min_c_from h_min_c_to p_max_E0_from p_max_E0_to chi_B_from chi_B_to")
lc = h5src("/locus", "abs_wJ F_fold_upper F_fold_lower")
r(a, v) = (a == 1 ? v : 1/0)
u(a, b, v) = (a == 0 || b == 1 ? v : 1/0)
f(a, v) = (a == 1 ? v : 1/0)
ok(s, v) = (s == 0 ? v : 1/0)
lab(q) = (q == 2 ? "h_{min}/c" : (q == 3 ? "p_{max}/E_0" : "{/Symbol c}_B"))
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 11in,7in font ",9" } else { set terminal pngcairo size 1500,950 font ",10" }
  set output sprintf("%s.%s.tmp", out, fmt)
  set multiplot layout 2,2 title "Fig. 7: folds and hysteresis under load control (HS, w_B = 0.2, w_J = -0.4)"
  set xlabel "F = W/(E_0 R_B)"
  set format x "%.1t{/Symbol \264}10^{%T}"
  set key top left
  do for [q=2:4] {
    set ylabel lab(q)
    plot tr u 1:(r($5, column(q))) w l lw 2 lc rgb "black" t "arclength trace (reachable)", \
         tr u 1:(u($5, $6, column(q))) w l lw 2 dt 2 lc rgb "black" t "unreachable branch", \
         tr u 1:(f($6, column(q))) w p pt 6 ps 1.5 lw 2 lc rgb "dark-green" t "fold", \
         up u 1:(ok($5, column(q))) w p pt 7 ps 0.6 lc rgb "red" t "load sweep up", \
         dn u 1:(ok($5, column(q))) w p pt 5 ps 0.5 lc rgb "blue" t "load sweep down", \
         jp u 1:(column(2*q-1)):($2-$1):(column(2*q)-column(2*q-1)) w vectors head filled lw 1.5 lc rgb "magenta" t "sweep jump"
  }
  set ylabel "|w_J|"
  set title "fold locus (region of coexisting steady states between the curves)"
  plot lc u 2:1 w lp pt 7 lw 2 lc rgb "dark-green" t "fold of the light-load branch", \
       lc u 3:1 w lp pt 5 lw 2 lc rgb "dark-red" t "fold of the heavy-load branch"
  unset title
  unset multiplot
  set output
  dummy = finish(fmt)
}
