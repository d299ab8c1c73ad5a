# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 8: dynamic coefficients against Omega/omega_J at the Fig. 3 point: upper row K c/W
# (kxx, kxy, kyx, kyy), lower row C c omega/W, omega = |omega_J|; HS, SH, SS and the rigid bearing HH
# at the same load. The y range of each panel is that of the soft pairings; HH's value (independent
# of Omega: a rigid film's Z = K + i Omega C exactly) is written in the panel, its line drawn when
# inside the range.
load "figures/common.gp"
soft = "HS SH SS"
col(g) = (g eq "HH") ? okabe[1] : (g eq "HS") ? okabe[6] : (g eq "SH") ? okabe[7] : okabe[4]
src(g, q) = h5src(sprintf("/%s/dynamics", g), sprintf("ratio %s_nd", q))
names = "kxx kxy kyx kyy cxx cxy cyx cyy"
spec = ""
do for [i=1:4] { do for [j=1:8] { spec = spec . h5pre(sprintf("/%s/dynamics", word("HH HS SH SS", i)), sprintf("ratio %s_nd", word(names, j))) } }
eval h5load(spec)
sum_err(g) = sprintf(" %s %.2g %%, %.2g %%", g, attr("/" . g . "/dynamics", "err_K_max") * 100, \
  attr("/" . g . "/dynamics", "err_C_max") * 100)
fnote = conv_supply("/HS") . "; " . conv_n1("/HS") . "; cavitation boundary held (MODEL.md s. 8); " . \
  "K, C even in {/Symbol W} (real system); N = " . attr("/HS", "N")
errline = "grid error (N vs N/2 arcs, largest over {/Symbol W}) of K, C:" . \
  sum_err("HH") . ";" . sum_err("HS") . ";" . sum_err("SH") . ";" . sum_err("SS")
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 9in,5in font ",8" } else { set terminal pngcairo size 1500,840 font ",11" }
  set output sprintf("%s.%s.tmp", out, fmt)
  fnfont = (fmt eq "pdf") ? ",7" : ",10"; eval footnote(fnote)
  set multiplot layout 2,4 title "Fig. 8: dynamic stiffness K c/W and damping C c{/Symbol w}/W, {/Symbol w} = |{/Symbol w}_J|, F = 2.2e-3, w_B = 0.2, w_J = -0.4\n" . errline
  set xrange [-2:2]; set xtics 1; set grid lc rgb "#dddddd"
  do for [j=1:8] {
    q = word(names, j)
    set yrange [*:*]
    stats src("HH", q) u 2 nooutput
    hh = STATS_mean
    # the y range of the soft pairings
    lo = 1e300; hi = -1e300
    do for [g in soft] {
      stats src(g, q) u 2 nooutput
      lo = (STATS_min < lo) ? STATS_min : lo; hi = (STATS_max > hi) ? STATS_max : hi
    }
    pad = (hi - lo) > 0 ? 0.1*(hi - lo) : 0.1*abs(hi) + 1e-3
    set yrange [lo - pad : hi + pad]
    set label 1 sprintf("HH: %.3g", hh) at graph 0.03, graph 0.93 left textcolor rgb okabe[1] front
    set title sprintf("%s %s", substr(q, 1, 1) eq "k" ? "K" : "C", substr(q, 2, 3))
    set xlabel (j > 4) ? "{/Symbol W}/{/Symbol w}_J" : ""
    set ylabel (j == 1) ? "K c/W" : (j == 5) ? "C c{/Symbol w}/W" : ""
    if (j == 1) { set key top right font ",7" } else { unset key }
    plot for [g in "HH HS SH SS"] src(g, q) u 1:2 w l lw (g eq "HH" ? 1.5 : 2) dt 1 + (g eq "HH") lc rgb col(g) t g
    unset label 1
  }
  unset multiplot
  set output
  dummy = finish(fmt)
}
