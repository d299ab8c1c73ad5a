# SPDX-License-Identifier: GPL-3.0-or-later
# paper/tables.awk: the verification tables of the paper, from the test runner's own lines
#
#   awk -f paper/tables.awk checks.txt regression.txt digitised.txt > paper/gen/tables.tex
#
# checks.txt is `build/run_tests` output: one line per check, "ok  |FAIL NAME: VALUE vs REF (err E,
# tol T = ...; PROVENANCE)". Nothing is retyped: each row is a check as it ran, with its reference,
# error and tolerance. A table whose pattern matches no check stops the build (a renamed check must
# not silently empty a table). Portable awk (mawk): no gensub, no match() arrays.

function tex(s) {
  gsub(/\\/, "\\textbackslash{}", s); gsub(/_/, "\\_", s); gsub(/%/, "\\%", s); gsub(/&/, "\\\\&", s)
  gsub(/#/, "\\#", s); gsub(/\^/, "\\^{}", s); gsub(/~/, "\\~{}", s); gsub(/\$/, "\\$", s)
  gsub(/>=/, "$\\geq$", s); gsub(/<=/, "$\\leq$", s); gsub(/ < /, " $<$ ", s); gsub(/ > /, " $>$ ", s)
  return s
}
function num(x) { return sprintf("%.6g", x + 0) }
function trim(s) { sub(/^ +/, "", s); sub(/ +$/, "", s); return s }
function ratio(e, t) { return t > 0 ? e / t : (e > 0 ? 1e300 : 0) }

# parse one check_close line into C[] (C["ok"], name, value, ref, err, tol, prov); 0 if not one
function parse(line,    p, left, n, k, right, q, r) {
  if (line !~ /^(ok  |FAIL) / || index(line, " vs ") == 0 || index(line, "(err ") == 0) return 0
  C["ok"] = substr(line, 1, 4) == "ok  "
  # the " vs " that separates value and reference is the last one before " (err "
  q = index(line, " (err ")
  for (p = q; p > 0 && substr(line, p, 4) != " vs "; p--) ;
  if (p == 0) return 0
  left = substr(line, 6, p - 6)
  n = length(left)
  for (k = n; k > 0 && substr(left, k, 2) != ": "; k--) ;
  if (k == 0) return 0
  C["name"] = substr(left, 1, k - 1)
  C["value"] = substr(left, k + 2)
  right = substr(line, p + 4)
  q = index(right, " (err ")
  C["ref"] = substr(right, 1, q - 1)
  r = substr(right, q + 6)
  C["err"] = substr(r, 1, index(r, ",") - 1)
  r = substr(r, index(r, "tol ") + 4)
  C["tol"] = substr(r, 1, index(r, " ") - 1)
  r = substr(r, index(r, "; ") + 2)
  sub(/\)$/, "", r)
  C["prov"] = r
  return 1
}

FILENAME ~ /checks/ {
  if ($0 ~ /^# exit status/) { exitstatus = $4; next }
  if ($0 ~ /^# [a-z_]+$/) { group = $2; ngroups++; G[ngroups] = group; next }
  if ($0 ~ /^[0-9]+ passed, [0-9]+ failed/) { totpass = $1; totfail = $3; next }
  if ($0 ~ /^ok  / || $0 ~ /^FAIL/) {
    okl = substr($0, 1, 4) == "ok  "
    npass[group] += okl; nfail[group] += !okl
    if (parse($0)) {
      N++
      for (f in C) R[N, f] = C[f]
      R[N, "group"] = group
      rr = ratio(R[N, "err"], R[N, "tol"])
      if (rr > worst[group]) worst[group] = rr
    }
  }
  next
}
FILENAME ~ /regression/ {
  # "ok   data/fig3.h5 vs data/regression/fig3.csv: 51 curve(s)/scalar(s), 813 value(s), 0 failed"
  if ($0 ~ / vs data\/regression\//) {
    NR2++; REG[NR2, "ok"] = $1 == "ok"; REG[NR2, "file"] = $2; REG[NR2, "ref"] = $4
    sub(/:$/, "", REG[NR2, "ref"])
    REG[NR2, "items"] = $5; REG[NR2, "values"] = $7; REG[NR2, "failed"] = $9
  } else if ($0 ~ /worst \|err\|\/tol = /) {
    f = $2; w = $0; sub(/.*worst \|err\|\/tol = /, "", w); sub(/ .*/, "", w)
    if (!(f in regworst) || w + 0 > regworst[f] + 0) { regworst[f] = w; regwhat[f] = $3; sub(/:$/, "", regwhat[f]) }
    if ($1 == "FAIL") { regfails[f] = regfails[f] (regfails[f] ? ", " : "") $3 }
  }
  next
}
FILENAME ~ /digitised/ {
  if ($0 ~ /^(ok  |FAIL) digitised .*\.csv/ && parse($0)) {
    ND++; DG[ND, "ok"] = C["ok"]; DG[ND, "name"] = C["name"]; DG[ND, "value"] = C["value"]
    p = C["prov"]; sub(/;.*/, "", p); DG[ND, "prov"] = p
  } else if ($0 ~ /^(ok  |FAIL) digitised/) {
    NDN++; DN[NDN] = $0
  }
  next
}

# a generic table of the checks whose group is g and name matches pattern pat
function table(label, caption, g, pat,    i, n, s) {
  n = 0
  for (i = 1; i <= N; i++) if (R[i, "group"] == g && R[i, "name"] ~ pat) n++
  if (n == 0) { print "tables.awk: no check matches " g " / " pat > "/dev/stderr"; bad = 1; return }
  print "\\begin{table}[htbp]\\centering\\footnotesize"
  print "\\caption{" caption " (" n " checks of group \\texttt{" g "}, as printed by \\texttt{build/run\\_tests " g "}).}\\label{tab:" label "}"
  print "\\begin{tabular}{@{}p{0.40\\textwidth}rrrrc@{}}\\toprule"
  print "check & computed & reference & $|$error$|$ & tolerance & \\\\\\midrule"
  for (i = 1; i <= N; i++) if (R[i, "group"] == g && R[i, "name"] ~ pat)
    print tex(R[i, "name"]) " & " num(R[i, "value"]) " & " num(R[i, "ref"]) " & " num(R[i, "err"]) " & " num(R[i, "tol"]) " & " (R[i, "ok"] ? "ok" : "\\textbf{FAIL}") " \\\\"
  print "\\bottomrule\\end{tabular}"
  # the provenance of the references, once per distinct text
  s = ""
  for (i = 1; i <= N; i++) if (R[i, "group"] == g && R[i, "name"] ~ pat && index(s, R[i, "prov"]) == 0)
    s = s (s ? "; " : "") R[i, "prov"]
  print "\\par\\smallskip\\parbox{0.95\\textwidth}{\\scriptsize References: " tex(s) ".}"
  print "\\end{table}"
}

# the long bearing against the independent solution, one row per eps
function longbearing(    i, e, k, ne, E, q, w, cell) {
  ne = 0
  for (i = 1; i <= N; i++) if (R[i, "group"] == "rigid" && R[i, "name"] ~ /^eps=[0-9.]+ /) {
    e = R[i, "name"]; sub(/^eps=/, "", e); sub(/ .*/, "", e)
    if (!(e in seen)) { seen[e] = 1; E[++ne] = e }
    q = R[i, "name"]; sub(/^eps=[0-9.]+ /, "", q)
    LB[e, q] = R[i, "value"]; LBr[e, q] = R[i, "ref"]
    w = ratio(R[i, "err"], R[i, "tol"]); if (w > LBw[e]) LBw[e] = w
    LBn[e]++; if (!R[i, "ok"]) LBf[e]++
  }
  if (ne == 0) { print "tables.awk: no long-bearing checks" > "/dev/stderr"; bad = 1; return }
  print "\\begin{table}[htbp]\\centering\\footnotesize"
  print "\\caption{Rigid infinitely long bearing with Reynolds cavitation against the independent 30-digit solution (\\texttt{data/reference/long\\_bearing\\_reynolds\\_bc.csv}), $N$ as in \\texttt{tests/test\\_rigid.c}. Computed / reference; the last column is the worst $|$error$|$/tolerance over all checks at that $\\varepsilon$ (Sommerfeld number, attitude, friction of journal and bearing, flow, peak pressure, film end).}\\label{tab:longbearing}"
  print "\\begin{tabular}{@{}rllllr@{}}\\toprule"
  print "$\\varepsilon$ & $S$ & attitude [deg] & $(R/c)f_J$ & $Q$ & worst err/tol \\\\\\midrule"
  for (k = 1; k <= ne; k++) {
    e = E[k]
    print e " & " num(LB[e, "Sommerfeld S"]) " / " num(LBr[e, "Sommerfeld S"]) " & " num(LB[e, "attitude [deg]"]) " / " num(LBr[e, "attitude [deg]"]) " & " num(LB[e, "(R/c) f journal, 360 deg Couette"]) " / " num(LBr[e, "(R/c) f journal, 360 deg Couette"]) " & " num(LB[e, "flow variable Q"]) " / " num(LBr[e, "flow variable Q"]) " & " sprintf("%.3f", LBw[e]) (LBf[e] ? " \\textbf{FAIL}" : "") " \\\\"
  }
  print "\\bottomrule\\end{tabular}\\end{table}"
}

function regression(    i, f) {
  if (NR2 == 0) { print "tables.awk: no regression lines" > "/dev/stderr"; bad = 1; return }
  print "\\begin{table}[htbp]\\centering\\scriptsize"
  print "\\caption{The current data (\\texttt{data/*.h5}) against the frozen regression references (\\texttt{data/regression/*.csv}), as printed by \\texttt{vehl\\_regress check}: number of frozen curves and scalars, of values, failures, and the worst $|$error$|$/tolerance with the quantity it occurs in.}\\label{tab:regression}"
  print "\\begin{tabular}{@{}llrrrll@{}}\\toprule"
  print "data & frozen reference & items & values & failed & worst err/tol & at \\\\\\midrule"
  for (i = 1; i <= NR2; i++) {
    f = REG[i, "file"]
    print "\\texttt{" tex(f) "} & \\texttt{" tex(REG[i, "ref"]) "} & " REG[i, "items"] " & " REG[i, "values"] " & " REG[i, "failed"] " & " num(regworst[f]) " & \\texttt{" tex(regwhat[f]) "} \\\\"
  }
  print "\\bottomrule\\end{tabular}\\end{table}"
}
function regdefs(    i, f) {
  for (i = 1; i <= NR2; i++) { f = REG[i, "file"]
    printf "\\vehldef{regression/%s/failed}{%s}\n", tex(f), REG[i, "failed"]
    printf "\\vehldef{regression/%s/failures}{%s}\n", tex(f), regfails[f] ? "\\texttt{" tex(regfails[f]) "}" : "none" }
}

function digitised(    i) {
  if (ND == 0) { print "tables.awk: no digitised curves checked" > "/dev/stderr"; bad = 1; return }
  print "\\begin{table}[htbp]\\centering\\footnotesize"
  print "\\caption{The digitised-curve check on the worked example (curves ``digitised'' from \\emph{our own} plots, \\texttt{data/digitised/}): worst $|y_\\mathrm{dig}-y_\\mathrm{comp}|$/tolerance per curve, and the negative tests (\\texttt{build/run\\_tests digitised}).}\\label{tab:digitised}"
  print "\\begin{tabular}{@{}p{0.62\\textwidth}rl@{}}\\toprule"
  print "curve & worst dev/tol & \\\\\\midrule"
  for (i = 1; i <= ND; i++) print tex(DG[i, "name"]) " & " num(DG[i, "value"]) " & " (DG[i, "ok"] ? "ok" : "\\textbf{FAIL}") " \\\\"
  print "\\midrule"
  for (i = 1; i <= NDN; i++) { s = DN[i]; ok = substr(s, 1, 4) == "ok  "; s = substr(s, 6)
    print "\\multicolumn{2}{@{}p{0.74\\textwidth}}{" tex(s) "} & " (ok ? "ok" : "\\textbf{FAIL}") " \\\\" }
  print "\\bottomrule\\end{tabular}\\end{table}"
}

END {
  print "% generated by paper/tables.awk from the test runner's output -- do not edit (make paper)"
  printf "\\vehldef{checks/passed}{%d}\n\\vehldef{checks/failed}{%d}\n\\vehldef{checks/exit}{%s}\n", totpass, totfail, exitstatus
  for (i = 1; i <= ngroups; i++) { g = G[i]
    printf "\\vehldef{checks/%s/passed}{%d}\n\\vehldef{checks/%s/failed}{%d}\n\\vehldef{checks/%s/worst}{%.3g}\n", g, npass[g], g, nfail[g], g, worst[g] }
  print "\\newcommand{\\tablelongbearing}{"; longbearing(); print "}"
  print "\\newcommand{\\tableraimondi}{"; table("raimondi", "Rigid long bearing against Raimondi and Boyd's published table (3 digits)", "rigid", "^RB "); print "}"
  print "\\newcommand{\\tablesommerfeld}{"; table("sommerfeld", "Full and half (Gumbel) Sommerfeld closed forms, rigid bearing at prescribed eccentricity", "rigid", "Sommerfeld eps"); print "}"
  print "\\newcommand{\\tablepin}{"; table("pin", "Dry frictionless pin in hole (HS, SS, SH) against the closed form and an independent Chebyshev solution", "dry", "(load at the contact angle|peak pressure)"); print "}"
  print "\\newcommand{\\tablehunter}{"; table("hunter", "Dry rolling on a standard linear solid (E$_\\infty$/E$_0$ = 10) against Hunter's half-plane solution", "ve", "^Hunter"); print "}"
  print "\\newcommand{\\tablepower}{"; table("power", "Power balance (drive power = film dissipation + hysteresis) and Eq.~19 against the pressure torque on the deformed contour, Fig.~3 cases", "ve", "(power balance|vs pressure torque)"); print "}"
  print "\\newcommand{\\tableoperator}{"; table("operator", "Compliance operators: FFT against dense quadrature of Eqs.~12--13, exact limits and properties", "operator", "(vs quadrature|vs dense|vs direct|Lame|truncated history)"); print "}"
  regdefs()
  print "\\newcommand{\\tableregression}{"; regression(); print "}"
  print "\\newcommand{\\tabledigitised}{"; digitised(); print "}"
  if (bad) exit 1
}
