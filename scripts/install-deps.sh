#!/usr/bin/env bash
# Installs, from Debian 12's archive, every package impact needs to build,
# test and plot. Run as root on a fresh machine; safe to run again.
set -euo pipefail
packages=(
  cmake ninja-build g++ git pkg-config
  libeigen3-dev libgsl-dev libnlopt-cxx-dev libhdf5-dev
  libcli11-dev libtomlplusplus-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  lammps openmpi-bin
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
