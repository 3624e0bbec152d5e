#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Configure (Ninja, Release, tests on) and build vtkDEC into build/ (or $VTKDEC_BUILD_DIR).
# An existing build directory is reused: cmake only re-runs the configure step when needed.
# Extra configure options can be given in VTKDEC_CMAKE_ARGS (used on the first configure).
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${VTKDEC_BUILD_DIR:-build}
case "$build_dir" in
  /*) ;;
  *) build_dir="$repo/$build_dir" ;;
esac
jobs=${VTKDEC_JOBS:-2}

if [[ ! -f "$build_dir/build.ninja" ]]; then
  cmake -S "$repo" -B "$build_dir" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release \
    -DBUILD_TESTING=ON \
    -DPython3_EXECUTABLE=/usr/bin/python3 \
    ${VTKDEC_CMAKE_ARGS:-}
fi
ninja -C "$build_dir" -j"$jobs"
