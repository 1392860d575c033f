#!/usr/bin/env bash
# The whole test suite: installs what is needed, builds everything in Release and runs CTest,
# then runs the unit suites again under AddressSanitizer and UBSan (a Debug build at -O1).
# Real-data tests read ../shared/data (or $SYMAXIS_DATA_DIR) and skip when it is absent.
# SYMAXIS_SANITIZER_TESTS=0 skips the sanitizer pass.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
export CCACHE_BASEDIR="$PWD" # cache hits across clones in other folders
jobs=$(nproc)
build=${SYMAXIS_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 1200
echo "run_tests.sh: Release build and tests done after ${SECONDS} s"

if [ "${SYMAXIS_SANITIZER_TESTS:-1}" != 0 ]; then
  asan="$build-asan"
  cmake -S . -B "$asan" -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1" \
        -DSYMAXIS_SANITIZE=ON -DSYMAXIS_BUILD_EXAMPLES=OFF -DSYMAXIS_BUILD_BENCHMARKS=OFF \
        -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE >/dev/null
  cmake --build "$asan" -j"$jobs" --target symaxis_tests
  # the unit suites; the real-data ones and the repeated-run checks are covered in Release
  ctest --test-dir "$asan" --output-on-failure -j"$jobs" --timeout 1200 \
        -E 'RealData|install_and_consume|symaxis_cli|DeterministicAcrossThreadCounts'
  echo "run_tests.sh: sanitizer build and tests done after ${SECONDS} s"
fi
