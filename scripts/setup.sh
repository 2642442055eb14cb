#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (only those missing) and builds
# everything into build/: the library, build/bin/manifold-uv, the Python module inside
# addon/manifold_uv/, the C++ tests and the add-on zip. libopenblas0-serial takes over
# libblas.so.3 (Debian's alternatives), which halves UMFPACK's time against reference BLAS.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake git blender libosd-dev pybind11-dev python3-pybind11
  libeigen3-dev libcgal-dev libcgal-demo libsuitesparse-dev nlohmann-json3-dev libcli11-dev
  libtinyobjloader-dev libnanoflann-dev python3-numpy python3-pytest libgtest-dev
  libgmock-dev clang libclang-rt-14-dev libopenblas0-serial python3-distributed
  slurmctld slurmd slurm-client nodejs)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" = 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
cmake --build build --target addon_zip
