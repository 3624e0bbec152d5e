#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The main job: install dependencies, build, then run Python/examples/main_job.py
# under a virtual X display, writing its results to output/. (xvfb-run -a
# looks for a free display from :150, away from the ones the tests use.)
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

mkdir -p output
PYTHONPATH="$build_dir/python${PYTHONPATH:+:$PYTHONPATH}" \
VTKDEC_PLUGIN="$build_dir/lib/paraview-plugins/DECPlugin/DECPlugin.so" \
  xvfb-run -a -n 150 -s "-screen 0 1280x1024x24" \
  /usr/bin/python3 Python/examples/main_job.py --output output/ "$@"
