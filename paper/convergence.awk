# SPDX-License-Identifier: GPL-3.0-or-later
# paper/convergence.awk: data/convergence.md (written by figures/convergence.c) -> a LaTeX table
function tex(s) { gsub(/_/, "\\_", s); gsub(/%/, "\\%", s); gsub(/&/, "\\\\&", s); return s }
BEGIN { FS = "|" }
/^\| *case/ { hdr = 1; next }
/^\|---/ { next }
/^\|/ && hdr {
  row[++n] = tex(trim($2)) " & " tex(trim($3)) " & " trim($4) " & " trim($5) " & " trim($6) " \\\\"
}
function trim(s) { sub(/^ +/, "", s); sub(/ +$/, "", s); return s }
END {
  if (!n) { print "convergence.awk: no rows" > "/dev/stderr"; exit 1 }
  print "\\newcommand{\\tableconvergence}{\\begin{table}[htbp]\\centering\\footnotesize"
  print "\\caption{Convergence in the number of elements $N$ (\\texttt{figures/convergence.c}, \\texttt{data/convergence.md}): Richardson limit and observed order from the three finest grids, and the relative discretisation error at $N=1024$, the resolution of the figures.}\\label{tab:convergence}"
  print "\\begin{tabular}{@{}llrrr@{}}\\toprule case & quantity & limit & observed order & rel.\\ error at $N=1024$ \\\\\\midrule"
  for (i = 1; i <= n; i++) print row[i]
  print "\\bottomrule\\end{tabular}\\end{table}}"
}
