#!/usr/bin/env bash
# Installs the Debian packages fuzzyc needs (run as root, or with sudo available).
set -euo pipefail
packages=(cmake ninja-build g++ libboost-dev libeigen3-dev nlohmann-json3-dev libfmt-dev libcli11-dev
          libgtest-dev libgmock-dev libbenchmark-dev fuzzylite libfuzzylite-dev pkgconf
          # The sanitizer and fuzzing jobs (tools/sanitize.sh, tools/fuzz.sh): clang, its ASan, UBSan,
          # TSan and libFuzzer runtimes (libclang-rt-dev, for Debian's default clang), llvm-symbolizer.
          clang libclang-rt-dev llvm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
