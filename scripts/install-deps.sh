#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs railvib's build and test dependencies from Debian 12 packages.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libopenmpi-dev openmpi-bin
  libeigen3-dev libfftw3-dev libsuitesparse-dev
  libboost-dev libboost-program-options-dev
  libtomlplusplus-dev catch2 gnuplot-nox
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  python3-venv python3-pip python3-setuptools python3-wheel
  libssl-dev libzip-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y --no-install-recommends "${missing[@]}"
fi
