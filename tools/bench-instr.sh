#!/usr/bin/env bash
# Instructions per evaluation (valgrind callgrind): a noise-free companion to tools/bench-all.sh
# for a shared machine. For each rule file, counts the instructions executed inside
# fuzzy::evaluate over `fuzzyc bench FILE` and divides by its calls; with --vs-fuzzylite also
# fuzzylite's fl::Engine::process on the same rows. Prints a Markdown table.
#   tools/bench-instr.sh [--vs-fuzzylite] [FILE...]   (default: rules/auv/pitch_paper.fcl,
#                                                     rules/tipper.fcl and ../shared/corpus/fuzzylite)
set -euo pipefail
cd "$(dirname "$0")/.."
fuzzyc="${FUZZYC:-build/tools/fuzzyc/fuzzyc}"
vs=0
if [[ "${1:-}" == "--vs-fuzzylite" ]]; then vs=1; shift; fi
files=("$@")
if [[ ${#files[@]} -eq 0 ]]; then
  files=(rules/auv/pitch_paper.fcl rules/tipper.fcl)
  corpus="${FUZZY_SHARED_DIR:-../shared}/corpus/fuzzylite"
  [[ -d "$corpus" ]] && while IFS= read -r f; do files+=("$f"); done < <(find "$corpus" -name '*.fcl' | sort)
fi
command -v valgrind >/dev/null || { echo "bench-instr: valgrind is not installed" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# per_eval OUT FUNCTION: inclusive instructions of FUNCTION divided by its number of calls.
per_eval() {
  # Calls: the "(Nx)" of the caller lines just above the "*" line of FUNCTION.
  callgrind_annotate --inclusive=yes --tree=caller "$1" 2>/dev/null | awk -v fn="$2" '
    /^$/ { calls = 0; next }
    index($0, "< ") && match($0, /\(([0-9,]+)x\)/) { c = substr($0, RSTART + 1, RLENGTH - 3); gsub(",", "", c); calls += c; next }
    index($0, "* ") && index($0, fn) { t = $1; gsub(",", "", t); if (calls > 0 && !done) { printf "%.0f\n", t / calls; done = 1 } }'
}

if [[ $vs -eq 1 ]]; then
  echo "| file | fuzzyc instr/eval | fuzzylite instr/eval | ratio |"
  echo "|---|---:|---:|---:|"
else
  echo "| file | fuzzyc instr/eval |"
  echo "|---|---:|"
fi
for f in "${files[@]}"; do
  # The fuzzylite corpus is read in fuzzylite's dialect (juggler.fcl repeats a term name).
  dialect=()
  [[ "$f" == *corpus/fuzzylite/* ]] && dialect=(--dialect fuzzylite)
  valgrind --tool=callgrind --callgrind-out-file="$tmp/ours" --toggle-collect='fuzzy::evaluate(*' \
    "$fuzzyc" bench "$f" "${dialect[@]}" --seconds 0.02 >/dev/null 2>&1 || { echo "| $f | failed |"; continue; }
  ours="$(per_eval "$tmp/ours" 'fuzzy::evaluate(')"
  name="${f#*corpus/fuzzylite/}"
  if [[ $vs -eq 1 ]]; then
    valgrind --tool=callgrind --callgrind-out-file="$tmp/theirs" --toggle-collect='fl::Engine::process(*' \
      "$fuzzyc" bench "$f" "${dialect[@]}" --vs-fuzzylite --seconds 0.02 >/dev/null 2>&1 || { echo "| $name | $ours | failed | |"; continue; }
    theirs="$(per_eval "$tmp/theirs" 'fl::Engine::process(')"
    awk -v n="$name" -v a="$ours" -v b="$theirs" 'BEGIN { printf "| %s | %d | %d | %.1fx |\n", n, a, b, b / a }'
    echo "$name $ours $theirs" >> "$tmp/ratios"
  else
    echo "| $name | $ours |"
  fi
done
# Geometric means of the instruction ratios: all files, and per corpus family.
if [[ $vs -eq 1 && -s "$tmp/ratios" ]]; then
  echo
  # The corpus figure (issue 4's target) leaves out the repository's own rules/ files.
  awk '{ r = log($3 / $2); all += r; n++; split($1, p, "/"); fam = (p[2] == "" ? "rules" : p[1]); s[fam] += r; c[fam]++
         if (fam != "rules") { corpus += r; m++ } }
       END { printf "geometric mean of the ratios: %.1fx over %d files", exp(all / n), n
             if (m > 0 && m < n) printf " (%.1fx over the %d corpus files)", exp(corpus / m), m
             for (f in s) printf "; %s %.1fx (%d)", f, exp(s[f] / c[f]), c[f]
             printf "\n" }' "$tmp/ratios"
fi
