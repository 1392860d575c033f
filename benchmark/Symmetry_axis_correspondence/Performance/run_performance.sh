#!/bin/sh
# Runs the built benchmark_foundation driver (it builds nothing) and prints its markdown table.
#   usage: run_performance.sh [BUILD_DIR] [extra driver arguments, e.g. --runs 5 --data DIR]
# BUILD_DIR defaults to ./build; the data folder to $SYMAXIS_DATA_DIR, else the one configured
# in CMake (../shared/data beside the repository).
set -eu
build_dir=${1:-build}
[ $# -gt 0 ] && shift
driver="$build_dir/benchmark/Symmetry_axis_correspondence/benchmark_foundation"
if [ ! -x "$driver" ]; then
  echo "run_performance.sh: $driver not found; build it first:" >&2
  echo "  cmake -S . -B $build_dir -DCMAKE_BUILD_TYPE=Release && cmake --build $build_dir --target benchmark_foundation" >&2
  exit 1
fi
echo "# benchmark_foundation on $(uname -n), $(nproc) cores, $(date -u +%Y-%m-%d)"
exec "$driver" "$@"
