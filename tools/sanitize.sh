#!/usr/bin/env bash
# Builds and runs the test suite under a sanitizer, in its own build directory.
#   tools/sanitize.sh asan   # AddressSanitizer + UndefinedBehaviorSanitizer, the whole suite (build-asan/)
#   tools/sanitize.sh tsan   # ThreadSanitizer, the threading tests only (build-tsan/)
set -euo pipefail
cd "$(dirname "$0")/.."
kind="${1:-asan}"
jobs="${FUZZY_JOBS:-2}"
case "$kind" in
  asan)
    flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
    build=build-asan
    filter=()
    export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
    export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
    ;;
  tsan)
    flags="-fsanitize=thread"
    build=build-tsan
    # Every test that runs threads: the engine's thread test, the embedding and reload tests.
    filter=(-R "Threads|Reload|ThreadsShareOneEngine|CApi")
    export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}"
    ;;
  *)
    echo "usage: tools/sanitize.sh asan|tsan" >&2
    exit 2
    ;;
esac
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFUZZY_BUILD_AUV="${FUZZY_BUILD_AUV:-ON}" \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags"
if [ "$kind" = tsan ]; then
  cmake --build "$build" -j "$jobs" --target threads_test reload_test c_api_test engine_test
else
  cmake --build "$build" -j "$jobs"
fi
ctest --test-dir "$build" --output-on-failure -j "$jobs" "${filter[@]}"
