#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The whole test suite once more, with the module built under AddressSanitizer
# and UndefinedBehaviorSanitizer (build-asan/). Python, VTK and ParaView are not
# instrumented, so the sanitizer runtimes are preloaded; leak checking is off
# because the interpreter itself does not free everything at exit.
# Extra arguments go to ctest (e.g. -R py.test_bad_input).
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"
bash scripts/install-deps.sh
build_dir=${VTKDEC_ASAN_BUILD_DIR:-$repo/build-asan}
VTKDEC_BUILD_DIR="$build_dir" VTKDEC_CMAKE_ARGS="-DVTKDEC_ENABLE_SANITIZERS=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo" \
  bash scripts/build.sh

runtime="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
export LD_PRELOAD="$runtime"
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# The GUI test starts Qt/OpenGL under the preloaded runtime; it is the same code
# path as the pvpython tests, so it is left to the plain run.
ctest --test-dir "$build_dir" -j"${VTKDEC_JOBS:-2}" --output-on-failure --timeout 1800 \
  -E "pv.test_gui" "$@"
