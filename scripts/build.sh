#!/usr/bin/env bash
# Installs missing Debian packages, then configures (Release) and builds into build/: the given
# CMake targets (scripts/run: brdfsim only), or everything (scripts/test).
#   scripts/build.sh [TARGET ...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release > /dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$root/build" -j "$(nproc)" "${targets[@]}"
