#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# bench/bench_study.sh (make bench-study): a 2000-point HS map at N = 512 (examples/map.ini with
# 25 x 80 points), serial `vehl` and `mpirun -np 2 vehl-mpi` side by side in one run: points per
# second, parallel efficiency, and a cost model for 1e6 points on 100 nodes from the measured
# cost per point and the measured gather cost per path.
set -eu
BIN=${VEHL_BIN:-build/vehl}; MPI=${VEHL_MPI:-build/vehl-mpi}; MPIRUN=${MPIRUN:-mpirun}
T=$(mktemp -d "${TMPDIR:-/tmp}/vehl-bench-XXXXXX"); trap 'rm -rf "$T"' EXIT
export OPENBLAS_NUM_THREADS=1
sed 's/^w_J = .*/w_J = -0.203 : -10 : 25 log/; s/^F = .*/F = 1e-3 : 5e-3 : 80 log/' examples/map.ini > "$T/b.ini"
now() { date +%s.%N; }
echo "# bench-study: HS map, 25 x 80 = 2000 points, N = 512 ($(nproc) cores)"
echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
t0=$(now); "$BIN" -q "$T/b.ini" -o "$T/s.h5" || test $? -eq 1; t1=$(now)
echo "# load average after serial: $(cut -d' ' -f1-3 /proc/loadavg)"
"$MPIRUN" -q --oversubscribe -np 2 "$MPI" "$T/b.ini" -o "$T/p.h5" 2> "$T/p.err" || test $? -eq 1; t2=$(now)
echo "# load average after np 2: $(cut -d' ' -f1-3 /proc/loadavg)"
grep '^vehl-mpi' "$T/p.err" | sed 's/^/# /'
cmp -s "$T/s.h5" "$T/p.h5" && echo "# files identical (cmp): yes" || echo "# files identical (cmp): NO"
g=$(sed -n 's/.*gather \([0-9.]*\) us a path.*/\1/p' "$T/p.err"); w=$(sed -n 's/.*output \([0-9.]*\) s;.*/\1/p' "$T/p.err")
awk -v ts="$(echo "$t1 - $t0" | bc)" -v tp="$(echo "$t2 - $t1" | bc)" -v g="$g" -v w="$w" 'BEGIN {
  n = 2000; L = 25;
  printf "serial        %8.2f s  %8.1f points/s  %.2f ms a point\n", ts, n / ts, 1e3 * ts / n;
  printf "np 2          %8.2f s  %8.1f points/s\n", tp, n / tp;
  printf "efficiency    %8.1f %%  (speed-up %.2f on 2 ranks)\n", 100 * ts / (2 * tp), ts / tp;
  c = ts / n; P = 1e6; nodes = 100; cores = 2; R = nodes * cores;
  paths = P / L; tpath = c * L;
  printf "cost model: 1e6 points, %d nodes x %d cores = %d ranks, paths of %d points\n", nodes, cores, R, L;
  printf "  solve       %8.1f s  (= 1e6 x %.2f ms / %d ranks)\n", P * c / R, 1e3 * c, R;
  printf "  gather      %8.1f us a path measured; rank 0 serves %.0f paths/s max, needs %.0f\n", g, 1e6 / g, R / tpath;
  printf "  gather load %8.2f %% of rank 0 (rank 0 schedules only at this size)\n", 100 * (R / tpath) * g * 1e-6;
  printf "  output      %8.1f s  (measured %.3f s for 2000 points, linear in points)\n", w * P / n, w;
  printf "  total       %8.1f s  (%.1f min)\n", P * c / (R - 1) + w * P / n, (P * c / (R - 1) + w * P / n) / 60;
}'
