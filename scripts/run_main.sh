#!/usr/bin/env bash
# The main job on a default input: installs what is needed, builds symaxis in Release and maps
# CGAL's camel onto CGAL's cow (both from Debian's libcgal-demo data) with the symmetry-axis
# method, after `symaxis info` and `symaxis axes` on the camel, with pictures (PNG, drawn by f3d).
# Usage: scripts/run_main.sh [A B]; the files are written to build-main/main/<A>_to_<B>/ and
# build-main/main/<A>/.
# It builds in its own folder, build-main/ ($SYMAXIS_MAIN_BUILD_DIR overrides it), never in the
# folder of scripts/run_tests.sh, so the two scripts run in either order.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
export CCACHE_BASEDIR="$PWD" # cache hits across clones in other folders
build=${SYMAXIS_MAIN_BUILD_DIR:-build-main}
# the program alone: no tests, no benchmarks
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSYMAXIS_BUILD_EXAMPLES=ON \
      -DSYMAXIS_BUILD_TESTS=OFF -DSYMAXIS_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target symaxis
a=${1:-}
b=${2:-}
if [ -z "$a" ]; then
  mkdir -p "$build/data"
  tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$build/data" data/meshes/camel.off data/meshes/cow.off
  a="$build/data/data/meshes/camel.off"
  b="$build/data/data/meshes/cow.off"
fi
symaxis="$build/examples/Symmetry_axis_correspondence/symaxis"
name_a=$(basename "${a%.*}")
"$symaxis" info "$a"
"$symaxis" axes "$a" --out "$build/main/$name_a" --png
if [ -n "$b" ]; then
  name_b=$(basename "${b%.*}")
  "$symaxis" map "$a" "$b" --out "$build/main/${name_a}_to_${name_b}" --png
fi
