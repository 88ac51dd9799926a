#!/usr/bin/env bash
# Installs the packages, builds, and runs a first real job.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "${FUZZY_JOBS:-2}"
if [ -x build/tools/auv-sim/auv-sim ] && [ -f examples/auv/paper_fig9.json ]; then
  build/tools/auv-sim/auv-sim run examples/auv/paper_fig9.json --out out/paper_fig9
  echo "pictures: out/paper_fig9/trajectory.svg out/paper_fig9/pitch_fin.svg out/paper_fig9/arbiter.svg"
elif [ -x build/tools/fuzzyc/fuzzyc ]; then
  build/tools/fuzzyc/fuzzyc eval rules/tipper.fcl --set service=3 --set food=7
fi
