#!/usr/bin/env bash
# Builds and runs the test suite under a sanitizer, in its own build directory (clang).
#   tools/sanitize.sh asan   # AddressSanitizer + UndefinedBehaviorSanitizer, the whole suite (build-asan/)
#   tools/sanitize.sh tsan   # ThreadSanitizer, libfuzzy and the threading tests only (build-tsan/)
# The asan build also builds the libFuzzer target (FUZZY_BUILD_FUZZERS: libfuzzy gets
# -fsanitize=fuzzer-no-link), so `tools/fuzz.sh` can reuse it: FUZZY_FUZZ_BUILD=build-asan.
set -euo pipefail
cd "$(dirname "$0")/.."
kind="${1:-asan}"
jobs="${FUZZY_JOBS:-2}"
export CC="${CC:-clang}" CXX="${CXX:-clang++}"
case "$kind" in
  asan)
    flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
    build="${FUZZY_ASAN_BUILD:-build-asan}"
    # The brute-force comparisons of the exact defuzzifiers (millions of samples each) take over
    # 300 s under ASan and check arithmetic, not memory: the Release run (tools/test.sh) has them.
    filter=(-E "${FUZZY_ASAN_EXCLUDE:-MatchesBruteForce|MaximaMatchDenseSampling}")
    extra=(-DFUZZY_BUILD_FUZZERS=ON -DFUZZY_BUILD_AUV="${FUZZY_BUILD_AUV:-ON}" -DFUZZY_TEST_TIMEOUT=1200)
    targets=()
    export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
    export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
    ;;
  tsan)
    flags="-fsanitize=thread"
    build="${FUZZY_TSAN_BUILD:-build-tsan}"
    # Every test that runs threads: the embedding, C API and reload tests. (engine_test's
    # Engine.ThreadsShareOneEngine is left out: engine_test replaces operator new to count
    # allocations, which TSan's static runtime defines too; Threads.* covers more than it does.)
    filter=(-R "Threads|Reload|CApi")
    # Only what those tests need: no tools, examples, libauv or package test.
    extra=(-DFUZZY_BUILD_AUV=OFF -DFUZZY_BUILD_TOOLS=OFF -DFUZZY_BUILD_EXAMPLES=OFF -DFUZZY_INSTALL=OFF)
    targets=(--target threads_test reload_test c_api_test)
    export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}"
    ;;
  *)
    echo "usage: tools/sanitize.sh asan|tsan" >&2
    exit 2
    ;;
esac
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${extra[@]}" \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags"
cmake --build "$build" -j "$jobs" "${targets[@]}"
ctest --test-dir "$build" --output-on-failure -j "$jobs" "${filter[@]}"
