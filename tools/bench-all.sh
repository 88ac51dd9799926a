#!/usr/bin/env bash
# Measures the compiled engine against fuzzylite 6.0 (same process, same inputs) on the AUV pitch
# controller, the tipper and every engine of the fuzzylite corpus; prints a Markdown table.
# Usage: tools/bench-all.sh [SECONDS]   (needs a build with libfuzzylite-dev present)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-0.5}
fuzzyc=build/tools/fuzzyc/fuzzyc
corpus=${FUZZY_SHARED_DIR:-../shared}/corpus/fuzzylite
echo "| engine | fuzzyc exact (ns/eval) | fuzzylite 6.0, 100 samples (ns/eval) | ratio |"
echo "|---|---:|---:|---:|"
row() {
  local name=$1; shift
  local json
  json=$("$fuzzyc" bench "$@" --seconds "$seconds" --vs-fuzzylite --format json)
  python3 -c 'import json,sys; j=json.loads(sys.argv[1]); print("| %s | %.0f | %.0f | %.1fx |" % (sys.argv[2], j["ns_per_eval"], j["fuzzylite"]["ns_per_eval"], j["speedup"]))' "$json" "$name"
}
row "AUV pitch (Table 1, 21 rules)" rules/auv/pitch_paper.fcl
row "tipper (3 rules)" rules/tipper.fcl
for f in $(cd "$corpus" && find . -name '*.fcl' | sort); do
  row "${f#./}" "$corpus/$f" --dialect fuzzylite
done
