#!/usr/bin/env bash
# The sanitized clang build that scripts/fuzz.sh and scripts/sanitize.sh share (build-fuzz/:
# FORCESIM_FUZZ=ON, AddressSanitizer and UndefinedBehaviorSanitizer, RelWithDebInfo): installs
# what is missing, configures, and builds the given targets (all without arguments).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
if ! command -v clang++ >/dev/null; then
  echo "$(basename "$0"): needs clang (Debian package clang): sudo apt-get install clang" >&2
  exit 1
fi
CC=clang CXX=clang++ cmake -S "$root" -B "$root/build-fuzz" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFORCESIM_FUZZ=ON \
  -DFORCESIM_BUILD_BENCHMARKS=OFF -DFORCESIM_BUILD_TESTS=ON >/dev/null
if [ $# -gt 0 ]; then
  cmake --build "$root/build-fuzz" -j "$(nproc)" --target "$@"
else
  cmake --build "$root/build-fuzz" -j "$(nproc)"
fi
