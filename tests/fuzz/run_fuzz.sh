#!/usr/bin/env bash
# Builds a libFuzzer target with Debian's clang (ASan + UBSan) and runs it for a bounded time on
# the seed corpus kept in the repo, or (SECONDS = replay) runs each corpus file through it once.
# Fails on any crash, leak, sanitizer report or timeout.
# Usage: run_fuzz.sh TARGET WORK_DIR [SECONDS|replay]   (TARGET: eval_parse or scene_parse)
# New inputs the fuzzer finds go to WORK_DIR/corpus, never into the repo; to keep a useful one,
# copy it into tests/fuzz/corpus_<target>/ by hand. A crash leaves WORK_DIR/crash-*: replay it
# with WORK_DIR/fuzz_<target> WORK_DIR/crash-<hash>.
set -euo pipefail
target=$1 work=$2 secs=${3:-20}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cxx=${BRDF_FUZZ_CXX:-clang++}
case "$target" in
  eval_parse)
    sources=("$here/fuzz_eval_parse.cpp" "$root/sim/cli/eval_parse.cpp" "$root/sim/cli/ranges.cpp")
    corpus="$here/corpus_eval" dict="$here/eval.dict" libs=() ;;
  scene_parse)
    # gltf_load.cpp: obj_load.cpp's load_model() reaches it (the fuzzer drives the OBJ path).
    sources=("$here/fuzz_scene_parse.cpp" "$root/sim/scene/scene_parse.cpp"
             "$root/sim/scene/obj_check.cpp" "$root/sim/scene/obj_load.cpp"
             "$root/sim/scene/gltf_load.cpp")
    libs=(-DTINYOBJLOADER_USE_DOUBLE -ltinyobjloader_double -lassimp)
    corpus="$here/corpus_scene" dict="$here/scene.dict" ;;
  *) echo "run_fuzz: unknown target '$target'" >&2; exit 2 ;;
esac
mkdir -p "$work/corpus_$target"
bin="$work/fuzz_$target"
# Rebuild only when a source or header of the tree is newer than the binary.
if [ ! -x "$bin" ] || [ -n "$(find "${sources[@]}" "$root/sim/cli" "$root/sim/scene" "$root/model" -newer "$bin" -print -quit)" ]; then
  echo "run_fuzz: building $bin with $cxx"
  "$cxx" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
    -fno-omit-frame-pointer -I"$root" "${sources[@]}" "${libs[@]}" -o "$bin.tmp.$$"
  mv "$bin.tmp.$$" "$bin"  # a private temporary: the timed run and the replay may build at once
fi
if [ "$secs" = replay ]; then
  echo "run_fuzz: $target over the seeds in $corpus, once each"
  exec "$bin" -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$work/" "$corpus"/*
fi
echo "run_fuzz: $target for ${secs}s, seeds from $corpus"
"$bin" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
  -dict="$dict" -artifact_prefix="$work/" "$work/corpus_$target" "$corpus"
