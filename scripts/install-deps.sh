#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Install the Debian 12 packages vtkDEC needs (see docs: toolchain).
# Idempotent: when every package is already installed, apt is not touched.
set -euo pipefail

packages=(
  paraview paraview-dev python3-paraview libeigen3-dev xvfb xauth ninja-build cmake
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev libqt5opengl5-dev
  libqt5xmlpatterns5-dev qtxmlpatterns5-dev-tools qtmultimedia5-dev libutfcpp-dev
  libhdf5-openmpi-dev libopenmpi-dev openmpi-bin libexpat1-dev libavformat-dev libavcodec-dev libavutil-dev
  libswscale-dev libfreetype-dev libgdal-dev libgl2ps-dev libglew-dev libjpeg-dev liblz4-dev
  liblzma-dev libxml2-dev libnetcdf-dev libgl-dev libpng-dev libtheora-dev libtiff-dev libx11-dev
  zlib1g-dev libdouble-conversion-dev python3-mpi4py libboost-dev python3-dev
  python3-numpy python3-scipy python3-pytest libsuitesparse-dev
  # An optimised BLAS: CHOLMOD's supernodal factorization runs on BLAS, and Debian's default
  # reference BLAS makes a heat step at 327k triangles ~1.7x slower.
  libopenblas0-pthread
  # PETSc (on Debian's OpenMPI, as ParaView) for the global solves of distributed runs.
  petsc-dev
  # The fuzz test (libFuzzer) and the sanitizer run.
  clang libclang-rt-14-dev
  # The Debian package (cpack -G DEB): dpkg-shlibdeps finds the Depends of the
  # binaries, which CPack spots with file and reads with readelf.
  dpkg-dev file binutils
)

missing=()
for pkg in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  if [[ "$status" != "install ok installed" ]]; then
    missing+=("$pkg")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: missing ${#missing[@]} package(s): ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "install-deps: installing needs root; rerun with: sudo bash scripts/install-deps.sh" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${missing[@]}"
echo "install-deps: done"
