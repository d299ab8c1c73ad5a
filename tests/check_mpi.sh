#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# tests/check_mpi.sh (make check-mpi): vehl-mpi on 1, 2 and 3 ranks against the serial vehl.
# - the files are byte-identical (cmp) and h5diff finds no difference;
# - a study killed mid-way (SIGTERM to mpirun once the checkpoint holds a path) resumes with
#   --resume and ends with the same bytes; --max-paths stops a run deterministically;
# - a bad study file is refused once: one message, exit code 2, no output, on every K.
# One line per check, then "N passed, N failed" (like the C runner).
set -u
BIN=${VEHL_BIN:-build/vehl}; MPI=${VEHL_MPI:-build/vehl-mpi}; MPIRUN=${MPIRUN:-mpirun}
T=$(mktemp -d "${TMPDIR:-/tmp}/vehl-mpi-XXXXXX"); trap 'rm -rf "$T"' EXIT
export OPENBLAS_NUM_THREADS=1
pass=0; fail=0
check() { # name, condition (0 = pass), detail
  if [ "$2" -eq 0 ]; then pass=$((pass + 1)); echo "ok   $1"; else fail=$((fail + 1)); echo "FAIL $1: $3"; fi
}
run_mpi() { local k=$1; shift; "$MPIRUN" -q --oversubscribe -np "$k" "$MPI" "$@"; }

# a small HS map at N = 128: 5 paths of 7 points along |w_J|, the first points near zero
# entrainment (w_J = -0.2 R_B/R_J) where the film collapses (stopped points in the file)
cat > "$T/map.ini" <<'INI'
[case]
w_B = 0.2
N = 128
[bearing]
material = viscoelastic
E_inf = 1e8
E0 = 1e6
tau = 1
[journal]
material = rigid
[study]
w_J = -0.203 : -4 : 7 log
F = 1e-3 : 4e-3 : 5 log
INI
"$BIN" -q "$T/map.ini" -o "$T/serial.h5"; rc=$?
check "serial vehl: exit 1 (the map has stopped points), file written" $([ $rc -eq 1 ] && [ -s "$T/serial.h5" ]; echo $?) "exit $rc"
for k in 1 2 3; do
  run_mpi $k -q "$T/map.ini" -o "$T/np$k.h5" 2> "$T/np$k.err"; rc=$?
  check "np $k: exit 1 like the serial run" $([ $rc -eq 1 ]; echo $?) "exit $rc: $(head -c 300 "$T/np$k.err")"
  cmp -s "$T/serial.h5" "$T/np$k.h5"; check "np $k: byte-identical to the serial file (cmp)" $? "differs"
  h5diff "$T/serial.h5" "$T/np$k.h5" > /dev/null 2>&1; check "np $k: h5diff finds no difference" $? "h5diff"
  check "np $k: no checkpoint left" $([ ! -e "$T/np$k.h5.ckpt" ]; echo $?) "left"
done
# schedule-only rank 0 (the layout of a large run) gives the same bytes
run_mpi 3 -q --master=schedule "$T/map.ini" -o "$T/sched.h5" 2>/dev/null
cmp -s "$T/serial.h5" "$T/sched.h5"; check "np 3, rank 0 only schedules: byte-identical" $? "differs"

# --max-paths: an interrupted run, deterministic; then --resume on another rank count
run_mpi 2 -q --max-paths=2 "$T/map.ini" -o "$T/part.h5" 2> "$T/part.err"; rc=$?
check "--max-paths=2: exit 4, no output, checkpoint kept" $([ $rc -eq 4 ] && [ ! -e "$T/part.h5" ] && [ -s "$T/part.h5.ckpt" ]; echo $?) "exit $rc"
run_mpi 2 -q "$T/map.ini" -o "$T/part.h5" 2> "$T/part.err"; rc=$?
check "an existing checkpoint without --resume: refused (exit 2)" $([ $rc -eq 2 ] && grep -q "resume it with --resume" "$T/part.err"; echo $?) "exit $rc"
run_mpi 3 "$T/map.ini" --resume -o "$T/part.h5" 2> "$T/part.err"; rc=$?
check "--resume on 3 ranks: exit 1, resumed 2 paths" $([ $rc -eq 1 ] && grep -q "resuming: 2 of 5 paths" "$T/part.err"; echo $?) "exit $rc: $(head -c 300 "$T/part.err")"
cmp -s "$T/serial.h5" "$T/part.h5"; check "--max-paths + --resume: byte-identical" $? "differs"
"$BIN" -q --max-paths=3 "$T/map.ini" -o "$T/spart.h5"; rc1=$?
run_mpi 2 -q --resume "$T/map.ini" -o "$T/spart.h5"; rc2=$?
cmp -s "$T/serial.h5" "$T/spart.h5"; check "serial --max-paths=3, resumed on 2 ranks: byte-identical" $? "exit $rc1 $rc2"

# a real kill: SIGTERM to mpirun once the checkpoint holds at least one path record
sed 's/^N = 128/N = 256/; s/^w_J = .*/w_J = -0.203 : -4 : 12 log/; s/^F = .*/F = 1e-3 : 4e-3 : 12 log/' "$T/map.ini" > "$T/big.ini"
"$BIN" -q "$T/big.ini" -o "$T/big-serial.h5"
run_mpi 2 -q "$T/big.ini" -o "$T/big.h5" & pid=$!
hdr=40; for i in $(seq 1 400); do s=$(stat -c %s "$T/big.h5.ckpt" 2>/dev/null || echo 0); [ "$s" -gt $hdr ] && break; sleep 0.02; done
kill -TERM $pid; wait $pid; rc=$?
n=$(stat -c %s "$T/big.h5.ckpt" 2>/dev/null || echo 0)
check "killed (SIGTERM to mpirun) mid-way: no output, checkpoint with paths" $([ ! -e "$T/big.h5" ] && [ ! -e "$T/big.h5.tmp" ] && [ "$n" -gt $hdr ]; echo $?) "exit $rc, checkpoint $n bytes"
run_mpi 2 --resume "$T/big.ini" -o "$T/big.h5" 2> "$T/big.err"; rc=$?
check "killed study resumed: exit 1, finished paths not recomputed" $([ $rc -eq 1 ] && grep -q "resuming: [1-9][0-9]* of 12 paths" "$T/big.err"; echo $?) "exit $rc: $(grep resuming "$T/big.err")"
cmp -s "$T/big-serial.h5" "$T/big.h5"; check "killed + resumed: byte-identical to the serial file" $? "differs"

# bad study files: one message, exit 2, no output, on every rank count
printf '[study]\nw_J = -0.5 : -4 : 7 log\nF = 1e-3 : 4e-3 : 5 lg\n' > "$T/bad1.ini"
printf '[study]\nfrobnicate = 1, 2\n' > "$T/bad2.ini"
printf '[study]\nw_J = -0.5, -1\nc = 5e-4, 2e-3, 0.01\n' > "$T/bad3.ini"
msgs=("spacing 'lg' must be lin or log" "[study] frobnicate: not a number key" "(case.w_J = -0.5, case.c = 0.01): case.c = 0.01 m: the clearance must be small")
for b in 1 2 3; do
  for k in 1 2 3; do
    run_mpi $k "$T/bad$b.ini" -o "$T/bad.h5" > "$T/bad.out" 2> "$T/bad.err"; rc=$?
    nm=$(grep -c "^vehl-mpi: " "$T/bad.err"); nl=$(wc -l < "$T/bad.err")
    check "bad study $b on $k rank(s): exit 2, one message ('${msgs[$((b-1))]}'), no output" \
      $([ $rc -eq 2 ] && [ "$nm" -eq 1 ] && [ "$nl" -le 2 ] && grep -qF "${msgs[$((b-1))]}" "$T/bad.err" && [ ! -e "$T/bad.h5" ] && [ ! -e "$T/bad.h5.ckpt" ]; echo $?) \
      "exit $rc, $nm messages: $(head -c 300 "$T/bad.err")"
  done
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
