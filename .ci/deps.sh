#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Install the Debian packages vehl needs (build, data, figures, tests). Run as root.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
pkgs="build-essential pkg-config git libgsl-dev liblapacke-dev libopenblas-dev libhdf5-dev
      hdf5-tools libfftw3-dev libinih-dev gnuplot-nox valgrind clang libclang-rt-14-dev freefem++
      python3-h5py python3-matplotlib openmpi-bin libopenmpi-dev"
missing=""
for p in $pkgs; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends $missing
fi
