#!/usr/bin/env bash
# The main job on a default input: installs what is needed, builds symaxis in Release and runs
# `symaxis info` and `symaxis axes` on CGAL's camel (from Debian's libcgal-demo data).
# Usage: scripts/run_main.sh [MESH]; the files are written to build/main/<mesh name>/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
build=${SYMAXIS_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSYMAXIS_BUILD_TESTS=OFF -DSYMAXIS_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target symaxis
mesh=${1:-}
if [ -z "$mesh" ]; then
  mkdir -p "$build/data"
  tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$build/data" data/meshes/camel.off
  mesh="$build/data/data/meshes/camel.off"
fi
symaxis="$build/examples/Symmetry_axis_correspondence/symaxis"
"$symaxis" info "$mesh"
name=$(basename "${mesh%.*}")
"$symaxis" axes "$mesh" --out "$build/main/$name"
