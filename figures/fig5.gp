# SPDX-License-Identifier: GPL-3.0-or-later
# Fig. 5: HS, h/c (upper) and p/E0 (lower) for increasing |w_J|, F = 2.2e-3, w_B = 0.2.
# One colour per |w_J| from a colour-blind-safe sequential scale (viridis: dark = slow); no colour bar:
# the key, right of the upper panel, names each curve's |w_J|.
load "figures/common.gp"
n  = int(real(attr("/", "ncurves")))
E0 = real(attr("/", "E0"))
c  = real(attr("/curve0", "c"))
spec = ""
do for [k=0:n-1] { spec = spec . h5pre(sprintf("/curve%d", k), "theta h p") }
eval h5load(spec)
src(k) = h5src(sprintf("/curve%d", k), "theta h p")
wj(k) = real(attr(sprintf("/curve%d", k), "abs_wJ"))
set palette defined (0 "#440154", 0.25 "#3b528b", 0.5 "#21918c", 0.75 "#5ec962", 1 "#fde725")
unset colorbox
set xrange [200:340]; set xtics 20
fnote = conv_supply("/curve0") . "; " . conv_n1("/curve0")
do for [fmt in "pdf png"] {
  if (fmt eq "pdf") { set terminal pdfcairo size 6.4in,6in font ",9" } else { set terminal pngcairo size 960,900 font ",12" }
  set output sprintf("%s.%s.tmp", out, fmt)
  fnfont = (fmt eq "pdf") ? ",7" : ",10"; eval footnote(fnote)
  set multiplot layout 2,1 title "Fig. 5: HS, F = 2.2e-3, w_B = 0.2, increasing |w_J|"
  # both panels share their margins, so that the key beside the upper one leaves them aligned
  set lmargin at screen 0.11; set rmargin at screen 0.78
  set tmargin at screen 0.94; set bmargin at screen 0.56
  set ylabel "h/c"; set yrange [0:0.6]; set xlabel ""
  set key at screen 0.99, screen 0.9 right top vertical title "|w_J|" box opaque
  plot for [k=0:n-1] src(k) u ($1*180/pi):($2/c) w l lw 2 lc palette frac 0.9*k/(n-1.0) t sprintf("%.2g", wj(k))
  unset key
  set tmargin at screen 0.51; set bmargin at screen 0.11
  set ylabel "p/E_0"; set yrange [0:*]; set xlabel "{/Symbol q} [deg]"
  plot for [k=0:n-1] src(k) u ($1*180/pi):($3/E0) w l lw 2 lc palette frac 0.9*k/(n-1.0) notitle
  unset multiplot
  set output
  dummy = finish(fmt)
}
