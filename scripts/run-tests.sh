#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The test suite: install dependencies, build, run every CTest test.
# Exits with ctest's status. Extra arguments go to ctest (e.g. -R py.).
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"
bash scripts/install-deps.sh
bash scripts/build.sh

build_dir=${VTKDEC_BUILD_DIR:-build}
case "$build_dir" in
  /*) ;;
  *) build_dir="$repo/$build_dir" ;;
esac

status=0
ctest --test-dir "$build_dir" -j"${VTKDEC_JOBS:-2}" --output-on-failure --timeout 900 "$@" || status=$?
exit "$status"
