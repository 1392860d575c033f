#!/usr/bin/env bash
# The whole test suite: installs what is needed, builds everything in Release and runs CTest,
# then runs the unit suites again under AddressSanitizer and UBSan (a Debug build at -O1).
# Real-data tests read ../shared/data (or $SYMAXIS_DATA_DIR) and skip when it is absent.
# SYMAXIS_BUILD_DIR (default build) is the Release folder, with -asan appended the sanitizer
# one; SYMAXIS_SANITIZER_TESTS=0 skips the sanitizer pass. Last, the libFuzzer targets run for
# 60 s each (scripts/run_fuzz.sh, in $SYMAXIS_BUILD_DIR-fuzz; SYMAXIS_FUZZ_TESTS=0 skips them,
# SYMAXIS_FUZZ_SECONDS changes the time). A pass fails when CTest runs no test
# or not every test that `ctest -N` counts, so a folder configured without tests never passes.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
export CCACHE_BASEDIR="$PWD" # cache hits across clones in other folders
jobs=$(nproc)
build=${SYMAXIS_BUILD_DIR:-build}

# run_ctest DIR [FILTERS...]: runs the tests of DIR that the ctest FILTERS (-E, -L...) select and
# checks that CTest ran as many as `ctest -N` counts with the same filters, and more than none.
run_ctest() {
  local dir=$1 expected ran status=0
  shift
  expected=$(ctest --test-dir "$dir" -N "$@" | sed -n 's/^Total Tests: *\([0-9][0-9]*\)$/\1/p')
  if [ "${expected:-0}" -eq 0 ]; then
    echo "run_tests.sh: no test selected in $dir (filters: ${*:-none}); tests not configured?" >&2
    return 1
  fi
  ctest --test-dir "$dir" --output-on-failure --no-tests=error -j"$jobs" --timeout 1200 "$@" \
    | tee "$dir/run_tests.log" || status=$?
  ran=$(sed -n 's/.* tests failed out of \([0-9][0-9]*\)$/\1/p' "$dir/run_tests.log" | tail -n 1)
  if [ "${ran:-0}" != "$expected" ]; then
    echo "run_tests.sh: CTest ran ${ran:-0} tests in $dir, $expected expected (ctest -N)" >&2
    return 1
  fi
  return "$status"
}

# Release: every option that adds tests forced on, whatever an earlier configure cached
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release \
      -DSYMAXIS_BUILD_TESTS=ON -DSYMAXIS_BUILD_BENCHMARKS=ON -DSYMAXIS_BUILD_EXAMPLES=ON >/dev/null
cmake --build "$build" -j"$jobs"
run_ctest "$build"
echo "run_tests.sh: Release build and tests done after ${SECONDS} s"

if [ "${SYMAXIS_SANITIZER_TESTS:-1}" != 0 ]; then
  asan="$build-asan"
  cmake -S . -B "$asan" -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1" \
        -DSYMAXIS_SANITIZE=ON -DSYMAXIS_BUILD_TESTS=ON -DSYMAXIS_BUILD_EXAMPLES=OFF \
        -DSYMAXIS_BUILD_BENCHMARKS=OFF -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE >/dev/null
  cmake --build "$asan" -j"$jobs" --target symaxis_tests
  # the unit suites; the real-data ones and the repeated-run checks are covered in Release
  run_ctest "$asan" -E 'RealData|install_and_consume|symaxis_cli|DeterministicAcrossThreadCounts'
  echo "run_tests.sh: sanitizer build and tests done after ${SECONDS} s"
fi

if [ "${SYMAXIS_FUZZ_TESTS:-1}" != 0 ]; then
  SYMAXIS_FUZZ_BUILD_DIR="$build-fuzz" bash scripts/run_fuzz.sh
  echo "run_tests.sh: fuzzing done after ${SECONDS} s"
fi
