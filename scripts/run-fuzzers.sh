#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Build the libFuzzer targets with clang (build-fuzz/) and run each for a bounded
# time (VTKDEC_FUZZ_SECONDS, default 30) on a fresh copy of the seed corpus.
# A crash leaves its input in build-fuzz/crashes/<target>/ and fails the run:
# copy that file into Testing/Fuzz/corpus/<target>/ as a regression case.
# Longer by hand: VTKDEC_FUZZ_SECONDS=3600 bash scripts/run-fuzzers.sh
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"
build_dir=${VTKDEC_FUZZ_BUILD_DIR:-$repo/build-fuzz}
seconds=${VTKDEC_FUZZ_SECONDS:-30}

if [[ ! -f "$build_dir/build.ninja" ]]; then
  CC=clang CXX=clang++ cmake -S "$repo" -B "$build_dir" -G Ninja \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=OFF \
    -DVTKDEC_BUILD_FUZZERS=ON -DVTKDEC_BUILD_PLUGIN=OFF -DVTKDEC_WRAP_PYTHON=OFF \
    -DVTKDEC_USE_CHOLMOD=OFF \
    -DPython3_EXECUTABLE=/usr/bin/python3
fi
ninja -C "$build_dir" -j"${VTKDEC_JOBS:-2}" FuzzDECOFFReader FuzzDECPLYReader FuzzDECFilters \
  FuzzDECVolumeFilters

status=0
for target in off:FuzzDECOFFReader ply:FuzzDECPLYReader filters:FuzzDECFilters \
    volume:FuzzDECVolumeFilters; do
  corpus=${target%%:*}
  binary=${target##*:}
  work="$build_dir/corpus/$corpus"
  crashes="$build_dir/crashes/$corpus/"
  mkdir -p "$work" "$crashes"
  extra=()
  if [[ -f "Testing/Fuzz/$corpus.dict" ]]; then
    extra+=("-dict=Testing/Fuzz/$corpus.dict")
  fi
  echo "== $binary for $seconds s"
  "$build_dir/bin/$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -print_final_stats=1 -artifact_prefix="$crashes" "${extra[@]}" \
    "$work" "Testing/Fuzz/corpus/$corpus" || status=$?
done
exit "$status"
