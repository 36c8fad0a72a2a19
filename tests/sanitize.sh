#!/usr/bin/env bash
# The model and harness tests under AddressSanitizer + UndefinedBehaviorSanitizer: configures a
# separate build with -DBRDF_SANITIZE=ON, builds only test_model and test_rtl, and runs them
# (the exhaustive tests are hidden tags and stay out). Any sanitizer report fails the run.
# Usage: tests/sanitize.sh [BUILD_DIR]   (default: build-asan next to build/)
# With BRDF_JUNIT_DIR set, each binary writes DIR/junit-<binary>.xml instead of console output.
# Its RTL tests run two configurations (BRDF_RTL_CONFIGS): the paper's unit and the 18-bit-input
# exp2log2, so the one harness runs under the sanitizers with both port widths and both kinds of
# core; the others share that harness code. Their models are built on first use into
# BUILD_DIR/cache/models with the sanitizer flags (part of each model's key).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$root/build-asan}
jobs=${BRDF_JOBS:-2}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
t0=$(date +%s)
mkdir -p "$dir"
# Unity files at -O1 (the level ASan's authors advise): from cold with ccache off, 126 s wall and
# 176 CPU s to build instead of 230 and 423 at -O3 file by file, and the tests run as fast.
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DBRDF_SANITIZE=ON -DCMAKE_UNITY_BUILD=ON \
  "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" \
  "-DBRDF_RTL_CONFIGS=paper;exp2log2-w18-l8-e6-f22" > "$dir/configure.log" 2>&1 ||
  { cat "$dir/configure.log"; exit 1; }
cmake --build "$dir" -j "$jobs" --target test_model test_rtl
t1=$(date +%s)
rc=0
for t in test_model test_rtl; do
  if [ -n "${BRDF_JUNIT_DIR:-}" ]; then
    # JUnit for scripts/test's build/junit.xml; a stale report must not survive a crash.
    rm -f "$BRDF_JUNIT_DIR/junit-$t.xml"
    "$dir/tests/$t" -r junit -o "$BRDF_JUNIT_DIR/junit-$t.xml" || { echo "sanitize: $t failed"; rc=1; }
  else
    "$dir/tests/$t" || rc=1
  fi
done
t2=$(date +%s)
echo "sanitize: build $((t1 - t0)) s, tests $((t2 - t1)) s (ASan + UBSan, $dir)"
exit "$rc"
