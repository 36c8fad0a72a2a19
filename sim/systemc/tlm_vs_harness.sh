#!/usr/bin/env bash
# The TLM-2.0 target at both fidelities on a scene's fragment stream (`brdfsim scene
# --dump-fragments`): each gives, byte for byte, the plain C++ harness's results (`brdfsim eval
# --engine rtl`) for the same fragments, and the loosely timed annotation (the registry's latency
# and II) adds up to the cycles the cycle-accurate fidelity's RTL took (the sink always ready).
# A block size that does not divide the stream leaves a short last block.
# Usage: tlm_vs_harness.sh BRDF_TLM BRDFSIM SCENE_FILE WORKDIR
set -euo pipefail
tlm=$1 brdfsim=$2 scene=$3 dir=$4
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
rm -rf "$dir" && mkdir -p "$dir"
frags=$dir/fragments.txt
"$brdfsim" scene "$scene" --engine golden --out "$dir/render" --dump-fragments "$frags" > /dev/null
"$brdfsim" eval --engine rtl --input "$frags" --output "$dir/harness.txt"
for f in lt ca; do
  "$tlm" --fragments "$frags" --fidelity "$f" --block 1000 --out-results "$dir/$f.txt" \
    --json "$dir/$f.json" > "$dir/$f.log"
  cmp "$dir/harness.txt" "$dir/$f.txt"
done
cycles() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["cycles"])' "$1"; }
lt=$(cycles "$dir/lt.json") ca=$(cycles "$dir/ca.json")
if [ "$lt" != "$ca" ] || [ "$lt" -le 0 ]; then
  echo "FAIL: loosely timed $lt cycles, cycle-accurate $ca cycles"; exit 1
fi
echo "tlm_vs_harness: $(wc -l < "$dir/harness.txt") results identical (lt, ca, eval --engine rtl)," \
  "$lt cycles at both fidelities"
