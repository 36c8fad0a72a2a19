#!/usr/bin/env bash
# The model and harness tests under AddressSanitizer + UndefinedBehaviorSanitizer: configures a
# separate build with -DBRDF_SANITIZE=ON, builds only test_model and test_rtl, and runs them
# (the exhaustive tests are hidden tags and stay out). Any sanitizer report fails the run.
# Usage: tests/sanitize.sh [BUILD_DIR]   (default: build-asan next to build/)
# The first build compiles the Verilated brdf_unit of every configuration of
# model/arch_manifest.def with ASan (about 4 minutes on 2 cores when it was the paper's unit
# alone, before the one architecture framework).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$root/build-asan}
jobs=${BRDF_JOBS:-2}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
t0=$(date +%s)
mkdir -p "$dir"
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DBRDF_SANITIZE=ON > "$dir/configure.log" 2>&1 ||
  { cat "$dir/configure.log"; exit 1; }
cmake --build "$dir" -j "$jobs" --target test_model test_rtl
t1=$(date +%s)
"$dir/tests/test_model"
"$dir/tests/test_rtl"
t2=$(date +%s)
echo "sanitize: build $((t1 - t0)) s, tests $((t2 - t1)) s (ASan + UBSan, $dir)"
