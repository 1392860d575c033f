#!/usr/bin/env bash
# The whole test suite: installs what is needed, builds everything in Release and runs CTest.
# Real-data tests read ../shared/data (or $SYMAXIS_DATA_DIR) and skip when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
build=${SYMAXIS_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 1200
