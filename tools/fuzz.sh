#!/usr/bin/env bash
# Builds the libFuzzer target (clang, ASan + UBSan) and runs it for N seconds.
#   tools/fuzz.sh [SECONDS=60]
# FUZZY_FUZZ_BUILD names the build directory (default build-fuzz/). If it is already configured with
# FUZZY_BUILD_FUZZERS=ON (e.g. build-asan/ from `tools/sanitize.sh asan`, which is what .ci/run does)
# it is reused as it is; otherwise a fuzzer-only build is configured there.
# FUZZY_FUZZ_SEED (default 1) fixes libFuzzer's random seed, so a CI run mutates the same way every time.
# Seeds: the FCL, FLL, FIS and JSON files of rules/, tests/ (tests/fuzz/seeds/ has FLL, FIS and JSON
# ones) and the shared corpus (FUZZY_SHARED_DIR, default ../shared). The growing
# corpus stays in $build/fuzz-corpus/; a crash leaves its input in $build/fuzz-artifacts/
# and makes this script fail: copy it to tests/fuzz/regressions/ (tests/unit/hardening runs them).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build="${FUZZY_FUZZ_BUILD:-build-fuzz}"
shared="${FUZZY_SHARED_DIR:-$(cd .. && pwd)/shared}"
seed="${FUZZY_FUZZ_SEED:-1}"

if ! grep -qs '^FUZZY_BUILD_FUZZERS:BOOL=ON' "$build/CMakeCache.txt"; then
  CC="${CC:-clang}" CXX="${CXX:-clang++}" cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DFUZZY_BUILD_FUZZERS=ON -DFUZZY_BUILD_TESTS=OFF -DFUZZY_BUILD_TOOLS=OFF -DFUZZY_BUILD_EXAMPLES=OFF \
    -DFUZZY_BUILD_AUV=OFF -DFUZZY_INSTALL=OFF >/dev/null
fi
cmake --build "$build" -j "${FUZZY_JOBS:-2}" --target fuzz_load

seeds="$build/fuzz-seeds"
corpus="$build/fuzz-corpus"
artifacts="$build/fuzz-artifacts"
rm -rf "$seeds"
mkdir -p "$seeds" "$corpus" "$artifacts"
n=0
while IFS= read -r -d '' file; do
  cp "$file" "$seeds/seed_$n.${file##*.}"
  n=$((n + 1))
done < <(find rules tests "$shared/corpus" -type f \( -name '*.fcl' -o -name '*.fll' -o -name '*.fis' -o -name '*.json' \) -size -64k -print0 2>/dev/null | sort -z)
echo "fuzz: $n seed files, $seconds s, seed $seed"

ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
"$build/tests/fuzz/fuzz_load" -seed="$seed" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" "$seeds"
