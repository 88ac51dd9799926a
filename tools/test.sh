#!/usr/bin/env bash
# Builds everything (Release, ./build) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "${FUZZY_JOBS:-2}"
ctest --test-dir build --output-on-failure -j "${FUZZY_JOBS:-2}"
