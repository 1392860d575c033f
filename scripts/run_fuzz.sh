#!/usr/bin/env bash
# Builds the libFuzzer targets (test/Symmetry_axis_correspondence/fuzz: the readers of each
# format, the map reader and the first pipeline steps) with clang-14, ASan and UBSan, and runs
# each for SYMAXIS_FUZZ_SECONDS (default 60) on a copy of its seed corpus: `ctest -L fuzz`. The
# mutations follow SYMAXIS_FUZZ_SEED (default 1, so that a run is repeated by the same command;
# 0 draws a new seed each run, for exploration).
# A crash, leak, timeout or out-of-memory fails the run; the input is left in
# $SYMAXIS_FUZZ_BUILD_DIR/fuzz/<target>/artifacts/. Needs clang-14 and libfuzzer-14-dev
# (scripts/install_dependencies.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR="$PWD"
build=${SYMAXIS_FUZZ_BUILD_DIR:-build-fuzz}
seconds=${SYMAXIS_FUZZ_SECONDS:-60}
seed=${SYMAXIS_FUZZ_SEED:-1}
jobs=$(nproc)
for tool in clang++-14; do
  command -v "$tool" >/dev/null || { echo "run_fuzz.sh: $tool not found (scripts/install_dependencies.sh)" >&2; exit 1; }
done
cmake -S test/Symmetry_axis_correspondence/fuzz -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 \
      -DSYMAXIS_FUZZ_SECONDS="$seconds" -DSYMAXIS_FUZZ_SEED="$seed" >/dev/null
cmake --build "$build" -j"$jobs"
echo "run_fuzz.sh: fuzz targets built after ${SECONDS} s"
# one target at a time: each uses a core, and the time limits are per target
ctest --test-dir "$build" -L fuzz --output-on-failure --no-tests=error
echo "run_fuzz.sh: fuzzing done after ${SECONDS} s"
