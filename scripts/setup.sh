#!/usr/bin/env bash
# Installs the Debian packages unjam needs (only those missing) and builds it in build/.
# Usage: scripts/setup.sh [cmake options...]   (run as root on Debian 12)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config git
  libcli11-dev libtomlplusplus-dev libfmt-dev libspdlog-dev libhdf5-dev libpng-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev libomp-dev libopenmpi-dev openmpi-bin pybind11-dev
  clang-format clang libclang-rt-14-dev
  python3 python3-dev python3-numpy python3-matplotlib python3-h5py
  ffmpeg)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j"$(nproc)"
