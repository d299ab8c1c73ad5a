# SPDX-License-Identifier: GPL-3.0-or-later
# vehl_man.awk: `vehl --help` -> the man page vehl.1 (troff, man macros)
#
# The help text is printed from the key table of src/tools/vehl_config.c (and the option list
# of vehl_cli.c), so the man page cannot drift from the program: mk/install.mk regenerates it
# from the binary. Layout of the help text read here: a usage line, a description, "Options:"
# with one "  -x, --long ARG   text" line each, an "Exit codes:" paragraph, a paragraph on the
# configuration, then per section "[name]" and per key two lines,
# "  NAME UNIT default DEFAULT range RANGE" and an indented description.
# Usage: vehl --help | awk -v version=0.1.0 -f vehl_man.awk > vehl.1
function esc(s) {
  gsub(/\\/, "\\e", s)
  gsub(/-/, "\\-", s)
  return s
}
function out(s) {
  # a text line must not start with a control character
  if (s ~ /^[.']/) s = "\\&" s
  print s
}
function trim(s) { sub(/^ +/, "", s); sub(/ +$/, "", s); return s }
BEGIN {
  print ".TH VEHL 1 \"\" \"vehl " version "\" \"User Commands\""
  print ".SH NAME"
  print "vehl \\- solve a viscoelastohydrodynamic journal bearing operating point or sweep"
  part = "usage"
}
part == "usage" && /^usage:/ {
  line = $0; sub(/^usage: vehl */, "", line)
  print ".SH SYNOPSIS"; print ".B vehl"; out(esc(line))
  print ".SH DESCRIPTION"; part = "desc"; next
}
/^Options:/ { print ".SH OPTIONS"; part = "opts"; next }
/^Exit codes:/ {
  print ".SH EXIT STATUS"; part = "exit"; line = $0; sub(/^Exit codes: */, "", line)
  out(esc(line)); next
}
/^Configuration keys/ { print ".SH CONFIGURATION"; part = "conf"; out(esc($0)); next }
/^\[[a-z]+\]$/ { print ".SS " $0; part = "keys"; next }
/^$/ { if (part != "keys" && part != "opts") print ".PP"; next }
part == "desc" || part == "exit" || part == "conf" { out(esc(trim($0))); next }
part == "opts" {
  # "  -o, --output FILE   text": the option is everything before the first run of 2+ spaces
  line = trim($0); i = index(line, "   ")
  if (!i) { out(esc(line)); next }
  print ".TP"; print ".B " esc(substr(line, 1, i - 1)); out(esc(trim(substr(line, i)))); next
}
part == "keys" && /^  [^ ]/ {
  line = trim($0); name = line; sub(/ .*/, "", name)
  rest = trim(substr(line, length(name) + 1))
  d = index(rest, " default "); unit = trim(substr(rest, 1, d - 1))
  if (substr(rest, 1, 8) == "default ") { unit = ""; d = 0 }
  rest = substr(rest, d + 9)
  r = index(rest, " range "); def = trim(substr(rest, 1, r - 1)); range = trim(substr(rest, r + 7))
  print ".TP"
  print ".B " esc(name)
  key = "unit " esc(unit) "; default " esc(def) "; range " esc(range)
  pending = key; next
}
part == "keys" && /^   / { out(esc(trim($0)) ". " pending); pending = ""; next }
END {
  print ".SH FILES"
  print "Examples of configurations: examples/*.ini in the source tree."
  print ".SH SEE ALSO"
  print "The source repository's README.md and paper/vehl.pdf (make paper);"
  print ".BR pkg\\-config (1)"
  print "for building against libvehl (pkg\\-config \\-\\-cflags \\-\\-libs vehl)."
}
